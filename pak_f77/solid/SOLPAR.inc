C-----------------------------------------------------------------------
C     SOLPAR.inc: named slots of the arrays PRM(NSPRM) and IOPT(NSOPT)
C     of the solid element kernels (SOL4Q, SOL4QR, SOL4ST, SOL4SR),
C     the material-law codes and the formulation codes. Included by
C     every solid kernel that reads a slot or a code. Mirrored once in
C     api_f95/model/material_laws.f90 (same values; checked by
C     tests/pak_f77/test_solpar_mirror).
C-----------------------------------------------------------------------
      INTEGER NSPRM, NSOPT
      PARAMETER (NSPRM = 8, NSOPT = 8)
C     PRM slots: density rho0 [kg/m^3], Young's modulus E [Pa],
C     Poisson's ratio nu [-], Kelvin-Voigt viscosity eta [Pa s], body
C     force per unit mass bx, by [m/s^2], and NPLAW constants of the
C     material law beyond E and nu, from slot IPLAW on (their meaning
C     is the law's: Mooney-Rivlin PRM(IPLAW) = C01 [Pa]; others 0).
      INTEGER IPRHO, IPYNG, IPNU, IPETA, IPBX, IPBY, IPLAW, NPLAW
      PARAMETER (IPRHO = 1, IPYNG = 2, IPNU = 3, IPETA = 4)
      PARAMETER (IPBX = 5, IPBY = 6, IPLAW = 7, NPLAW = 2)
C     IOPT slots: material law, geometry, formulation; the others are
C     spare and must be 0.
      INTEGER IOMAT, IOGEO, IOFRM
      PARAMETER (IOMAT = 1, IOGEO = 2, IOFRM = 3)
C     Material laws IOPT(IOMAT): St. Venant-Kirchhoff, neo-Hookean,
C     neo-Hookean + Kelvin-Voigt, Mooney-Rivlin; IMLAST the largest.
      INTEGER IMSVK, IMNH, IMNHKV, IMMR, IMLAST
      PARAMETER (IMSVK = 1, IMNH = 2, IMNHKV = 3, IMMR = 4)
      PARAMETER (IMLAST = 4)
C     Geometry IOPT(IOGEO): plane strain, axisymmetric.
      INTEGER IGPLAN, IGAXI
      PARAMETER (IGPLAN = 0, IGAXI = 1)
C     Formulations IOPT(IOFRM): displacement, mean dilatation,
C     incompressible Q1-P0.
      INTEGER IFDISP, IFMEAN, IFINC
      PARAMETER (IFDISP = 0, IFMEAN = 1, IFINC = 2)
