      SUBROUTINE FLZERO(N, SKE, RE)
C-----------------------------------------------------------------------
C     Purpose: zero the element arrays of a fluid element with N
C     unknowns (FLU4Q: 12, FLU9Q: 21).
C
C     N          (I)  number of element unknowns                     [-]
C     SKE(N,N)   (O)  element tangent, set to 0                      [*]
C     RE(N)      (O)  element residual, set to 0                     [*]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INTEGER N
      DOUBLE PRECISION SKE(N,N), RE(N)
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      INTEGER I, J
C
      DO J = 1, N
         RE(J) = ZERO
         DO I = 1, N
            SKE(I,J) = ZERO
         END DO
      END DO
      RETURN
      END
