      SUBROUTINE SOLCGB(FR, VR, B, RDET)
C-----------------------------------------------------------------------
C     Purpose: total left Cauchy-Green tensor b = F F^T of the solid at
C     one point, F = F_r V0 (SOLFRV) from the gradient F_r and the
C     reference stretch V0 (see SOL4QR), and the square root of the
C     determinant of its in-plane block, formed from the factors as
C     |det F_r det V0| (in-plane blocks; no cancellation for a
C     strongly stretched b).
C
C     FR(3,3)    (I)  F_r = dx/dX_r                                  [-]
C     VR(3,3)    (I)  reference stretch V0                           [-]
C     B(3,3)     (O)  b                                              [-]
C     RDET       (O)  sqrt(b11 b22 - b12 b21)                        [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION FR(3,3), VR(3,3), B(3,3), RDET
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      DOUBLE PRECISION F(3,3)
      INTEGER I, J, K
C
      CALL SOLFRV(FR, VR, F)
      DO J = 1, 3
         DO I = 1, 3
            B(I,J) = ZERO
            DO K = 1, 3
               B(I,J) = B(I,J) + F(I,K)*F(J,K)
            END DO
         END DO
      END DO
      RDET = ABS((FR(1,1)*FR(2,2) - FR(1,2)*FR(2,1))
     &         *(VR(1,1)*VR(2,2) - VR(1,2)*VR(2,1)))
      RETURN
      END
