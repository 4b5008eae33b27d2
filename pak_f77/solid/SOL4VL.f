      SUBROUTINE SOL4VL(XE0, UE, IAXI, VOL0, VOL, IERR)
C-----------------------------------------------------------------------
C     Purpose: reference and deformed volume of a 4-node solid quad,
C     VOL0 = int dV0, VOL = int J dV0 (area in plane strain, r-weighted
C     area int r dA in axisymmetry: multiply by 2 pi for the volume).
C     2x2 Gauss is exact for both on any quad.
C
C     XE0(2,4)   (I)  reference node coordinates                     [m]
C     UE(2,4)    (I)  nodal displacements                            [m]
C     IAXI       (I)  0 plane strain, 1 axisymmetric                 [-]
C     VOL0       (O)  reference volume                 [m^2; m^3/rad]
C     VOL        (O)  deformed volume                  [m^2; m^3/rad]
C     IERR       (O)  0 ok; 1 det J0 <= 0 or det F <= 0 at a Gauss
C                     point; 4 axisymmetric with R <= 0              [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE0(2,4), UE(2,4), VOL0, VOL
      INTEGER IAXI, IERR
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      INTEGER NGK, IADDI
      PARAMETER (NGK = 2, IADDI = 1)
      DOUBLE PRECISION XG(3), WG(3), SN(4), BMAT(5,8), DV0, W
      DOUBLE PRECISION F(3,3), DETF, FINV(3,3)
      INTEGER IG, JG
C
      VOL0 = ZERO
      VOL = ZERO
      CALL GAUSS1(NGK, XG, WG, IERR)
      DO IG = 1, NGK
         DO JG = 1, NGK
            CALL SOLKIN(XE0, XG(IG), XG(JG), IAXI, SN, BMAT, DV0, IERR)
            IF (IERR .NE. 0) RETURN
            CALL SOLGRD(BMAT, UE, IADDI, F)
            CALL SOLJ3(F, DETF, FINV, IERR)
            IF (IERR .NE. 0) RETURN
            W = WG(IG)*WG(JG)*DV0
            VOL0 = VOL0 + W
            VOL = VOL + W*DETF
         END DO
      END DO
      RETURN
      END
