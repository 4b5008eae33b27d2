!> Purpose: turn an input deck into a `model` (model_types). read_model is the one entry point:
!> it checks the deck's keywords and calls the card readers of each family (deck_geometry,
!> deck_fluid, deck_outputs, deck_analysis, deck_solid_material, deck_solid_shapes,
!> deck_solid_conditions, deck_contact, deck_quasi_static, deck_unit_conversion) in the order
!> their cross-references need; these modules alone know the deck keywords (docs/deck.md is
!> their reference). read_model reads, converts to SI
!> (LENGTH= and PRESSURE= of *UNITS) and validates everything, geometry included, before the
!> caller creates any output; every defect is one "*ERROR in read_model: <file>:<line>: *CARD:
!> ..." line and exit code 2.
module deck_model
  use model_types, only: bc_unset, eq_navier_stokes, model, title_len
  use deck_reader, only: card_check, card_error, check_params, deck, deck_file_error, &
       deck_line_error, has_param, int_text, location_error, parameter_pairs, read_deck, real_text
  use geometry_check, only: check_geometry, point_in_fluid
  use deck_unit_conversion, only: deck_units, read_units
  use deck_lookup, only: card_rank, count_cards, kw
  use deck_geometry, only: read_geometry
  use deck_fluid, only: read_boundary_condition, read_flow, read_fluid, read_mesh, read_refine
  use deck_outputs, only: read_coefficients, read_force, read_pressure_drop, read_probe
  use deck_analysis, only: read_coupling, read_initial_velocity, read_newton, read_remesh, &
       read_solver, read_stabilization, read_steady, read_transient
  use deck_solid_material, only: read_solid
  use deck_solid_shapes, only: read_disk, read_rectangle
  use deck_solid_conditions, only: read_anchor, read_clamp, read_solid_load, read_support, &
       read_track
  use deck_contact, only: read_contact, read_passage
  use deck_quasi_static, only: read_quasi_static_card
  implicit none
  private
  public :: read_model

  character(len=*), parameter :: routine_name = 'read_model'
  character(len=kw), parameter :: known_keywords(*) = [character(len=kw) :: 'HEADING', 'UNITS', &
       'FLUID', 'FLOW', 'POLYLINE', 'ARC', 'CIRCLE', 'POLYGON', 'MESH', 'REFINE', 'VELOCITY', &
       'NOSLIP', 'TRACTION', 'OUTFLOW', 'SYMMETRY', 'STEADY', 'TRANSIENT', 'NEWTON', 'SOLVER', &
       'STABILIZATION', 'PROBE', 'FORCE', 'COEFFICIENTS', 'PRESSURE_DROP', 'SOLID', 'DISK', &
       'RECTANGLE', 'CLAMP', 'SUPPORT', 'SOLID_LOAD', 'TRACK', 'ANCHOR', 'INITIAL_VELOCITY', &
       'COUPLING', 'CONTACT', 'PASSAGE', 'REMESH', 'QUASI_STATIC']
  !> Cards that may appear at most once.
  character(len=kw), parameter :: single_keywords(*) = [character(len=kw) :: 'HEADING', 'UNITS', &
       'FLUID', 'FLOW', 'MESH', 'STEADY', 'TRANSIENT', 'NEWTON', 'SOLVER', 'STABILIZATION', &
       'COEFFICIENTS', 'CONTACT', 'REMESH', 'QUASI_STATIC']
  !> Cards that describe the fluid: refused in a solid-only deck (no outer boundary).
  character(len=kw), parameter :: fluid_keywords(*) = [character(len=kw) :: 'FLUID', 'CIRCLE', &
       'POLYGON', 'MESH', 'REFINE', 'VELOCITY', 'NOSLIP', 'TRACTION', 'OUTFLOW', 'SYMMETRY', &
       'STABILIZATION', 'PROBE', 'FORCE', 'COEFFICIENTS', 'PRESSURE_DROP']

contains

  !> Read the deck `path` into m, converted to SI and fully validated (exit 2 on any error).
  subroutine read_model(path, m, overrides)
    character(len=*), intent(in) :: path  !< deck file
    type(model), intent(out)     :: m     !< the model the deck describes [SI]
    character(len=*), intent(in), optional :: overrides(:)  !< "NAME=VALUE" deck parameter
                                                            !< overrides (--set)
    type(deck) :: d
    type(deck_units) :: units
    integer :: ic
    call read_deck(path, routine_name, d, overrides)
    call parameter_pairs(d, m%parameters)
    m%deck_file = path
    m%fluid%equations = eq_navier_stokes
    call check_keywords(d)
    call check_required_cards(d)
    call read_units(d, units)
    m%length_unit = units%length
    call allocate_lists(d, m)
    call read_geometry(d, units, m)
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
    call read_quasi_static_card(d, units, m)
    call check_parts_have_bc(d, m)
    if (size(m%pieces) > 0) call check_geometry(m)
    call check_probes(d, m)
  end subroutine read_model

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

  !> Read one card other than geometry, UNITS, COEFFICIENTS and PRESSURE_DROP into m.
  subroutine read_settings_card(d, ic, units, m)
    type(deck), intent(in)       :: d      !< the deck
    integer, intent(in)          :: ic     !< card index
    type(deck_units), intent(in) :: units  !< conversion factors
    type(model), intent(inout)   :: m      !< the model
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
       call read_steady(d, ic, m)
    case ('TRANSIENT')
       call read_transient(d, ic, m)
    case ('NEWTON')
       call read_newton(d, ic, m)
    case ('SOLVER')
       call read_solver(d, ic, m)
    case ('STABILIZATION')
       call read_stabilization(d, ic, m)
    case ('PROBE')
       call read_probe(d, ic, units, m)
    case ('FORCE')
       call read_force(d, ic, m)
    case ('COUPLING')
       call read_coupling(d, ic, m)
    case ('REMESH')
       call read_remesh(d, ic, m)
    case ('INITIAL_VELOCITY')
       call read_initial_velocity(d, ic, m)
    end select
  end subroutine read_settings_card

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
end module deck_model
