      SUBROUTINE SOL4VX(VRE, XI, ETA, VR)
C-----------------------------------------------------------------------
C     Purpose: the reference stretch V0 of the 4-node solid quad at any
C     reference point: the bilinear inter-/extrapolant of its values
C     at the four 2x2 Gauss points of SOL4QR (point I = 2(IG-1) + JG
C     at xi = XG(IG), eta = XG(JG), XG from GAUSS1).
C
C     VRE(3,3,4) (I)  V0 at the Gauss points, SOL4QR's order         [-]
C     XI, ETA    (I)  reference coordinates of the point             [-]
C     VR(3,3)    (O)  V0 there                                       [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION VRE(3,3,4), XI, ETA, VR(3,3)
      DOUBLE PRECISION ZERO, ONE, THREE, QUART
      PARAMETER (ZERO = 0.0D0, ONE = 1.0D0, THREE = 3.0D0)
      PARAMETER (QUART = 0.25D0)
      INTEGER NGK
      PARAMETER (NGK = 2)
      DOUBLE PRECISION XG(3), WG(3), S, T, W(4)
      INTEGER IG, JG, IGP, I, J, IERR
C
      CALL GAUSS1(NGK, XG, WG, IERR)
C     Reference coordinates in units of the Gauss abscissa XG(2) =
C     1/sqrt(3) (multiplied by sqrt(3), not divided by XG(2): equal up
C     to rounding, and this form repeats remeshed runs bit for bit).
      S = XI*SQRT(THREE)
      T = ETA*SQRT(THREE)
C     Weight of each Gauss point's value (bilinear Lagrange basis).
      DO IG = 1, NGK
         DO JG = 1, NGK
            W(NGK*(IG - 1) + JG) = QUART*(ONE + SIGN(ONE, XG(IG))*S)
     &                                  *(ONE + SIGN(ONE, XG(JG))*T)
         END DO
      END DO
      DO J = 1, 3
         DO I = 1, 3
            VR(I,J) = ZERO
            DO IGP = 1, NGK*NGK
               VR(I,J) = VR(I,J) + W(IGP)*VRE(I,J,IGP)
            END DO
         END DO
      END DO
      RETURN
      END
