      SUBROUTINE SOLFRV(FR, VR, F)
C-----------------------------------------------------------------------
C     Purpose: total deformation gradient (or its rate) from the
C     stress-free state, F = F_r V0, from the gradient F_r = dx/dX_r
C     with respect to the stretched reference and the reference
C     stretch V0 (see SOL4QR). With V0 = I the result is F_r exactly.
C
C     FR(3,3)    (I)  F_r [-] or dF_r/dt [1/s]
C     VR(3,3)    (I)  reference stretch V0                           [-]
C     F(3,3)     (O)  F = F_r V0 [-] or dF/dt = dF_r/dt V0 [1/s]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION FR(3,3), VR(3,3), F(3,3)
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      INTEGER I, J, M
C
      DO M = 1, 3
         DO I = 1, 3
            F(I,M) = ZERO
            DO J = 1, 3
               F(I,M) = F(I,M) + FR(I,J)*VR(J,M)
            END DO
         END DO
      END DO
      RETURN
      END
