!> Purpose: the named PRM/IOPT slots of the fluid element kernel FLU4Q (the F95 mirror of
!> pak_f77/fluid/FLUPAR.inc: same values, checked by tests/pak_f77/test_solpar_mirror), and the
!> option values the API passes (meanings and units in FLU4Q's header).
module fluid_kernel_slots
  implicit none
  private

  integer, parameter, public :: fluid_nprm = 8, fluid_nopt = 8   !< NFPRM, NFOPT
  ! PRM slots (KPRHO .. KPCI).
  integer, parameter, public :: fprm_density = 1    !< rho [kg/m^3]
  integer, parameter, public :: fprm_viscosity = 2  !< mu [Pa s]
  integer, parameter, public :: fprm_dt = 3         !< time step [s] (0: steady)
  integer, parameter, public :: fprm_tau_scale = 4  !< scale of tau [-]
  integer, parameter, public :: fprm_ci = 5         !< C_I of the viscous part of tau [-] (0: 4)
  ! IOPT slots (KOCONV .. KONG).
  integer, parameter, public :: fopt_convection = 1    !< 0 Stokes, 1 Navier-Stokes
  integer, parameter, public :: fopt_geometry = 2      !< 0 planar, 1 axisymmetric
  integer, parameter, public :: fopt_viscous_form = 3  !< 0 Laplacian, 1 stress
  integer, parameter, public :: fopt_element_size = 4  !< 1 diagonal, 2 area, 3 flow
  integer, parameter, public :: fopt_stabilization = 5 !< 0 none, 1 PSPG (+ SUPG)
  integer, parameter, public :: fopt_viscous_residual = 6  !< div(visc) in the residual (0, 1)
  integer, parameter, public :: fopt_tau_dt = 7        !< (2 rho/dt)^2 term in tau (0, 1)
  integer, parameter, public :: fopt_gauss_points = 8  !< per direction (0 or 2: 2; 3)
  ! Option values the API uses.
  integer, parameter, public :: fluid_stabilized = 1   !< IOPT(fopt_stabilization): PSPG/SUPG on
  integer, parameter, public :: fluid_gauss_2x2 = 2    !< IOPT(fopt_gauss_points): 2x2 rule
end module fluid_kernel_slots
