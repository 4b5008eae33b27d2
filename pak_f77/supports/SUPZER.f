      SUBROUTINE SUPZER(FE, SKE)
C-----------------------------------------------------------------------
C     Purpose: zero the force vector and tangent of an elastic support.
C
C     FE(6)     (O) support forces, set to 0                   [N/m]
C     SKE(6,6)  (O) support tangent, set to 0                [N/m/m]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION FE(6), SKE(6,6)
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      INTEGER I, J
C
      DO J = 1, 6
         FE(J) = ZERO
         DO I = 1, 6
            SKE(I,J) = ZERO
         END DO
      END DO
      RETURN
      END
