!> Purpose: the geometry cards of a deck: *POLYLINE and *ARC (pieces of the outer boundary),
!> *CIRCLE (RY: an ellipse) and *POLYGON (obstacles), each naming the part it belongs to.
module deck_geometry
  use pakfsi_kinds, only: dp
  use model_types, only: boundary_piece, model, name_len, obstacle, obstacle_circle, &
       obstacle_ellipse, obstacle_polygon, piece_arc, piece_polyline
  use deck_reader, only: card_check, check_params, data_error, data_reals, deck, get_name, &
       get_real, has_param, int_text, real_text
  use deck_unit_conversion, only: deck_units
  use deck_lookup, only: check_params_no_data, kw
  implicit none
  private
  public :: read_circle_params, read_ellipse_semi_axis_y, read_geometry

  real(dp), parameter :: pi = 3.14159265358979323846264338327950288_dp
  real(dp), parameter :: radians_per_degree = pi / 180.0_dp
  real(dp), parameter :: full_turn_degrees = 360.0_dp

contains

  !> Read the geometry cards (*POLYLINE, *ARC: the outer boundary; *CIRCLE, *POLYGON: the
  !> obstacles) into m%pieces, m%obstacles and the parts they name (m%parts cut to those).
  subroutine read_geometry(d, units, m)
    type(deck), intent(in)       :: d      !< the deck
    type(deck_units), intent(in) :: units  !< conversion factors
    type(model), intent(inout)   :: m      !< the model (lists allocated)
    integer :: ic, npieces, nobstacles, nparts
    npieces = 0
    nobstacles = 0
    nparts = 0
    do ic = 1, d%ncards
       select case (d%cards(ic)%keyword)
       case ('POLYLINE', 'ARC')
          npieces = npieces + 1
          m%pieces(npieces)%line = d%cards(ic)%line
          call read_outer_piece(d, ic, units, m%pieces(npieces))
          m%pieces(npieces)%part = define_part(d, ic, m, nparts)
       case ('CIRCLE', 'POLYGON')
          nobstacles = nobstacles + 1
          m%obstacles(nobstacles)%line = d%cards(ic)%line
          call read_obstacle(d, ic, units, m%obstacles(nobstacles))
          m%obstacles(nobstacles)%part = define_part(d, ic, m, nparts)
       end select
    end do
    m%parts = m%parts(1:nparts)
  end subroutine read_geometry

  !> Read a *POLYLINE or *ARC card into an outer-boundary piece (its line and part are the
  !> caller's).
  subroutine read_outer_piece(d, ic, units, piece)
    type(deck), intent(in)              :: d      !< the deck
    integer, intent(in)                 :: ic     !< card index
    type(deck_units), intent(in)        :: units  !< conversion factors
    type(boundary_piece), intent(inout) :: piece  !< the piece [m, rad]
    real(dp) :: start_deg, end_deg
    if (d%cards(ic)%keyword == 'POLYLINE') then
       call check_params(d, ic, [character(len=kw) :: 'PART'])
       piece%kind = piece_polyline
       call read_points(d, ic, units, 2, piece%points)
    else
       call check_params_no_data(d, ic, [character(len=kw) :: 'PART', 'CX', 'CY', 'R', 'START', &
            'END'])
       piece%kind = piece_arc
       call read_circle_params(d, ic, units, piece%center, piece%radius)
       call get_real(d, ic, 'START', start_deg)
       call get_real(d, ic, 'END', end_deg)
       call card_check(d, ic, start_deg /= end_deg, 'START and END must differ (an arc of '// &
            'zero length)')
       call card_check(d, ic, abs(end_deg - start_deg) <= full_turn_degrees, &
            '|END - START| must not exceed 360 degrees')
       piece%angle_start = start_deg * radians_per_degree
       piece%angle_end = end_deg * radians_per_degree
       allocate (piece%points(2, 2))
       piece%points(:, 1) = piece%center + piece%radius * &
            [cos(piece%angle_start), sin(piece%angle_start)]
       piece%points(:, 2) = piece%center + piece%radius * &
            [cos(piece%angle_end), sin(piece%angle_end)]
    end if
  end subroutine read_outer_piece

  !> Read a *CIRCLE or *POLYGON card into an obstacle (its line and part are the caller's).
  subroutine read_obstacle(d, ic, units, ob)
    type(deck), intent(in)        :: d      !< the deck
    integer, intent(in)           :: ic     !< card index
    type(deck_units), intent(in)  :: units  !< conversion factors
    type(obstacle), intent(inout) :: ob     !< the obstacle [m]
    if (d%cards(ic)%keyword == 'CIRCLE') then
       call check_params_no_data(d, ic, [character(len=kw) :: 'PART', 'CX', 'CY', 'R', 'RY'])
       ob%kind = obstacle_circle
       call read_circle_params(d, ic, units, ob%center, ob%radius)
       call read_ellipse_semi_axis_y(d, ic, units, ob%radius, &
            ob%radius_y)
       if (ob%radius_y > 0.0_dp) ob%kind = obstacle_ellipse
    else
       call check_params(d, ic, [character(len=kw) :: 'PART'])
       ob%kind = obstacle_polygon
       call read_points(d, ic, units, 3, ob%points)
    end if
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

  !> RY of a *DISK or *CIRCLE card: the semi-axis along y of an ellipse whose semi-axis along x
  !> is R; absent: a circle, radius_y = 0. In [R/4, 4 R] (a disk's scaled O-grid keeps well
  !> shaped quads; an obstacle's outline is sampled finely enough).
  subroutine read_ellipse_semi_axis_y(d, ic, units, radius, radius_y)
    type(deck), intent(in)       :: d         !< the deck
    integer, intent(in)          :: ic        !< card index
    type(deck_units), intent(in) :: units     !< conversion factors
    real(dp), intent(in)         :: radius    !< R [m]
    real(dp), intent(out)        :: radius_y  !< RY, or 0 [m]
    real(dp), parameter :: max_aspect = 4.0_dp
    radius_y = 0.0_dp
    if (.not. has_param(d, ic, 'RY')) return
    call get_real(d, ic, 'RY', radius_y, scale=units%length)
    call card_check(d, ic, radius_y * max_aspect >= radius .and. &
         radius_y <= max_aspect * radius, 'RY must be in [R/4, 4 R], found RY='// &
         real_text(radius_y)//' m, R='//real_text(radius)//' m')
  end subroutine read_ellipse_semi_axis_y
end module deck_geometry
