!> Test: two rigid flat bodies pressed together through the whole SSI chain (contours ->
!> ssi_build_segments -> ssi_find_candidates -> ssi_build_supports -> ssi_evaluate_supports).
!> Body 2 (a 3 x 0.5 rectangle, top edge y = 0, nodes x = -0.95 + 0.1 j) is held; body 1 (a
!> 1 x 0.5 rectangle, bottom nodes x = 0, 0.1, .., 1) moves rigidly in y (1 dof u) under a load F
!> pressing it down. Both directions are searched: the 11 bottom nodes of body 1 see the top of
!> body 2 and the 10 top nodes of body 2 below body 1 see its bottom: n = 21 parallel supports at
!> the same gap g. Newton on R(u) = F - (support force on body 1)_y.
!> References: n = 21; linear law  d - g = F / (n k); barrier law  g = 1 / (F/(n k d^2) + 1/d);
!> sum of support magnitudes = F. Tolerance 1e-10 relative (Newton converged to 1e-13 F).
program test_ssi_pressed_bodies
  use pakfsi_kinds, only: dp
  use ssi_search, only: ssi_contours, ssi_segments, ssi_candidates, ssi_build_segments, &
       ssi_find_candidates, ssi_msg_len
  use ssi_supports, only: ssi_law, ssi_support_set, ssi_build_supports, ssi_evaluate_supports, &
       ssi_law_linear, ssi_law_barrier
  use ssi_test_kit, only: check_le, finish, setup_failure
  implicit none
  real(dp), parameter :: dist = 0.02_dp      !< interaction distance d [m]
  real(dp), parameter :: stiff = 1.0e3_dp    !< stiffness per support k [N/m/m]
  real(dp), parameter :: gap0 = 0.018_dp     !< initial gap [m]
  integer, parameter :: n_expected = 21      !< supports: 11 + 10
  integer, parameter :: max_newton = 30
  real(dp), parameter :: newton_tol = 1.0e-13_dp, tol = 1.0e-10_dp
  type(ssi_contours) :: cont
  type(ssi_segments) :: segs
  real(dp), allocatable :: x0(:,:)
  integer, allocatable :: in_body1(:)
  integer :: nfail, law
  real(dp) :: force, g_ref, g, fsum
  integer :: nsup, nit
  character(len=ssi_msg_len) :: msg
  integer :: ierr

  nfail = 0
  call build_scene(cont, x0, in_body1)
  call ssi_build_segments(cont, segs, ierr, msg)
  if (ierr /= 0) call setup_failure('test_ssi_pressed_bodies', msg)
  do law = ssi_law_linear, ssi_law_barrier
     ! load giving a penetration of 0.3 d (linear) / the same load for the barrier
     force = n_expected * stiff * 0.3_dp * dist
     call solve(law, force, g, fsum, nsup, nit)
     if (law == ssi_law_linear) then
        g_ref = dist - force / (n_expected * stiff)
        write (*, '(a,es12.5,a,es12.5,a,i0,a)') '  linear: d - g = ', dist - g, &
             '  reference F/(n k) = ', force / (n_expected * stiff), '  (', nit, ' Newton its)'
        call check_le('linear law: |g - (d - F/(n k))| / d', abs(g - g_ref) / dist, tol, nfail)
     else
        g_ref = 1.0_dp / (force / (n_expected * stiff * dist**2) + 1.0_dp / dist)
        write (*, '(a,es12.5,a,es12.5,a,i0,a)') '  barrier: g = ', g, &
             '  reference 1/(F/(n k d^2) + 1/d) = ', g_ref, '  (', nit, ' Newton its)'
        call check_le('barrier law: |g - 1/(F/(n k d^2) + 1/d)| / d', abs(g - g_ref) / dist, &
             tol, nfail)
     end if
     call check_le('number of supports = 21 (11 + 10, both directions)', &
          real(abs(nsup - n_expected), dp), 0.0_dp, nfail)
     call check_le('sum of support force magnitudes = F, relative', abs(fsum - force) / force, &
          tol, nfail)
  end do
  call finish('test_ssi_pressed_bodies', nfail)

