!> Purpose: the solid kernels' named PRM/IOPT slots, material-law codes and formulation codes
!> (the F95 mirror of pak_f77/solid/SOLPAR.inc: same values, checked by
!> tests/pak_f77/test_solpar_mirror), and the one table of the material laws a *SOLID card
!> offers (docs/deck.md): deck name, kernel code, the law's constants beyond E and NU (names;
!> they fill PRM(prm_law ...) in order), whether it takes ETA, whether it may be incompressible.
!> A new law: its code here and in SOLPAR.inc, a row of the table (and, if it has constants, its
!> range in law_constants_problem), its shear energy in pak_f77/solid/SOLDEV.f and a kernel file.
module material_laws
  use pakfsi_kinds, only: dp
  implicit none
  private

  ! Lengths of the kernels' parameter and option arrays (SOLPAR.inc NSPRM, NSOPT).
  integer, parameter, public :: solid_nprm = 8, solid_nopt = 8
  ! PRM slots (IPRHO .. IPLAW, NPLAW).
  integer, parameter, public :: prm_density = 1    !< rho0 [kg/m^3]
  integer, parameter, public :: prm_young = 2      !< E [Pa]
  integer, parameter, public :: prm_poisson = 3    !< nu [-]
  integer, parameter, public :: prm_viscosity = 4  !< Kelvin-Voigt eta [Pa s]
  integer, parameter, public :: prm_body_x = 5     !< body force per unit mass, x [m/s^2]
  integer, parameter, public :: prm_body_y = 6     !< body force per unit mass, y [m/s^2]
  integer, parameter, public :: prm_law = 7        !< first of the law's constants [Pa]
  integer, parameter, public :: law_nconst = 2     !< slots for the law's constants
  ! IOPT slots (IOMAT, IOGEO, IOFRM).
  integer, parameter, public :: opt_material = 1, opt_geometry = 2, opt_formulation = 3
  ! Material laws (IMSVK .. IMMR).
  integer, parameter, public :: mat_svk = 1            !< St. Venant-Kirchhoff
  integer, parameter, public :: mat_neohooke = 2       !< compressible neo-Hookean
  integer, parameter, public :: mat_viscoelastic = 3   !< neo-Hookean + Kelvin-Voigt viscous stress
  integer, parameter, public :: mat_mooney_rivlin = 4  !< compressible Mooney-Rivlin
  ! Geometry option (IGPLAN, IGAXI).
  integer, parameter, public :: kernel_plane_strain = 0, kernel_axisymmetric = 1
  ! Solid element formulations (IFDISP, IFMEAN, IFINC).
  integer, parameter, public :: form_displacement = 0     !< plain 2x2 displacement (locks as nu -> 0.5)
  integer, parameter, public :: form_mean_dilatation = 1  !< Q1/P0 mean dilatation, pressure condensed
  integer, parameter, public :: form_incompressible = 2   !< Q1/P0 with a pressure unknown, nu = 0.5

  integer, parameter, public :: law_name_len = 16

  !> One material law of the deck.
  type, public :: material_law
     character(len=law_name_len) :: deck_name = ' '  !< MATERIAL= value on *SOLID
     integer :: code = 0                             !< kernel code IOPT(opt_material)
     logical :: viscous = .false.                    !< takes ETA > 0 (else ETA must be 0)
     logical :: volumetric_in_j = .true.             !< energy kappa/2 (J-1)^2: may be incompressible
     integer :: n_const = 0                          !< its constants beyond E and NU
     character(len=law_name_len) :: const_names(law_nconst) = ' '  !< their deck names [pressure]
  end type material_law

  !> The material laws, in the order the deck lists them.
  type(material_law), parameter, public :: material_law_table(4) = [ &
       material_law('SVK', mat_svk, .false., .false., 0, [character(len=law_name_len) :: ' ', ' ']), &
       material_law('NEOHOOKE', mat_neohooke, .false., .true., 0, &
                    [character(len=law_name_len) :: ' ', ' ']), &
       material_law('VISCOELASTIC', mat_viscoelastic, .true., .true., 0, &
                    [character(len=law_name_len) :: ' ', ' ']), &
       material_law('MOONEY_RIVLIN', mat_mooney_rivlin, .false., .true., 1, &
                    [character(len=law_name_len) :: 'C01', ' '])]

  public :: law_constants_problem, law_names

contains

  !> Why the law's constants c are out of range for small-strain moduli E and nu ('' if they
  !> are not): Mooney-Rivlin needs 0 <= C01 <= mu/2, mu = E/(2(1+nu)), so that C10 = mu/2 - C01
  !> >= 0 (the bound SOL4CK checks).
  pure function law_constants_problem(law, young, poisson, c) result(why)
    type(material_law), intent(in) :: law            !< the law
    real(dp), intent(in)           :: young          !< E [Pa]
    real(dp), intent(in)           :: poisson        !< nu [-]
    real(dp), intent(in)           :: c(law_nconst)  !< the law's constants [Pa]
    character(len=:), allocatable  :: why            !< the problem, or ''
    real(dp) :: half_mu
    why = ''
    if (law%code == mat_mooney_rivlin) then
       half_mu = young / (4.0_dp * (1.0_dp + poisson))
       if (.not. (c(1) >= 0.0_dp .and. c(1) <= half_mu)) why = 'C01 must be in [0, mu/2] '// &
            '(mu = E/(2(1+NU)), so that C10 = mu/2 - C01 >= 0)'
    end if
  end function law_constants_problem

  !> The deck names of the laws for which `wanted` holds, joined by ', '.
  pure function law_names(wanted) result(names)
    logical, intent(in)           :: wanted(:)  !< one flag per row of material_law_table
    character(len=:), allocatable :: names      !< e.g. 'NEOHOOKE, VISCOELASTIC'
    integer :: k
    names = ''
    do k = 1, size(material_law_table)
       if (.not. wanted(k)) cycle
       if (len(names) > 0) names = names//', '
       names = names//trim(material_law_table(k)%deck_name)
    end do
  end function law_names

end module material_laws
