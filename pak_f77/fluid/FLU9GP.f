      SUBROUTINE FLU9GP(XE, VE, PE, IAXI, XG, WG, UG, IERR)
C-----------------------------------------------------------------------
C     Purpose: Gauss-point coordinates, integration weights and
C     interpolated fluid state of a 9-node Q2/P1disc quad (the 3x3
C     rule of FLU9Q), for error norms and integrals computed by
C     callers (sum_g WG(g) f(XG(:,g)) = int f). Point
C     g = (IG-1)*3 + JG, IG the xi index, JG the eta index.
C
C     XE(2,9)    (I)  node coordinates, SHP9Q order                  [m]
C     VE(2,9)    (I)  nodal vx, vy                                 [m/s]
C     PE(3)      (I)  pressure dofs p0, dp/dx, dp/dy (FLU9Q)
C                                                    [Pa, Pa/m, Pa/m]
C     IAXI       (I)  0 planar, 1 axisymmetric (weight r)            [-]
C     XG(2,9)    (O)  Gauss-point coordinates                        [m]
C     WG(9)      (O)  weights w det J (times r if axisymmetric)
C                                                           [m^2; m^3]
C     UG(3,9)    (O)  interpolated vx, vy, p                   [m/s, Pa]
C     IERR       (O)  0 ok; 1 det J <= 0 at a Gauss point;
C                     4 axisymmetric with r <= 0; outputs of the
C                     points not reached are zero                    [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE(2,9), VE(2,9), PE(3), XG(2,9), WG(9)
      DOUBLE PRECISION UG(3,9)
      INTEGER IAXI, IERR
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
C     Gauss points per direction (the rule of FLU9Q).
      INTEGER NG
      PARAMETER (NG = 3)
      DOUBLE PRECISION X1(3), W1(3), SN(9), DNXI(2,9), DNX(2,9), DETJ
      DOUBLE PRECISION PSI(3), RINV
      INTEGER IG, JG, K, I, IA
C
      DO K = 1, 9
         WG(K) = ZERO
         DO I = 1, 2
            XG(I,K) = ZERO
         END DO
         DO I = 1, 3
            UG(I,K) = ZERO
         END DO
      END DO
      CALL GAUSS1(NG, X1, W1, IERR)
      DO IG = 1, NG
         DO JG = 1, NG
            K = (IG - 1)*NG + JG
            CALL SHP9Q(X1(IG), X1(JG), SN, DNXI)
            CALL JAC9Q(XE, DNXI, DNX, DETJ, IERR)
            IF (IERR .NE. 0) RETURN
            CALL FLU9PB(XE, SN, XG(1,K), PSI)
            DO IA = 1, 9
               DO I = 1, 2
                  UG(I,K) = UG(I,K) + SN(IA)*VE(I,IA)
               END DO
            END DO
            UG(3,K) = PSI(1)*PE(1) + PSI(2)*PE(2) + PSI(3)*PE(3)
            WG(K) = W1(IG)*W1(JG)*DETJ
            CALL FLAXWT(IAXI, XG(2,K), WG(K), RINV, IERR)
            IF (IERR .NE. 0) THEN
               WG(K) = ZERO
               RETURN
            END IF
         END DO
      END DO
      RETURN
      END
