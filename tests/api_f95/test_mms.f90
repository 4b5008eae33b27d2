!> Purpose: manufactured-solution verification of the stabilised Q1/Q1 fluid solver on
!> unstructured meshes from meshgen + tri2quad (unit square, 3 mesh levels), for Stokes and for
!> steady Navier-Stokes.
!> Exact solution (divergence-free, stream function psi = sin^2(pi x) sin^2(pi y)):
!>   u = pi sin^2(pi x) sin(2 pi y),  v = -pi sin(2 pi x) sin^2(pi y),  p = cos(pi x) cos(pi y)
!> Body force f = rho (v.grad) v - mu Lap v + grad p, evaluated from the exact fields by 4th-order
!> central differences (step 1e-3; error ~1e-9, far below the discretisation error).
!> Reference: optimal rates for equal-order stabilised elements: velocity L2 error O(h^2),
!> pressure L2 error at least O(h). Pass: observed rate between the two finest levels
!> >= 1.8 for the velocity and >= 0.9 for the pressure, and the errors decrease at every level.
program test_mms
  use pakfsi_kinds, only: dp
  use model_types, only: model, eq_stokes, eq_navier_stokes
  use mesh_types, only: quad_mesh
  use deck_model, only: read_model
  use fluid_mesh_builder, only: make_fluid_mesh
  use fluid_problem, only: fluid_state, fluid_setup
  use linear_solver, only: sparse_solver, solver_open, solver_set_pattern, solver_close
  use newton_solver, only: newton_report, newton_solve
  use run_timers, only: phase_times
  use pak_kernels, only: flu4gp
  use c_bridge, only: pk_parallel_init, pk_parallel_finalize
  use api_test_kit, only: finish_checks, repo_root
  implicit none
  real(dp), parameter :: pi = 3.141592653589793238462643383279_dp
  real(dp), parameter :: sizes(3) = [0.1_dp, 0.05_dp, 0.025_dp]
  integer :: rc, nfail
  integer(4) :: rank, nranks
  character(len=1024) :: root

  rc = pk_parallel_init(rank, nranks)
  root = repo_root()
  nfail = 0
  call convergence_study('Stokes', eq_stokes, 1.0_dp, nfail)
  call convergence_study('Navier-Stokes', eq_navier_stokes, 0.1_dp, nfail)
  call pk_parallel_finalize()
  call finish_checks('test_mms', nfail)

