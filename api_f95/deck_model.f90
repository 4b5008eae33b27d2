!> Purpose: turn an input deck into a `model` (model_types). This is the only module that knows
!> the deck keywords (docs/deck.md is their reference). read_model reads, converts to SI
!> (LENGTH= and PRESSURE= of *UNITS) and validates everything, geometry included, before the
!> caller creates any output; every defect is one "*ERROR in read_model: <file>:<line>: *CARD:
!> ..." line and exit code 2.
module deck_model
  use pakfsi_kinds, only: dp
  use model_types, only: model, name_len, title_len, piece_polyline, piece_arc, obstacle_circle, &
       obstacle_polygon, bc_unset, bc_velocity, bc_noslip, bc_traction, bc_outflow, bc_symmetry, &
       profile_uniform, profile_parabolic, profile_pipe, eq_stokes, eq_navier_stokes, &
       geom_planar, geom_axisymmetric, visc_laplacian, visc_stress, hsize_diagonal, hsize_area, &
       hsize_flow, solver_mumps, solver_umfpack
  use deck_reader, only: deck, key_len, value_len, read_deck, check_params, get_real, &
       get_integer, get_text, get_choice, get_yes_no, get_name, card_check, card_error, &
       data_error, deck_file_error, deck_line_error, data_reals, require_no_data, lower_case, int_text, &
       real_text, is_valid_name
  use geometry_check, only: check_geometry, point_in_fluid
  implicit none
  private
  public :: read_model, part_index, probe_index, force_index

  character(len=*), parameter :: routine_name = 'read_model'
  real(dp), parameter :: pi = 3.14159265358979323846264338327950288_dp
  real(dp), parameter :: radians_per_degree = pi / 180.0_dp
  real(dp), parameter :: full_turn_degrees = 360.0_dp
  real(dp), parameter :: metres_per_mm = 1.0e-3_dp
  real(dp), parameter :: metres_per_um = 1.0e-6_dp
  real(dp), parameter :: pascals_per_cmh2o = 98.0665_dp   !< conventional cmH2O [Pa]
  real(dp), parameter :: max_min_angle = 34.0_dp          !< largest accepted MIN_ANGLE [deg]
  integer, parameter :: kw = key_len                      !< length of keyword literals
  ! Defaults of optional parameters (docs/deck.md).
  real(dp), parameter :: default_min_angle = 28.0_dp      !< *MESH MIN_ANGLE [deg]
  real(dp), parameter :: default_growth = 0.2_dp          !< *REFINE GROWTH [-]
  real(dp), parameter :: default_rtol = 1.0e-10_dp        !< *NEWTON RTOL [-]
  real(dp), parameter :: default_atol = 0.0_dp            !< *NEWTON ATOL [residual units]
  real(dp), parameter :: default_utol = 1.0e-8_dp         !< *NEWTON UTOL [-]
  integer, parameter :: default_max_iter = 25             !< *NEWTON MAX_ITER
  real(dp), parameter :: default_tau_scale = 0.25_dp      !< *STABILIZATION TAU_SCALE [-] (bench/stabilization.csv)

  character(len=kw), parameter :: known_keywords(*) = [character(len=kw) :: 'HEADING', 'UNITS', &
       'FLUID', 'FLOW', 'POLYLINE', 'ARC', 'CIRCLE', 'POLYGON', 'MESH', 'REFINE', 'VELOCITY', &
       'NOSLIP', 'TRACTION', 'OUTFLOW', 'SYMMETRY', 'STEADY', 'TRANSIENT', 'NEWTON', 'SOLVER', &
       'STABILIZATION', 'PROBE', 'FORCE', 'COEFFICIENTS', 'PRESSURE_DROP']
  !> Cards that may appear at most once.
  character(len=kw), parameter :: single_keywords(*) = [character(len=kw) :: 'HEADING', 'UNITS', &
       'FLUID', 'FLOW', 'MESH', 'STEADY', 'TRANSIENT', 'NEWTON', 'SOLVER', 'STABILIZATION', &
       'COEFFICIENTS']

  !> Conversion factors from deck units to SI.
  type :: deck_units
     real(dp) :: length = 1.0_dp    !< metres per deck length unit
     real(dp) :: pressure = 1.0_dp  !< pascals per deck pressure unit
  end type deck_units

