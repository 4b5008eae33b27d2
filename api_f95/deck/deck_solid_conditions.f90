!> Purpose: the cards that act on a solid once its shape is known: *CLAMP, *SUPPORT and
!> *ANCHOR (held edges and nodes), *SOLID_LOAD (edge loads) and *TRACK (tracked points).
module deck_solid_conditions
  use pakfsi_kinds, only: dp
  use model_types, only: geom_axisymmetric, model, name_len, shape_rectangle, solid_load, &
       solid_spec
  use deck_reader, only: card_check, deck, get_choice, get_real, int_text, lower_case, real_text
  use deck_unit_conversion, only: deck_units
  use deck_lookup, only: card_rank, check_params_no_data, existing_solid, get_unique_name, &
       keyword_at_line, kw
  use deck_solid_shapes, only: point_in_solid
  implicit none
  private
  public :: read_anchor, read_clamp, read_solid_load, read_support, read_track

  !> EDGE= of *CLAMP and *SOLID_LOAD: rectangle edges, then the disk's contour.
  character(len=kw), parameter :: edge_keywords(*) = [character(len=kw) :: 'LEFT', 'RIGHT', &
       'BOTTOM', 'TOP', 'CONTOUR']
  integer, parameter :: rectangle_edges = 4               !< the first 4 of edge_keywords

contains

  !> *CLAMP: u = v = 0 on an edge set of a solid (each edge set at most once).
  subroutine read_clamp(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model (solids and shapes read)
    character(len=name_len) :: edge
    call check_params_no_data(d, ic, [character(len=kw) :: 'SOLID', 'EDGE'])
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
    call check_params_no_data(d, ic, [character(len=kw) :: 'SOLID', 'EDGE', 'DIRECTION'])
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
    call check_params_no_data(d, ic, [character(len=kw) :: 'SOLID', 'X', 'Y'])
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
    call check_params_no_data(d, ic, [character(len=kw) :: 'SOLID', 'EDGE', 'TX', 'TY', 'P', &
         'RAMP'])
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
    call check_params_no_data(d, ic, [character(len=kw) :: 'NAME', 'SOLID', 'X', 'Y'])
    k = card_rank(d, ic)
    call get_unique_name(d, ic, m%tracks(k)%name, keep_case=.true.)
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
end module deck_solid_conditions