contains

  !> Solve on the 3 levels, print errors and rates, count failed checks.
  subroutine convergence_study(label, equations, mu, nfail)
    character(len=*), intent(in) :: label      !< name for the printout
    integer, intent(in)          :: equations  !< eq_stokes or eq_navier_stokes
    real(dp), intent(in)         :: mu         !< viscosity [Pa s]
    integer, intent(inout)       :: nfail      !< failed checks
    real(dp) :: h(3), eu(3), ep(3), ru, rp
    integer :: lev
    write (*, '(a,a,a,f5.2,a)') '--- ', label, ' (rho = 1, mu = ', mu, ')'
    write (*, '(a)') '   h_eff        DOFs     |u-u_h|_L2      |p-p_h|_L2    rate_u  rate_p'
    do lev = 1, 3
       call solve_level(equations, mu, sizes(lev), h(lev), eu(lev), ep(lev), lev)
    end do
    ru = log(eu(2) / eu(3)) / log(h(2) / h(3))
    rp = log(ep(2) / ep(3)) / log(h(2) / h(3))
    write (*, '(a,f6.3,a,f6.3)') '   observed rates (two finest levels): velocity ', ru, &
         ', pressure ', rp
    write (*, '(a)') '   reference: velocity >= 1.8 (O(h^2)), pressure >= 0.9 (O(h))'
    if (ru < 1.8_dp) then
       write (*, '(a)') '   FAIL velocity rate'
       nfail = nfail + 1
    end if
    if (rp < 0.9_dp) then
       write (*, '(a)') '   FAIL pressure rate'
       nfail = nfail + 1
    end if
    if (.not. (eu(2) < eu(1) .and. eu(3) < eu(2) .and. ep(2) < ep(1) .and. ep(3) < ep(2))) then
       write (*, '(a)') '   FAIL errors do not decrease at every level'
       nfail = nfail + 1
    end if
  end subroutine convergence_study

  !> One mesh level: mesh, exact boundary values, nodal body force, Newton, L2 errors.
  subroutine solve_level(equations, mu, hsize, heff, eu, ep, lev)
    integer, intent(in)   :: equations  !< eq_stokes or eq_navier_stokes
    real(dp), intent(in)  :: mu         !< viscosity [Pa s]
    real(dp), intent(in)  :: hsize      !< triangle size of the level [m]
    real(dp), intent(out) :: heff       !< sqrt(area / quads) [m]
    real(dp), intent(out) :: eu, ep     !< velocity and pressure L2 errors
    integer, intent(in)   :: lev        !< level number (work folder name)
    type(model) :: m
    type(quad_mesh) :: q
    type(fluid_state) :: f
    type(sparse_solver) :: solver
    type(phase_times) :: times
    type(newton_report) :: rep
    character(len=16) :: dir
    integer :: node, k
    call read_model(trim(root)//'/tests/api_f95/decks/mms_square.dat', m)
    m%fluid%equations = equations
    m%fluid%viscosity = mu
    m%mesh%size = hsize
    write (dir, '(a,i0)') 'level', lev
    call execute_command_line('mkdir -p '//trim(dir))
    call make_fluid_mesh(m, trim(dir), 'mms level', q, times)
    call fluid_setup(f, m, q)
    call solver_open(solver, m%solver%kind)
    call solver_set_pattern(solver, f%sys%pat)
    allocate (f%bforce(2, q%nnode))
    do node = 1, q%nnode
       f%bforce(:, node) = body_force(q%x(:, node), m%fluid%density, mu, &
            equations == eq_navier_stokes)
       do k = 1, 2
          if (f%d%id(k, node) == 0) f%u(k, node) = exact(q%x(:, node), k)
       end do
    end do
    if (f%d%pinned_node > 0) f%u(3, f%d%pinned_node) = exact(q%x(:, f%d%pinned_node), 3)
    call newton_solve(f, solver, m%newton, 'mms', times, rep)
    call l2_errors(q, f%u, eu, ep)
    heff = sqrt(1.0_dp / q%nelem)
    write (*, '(f10.5,i10,2es16.6)') heff, f%d%neq, eu, ep
    call solver_close(solver)
  end subroutine solve_level

  !> Exact component k (1 u, 2 v, 3 p) at x.
  pure real(dp) function exact(x, k)
    real(dp), intent(in) :: x(2)  !< point
    integer, intent(in)  :: k     !< component
    select case (k)
    case (1)
       exact = pi * sin(pi * x(1))**2 * sin(2.0_dp * pi * x(2))
    case (2)
       exact = -pi * sin(2.0_dp * pi * x(1)) * sin(pi * x(2))**2
    case default
       exact = cos(pi * x(1)) * cos(pi * x(2))
    end select
  end function exact

  !> d(component k)/d(x_j) by 4th-order central differences.
  pure real(dp) function d1(x, k, j)
    real(dp), intent(in) :: x(2)  !< point
    integer, intent(in)  :: k, j  !< component, direction
    real(dp), parameter :: s = 1.0e-3_dp
    real(dp) :: e(2)
    e = 0.0_dp
    e(j) = s
    d1 = (-exact(x + 2 * e, k) + 8 * exact(x + e, k) - 8 * exact(x - e, k) + exact(x - 2 * e, k)) &
         / (12 * s)
  end function d1

  !> d2(component k)/d(x_j)^2 by 4th-order central differences.
  pure real(dp) function d2(x, k, j)
    real(dp), intent(in) :: x(2)  !< point
    integer, intent(in)  :: k, j  !< component, direction
    real(dp), parameter :: s = 1.0e-3_dp
    real(dp) :: e(2)
    e = 0.0_dp
    e(j) = s
    d2 = (-exact(x + 2 * e, k) + 16 * exact(x + e, k) - 30 * exact(x, k) + 16 * exact(x - e, k) &
         - exact(x - 2 * e, k)) / (12 * s * s)
  end function d2

  !> f = rho (v.grad) v - mu Lap v + grad p at x [N/m^3] (convective part only when asked).
  function body_force(x, rho, mu, convection_on) result(f)
    real(dp), intent(in) :: x(2), rho, mu  !< point, density, viscosity
    logical, intent(in)  :: convection_on  !< Navier-Stokes
    real(dp) :: f(2)
    integer :: k
    real(dp) :: conv
    do k = 1, 2
       conv = exact(x, 1) * d1(x, k, 1) + exact(x, 2) * d1(x, k, 2)
       f(k) = -mu * (d2(x, k, 1) + d2(x, k, 2)) + d1(x, 3, k)
       if (convection_on) f(k) = f(k) + rho * conv
    end do
  end function body_force

  !> Velocity L2 error and pressure L2 error (after removing the mean difference), 3x3 Gauss.
  subroutine l2_errors(q, u, eu, ep)
    type(quad_mesh), intent(in) :: q       !< the mesh
    real(dp), intent(in)        :: u(:,:)  !< (3, nnode) solution
    real(dp), intent(out)       :: eu, ep  !< errors
    real(dp) :: xe(2, 4), ue(3, 4), xg(2, 9), wg(9), ug(3, 9), area, pmean, dpv
    integer :: e, g, ierr
    eu = 0.0_dp
    area = 0.0_dp
    pmean = 0.0_dp
    do e = 1, q%nelem
       xe = q%x(:, q%conn(:, e))
       ue = u(:, q%conn(:, e))
       call flu4gp(xe, ue, 0, 3, xg, wg, ug, ierr)
       do g = 1, 9
          eu = eu + wg(g) * ((ug(1, g) - exact(xg(:, g), 1))**2 + (ug(2, g) - exact(xg(:, g), 2))**2)
          pmean = pmean + wg(g) * (ug(3, g) - exact(xg(:, g), 3))
          area = area + wg(g)
       end do
    end do
    pmean = pmean / area
    ep = 0.0_dp
    do e = 1, q%nelem
       xe = q%x(:, q%conn(:, e))
       ue = u(:, q%conn(:, e))
       call flu4gp(xe, ue, 0, 3, xg, wg, ug, ierr)
       do g = 1, 9
          dpv = ug(3, g) - exact(xg(:, g), 3) - pmean
          ep = ep + wg(g) * dpv**2
       end do
    end do
    eu = sqrt(eu)
    ep = sqrt(ep)
  end subroutine l2_errors
end program test_mms
