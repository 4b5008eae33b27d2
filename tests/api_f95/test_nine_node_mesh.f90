!> Purpose: the 9-node fluid mesh (make_fluid_mesh with nen = 9: tri2quad --nodes 9 and the
!> isoparametric placement of nine_node_geometry) of the DFG 2D-1 channel with its cylinder
!> (deck tests/api_f95/decks/nine_node_cylinder.dat), against the 4-node mesh of the same deck.
!> References and tolerances:
!>  - nodes 1..N4 and the corners of every quad identical to the 4-node mesh (exact);
!>  - the three nodes of every cylinder edge on the circle: | |x - c| - R | <= 1e-14 R;
!>  - the midside node of every cylinder edge half-way in angle between its ends (1e-12 rad);
!>  - det J > 0 at the 3 x 3 Gauss points of every element (JAC9Q, no error);
!>  - the area (3 x 3 Gauss of det J, exact for the biquadratic map) against the exact area
!>    2.2 x 0.41 - pi R^2: the quadratic arc (error O(R^2 t^5) per edge of angle t) must be at
!>    least 100 times closer than the 4-node polygon (O(R^2 t^3) per edge), t about 0.2 here;
!>  - a straight-sided element is the bilinear map: centre = mean of the corners (2e-15 m, about
!>    4 units in the last place of the largest coordinate, 2.2 m).
program test_nine_node_mesh
  use pakfsi_kinds, only: dp
  use model_types, only: model
  use mesh_types, only: quad_mesh
  use deck_model, only: read_model
  use fluid_mesh_builder, only: make_fluid_mesh
  use run_timers, only: phase_times
  use pak_kernels, only: shp9q, jac9q, gauss1
  use api_test_kit, only: check_report, finish_checks, repo_root
  implicit none
  real(dp), parameter :: pi = 3.141592653589793238462643383279_dp
  real(dp), parameter :: centre(2) = [0.2_dp, 0.2_dp], radius = 0.05_dp
  real(dp), parameter :: exact_area = 2.2_dp * 0.41_dp - pi * radius**2
  type(model) :: m
  type(quad_mesh) :: q4, q9
  type(phase_times) :: times
  character(len=1024) :: root
  integer :: nfail, icyl, n4
  real(dp) :: area4, area9, min_detj
  logical :: jac_ok

  nfail = 0
  root = repo_root()
  call read_model(trim(root)//'/tests/api_f95/decks/nine_node_cylinder.dat', m)
  call execute_command_line('mkdir -p mesh4 mesh9')
  call make_fluid_mesh(m, 'mesh4', 'four-node mesh', q4, times)
  call make_fluid_mesh(m, 'mesh9', 'nine-node mesh', q9, times, nen=9)
  icyl = findloc(m%parts(:)%name, 'cylinder', dim=1)
  n4 = q4%nnode
  print '(a,i0,a,i0,a,i0,a)', 'meshes: ', q4%nelem, ' quads, ', n4, ' nodes (4-node), ', q9%nnode, &
       ' nodes (9-node)'
  call check_report('nen 9, nelem and nedge as the 4-node mesh', real(abs(q9%nen - 9) &
       + abs(q9%nelem - q4%nelem) + abs(q9%nedge - q4%nedge), dp), 0.0_dp, nfail)
  call check_report('nodes 1..N4 identical to the 4-node mesh [m]', &
       maxval(abs(q9%x(:, 1:n4) - q4%x)), 0.0_dp, nfail)
  call check_report('corners identical to the 4-node quads', &
       real(count(q9%conn(1:4, :) /= q4%conn), dp), 0.0_dp, nfail)
  call check_report('cylinder edge nodes on the circle, rel. to R', circle_distance(q9, icyl) / radius, &
       1.0e-14_dp, nfail)
  call check_report('cylinder midsides half-way in angle [rad]', midside_angle_error(q9, icyl), &
       1.0e-12_dp, nfail)
  call isoparametric_area(q9, area9, min_detj, jac_ok)
  area4 = polygon_area(q4)
  print '(a,es23.15,a,es10.3,a,es10.3)', 'area: exact', exact_area, ', 4-node error ', &
       area4 - exact_area, ', 9-node error ', area9 - exact_area
  call check_report('det J > 0 at every Gauss point (1 = failed)', merge(0.0_dp, 1.0_dp, &
       jac_ok .and. min_detj > 0.0_dp), 0.0_dp, nfail)
  call check_report('9-node area error / (0.01 x 4-node area error)', &
       abs(area9 - exact_area) / (0.01_dp * abs(area4 - exact_area)), 1.0_dp, nfail)
  call check_report('straight elements: centre = mean of corners [m]', straight_centre_error(q9, icyl), &
       2.0e-15_dp, nfail)
  call finish_checks('test_nine_node_mesh', nfail)

contains

  !> Largest | |x - c| - R | over the nodes of the boundary edges of part ipart [m].
  real(dp) function circle_distance(q, ipart) result(dmax)
    type(quad_mesh), intent(in) :: q      !< 9-node mesh
    integer, intent(in)         :: ipart  !< the cylinder's part index
    integer :: e, k
    dmax = 0.0_dp
    do e = 1, q%nedge
       if (q%edge_marker(e) /= ipart) cycle
       do k = 1, 3
          dmax = max(dmax, abs(norm2(q%x(:, q%edge(k, e)) - centre) - radius))
       end do
    end do
  end function circle_distance

  !> Largest |angle(mid) - (angle(a) + angle(b)) / 2| over the edges of part ipart [rad]
  !> (angles about the centre; edges this short never straddle the branch cut in a way that
  !> matters, since the mean is taken of the unwrapped difference).
  real(dp) function midside_angle_error(q, ipart) result(emax)
    type(quad_mesh), intent(in) :: q      !< 9-node mesh
    integer, intent(in)         :: ipart  !< the cylinder's part index
    integer :: e
    real(dp) :: ta, tb, tm, dab, dam
    emax = 0.0_dp
    do e = 1, q%nedge
       if (q%edge_marker(e) /= ipart) cycle
       ta = polar_angle(q%x(:, q%edge(1, e)))
       tb = polar_angle(q%x(:, q%edge(2, e)))
       tm = polar_angle(q%x(:, q%edge(3, e)))
       dab = modulo(tb - ta + pi, 2.0_dp * pi) - pi
       dam = modulo(tm - ta + pi, 2.0_dp * pi) - pi
       emax = max(emax, abs(dam - 0.5_dp * dab))
    end do
  end function midside_angle_error

  !> Angle of x about the cylinder's centre [rad].
  real(dp) function polar_angle(x)
    real(dp), intent(in) :: x(2)  !< point [m]
    polar_angle = atan2(x(2) - centre(2), x(1) - centre(1))
  end function polar_angle

  !> Area of the 9-node mesh (3 x 3 Gauss of det J) [m^2], the smallest det J [m^2] and whether
  !> JAC9Q accepted every point.
  subroutine isoparametric_area(q, area, min_detj, ok)
    type(quad_mesh), intent(in) :: q         !< 9-node mesh
    real(dp), intent(out)       :: area      !< total area [m^2]
    real(dp), intent(out)       :: min_detj  !< smallest det J [m^2]
    logical, intent(out)        :: ok        !< no JAC9Q error
    real(dp) :: xg(3), wg(3), sn(9), dnxi(2, 9), dnx(2, 9), detj, xe(2, 9)
    integer :: e, i, j, ierr
    call gauss1(3, xg, wg, ierr)
    ok = ierr == 0
    area = 0.0_dp
    min_detj = huge(1.0_dp)
    do e = 1, q%nelem
       xe = q%x(:, q%conn(:, e))
       do j = 1, 3
          do i = 1, 3
             call shp9q(xg(i), xg(j), sn, dnxi)
             call jac9q(xe, dnxi, dnx, detj, ierr)
             ok = ok .and. ierr == 0
             min_detj = min(min_detj, detj)
             area = area + wg(i) * wg(j) * detj
          end do
       end do
    end do
  end subroutine isoparametric_area

  !> Area of the 4-node mesh's quads (shoelace) [m^2].
  real(dp) function polygon_area(q) result(area)
    type(quad_mesh), intent(in) :: q  !< 4-node mesh
    integer :: e, k
    real(dp) :: a(2), b(2)
    area = 0.0_dp
    do e = 1, q%nelem
       do k = 1, 4
          a = q%x(:, q%conn(k, e))
          b = q%x(:, q%conn(mod(k, 4) + 1, e))
          area = area + 0.5_dp * (a(1) * b(2) - b(1) * a(2))
       end do
    end do
  end function polygon_area

  !> Largest |x9 - mean of the corners| over the elements with no node on part ipart [m].
  real(dp) function straight_centre_error(q, ipart) result(emax)
    type(quad_mesh), intent(in) :: q      !< 9-node mesh
    integer, intent(in)         :: ipart  !< the cylinder's part index
    integer :: e
    emax = 0.0_dp
    do e = 1, q%nelem
       if (any(q%node_marker(q%conn(:, e)) == ipart)) cycle
       emax = max(emax, maxval(abs(q%x(:, q%conn(9, e)) - 0.25_dp * sum(q%x(:, q%conn(1:4, e)), dim=2))))
    end do
  end function straight_centre_error
end program test_nine_node_mesh
