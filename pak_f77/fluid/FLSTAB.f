      SUBROUTINE FLSTAB(W, RHO, ICONV, TAUM, DTAU, RM, DRM, SN, DNX,
     &                  VG, SKE, RE)
C-----------------------------------------------------------------------
C     Purpose: add the PSPG term (always) and the SUPG term (when
C     ICONV = 1) at one Gauss point, with their exact tangent, to the
C     element arrays of the 4-node fluid quad:
C       R_a,p += int TAUM grad N_a . R_M
C       R_a,i += int rho TAUM (a . grad N_a) R_M,i       (SUPG)
C     with a = v - w the velocity relative to the mesh (w = 0 on a
C     fixed mesh). The tangent includes dTAUM/dU and d(a . grad N_a)/dU
C     (= N_b grad N_a, w does not depend on U).
C
C     W          (I)  integration weight (w det J, times r if axi)
C                                                           [m^2 or m^3]
C     RHO        (I)  density                                   [kg/m^3]
C     ICONV      (I)  0 Stokes (no SUPG), 1 Navier-Stokes            [-]
C     TAUM       (I)  stabilisation parameter (FLTAU)         [s m^3/kg]
C     DTAU(12)   (I)  dTAUM/dUE, node-major (vx, vy, p)              [*]
C     RM(2)      (I)  strong momentum residual (FLRMOM)          [N/m^3]
C     DRM(2,12)  (I)  dRM/dUE                                        [*]
C     SN(4)      (I)  shape functions                                [-]
C     DNX(2,4)   (I)  dN/dx, dN/dy                                 [1/m]
C     VG(2)      (I)  convective velocity of SUPG, v - w           [m/s]
C     SKE(12,12) (IO) element tangent, contributions added           [*]
C     RE(12)     (IO) element residual, contributions added          [*]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INTEGER ICONV
      DOUBLE PRECISION W, RHO, TAUM, DTAU(12), RM(2), DRM(2,12), SN(4)
      DOUBLE PRECISION DNX(2,4), VG(2), SKE(12,12), RE(12)
      DOUBLE PRECISION GNR, VDN, RT
      INTEGER I, J, IA, IB, JA, JB, K
C
      DO IA = 1, 4
         JA = 3*(IA - 1)
C        PSPG
         GNR = DNX(1,IA)*RM(1) + DNX(2,IA)*RM(2)
         RE(JA+3) = RE(JA+3) + W*TAUM*GNR
         DO K = 1, 12
            SKE(JA+3,K) = SKE(JA+3,K) + W*(TAUM*(DNX(1,IA)*DRM(1,K)
     &                  + DNX(2,IA)*DRM(2,K)) + GNR*DTAU(K))
         END DO
C        SUPG
         IF (ICONV .EQ. 1) THEN
            VDN = VG(1)*DNX(1,IA) + VG(2)*DNX(2,IA)
            RT = W*RHO
            DO I = 1, 2
               RE(JA+I) = RE(JA+I) + RT*TAUM*VDN*RM(I)
               DO K = 1, 12
                  SKE(JA+I,K) = SKE(JA+I,K) + RT*(TAUM*VDN*DRM(I,K)
     &                        + VDN*RM(I)*DTAU(K))
               END DO
               DO IB = 1, 4
                  JB = 3*(IB - 1)
                  DO J = 1, 2
                     SKE(JA+I,JB+J) = SKE(JA+I,JB+J)
     &                              + RT*TAUM*RM(I)*SN(IB)*DNX(J,IA)
                  END DO
               END DO
            END DO
         END IF
      END DO
      RETURN
      END
