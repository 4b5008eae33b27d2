      SUBROUTINE SOLBTV(W, BMAT, T, GV)
C-----------------------------------------------------------------------
C     Purpose: add W B^T T to an element vector, T a tensor on the
C     gradient components (e.g. dtheta/dF: then GV accumulates
C     d(int theta dV0)/dUE).
C
C     W          (I)  Gauss weight times dV0                 [m^2; m^3]
C     BMAT(5,8)  (I)  gradient matrix from SOLKIN                  [1/m]
C     T(3,3)     (I)  tensor conjugate to the gradient               [*]
C     GV(8)      (IO) element vector                              [*m^2]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION W, BMAT(5,8), T(3,3), GV(8)
      INTEGER IC(5), JC(5)
      PARAMETER (IC = (/1, 1, 2, 2, 3/), JC = (/1, 2, 1, 2, 3/))
      INTEGER K, M
C
      DO M = 1, 8
         DO K = 1, 5
            GV(M) = GV(M) + W*BMAT(K,M)*T(IC(K),JC(K))
         END DO
      END DO
      RETURN
      END
