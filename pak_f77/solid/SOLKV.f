      SUBROUTINE SOLKV(ETA, F, FDOT, DETF, FINV, PV, AVF, AVV)
C-----------------------------------------------------------------------
C     Purpose: Kelvin-Voigt viscous stress, pulled back to a first
C     Piola-Kirchhoff stress, and its exact derivatives with respect
C     to F and to dF/dt. With G = F^-1, L = Fdot G, d = sym L,
C     D' = dev d = d - tr(L)/3 I, sigma_v = 2 eta D':
C     PV = J sigma_v F^-T, i.e. PV(i,J) = 2 eta J M_iJ, M = D' G^T;
C     dPV(i,J)/dFdot(k,L) = 2 eta J (1/2 delta_ik (G G^T)_LJ
C       + 1/2 G_Li G_Jk - 1/3 G_Lk G_Ji);
C     dPV(i,J)/dF(k,L) = 2 eta J (G_Lk M_iJ - 1/2 L_ik (G G^T)_LJ
C       - 1/2 G_Li (G L)_Jk + 1/3 (G L)_Lk G_Ji - M_iL G_Jk).
C
C     ETA        (I)  viscosity eta                               [Pa s]
C     F(3,3)     (I)  deformation gradient                           [-]
C     FDOT(3,3)  (I)  rate of the deformation gradient             [1/s]
C     DETF       (I)  J = det F (> 0)                                [-]
C     FINV(3,3)  (I)  G = F^-1                                       [-]
C     PV(3,3)    (O)  viscous first Piola-Kirchhoff stress          [Pa]
C     AVF(3,3,3,3) (O) dPV(i,J)/dF(k,L)                             [Pa]
C     AVV(3,3,3,3) (O) dPV(i,J)/dFdot(k,L)                        [Pa s]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION ETA, F(3,3), FDOT(3,3), DETF, FINV(3,3)
      DOUBLE PRECISION PV(3,3), AVF(3,3,3,3), AVV(3,3,3,3)
      DOUBLE PRECISION ZERO, ONE, HALF, TWO, THREE
      PARAMETER (ZERO = 0.0D0, ONE = 1.0D0, HALF = 0.5D0)
      PARAMETER (TWO = 2.0D0, THREE = 3.0D0)
      DOUBLE PRECISION EL(3,3), DD(3,3), AM(3,3), GGT(3,3), GL(3,3)
      DOUBLE PRECISION TRL, FAC, DIK
      INTEGER I, J, K, L, M
C
      DO J = 1, 3
         DO I = 1, 3
            EL(I,J) = ZERO
            GGT(I,J) = ZERO
            DO M = 1, 3
               EL(I,J) = EL(I,J) + FDOT(I,M)*FINV(M,J)
               GGT(I,J) = GGT(I,J) + FINV(I,M)*FINV(J,M)
            END DO
         END DO
      END DO
      TRL = EL(1,1) + EL(2,2) + EL(3,3)
      DO J = 1, 3
         DO I = 1, 3
            DD(I,J) = HALF*(EL(I,J) + EL(J,I))
            GL(I,J) = ZERO
            DO M = 1, 3
               GL(I,J) = GL(I,J) + FINV(I,M)*EL(M,J)
            END DO
         END DO
         DD(J,J) = DD(J,J) - TRL/THREE
      END DO
      DO J = 1, 3
         DO I = 1, 3
            AM(I,J) = ZERO
            DO M = 1, 3
               AM(I,J) = AM(I,J) + DD(I,M)*FINV(J,M)
            END DO
         END DO
      END DO
      FAC = TWO*ETA*DETF
      DO J = 1, 3
         DO I = 1, 3
            PV(I,J) = FAC*AM(I,J)
         END DO
      END DO
      DO L = 1, 3
         DO K = 1, 3
            DO J = 1, 3
               DO I = 1, 3
                  DIK = ZERO
                  IF (I .EQ. K) DIK = ONE
                  AVV(I,J,K,L) = FAC*(HALF*DIK*GGT(L,J)
     &                 + HALF*FINV(L,I)*FINV(J,K)
     &                 - FINV(L,K)*FINV(J,I)/THREE)
                  AVF(I,J,K,L) = FAC*(FINV(L,K)*AM(I,J)
     &                 - HALF*EL(I,K)*GGT(L,J)
     &                 - HALF*FINV(L,I)*GL(J,K)
     &                 + GL(L,K)*FINV(J,I)/THREE
     &                 - AM(I,L)*FINV(J,K))
               END DO
            END DO
         END DO
      END DO
      RETURN
      END