contains

  !> Read the deck `path` into m, converted to SI and fully validated (exit 2 on any error).
  subroutine read_model(path, m)
    character(len=*), intent(in) :: path  !< deck file
    type(model), intent(out)     :: m     !< the model the deck describes [SI]
    type(deck) :: d
    type(deck_units) :: units
    integer :: ic, nparts
    call read_deck(path, routine_name, d)
    m%deck_file = path
    m%fluid%equations = eq_navier_stokes
    call check_keywords(d)
    call check_required_cards(d)
    call read_units(d, units)
    m%length_unit = units%length
    call allocate_lists(d, m)
    nparts = 0
    do ic = 1, d%ncards
       select case (d%cards(ic)%keyword)
       case ('POLYLINE', 'ARC')
          call read_outer_piece(d, ic, units, m, nparts)
       case ('CIRCLE', 'POLYGON')
          call read_obstacle(d, ic, units, m, nparts)
       end select
    end do
    m%parts = m%parts(1:nparts)
    do ic = 1, d%ncards
       call read_settings_card(d, ic, units, m)
    end do
    do ic = 1, d%ncards
       select case (d%cards(ic)%keyword)
       case ('COEFFICIENTS')
          call read_coefficients(d, ic, units, m)
       case ('PRESSURE_DROP')
          call read_pressure_drop(d, ic, m)
       end select
    end do
    call check_parts_have_bc(d, m)
    call check_geometry(m)
    call check_probes(d, m)
  end subroutine read_model

  !> Index of the part called `name` (case-insensitive) in m%parts, 0 if there is none.
  integer function part_index(m, name) result(k)
    type(model), intent(in)      :: m     !< the model
    character(len=*), intent(in) :: name  !< part name
    do k = 1, size(m%parts)
       if (m%parts(k)%name == lower_case(name)) return
    end do
    k = 0
  end function part_index

  !> Index of the probe called `name` (case-insensitive) in m%probes, 0 if there is none.
  integer function probe_index(m, name) result(k)
    type(model), intent(in)      :: m     !< the model
    character(len=*), intent(in) :: name  !< probe name
    do k = 1, size(m%probes)
       if (m%probes(k)%name == lower_case(name)) return
    end do
    k = 0
  end function probe_index

  !> Index of the force set called `name` (case-insensitive) in m%forces, 0 if there is none.
  integer function force_index(m, name) result(k)
    type(model), intent(in)      :: m     !< the model
    character(len=*), intent(in) :: name  !< force-set name
    do k = 1, size(m%forces)
       if (m%forces(k)%name == lower_case(name)) return
    end do
    k = 0
  end function force_index

  ! ---------------------------------------------------------------- deck-wide checks

  !> Fail on unknown keywords, on repeated single cards and on STEADY together with TRANSIENT.
  subroutine check_keywords(d)
    type(deck), intent(in) :: d  !< the deck
    character(len=:), allocatable :: list
    integer :: ic, jc, k
    do ic = 1, d%ncards
       if (.not. any(known_keywords == d%cards(ic)%keyword)) then
          list = ''
          do k = 1, size(known_keywords)
             if (k > 1) list = list//' '
             list = list//'*'//trim(known_keywords(k))
          end do
          call deck_line_error(d, d%cards(ic)%line, 'unknown keyword *'// &
               trim(d%cards(ic)%keyword)//' (known: '//list//')')
       end if
       if (.not. any(single_keywords == d%cards(ic)%keyword)) cycle
       do jc = 1, ic - 1
          if (d%cards(jc)%keyword == d%cards(ic)%keyword) call card_error(d, ic, &
               'the card may appear only once (first at line '//int_text(d%cards(jc)%line)//')')
          if (d%cards(ic)%keyword == 'STEADY' .and. d%cards(jc)%keyword == 'TRANSIENT' .or. &
               d%cards(ic)%keyword == 'TRANSIENT' .and. d%cards(jc)%keyword == 'STEADY') &
               call card_error(d, ic, '*'//trim(d%cards(jc)%keyword)//' is given too (line '// &
               int_text(d%cards(jc)%line)//'): use one of *STEADY and *TRANSIENT')
       end do
    end do
  end subroutine check_keywords

  !> Fail if *FLUID, *MESH or the outer boundary (*POLYLINE / *ARC) is missing.
  subroutine check_required_cards(d)
    type(deck), intent(in) :: d  !< the deck
    if (count_cards(d, 'FLUID') == 0) call deck_file_error(d, 'card *FLUID is required')
    if (count_cards(d, 'MESH') == 0) call deck_file_error(d, 'card *MESH is required')
    if (count_cards(d, 'POLYLINE') + count_cards(d, 'ARC') == 0) call deck_file_error(d, &
         'the outer boundary is missing: at least one *POLYLINE or *ARC card is required')
  end subroutine check_required_cards

  !> Number of cards with a keyword.
  integer function count_cards(d, keyword) result(n)
    type(deck), intent(in)       :: d        !< the deck
    character(len=*), intent(in) :: keyword  !< upper-case keyword
    integer :: ic
    n = 0
    do ic = 1, d%ncards
       if (d%cards(ic)%keyword == keyword) n = n + 1
    end do
  end function count_cards

  !> Conversion factors of the *UNITS card (SI if there is none).
  subroutine read_units(d, units)
    type(deck), intent(in)        :: d      !< the deck
    type(deck_units), intent(out) :: units  !< conversion factors to SI
    integer, parameter :: unit_m = 1, unit_mm = 2, unit_um = 3, unit_pa = 1, unit_cmh2o = 2
    integer :: ic, choice
    do ic = 1, d%ncards
       if (d%cards(ic)%keyword /= 'UNITS') cycle
       call check_params(d, ic, [character(len=kw) :: 'LENGTH', 'PRESSURE'])
       call require_no_data(d, ic)
       call get_choice(d, ic, 'LENGTH', [character(len=kw) :: 'M', 'MM', 'UM'], choice, unit_m)
       if (choice == unit_mm) units%length = metres_per_mm
       if (choice == unit_um) units%length = metres_per_um
       call get_choice(d, ic, 'PRESSURE', [character(len=kw) :: 'PA', 'CMH2O'], choice, unit_pa)
       if (choice == unit_cmh2o) units%pressure = pascals_per_cmh2o
    end do
  end subroutine read_units

  !> Allocate every list of m to the number of cards that fill it (parts: an upper bound).
  subroutine allocate_lists(d, m)
    type(deck), intent(in)     :: d  !< the deck
    type(model), intent(inout) :: m  !< the model
    integer :: npieces, nobstacles
    npieces = count_cards(d, 'POLYLINE') + count_cards(d, 'ARC')
    nobstacles = count_cards(d, 'CIRCLE') + count_cards(d, 'POLYGON')
    allocate (m%pieces(npieces), m%obstacles(nobstacles), m%parts(npieces + nobstacles))
    allocate (m%mesh%refine(count_cards(d, 'REFINE')), m%probes(count_cards(d, 'PROBE')))
    allocate (m%forces(count_cards(d, 'FORCE')))
    allocate (m%pressure_drops(count_cards(d, 'PRESSURE_DROP')))
  end subroutine allocate_lists

  ! ---------------------------------------------------------------- geometry cards

  !> Read a *POLYLINE or *ARC card into the next outer-boundary piece.
  subroutine read_outer_piece(d, ic, units, m, nparts)
    type(deck), intent(in)       :: d       !< the deck
    integer, intent(in)          :: ic      !< card index
    type(deck_units), intent(in) :: units   !< conversion factors
    type(model), intent(inout)   :: m       !< the model
    integer, intent(inout)       :: nparts  !< parts defined so far
    integer :: k
    real(dp) :: start_deg, end_deg
    k = count(m%pieces(:)%line > 0) + 1
    m%pieces(k)%line = d%cards(ic)%line
    if (d%cards(ic)%keyword == 'POLYLINE') then
       call check_params(d, ic, [character(len=kw) :: 'PART'])
       m%pieces(k)%kind = piece_polyline
       call read_points(d, ic, units, 2, m%pieces(k)%points)
    else
       call check_params(d, ic, [character(len=kw) :: 'PART', 'CX', 'CY', 'R', 'START', 'END'])
       call require_no_data(d, ic)
       m%pieces(k)%kind = piece_arc
       call read_circle_params(d, ic, units, m%pieces(k)%center, m%pieces(k)%radius)
       call get_real(d, ic, 'START', start_deg)
       call get_real(d, ic, 'END', end_deg)
       call card_check(d, ic, start_deg /= end_deg, 'START and END must differ (an arc of '// &
            'zero length)')
       call card_check(d, ic, abs(end_deg - start_deg) <= full_turn_degrees, &
            '|END - START| must not exceed 360 degrees')
       m%pieces(k)%angle_start = start_deg * radians_per_degree
       m%pieces(k)%angle_end = end_deg * radians_per_degree
       allocate (m%pieces(k)%points(2, 2))
       m%pieces(k)%points(:, 1) = m%pieces(k)%center + m%pieces(k)%radius * &
            [cos(m%pieces(k)%angle_start), sin(m%pieces(k)%angle_start)]
       m%pieces(k)%points(:, 2) = m%pieces(k)%center + m%pieces(k)%radius * &
            [cos(m%pieces(k)%angle_end), sin(m%pieces(k)%angle_end)]
    end if
    m%pieces(k)%part = define_part(d, ic, m, nparts)
  end subroutine read_outer_piece

  !> Read a *CIRCLE or *POLYGON card into the next obstacle.
  subroutine read_obstacle(d, ic, units, m, nparts)
    type(deck), intent(in)       :: d       !< the deck
    integer, intent(in)          :: ic      !< card index
    type(deck_units), intent(in) :: units   !< conversion factors
    type(model), intent(inout)   :: m       !< the model
    integer, intent(inout)       :: nparts  !< parts defined so far
    integer :: k
    k = count(m%obstacles(:)%line > 0) + 1
    m%obstacles(k)%line = d%cards(ic)%line
    if (d%cards(ic)%keyword == 'CIRCLE') then
       call check_params(d, ic, [character(len=kw) :: 'PART', 'CX', 'CY', 'R'])
       call require_no_data(d, ic)
       m%obstacles(k)%kind = obstacle_circle
       call read_circle_params(d, ic, units, m%obstacles(k)%center, m%obstacles(k)%radius)
    else
       call check_params(d, ic, [character(len=kw) :: 'PART'])
       m%obstacles(k)%kind = obstacle_polygon
       call read_points(d, ic, units, 3, m%obstacles(k)%points)
    end if
    m%obstacles(k)%part = define_part(d, ic, m, nparts)
  end subroutine read_obstacle

  !> CX, CY and R (> 0) of an *ARC or *CIRCLE card [m].
  subroutine read_circle_params(d, ic, units, center, radius)
    type(deck), intent(in)       :: d          !< the deck
    integer, intent(in)          :: ic         !< card index
    type(deck_units), intent(in) :: units      !< conversion factors
    real(dp), intent(out)        :: center(2)  !< centre [m]
    real(dp), intent(out)        :: radius     !< radius [m]
    call get_real(d, ic, 'CX', center(1), scale=units%length)
    call get_real(d, ic, 'CY', center(2), scale=units%length)
    call get_real(d, ic, 'R', radius, scale=units%length)
    call card_check(d, ic, radius > 0.0_dp, 'R must be > 0, found '//real_text(radius)//' m')
  end subroutine read_circle_params

  !> The x, y data lines of a card as points [m]; at least min_points of them.
  subroutine read_points(d, ic, units, min_points, points)
    type(deck), intent(in)             :: d            !< the deck
    integer, intent(in)                :: ic           !< card index
    type(deck_units), intent(in)       :: units        !< conversion factors
    integer, intent(in)                :: min_points   !< fewest accepted points
    real(dp), allocatable, intent(out) :: points(:,:)  !< (2, npts) points [m]
    real(dp), allocatable :: values(:)
    integer :: il
    call card_check(d, ic, d%cards(ic)%ndata >= min_points, 'at least '// &
         int_text(min_points)//' data lines "x, y" are required, found '// &
         int_text(d%cards(ic)%ndata))
    allocate (points(2, d%cards(ic)%ndata))
    do il = 1, d%cards(ic)%ndata
       call data_reals(d, ic, il, values, units%length)
       if (size(values) /= 2) call data_error(d, ic, il, 'expected 2 values "x, y", found '// &
            int_text(size(values))//': '''//trim(d%cards(ic)%data(il)%text)//'''')
       points(:, il) = values
    end do
  end subroutine read_points

  !> Index of the part named by PART= of card ic, creating it if new.
  integer function define_part(d, ic, m, nparts) result(k)
    type(deck), intent(in)     :: d       !< the deck
    integer, intent(in)        :: ic      !< card index
    type(model), intent(inout) :: m       !< the model
    integer, intent(inout)     :: nparts  !< parts defined so far
    character(len=name_len) :: name
    call get_name(d, ic, 'PART', name, name_len)
    do k = 1, nparts
       if (m%parts(k)%name == name) return
    end do
    nparts = nparts + 1
    k = nparts
    m%parts(k)%name = name
    m%parts(k)%line = d%cards(ic)%line
  end function define_part

  ! ---------------------------------------------------------------- other cards

  !> Read one card other than geometry, UNITS, COEFFICIENTS and PRESSURE_DROP into m.
  subroutine read_settings_card(d, ic, units, m)
    type(deck), intent(in)       :: d      !< the deck
    integer, intent(in)          :: ic     !< card index
    type(deck_units), intent(in) :: units  !< conversion factors
    type(model), intent(inout)   :: m      !< the model
    integer, parameter :: codes_solver(2) = [solver_mumps, solver_umfpack]
    integer :: choice
    select case (d%cards(ic)%keyword)
    case ('HEADING')
       call check_params(d, ic, [character(len=kw) ::])
       if (d%cards(ic)%ndata > 0) m%title = d%cards(ic)%data(1)%text(1:title_len)
    case ('FLUID')
       call read_fluid(d, ic, m)
    case ('FLOW')
       call read_flow(d, ic, m)
    case ('MESH')
       call read_mesh(d, ic, units, m)
    case ('REFINE')
       call read_refine(d, ic, units, m)
    case ('VELOCITY', 'NOSLIP', 'TRACTION', 'OUTFLOW', 'SYMMETRY')
       call read_boundary_condition(d, ic, units, m)
    case ('STEADY')
       call check_params(d, ic, [character(len=kw) ::])
       call require_no_data(d, ic)
       m%time%steady = .true.
    case ('TRANSIENT')
       call read_transient(d, ic, m)
    case ('NEWTON')
       call read_newton(d, ic, m)
    case ('SOLVER')
       call check_params(d, ic, [character(len=kw) :: 'TYPE'])
       call require_no_data(d, ic)
       call get_choice(d, ic, 'TYPE', [character(len=kw) :: 'MUMPS', 'UMFPACK'], choice, 1)
       m%solver%kind = codes_solver(choice)
    case ('STABILIZATION')
       call read_stabilization(d, ic, m)
    case ('PROBE')
       call read_probe(d, ic, units, m)
    case ('FORCE')
       call read_force(d, ic, m)
    end select
  end subroutine read_settings_card

  !> *FLUID: density, viscosity, body force.
  subroutine read_fluid(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    call check_params(d, ic, [character(len=kw) :: 'DENSITY', 'VISCOSITY', 'BODY_FORCE_X', &
         'BODY_FORCE_Y'])
    call require_no_data(d, ic)
    call get_real(d, ic, 'DENSITY', m%fluid%density)
    call card_check(d, ic, m%fluid%density > 0.0_dp, 'DENSITY must be > 0')
    call get_real(d, ic, 'VISCOSITY', m%fluid%viscosity)
    call card_check(d, ic, m%fluid%viscosity > 0.0_dp, 'VISCOSITY must be > 0')
    call get_real(d, ic, 'BODY_FORCE_X', m%fluid%body_force(1), 0.0_dp)
    call get_real(d, ic, 'BODY_FORCE_Y', m%fluid%body_force(2), 0.0_dp)
    m%fluid%line = d%cards(ic)%line
  end subroutine read_fluid

  !> *FLOW: equations, geometry, viscous form.
  subroutine read_flow(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    integer, parameter :: codes_equations(2) = [eq_stokes, eq_navier_stokes]
    integer, parameter :: codes_geometry(2) = [geom_planar, geom_axisymmetric]
    integer, parameter :: codes_viscous(2) = [visc_laplacian, visc_stress]
    integer :: choice
    call check_params(d, ic, [character(len=kw) :: 'EQUATIONS', 'GEOMETRY', 'VISCOUS'])
    call require_no_data(d, ic)
    call get_choice(d, ic, 'EQUATIONS', [character(len=kw) :: 'STOKES', 'NAVIER_STOKES'], &
         choice, 2)
    m%fluid%equations = codes_equations(choice)
    call get_choice(d, ic, 'GEOMETRY', [character(len=kw) :: 'PLANAR', 'AXISYMMETRIC'], &
         choice, 1)
    m%fluid%geometry = codes_geometry(choice)
    call get_choice(d, ic, 'VISCOUS', [character(len=kw) :: 'LAPLACIAN', 'STRESS'], choice, 1)
    m%fluid%viscous_form = codes_viscous(choice)
  end subroutine read_flow

  !> *MESH: global size, minimum angle, snapping of curved boundaries.
  subroutine read_mesh(d, ic, units, m)
    type(deck), intent(in)       :: d      !< the deck
    integer, intent(in)          :: ic     !< card index
    type(deck_units), intent(in) :: units  !< conversion factors
    type(model), intent(inout)   :: m      !< the model
    call check_params(d, ic, [character(len=kw) :: 'SIZE', 'MIN_ANGLE', 'SNAP'])
    call require_no_data(d, ic)
    call get_real(d, ic, 'SIZE', m%mesh%size, scale=units%length)
    call card_check(d, ic, m%mesh%size > 0.0_dp, 'SIZE must be > 0')
    call get_real(d, ic, 'MIN_ANGLE', m%mesh%min_angle, default_min_angle)
    call card_check(d, ic, m%mesh%min_angle > 0.0_dp .and. m%mesh%min_angle <= max_min_angle, &
         'MIN_ANGLE must be in (0, '//real_text(max_min_angle)//'] degrees')
    call get_yes_no(d, ic, 'SNAP', m%mesh%snap_curved, .true.)
    m%mesh%line = d%cards(ic)%line
  end subroutine read_mesh

  !> *REFINE: a finer mesh near a part (the next entry of m%mesh%refine).
  subroutine read_refine(d, ic, units, m)
    type(deck), intent(in)       :: d      !< the deck
    integer, intent(in)          :: ic     !< card index
    type(deck_units), intent(in) :: units  !< conversion factors
    type(model), intent(inout)   :: m      !< the model
    call check_params(d, ic, [character(len=kw) :: 'PART', 'SIZE', 'DISTANCE', 'GROWTH'])
    call require_no_data(d, ic)
    associate (r => m%mesh%refine(card_rank(d, ic)))
      r%part = existing_part(d, ic, m)
      call get_real(d, ic, 'SIZE', r%size, scale=units%length)
      call card_check(d, ic, r%size > 0.0_dp, 'SIZE must be > 0')
      call get_real(d, ic, 'DISTANCE', r%distance, 0.0_dp, units%length)
      call card_check(d, ic, r%distance >= 0.0_dp, 'DISTANCE must be >= 0')
      call get_real(d, ic, 'GROWTH', r%growth, default_growth)
      call card_check(d, ic, r%growth >= 0.0_dp, 'GROWTH must be >= 0')
      r%line = d%cards(ic)%line
    end associate
  end subroutine read_refine

  !> *VELOCITY, *NOSLIP, *TRACTION, *OUTFLOW, *SYMMETRY: the boundary condition of a part.
  subroutine read_boundary_condition(d, ic, units, m)
    type(deck), intent(in)       :: d      !< the deck
    integer, intent(in)          :: ic     !< card index
    type(deck_units), intent(in) :: units  !< conversion factors
    type(model), intent(inout)   :: m      !< the model
    integer, parameter :: codes_profile(3) = [profile_uniform, profile_parabolic, profile_pipe]
    integer :: ip, choice
    select case (d%cards(ic)%keyword)
    case ('VELOCITY')
       call check_params(d, ic, [character(len=kw) :: 'PART', 'PROFILE', 'VX', 'VY', 'RAMP'])
    case ('TRACTION')
       call check_params(d, ic, [character(len=kw) :: 'PART', 'P', 'RAMP'])
    case default
       call check_params(d, ic, [character(len=kw) :: 'PART'])
    end select
    call require_no_data(d, ic)
    ip = existing_part(d, ic, m)
    associate (p => m%parts(ip))
      if (p%bc /= bc_unset) call card_error(d, ic, 'part '''//trim(p%name)// &
           ''' already has a boundary condition (*'//trim(keyword_at_line(d, p%bc_line))// &
           ', line '//int_text(p%bc_line)//')')
      p%bc_line = d%cards(ic)%line
      select case (d%cards(ic)%keyword)
      case ('VELOCITY')
         p%bc = bc_velocity
         call get_choice(d, ic, 'PROFILE', [character(len=kw) :: 'UNIFORM', 'PARABOLIC', 'PIPE'], &
              choice, 1)
         p%profile = codes_profile(choice)
         call get_real(d, ic, 'VX', p%velocity(1), 0.0_dp)
         call get_real(d, ic, 'VY', p%velocity(2), 0.0_dp)
         call get_real(d, ic, 'RAMP', p%ramp_time, 0.0_dp)
         call card_check(d, ic, p%ramp_time >= 0.0_dp, 'RAMP must be >= 0')
      case ('TRACTION')
         p%bc = bc_traction
         call get_real(d, ic, 'P', p%pressure, scale=units%pressure)
         call get_real(d, ic, 'RAMP', p%ramp_time, 0.0_dp)
         call card_check(d, ic, p%ramp_time >= 0.0_dp, 'RAMP must be >= 0')
      case ('NOSLIP')
         p%bc = bc_noslip
      case ('OUTFLOW')
         p%bc = bc_outflow
      case ('SYMMETRY')
         p%bc = bc_symmetry
      end select
    end associate
  end subroutine read_boundary_condition

  !> *TRANSIENT: time step, end time, output interval.
  subroutine read_transient(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    call check_params(d, ic, [character(len=kw) :: 'DT', 'END', 'OUTPUT_EVERY'])
    call require_no_data(d, ic)
    m%time%steady = .false.
    call get_real(d, ic, 'DT', m%time%dt)
    call card_check(d, ic, m%time%dt > 0.0_dp, 'DT must be > 0')
    call get_real(d, ic, 'END', m%time%end_time)
    call card_check(d, ic, m%time%end_time >= m%time%dt, 'END must be >= DT')
    call get_integer(d, ic, 'OUTPUT_EVERY', m%time%output_every, 1)
    call card_check(d, ic, m%time%output_every >= 1, 'OUTPUT_EVERY must be >= 1')
  end subroutine read_transient

  !> *NEWTON: convergence tolerances and iteration limit.
  subroutine read_newton(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    call check_params(d, ic, [character(len=kw) :: 'RTOL', 'ATOL', 'UTOL', 'MAX_ITER', 'REUSE'])
    call require_no_data(d, ic)
    call get_real(d, ic, 'RTOL', m%newton%rtol, default_rtol)
    call get_real(d, ic, 'ATOL', m%newton%atol, default_atol)
    call get_real(d, ic, 'UTOL', m%newton%utol, default_utol)
    call card_check(d, ic, m%newton%rtol >= 0.0_dp .and. m%newton%atol >= 0.0_dp .and. &
         m%newton%utol >= 0.0_dp, 'RTOL, ATOL and UTOL must be >= 0')
    call get_integer(d, ic, 'MAX_ITER', m%newton%max_iter, default_max_iter)
    call card_check(d, ic, m%newton%max_iter >= 1, 'MAX_ITER must be >= 1')
    call get_yes_no(d, ic, 'REUSE', m%newton%reuse, .true.)
  end subroutine read_newton

  !> *STABILIZATION: tau factor, element size, viscous term in the residual.
  subroutine read_stabilization(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    integer, parameter :: codes_size(3) = [hsize_diagonal, hsize_area, hsize_flow]
    integer :: choice
    call check_params(d, ic, [character(len=kw) :: 'TAU_SCALE', 'ELEMENT_SIZE', &
         'VISCOUS_RESIDUAL'])
    call require_no_data(d, ic)
    call get_real(d, ic, 'TAU_SCALE', m%stab%tau_scale, default_tau_scale)
    call card_check(d, ic, m%stab%tau_scale > 0.0_dp, 'TAU_SCALE must be > 0')
    call get_choice(d, ic, 'ELEMENT_SIZE', [character(len=kw) :: 'DIAGONAL', 'AREA', 'FLOW'], &
         choice, 2)
    m%stab%element_size = codes_size(choice)
    call get_yes_no(d, ic, 'VISCOUS_RESIDUAL', m%stab%viscous_in_residual, .true.)
  end subroutine read_stabilization

  !> *PROBE: a named point [m] (the next entry of m%probes; checked against the domain later).
  subroutine read_probe(d, ic, units, m)
    type(deck), intent(in)       :: d      !< the deck
    integer, intent(in)          :: ic     !< card index
    type(deck_units), intent(in) :: units  !< conversion factors
    type(model), intent(inout)   :: m      !< the model
    integer :: k
    call check_params(d, ic, [character(len=kw) :: 'NAME', 'X', 'Y'])
    call require_no_data(d, ic)
    k = card_rank(d, ic)
    call get_name(d, ic, 'NAME', m%probes(k)%name, name_len)
    call check_unique_name(d, ic, m%probes(k)%name)
    call get_real(d, ic, 'X', m%probes(k)%x(1), scale=units%length)
    call get_real(d, ic, 'Y', m%probes(k)%x(2), scale=units%length)
  end subroutine read_probe

  !> *FORCE: a named union of parts "a+b+c" (the next entry of m%forces).
  subroutine read_force(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    character(len=value_len) :: list
    integer :: k, n, start, plus, ip
    call check_params(d, ic, [character(len=kw) :: 'NAME', 'PARTS'])
    call require_no_data(d, ic)
    k = card_rank(d, ic)
    call get_name(d, ic, 'NAME', m%forces(k)%name, name_len)
    call check_unique_name(d, ic, m%forces(k)%name)
    call get_text(d, ic, 'PARTS', list)
    allocate (m%forces(k)%parts(count_char(list, '+') + 1))
    n = 0
    start = 1
    do while (start <= len_trim(list) + 1)
       plus = index(list(start:)//'+', '+') + start - 1
       ip = part_index(m, adjustl(list(start:plus - 1)))
       if (ip == 0) call card_error(d, ic, 'PARTS: '''//trim(adjustl(list(start:plus - 1)))// &
            ''' is not a part (parts: '//part_names(m)//')')
       if (any(m%forces(k)%parts(1:n) == ip)) call card_error(d, ic, 'PARTS: part '''// &
            trim(m%parts(ip)%name)//''' is named twice')
       n = n + 1
       m%forces(k)%parts(n) = ip
       start = plus + 1
    end do
  end subroutine read_force

  !> *COEFFICIENTS: drag/lift coefficients of a force set.
  subroutine read_coefficients(d, ic, units, m)
    type(deck), intent(in)       :: d      !< the deck
    integer, intent(in)          :: ic     !< card index
    type(deck_units), intent(in) :: units  !< conversion factors
    type(model), intent(inout)   :: m      !< the model
    character(len=name_len) :: name
    call check_params(d, ic, [character(len=kw) :: 'FORCE', 'UREF', 'LREF'])
    call require_no_data(d, ic)
    call get_name(d, ic, 'FORCE', name, name_len)
    m%coefficients%force = force_index(m, name)
    call card_check(d, ic, m%coefficients%force > 0, 'FORCE='//trim(name)// &
         ' is not a force set (*FORCE cards: '//force_names(m)//')')
    call get_real(d, ic, 'UREF', m%coefficients%uref)
    call card_check(d, ic, m%coefficients%uref > 0.0_dp, 'UREF must be > 0')
    call get_real(d, ic, 'LREF', m%coefficients%lref, scale=units%length)
    call card_check(d, ic, m%coefficients%lref > 0.0_dp, 'LREF must be > 0')
    m%coefficients%active = .true.
  end subroutine read_coefficients

  !> *PRESSURE_DROP: p(FROM) - p(TO) between two probes (the next entry of m%pressure_drops).
  subroutine read_pressure_drop(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    character(len=name_len) :: name
    integer :: k
    call check_params(d, ic, [character(len=kw) :: 'NAME', 'FROM', 'TO'])
    call require_no_data(d, ic)
    k = card_rank(d, ic)
    call get_name(d, ic, 'NAME', m%pressure_drops(k)%name, name_len)
    call check_unique_name(d, ic, m%pressure_drops(k)%name)
    call get_name(d, ic, 'FROM', name, name_len)
    m%pressure_drops(k)%from = probe_index(m, name)
    call card_check(d, ic, m%pressure_drops(k)%from > 0, 'FROM='//trim(name)// &
         ' is not a probe (probes: '//probe_names(m)//')')
    call get_name(d, ic, 'TO', name, name_len)
    m%pressure_drops(k)%to = probe_index(m, name)
    call card_check(d, ic, m%pressure_drops(k)%to > 0, 'TO='//trim(name)// &
         ' is not a probe (probes: '//probe_names(m)//')')
  end subroutine read_pressure_drop

  ! ---------------------------------------------------------------- final checks

  !> Fail on the first part that no boundary-condition card names.
  subroutine check_parts_have_bc(d, m)
    type(deck), intent(in)  :: d  !< the deck
    type(model), intent(in) :: m  !< the model
    integer :: ip
    do ip = 1, size(m%parts)
       if (m%parts(ip)%bc == bc_unset) call deck_file_error(d, 'part '''// &
            trim(m%parts(ip)%name)//''' (line '//int_text(m%parts(ip)%line)// &
            ') has no boundary condition (*VELOCITY, *NOSLIP, *TRACTION, *OUTFLOW or *SYMMETRY)')
    end do
  end subroutine check_parts_have_bc

  !> Fail on the first probe that does not lie inside the fluid domain.
  subroutine check_probes(d, m)
    type(deck), intent(in)  :: d  !< the deck
    type(model), intent(in) :: m  !< the model (geometry checked)
    integer :: ic, k
    do ic = 1, d%ncards
       if (d%cards(ic)%keyword /= 'PROBE') cycle
       k = card_rank(d, ic)
       call card_check(d, ic, point_in_fluid(m, m%probes(k)%x), 'probe '''// &
            trim(m%probes(k)%name)//''' at ('//real_text(m%probes(k)%x(1))//', '// &
            real_text(m%probes(k)%x(2))//') m is not inside the fluid domain')
    end do
  end subroutine check_probes

  ! ---------------------------------------------------------------- helpers

  !> Index of the existing part named by PART= of card ic; an error listing the parts if none.
  integer function existing_part(d, ic, m) result(ip)
    type(deck), intent(in)  :: d   !< the deck
    integer, intent(in)     :: ic  !< card index
    type(model), intent(in) :: m   !< the model (parts defined)
    character(len=name_len) :: name
    call get_name(d, ic, 'PART', name, name_len)
    ip = part_index(m, name)
    if (ip == 0) call card_error(d, ic, 'PART='//trim(name)//' is not a part (parts: '// &
         part_names(m)//')')
  end function existing_part

  !> Fail if another card of the same keyword before ic has the same NAME=.
  subroutine check_unique_name(d, ic, name)
    type(deck), intent(in)       :: d     !< the deck
    integer, intent(in)          :: ic    !< card index
    character(len=*), intent(in) :: name  !< its name, lower case
    character(len=value_len) :: other
    integer :: jc
    do jc = 1, ic - 1
       if (d%cards(jc)%keyword /= d%cards(ic)%keyword) cycle
       call get_text(d, jc, 'NAME', other)
       if (lower_case(other) == name) call card_error(d, ic, 'NAME='//trim(name)// &
            ' is already used by the card at line '//int_text(d%cards(jc)%line))
    end do
  end subroutine check_unique_name

  !> 1 + the number of cards before ic with the same keyword as ic.
  integer function card_rank(d, ic) result(rank)
    type(deck), intent(in) :: d   !< the deck
    integer, intent(in)    :: ic  !< card index
    integer :: jc
    rank = 1
    do jc = 1, ic - 1
       if (d%cards(jc)%keyword == d%cards(ic)%keyword) rank = rank + 1
    end do
  end function card_rank

  !> Keyword of the card at a deck line ('?' if none).
  function keyword_at_line(d, line) result(keyword)
    type(deck), intent(in) :: d         !< the deck
    integer, intent(in)    :: line      !< deck line
    character(len=key_len) :: keyword   !< the card's keyword
    integer :: ic
    keyword = '?'
    do ic = 1, d%ncards
       if (d%cards(ic)%line == line) keyword = d%cards(ic)%keyword
    end do
  end function keyword_at_line

  !> Number of occurrences of a character in a text.
  pure integer function count_char(text, c) result(n)
    character(len=*), intent(in) :: text  !< the text
    character, intent(in)        :: c     !< the character
    integer :: i
    n = 0
    do i = 1, len_trim(text)
       if (text(i:i) == c) n = n + 1
    end do
  end function count_char

  !> "a, b, c": the names of the parts.
  function part_names(m) result(list)
    type(model), intent(in) :: m            !< the model
    character(len=:), allocatable :: list
    integer :: k
    list = ''
    do k = 1, size(m%parts)
       if (len_trim(m%parts(k)%name) == 0) cycle
       if (len(list) > 0) list = list//', '
       list = list//trim(m%parts(k)%name)
    end do
  end function part_names

  !> "a, b, c": the names of the probes.
  function probe_names(m) result(list)
    type(model), intent(in) :: m            !< the model
    character(len=:), allocatable :: list
    integer :: k
    list = ''
    do k = 1, size(m%probes)
       if (k > 1) list = list//', '
       list = list//trim(m%probes(k)%name)
    end do
  end function probe_names

  !> "a, b, c": the names of the force sets.
  function force_names(m) result(list)
    type(model), intent(in) :: m            !< the model
    character(len=:), allocatable :: list
    integer :: k
    list = ''
    do k = 1, size(m%forces)
       if (k > 1) list = list//', '
       list = list//trim(m%forces(k)%name)
    end do
  end function force_names
end module deck_model
