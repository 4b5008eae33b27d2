!> Test (verification): convergence of FLU9Q (Q2/P1disc, Stokes) on assembled meshes of distorted,
!> straight-sided 9-node quads (interior corners moved alternately by 0.2 h and 0.15 h, so that no
!> element is a parallelogram at any level), with manufactured smooth solutions:
!>   planar, stress form, unit square:  vx = sin(pi x) cos(pi y), vy = -cos(pi x) sin(pi y),
!>     p = cos(pi x) cos(pi y), f = 2 pi^2 mu v + grad p (Stokes, mu = 0.5), and the same flow as
!>     Navier-Stokes at Re = rho U L / mu = 20 (mu = 0.05), f + rho (v.grad) v with
!>     (v.grad) v = pi (sin(pi x) cos(pi x), sin(pi y) cos(pi y)), solved by Newton from v = 0
!>     inside (pass: converged, max|du| <= 1e-12 max|u|, in at most 8 iterations);
!>   axisymmetric, Laplacian form, x in [0,1], r in [0.5,1.5]:  v from the Stokes stream function
!>     psi = sin(pi x) sin(pi r) (vx = psi_r/r, vr = -psi_x/r, so div v = vx,x + vr,r + vr/r = 0),
!>     p = r cos(pi x), f = -mu Lap v + grad p (vector Laplacian with its hoop term, docs/theory.md
!>     section 1.2).
!> Curved boundaries: planar Couette flow in the quarter annulus 1 <= r <= 2, 0 <= theta <= pi/2,
!>   v = (r - 4/r) e_theta (a Stokes solution with grad p = f), p = x y, f = (y, x) (stress form),
!> on polar meshes whose nodes all lie on the polar grid (isoparametric: sides on the arcs), and,
!> for comparison, the same corners with straight sides (midside nodes on the chords: a polygonal
!> domain).
!> Velocity Dirichlet (exact) on the whole boundary, p0 of element 1 fixed to the exact value, body
!> force interpolated from the nodes; dense solves (Stokes: the second Newton step is round-off).
!> Meshes n x n, n = 2,
!> 4, 8. References: Q2/P1disc converges as h^3 (velocity, L2) and h^2 (pressure, L2, mean
!> removed) on such meshes when the pressure is linear in physical coordinates and curved
!> boundaries are isoparametric. Pass: observed orders on the last refinement >= 2.7 and >= 1.7
!> (the straight-sided annulus is only reported, and must have the larger velocity error on the
!> finest mesh); and at the solution of every mesh the mass balance of every element, |R_19| (its
!> net outflow) <= 1e-12 of its boundary flux int |v.n| (r) ds.
program test_flu9q_mms
  use pakf77_test_kit, only: dp, check_le, stop_on_ierr, finish_checks, quad9_outflow, scatter_element, &
                             newton_update, quad9_grid_nodes, quad9_grid_element
  use pak_kernels, only: flu9q, flu9gp
  implicit none
  real(dp), parameter :: pi = 3.14159265358979324_dp, mu_stokes = 0.5_dp, mu_ns = 0.05_dp, rho = 1.0_dp
  real(dp), parameter :: tol_newton = 1.0e-12_dp
  integer, parameter :: max_newton = 8
  real(dp), parameter :: min_order_v = 2.7_dp, min_order_p = 1.7_dp, tol_mass = 1.0e-12_dp
  integer, parameter :: nlev = 3, n_coarse = 2
  real(dp) :: ev(nlev), ep(nlev), em(nlev), order_v, order_p
  integer, parameter :: isquare = 0, ipipe = 1, iannulus = 2, ichord = 3, inavier = 4  ! the cases
  real(dp) :: ev_curved
  integer :: icase, lev, nfail, nit(nlev)
  character(len=*), parameter :: case_name(0:4) = [ &
    'square, planar, stress form                        ', &
    'pipe section, axisymmetric, Laplacian form         ', &
    'quarter annulus, planar, isoparametric (curved)    ', &
    'quarter annulus, planar, straight sides (polygonal)', &
    'square, planar, stress form, Navier-Stokes, Re = 20']

  nfail = 0
  ev_curved = 0.0_dp
  do icase = isquare, inavier
    write(*,'(a)') trim(case_name(icase))
    do lev = 1, nlev
      call solve_mms(icase, n_coarse*2**(lev-1), ev(lev), ep(lev), em(lev), nit(lev))
      write(*,'(3x,a,i3,a,es10.3,a,es10.3,a,es10.3,a,i2)') 'n =', n_coarse*2**(lev-1), &
        ': |v - v_ex|_L2/|v_ex| =', ev(lev), '  |p - p_ex|_L2/|p_ex| =', ep(lev), &
        '  max_e |R_19|/flux_e =', em(lev), '  Newton steps', nit(lev)
    end do
    order_v = log(ev(nlev-1)/ev(nlev))/log(2.0_dp)
    order_p = log(ep(nlev-1)/ep(nlev))/log(2.0_dp)
    write(*,'(3x,a,f6.3,a,f6.3,a)') 'observed orders: velocity ', order_v, ' (ref 3), pressure ', &
      order_p, ' (ref 2)'
    if (icase == ichord) then
      call check_le('  isoparametric / straight-sided velocity error, finest mesh (pass: < 1)', &
                    ev_curved/ev(nlev), 1.0_dp, nfail)
    else
      call check_le('  3 - velocity order (pass: order >= 2.7)', 3.0_dp - order_v, 3.0_dp - min_order_v, &
                    nfail)
      call check_le('  2 - pressure order (pass: order >= 1.7)', 2.0_dp - order_p, 2.0_dp - min_order_p, &
                    nfail)
    end if
    if (icase == iannulus) ev_curved = ev(nlev)
    call check_le('  element mass balance, worst over meshes and elements', maxval(em), tol_mass, nfail)
    call check_le('  Newton steps to max|du| <= 1e-12 max|u|, worst mesh (pass: <= 8)', &
                  real(maxval(nit), dp), real(max_newton, dp), nfail)
  end do
  call finish_checks(nfail)

