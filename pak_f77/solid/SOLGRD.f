      SUBROUTINE SOLGRD(BMAT, UE, IADDI, F)
C-----------------------------------------------------------------------
C     Purpose: 3x3 deformation gradient (IADDI = 1: F = I + grad u) or
C     its rate (IADDI = 0: dF/dt = grad v) at a point from the nodal
C     field and the gradient matrix of SOLKIN. The entries (1,3),
C     (2,3), (3,1), (3,2) are zero.
C
C     BMAT(5,8)  (I)  gradient matrix from SOLKIN                  [1/m]
C     UE(2,4)    (I)  nodal displacements [m] or velocities [m/s]
C     IADDI      (I)  1 add the identity (F), 0 do not (rate)        [-]
C     F(3,3)     (O)  F [-] or dF/dt [1/s]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION BMAT(5,8), UE(2,4), F(3,3)
      INTEGER IADDI
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
C     Row and column of the 5 active components.
      INTEGER IC(5), JC(5)
      PARAMETER (IC = (/1, 1, 2, 2, 3/), JC = (/1, 2, 1, 2, 3/))
      DOUBLE PRECISION G
      INTEGER I, J, K, IA, ID
C
      DO J = 1, 3
         DO I = 1, 3
            F(I,J) = ZERO
         END DO
      END DO
      DO K = 1, 5
         G = ZERO
         DO IA = 1, 4
            DO ID = 1, 2
               G = G + BMAT(K,2*IA-2+ID)*UE(ID,IA)
            END DO
         END DO
         F(IC(K),JC(K)) = G
      END DO
      DO I = 1, 3
         F(I,I) = F(I,I) + DBLE(IADDI)
      END DO
      RETURN
      END
