      SUBROUTINE SOLVTH(IMAT, IFORM, F, DETF, FINV, TH, THF, THFF)
C-----------------------------------------------------------------------
C     Purpose: the volumetric variable theta of the material at a point
C     and its first and second derivatives with respect to F.
C     theta = J for all laws but SVK and for the
C     incompressible formulation (IFORM = 2, constraint J = 1);
C     theta = tr E = (F:F - 3)/2 for St. Venant-Kirchhoff otherwise.
C     dJ/dF(i,J) = J G_Ji, d2J/dF(i,J)dF(k,L) = J (G_Ji G_Lk
C     - G_Jk G_Li); d trE/dF = F, d2 trE/dF dF = delta_ik delta_JL.
C
C     IMAT       (I)  material law, IMSVK .. IMLAST (SOLPAR.inc)     [-]
C     IFORM      (I)  0 displacement, 1 mean dilatation,
C                     2 incompressible                               [-]
C     F(3,3)     (I)  deformation gradient                           [-]
C     DETF       (I)  J = det F (> 0)                                [-]
C     FINV(3,3)  (I)  G = F^-1                                       [-]
C     TH         (O)  theta                                          [-]
C     THF(3,3)   (O)  d theta/dF(i,J)                                [-]
C     THFF(3,3,3,3) (O) d2 theta/dF(i,J)dF(k,L)                      [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INCLUDE 'SOLPAR.inc'
      INTEGER IMAT, IFORM
      DOUBLE PRECISION F(3,3), DETF, FINV(3,3), TH, THF(3,3)
      DOUBLE PRECISION THFF(3,3,3,3)
      DOUBLE PRECISION ZERO, ONE, HALF, THREE
      PARAMETER (ZERO = 0.0D0, ONE = 1.0D0, HALF = 0.5D0)
      PARAMETER (THREE = 3.0D0)
      INTEGER I, J, K, L
C
      IF (IMAT .EQ. IMSVK .AND. IFORM .NE. IFINC) THEN
         TH = -THREE
         DO J = 1, 3
            DO I = 1, 3
               TH = TH + F(I,J)**2
               THF(I,J) = F(I,J)
            END DO
         END DO
         TH = HALF*TH
         DO L = 1, 3
            DO K = 1, 3
               DO J = 1, 3
                  DO I = 1, 3
                     THFF(I,J,K,L) = ZERO
                  END DO
               END DO
               THFF(K,L,K,L) = ONE
            END DO
         END DO
      ELSE
         TH = DETF
         DO J = 1, 3
            DO I = 1, 3
               THF(I,J) = DETF*FINV(J,I)
            END DO
         END DO
         DO L = 1, 3
            DO K = 1, 3
               DO J = 1, 3
                  DO I = 1, 3
                     THFF(I,J,K,L) = DETF*(FINV(J,I)*FINV(L,K)
     &                                   - FINV(J,K)*FINV(L,I))
                  END DO
               END DO
            END DO
         END DO
      END IF
      RETURN
      END
