      SUBROUTINE SOL4QR(XE0, UE, VE, PE, PRM, IOPT, VRE, FINT, SKU, SKV,
     &                  SM, FB, GVOL, CVOL, IERR)
C-----------------------------------------------------------------------
C     Purpose: the 4-node total-Lagrangian solid quad SOL4Q on a
C     pre-stretched reference configuration: the reference XE0 is not
C     stress-free but carries, at each 2x2 Gauss point, the given
C     symmetric positive definite stretch V0 (the left stretch of the
C     map from the stress-free state to XE0; isotropic materials need
C     no rotation). Used after a remesh: new nodes = old current
C     positions, V0 = the old deformation carried to the new Gauss
C     points. SOL4Q is this routine with V0 = I. Pure: no I/O.
C     Theory: docs/theory.md, section "Solid element".
C
C     At a Gauss point F_r = dx/dX_r and dF_r/dt as in SOL4Q (with the
C     hoop term in axisymmetry); total gradient from the stress-free
C     state F = F_r V0, dF/dt = dF_r/dt V0, J0 = det V0, J = J_r J0.
C     Energy per unit reference volume W_r(F_r) = W(F_r V0)/J0, so
C       P_r = (1/J0) P(F) V0^T,
C       dP_r(iJ)/dF_r(kL) = (1/J0) sum_MN A(iM,kN)(F) V0(J,M) V0(L,N),
C     likewise dP_r/dFdot_r from dP/dFdot and dtheta/dF_r from
C     dtheta/dF; P, A, ... from SOLGPS at the total F (unchanged
C     material routines). Implementation: SOLPRS forms P V0^T etc.;
C     the factor 1/J0 goes into the Gauss weight, W = w dV_r/J0 =
C     w dV0 (stress-free volume element). Hence:
C     - mean dilatation: theta_bar = int theta(F) dV0 / int dV0 over
C       the stress-free volume (SOLTHB with VRE), energy
C       V0 U(theta_bar) with V0 = int dV0;
C     - incompressible: CVOL = int (J - 1) dV0 = int (J_r - 1/J0)
C       dV_r, the volume change from the stress-free state (for any
C       J0; a remesh of an incompressible body has J0 = 1);
C     - mass and body force: density rho_r = rho0/J0 per unit
C       reference volume, taken element-constant, rho_r = rho0
C       int dV0 / int dV_r (2x2 Gauss; = rho0/J0 for uniform J0),
C       so the element mass is conserved exactly; SOL4MS with it.
C     Gauss points and V0 (I = 1..4): IG outer, JG inner, I = 2(IG-1)
C     + JG, xi = XG(IG), eta = XG(JG), XG = -1/sqrt 3, +1/sqrt 3.
C
C     XE0(2,4)   (I)  reference node coordinates (counter-clockwise;
C                     axisymmetric: x axial, y = R radial)           [m]
C     UE(2,4)    (I)  nodal displacements from XE0                   [m]
C     VE(2,4)    (I)  nodal velocities, as SOL4Q                   [m/s]
C     PE         (I)  element pressure multiplier, as SOL4Q         [Pa]
C     PRM(8)     (I)  material parameters, as SOL4Q; rho0 is the
C                     density of the stress-free state               [*]
C     IOPT(8)    (I)  options, as SOL4Q                              [-]
C     VRE(3,3,4) (I)  reference stretch V0 at each Gauss point:
C                     symmetric (exactly), positive definite, (3,3)
C                     the hoop (axisymmetric) or out-of-plane stretch,
C                     (1,3), (2,3), (3,1), (3,2) zero (SOLVCK)       [-]
C     FINT(8)    (O)  internal nodal forces, as SOL4Q  [N/m; N/rad]
C     SKU(8,8)   (O)  dFINT/dUE, exact          [N/m^2; N/(m rad)]
C     SKV(8,8)   (O)  dFINT/dVE         [N s/m^2; N s/(m rad)]
C     SM(8,8)    (O)  consistent mass int rho_r N_a N_b dV_r (x I2)
C                                                    [kg/m; kg/rad]
C     FB(8)      (O)  body-force load int rho_r N_a b dV_r
C                                                     [N/m; N/rad]
C     GVOL(8)    (O)  IOPT(3) = 2: dCVOL/dUE = dFINT/dPE; else 0
C                                                      [m; m^2/rad]
C     CVOL       (O)  IOPT(3) = 2: int (J - 1) dV0 over the
C                     stress-free volume; else 0       [m^2; m^3/rad]
C     IERR       (O)  as SOL4Q (0 ok, 1 inverted, 2 bad IOPT, 3 bad
C                     PRM, 4 R <= 0), and 3 also for a bad VRE. All
C                     outputs are zero when IERR /= 0.              [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INCLUDE 'SOLPAR.inc'
      DOUBLE PRECISION XE0(2,4), UE(2,4), VE(2,4), PE, PRM(NSPRM)
      DOUBLE PRECISION VRE(3,3,4)
      DOUBLE PRECISION FINT(8), SKU(8,8), SKV(8,8), SM(8,8), FB(8)
      DOUBLE PRECISION GVOL(8), CVOL
      INTEGER IOPT(NSOPT), IERR
      DOUBLE PRECISION ZERO, ONE
      PARAMETER (ZERO = 0.0D0, ONE = 1.0D0)
      INTEGER NGK, NGP
      PARAMETER (NGK = 2, NGP = 4)
      DOUBLE PRECISION AMU, ABULK, ETA, THBAR, VOL0, U1, U2
      DOUBLE PRECISION XG(3), WG(3), SN(4), BMAT(5,8), DV0, W
      DOUBLE PRECISION FR(3,3), FDR(3,3), F(3,3), FDOT(3,3), P(3,3)
      DOUBLE PRECISION A(3,3,3,3), AVV(3,3,3,3), THF(3,3), DETF
      DOUBLE PRECISION PR(3,3), AR(3,3,3,3), AVVR(3,3,3,3), THFR(3,3)
      DOUBLE PRECISION GV(8), FSCR(8), ZP(3,3), DETV(4), VOLS, VOLR
      DOUBLE PRECISION PRMR(NSPRM)
      INTEGER IMAT, IAXI, IFORM, IG, JG, IGP, M, N, I, J
C
      CALL SOL4ZR(FINT, SKU, SKV, SM, FB, GVOL, CVOL)
      CALL SOL4CK(PRM, IOPT, IERR)
      IF (IERR .NE. 0) RETURN
      DO IGP = 1, NGP
         CALL SOLVCK(VRE(1,1,IGP), DETV(IGP), IERR)
         IF (IERR .NE. 0) RETURN
      END DO
      IMAT = IOPT(IOMAT)
      IAXI = IOPT(IOGEO)
      IFORM = IOPT(IOFRM)
      ETA = PRM(IPETA)
      CALL SOLMOD(PRM, IOPT, AMU, ABULK)
      THBAR = ZERO
      VOL0 = ZERO
      IF (IFORM .EQ. IFMEAN) THEN
         CALL SOLTHB(XE0, UE, VRE, IMAT, IFORM, IAXI, THBAR, VOL0,
     &               IERR)
         IF (IERR .NE. 0) GOTO 900
      END IF
      DO M = 1, 8
         GV(M) = ZERO
         FSCR(M) = ZERO
      END DO
      DO J = 1, 3
         DO I = 1, 3
            ZP(I,J) = ZERO
         END DO
      END DO
      VOLS = ZERO
      VOLR = ZERO
      CALL GAUSS1(NGK, XG, WG, IERR)
      IGP = 0
      DO IG = 1, NGK
         DO JG = 1, NGK
            IGP = IGP + 1
            CALL SOLKIN(XE0, XG(IG), XG(JG), IAXI, SN, BMAT, DV0, IERR)
            IF (IERR .NE. 0) GOTO 900
            CALL SOLGRD(BMAT, UE, 1, FR)
            CALL SOLGRD(BMAT, VE, 0, FDR)
            CALL SOLFRV(FR, VRE(1,1,IGP), F)
            CALL SOLFRV(FDR, VRE(1,1,IGP), FDOT)
            CALL SOLGPS(IMAT, IFORM, AMU, ABULK, ETA, PRM(IPLAW), F,
     &                  FDOT, THBAR, PE, P, A, AVV, THF, DETF, IERR)
            IF (IERR .NE. 0) GOTO 900
            CALL SOLPRS(VRE(1,1,IGP), P, A, PR, AR)
            CALL SOLPRS(VRE(1,1,IGP), THF, AVV, THFR, AVVR)
C           Weight on the stress-free volume: w dV_r / J0.
            W = WG(IG)*WG(JG)*DV0/DETV(IGP)
            CALL SOLACC(W, BMAT, PR, AR, FINT, SKU)
            CALL SOLACC(W, BMAT, ZP, AVVR, FSCR, SKV)
            CALL SOLBTV(W, BMAT, THFR, GV)
            CVOL = CVOL + W*(DETF - ONE)
            VOLS = VOLS + W
            VOLR = VOLR + WG(IG)*WG(JG)*DV0
         END DO
      END DO
      IF (IFORM .EQ. IFMEAN) THEN
C        Volumetric energy V0 U(theta_bar): its Hessian adds
C        U''(theta_bar)/V0 g g^T, g = d(int theta dV0)/dUE.
         CALL SOLUVO(IMAT, ABULK, THBAR, U1, U2)
         DO N = 1, 8
            DO M = 1, 8
               SKU(M,N) = SKU(M,N) + U2/VOL0*GV(M)*GV(N)
            END DO
         END DO
      END IF
      IF (IFORM .EQ. IFINC) THEN
         DO M = 1, 8
            GVOL(M) = GV(M)
         END DO
      ELSE
         CVOL = ZERO
      END IF
C     Element-constant density per unit reference volume (mass of the
C     stress-free element / reference volume); rho0 exactly if V0 = I.
      DO M = 1, NSPRM
         PRMR(M) = PRM(M)
      END DO
      PRMR(IPRHO) = PRM(IPRHO)*(VOLS/VOLR)
      CALL SOL4MS(XE0, PRMR, IAXI, SM, FB, IERR)
      IF (IERR .NE. 0) GOTO 900
      RETURN
C
C     Error exit: no partial results.
  900 CONTINUE
      CALL SOL4ZR(FINT, SKU, SKV, SM, FB, GVOL, CVOL)
      RETURN
      END
