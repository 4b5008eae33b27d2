      SUBROUTINE SHP4Q(XI, ETA, SN, DNXI, D2NXI)
C-----------------------------------------------------------------------
C     Purpose: bilinear shape functions of the 4-node quadrilateral and
C     their first and second derivatives in the reference square.
C     Local node order (counter-clockwise): 1 (-1,-1), 2 (1,-1),
C     3 (1,1), 4 (-1,1).
C
C     XI         (I)  reference coordinate xi in [-1,1]              [-]
C     ETA        (I)  reference coordinate eta in [-1,1]             [-]
C     SN(4)      (O)  shape function values N_a                      [-]
C     DNXI(2,4)  (O)  dN_a/dxi (row 1) and dN_a/deta (row 2)         [-]
C     D2NXI(3,4)  (O) d2N_a/dxi2, d2N_a/deta2, d2N_a/dxi deta;
C                     the first two are zero for bilinear N        [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XI, ETA, SN(4), DNXI(2,4), D2NXI(3,4)
C     Reference coordinates of the nodes.
      DOUBLE PRECISION XIN(4), ETN(4), QUART, ONE, ZERO
      PARAMETER (XIN = (/-1.0D0, 1.0D0, 1.0D0, -1.0D0/))
      PARAMETER (ETN = (/-1.0D0, -1.0D0, 1.0D0, 1.0D0/))
      PARAMETER (QUART = 0.25D0, ONE = 1.0D0, ZERO = 0.0D0)
      INTEGER IA
C
      DO IA = 1, 4
         SN(IA) = QUART*(ONE + XIN(IA)*XI)*(ONE + ETN(IA)*ETA)
         DNXI(1,IA) = QUART*XIN(IA)*(ONE + ETN(IA)*ETA)
         DNXI(2,IA) = QUART*ETN(IA)*(ONE + XIN(IA)*XI)
         D2NXI(1,IA) = ZERO
         D2NXI(2,IA) = ZERO
         D2NXI(3,IA) = QUART*XIN(IA)*ETN(IA)
      END DO
      RETURN
      END
