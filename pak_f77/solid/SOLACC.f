      SUBROUTINE SOLACC(W, BMAT, P, A, FV, SK)
C-----------------------------------------------------------------------
C     Purpose: add one Gauss point's contribution W B^T P to an element
C     force vector and W B^T A B to an element matrix, B the gradient
C     matrix of SOLKIN over the 5 active components (1,1), (1,2),
C     (2,1), (2,2), (3,3). Only the structural non-zeros of BMAT
C     enter (SOLKIN: column 2a-1, u_x of node a, has rows 1-2; column
C     2a, u_y, rows 3-5), in the order of the full sums, so the result
C     is the full product B^T A B exactly (skipped terms are 0) at
C     about half the operations.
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
      INTEGER IA, K, MX, MY, N
C
      DO K = 1, 5
         P5(K) = W*P(IC(K),JC(K))
         DO N = 1, 5
            A5(K,N) = W*A(IC(K),JC(K),IC(N),JC(N))
         END DO
      END DO
C     AB = A5 B, column MX = 2a-1 (u_x) from rows 1-2, MY = 2a (u_y)
C     from rows 3-5.
      DO IA = 1, 4
         MX = 2*IA - 1
         MY = 2*IA
         DO K = 1, 5
            AB(K,MX) = A5(K,1)*BMAT(1,MX) + A5(K,2)*BMAT(2,MX)
            AB(K,MY) = A5(K,3)*BMAT(3,MY) + A5(K,4)*BMAT(4,MY)
     &               + A5(K,5)*BMAT(5,MY)
         END DO
      END DO
C     FV += B^T P5 and SK += B^T AB, each term added in turn.
      DO IA = 1, 4
         MX = 2*IA - 1
         MY = 2*IA
         FV(MX) = FV(MX) + BMAT(1,MX)*P5(1) + BMAT(2,MX)*P5(2)
         FV(MY) = FV(MY) + BMAT(3,MY)*P5(3) + BMAT(4,MY)*P5(4)
     &          + BMAT(5,MY)*P5(5)
         DO N = 1, 8
            SK(MX,N) = SK(MX,N) + BMAT(1,MX)*AB(1,N)
     &               + BMAT(2,MX)*AB(2,N)
            SK(MY,N) = SK(MY,N) + BMAT(3,MY)*AB(3,N)
     &               + BMAT(4,MY)*AB(4,N) + BMAT(5,MY)*AB(5,N)
         END DO
      END DO
      RETURN
      END