contains

  !> Newton on the rigid translation u of body 1; returns the gap, the sum of support
  !> magnitudes, the number of supports and iterations.
  subroutine solve(law, force, g, fsum, nsup, nit)
    integer, intent(in)   :: law     !< force law
    real(dp), intent(in)  :: force   !< applied load F, pressing body 1 down [N/m]
    real(dp), intent(out) :: g       !< converged gap [m]
    real(dp), intent(out) :: fsum    !< sum of support force magnitudes [N/m]
    integer, intent(out)  :: nsup    !< number of supports
    integer, intent(out)  :: nit     !< Newton iterations
    type(ssi_candidates) :: cand
    type(ssi_support_set) :: set
    type(ssi_law) :: lw
    real(dp), allocatable :: x(:,:), fe(:,:), ske(:,:,:), gs(:,:)
    real(dp) :: u, r, dr
    integer :: i, a, b, it
    integer :: nodes(3)
    lw%law = law
    lw%d = dist
    lw%k = stiff
    u = 0.0_dp
    nit = 0
    do it = 1, max_newton
       x = x0
       where (spread(in_body1 == 1, 1, 2) .and. spread([.false., .true.], 2, size(x0, 2))) &
            x = x + u
       call ssi_find_candidates(segs, x, dist, cand, ierr, msg)
       if (ierr /= 0) call setup_failure('test_ssi_pressed_bodies', msg)
       call ssi_build_supports(segs, cand, lw, lw, set, ierr, msg)
       if (ierr /= 0) call setup_failure('test_ssi_pressed_bodies', msg)
       allocate (fe(6, set%n), ske(6, 6, set%n), gs(2, set%n))
       call ssi_evaluate_supports(set, x, fe, ske, gs, ierr, msg)
       if (ierr /= 0) call setup_failure('test_ssi_pressed_bodies', msg)
       ! R = F - S_y(u), dR/du = -dS_y/du over rows and y-columns of body-1 nodes
       r = force
       dr = 0.0_dp
       do i = 1, set%n
          nodes = [set%rec(i)%node, set%rec(i)%na, set%rec(i)%nb]
          do a = 1, 3
             if (in_body1(nodes(a)) /= 1) cycle
             r = r - fe(2 * a, i)
             do b = 1, 3
                if (in_body1(nodes(b)) == 1) dr = dr - ske(2 * a, 2 * b, i)
             end do
          end do
       end do
       nsup = set%n
       g = gap0 + u
       fsum = sum(norm2(fe(1:2, 1:set%n), dim=1))
       deallocate (fe, ske, gs)
       if (abs(r) <= newton_tol * force) exit
       if (dr == 0.0_dp) call setup_failure('test_ssi_pressed_bodies', &
            'zero tangent (no active support)')
       u = u - r / dr
       nit = nit + 1
    end do
  end subroutine solve

  !> Node coordinates and chains of the two rectangles (counter-clockwise, body on the left).
  subroutine build_scene(cont, x0, in_body1)
    type(ssi_contours), intent(out)    :: cont         !< the two chains
    real(dp), allocatable, intent(out) :: x0(:,:)      !< (2, nnode) node coordinates [m]
    integer, allocatable, intent(out)  :: in_body1(:)  !< 1 for nodes of body 1, else 0
    real(dp), allocatable :: p1(:,:), p2(:,:)
    integer :: n1, n2, i
    ! body 1: bottom y = gap0 from x = 0 to 1 (10 segments), right, top, left edges
    call rectangle([0.0_dp, gap0], [1.0_dp, gap0 + 0.5_dp], 10, 5, p1)
    ! body 2: x from -0.95 to 2.05 (30 segments of 0.1), top at y = 0
    call rectangle([-0.95_dp, -0.5_dp], [2.05_dp, 0.0_dp], 30, 5, p2)
    n1 = size(p1, 2)
    n2 = size(p2, 2)
    allocate (x0(2, n1 + n2), in_body1(n1 + n2))
    x0(:, 1:n1) = p1
    x0(:, n1 + 1:) = p2
    in_body1 = 0
    in_body1(1:n1) = 1
    cont%nnode = n1 + n2
    allocate (cont%chain(2))
    cont%chain(1)%part = 1
    cont%chain(1)%closed = .true.
    cont%chain(1)%node = [(i, i = 1, n1)]
    cont%chain(2)%part = 2
    cont%chain(2)%closed = .true.
    cont%chain(2)%node = [(n1 + i, i = 1, n2)]
  end subroutine build_scene

  !> Counter-clockwise boundary nodes of an axis-aligned rectangle from corner lo, nx segments
  !> along x and ny along y.
  subroutine rectangle(lo, hi, nx, ny, p)
    real(dp), intent(in)               :: lo(2), hi(2)  !< corners [m]
    integer, intent(in)                :: nx, ny        !< segments per side
    real(dp), allocatable, intent(out) :: p(:,:)        !< (2, 2 nx + 2 ny) nodes [m]
    integer :: i, k
    allocate (p(2, 2 * (nx + ny)))
    k = 0
    do i = 0, nx - 1
       k = k + 1
       p(:, k) = [lo(1) + (hi(1) - lo(1)) * i / nx, lo(2)]
    end do
    do i = 0, ny - 1
       k = k + 1
       p(:, k) = [hi(1), lo(2) + (hi(2) - lo(2)) * i / ny]
    end do
    do i = 0, nx - 1
       k = k + 1
       p(:, k) = [hi(1) - (hi(1) - lo(1)) * i / nx, hi(2)]
    end do
    do i = 0, ny - 1
       k = k + 1
       p(:, k) = [lo(1), hi(2) - (hi(2) - lo(2)) * i / ny]
    end do
  end subroutine rectangle
end program test_ssi_pressed_bodies
