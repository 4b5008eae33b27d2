      SUBROUTINE SOLACC(W, BMAT, P, A, FV, SK)
C-----------------------------------------------------------------------
C     Purpose: add one Gauss point's contribution W B^T P to an element
C     force vector and W B^T A B to an element matrix, B the gradient
C     matrix of SOLKIN over the 5 active components (1,1), (1,2),
C     (2,1), (2,2), (3,3).
C
C     W          (I)  Gauss weight times dV0                 [m^2; m^3]
C     BMAT(5,8)  (I)  gradient matrix from SOLKIN                  [1/m]
C     P(3,3)     (I)  first Piola-Kirchhoff stress (or any
C                     work-conjugate tensor)                        [Pa]
C     A(3,3,3,3) (I)  its derivative with respect to the gradient  [Pa*]
C     FV(8)      (IO) element force vector           [N/m; N/rad]
C     SK(8,8)    (IO) element matrix                [N/m^2; N/(m rad)*]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION W, BMAT(5,8), P(3,3), A(3,3,3,3), FV(8)
      DOUBLE PRECISION SK(8,8)
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      INTEGER IC(5), JC(5)
      PARAMETER (IC = (/1, 1, 2, 2, 3/), JC = (/1, 2, 1, 2, 3/))
      DOUBLE PRECISION A5(5,5), AB(5,8), P5(5)
      INTEGER K, L, M, N
C
      DO K = 1, 5
         P5(K) = W*P(IC(K),JC(K))
         DO L = 1, 5
            A5(K,L) = W*A(IC(K),JC(K),IC(L),JC(L))
         END DO
      END DO
      DO N = 1, 8
         DO K = 1, 5
            AB(K,N) = ZERO
            DO L = 1, 5
               AB(K,N) = AB(K,N) + A5(K,L)*BMAT(L,N)
            END DO
         END DO
      END DO
      DO M = 1, 8
         DO K = 1, 5
            FV(M) = FV(M) + BMAT(K,M)*P5(K)
         END DO
         DO N = 1, 8
            DO K = 1, 5
               SK(M,N) = SK(M,N) + BMAT(K,M)*AB(K,N)
            END DO
         END DO
      END DO
      RETURN
      END
