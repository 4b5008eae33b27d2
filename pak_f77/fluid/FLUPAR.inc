C-----------------------------------------------------------------------
C     FLUPAR.inc: named slots of the arrays PRM(NFPRM) and IOPT(NFOPT)
C     of the fluid element kernel FLU4Q (meanings and units in its
C     header). Included by FLU4Q and FLU4CK. Mirrored once in
C     api_f95/model/fluid_kernel_slots.f90 (same values; checked by
C     tests/pak_f77/test_solpar_mirror).
C-----------------------------------------------------------------------
      INTEGER NFPRM, NFOPT
      PARAMETER (NFPRM = 8, NFOPT = 8)
C     PRM slots: density, viscosity, time step, tau scale, C_I of the
C     viscous part of tau; 6..8 spare.
      INTEGER KPRHO, KPMU, KPDT, KPTAU, KPCI
      PARAMETER (KPRHO = 1, KPMU = 2, KPDT = 3, KPTAU = 4, KPCI = 5)
C     IOPT slots: convection, geometry, viscous form, element size,
C     stabilisation, div(visc) in the residual, dt term of tau, Gauss
C     points per direction.
      INTEGER KOCONV, KOGEO, KOVISC, KOHSIZ, KOSTAB, KOVRES, KOTDT
      INTEGER KONG
      PARAMETER (KOCONV = 1, KOGEO = 2, KOVISC = 3, KOHSIZ = 4)
      PARAMETER (KOSTAB = 5, KOVRES = 6, KOTDT = 7, KONG = 8)
