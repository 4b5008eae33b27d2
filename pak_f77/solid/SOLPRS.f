      SUBROUTINE SOLPRS(VR, P, A, PR, AR)
C-----------------------------------------------------------------------
C     Purpose: pull a stress and its tangent back through the
C     reference stretch V0 at one point (see SOL4QR): with F = F_r V0,
C     PR = P V0^T, i.e. PR(i,J) = sum_M P(i,M) V0(J,M), and
C     AR(i,J,k,L) = sum_M,N A(i,M,k,N) V0(J,M) V0(L,N).
C     These are d/dF_r and d2/dF_r dF_r of J0 W_r(F_r) = W(F_r V0);
C     the factor 1/J0 of the energy per unit stretched-reference
C     volume is carried by the Gauss weight (SOL4QR). The same
C     transform applies to dtheta/dF (P slot) and dP/dFdot (A slot).
C     Formed on the 5 active gradient components c = (i,J) = (1,1),
C     (1,2), (2,1), (2,2), (3,3) of SOLKIN, the only ones F_r, V0
C     (SOLVCK) and the element sums (SOLACC, SOLBTV) have; the other
C     entries of PR and AR are set to 0. V0 couples component (i,J)
C     only to the components (i,M) of the same block (M = 1, 2 for
C     J = 1, 2; M = 3 for J = 3): the two partners KP1(c), KP2(c)
C     with coefficients V0(J,1), V0(J,2), or (3,3) alone. With V0 = I
C     the active entries are those of P and A exactly (products with
C     1 and additions of 0 only).
C
C     VR(3,3)    (I)  reference stretch V0 (checked by SOLVCK)       [-]
C     P(3,3)     (I)  first Piola-Kirchhoff stress at F = F_r V0, or
C                     any tensor conjugate to F                     [*]
C     A(3,3,3,3) (I)  dP/dF (or dP/dFdot)                           [*]
C     PR(3,3)    (O)  P V0^T on the active components, else 0       [*]
C     AR(3,3,3,3) (O) A pulled back on both gradient slots, active
C                     components, else 0                            [*]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION VR(3,3), P(3,3), A(3,3,3,3), PR(3,3)
      DOUBLE PRECISION AR(3,3,3,3)
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
C     Row and column of the 5 active components, and the two
C     components of the same block that V0 couples each one to.
      INTEGER IC(5), JC(5), KP1(5), KP2(5)
      PARAMETER (IC = (/1, 1, 2, 2, 3/), JC = (/1, 2, 1, 2, 3/))
      PARAMETER (KP1 = (/1, 1, 3, 3, 5/), KP2 = (/2, 2, 4, 4, 5/))
      DOUBLE PRECISION G1(5), G2(5), A5(5,5), T(5,5)
      INTEGER I, J, K, L, IA, IB
C
      DO L = 1, 3
         DO K = 1, 3
            DO J = 1, 3
               DO I = 1, 3
                  AR(I,J,K,L) = ZERO
               END DO
            END DO
         END DO
      END DO
      DO J = 1, 3
         DO I = 1, 3
            PR(I,J) = ZERO
         END DO
      END DO
C     dF(a)/dF_r(c) = G1(c) for a = KP1(c), G2(c) for a = KP2(c).
      DO IA = 1, 4
         G1(IA) = VR(JC(IA),1)
         G2(IA) = VR(JC(IA),2)
      END DO
      G1(5) = VR(3,3)
      G2(5) = ZERO
      DO IB = 1, 5
         DO IA = 1, 5
            A5(IA,IB) = A(IC(IA),JC(IA),IC(IB),JC(IB))
         END DO
      END DO
      DO IA = 1, 5
         PR(IC(IA),JC(IA)) = G1(IA)*P(IC(KP1(IA)),JC(KP1(IA)))
     &                     + G2(IA)*P(IC(KP2(IA)),JC(KP2(IA)))
      END DO
C     T = A G (second slot), then AR = G^T T (first slot).
      DO IB = 1, 5
         DO IA = 1, 5
            T(IA,IB) = A5(IA,KP1(IB))*G1(IB) + A5(IA,KP2(IB))*G2(IB)
         END DO
      END DO
      DO IB = 1, 5
         DO IA = 1, 5
            AR(IC(IA),JC(IA),IC(IB),JC(IB)) = G1(IA)*T(KP1(IA),IB)
     &                                      + G2(IA)*T(KP2(IA),IB)
         END DO
      END DO
      RETURN
      END
