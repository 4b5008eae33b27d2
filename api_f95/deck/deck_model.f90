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
       hsize_flow, solver_mumps, solver_umfpack, coupling_monolithic, coupling_partitioned, &
       solid_spec, solid_load, mat_svk, mat_neohooke, &
       mat_viscoelastic, form_displacement, form_mean_dilatation, form_incompressible, &
       shape_disk, shape_rectangle, scheme_euler, scheme_trapezoidal, contact_linear, &
       contact_barrier, passage_spec, arrest_by_nodes, arrest_by_centroid
  use model_types, only: remesh_every_step, remesh_on_demand
  use deck_reader, only: deck, key_len, value_len, read_deck, check_params, get_real, &
       get_integer, get_text, get_choice, get_yes_no, get_name, card_check, card_error, &
       data_error, deck_file_error, deck_line_error, data_reals, require_no_data, lower_case, int_text, &
       real_text, is_valid_name, location_error, has_param, parameter_pairs
  use geometry_check, only: check_geometry, point_in_fluid
  implicit none
  private
  public :: read_model, part_index, probe_index, force_index, solid_index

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
  integer, parameter :: default_contour = 32              !< *DISK CONTOUR
  integer, parameter :: default_layers = 4                !< *DISK LAYERS
  integer, parameter :: min_contour = 8                   !< fewest *DISK CONTOUR nodes
  integer, parameter :: contour_multiple = 4              !< CONTOUR/4 core quads per side
  integer, parameter :: axisymmetric_contour_multiple = 8 !< half disk: core n x n/2, n even
  real(dp), parameter :: incompressible_poisson = 0.5_dp  !< NU of FORMULATION=INCOMPRESSIBLE
  real(dp), parameter :: solid_relative_tolerance = 1.0e-9_dp  !< length tolerance / solid size
  real(dp), parameter :: default_contact_distance = 0.75e-6_dp  !< *CONTACT DISTANCE [m]
  real(dp), parameter :: default_contact_stiffness = 100.0_dp   !< *CONTACT PRESSURE / largest E [-]
  real(dp), parameter :: default_contact_search = 2.0_dp        !< *CONTACT SEARCH [-]
  real(dp), parameter :: default_contact_onset = 0.1_dp         !< *CONTACT ONSET (LINEAR) [-]
  real(dp), parameter :: default_contact_axis = 0.5_dp          !< *CONTACT AXIS [-]
  real(dp), parameter :: default_arrest_fraction = 0.01_dp      !< *PASSAGE ARREST_FRACTION [-]
  integer, parameter :: default_arrest_steps = 10               !< *PASSAGE ARREST_TIME / DT [-]
  real(dp), parameter :: default_move_fraction = 0.3_dp   !< *REMESH MOVE_FRACTION [-]
  real(dp), parameter :: default_min_quality = 0.2_dp     !< *REMESH MIN_QUALITY [-]

  character(len=kw), parameter :: known_keywords(*) = [character(len=kw) :: 'HEADING', 'UNITS', &
       'FLUID', 'FLOW', 'POLYLINE', 'ARC', 'CIRCLE', 'POLYGON', 'MESH', 'REFINE', 'VELOCITY', &
       'NOSLIP', 'TRACTION', 'OUTFLOW', 'SYMMETRY', 'STEADY', 'TRANSIENT', 'NEWTON', 'SOLVER', &
       'STABILIZATION', 'PROBE', 'FORCE', 'COEFFICIENTS', 'PRESSURE_DROP', 'SOLID', 'DISK', &
       'RECTANGLE', 'CLAMP', 'SUPPORT', 'SOLID_LOAD', 'TRACK', 'ANCHOR', 'INITIAL_VELOCITY', &
       'COUPLING', 'CONTACT', 'PASSAGE', 'REMESH']
  !> Cards that may appear at most once.
  character(len=kw), parameter :: single_keywords(*) = [character(len=kw) :: 'HEADING', 'UNITS', &
       'FLUID', 'FLOW', 'MESH', 'STEADY', 'TRANSIENT', 'NEWTON', 'SOLVER', 'STABILIZATION', &
       'COEFFICIENTS', 'CONTACT', 'REMESH']
  !> Cards that describe the fluid: refused in a solid-only deck (no outer boundary).
  character(len=kw), parameter :: fluid_keywords(*) = [character(len=kw) :: 'FLUID', 'CIRCLE', &
       'POLYGON', 'MESH', 'REFINE', 'VELOCITY', 'NOSLIP', 'TRACTION', 'OUTFLOW', 'SYMMETRY', &
       'STABILIZATION', 'PROBE', 'FORCE', 'COEFFICIENTS', 'PRESSURE_DROP']
  !> EDGE= of *CLAMP and *SOLID_LOAD: rectangle edges, then the disk's contour.
  character(len=kw), parameter :: edge_keywords(*) = [character(len=kw) :: 'LEFT', 'RIGHT', &
       'BOTTOM', 'TOP', 'CONTOUR']
  integer, parameter :: rectangle_edges = 4               !< the first 4 of edge_keywords

  !> Conversion factors from deck units to SI.
  type :: deck_units
     real(dp) :: length = 1.0_dp    !< metres per deck length unit
     real(dp) :: pressure = 1.0_dp  !< pascals per deck pressure unit
  end type deck_units