contains

  !> Exact velocity, pressure and body force of the manufactured solution at (x, y).
  subroutine exact(icase, x, y, v, p, f)
    integer, intent(in) :: icase         !< isquare, ipipe (y = r), iannulus or ichord
    real(dp), intent(in) :: x, y         !< point [m]
    real(dp), intent(out) :: v(2)        !< velocity [m/s]
    real(dp), intent(out) :: p           !< pressure [Pa]
    real(dp), intent(out) :: f(2)        !< body force [N/m^3]
    real(dp) :: c, c1, c2, s, s1, s2, lapx, lapr, r, mu
    mu = viscosity(icase)
    if (icase == iannulus .or. icase == ichord) then
      r = sqrt(x**2 + y**2)
      v = (1.0_dp - 4.0_dp/r**2)*[-y, x]
      p = x*y
      f = [y, x]
    else if (icase == isquare .or. icase == inavier) then
      v = [sin(pi*x)*cos(pi*y), -cos(pi*x)*sin(pi*y)]
      p = cos(pi*x)*cos(pi*y)
      f = 2.0_dp*pi**2*mu*v + [-pi*sin(pi*x)*cos(pi*y), -pi*cos(pi*x)*sin(pi*y)]
      if (icase == inavier) f = f + rho*pi*[sin(pi*x)*cos(pi*x), sin(pi*y)*cos(pi*y)]
    else
      ! vx = pi sin(pi x) c(r), c = cos(pi r)/r;  vr = -pi cos(pi x) s(r), s = sin(pi r)/r
      c = cos(pi*y)/y
      c1 = -pi*sin(pi*y)/y - cos(pi*y)/y**2
      c2 = -pi**2*cos(pi*y)/y + 2.0_dp*pi*sin(pi*y)/y**2 + 2.0_dp*cos(pi*y)/y**3
      s = sin(pi*y)/y
      s1 = pi*cos(pi*y)/y - sin(pi*y)/y**2
      s2 = -pi**2*sin(pi*y)/y - 2.0_dp*pi*cos(pi*y)/y**2 + 2.0_dp*sin(pi*y)/y**3
      v = [pi*sin(pi*x)*c, -pi*cos(pi*x)*s]
      p = y*cos(pi*x)
      lapx = pi*sin(pi*x)*(-pi**2*c + c2 + c1/y)
      lapr = -pi*cos(pi*x)*(-pi**2*s + s2 + s1/y - s/y**2)
      f = -mu*[lapx, lapr] + [-pi*y*sin(pi*x), cos(pi*x)]
    end if
  end subroutine exact

  !> Viscosity of a case [Pa s].
  real(dp) function viscosity(icase)
    integer, intent(in) :: icase         !< the case
    viscosity = merge(mu_ns, mu_stokes, icase == inavier)
  end function viscosity

  !> Node grid of the n x n mesh of 9-node quads: (2n+1)^2 nodes, node (i,j) numbered j*(2n+1)+i+1.
  !> Square and pipe section: quad9_grid_nodes (distorted, straight sides). Annulus: corners on the
  !> polar grid; straight sides (midside and centre nodes at the means of the corners), except for
  !> the isoparametric annulus, where every node is on the polar grid (sides on the arcs and rays).
  subroutine mesh_nodes(icase, n, xn)
    integer, intent(in) :: icase         !< isquare, ipipe, iannulus or ichord
    integer, intent(in) :: n             !< elements per direction
    real(dp), intent(out) :: xn(:,:)     !< node coordinates (2, (2n+1)^2) [m]
    integer :: i, j, m
    real(dp) :: h
    if (icase /= iannulus .and. icase /= ichord) then
      call quad9_grid_nodes(n, merge(0.5_dp, 0.0_dp, icase == ipipe), .true., xn)
      return
    end if
    m = 2*n + 1
    h = 1.0_dp/n
    do j = 0, 2*n
      do i = 0, 2*n
        xn(:,j*m+i+1) = (1.0_dp + 0.5_dp*i*h)*[cos(0.25_dp*pi*j*h), sin(0.25_dp*pi*j*h)]
      end do
    end do
    if (icase == ichord) call quad9_grid_nodes(n, 0.0_dp, .false., xn)
  end subroutine mesh_nodes

  !> Assemble, solve and measure one mesh: L2 errors and the worst element mass balance.
  subroutine solve_mms(icase, n, errv, errp, emass, niter)
    integer, intent(in) :: icase         !< isquare, ipipe, iannulus or ichord
    integer, intent(in) :: n             !< elements per direction
    real(dp), intent(out) :: errv        !< |v_h - v|_L2 / |v|_L2
    real(dp), intent(out) :: errp        !< |p_h - p - mean|_L2 / |p - mean(p)|_L2
    real(dp), intent(out) :: emass       !< max over elements of |R_19| / int |v.n| (r) ds
    integer, intent(out) :: niter        !< Newton steps taken
    real(dp), allocatable :: xn(:,:), u(:), ak(:,:), rhs(:), bn(:,:)
    logical, allocatable :: fixed(:)
    real(dp) :: xe(2,9), ve(2,9), pe(3), bf(2,9), z(2,9), ske(21,21), re(21), prm(8), pdum, vdum(2)
    real(dp) :: outf, flux
    integer :: iopt(8), nn, neq, np0, k, ie, je, ierr, dofs(21), nodes(9), ib, jb, iaxi
    iaxi = merge(1, 0, icase == ipipe)
    nn = (2*n + 1)**2
    np0 = 2*nn
    neq = np0 + 3*n*n
    allocate(xn(2,nn), u(neq), ak(neq,neq), rhs(neq), fixed(neq), bn(2,nn))
    call mesh_nodes(icase, n, xn)
    u = 0.0_dp
    fixed = .false.
    do k = 1, nn
      call exact(icase, xn(1,k), xn(2,k), vdum, pdum, bn(:,k))
      ib = mod(k - 1, 2*n + 1)
      jb = (k - 1)/(2*n + 1)
      if (ib == 0 .or. jb == 0 .or. ib == 2*n .or. jb == 2*n) then
        fixed(2*k-1:2*k) = .true.
        u(2*k-1:2*k) = vdum
      end if
    end do
    nodes = quad9_grid_element(n, 0, 0)
    call exact(icase, xn(1,nodes(9)), xn(2,nodes(9)), vdum, u(np0+1), bf(:,1))
    fixed(np0+1) = .true.
    prm = 0.0_dp
    prm(1:2) = [rho, viscosity(icase)]
    iopt = 0
    iopt(1) = merge(1, 0, icase == inavier)
    iopt(2) = iaxi
    iopt(3) = merge(0, 1, icase == ipipe)
    z = 0.0_dp
    do niter = 1, max_newton
      ak = 0.0_dp
      rhs = 0.0_dp
      do je = 0, n - 1
        do ie = 0, n - 1
          call gather(n, ie, je, xn, bn, u, np0, xe, ve, pe, bf, dofs)
          call flu9q(xe, ve, pe, z, z, bf, prm, iopt, ske, re, ierr)
          call stop_on_ierr(ierr, 'FLU9Q')
          call scatter_element(dofs, ske, re, ak, rhs)
        end do
      end do
      call newton_update(fixed, ak, rhs, u)
      if (maxval(abs(rhs)) <= tol_newton*maxval(abs(u))) exit
    end do
    niter = min(niter, max_newton + 1)
    ! errors and element mass balance
    emass = 0.0_dp
    call l2_errors(icase, n, xn, bn, u, np0, errv, errp)
    do je = 0, n - 1
      do ie = 0, n - 1
        call gather(n, ie, je, xn, bn, u, np0, xe, ve, pe, bf, dofs)
        call flu9q(xe, ve, pe, z, z, bf, prm, iopt, ske, re, ierr)
        call stop_on_ierr(ierr, 'FLU9Q')
        call quad9_outflow(xe, ve, iaxi, outf, flux)
        emass = max(emass, abs(re(19))/flux)
      end do
    end do
  end subroutine solve_mms

  !> Element (ie, je): node coordinates, nodal velocities, pressure dofs, body force, global dofs.
  subroutine gather(n, ie, je, xn, bn, u, np0, xe, ve, pe, bf, dofs)
    integer, intent(in) :: n, ie, je, np0          !< mesh size, element, first pressure dof - 1
    real(dp), intent(in) :: xn(:,:), bn(:,:), u(:) !< nodes [m], nodal body force, unknowns
    real(dp), intent(out) :: xe(2,9), ve(2,9), pe(3), bf(2,9)
    integer, intent(out) :: dofs(21)               !< global dof of each element unknown
    integer :: nodes(9), a, e
    nodes = quad9_grid_element(n, ie, je)
    e = je*n + ie + 1
    do a = 1, 9
      xe(:,a) = xn(:,nodes(a))
      bf(:,a) = bn(:,nodes(a))
      dofs(2*a-1:2*a) = [2*nodes(a)-1, 2*nodes(a)]
      ve(:,a) = u(dofs(2*a-1:2*a))
    end do
    dofs(19:21) = np0 + 3*(e - 1) + [1, 2, 3]
    pe = u(dofs(19:21))
  end subroutine gather

  !> Relative L2 errors of velocity and (mean-removed) pressure, at FLU9GP's 3x3 Gauss points.
  subroutine l2_errors(icase, n, xn, bn, u, np0, errv, errp)
    integer, intent(in) :: icase, n, np0           !< case, mesh size, first pressure dof - 1
    real(dp), intent(in) :: xn(:,:), bn(:,:), u(:) !< nodes [m], nodal body force, unknowns
    real(dp), intent(out) :: errv, errp            !< relative errors [-]
    real(dp) :: xe(2,9), ve(2,9), pe(3), bf(2,9), xg(2,9), wg(9), ug(3,9), v(2), p, f(2)
    real(dp) :: sv, sve, sw, sp, sp2, se, se2
    integer :: ie, je, g, dofs(21), ierr
    sv = 0.0_dp; sve = 0.0_dp; sw = 0.0_dp; sp = 0.0_dp; sp2 = 0.0_dp; se = 0.0_dp; se2 = 0.0_dp
    do je = 0, n - 1
      do ie = 0, n - 1
        call gather(n, ie, je, xn, bn, u, np0, xe, ve, pe, bf, dofs)
        call flu9gp(xe, ve, pe, merge(1, 0, icase == ipipe), xg, wg, ug, ierr)
        call stop_on_ierr(ierr, 'FLU9GP')
        do g = 1, 9
          call exact(icase, xg(1,g), xg(2,g), v, p, f)
          sv = sv + wg(g)*sum(v**2)
          sve = sve + wg(g)*sum((ug(1:2,g) - v)**2)
          sw = sw + wg(g)
          sp = sp + wg(g)*p
          sp2 = sp2 + wg(g)*p**2
          se = se + wg(g)*(ug(3,g) - p)
          se2 = se2 + wg(g)*(ug(3,g) - p)**2
        end do
      end do
    end do
    errv = sqrt(sve/sv)
    errp = sqrt((se2 - se**2/sw)/(sp2 - sp**2/sw))
  end subroutine l2_errors

end program test_flu9q_mms
