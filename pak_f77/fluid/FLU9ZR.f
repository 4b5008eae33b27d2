      SUBROUTINE FLU9ZR(SKE, RE)
C-----------------------------------------------------------------------
C     Purpose: zero the element arrays of the 9-node fluid quad FLU9Q.
C
C     SKE(21,21) (O)  element tangent, set to 0                      [*]
C     RE(21)     (O)  element residual, set to 0                     [*]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION SKE(21,21), RE(21)
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      INTEGER I, J
C
      DO I = 1, 21
         RE(I) = ZERO
         DO J = 1, 21
            SKE(I,J) = ZERO
         END DO
      END DO
      RETURN
      END
