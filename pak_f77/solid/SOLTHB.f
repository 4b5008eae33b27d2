      SUBROUTINE SOLTHB(XE0, UE, VRE, IMAT, IFORM, IAXI, THBAR, VOL0,
     &                  IERR)
C-----------------------------------------------------------------------
C     Purpose: element average of the volumetric variable theta (J, or
C     tr E for St. Venant-Kirchhoff, see SOLVTH) over the stress-free
C     volume of the element, 2x2 Gauss:
C     theta_bar = int theta(F) dV0 / V0, V0 = int dV0,
C     with the total gradient F = F_r V0 and the stress-free volume
C     element dV0 = dV_r / J0 of the stretched reference (SOL4QR; for
C     V0 = I the reference is stress-free and dV0 = dV_r). For theta
C     = J this is the ratio of deformed to stress-free volume.
C
C     XE0(2,4)   (I)  reference node coordinates                     [m]
C     UE(2,4)    (I)  nodal displacements                            [m]
C     VRE(3,3,4) (I)  reference stretch V0 at the 2x2 Gauss points
C                     (order and conditions as SOL4QR)               [-]
C     IMAT       (I)  material law, IMSVK .. IMLAST (SOLPAR.inc)     [-]
C     IFORM      (I)  formulation 0..2                               [-]
C     IAXI       (I)  0 plane strain, 1 axisymmetric                 [-]
C     THBAR      (O)  theta_bar                                      [-]
C     VOL0       (O)  stress-free volume V0 (r-weighted if axisym.)
C                                                      [m^2; m^3/rad]
C     IERR       (O)  0 ok; 1 det J0 <= 0 or det F <= 0 at a Gauss
C                     point; 3 bad stretch (SOLVCK); 4 axisymmetric
C                     with R <= 0                                    [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE0(2,4), UE(2,4), VRE(3,3,4), THBAR, VOL0
      INTEGER IMAT, IFORM, IAXI, IERR
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      INTEGER NGK, IADDI
      PARAMETER (NGK = 2, IADDI = 1)
      DOUBLE PRECISION XG(3), WG(3), SN(4), BMAT(5,8), DV0, W
      DOUBLE PRECISION FR(3,3), F(3,3), DETF, FINV(3,3), TH, THF(3,3)
      DOUBLE PRECISION THFF(3,3,3,3), DETV
      INTEGER IG, JG, IGP
C
      THBAR = ZERO
      VOL0 = ZERO
      CALL GAUSS1(NGK, XG, WG, IERR)
      IGP = 0
      DO IG = 1, NGK
         DO JG = 1, NGK
            IGP = IGP + 1
            CALL SOLVCK(VRE(1,1,IGP), DETV, IERR)
            IF (IERR .NE. 0) RETURN
            CALL SOLKIN(XE0, XG(IG), XG(JG), IAXI, SN, BMAT, DV0, IERR)
            IF (IERR .NE. 0) RETURN
            CALL SOLGRD(BMAT, UE, IADDI, FR)
            CALL SOLFRV(FR, VRE(1,1,IGP), F)
            CALL SOLJ3(F, DETF, FINV, IERR)
            IF (IERR .NE. 0) RETURN
            CALL SOLVTH(IMAT, IFORM, F, DETF, FINV, TH, THF, THFF)
            W = WG(IG)*WG(JG)*DV0/DETV
            THBAR = THBAR + W*TH
            VOL0 = VOL0 + W
         END DO
      END DO
      THBAR = THBAR/VOL0
      RETURN
      END
