      SUBROUTINE FLU4GP(XE, UE, IAXI, NGP, XG, WG, UG, IERR)
C-----------------------------------------------------------------------
C     Purpose: Gauss-point coordinates, integration weights and
C     interpolated fluid state of a 4-node quad, for error norms and
C     integrals computed by callers (sum_g WG(g) f(XG(:,g)) = int f).
C     Point g = (IG-1)*NGP + JG, IG the xi index, JG the eta index.
C
C     XE(2,4)    (I)  node coordinates, counter-clockwise            [m]
C     UE(3,4)    (I)  nodal vx, vy, p                          [m/s, Pa]
C     IAXI       (I)  0 planar, 1 axisymmetric (weight r)            [-]
C     NGP        (I)  Gauss points per direction, 2 or 3             [-]
C     XG(2,9)    (O)  Gauss-point coordinates, NGP**2 used           [m]
C     WG(9)      (O)  weights w det J (times r if axisymmetric)
C                                                             [m^2; m^3]
C     UG(3,9)    (O)  interpolated vx, vy, p                   [m/s, Pa]
C     IERR      (O) 0 ok; 1 det J <= 0 at a Gauss point; 2 NGP not
C                   2 or 3; 4 axisymmetric with r <= 0             [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE(2,4), UE(3,4), XG(2,9), WG(9), UG(3,9)
      INTEGER IAXI, NGP, IERR
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      INTEGER IAXSYM, NGMIN, NGMAX
      PARAMETER (IAXSYM = 1, NGMIN = 2, NGMAX = 3)
      DOUBLE PRECISION X1(3), W1(3), SN(4), DNXI(2,4), D2NXI(3,4)
      DOUBLE PRECISION DNX(2,4), D2NX(3,4), DETJ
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
      IERR = 0
      IF (NGP .LT. NGMIN .OR. NGP .GT. NGMAX) THEN
         IERR = 2
         RETURN
      END IF
      CALL GAUSS1(NGP, X1, W1, IERR)
      DO IG = 1, NGP
         DO JG = 1, NGP
            K = (IG - 1)*NGP + JG
            CALL SHP4Q(X1(IG), X1(JG), SN, DNXI, D2NXI)
            CALL JAC4Q(XE, DNXI, D2NXI, DNX, D2NX, DETJ, IERR)
            IF (IERR .NE. 0) RETURN
            DO IA = 1, 4
               DO I = 1, 2
                  XG(I,K) = XG(I,K) + SN(IA)*XE(I,IA)
               END DO
               DO I = 1, 3
                  UG(I,K) = UG(I,K) + SN(IA)*UE(I,IA)
               END DO
            END DO
            WG(K) = W1(IG)*W1(JG)*DETJ
            IF (IAXI .EQ. IAXSYM) THEN
               IF (XG(2,K) .LE. ZERO) THEN
                  IERR = 4
                  RETURN
               END IF
               WG(K) = WG(K)*XG(2,K)
            END IF
         END DO
      END DO
      RETURN
      END
