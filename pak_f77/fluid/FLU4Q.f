      SUBROUTINE FLU4Q(XE, UE, VOLD, WE, BF, PRM, IOPT, SKE, RE, IERR)
C-----------------------------------------------------------------------
C     Purpose: residual and exact tangent of the 4-node quadrilateral
C     fluid element (equal-order v-p, PSPG/SUPG-stabilised Stokes or
C     Navier-Stokes, planar or axisymmetric, backward Euler in time,
C     on a fixed (WE = 0) or moving (ALE, WE /= 0) mesh).
C     R = Galerkin terms + stabilisation terms - body-force load; at
C     a Dirichlet node R_a is the reaction (force of the boundary on
C     the fluid). SKE = dRE/dUE exactly (consistent Newton). Unknown
C     order node-major: (vx1, vy1, p1, vx2, ..., p4). Axisymmetric:
C     x axial, y = r radial, integrals weighted with r (not 2 pi r).
C     ALE: VOLD is the value at the same (moving) node, so the time
C     derivative is taken along the mesh motion and v is convected by
C     c v - w (Navier-Stokes: v - w; Stokes: -w); SUPG and tau use
C     c (v - w). WE = 0 gives the Eulerian element bit for bit.
C     Theory: docs/theory.md, sections "Fluid element" and 3.7 (ALE).
C
C     XE(2,4)   (I) node coordinates, counter-clockwise            [m]
C     UE(3,4)   (I) current iterate per node: vx, vy, p      [m/s, Pa]
C     VOLD(2,4) (I) velocity at the start of the step (unused when
C                   DT = 0)                                        [m/s]
C     WE(2,4)   (I) mesh velocity at the nodes (0: fixed mesh)     [m/s]
C     BF(2,4)   (I) body force per unit volume at the nodes,
C                   interpolated bilinearly                      [N/m^3]
C     PRM(8)    (I) 1 rho [kg/m^3] (>= 0), 2 mu [Pa s] (> 0),
C                   3 dt [s] (0 = steady), 4 tau_scale [-]
C                   (0 = default 1), 5 C_I [-] of the viscous part
C                   of tau (0 = default 4), 6..8 spare (0)
C     IOPT(8)   (I) 1 convection (0 Stokes, 1 Navier-Stokes),
C                   2 geometry (0 planar, 1 axisymmetric),
C                   3 viscous form (0 Laplacian, 1 stress),
C                   4 element size (1 longest diagonal, 2 sqrt(4A/pi),
C                     3 length in the flow direction),
C                   5 stabilisation (0 none, 1 PSPG (+SUPG if conv.)),
C                   6 div(visc) in the strong residual (0 no, 1 yes),
C                   7 (2 rho/dt)^2 term in tau (0 no, 1 yes),
C                   8 Gauss points per direction (0 or 2 -> 2, 3 -> 3);
C                   slot names KPRHO .., KOCONV .. in FLUPAR.inc
C     SKE(12,12)(O) tangent dRE/dUE                                [*]
C     RE(12)    (O) residual: momentum rows [N/m planar, N/rad
C                   axisymmetric], continuity rows [m^2/s, m^3/s]
C     IERR      (O) 0 ok; 1 det J <= 0 at a Gauss point (inverted or
C                   degenerate element); 2 bad IOPT; 3 bad PRM;
C                   4 axisymmetric with r <= 0 at a Gauss point.
C                   SKE and RE are zero when IERR /= 0.            [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INCLUDE 'FLUPAR.inc'
      DOUBLE PRECISION XE(2,4), UE(3,4), VOLD(2,4), WE(2,4), BF(2,4)
      DOUBLE PRECISION PRM(NFPRM)
      DOUBLE PRECISION SKE(12,12), RE(12)
      INTEGER IOPT(NFOPT), IERR
C     Defaults for PRM entries given as 0, and option values.
      DOUBLE PRECISION ZERO, TSDEF, CIDEF
      PARAMETER (ZERO = 0.0D0, TSDEF = 1.0D0, CIDEF = 4.D0)
C     Element-size options (option 2, sqrt(4A/pi), is the default).
      INTEGER IHDIA, IHFLO, NGDEF
      PARAMETER (IHDIA = 1, IHFLO = 3, NGDEF = 2)
      DOUBLE PRECISION RHO, AMU, DT, TSCAL, CI
      INTEGER ICONV, IAXI, IVISC, IHOPT, ISTAB, IVSTR, IDT, NG
      DOUBLE PRECISION XGP(3), WGP(3), SN(4), DNXI(2,4), D2NXI(3,4)
      DOUBLE PRECISION DNX(2,4), D2NX(3,4), DETJ, W, RINV
      DOUBLE PRECISION VG(2), GV(2,2), PG, GP(2), FG(2), VOG(2), RG
      DOUBLE PRECISION VT(2), WG(2), AC(2)
      DOUBLE PRECISION HDIA, HARE, H, DHDV(2), TAUM, DTAUDV(2)
      DOUBLE PRECISION DM(2,2,4), RM(2), DRM(2,12), DTAU(12)
      INTEGER I, IG, JG, IB
C
      CALL FLZERO(12, SKE, RE)
      CALL FLU4CK(PRM, IOPT, IERR)
      IF (IERR .NE. 0) RETURN
      RHO = PRM(KPRHO)
      AMU = PRM(KPMU)
      DT = PRM(KPDT)
      TSCAL = PRM(KPTAU)
      IF (TSCAL .EQ. ZERO) TSCAL = TSDEF
      CI = PRM(KPCI)
      IF (CI .EQ. ZERO) CI = CIDEF
      ICONV = IOPT(KOCONV)
      IAXI = IOPT(KOGEO)
      IVISC = IOPT(KOVISC)
      IHOPT = IOPT(KOHSIZ)
      ISTAB = IOPT(KOSTAB)
      IVSTR = IOPT(KOVRES)
      IDT = IOPT(KOTDT)
      NG = IOPT(KONG)
      IF (NG .EQ. 0) NG = NGDEF
C
      CALL GAUSS1(NG, XGP, WGP, IERR)
      IF (IERR .NE. 0) GOTO 900
      CALL FLHDIA(XE, HDIA)
      CALL FLHARE(XE, HARE, IERR)
      IF (IERR .NE. 0) GOTO 900
      DO IG = 1, NG
         DO JG = 1, NG
            CALL SHP4Q(XGP(IG), XGP(JG), SN, DNXI, D2NXI)
            CALL JAC4Q(XE, DNXI, D2NXI, DNX, D2NX, DETJ, IERR)
            IF (IERR .NE. 0) GOTO 900
            CALL FLGPST(XE, UE, VOLD, WE, BF, SN, DNX, VG, GV, PG, GP,
     &                  FG, VOG, WG, RG)
C           Velocity that convects v relative to the mesh, c v - w; the
C           stabilisation sees c (v - w) only: Stokes stays linear.
            DO I = 1, 2
               AC(I) = DBLE(ICONV)*VG(I) - WG(I)
               VT(I) = DBLE(ICONV)*(VG(I) - WG(I))
            END DO
            W = WGP(IG)*WGP(JG)*DETJ
            CALL FLAXWT(IAXI, RG, W, RINV, IERR)
            IF (IERR .NE. 0) GOTO 900
            CALL FLGALK(W, RHO, AMU, DT, ICONV, IVISC, RINV, SN, DNX,
     &                  VG, AC, GV, PG, FG, VOG, SKE, RE)
            IF (ISTAB .EQ. 1) THEN
               DHDV(1) = ZERO
               DHDV(2) = ZERO
               H = HARE
               IF (IHOPT .EQ. IHDIA) THEN
                  H = HDIA
               ELSE IF (IHOPT .EQ. IHFLO) THEN
                  CALL FLHFLO(VT, DNX, HARE, RHO, AMU, H, DHDV)
               END IF
               CALL FLTAU(RHO, AMU, DT, IDT, TSCAL, CI, VT, H, DHDV,
     &                    TAUM, DTAUDV)
               DO IB = 1, 4
                  DTAU(3*IB-2) = DTAUDV(1)*SN(IB)
                  DTAU(3*IB-1) = DTAUDV(2)*SN(IB)
                  DTAU(3*IB) = ZERO
               END DO
               CALL FLDVIS(IVISC, AMU, RINV, SN, DNX, D2NX, DM)
               CALL FLRMOM(RHO, DT, ICONV, IVSTR, UE, SN, DNX, DM, VG,
     &                     AC, GV, GP, FG, VOG, RM, DRM)
               CALL FLSTAB(W, RHO, ICONV, TAUM, DTAU, RM, DRM, SN, DNX,
     &                     VT, SKE, RE)
            END IF
         END DO
      END DO
      RETURN
C
C     Error exit: no partial results.
  900 CONTINUE
      CALL FLZERO(12, SKE, RE)
      RETURN
      END
