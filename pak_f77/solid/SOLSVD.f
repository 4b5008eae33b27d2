      SUBROUTINE SOLSVD(AMU, F, P, A)
C-----------------------------------------------------------------------
C     Purpose: stress and tangent of the shear part W = mu E:E of the
C     St. Venant-Kirchhoff energy, E = (F^T F - I)/2: S = 2 mu E,
C     P = F S, dP(i,J)/dF(k,L) = delta_ik S_JL
C     + mu ((F F^T)_ik delta_JL + F_iL F_kJ).
C
C     AMU        (I)  shear modulus mu                              [Pa]
C     F(3,3)     (I)  deformation gradient                           [-]
C     P(3,3)     (O)  first Piola-Kirchhoff stress                  [Pa]
C     A(3,3,3,3) (O)  dP(i,J)/dF(k,L)                               [Pa]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION AMU, F(3,3), P(3,3), A(3,3,3,3)
      DOUBLE PRECISION ZERO, ONE, TWO
      PARAMETER (ZERO = 0.0D0, ONE = 1.0D0, TWO = 2.0D0)
      DOUBLE PRECISION S(3,3), BB(3,3), DIK, DJL
      INTEGER I, J, K, L, M
C
      DO J = 1, 3
         DO I = 1, 3
            S(I,J) = ZERO
            BB(I,J) = ZERO
            DO M = 1, 3
               S(I,J) = S(I,J) + F(M,I)*F(M,J)
               BB(I,J) = BB(I,J) + F(I,M)*F(J,M)
            END DO
         END DO
         S(J,J) = S(J,J) - ONE
      END DO
C     S = 2 mu E = mu (C - I)
      DO J = 1, 3
         DO I = 1, 3
            S(I,J) = AMU*S(I,J)
         END DO
      END DO
      DO J = 1, 3
         DO I = 1, 3
            P(I,J) = ZERO
            DO M = 1, 3
               P(I,J) = P(I,J) + F(I,M)*S(M,J)
            END DO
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
                  A(I,J,K,L) = DIK*S(J,L)
     &                 + AMU*(BB(I,K)*DJL + F(I,L)*F(K,J))
               END DO
            END DO
         END DO
      END DO
      RETURN
      END
