      SUBROUTINE SHP9Q(XI, ETA, SN, DNXI)
C-----------------------------------------------------------------------
C     Purpose: biquadratic (Lagrange) shape functions of the 9-node
C     quadrilateral and their first derivatives in the reference
C     square, N_a(xi,eta) = L_i(xi) L_j(eta) with the 1-D quadratics
C     L at -1, 0, 1. Local node order, that of ParaView / VTK's
C     VTK_BIQUADRATIC_QUAD (VTK numbers from 0): corners 1 (-1,-1),
C     2 (1,-1), 3 (1,1), 4 (-1,1) counter-clockwise; midsides
C     5 (0,-1) on 1-2, 6 (1,0) on 2-3, 7 (0,1) on 3-4, 8 (-1,0) on
C     4-1; centre 9 (0,0).
C
C     XI         (I)  reference coordinate xi in [-1,1]              [-]
C     ETA        (I)  reference coordinate eta in [-1,1]             [-]
C     SN(9)      (O)  shape function values N_a                      [-]
C     DNXI(2,9)  (O)  dN_a/dxi (row 1) and dN_a/deta (row 2)         [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XI, ETA, SN(9), DNXI(2,9)
C     Index (1: -1, 2: 0, 3: +1) of each node's xi and eta.
      INTEGER IXN(9), IEN(9)
      PARAMETER (IXN = (/1, 3, 3, 1, 2, 3, 2, 1, 2/))
      PARAMETER (IEN = (/1, 1, 3, 3, 1, 2, 3, 2, 2/))
      DOUBLE PRECISION HALF, ONE, TWO
      PARAMETER (HALF = 0.5D0, ONE = 1.0D0, TWO = 2.0D0)
      DOUBLE PRECISION AL(3), DL(3), BL(3), EL(3)
      INTEGER IA
C
C     1-D quadratics in xi (AL, derivative DL) and in eta (BL, EL).
      AL(1) = HALF*XI*(XI - ONE)
      AL(2) = ONE - XI*XI
      AL(3) = HALF*XI*(XI + ONE)
      DL(1) = XI - HALF
      DL(2) = -TWO*XI
      DL(3) = XI + HALF
      BL(1) = HALF*ETA*(ETA - ONE)
      BL(2) = ONE - ETA*ETA
      BL(3) = HALF*ETA*(ETA + ONE)
      EL(1) = ETA - HALF
      EL(2) = -TWO*ETA
      EL(3) = ETA + HALF
      DO IA = 1, 9
         SN(IA) = AL(IXN(IA))*BL(IEN(IA))
         DNXI(1,IA) = DL(IXN(IA))*BL(IEN(IA))
         DNXI(2,IA) = AL(IXN(IA))*EL(IEN(IA))
      END DO
      RETURN
      END
