      SUBROUTINE SOL4VI(VRE)
C-----------------------------------------------------------------------
C     Purpose: the identity reference stretch at the four Gauss points
C     of the solid quad (reference = stress-free state), the VRE of
C     SOL4QR and SOL4SR that makes them SOL4Q and SOL4ST.
C
C     VRE(3,3,4) (O)  V0 = I at each Gauss point                     [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION VRE(3,3,4)
      DOUBLE PRECISION ZERO, ONE
      PARAMETER (ZERO = 0.0D0, ONE = 1.0D0)
      INTEGER I, J, IGP
C
      DO IGP = 1, 4
         DO J = 1, 3
            DO I = 1, 3
               VRE(I,J,IGP) = ZERO
            END DO
            VRE(J,J,IGP) = ONE
         END DO
      END DO
      RETURN
      END