contains

  !> Read the deck `path` into m, converted to SI and fully validated (exit 2 on any error).
  subroutine read_model(path, m, overrides)
    character(len=*), intent(in) :: path  !< deck file
    type(model), intent(out)     :: m     !< the model the deck describes [SI]
    character(len=*), intent(in), optional :: overrides(:)  !< "NAME=VALUE" deck parameter
                                                            !< overrides (--set)
    type(deck) :: d
    type(deck_units) :: units
    integer :: ic, nparts
    call read_deck(path, routine_name, d, overrides)
    call parameter_pairs(d, m%parameters)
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
    call read_solids(d, units, m)
    call check_parts_have_bc(d, m)
    if (size(m%pieces) > 0) call check_geometry(m)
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

  !> Index of the solid called `name` (case-insensitive) in m%solids, 0 if there is none.
  integer function solid_index(m, name) result(k)
    type(model), intent(in)      :: m     !< the model
    character(len=*), intent(in) :: name  !< solid name
    do k = 1, size(m%solids)
       if (m%solids(k)%name == lower_case(name)) return
    end do
    k = 0
  end function solid_index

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

  !> A model with a fluid (an outer boundary, with or without solids) needs *FLUID, *MESH and
  !> the outer boundary (*POLYLINE / *ARC); a solid-only model (*SOLID cards, no outer
  !> boundary) takes no fluid card.
  subroutine check_required_cards(d)
    type(deck), intent(in) :: d  !< the deck
    if (count_cards(d, 'SOLID') > 0 .and. count_cards(d, 'POLYLINE') + &
         count_cards(d, 'ARC') == 0) then
       call check_solid_only_cards(d)
       return
    end if
    if (count_cards(d, 'FLUID') == 0) call deck_file_error(d, 'card *FLUID is required')
    if (count_cards(d, 'MESH') == 0) call deck_file_error(d, 'card *MESH is required')
    if (count_cards(d, 'POLYLINE') + count_cards(d, 'ARC') == 0) call deck_file_error(d, &
         'the outer boundary is missing: at least one *POLYLINE or *ARC card is required '// &
         '(or *SOLID cards alone, for a solid-only model)')
  end subroutine check_required_cards

  !> Solid-only deck: fail on fluid cards and on a *FLOW card with more than GEOMETRY.
  subroutine check_solid_only_cards(d)
    type(deck), intent(in) :: d  !< the deck
    integer :: ic
    do ic = 1, d%ncards
       if (any(fluid_keywords == d%cards(ic)%keyword)) call card_error(d, ic, 'the deck has '// &
            'no outer boundary (*POLYLINE / *ARC): a solid-only model takes no fluid cards')
       if (d%cards(ic)%keyword == 'FLOW' .and. (has_param(d, ic, 'EQUATIONS') .or. &
            has_param(d, ic, 'VISCOUS'))) call card_error(d, ic, 'a solid-only model (no '// &
            'outer boundary) takes only GEOMETRY on *FLOW')
    end do
  end subroutine check_solid_only_cards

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
       call check_params(d, ic, [character(len=kw) :: 'LOAD_STEPS'])
       call require_no_data(d, ic)
       m%time%steady = .true.
       call get_integer(d, ic, 'LOAD_STEPS', m%time%load_steps, 1)
       call card_check(d, ic, m%time%load_steps >= 1, 'LOAD_STEPS must be >= 1, found '// &
            int_text(m%time%load_steps))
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
    case ('COUPLING')
       call check_params(d, ic, [character(len=kw) :: 'TYPE', 'PRESSURE'])
       call require_no_data(d, ic)
       call get_choice(d, ic, 'TYPE', [character(len=kw) :: 'MONOLITHIC', 'PARTITIONED'], choice, 1)
       m%time%coupling = merge(coupling_monolithic, coupling_partitioned, choice == 1)
       call get_choice(d, ic, 'PRESSURE', [character(len=kw) :: 'FOLLOWER', 'FROZEN'], choice, 1)
       m%time%follower_pressure = choice == 1
    case ('REMESH')
       call read_remesh(d, ic, m)
    case ('INITIAL_VELOCITY')
       call check_params(d, ic, [character(len=kw) :: 'VX', 'VY'])
       call require_no_data(d, ic)
       call get_real(d, ic, 'VX', m%initial_velocity(1), 0.0_dp)
       call get_real(d, ic, 'VY', m%initial_velocity(2), 0.0_dp)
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
    call check_params(d, ic, [character(len=kw) :: 'SIZE', 'MIN_ANGLE', 'SNAP', 'SOLID_GROWTH'])
    call require_no_data(d, ic)
    call get_real(d, ic, 'SIZE', m%mesh%size, scale=units%length)
    call card_check(d, ic, m%mesh%size > 0.0_dp, 'SIZE must be > 0')
    call get_real(d, ic, 'MIN_ANGLE', m%mesh%min_angle, default_min_angle)
    call card_check(d, ic, m%mesh%min_angle > 0.0_dp .and. m%mesh%min_angle <= max_min_angle, &
         'MIN_ANGLE must be in (0, '//real_text(max_min_angle)//'] degrees')
    call get_yes_no(d, ic, 'SNAP', m%mesh%snap_curved, .true.)
    call get_real(d, ic, 'SOLID_GROWTH', m%mesh%solid_growth, default_growth)
    call card_check(d, ic, m%mesh%solid_growth > 0.0_dp, 'SOLID_GROWTH must be > 0')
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

  !> *TRANSIENT: time step, end time, output interval, time scheme of the solids.
  subroutine read_transient(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    integer, parameter :: codes_scheme(2) = [scheme_euler, scheme_trapezoidal]
    integer :: choice
    call check_params(d, ic, [character(len=kw) :: 'DT', 'END', 'OUTPUT_EVERY', 'SCHEME', 'DT_MIN', &
         'MAX_MOVE'])
    call require_no_data(d, ic)
    m%time%steady = .false.
    call get_real(d, ic, 'DT', m%time%dt)
    call card_check(d, ic, m%time%dt > 0.0_dp, 'DT must be > 0')
    call get_real(d, ic, 'END', m%time%end_time)
    call card_check(d, ic, m%time%end_time >= m%time%dt, 'END must be >= DT')
    call get_integer(d, ic, 'OUTPUT_EVERY', m%time%output_every, 1)
    call card_check(d, ic, m%time%output_every >= 1, 'OUTPUT_EVERY must be >= 1')
    call get_choice(d, ic, 'SCHEME', [character(len=kw) :: 'EULER', 'TRAPEZOIDAL'], choice, 1)
    m%time%scheme = codes_scheme(choice)
    call get_real(d, ic, 'DT_MIN', m%time%dt_min, m%time%dt / 1024.0_dp)
    call card_check(d, ic, m%time%dt_min > 0.0_dp .and. m%time%dt_min <= m%time%dt, &
         'DT_MIN must be > 0 and <= DT')
    call get_real(d, ic, 'MAX_MOVE', m%time%max_move, 0.0_dp)
    call card_check(d, ic, m%time%max_move >= 0.0_dp, 'MAX_MOVE must be >= 0 (0: fixed DT)')
  end subroutine read_transient

  !> *REMESH: when the fluid mesh of an FSI run is rebuilt (every step, or on demand with ALE
  !> motion in between) and the on-demand criterion.
  subroutine read_remesh(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    integer, parameter :: codes_strategy(2) = [remesh_every_step, remesh_on_demand]
    integer :: choice
    call check_params(d, ic, [character(len=kw) :: 'STRATEGY', 'MOVE_FRACTION', 'MIN_QUALITY'])
    call require_no_data(d, ic)
    call get_choice(d, ic, 'STRATEGY', [character(len=kw) :: 'EVERY_STEP', 'ON_DEMAND'], choice, 1)
    m%remesh%strategy = codes_strategy(choice)
    call get_real(d, ic, 'MOVE_FRACTION', m%remesh%move_fraction, default_move_fraction)
    call card_check(d, ic, m%remesh%move_fraction > 0.0_dp, 'MOVE_FRACTION must be > 0, found '// &
         real_text(m%remesh%move_fraction))
    call get_real(d, ic, 'MIN_QUALITY', m%remesh%min_quality, default_min_quality)
    call card_check(d, ic, m%remesh%min_quality >= 0.0_dp .and. m%remesh%min_quality < 1.0_dp, &
         'MIN_QUALITY must be in [0, 1), found '//real_text(m%remesh%min_quality))
  end subroutine read_remesh

  !> *NEWTON: convergence tolerances and iteration limit.
  subroutine read_newton(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    call check_params(d, ic, [character(len=kw) :: 'RTOL', 'ATOL', 'UTOL', 'MAX_ITER', 'REUSE', &
         'PREDICTOR', 'LINE_SEARCH'])
    call require_no_data(d, ic)
    call get_real(d, ic, 'RTOL', m%newton%rtol, default_rtol)
    call get_real(d, ic, 'ATOL', m%newton%atol, default_atol)
    call get_real(d, ic, 'UTOL', m%newton%utol, default_utol)
    call card_check(d, ic, m%newton%rtol >= 0.0_dp .and. m%newton%atol >= 0.0_dp .and. &
         m%newton%utol >= 0.0_dp, 'RTOL, ATOL and UTOL must be >= 0')
    call get_integer(d, ic, 'MAX_ITER', m%newton%max_iter, default_max_iter)
    call card_check(d, ic, m%newton%max_iter >= 1, 'MAX_ITER must be >= 1')
    call get_yes_no(d, ic, 'REUSE', m%newton%reuse, .true.)
    call read_newton_safeguards(d, ic, m)
  end subroutine read_newton

  !> *NEWTON PREDICTOR=YES|NO (YES): the first iterate of an FSI step extrapolated from the last
  !> two steps (fsi_predictor), or the state at the step's start; LINE_SEARCH=YES|NO (NO): a
  !> Newton step that does not reduce ||R|| is halved (newton_solver).
  subroutine read_newton_safeguards(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    call get_yes_no(d, ic, 'PREDICTOR', m%newton%predictor, .true.)
    call get_yes_no(d, ic, 'LINE_SEARCH', m%newton%line_search, .false.)
  end subroutine read_newton_safeguards

  !> *STABILIZATION: tau factor, element size, viscous term in the residual.
  subroutine read_stabilization(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    integer, parameter :: codes_size(3) = [hsize_diagonal, hsize_area, hsize_flow]
    integer :: choice
    call check_params(d, ic, [character(len=kw) :: 'TAU_SCALE', 'ELEMENT_SIZE', &
         'VISCOUS_RESIDUAL', 'TAU_DT'])
    call require_no_data(d, ic)
    call get_real(d, ic, 'TAU_SCALE', m%stab%tau_scale, default_tau_scale)
    call card_check(d, ic, m%stab%tau_scale > 0.0_dp, 'TAU_SCALE must be > 0')
    call get_choice(d, ic, 'ELEMENT_SIZE', [character(len=kw) :: 'DIAGONAL', 'AREA', 'FLOW'], &
         choice, 2)
    m%stab%element_size = codes_size(choice)
    call get_yes_no(d, ic, 'VISCOUS_RESIDUAL', m%stab%viscous_in_residual, .true.)
    call get_yes_no(d, ic, 'TAU_DT', m%stab%tau_dt, .true.)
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

  ! ---------------------------------------------------------------- solid cards

  !> Read the solid cards into m%solids and m%tracks (after the settings cards: the geometry
  !> of *FLOW decides whether disks are half disks): *SOLID, then the shape cards *DISK and
  !> *RECTANGLE (one per solid), then *CLAMP, *SOLID_LOAD and *TRACK, in any deck order.
  subroutine read_solids(d, units, m)
    type(deck), intent(in)       :: d      !< the deck
    type(deck_units), intent(in) :: units  !< conversion factors
    type(model), intent(inout)   :: m      !< the model (settings read)
    integer :: ic, k
    allocate (m%solids(count_cards(d, 'SOLID')), m%tracks(count_cards(d, 'TRACK')))
    do ic = 1, d%ncards
       if (d%cards(ic)%keyword == 'SOLID') call read_solid(d, ic, units, m%solids(card_rank(d, ic)))
    end do
    do ic = 1, d%ncards
       select case (d%cards(ic)%keyword)
       case ('DISK')
          call read_disk(d, ic, units, m)
       case ('RECTANGLE')
          call read_rectangle(d, ic, units, m)
       end select
    end do
    do k = 1, size(m%solids)
       if (m%solids(k)%shape == 0) call location_error(d%routine, d%file, m%solids(k)%line, &
            'SOLID', 'solid '''//trim(m%solids(k)%name)//''' has no shape (a *DISK or '// &
            '*RECTANGLE card with SOLID='//trim(m%solids(k)%name)//')')
    end do
    do ic = 1, d%ncards
       if (d%cards(ic)%keyword == 'CLAMP') call read_clamp(d, ic, m)
       if (d%cards(ic)%keyword == 'SUPPORT') call read_support(d, ic, m)
       if (d%cards(ic)%keyword == 'ANCHOR') call read_anchor(d, ic, units, m)
    end do
    do ic = 1, d%ncards
       select case (d%cards(ic)%keyword)
       case ('SOLID_LOAD')
          call read_solid_load(d, ic, units, m)
       case ('TRACK')
          call read_track(d, ic, units, m)
       end select
    end do
    allocate (m%passages(count_cards(d, 'PASSAGE')))
    do ic = 1, d%ncards
       select case (d%cards(ic)%keyword)
       case ('CONTACT')
          call read_contact(d, ic, units, m)
       case ('PASSAGE')
          call read_passage(d, ic, units, m, m%passages(card_rank(d, ic)))
       end select
    end do
  end subroutine read_solids

  !> *CONTACT: elastic supports between bodies and against the NOSLIP walls (docs/theory.md 4).
  subroutine read_contact(d, ic, units, m)
    type(deck), intent(in)       :: d      !< the deck
    integer, intent(in)          :: ic     !< card index
    type(deck_units), intent(in) :: units  !< conversion factors
    type(model), intent(inout)   :: m      !< the model (solids read)
    integer, parameter :: codes_law(2) = [contact_linear, contact_barrier]
    integer :: choice
    call check_params(d, ic, [character(len=kw) :: 'DISTANCE', 'PRESSURE', 'LAW', 'SEARCH', &
         'WALLS', 'BODIES', 'ONSET', 'AXIS', 'WALL_ENDS'])
    call require_no_data(d, ic)
    call card_check(d, ic, size(m%solids) > 0, 'needs at least one *SOLID')
    m%contact%active = .true.
    m%contact%line = d%cards(ic)%line
    call get_real(d, ic, 'DISTANCE', m%contact%distance, default_contact_distance / &
         units%length, scale=units%length)
    call card_check(d, ic, m%contact%distance > 0.0_dp, 'DISTANCE must be > 0')
    call get_real(d, ic, 'PRESSURE', m%contact%pressure, default_contact_stiffness * &
         maxval(m%solids%young) / units%pressure, scale=units%pressure)
    call card_check(d, ic, m%contact%pressure > 0.0_dp, 'PRESSURE must be > 0')
    call get_choice(d, ic, 'LAW', [character(len=kw) :: 'LINEAR', 'BARRIER'], choice, 1)
    m%contact%law = codes_law(choice)
    call get_real(d, ic, 'ONSET', m%contact%onset, merge(default_contact_onset, 0.0_dp, &
         m%contact%law == contact_linear))
    call card_check(d, ic, m%contact%onset >= 0.0_dp .and. m%contact%onset < 1.0_dp, &
         'ONSET must be in [0, 1) (a fraction of DISTANCE)')
    call card_check(d, ic, m%contact%onset == 0.0_dp .or. m%contact%law == contact_linear, &
         'ONSET is a parameter of LAW=LINEAR only')
    call get_real(d, ic, 'SEARCH', m%contact%search, default_contact_search)
    call card_check(d, ic, m%contact%search >= 1.0_dp, 'SEARCH must be >= 1 (a multiple of DISTANCE)')
    call get_real(d, ic, 'AXIS', m%contact%axis, default_contact_axis)
    call card_check(d, ic, m%contact%axis >= 0.0_dp .and. m%contact%axis <= 1.0_dp, &
         'AXIS must be in [0, 1] (a fraction of DISTANCE; 0: no supports against the axis)')
    call get_yes_no(d, ic, 'WALLS', m%contact%walls, .true.)
    call get_yes_no(d, ic, 'BODIES', m%contact%bodies, .true.)
    call card_check(d, ic, m%contact%walls .or. m%contact%bodies, 'WALLS=NO and BODIES=NO '// &
         'leave nothing to interact')
    call get_choice(d, ic, 'WALL_ENDS', [character(len=kw) :: 'RADIAL', 'SEGMENT'], choice, 1)
    m%contact%wall_ends_segment = choice == 2
  end subroutine read_contact

  !> *PASSAGE: when a solid counts as passed (its rear beyond X) or arrested (at rest).
  subroutine read_passage(d, ic, units, m, ps)
    type(deck), intent(in)          :: d      !< the deck
    integer, intent(in)             :: ic     !< card index
    type(deck_units), intent(in)    :: units  !< conversion factors
    type(model), intent(inout)      :: m      !< the model (solids read)
    type(passage_spec), intent(out) :: ps     !< the criterion [SI]
    integer :: choice, j
    logical :: stop_run
    call check_params(d, ic, [character(len=kw) :: 'SOLID', 'X', 'DIRECTION', &
         'ARREST_FRACTION', 'ARREST_TIME', 'ARREST_MEASURE', 'STOP'])
    call require_no_data(d, ic)
    ps%line = d%cards(ic)%line
    ps%solid = existing_solid(d, ic, m)
    do j = 1, card_rank(d, ic) - 1
       call card_check(d, ic, m%passages(j)%solid /= ps%solid, 'solid '''// &
            trim(m%solids(ps%solid)%name)//''' has a *PASSAGE card already (line '// &
            int_text(m%passages(j)%line)//')')
    end do
    call get_real(d, ic, 'X', ps%pass_x, scale=units%length)
    call get_choice(d, ic, 'DIRECTION', [character(len=kw) :: '+X', '-X'], choice, 1)
    ps%direction = merge(1, -1, choice == 1)
    call get_real(d, ic, 'ARREST_FRACTION', ps%arrest_fraction, default_arrest_fraction)
    call card_check(d, ic, ps%arrest_fraction > 0.0_dp .and. ps%arrest_fraction < 1.0_dp, &
         'ARREST_FRACTION must be in (0, 1)')
    call card_check(d, ic, .not. m%time%steady, 'needs a *TRANSIENT run')
    call get_real(d, ic, 'ARREST_TIME', ps%arrest_time, default_arrest_steps * m%time%dt)
    call card_check(d, ic, ps%arrest_time > 0.0_dp, 'ARREST_TIME must be > 0 [s]')
    call get_choice(d, ic, 'ARREST_MEASURE', [character(len=kw) :: 'NODES', 'CENTROID'], &
         choice, 1)
    ps%measure = merge(arrest_by_nodes, arrest_by_centroid, choice == 1)
    call get_yes_no(d, ic, 'STOP', stop_run, .true.)
    if (.not. stop_run) m%stop_when_decided = .false.
  end subroutine read_passage

  !> *SOLID: name, material law, density, elastic and viscous constants, formulation, gravity.
  subroutine read_solid(d, ic, units, s)
    type(deck), intent(in)        :: d      !< the deck
    integer, intent(in)           :: ic     !< card index
    type(deck_units), intent(in)  :: units  !< conversion factors
    type(solid_spec), intent(out) :: s      !< the solid [SI]
    integer, parameter :: codes_material(3) = [mat_svk, mat_neohooke, mat_viscoelastic]
    integer, parameter :: codes_form(3) = [form_displacement, form_mean_dilatation, &
         form_incompressible]
    integer, parameter :: choice_neohooke = 2, choice_displacement = 1, choice_mean_dilatation = 2
    integer :: choice, default_form
    call check_params(d, ic, [character(len=kw) :: 'NAME', 'MATERIAL', 'DENSITY', 'E', 'NU', &
         'ETA', 'FORMULATION', 'GX', 'GY', 'REZONE', 'REZONE_SMOOTHING', &
         'REZONE_MODE'])
    call require_no_data(d, ic)
    call get_name(d, ic, 'NAME', s%name, name_len)
    call check_unique_name(d, ic, s%name)
    s%line = d%cards(ic)%line
    call get_choice(d, ic, 'MATERIAL', [character(len=kw) :: 'SVK', 'NEOHOOKE', 'VISCOELASTIC'], &
         choice, choice_neohooke)
    s%material = codes_material(choice)
    call get_real(d, ic, 'DENSITY', s%density)
    call card_check(d, ic, s%density > 0.0_dp, 'DENSITY must be > 0, found '//real_text(s%density))
    call get_real(d, ic, 'E', s%young, scale=units%pressure)
    call card_check(d, ic, s%young > 0.0_dp, 'E must be > 0, found '//real_text(s%young)//' Pa')
    default_form = choice_mean_dilatation
    if (s%material == mat_svk) default_form = choice_displacement
    call get_choice(d, ic, 'FORMULATION', [character(len=kw) :: 'DISPLACEMENT', &
         'MEAN_DILATATION', 'INCOMPRESSIBLE'], choice, default_form)
    s%formulation = codes_form(choice)
    call card_check(d, ic, .not. (s%material == mat_svk .and. s%formulation == &
         form_incompressible), 'MATERIAL=SVK cannot be FORMULATION=INCOMPRESSIBLE (use '// &
         'NEOHOOKE or VISCOELASTIC)')
    call read_poisson(d, ic, s)
    call get_real(d, ic, 'ETA', s%viscosity, 0.0_dp)
    call card_check(d, ic, s%viscosity >= 0.0_dp, 'ETA must be >= 0')
    if (s%material == mat_viscoelastic) then
       call card_check(d, ic, s%viscosity > 0.0_dp, 'MATERIAL=VISCOELASTIC needs ETA > 0 [Pa s]')
    else
       call card_check(d, ic, s%viscosity == 0.0_dp, 'ETA is used only by '// &
            'MATERIAL=VISCOELASTIC, found ETA='//real_text(s%viscosity)//' Pa s')
    end if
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

  !> *DISK: centre, radius, contour nodes and ring layers of a solid's O-grid mesh.
  subroutine read_disk(d, ic, units, m)
    type(deck), intent(in)       :: d      !< the deck
    integer, intent(in)          :: ic     !< card index
    type(deck_units), intent(in) :: units  !< conversion factors
    type(model), intent(inout)   :: m      !< the model (solids read)
    character(len=:), allocatable :: context
    integer :: k, multiple
    call check_params(d, ic, [character(len=kw) :: 'SOLID', 'CX', 'CY', 'R', 'CONTOUR', 'LAYERS'])
    call require_no_data(d, ic)
    call claim_solid_shape(d, ic, m, k)
    associate (s => m%solids(k))
      s%shape = shape_disk
      call read_circle_params(d, ic, units, s%center, s%radius)
      call get_integer(d, ic, 'CONTOUR', s%n_contour, default_contour)
      call get_integer(d, ic, 'LAYERS', s%n_layers, default_layers)
      call card_check(d, ic, s%n_layers >= 1, 'LAYERS must be >= 1, found '// &
           int_text(s%n_layers))
      context = ''
      if (m%fluid%geometry == geom_axisymmetric) then
         multiple = axisymmetric_contour_multiple
         context = ' in an axisymmetric model'
         call card_check(d, ic, abs(s%center(2)) <= solid_relative_tolerance * s%radius, &
              'CY must be 0 in an axisymmetric model (the solid is the half disk y >= 0 '// &
              'centred on the axis), found CY='//real_text(s%center(2))//' m')
         s%center(2) = 0.0_dp
      else
         multiple = contour_multiple
      end if
      call card_check(d, ic, s%n_contour >= min_contour .and. mod(s%n_contour, multiple) == 0, &
           'CONTOUR must be a multiple of '//int_text(multiple)//' and >= '// &
           int_text(min_contour)//context//', found '//int_text(s%n_contour))
    end associate
  end subroutine read_disk

  !> *RECTANGLE: corners and quads along x and y of a solid's mesh.
  subroutine read_rectangle(d, ic, units, m)
    type(deck), intent(in)       :: d      !< the deck
    integer, intent(in)          :: ic     !< card index
    type(deck_units), intent(in) :: units  !< conversion factors
    type(model), intent(inout)   :: m      !< the model (solids read)
    integer :: k
    call check_params(d, ic, [character(len=kw) :: 'SOLID', 'X0', 'Y0', 'X1', 'Y1', 'NX', 'NY'])
    call require_no_data(d, ic)
    call claim_solid_shape(d, ic, m, k)
    associate (s => m%solids(k))
      s%shape = shape_rectangle
      call get_real(d, ic, 'X0', s%corner0(1), scale=units%length)
      call get_real(d, ic, 'Y0', s%corner0(2), scale=units%length)
      call get_real(d, ic, 'X1', s%corner1(1), scale=units%length)
      call get_real(d, ic, 'Y1', s%corner1(2), scale=units%length)
      call card_check(d, ic, s%corner1(1) > s%corner0(1), 'X1 must be > X0, found X0='// &
           real_text(s%corner0(1))//', X1='//real_text(s%corner1(1))//' m')
      call card_check(d, ic, s%corner1(2) > s%corner0(2), 'Y1 must be > Y0, found Y0='// &
           real_text(s%corner0(2))//', Y1='//real_text(s%corner1(2))//' m')
      call get_integer(d, ic, 'NX', s%nx)
      call get_integer(d, ic, 'NY', s%ny)
      call card_check(d, ic, s%nx >= 1 .and. s%ny >= 1, 'NX and NY must be >= 1, found NX='// &
           int_text(s%nx)//', NY='//int_text(s%ny))
      if (m%fluid%geometry == geom_axisymmetric) call card_check(d, ic, s%corner0(2) >= 0.0_dp, &
           'an axisymmetric model needs every solid in y >= 0, found Y0='// &
           real_text(s%corner0(2))//' m')
    end associate
  end subroutine read_rectangle

  !> *CLAMP: u = v = 0 on an edge set of a solid (each edge set at most once).
  subroutine read_clamp(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model (solids and shapes read)
    character(len=name_len) :: edge
    call check_params(d, ic, [character(len=kw) :: 'SOLID', 'EDGE'])
    call require_no_data(d, ic)
    associate (s => m%solids(existing_solid(d, ic, m)))
      edge = solid_edge(d, ic, s)
      call card_check(d, ic, .not. any(s%clamped == edge), 'edge '//trim(edge)// &
           ' of solid '''//trim(s%name)//''' is already clamped by an earlier *CLAMP card')
      s%clamped = [character(len=name_len) :: s%clamped, edge]
    end associate
  end subroutine read_clamp

  !> *SUPPORT: a roller on an edge set: the X or Y displacement (and velocity) fixed to 0.
  subroutine read_support(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model (solids and shapes read)
    character(len=name_len) :: edge
    integer :: direction
    call check_params(d, ic, [character(len=kw) :: 'SOLID', 'EDGE', 'DIRECTION'])
    call require_no_data(d, ic)
    associate (s => m%solids(existing_solid(d, ic, m)))
      edge = solid_edge(d, ic, s)
      call get_choice(d, ic, 'DIRECTION', [character(len=kw) :: 'X', 'Y'], direction)
      call card_check(d, ic, .not. any(s%clamped == edge), 'edge '//trim(edge)// &
           ' of solid '''//trim(s%name)//''' is clamped already (*CLAMP)')
      if (direction == 1) then
         s%support_x = [character(len=name_len) :: s%support_x, edge]
      else
         s%support_y = [character(len=name_len) :: s%support_y, edge]
      end if
    end associate
  end subroutine read_support

  !> *ANCHOR: hold the solid node nearest to (X, Y) in the reference shape (u = v = 0 there).
  subroutine read_anchor(d, ic, units, m)
    type(deck), intent(in)       :: d      !< the deck
    integer, intent(in)          :: ic     !< card index
    type(deck_units), intent(in) :: units  !< conversion factors
    type(model), intent(inout)   :: m      !< the model (solids and shapes read)
    real(dp) :: x(2)
    call check_params(d, ic, [character(len=kw) :: 'SOLID', 'X', 'Y'])
    call require_no_data(d, ic)
    call get_real(d, ic, 'X', x(1), scale=units%length)
    call get_real(d, ic, 'Y', x(2), scale=units%length)
    associate (s => m%solids(existing_solid(d, ic, m)))
      s%anchors = reshape([reshape(s%anchors, [size(s%anchors)]), x], [2, size(s%anchors, 2) + 1])
    end associate
  end subroutine read_anchor

  !> *SOLID_LOAD: dead traction and/or follower pressure on an edge set of a solid (not clamped).
  subroutine read_solid_load(d, ic, units, m)
    type(deck), intent(in)       :: d      !< the deck
    integer, intent(in)          :: ic     !< card index
    type(deck_units), intent(in) :: units  !< conversion factors
    type(model), intent(inout)   :: m      !< the model (solids, shapes and clamps read)
    type(solid_load) :: load
    call check_params(d, ic, [character(len=kw) :: 'SOLID', 'EDGE', 'TX', 'TY', 'P', 'RAMP'])
    call require_no_data(d, ic)
    associate (s => m%solids(existing_solid(d, ic, m)))
      load%edge = solid_edge(d, ic, s)
      call card_check(d, ic, .not. any(s%clamped == load%edge), 'edge '//trim(load%edge)// &
           ' of solid '''//trim(s%name)//''' is clamped (*CLAMP): a load on it does nothing')
      call get_real(d, ic, 'TX', load%traction(1), 0.0_dp, units%pressure)
      call get_real(d, ic, 'TY', load%traction(2), 0.0_dp, units%pressure)
      call get_real(d, ic, 'P', load%pressure, 0.0_dp, units%pressure)
      call get_real(d, ic, 'RAMP', load%ramp_time, 0.0_dp)
      call card_check(d, ic, load%ramp_time >= 0.0_dp, 'RAMP must be >= 0')
      load%line = d%cards(ic)%line
      s%loads = [s%loads, load]
    end associate
  end subroutine read_solid_load

  !> *TRACK: a named material point of a solid (the next entry of m%tracks), inside its shape.
  subroutine read_track(d, ic, units, m)
    type(deck), intent(in)       :: d      !< the deck
    integer, intent(in)          :: ic     !< card index
    type(deck_units), intent(in) :: units  !< conversion factors
    type(model), intent(inout)   :: m      !< the model (solids and shapes read)
    integer :: k
    call check_params(d, ic, [character(len=kw) :: 'NAME', 'SOLID', 'X', 'Y'])
    call require_no_data(d, ic)
    k = card_rank(d, ic)
    call get_name(d, ic, 'NAME', m%tracks(k)%name, name_len, keep_case=.true.)
    call check_unique_name(d, ic, m%tracks(k)%name)
    m%tracks(k)%solid = existing_solid(d, ic, m)
    call get_real(d, ic, 'X', m%tracks(k)%x(1), scale=units%length)
    call get_real(d, ic, 'Y', m%tracks(k)%x(2), scale=units%length)
    associate (s => m%solids(m%tracks(k)%solid))
      call card_check(d, ic, point_in_solid(s, m%fluid%geometry == geom_axisymmetric, &
           m%tracks(k)%x), 'track '''//trim(m%tracks(k)%name)//''' at ('// &
           real_text(m%tracks(k)%x(1))//', '//real_text(m%tracks(k)%x(2))//') m is not '// &
           'inside solid '''//trim(s%name)//''' (*'//trim(keyword_at_line(d, s%shape_line))// &
           ', line '//int_text(s%shape_line)//')')
    end associate
  end subroutine read_track

  !> True if x lies in the closed reference shape of s (tolerance solid_relative_tolerance
  !> times its size; axisymmetric disks: the half disk y >= 0).
  logical function point_in_solid(s, axisymmetric, x) result(inside)
    type(solid_spec), intent(in) :: s             !< the solid (shape read)
    logical, intent(in)          :: axisymmetric  !< disks are half disks
    real(dp), intent(in)         :: x(2)          !< the point [m]
    real(dp) :: tol
    if (s%shape == shape_disk) then
       tol = solid_relative_tolerance * s%radius
       inside = norm2(x - s%center) <= s%radius + tol
       if (axisymmetric) inside = inside .and. x(2) >= -tol
    else
       tol = solid_relative_tolerance * norm2(s%corner1 - s%corner0)
       inside = all(x >= s%corner0 - tol) .and. all(x <= s%corner1 + tol)
    end if
  end function point_in_solid

  !> The solid named by SOLID= of shape card ic, which becomes its shape card; an error if the
  !> solid has a shape already.
  subroutine claim_solid_shape(d, ic, m, k)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model (solids read); the solid's shape line is set
    integer, intent(out)       :: k   !< index of the solid in m%solids
    k = existing_solid(d, ic, m)
    associate (s => m%solids(k))
      if (s%shape /= 0) call card_error(d, ic, 'solid '''//trim(s%name)// &
           ''' already has a shape (*'//trim(keyword_at_line(d, s%shape_line))//', line '// &
           int_text(s%shape_line)//'): one *DISK or *RECTANGLE per solid')
      s%shape_line = d%cards(ic)%line
    end associate
  end subroutine claim_solid_shape

  !> Index of the existing solid named by SOLID= of card ic; an error listing the solids if none.
  integer function existing_solid(d, ic, m) result(k)
    type(deck), intent(in)  :: d   !< the deck
    integer, intent(in)     :: ic  !< card index
    type(model), intent(in) :: m   !< the model (solids read)
    character(len=name_len) :: name
    call get_name(d, ic, 'SOLID', name, name_len)
    k = solid_index(m, name)
    if (k == 0) call card_error(d, ic, 'SOLID='//trim(name)//' is not a solid (*SOLID cards: '// &
         solid_names(m)//')')
  end function existing_solid

  !> EDGE= of card ic as an edge-set name of solid s (lower case); an error if s has no such edge.
  function solid_edge(d, ic, s) result(edge)
    type(deck), intent(in)       :: d     !< the deck
    integer, intent(in)          :: ic    !< card index
    type(solid_spec), intent(in) :: s     !< the solid (shape read)
    character(len=name_len) :: edge       !< left, right, bottom, top or contour
    integer :: choice
    call get_choice(d, ic, 'EDGE', edge_keywords, choice)
    if (s%shape == shape_rectangle) then
       call card_check(d, ic, choice <= rectangle_edges, 'EDGE='// &
            trim(edge_keywords(choice))//' is not an edge of solid '''//trim(s%name)// &
            ''' (a *RECTANGLE: LEFT, RIGHT, BOTTOM or TOP)')
    else
       call card_check(d, ic, choice > rectangle_edges, 'EDGE='//trim(edge_keywords(choice))// &
            ' is not an edge of solid '''//trim(s%name)//''' (a *DISK: CONTOUR)')
    end if
    edge = lower_case(edge_keywords(choice))
  end function solid_edge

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

  !> "a, b, c": the names of the solids.
  function solid_names(m) result(list)
    type(model), intent(in) :: m            !< the model
    character(len=:), allocatable :: list
    integer :: k
    list = ''
    do k = 1, size(m%solids)
       if (k > 1) list = list//', '
       list = list//trim(m%solids(k)%name)
    end do
  end function solid_names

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
