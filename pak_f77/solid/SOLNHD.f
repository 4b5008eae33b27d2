      SUBROUTINE SOLNHD(AMU, F, DETF, FINV, P, A)
C-----------------------------------------------------------------------
C     Purpose: stress and tangent of the isochoric neo-Hookean energy
C     W = mu/2 (J^(-2/3) I1 - 3), I1 = F:F, G = F^-1:
C     P(i,J) = mu J^(-2/3) (F_iJ - I1/3 G_Ji),
C     dP(i,J)/dF(k,L) = mu J^(-2/3) (delta_ik delta_JL
C       - 2/3 G_Lk (F_iJ - I1/3 G_Ji) - 2/3 F_kL G_Ji
C       + I1/3 G_Jk G_Li).
C
C     AMU        (I)  shear modulus mu                              [Pa]
C     F(3,3)     (I)  deformation gradient                           [-]
C     DETF       (I)  J = det F (> 0)                                [-]
C     FINV(3,3)  (I)  G = F^-1                                       [-]
C     P(3,3)     (O)  first Piola-Kirchhoff stress                  [Pa]
C     A(3,3,3,3) (O)  dP(i,J)/dF(k,L)                               [Pa]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION AMU, F(3,3), DETF, FINV(3,3), P(3,3)
      DOUBLE PRECISION A(3,3,3,3)
      DOUBLE PRECISION ZERO, ONE, TWO, THREE
      PARAMETER (ZERO = 0.0D0, ONE = 1.0D0, TWO = 2.0D0, THREE = 3.0D0)
      DOUBLE PRECISION AI1, FAC, DIK, DJL
      INTEGER I, J, K, L
C
      AI1 = ZERO
      DO J = 1, 3
         DO I = 1, 3
            AI1 = AI1 + F(I,J)**2
         END DO
      END DO
      FAC = AMU*DETF**(-TWO/THREE)
      DO J = 1, 3
         DO I = 1, 3
            P(I,J) = FAC*(F(I,J) - AI1/THREE*FINV(J,I))
         END DO
      END DO
      DO L = 1, 3
         DO K = 1, 3
            DO J = 1, 3
               DJL = ZERO
               IF (J .EQ. L) DJL = ONE
               DO I = 1, 3
                  DIK = ZERO
                  IF (I .EQ. K) DIK = ONE
                  A(I,J,K,L) = FAC*(DIK*DJL
     &               - TWO/THREE*FINV(L,K)*(F(I,J)
     &                                      - AI1/THREE*FINV(J,I))
     &               - TWO/THREE*F(K,L)*FINV(J,I)
     &               + AI1/THREE*FINV(J,K)*FINV(L,I))
               END DO
            END DO
         END DO
      END DO
      RETURN
      END
