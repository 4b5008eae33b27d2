!> Purpose: the shape cards of the solids (*DISK, *RECTANGLE; one per solid) and the test
!> whether a point lies in a solid's reference shape.
module deck_solid_shapes
  use pakfsi_kinds, only: dp
  use model_types, only: geom_axisymmetric, model, shape_disk, shape_rectangle, solid_spec
  use deck_reader, only: card_check, card_error, deck, get_integer, get_real, int_text, real_text
  use deck_unit_conversion, only: deck_units
  use deck_lookup, only: check_params_no_data, existing_solid, keyword_at_line, kw
  use deck_geometry, only: read_circle_params, read_ellipse_semi_axis_y
  implicit none
  private
  public :: point_in_solid, read_disk, read_rectangle

  integer, parameter :: default_contour = 32              !< *DISK CONTOUR
  integer, parameter :: default_layers = 4                !< *DISK LAYERS
  integer, parameter :: min_contour = 8                   !< fewest *DISK CONTOUR nodes
  integer, parameter :: contour_multiple = 4              !< CONTOUR/4 core quads per side
  integer, parameter :: axisymmetric_contour_multiple = 8 !< half disk: core n x n/2, n even
  real(dp), parameter :: solid_relative_tolerance = 1.0e-9_dp  !< length tolerance / solid size

contains

  !> *DISK: centre, radius, contour nodes and ring layers of a solid's O-grid mesh.
  subroutine read_disk(d, ic, units, m)
    type(deck), intent(in)       :: d      !< the deck
    integer, intent(in)          :: ic     !< card index
    type(deck_units), intent(in) :: units  !< conversion factors
    type(model), intent(inout)   :: m      !< the model (solids read)
    character(len=:), allocatable :: context
    integer :: k, multiple
    call check_params_no_data(d, ic, [character(len=kw) :: 'SOLID', 'CX', 'CY', 'R', 'RY', &
         'CONTOUR', 'LAYERS'])
    call claim_solid_shape(d, ic, m, k)
    associate (s => m%solids(k))
      s%shape = shape_disk
      call read_circle_params(d, ic, units, s%center, s%radius)
      call read_ellipse_semi_axis_y(d, ic, units, s%radius, s%radius_y)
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
    call check_params_no_data(d, ic, [character(len=kw) :: 'SOLID', 'X0', 'Y0', 'X1', 'Y1', &
         'NX', 'NY'])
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

  !> True if x lies in the closed reference shape of s (tolerance solid_relative_tolerance
  !> times its size; axisymmetric disks: the half disk y >= 0).
  logical function point_in_solid(s, axisymmetric, x) result(inside)
    type(solid_spec), intent(in) :: s             !< the solid (shape read)
    logical, intent(in)          :: axisymmetric  !< disks are half disks
    real(dp), intent(in)         :: x(2)          !< the point [m]
    real(dp) :: tol
    if (s%shape == shape_disk) then
       tol = solid_relative_tolerance * max(s%radius, s%radius_y)
       if (s%radius_y > 0.0_dp) then
          inside = norm2((x - s%center) / [s%radius + tol, s%radius_y + tol]) <= 1.0_dp
       else
          inside = norm2(x - s%center) <= s%radius + tol
       end if
       if (axisymmetric) inside = inside .and. x(2) >= -tol
    else
       tol = solid_relative_tolerance * norm2(s%corner1 - s%corner0)
       inside = all(x >= s%corner0 - tol) .and. all(x <= s%corner1 + tol)
    end if
  end function point_in_solid
end module deck_solid_shapes
