      SUBROUTINE SOL4Q(XE0, UE, VE, PE, PRM, IOPT, FINT, SKU, SKV, SM,
     &                 FB, GVOL, CVOL, IERR)
C-----------------------------------------------------------------------
C     Purpose: element quantities of the 4-node total-Lagrangian solid
C     quad (large deformation, plane strain or axisymmetric) at a given
C     state: internal forces and their exact derivatives with respect
C     to the nodal displacements and velocities, consistent mass,
C     body-force load and, for the incompressible formulation, the
C     volume-constraint row. Dof order node-major (u1x, u1y, u2x, ...).
C     The caller forms R = SM (V - V_t)/dt + FINT - FB - F_ext with the
C     tangent SM/dt + SKU dt + SKV (velocity unknowns, u = u_t + dt v),
C     or R = FINT - FB - F_ext with SKU (static). Pure: no I/O.
C     The reference XE0 is the stress-free state: this is SOL4QR with
C     the identity reference stretch at every Gauss point (one code
C     path; the results are those of SOL4QR bit for bit).
C     Theory: docs/theory.md, section "Solid element".
C
C     XE0(2,4)  (I) reference node coordinates, counter-clockwise;
C                   axisymmetric: x axial, y = R radial            [m]
C     UE(2,4)   (I) nodal displacements at the end of the step     [m]
C     VE(2,4)   (I) nodal velocities at the end of the step (viscous
C                   stress only; ignored unless IOPT(1) = 3)     [m/s]
C     PE        (I) element pressure multiplier for IOPT(3) = 2: the
C                   mean Cauchy stress, tension positive (FINT
C                   contains + PE GVOL); ignored otherwise        [Pa]
C     PRM(NSPRM)    (I) 1 rho0 [kg/m^3] (>= 0), 2 E [Pa] (> 0), 3 nu [-]
C                   (-1 < nu < 0.5 for IOPT(3) = 0, 1; nu = 0.5 for
C                   IOPT(3) = 2), 4 eta [Pa s] (>= 0, Kelvin-Voigt),
C                   5 bx, 6 by body force per unit mass [m/s^2],
C                   7 C01 [Pa] for IOPT(1) = 4 (0 <= C01 <= mu/2,
C                   mu = E/(2(1+nu))), else unused, 8 spare;
C                   slot names IPRHO .. IPLAW in SOLPAR.inc
C     IOPT(8)   (I) 1 material: 1 St. Venant-Kirchhoff, 2 neo-Hookean
C                     (isochoric/volumetric split), 3 neo-Hookean +
C                     Kelvin-Voigt viscous stress 2 eta dev(d),
C                     4 Mooney-Rivlin C10 (I1bar - 3) + C01 (I2bar
C                     - 3), C10 = mu/2 - C01 (volumetric part as
C                     neo-Hookean); codes IMSVK .. IMMR in SOLPAR.inc;
C                   2 geometry: 0 plane strain, 1 axisymmetric (weight
C                     R, not 2 pi R);
C                   3 formulation: 0 displacement (2x2 Gauss, locks as
C                     nu -> 0.5), 1 mean dilatation (volumetric energy
C                     of the element average of theta, locking-free),
C                     2 incompressible Q1-P0 (PE a global unknown,
C                     constraint int (J - 1) dV0 = 0);
C                   4..8 spare, must be 0
C     FINT(8)   (O) internal nodal forces (elastic + viscous + PE
C                   term)                             [N/m; N/rad]
C     SKU(8,8)  (O) dFINT/dUE, exact (material + geometric)
C                                                [N/m^2; N/(m rad)]
C     SKV(8,8)  (O) dFINT/dVE (viscous; zero unless IOPT(1) = 3)
C                                            [N s/m^2; N s/(m rad)]
C     SM(8,8)   (O) consistent mass int rho0 N_a N_b dV0 (x I2)
C                                                    [kg/m; kg/rad]
C     FB(8)     (O) body-force load int rho0 N_a b dV0  [N/m; N/rad]
C     GVOL(8)   (O) IOPT(3) = 2: dCVOL/dUE = dFINT/dPE; else 0
C                                                      [m; m^2/rad]
C     CVOL      (O) IOPT(3) = 2: int (J - 1) dV0; else 0
C                                                   [m^2; m^3/rad]
C     IERR      (O) 0 ok; 1 det F <= 0 or det J0 <= 0 at a Gauss point
C                   (inverted element); 2 bad IOPT; 3 bad PRM;
C                   4 axisymmetric with R <= 0 at a Gauss point.
C                   All outputs are zero when IERR /= 0.           [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INCLUDE 'SOLPAR.inc'
      DOUBLE PRECISION XE0(2,4), UE(2,4), VE(2,4), PE, PRM(8)
      DOUBLE PRECISION FINT(8), SKU(8,8), SKV(8,8), SM(8,8), FB(8)
      DOUBLE PRECISION GVOL(8), CVOL
      INTEGER IOPT(NSOPT), IERR
      DOUBLE PRECISION VRE(3,3,4)
C
      CALL SOL4VI(VRE)
      CALL SOL4QR(XE0, UE, VE, PE, PRM, IOPT, VRE, FINT, SKU, SKV, SM,
     &            FB, GVOL, CVOL, IERR)
      RETURN
      END
