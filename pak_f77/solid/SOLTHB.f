      SUBROUTINE SOLTHB(XE0, UE, IMAT, IFORM, IAXI, THBAR, VOL0, IERR)
C-----------------------------------------------------------------------
C     Purpose: element average of the volumetric variable theta (J, or
C     tr E for St. Venant-Kirchhoff, see SOLVTH) over the reference
C     element, theta_bar = int theta dV0 / V0, 2x2 Gauss. For theta =
C     J this is the ratio of deformed to reference volume.
C
C     XE0(2,4)   (I)  reference node coordinates                     [m]
C     UE(2,4)    (I)  nodal displacements                            [m]
C     IMAT       (I)  material 1..3                                  [-]
C     IFORM      (I)  formulation 0..2                               [-]
C     IAXI       (I)  0 plane strain, 1 axisymmetric                 [-]
C     THBAR      (O)  theta_bar                                      [-]
C     VOL0       (O)  reference volume V0 (r-weighted if axisym.)
C                                                      [m^2; m^3/rad]
C     IERR       (O)  0 ok; 1 det J0 <= 0 or det F <= 0 at a Gauss
C                     point; 4 axisymmetric with R <= 0              [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE0(2,4), UE(2,4), THBAR, VOL0
      INTEGER IMAT, IFORM, IAXI, IERR
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      INTEGER NGK, IADDI
      PARAMETER (NGK = 2, IADDI = 1)
      DOUBLE PRECISION XG(3), WG(3), SN(4), BMAT(5,8), DV0, W
      DOUBLE PRECISION F(3,3), DETF, FINV(3,3), TH, THF(3,3)
      DOUBLE PRECISION THFF(3,3,3,3)
      INTEGER IG, JG
C
      THBAR = ZERO
      VOL0 = ZERO
      CALL GAUSS1(NGK, XG, WG, IERR)
      DO IG = 1, NGK
         DO JG = 1, NGK
            CALL SOLKIN(XE0, XG(IG), XG(JG), IAXI, SN, BMAT, DV0, IERR)
            IF (IERR .NE. 0) RETURN
            CALL SOLGRD(BMAT, UE, IADDI, F)
            CALL SOLJ3(F, DETF, FINV, IERR)
            IF (IERR .NE. 0) RETURN
            CALL SOLVTH(IMAT, IFORM, F, DETF, FINV, TH, THF, THFF)
            W = WG(IG)*WG(JG)*DV0
            THBAR = THBAR + W*TH
            VOL0 = VOL0 + W
         END DO
      END DO
      THBAR = THBAR/VOL0
      RETURN
      END
