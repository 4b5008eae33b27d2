      SUBROUTINE FLU9Q(XE, VE, PE, VOLD, WE, BF, PRM, IOPT, SKE, RE,
     &                 IERR)
C-----------------------------------------------------------------------
C     Purpose: residual and exact tangent of the 9-node Q2/P1disc
C     quadrilateral fluid element (Stokes or Navier-Stokes, planar or
C     axisymmetric, backward Euler in time, on a fixed (WE = 0) or
C     moving (ALE, WE /= 0) mesh). Velocity: isoparametric
C     biquadratic (SHP9Q node order = VTK_BIQUADRATIC_QUAD; curved
C     edges allowed). Pressure: linear, discontinuous between
C     elements, in PHYSICAL coordinates (the unmapped or
C     "non-parametric" P1disc, which keeps second-order pressure on
C     general, non-parallelogram quads; P1 in xi, eta would not):
C       p = PE(1) + PE(2) (x - xc) + PE(3) (y - yc),  (xc,yc) = node 9.
C     Pure Galerkin: the pair is LBB-stable (no PSPG), and there is no
C     SUPG: at the element Reynolds numbers rho |v| h / (2 mu) of the
C     capillary and chip decks (<< 1) and of DFG 2D-1 and FSI1 (about
C     1 at Re = 20) Galerkin convection needs none; FSI3 (Re = 200)
C     and other runs with rho |v| h / mu >> 1 would (docs/theory.md
C     1.9).
C     R = Galerkin terms - body-force load; at a Dirichlet node R_a
C     is the reaction (force of the boundary on the fluid). SKE =
C     dRE/dU exactly (consistent Newton), U = (VE, PE). Unknown order:
C     velocity node-major (vx1, vy1, ..., vx9, vy9), then PE(1..3).
C     Axisymmetric: x axial, y = r radial, integrals weighted with r
C     (not 2 pi r), hoop terms as FLU4Q. ALE: VOLD is the value at
C     the same (moving) node, and v is convected by c v - w
C     (Navier-Stokes: v - w; Stokes: -w), as in FLU4Q.
C     The continuity rows RE(19..21) are int psi_k div v: RE(19) is
C     the element's net outflow (volume per unit time, per unit depth
C     or per radian), so RE(19) = 0 is the element's mass balance.
C     Quadrature: 3x3 Gauss. Theory: docs/theory.md, section 1.9.
C
C     XE(2,9)   (I) node coordinates, SHP9Q order                  [m]
C     VE(2,9)   (I) current velocity iterate per node: vx, vy    [m/s]
C     PE(3)     (I) current pressure dofs p0, dp/dx, dp/dy
C                                                    [Pa, Pa/m, Pa/m]
C     VOLD(2,9) (I) velocity at the start of the step (unused when
C                   DT = 0)                                        [m/s]
C     WE(2,9)   (I) mesh velocity at the nodes (0: fixed mesh)     [m/s]
C     BF(2,9)   (I) body force per unit volume at the nodes,
C                   interpolated biquadratically                 [N/m^3]
C     PRM(8)    (I) 1 rho [kg/m^3] (>= 0), 2 mu [Pa s] (> 0),
C                   3 dt [s] (0 = steady), 4..8 spare (0)
C     IOPT(8)   (I) 1 convection (0 Stokes, 1 Navier-Stokes),
C                   2 geometry (0 planar, 1 axisymmetric),
C                   3 viscous form (0 Laplacian, 1 stress),
C                   4..8 reserved (0)
C     SKE(21,21)(O) tangent dRE/dU                                 [*]
C     RE(21)    (O) residual: momentum rows 1..18 [N/m planar, N/rad
C                   axisymmetric], continuity rows 19..21
C                   [m^2/s, m^3/s; times m for rows 20, 21]
C     IERR      (O) 0 ok; 1 det J <= 0 at a Gauss point (inverted or
C                   degenerate element); 2 bad IOPT; 3 bad PRM;
C                   4 axisymmetric with r <= 0 at a Gauss point.
C                   SKE and RE are zero when IERR /= 0.            [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE(2,9), VE(2,9), PE(3), VOLD(2,9), WE(2,9)
      DOUBLE PRECISION BF(2,9), PRM(8)
      DOUBLE PRECISION SKE(21,21), RE(21)
      INTEGER IOPT(8), IERR
C     Gauss points per direction; velocity nodes, velocity unknowns
C     per node, element unknowns.
      INTEGER NG, NEN, NDF, NEQ
      PARAMETER (NG = 3, NEN = 9, NDF = 2, NEQ = 21)
      DOUBLE PRECISION RHO, AMU, DT
      INTEGER ICONV, IAXI, IVISC
      DOUBLE PRECISION XGP(3), WGP(3), SN(9), DNXI(2,9), DNX(2,9)
      DOUBLE PRECISION DETJ, W, RINV, VG(2), GV(2,2), PG, PSI(3)
      DOUBLE PRECISION FG(2), VOG(2), WG(2), RG, AC(2)
      INTEGER I, IG, JG
C
      CALL FLZERO(NEQ, SKE, RE)
      CALL FLU9CK(PRM, IOPT, IERR)
      IF (IERR .NE. 0) RETURN
      RHO = PRM(1)
      AMU = PRM(2)
      DT = PRM(3)
      ICONV = IOPT(1)
      IAXI = IOPT(2)
      IVISC = IOPT(3)
C
      CALL GAUSS1(NG, XGP, WGP, IERR)
      IF (IERR .NE. 0) GOTO 900
      DO IG = 1, NG
         DO JG = 1, NG
            CALL SHP9Q(XGP(IG), XGP(JG), SN, DNXI)
            CALL JAC9Q(XE, DNXI, DNX, DETJ, IERR)
            IF (IERR .NE. 0) GOTO 900
            CALL FLU9ST(XE, VE, PE, VOLD, WE, BF, SN, DNX, VG, GV, PG,
     &                  PSI, FG, VOG, WG, RG)
C           Velocity that convects v relative to the mesh, c v - w.
            DO I = 1, 2
               AC(I) = DBLE(ICONV)*VG(I) - WG(I)
            END DO
            W = WGP(IG)*WGP(JG)*DETJ
            CALL FLAXWT(IAXI, RG, W, RINV, IERR)
            IF (IERR .NE. 0) GOTO 900
            CALL FLGMOM(NEN, NDF, NEQ, W, RHO, AMU, DT, ICONV, IVISC,
     &                  RINV, SN, DNX, VG, AC, GV, PG, FG, VOG, SKE, RE)
            CALL FLU9PC(W, RINV, SN, DNX, GV, VG, PSI, SKE, RE)
         END DO
      END DO
      RETURN
C
C     Error exit: no partial results.
  900 CONTINUE
      CALL FLZERO(NEQ, SKE, RE)
      RETURN
      END
