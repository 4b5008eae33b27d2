      SUBROUTINE SOL4GX(XE0, IAXI, XGP, WGP, IERR)
C-----------------------------------------------------------------------
C     Purpose: positions and volume weights of the four 2x2 Gauss
C     points of the 4-node solid quad in SOL4QR's order (point I =
C     2(IG-1) + JG at xi = XG(IG), eta = XG(JG), GAUSS1), the points
C     where SOL4QR reads its reference stretches VRE.
C
C     XE0(2,4)   (I)  node coordinates (axisymmetric: x axial, y = R
C                     radial)                                        [m]
C     IAXI       (I)  0 plane strain, 1 axisymmetric                 [-]
C     XGP(2,4)   (O)  the points                                     [m]
C     WGP(4)     (O)  Gauss weight times the volume element dV0
C                     (SOLKIN: det J, times R if axisymmetric) [m^2; m^3]
C     IERR       (O)  0 ok; 1 det J <= 0 at a point; 4 axisymmetric
C                     with R <= 0 at a point (SOLKIN); XGP, WGP are
C                     then undefined                                 [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE0(2,4), XGP(2,4), WGP(4)
      INTEGER IAXI, IERR
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      INTEGER NGK
      PARAMETER (NGK = 2)
      DOUBLE PRECISION XG(3), WG(3), SN(4), BMAT(5,8), DV0
      INTEGER IG, JG, IGP, IA, I
C
      CALL GAUSS1(NGK, XG, WG, IERR)
      DO IG = 1, NGK
         DO JG = 1, NGK
            IGP = NGK*(IG - 1) + JG
            CALL SOLKIN(XE0, XG(IG), XG(JG), IAXI, SN, BMAT, DV0, IERR)
            IF (IERR .NE. 0) RETURN
            DO I = 1, 2
               XGP(I,IGP) = ZERO
               DO IA = 1, 4
                  XGP(I,IGP) = XGP(I,IGP) + XE0(I,IA)*SN(IA)
               END DO
            END DO
            WGP(IGP) = WG(IG)*WG(JG)*DV0
         END DO
      END DO
      RETURN
      END
