      SUBROUTINE SOL4ST(XE0, UE, VE, PE, PRM, IOPT, SIG, DETF, IERR)
C-----------------------------------------------------------------------
C     Purpose: Cauchy stress and det F at the centre of a 4-node solid
C     quad (post-processing), sigma = P F^T / J with the stress of the
C     element's formulation (mean dilatation: volumetric part from the
C     element average theta_bar; incompressible: + PE I). The
C     reference XE0 is stress-free: this is SOL4SR with the identity
C     reference stretch (one code path, same results bit for bit).
C
C     XE0(2,4)   (I)  reference node coordinates                     [m]
C     UE(2,4)    (I)  nodal displacements                            [m]
C     VE(2,4)    (I)  nodal velocities (Kelvin-Voigt only)         [m/s]
C     PE         (I)  element pressure multiplier (IOPT(3) = 2)     [Pa]
C     PRM(NSPRM)     (I)  material parameters, as SOL4Q                  [*]
C     IOPT(8)    (I)  options, as SOL4Q                              [-]
C     SIG(4)     (O)  Cauchy stress xx, yy, xy, zz (zz: out-of-plane
C                     in plane strain, hoop in axisymmetry)         [Pa]
C     DETF       (O)  det F at the centre                            [-]
C     IERR       (O)  as SOL4Q; SIG and DETF zero on error           [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INCLUDE 'SOLPAR.inc'
      DOUBLE PRECISION XE0(2,4), UE(2,4), VE(2,4), PE, PRM(8), SIG(4)
      DOUBLE PRECISION DETF
      INTEGER IOPT(NSOPT), IERR
      DOUBLE PRECISION VRE(3,3,4)
C
      CALL SOL4VI(VRE)
      CALL SOL4SR(XE0, UE, VE, PE, PRM, IOPT, VRE, SIG, DETF, IERR)
      RETURN
      END
