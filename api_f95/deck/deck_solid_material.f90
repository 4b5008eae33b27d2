!> Purpose: the *SOLID card: a solid's name, material law (material_law_table) and its
!> constants, density, formulation, gravity and rezoning.
module deck_solid_material
  use pakfsi_kinds, only: dp
  use model_types, only: form_displacement, form_incompressible, form_mean_dilatation, solid_spec
  use deck_reader, only: card_check, deck, get_choice, get_real, has_param, real_text
  use material_laws, only: law_constants_problem, law_names, material_law, material_law_table
  use deck_unit_conversion, only: deck_units
  use deck_lookup, only: check_params_no_data, get_coded_choice, get_unique_name, kw
  implicit none
  private
  public :: read_solid

  real(dp), parameter :: incompressible_poisson = 0.5_dp  !< NU of FORMULATION=INCOMPRESSIBLE

contains

  !> *SOLID: name, material law, density, elastic and viscous constants, formulation, gravity.
  subroutine read_solid(d, ic, units, s)
    type(deck), intent(in)        :: d      !< the deck
    integer, intent(in)           :: ic     !< card index
    type(deck_units), intent(in)  :: units  !< conversion factors
    type(solid_spec), intent(out) :: s      !< the solid [SI]
    integer, parameter :: choice_neohooke = 2, choice_displacement = 1, choice_mean_dilatation = 2
    integer :: choice, default_form
    type(material_law) :: law
    call check_params_no_data(d, ic, [character(len=kw) :: 'NAME', 'MATERIAL', 'DENSITY', 'E', &
         'NU', 'ETA', 'FORMULATION', 'GX', 'GY', 'REZONE', 'REZONE_SMOOTHING', &
         'REZONE_MODE', law_constant_names()])
    call get_unique_name(d, ic, s%name)
    s%line = d%cards(ic)%line
    call get_choice(d, ic, 'MATERIAL', material_law_table%deck_name, choice, choice_neohooke)
    law = material_law_table(choice)
    s%material = law%code
    call get_real(d, ic, 'DENSITY', s%density)
    call card_check(d, ic, s%density > 0.0_dp, 'DENSITY must be > 0, found '//real_text(s%density))
    call get_real(d, ic, 'E', s%young, scale=units%pressure)
    call card_check(d, ic, s%young > 0.0_dp, 'E must be > 0, found '//real_text(s%young)//' Pa')
    default_form = choice_mean_dilatation
    if (.not. law%volumetric_in_j) default_form = choice_displacement
    call get_coded_choice(d, ic, 'FORMULATION', &
         [character(len=kw) :: 'DISPLACEMENT', 'MEAN_DILATATION', 'INCOMPRESSIBLE'], &
         [form_displacement, form_mean_dilatation, form_incompressible], &
         s%formulation, default_form)
    call card_check(d, ic, law%volumetric_in_j .or. s%formulation /= form_incompressible, &
         'MATERIAL='//trim(law%deck_name)//' cannot be FORMULATION=INCOMPRESSIBLE (use '// &
         law_names(material_law_table%volumetric_in_j)//')')
    call read_poisson(d, ic, s)
    call read_law_constants(d, ic, units, law, s)
    call get_real(d, ic, 'GX', s%gravity(1), 0.0_dp)
    call get_real(d, ic, 'GY', s%gravity(2), 0.0_dp)
    call get_real(d, ic, 'REZONE', s%rezone, 0.0_dp)
    call card_check(d, ic, s%rezone == 0.0_dp .or. s%rezone > 1.0_dp, 'REZONE must be 0 '// &
         '(never) or a ratio > 1 of the longest to the mean contour segment, found '// &
         real_text(s%rezone))
    call get_choice(d, ic, 'REZONE_SMOOTHING', [character(len=kw) :: 'LAPLACE', 'BEST'], &
         choice, 1)
    s%rezone_best = choice == 2
    call get_choice(d, ic, 'REZONE_MODE', [character(len=kw) :: 'SMOOTH', 'REMESH'], choice, 1)
    s%rezone_remesh = choice == 2
    allocate (s%clamped(0), s%loads(0), s%support_x(0), s%support_y(0), s%anchors(2, 0))
  end subroutine read_solid

  !> ETA and the law's own constants (material_law_table) of a *SOLID card: ETA > 0 for a
  !> viscous law and absent (0) otherwise; each constant of the law required, in [pressure], in
  !> its range (law_constants_problem); a constant of another law is an error.
  subroutine read_law_constants(d, ic, units, law, s)
    type(deck), intent(in)          :: d      !< the deck
    integer, intent(in)             :: ic     !< card index
    type(deck_units), intent(in)    :: units  !< conversion factors
    type(material_law), intent(in)  :: law    !< the card's law
    type(solid_spec), intent(inout) :: s      !< the solid (E, NU read)
    character(len=kw), allocatable :: names(:)
    character(len=:), allocatable :: why
    integer :: k, j
    call get_real(d, ic, 'ETA', s%viscosity, 0.0_dp)
    call card_check(d, ic, s%viscosity >= 0.0_dp, 'ETA must be >= 0')
    if (law%viscous) then
       call card_check(d, ic, s%viscosity > 0.0_dp, 'MATERIAL='//trim(law%deck_name)// &
            ' needs ETA > 0 [Pa s]')
    else
       call card_check(d, ic, s%viscosity == 0.0_dp, 'ETA is used only by MATERIAL='// &
            law_names(material_law_table%viscous)//', found ETA='//real_text(s%viscosity)//' Pa s')
    end if
    call collect_law_constant_names(names)
    do k = 1, size(names)
       call card_check(d, ic, any(law%const_names(1:law%n_const) == names(k)) .or. &
            .not. has_param(d, ic, trim(names(k))), trim(names(k))//' is used only by MATERIAL='// &
            law_names([(any(material_law_table(j)%const_names == names(k)), &
            j = 1, size(material_law_table))]))
    end do
    s%law_constants = 0.0_dp
    do k = 1, law%n_const
       call get_real(d, ic, trim(law%const_names(k)), s%law_constants(k), scale=units%pressure)
    end do
    why = law_constants_problem(law, s%young, s%poisson, s%law_constants)
    call card_check(d, ic, len(why) == 0, why)
  end subroutine read_law_constants

  !> The deck names of every law constant in material_law_table (each once).
  function law_constant_names() result(names)
    character(len=kw), allocatable :: names(:)  !< e.g. ['C01']
    call collect_law_constant_names(names)
  end function law_constant_names

  !> law_constant_names as a subroutine (an allocatable result assigned to an allocatable local
  !> draws a spurious gfortran warning).
  subroutine collect_law_constant_names(names)
    character(len=kw), allocatable, intent(out) :: names(:)  !< e.g. ['C01']
    integer :: i, k
    allocate (names(0))
    do i = 1, size(material_law_table)
       do k = 1, material_law_table(i)%n_const
          if (.not. any(names == material_law_table(i)%const_names(k))) &
               names = [character(len=kw) :: names, material_law_table(i)%const_names(k)]
       end do
    end do
  end subroutine collect_law_constant_names

  !> NU of a *SOLID card: 0 <= NU < 0.5 (required) unless INCOMPRESSIBLE, which sets NU = 0.5.
  subroutine read_poisson(d, ic, s)
    type(deck), intent(in)          :: d   !< the deck
    integer, intent(in)             :: ic  !< card index
    type(solid_spec), intent(inout) :: s   !< the solid (formulation read)
    if (s%formulation == form_incompressible) then
       call get_real(d, ic, 'NU', s%poisson, incompressible_poisson)
       call card_check(d, ic, s%poisson == incompressible_poisson, 'FORMULATION=INCOMPRESSIBLE'// &
            ' sets NU = 0.5, found NU='//real_text(s%poisson))
    else
       call get_real(d, ic, 'NU', s%poisson)
       call card_check(d, ic, s%poisson >= 0.0_dp .and. s%poisson < incompressible_poisson, &
            'NU must be in [0, 0.5) with FORMULATION=DISPLACEMENT or MEAN_DILATATION, found '// &
            'NU='//real_text(s%poisson)//' (NU = 0.5: FORMULATION=INCOMPRESSIBLE)')
    end if
  end subroutine read_poisson
end module deck_solid_material
