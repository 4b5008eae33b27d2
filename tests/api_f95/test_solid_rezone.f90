!> Purpose: rezoning of a solid mesh (solid_rezone) on a half disk (the CTC's O-grid, 64
!> contour nodes, 3 layers, radius 5 um, centre on the axis) stretched by the affine map
!> phi(X) = (c + 4 (X - c), Y / 2) with an affine velocity field: the contour is then four
!> times longer than wide and its longest segment (at the poles) 1.53 times the mean.
!> References (exact for an affine motion, since bilinear and linear interpolation reproduce
!> affine fields): after rezone_body
!>  1. the material coordinates map onto the new nodes: |phi(x0_new) - x_new| <= 1e-12 R;
!>  2. the velocities are the field's at the new nodes: |v_new - V(x0_new)| <= 1e-12 |V|;
!>  3. the contour's end nodes (the poles) stay, axis nodes keep y = 0 and x0_y = 0;
!>  4. every contour node lies on the old contour polyline (distance <= 1e-12 R);
!>  5. the longest contour segment over the mean falls (from 1.53 here) below 1.5;
!>  6. u = x_new - x0_new, u_t = u, v_t = v (the step's start is the rezoned state);
!>  7. no element is inverted (positive corner areas).
!>  8. with move_contour = .false. (a rezone for a sheared interior) the contour nodes, their
!>     material coordinates and hence the volume are unchanged (exactly), and 1. still holds;
!>  9. with best = .false. (REZONE_SMOOTHING=LAPLACE, the default) the Laplace smoothing is
!>     used, and 1. holds.
!> 10. resampled_contour (the remesh's contour) of the stretched contour xc_old, 48 points:
!>     with pole_segment 0 the arcs of the old contour from each pole to the next point are the
!>     equidistribution's (shorter than L = 1.5 times the first); with pole_segment L both are
!>     >= L (1 - 1e-12), and in
!>     both cases the poles are kept exactly, the count is 48, every point lies on xc_old
!>     (distance <= 1e-12 R) and the arc length increases.
!> Checks 1-8 use best = .true. (the better of Laplace and the target-shape smoothing).
!> The enclosed area (the meridian) changes by the corner cutting of the resampled polygon
!> only (second order in the contour spacing): printed, required below 5e-3 relative
!> (measured -2.0e-3 with these 32 segments; a CTC cell of 176 contour nodes lost 4.6e-4 of its
!> volume per rezone).
program test_solid_rezone
  use pakfsi_kinds, only: dp
  use api_test_kit, only: check_report, finish_checks
  use model_types, only: solid_spec, shape_disk
  use solid_meshes, only: build_solid_mesh
  use solid_problem, only: solid_body
  use solid_rezone, only: rezone_body, contour_stretch, resampled_contour
  implicit none
  real(dp), parameter :: radius = 5.0e-6_dp, cx = 2.0e-5_dp
  real(dp), parameter :: stretch_x = 4.0_dp, stretch_y = 0.5_dp
  type(solid_spec) :: spec
  type(solid_body) :: body, body_start
  real(dp), allocatable :: x_old(:,:), xc_old(:,:)
  real(dp) :: ratio0, ratio1, area0, area1, err, vscale
  integer :: nfail, i, k
  logical :: ok
  character(len=200) :: why
  character(len=16) :: method

  nfail = 0
  spec%name = 'cell'
  spec%shape = shape_disk
  spec%center = [cx, 0.0_dp]
  spec%radius = radius
  spec%n_contour = 64
  spec%n_layers = 3
  call build_solid_mesh(spec, .true., body%mesh)
  body%mesh%x_built = body%mesh%x0
  allocate (body%u(2, body%mesh%nnode), body%v(2, body%mesh%nnode))
  do i = 1, body%mesh%nnode
     body%u(:, i) = phi(body%mesh%x0(:, i)) - body%mesh%x0(:, i)
     body%v(:, i) = velocity(body%mesh%x0(:, i))
  end do
  body%u_t = body%u
  body%v_t = body%v
  x_old = body%mesh%x0 + body%u
  xc_old = x_old(:, body%mesh%contour)
  body_start = body
  ratio0 = contour_stretch(body)
  area0 = polygon_area(xc_old)

  call rezone_body(body, .true., .true., ok, why, method)
  call check_report('rezone_body succeeds', merge(0.0_dp, 1.0_dp, ok), 0.0_dp, nfail)
  print '(a,a)', '      smoothing kept: ', trim(method)
  if (.not. ok) print '(a)', '      why: '//trim(why)

  vscale = 0.0_dp
  do i = 1, body%mesh%nnode
     vscale = max(vscale, norm2(velocity(body%mesh%x0(:, i))))
  end do
  call check_report('1. phi(x0_new) = x_new', map_error(body) / radius, 1.0e-12_dp, nfail)
  err = 0.0_dp
  do i = 1, body%mesh%nnode
     err = max(err, norm2(body%v(:, i) - velocity(body%mesh%x0(:, i))))
  end do
  call check_report('2. v_new = V(x0_new)', err / vscale, 1.0e-12_dp, nfail)
  associate (ct => body%mesh%contour, x => body%mesh%x0 + body%u)
    err = max(norm2(x(:, ct(1)) - xc_old(:, 1)), norm2(x(:, ct(size(ct))) - xc_old(:, size(ct))))
    do i = 1, body%mesh%nnode
       if (x_old(2, i) == 0.0_dp) err = max(err, abs(x(2, i)) + abs(body%mesh%x0(2, i)))
    end do
    call check_report('3. poles kept, axis nodes on the axis', err / radius, 0.0_dp, nfail)
    err = 0.0_dp
    do k = 1, size(ct)
       err = max(err, distance_to_polyline(x(:, ct(k)), xc_old))
    end do
    call check_report('4. contour nodes on the old contour', err / radius, 1.0e-12_dp, nfail)
    ratio1 = contour_stretch(body)
    print '(a,f6.3,a,f6.3)', '      longest / mean contour segment: before ', ratio0, ', after ', &
         ratio1
    call check_report('5. contour evened out (ratio below 1.5)', max(0.0_dp, ratio1 - 1.5_dp), 0.0_dp, nfail)
    area1 = polygon_area(x(:, ct))
  end associate
  call check_report('6. u = x - x0, u_t = u, v_t = v', max(maxval(abs(body%u_t - body%u)), &
       maxval(abs(body%v_t - body%v)) / vscale * radius) / radius, 0.0_dp, nfail)
  call check_report('7. no inverted element', merge(0.0_dp, 1.0_dp, &
       all_positive(body%mesh%conn, body%mesh%x0 + body%u)), 0.0_dp, nfail)
  print '(a,es10.3)', '      meridian area change by the resampling: ', (area1 - area0) / area0
  call check_report('   meridian area change below 5e-3', abs(area1 - area0) / area0, 5.0e-3_dp, nfail)

  body = body_start
  call rezone_body(body, .false., .true., ok, why, method)
  associate (ct => body%mesh%contour)
    call check_report('8. interior only: contour and its material points kept', &
         merge(0.0_dp, 1.0_dp, ok .and. all(body%mesh%x0(:, ct) == body_start%mesh%x0(:, ct)) &
         .and. all(body%mesh%x0(:, ct) + body%u(:, ct) == xc_old)), 0.0_dp, nfail)
  end associate
  call check_report('8. interior only: phi(x0_new) = x_new', map_error(body) / radius, 1.0e-12_dp, &
       nfail)

  body = body_start
  call rezone_body(body, .true., .false., ok, why, method)
  call check_report('9. Laplace alone: rezoned by it', merge(0.0_dp, 1.0_dp, ok .and. &
       method == 'Laplace'), 0.0_dp, nfail)
  call check_report('9. Laplace alone: phi(x0_new) = x_new', map_error(body) / radius, &
       1.0e-12_dp, nfail)

  call check_pole_segments(body_start, xc_old, nfail)

  call finish_checks('test_solid_rezone', nfail)

contains

  !> Check 10: the contour resampled without and with a shortest segment at the poles.
  subroutine check_pole_segments(body, xc_old, nfail)
    type(solid_body), intent(in) :: body          !< the stretched body (its mesh's contour)
    real(dp), intent(in)         :: xc_old(:,:)   !< its contour points [m]
    integer, intent(inout)       :: nfail         !< failed checks
    integer, parameter :: n_new = 48
    real(dp) :: xa(2, n_new), xb(2, n_new), pole, arcs_a(2), arcs_b(2), total
    xa = resampled_contour(body%mesh, xc_old, n_new, 0.0_dp)
    total = arc_position(xc_old(:, size(xc_old, 2)), xc_old)
    arcs_a = [arc_position(xa(:, 2), xc_old), total - arc_position(xa(:, n_new - 1), xc_old)]
    pole = 1.5_dp * arcs_a(1)
    xb = resampled_contour(body%mesh, xc_old, n_new, pole)
    arcs_b = [arc_position(xb(:, 2), xc_old), total - arc_position(xb(:, n_new - 1), xc_old)]
    print '(a,2es11.3,a,es11.3)', '      pole arcs without:', arcs_a, ', with L =', pole
    print '(a,2es11.3)', '      pole arcs with:   ', arcs_b
    call check_report('10. without: pole arcs shorter than L', max(0.0_dp, maxval(arcs_a) - pole) &
         / pole, 0.0_dp, nfail)
    call check_report('10. with: pole arcs >= L', max(0.0_dp, 1.0_dp - minval(arcs_b) / pole), &
         1.0e-12_dp, nfail)
    call check_resampled('10. without', xc_old, xa, n_new, nfail)
    call check_resampled('10. with', xc_old, xb, n_new, nfail)
  end subroutine check_pole_segments

  !> Check 10 for one resampling: count, poles, points on the old contour, increasing arc length.
  subroutine check_resampled(label, xc_old, xn, n_new, nfail)
      character(len=*), intent(in) :: label       !< check name
      real(dp), intent(in)         :: xc_old(:,:) !< the contour resampled [m]
      real(dp), intent(in)         :: xn(:,:)     !< resampled points [m]
      integer, intent(in)          :: n_new       !< points asked for
      integer, intent(inout)       :: nfail       !< failed checks
      real(dp) :: err, s_old, s_here
      integer :: k, n
      n = size(xc_old, 2)
      call check_report(label//': point count', real(abs(size(xn, 2) - n_new), dp), 0.0_dp, nfail)
      call check_report(label//': poles kept', max(norm2(xn(:, 1) - xc_old(:, 1)), &
           norm2(xn(:, n_new) - xc_old(:, n))) / radius, 0.0_dp, nfail)
      err = 0.0_dp
      do k = 1, n_new
         err = max(err, distance_to_polyline(xn(:, k), xc_old))
      end do
      call check_report(label//': points on the old contour', err / radius, 1.0e-12_dp, nfail)
      err = 0.0_dp
      s_old = -1.0_dp
      do k = 1, n_new
         s_here = arc_position(xn(:, k), xc_old)
         if (s_here <= s_old) err = 1.0_dp
         s_old = s_here
      end do
      call check_report(label//': arc length increases', err, 0.0_dp, nfail)
  end subroutine check_resampled

  !> Arc length along the polyline xc of its point nearest to p [m].
  pure real(dp) function arc_position(p, xc)
    real(dp), intent(in) :: p(2), xc(:,:)
    real(dp) :: t, d(2), best, s0
    integer :: k
    best = huge(1.0_dp)
    arc_position = 0.0_dp
    s0 = 0.0_dp
    do k = 1, size(xc, 2) - 1
       d = xc(:, k + 1) - xc(:, k)
       t = max(0.0_dp, min(1.0_dp, dot_product(p - xc(:, k), d) / dot_product(d, d)))
       if (norm2(p - xc(:, k) - t * d) < best) then
          best = norm2(p - xc(:, k) - t * d)
          arc_position = s0 + t * norm2(d)
       end if
       s0 = s0 + norm2(d)
    end do
  end function arc_position

  !> The affine stretch.
  pure function phi(x) result(y)
    real(dp), intent(in) :: x(2)
    real(dp) :: y(2)
    y = [cx + stretch_x * (x(1) - cx), stretch_y * x(2)]
  end function phi

  !> An affine velocity field of the material point x [m/s] (radial part 0 on the axis).
  pure function velocity(x) result(v)
    real(dp), intent(in) :: x(2)
    real(dp) :: v(2)
    v = [1.0e-4_dp + 3.0_dp * (x(1) - cx) - 2.0_dp * x(2), -1.5_dp * x(2)]
  end function velocity

  !> Largest distance between a node's position x0 + u and the affine map of its material
  !> coordinates phi(x0) [m].
  real(dp) function map_error(body) result(err)
    type(solid_body), intent(in) :: body  !< the rezoned body
    integer :: i
    err = 0.0_dp
    do i = 1, body%mesh%nnode
       err = max(err, norm2(phi(body%mesh%x0(:, i)) - (body%mesh%x0(:, i) + body%u(:, i))))
    end do
  end function map_error

  !> Area between an open polyline from axis to axis and the axis (shoelace, closed by the axis).
  pure real(dp) function polygon_area(xc)
    real(dp), intent(in) :: xc(:,:)
    integer :: k, n
    n = size(xc, 2)
    polygon_area = 0.0_dp
    do k = 1, n
       polygon_area = polygon_area + xc(1, k) * xc(2, modulo(k, n) + 1) - &
            xc(1, modulo(k, n) + 1) * xc(2, k)
    end do
    polygon_area = 0.5_dp * abs(polygon_area)
  end function polygon_area

  !> Distance of point p to the polyline xc.
  pure real(dp) function distance_to_polyline(p, xc)
    real(dp), intent(in) :: p(2), xc(:,:)
    real(dp) :: t, d(2)
    integer :: k
    distance_to_polyline = huge(1.0_dp)
    do k = 1, size(xc, 2) - 1
       d = xc(:, k + 1) - xc(:, k)
       t = max(0.0_dp, min(1.0_dp, dot_product(p - xc(:, k), d) / dot_product(d, d)))
       distance_to_polyline = min(distance_to_polyline, norm2(p - xc(:, k) - t * d))
    end do
  end function distance_to_polyline

  !> True when every quad has positive corner areas.
  pure logical function all_positive(conn, x)
    integer, intent(in)  :: conn(:,:)
    real(dp), intent(in) :: x(:,:)
    real(dp) :: a(2), b(2)
    integer :: e, k
    all_positive = .false.
    do e = 1, size(conn, 2)
       do k = 1, 4
          a = x(:, conn(modulo(k, 4) + 1, e)) - x(:, conn(k, e))
          b = x(:, conn(modulo(k + 2, 4) + 1, e)) - x(:, conn(k, e))
          if (a(1) * b(2) - a(2) * b(1) <= 0.0_dp) return
       end do
    end do
    all_positive = .true.
  end function all_positive
end program test_solid_rezone
