      SUBROUTINE SOL4MS(XE0, PRM, IAXI, SM, FB, IERR)
C-----------------------------------------------------------------------
C     Purpose: consistent mass matrix and body-force load of the 4-node
C     solid quad on the reference configuration (3x3 Gauss, exact for
C     rho0 N_a N_b R det J0 on any quad):
C     SM(2a-2+i, 2b-2+i) = int rho0 N_a N_b dV0,
C     FB(2a-2+i) = int rho0 N_a b_i dV0.
C
C     XE0(2,4)   (I)  reference node coordinates                     [m]
C     PRM(8)     (I)  1 rho0 [kg/m^3], 5..6 body force per unit mass
C                     bx, by [m/s^2] (see SOL4Q)
C     IAXI       (I)  0 plane strain, 1 axisymmetric (weight R)      [-]
C     SM(8,8)    (O)  mass matrix                      [kg/m; kg/rad]
C     FB(8)      (O)  body-force load                     [N/m; N/rad]
C     IERR       (O)  0 ok; 1 det J0 <= 0; 4 axisymmetric R <= 0     [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INCLUDE 'SOLPAR.inc'
      DOUBLE PRECISION XE0(2,4), PRM(NSPRM), SM(8,8), FB(8)
      INTEGER IAXI, IERR
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      INTEGER NGM
      PARAMETER (NGM = 3)
      DOUBLE PRECISION XG(3), WG(3), SN(4), BMAT(5,8), DV0, WR
      INTEGER IG, JG, IA, IB, ID
C
      DO IB = 1, 8
         FB(IB) = ZERO
         DO IA = 1, 8
            SM(IA,IB) = ZERO
         END DO
      END DO
      CALL GAUSS1(NGM, XG, WG, IERR)
      DO IG = 1, NGM
         DO JG = 1, NGM
            CALL SOLKIN(XE0, XG(IG), XG(JG), IAXI, SN, BMAT, DV0, IERR)
            IF (IERR .NE. 0) RETURN
            WR = WG(IG)*WG(JG)*DV0*PRM(IPRHO)
            DO IA = 1, 4
               DO ID = 1, 2
                  FB(2*IA-2+ID) = FB(2*IA-2+ID)
     &                          + WR*SN(IA)*PRM(IPBX-1+ID)
                  DO IB = 1, 4
                     SM(2*IA-2+ID,2*IB-2+ID) = SM(2*IA-2+ID,2*IB-2+ID)
     &                                      + WR*SN(IA)*SN(IB)
                  END DO
               END DO
            END DO
         END DO
      END DO
      RETURN
      END
