      SUBROUTINE SOLJ3(F, DETF, FINV, IERR)
C-----------------------------------------------------------------------
C     Purpose: determinant and inverse of a 3x3 deformation gradient.
C
C     F(3,3)     (I)  deformation gradient                           [-]
C     DETF       (O)  J = det F                                      [-]
C     FINV(3,3)  (O)  F^-1 (zero when IERR = 1)                      [-]
C     IERR       (O)  0 ok; 1 det F <= 0 (inverted material)         [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION F(3,3), DETF, FINV(3,3)
      INTEGER IERR
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      INTEGER I, J
C
      IERR = 0
      FINV(1,1) = F(2,2)*F(3,3) - F(2,3)*F(3,2)
      FINV(1,2) = F(1,3)*F(3,2) - F(1,2)*F(3,3)
      FINV(1,3) = F(1,2)*F(2,3) - F(1,3)*F(2,2)
      FINV(2,1) = F(2,3)*F(3,1) - F(2,1)*F(3,3)
      FINV(2,2) = F(1,1)*F(3,3) - F(1,3)*F(3,1)
      FINV(2,3) = F(1,3)*F(2,1) - F(1,1)*F(2,3)
      FINV(3,1) = F(2,1)*F(3,2) - F(2,2)*F(3,1)
      FINV(3,2) = F(1,2)*F(3,1) - F(1,1)*F(3,2)
      FINV(3,3) = F(1,1)*F(2,2) - F(1,2)*F(2,1)
      DETF = F(1,1)*FINV(1,1) + F(1,2)*FINV(2,1) + F(1,3)*FINV(3,1)
      IF (.NOT. (DETF .GT. ZERO)) THEN
         IERR = 1
         DO J = 1, 3
            DO I = 1, 3
               FINV(I,J) = ZERO
            END DO
         END DO
         RETURN
      END IF
      DO J = 1, 3
         DO I = 1, 3
            FINV(I,J) = FINV(I,J)/DETF
         END DO
      END DO
      RETURN
      END
