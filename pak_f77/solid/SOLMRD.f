      SUBROUTINE SOLMRD(C10, C01, F, DETF, FINV, P, A)
C-----------------------------------------------------------------------
C     Purpose: stress and tangent of the isochoric Mooney-Rivlin energy
C     W = C10 (I1bar - 3) + C01 (I2bar - 3), I1bar = J^(-2/3) I1,
C     I2bar = J^(-4/3) I2, I1 = F:F, I2 = (I1^2 - C:C)/2, C = F^T F,
C     b = F F^T, G = F^-1. The C10 part is the neo-Hookean energy with
C     mu = 2 C10 (SOLNHD); the C01 part, with H = I1 F - F C
C     - 2/3 I2 G^T:
C     P(i,J) = 2 C01 J^(-4/3) H(i,J),
C     dP(i,J)/dF(k,L) = 2 C01 J^(-4/3) (dH(i,J)/dF(k,L)
C       - 4/3 G_Lk H(i,J)),
C     dH(i,J)/dF(k,L) = 2 F_kL F_iJ + I1 d_ik d_JL - d_ik C_LJ
C       - F_iL F_kJ - b_ik d_JL - 4/3 (I1 F - F C)_kL G_Ji
C       + 2/3 I2 G_Jk G_Li.
C     C01 = 0 gives SOLNHD with mu = 2 C10 exactly.
C
C     C10        (I)  first Mooney-Rivlin constant (>= 0)           [Pa]
C     C01        (I)  second Mooney-Rivlin constant (>= 0)          [Pa]
C     F(3,3)     (I)  deformation gradient                           [-]
C     DETF       (I)  J = det F (> 0)                                [-]
C     FINV(3,3)  (I)  G = F^-1                                       [-]
C     P(3,3)     (O)  first Piola-Kirchhoff stress                  [Pa]
C     A(3,3,3,3) (O)  dP(i,J)/dF(k,L)                               [Pa]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION C10, C01, F(3,3), DETF, FINV(3,3), P(3,3)
      DOUBLE PRECISION A(3,3,3,3)
      DOUBLE PRECISION ZERO, ONE, TWO, THREE, FOUR
      PARAMETER (ZERO = 0.0D0, ONE = 1.0D0, TWO = 2.0D0, THREE = 3.0D0)
      PARAMETER (FOUR = 4.0D0)
      DOUBLE PRECISION C(3,3), B(3,3), FC(3,3), H(3,3), Q(3,3)
      DOUBLE PRECISION AI1, AI2, CC, FAC, DIK, DJL, DH
      INTEGER I, J, K, L, M
C
      CALL SOLNHD(TWO*C10, F, DETF, FINV, P, A)
      IF (C01 .EQ. ZERO) RETURN
      AI1 = ZERO
      DO J = 1, 3
         DO I = 1, 3
            AI1 = AI1 + F(I,J)**2
            C(I,J) = ZERO
            B(I,J) = ZERO
            DO M = 1, 3
               C(I,J) = C(I,J) + F(M,I)*F(M,J)
               B(I,J) = B(I,J) + F(I,M)*F(J,M)
            END DO
         END DO
      END DO
      CC = ZERO
      DO J = 1, 3
         DO I = 1, 3
            CC = CC + C(I,J)**2
         END DO
      END DO
      AI2 = (AI1**2 - CC)/TWO
      DO J = 1, 3
         DO I = 1, 3
            FC(I,J) = ZERO
            DO M = 1, 3
               FC(I,J) = FC(I,J) + F(I,M)*C(M,J)
            END DO
C           Q = dI2/dF / 2 = I1 F - F C.
            Q(I,J) = AI1*F(I,J) - FC(I,J)
            H(I,J) = Q(I,J) - TWO/THREE*AI2*FINV(J,I)
         END DO
      END DO
      FAC = TWO*C01*DETF**(-FOUR/THREE)
      DO J = 1, 3
         DO I = 1, 3
            P(I,J) = P(I,J) + FAC*H(I,J)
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
                  DH = TWO*F(K,L)*F(I,J) + AI1*DIK*DJL - DIK*C(L,J)
     &               - F(I,L)*F(K,J) - B(I,K)*DJL
     &               - FOUR/THREE*Q(K,L)*FINV(J,I)
     &               + TWO/THREE*AI2*FINV(J,K)*FINV(L,I)
                  A(I,J,K,L) = A(I,J,K,L)
     &               + FAC*(DH - FOUR/THREE*FINV(L,K)*H(I,J))
               END DO
            END DO
         END DO
      END DO
      RETURN
      END
