      SUBROUTINE SOL4ST(XE0, UE, VE, PE, PRM, IOPT, SIG, DETF, IERR)
C-----------------------------------------------------------------------
C     Purpose: Cauchy stress and det F at the centre of a 4-node solid
C     quad (post-processing), sigma = P F^T / J with the stress of the
C     element's formulation (mean dilatation: volumetric part from the
C     element average theta_bar; incompressible: + PE I).
C
C     XE0(2,4)   (I)  reference node coordinates                     [m]
C     UE(2,4)    (I)  nodal displacements                            [m]
C     VE(2,4)    (I)  nodal velocities (Kelvin-Voigt only)         [m/s]
C     PE         (I)  element pressure multiplier (IOPT(3) = 2)     [Pa]
C     PRM(8)     (I)  material parameters, as SOL4Q                  [*]
C     IOPT(8)    (I)  options, as SOL4Q                              [-]
C     SIG(4)     (O)  Cauchy stress xx, yy, xy, zz (zz: out-of-plane
C                     in plane strain, hoop in axisymmetry)         [Pa]
C     DETF       (O)  det F at the centre                            [-]
C     IERR       (O)  as SOL4Q; SIG and DETF zero on error           [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE0(2,4), UE(2,4), VE(2,4), PE, PRM(8), SIG(4)
      DOUBLE PRECISION DETF
      INTEGER IOPT(8), IERR
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      INTEGER IFMEAN
      PARAMETER (IFMEAN = 1)
      DOUBLE PRECISION AMU, ABULK, THBAR, VOL0, SN(4), BMAT(5,8), DV0
      DOUBLE PRECISION F(3,3), FDOT(3,3), P(3,3), A(3,3,3,3)
      DOUBLE PRECISION AVV(3,3,3,3), THF(3,3), CS(3,3)
      INTEGER I, J, M
C
      DO I = 1, 4
         SIG(I) = ZERO
      END DO
      DETF = ZERO
      CALL SOL4CK(PRM, IOPT, IERR)
      IF (IERR .NE. 0) RETURN
      CALL SOLMOD(PRM, IOPT, AMU, ABULK)
      THBAR = ZERO
      IF (IOPT(3) .EQ. IFMEAN) THEN
         CALL SOLTHB(XE0, UE, IOPT(1), IOPT(3), IOPT(2), THBAR, VOL0,
     &               IERR)
         IF (IERR .NE. 0) RETURN
      END IF
      CALL SOLKIN(XE0, ZERO, ZERO, IOPT(2), SN, BMAT, DV0, IERR)
      IF (IERR .NE. 0) RETURN
      CALL SOLGRD(BMAT, UE, 1, F)
      CALL SOLGRD(BMAT, VE, 0, FDOT)
      CALL SOLGPS(IOPT(1), IOPT(3), AMU, ABULK, PRM(4), F, FDOT, THBAR,
     &            PE, P, A, AVV, THF, DETF, IERR)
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
