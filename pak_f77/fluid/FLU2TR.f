      SUBROUTINE FLU2TR(XE, TR, IAXI, FE)
C-----------------------------------------------------------------------
C     Purpose: consistent nodal forces of a traction on a straight
C     2-node element edge, FE_a = int N_a t ds (times r when
C     axisymmetric), traction interpolated linearly along the edge.
C     2-point Gauss: exact (integrand at most cubic in s).
C
C     XE(2,2)    (I)  coordinates of the two edge end nodes          [m]
C     TR(2,2)    (I)  traction (tx, ty) at the two nodes            [Pa]
C     IAXI       (I)  0 planar, 1 axisymmetric (y = r, weight r)     [-]
C     FE(4)     (O) nodal forces (Fx1, Fy1, Fx2, Fy2)              [N/m
C                   planar; N/rad axisymmetric]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE(2,2), TR(2,2), FE(4)
      INTEGER IAXI
      DOUBLE PRECISION ZERO, HALF, ONE
      PARAMETER (ZERO = 0.0D0, HALF = 0.5D0, ONE = 1.0D0)
      INTEGER NGE, IAXSYM
      PARAMETER (NGE = 2, IAXSYM = 1)
      DOUBLE PRECISION XG(3), WG(3), SN(2), ELEN, W, R, T
      INTEGER IG, IA, I, IERR
C
      DO I = 1, 4
         FE(I) = ZERO
      END DO
      CALL GAUSS1(NGE, XG, WG, IERR)
      ELEN = SQRT((XE(1,2) - XE(1,1))**2 + (XE(2,2) - XE(2,1))**2)
      DO IG = 1, NGE
         SN(1) = HALF*(ONE - XG(IG))
         SN(2) = HALF*(ONE + XG(IG))
C        ds = (L/2) dxi
         W = WG(IG)*HALF*ELEN
         IF (IAXI .EQ. IAXSYM) THEN
            R = SN(1)*XE(2,1) + SN(2)*XE(2,2)
            W = W*R
         END IF
         DO I = 1, 2
            T = SN(1)*TR(I,1) + SN(2)*TR(I,2)
            DO IA = 1, 2
               FE(2*(IA-1)+I) = FE(2*(IA-1)+I) + W*SN(IA)*T
            END DO
         END DO
      END DO
      RETURN
      END
