      SUBROUTINE SOL4SR(XE0, UE, VE, PE, PRM, IOPT, VRE, SIG, DETF,
     &                  IERR)
C-----------------------------------------------------------------------
C     Purpose: Cauchy stress and det F at the centre of a 4-node solid
C     quad on a pre-stretched reference (post-processing; the stress
C     output of SOL4QR): sigma = P(F) F^T / det F with the total
C     gradient F = F_r V0 from the stress-free state, the stress of
C     the element's formulation (mean dilatation: volumetric part
C     from theta_bar over the stress-free volume, SOLTHB;
C     incompressible: + PE I). V0 at the centre is the bilinear
C     interpolant of the four Gauss-point stretches there, i.e. their
C     mean (symmetric positive definite when they are). sigma does
C     not depend on the choice of reference: P_r F_r^T / J_r = P F^T
C     / J. SOL4ST is this routine with V0 = I.
C
C     XE0(2,4)   (I)  reference node coordinates                     [m]
C     UE(2,4)    (I)  nodal displacements from XE0                   [m]
C     VE(2,4)    (I)  nodal velocities (Kelvin-Voigt only)         [m/s]
C     PE         (I)  element pressure multiplier (IOPT(3) = 2)     [Pa]
C     PRM(8)     (I)  material parameters, as SOL4Q                  [*]
C     IOPT(8)    (I)  options, as SOL4Q                              [-]
C     VRE(3,3,4) (I)  reference stretch V0 at the Gauss points, as
C                     SOL4QR                                         [-]
C     SIG(4)     (O)  Cauchy stress xx, yy, xy, zz (zz: out-of-plane
C                     in plane strain, hoop in axisymmetry)         [Pa]
C     DETF       (O)  det F at the centre, F the total gradient from
C                     the stress-free state                          [-]
C     IERR       (O)  as SOL4QR; SIG and DETF zero on error          [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INCLUDE 'SOLPAR.inc'
      DOUBLE PRECISION XE0(2,4), UE(2,4), VE(2,4), PE, PRM(NSPRM)
      DOUBLE PRECISION VRE(3,3,4), SIG(4), DETF
      INTEGER IOPT(NSOPT), IERR
      DOUBLE PRECISION ZERO, QUART
      PARAMETER (ZERO = 0.0D0, QUART = 0.25D0)
      INTEGER NGP
      PARAMETER (NGP = 4)
      DOUBLE PRECISION AMU, ABULK, THBAR, VOL0, SN(4), BMAT(5,8), DV0
      DOUBLE PRECISION FR(3,3), FDR(3,3), F(3,3), FDOT(3,3), P(3,3)
      DOUBLE PRECISION A(3,3,3,3), AVV(3,3,3,3), THF(3,3), CS(3,3)
      DOUBLE PRECISION VC(3,3), DETV
      INTEGER I, J, M, IGP
C
      DO I = 1, 4
         SIG(I) = ZERO
      END DO
      DETF = ZERO
      CALL SOL4CK(PRM, IOPT, IERR)
      IF (IERR .NE. 0) RETURN
      DO J = 1, 3
         DO I = 1, 3
            VC(I,J) = ZERO
         END DO
      END DO
      DO IGP = 1, NGP
         CALL SOLVCK(VRE(1,1,IGP), DETV, IERR)
         IF (IERR .NE. 0) RETURN
         DO J = 1, 3
            DO I = 1, 3
               VC(I,J) = VC(I,J) + VRE(I,J,IGP)
            END DO
         END DO
      END DO
      DO J = 1, 3
         DO I = 1, 3
            VC(I,J) = QUART*VC(I,J)
         END DO
      END DO
      CALL SOLMOD(PRM, IOPT, AMU, ABULK)
      THBAR = ZERO
      IF (IOPT(IOFRM) .EQ. IFMEAN) THEN
         CALL SOLTHB(XE0, UE, VRE, IOPT(IOMAT), IOPT(IOFRM),
     &               IOPT(IOGEO), THBAR, VOL0, IERR)
         IF (IERR .NE. 0) RETURN
      END IF
      CALL SOLKIN(XE0, ZERO, ZERO, IOPT(IOGEO), SN, BMAT, DV0, IERR)
      IF (IERR .NE. 0) RETURN
      CALL SOLGRD(BMAT, UE, 1, FR)
      CALL SOLGRD(BMAT, VE, 0, FDR)
      CALL SOLFRV(FR, VC, F)
      CALL SOLFRV(FDR, VC, FDOT)
      CALL SOLGPS(IOPT(IOMAT), IOPT(IOFRM), AMU, ABULK, PRM(IPETA),
     &            PRM(IPLAW), F, FDOT, THBAR, PE, P, A, AVV, THF, DETF,
     &            IERR)
      IF (IERR .NE. 0) THEN
         DETF = ZERO
         RETURN
      END IF
      DO J = 1, 3
         DO I = 1, 3
            CS(I,J) = ZERO
            DO M = 1, 3
               CS(I,J) = CS(I,J) + P(I,M)*F(J,M)
            END DO
            CS(I,J) = CS(I,J)/DETF
         END DO
      END DO
      SIG(1) = CS(1,1)
      SIG(2) = CS(2,2)
      SIG(3) = CS(1,2)
      SIG(4) = CS(3,3)
      RETURN
      END
