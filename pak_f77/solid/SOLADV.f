      SUBROUTINE SOLADV(Q, QQ, THF, THFF, P, A)
C-----------------------------------------------------------------------
C     Purpose: add the volumetric stress and tangent at a Gauss point,
C     P += Q dtheta/dF and A += Q d2theta/dFdF + QQ dtheta/dF x
C     dtheta/dF (coefficients from SOLVOL, derivatives from SOLVTH).
C
C     Q          (I)  multiplier of dtheta/dF                       [Pa]
C     QQ         (I)  multiplier of the outer product               [Pa]
C     THF(3,3)   (I)  dtheta/dF                                      [-]
C     THFF(3,3,3,3) (I) d2theta/dFdF                                 [-]
C     P(3,3)     (IO) first Piola-Kirchhoff stress                  [Pa]
C     A(3,3,3,3) (IO) dP/dF                                         [Pa]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION Q, QQ, THF(3,3), THFF(3,3,3,3), P(3,3)
      DOUBLE PRECISION A(3,3,3,3)
      INTEGER I, J, K, L
C
      DO L = 1, 3
         DO K = 1, 3
            P(K,L) = P(K,L) + Q*THF(K,L)
            DO J = 1, 3
               DO I = 1, 3
                  A(I,J,K,L) = A(I,J,K,L) + Q*THFF(I,J,K,L)
     &                         + QQ*THF(I,J)*THF(K,L)
               END DO
            END DO
         END DO
      END DO
      RETURN
      END
