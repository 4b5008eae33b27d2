      SUBROUTINE EDG2PR(XE, P, IAXI, FE, SKE)
C-----------------------------------------------------------------------
C     Purpose: nodal forces of a follower pressure on a straight 2-node
C     edge in its CURRENT position, and their derivative with respect
C     to the edge's node positions (load stiffness).
C     The edge runs from node 1 to node 2 with the loaded body on its
C     left; the pressure pushes against the outward normal (to the
C     right): f = -P n ds, FE(2a-1:2a) = -P int N_a n (r) ds.
C     Planar:  FE_a = -P (t_y, -t_x) / 2,  t = x2 - x1.
C     Axisym.: FE_a = -P (t_y, -t_x) (2 r_a + r_b) / 6,  r = y (weight
C              r, not 2 pi r).
C
C     XE(2,2)   (I) current node coordinates (x, y) [m]
C     P         (I) pressure, positive compressing the body     [Pa]
C     IAXI      (I) 0 planar, 1 axisymmetric                      [-]
C     FE(4)     (O) nodal forces (f1x, f1y, f2x, f2y)   [N/m or N/rad]
C     SKE(4,4)  (O) dFE/dXE, column order (x1, y1, x2, y2)
C                                                   [N/m^2 or N/m/rad]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE(2,2), P, FE(4), SKE(4,4)
      INTEGER IAXI
      DOUBLE PRECISION ZERO, HALF, SIXTH, TWO
      PARAMETER (ZERO = 0.0D0, HALF = 0.5D0, SIXTH = 1.0D0/6.0D0)
      PARAMETER (TWO = 2.0D0)
C     G = (t_y, -t_x) and its derivatives DG(i,q) = dG_i/dq.
      DOUBLE PRECISION G(2), DG(2,4), W(2), DW(2,4)
      INTEGER IA, IB, I, Q
C
      G(1) = XE(2,2) - XE(2,1)
      G(2) = -(XE(1,2) - XE(1,1))
      DO Q = 1, 4
         DG(1,Q) = ZERO
         DG(2,Q) = ZERO
      END DO
      DG(1,2) = -1.0D0
      DG(1,4) = 1.0D0
      DG(2,1) = 1.0D0
      DG(2,3) = -1.0D0
C     Weights W(a) = int N_a (r) ds / L and their derivatives.
      DO IA = 1, 2
         DO Q = 1, 4
            DW(IA,Q) = ZERO
         END DO
         IF (IAXI .EQ. 1) THEN
            IB = 3 - IA
            W(IA) = SIXTH*(TWO*XE(2,IA) + XE(2,IB))
            DW(IA,2*IA) = TWO*SIXTH
            DW(IA,2*IB) = SIXTH
         ELSE
            W(IA) = HALF
         END IF
      END DO
      DO IA = 1, 2
         DO I = 1, 2
            FE(2*(IA-1)+I) = -P*G(I)*W(IA)
            DO Q = 1, 4
               SKE(2*(IA-1)+I,Q) = -P*(DG(I,Q)*W(IA) + G(I)*DW(IA,Q))
            END DO
         END DO
      END DO
      RETURN
      END
