!> Purpose: the direct CSR assembly (block_pattern: pattern from the element blocks, values
!> added in place) equals the COO route (one slot per block entry, duplicates summed by the C
!> layer's pk_solver_set_pattern) entry by entry, on a mixed fluid-solid-contact system.
!> System: the fluid of tests/api_f95/decks/mms_square.dat (unit square, meshgen + tri2quad,
!> SIZE 0.1, Navier-Stokes, dt = 0.01) coupled with the two blocks of
!> inputs/examples/contact_blocks.dat (backward Euler; their initial gap is within the contact
!> distance, so elastic supports couple the blocks): the contour nodes of the lower block take
!> the velocity equations of the first fluid nodes with free velocities (as an FSI interface
!> does), and the interface
!> edges of those nodes carry the pressure follower correction. Fluid and solid states are set to
!> smooth non-zero fields so that every tangent term is present.
!> The system is built twice from the same inputs, with model%solver%coo_route .true. (reference)
!> and .false.; the COO values go through the C layer (pk_solver_set_pattern, set_values,
!> get_csr).
!> Checks (reference: the COO route's CSR):
!>  1. the system is mixed: supports > 0, interface edges > 0, and solid entries in slots of
!>     fluid entries > 0 (else the comparison would not cover the merging);
!>  2. same order n, same nnz, row pointers and column indices equal exactly;
!>  3. values equal exactly: max over entries of |a_direct - a_coo| / max |a_coo| of the
!>     entry's row = 0 (the direct route adds each slot's contributions in the order in which
!>     the C layer sums the COO route's duplicates: fluid elements, solid entries, edges);
!>  4. the residuals of the two routes are equal exactly (the route does not touch them).
program test_direct_csr
  use, intrinsic :: iso_c_binding, only: c_ptr, c_int32_t
  use pakfsi_kinds, only: dp, ik
  use model_types, only: model, eq_navier_stokes
  use mesh_types, only: quad_mesh
  use deck_model, only: read_model
  use fluid_mesh_builder, only: make_fluid_mesh
  use fluid_problem, only: fluid_setup
  use solid_problem, only: solid_setup, solid_prepare_step, solid_share_equations, body_ids, &
       mode_euler
  use fsi_interface, only: interface_map
  use interface_pressure, only: bind_interface_edges
  use fsi_problem, only: fsi_state, fsi_combine_pattern
  use run_timers, only: phase_times
  use c_bridge, only: pk_parallel_init, pk_parallel_finalize, pk_solver_new, pk_solver_set_pattern, &
       pk_solver_set_values, pk_solver_get_stats, pk_solver_get_csr, pk_solver_free, &
       pk_solver_stats_t, PK_SOLVER_UMFPACK, PK_OK, pk_error_text
  use api_test_kit, only: check_report, finish_checks, repo_root
  implicit none
  real(dp), parameter :: value_tol = 0.0_dp       !< check 3, relative to the row's largest entry
  real(dp), parameter :: fluid_size = 0.1_dp      !< triangle size of the fluid mesh [m]
  real(dp), parameter :: dt = 0.01_dp             !< time step [s]
  integer :: rc, nfail
  integer(c_int32_t) :: rank, nranks
  character(len=1024) :: root
  type(quad_mesh) :: q
  type(fsi_state) :: direct, coo
  real(dp), allocatable :: r_direct(:), r_coo(:)

  rc = pk_parallel_init(rank, nranks)
  root = repo_root()
  nfail = 0
  call fluid_mesh(q)
  call build_system(.false., q, direct, r_direct)
  call build_system(.true., q, coo, r_coo)
  call check_mixed(direct, nfail)
  call compare_with_coo(direct, coo, nfail)
  call check_report('residuals of both routes equal', maxval(abs(r_direct - r_coo)), 0.0_dp, nfail)
  call pk_parallel_finalize()
  call finish_checks('test_direct_csr', nfail)

contains

  !> The fluid mesh of the mms deck (made once: both routes use the same mesh).
  subroutine fluid_mesh(q)
    type(quad_mesh), intent(out) :: q  !< the mesh
    type(model) :: m
    type(phase_times) :: times
    call read_model(trim(root)//'/tests/api_f95/decks/mms_square.dat', m)
    m%mesh%size = fluid_size
    call execute_command_line('mkdir -p direct_csr_mesh')
    call make_fluid_mesh(m, 'direct_csr_mesh', 'direct CSR test', q, times)
  end subroutine fluid_mesh

  !> The coupled system by one route, assembled once at smooth non-zero states.
  subroutine build_system(coo_route, q, c, r)
    logical, intent(in)                :: coo_route  !< .true.: the COO reference route
    type(quad_mesh), intent(in)        :: q          !< the fluid mesh
    type(fsi_state), intent(out)       :: c          !< the coupled system
    real(dp), allocatable, intent(out) :: r(:)       !< its residual
    type(model) :: mf, ms
    type(interface_map) :: map
    type(body_ids), allocatable :: shared(:)
    character(len=200) :: bad
    integer :: b, k, node, nct
    call read_model(trim(root)//'/tests/api_f95/decks/mms_square.dat', mf)
    mf%fluid%equations = eq_navier_stokes
    mf%solver%coo_route = coo_route
    call read_model(trim(root)//'/inputs/examples/contact_blocks.dat', ms)
    ms%solver%coo_route = coo_route
    call fluid_setup(c%f, mf, q)
    do node = 1, q%nnode
       c%f%u(:, node) = [sin(3.0_dp * q%x(1, node)), cos(2.0_dp * q%x(2, node)), &
            q%x(1, node) * q%x(2, node)]
    end do
    c%f%uold = 0.5_dp * c%f%u
    c%f%dt = dt
    c%f%t = dt
    c%f%steady = .false.
    call solid_setup(c%s, ms, mode_euler)
    do b = 1, size(c%s%bodies)
       associate (x => c%s%bodies(b)%mesh%x0)
         c%s%bodies(b)%v(1, :) = 1.0e-2_dp * sin(x(2, :))
         c%s%bodies(b)%v(2, :) = -2.0e-2_dp * cos(x(1, :))
       end associate
    end do
    call solid_prepare_step(c%s, dt, dt, 1.0_dp)
    ! the lower block's free contour nodes share, in turn, the velocity equations of the fluid
    ! nodes whose velocities are free (held contour nodes stay hidden, as under a clamp)
    nct = size(c%s%bodies(1)%mesh%contour)
    allocate (shared(size(c%s%bodies)), map%ncontour(size(c%s%bodies)), &
         map%fluid_node(nct, size(c%s%bodies)))
    map%ncontour = 0
    map%fluid_node = 0
    do b = 1, size(c%s%bodies)
       allocate (shared(b)%id(2, c%s%bodies(b)%mesh%nnode))
       shared(b)%id = 0
    end do
    map%ncontour(1) = nct
    node = 0
    do k = 1, nct
       if (any(c%s%bodies(1)%id(:, c%s%bodies(1)%mesh%contour(k)) == 0)) cycle  ! held: hidden
       node = node + 1
       do while (any(c%f%d%id(1:2, node) == 0))
          node = node + 1
       end do
       map%fluid_node(k, 1) = node
       shared(1)%id(:, c%s%bodies(1)%mesh%contour(k)) = c%f%d%id(1:2, node)
    end do
    call solid_share_equations(c%s, c%f%d%neq, shared)
    call bind_interface_edges(c%s, c%f%d, map, q, .true., .false., c%edges)
    call fsi_combine_pattern(c)
    allocate (r(c%neq))
    call c%assemble(r, bad)
    if (len_trim(bad) > 0) then
       print '(a)', 'FAIL  assembly: '//trim(bad)
       error stop 1
    end if
  end subroutine build_system

  !> Check 1: supports, interface edges and solid entries in fluid slots are all present.
  subroutine check_mixed(c, nfail)
    type(fsi_state), intent(in) :: c      !< the direct system
    integer, intent(inout)      :: nfail  !< failed checks
    logical, allocatable :: fluid_hit(:)
    integer(ik) :: nshared
    allocate (fluid_hit(c%pat%nnz))
    fluid_hit = .false.
    fluid_hit(c%fluid_slot) = .true.
    nshared = count(fluid_hit(c%solid_slot))
    print '(a,i0,a,i0,a,i0,a,i0,a,i0,a)', 'system: ', c%neq, ' equations (', c%f%d%neq, &
         ' fluid), ', c%s%contact%sup%n, ' supports, ', c%edges%nedge, ' interface edges, ', &
         nshared, ' solid entries in slots of fluid entries'
    if (c%s%contact%sup%n < 1 .or. c%edges%nedge < 1 .or. nshared < 1) then
       print '(a)', 'FAIL  the system is not mixed (no supports, edges or shared slots)'
       nfail = nfail + 1
    end if
  end subroutine check_mixed

  !> Checks 2 and 3: the direct CSR against the COO route summed by the C layer.
  subroutine compare_with_coo(d, c, nfail)
    type(fsi_state), intent(in) :: d      !< direct route
    type(fsi_state), intent(in) :: c      !< COO route
    integer, intent(inout)      :: nfail  !< failed checks
    type(c_ptr) :: h
    type(pk_solver_stats_t) :: st
    integer(ik), allocatable :: row_ptr(:), col(:)
    real(dp), allocatable :: val(:)
    real(dp) :: worst, row_max
    integer(ik) :: r, k
    logical :: same
    call c_call(pk_solver_new(PK_SOLVER_UMFPACK, 0_c_int32_t, h), 'pk_solver_new')
    call c_call(pk_solver_set_pattern(h, c%neq, c%pat%nnz, c%pat%row, c%pat%col), &
         'pk_solver_set_pattern')
    call c_call(pk_solver_set_values(h, c%vals), 'pk_solver_set_values')
    call c_call(pk_solver_get_stats(h, st), 'pk_solver_get_stats')
    allocate (row_ptr(st%n + 1), col(st%nnz), val(st%nnz))
    call c_call(pk_solver_get_csr(h, row_ptr, col, val), 'pk_solver_get_csr')
    call pk_solver_free(h)
    print '(a,i0,a,i0,a)', 'COO route: ', c%pat%nnz, ' triplets -> ', st%nnz, ' CSR entries'
    same = st%n == d%neq .and. st%nnz == d%pat%nnz
    if (same) same = all(row_ptr == d%pat%row_ptr) .and. all(col == d%pat%col)
    call check_report('n, nnz, row pointers and columns equal (0 = equal)', &
         merge(0.0_dp, 1.0_dp, same), 0.0_dp, nfail)
    if (.not. same) return
    worst = 0.0_dp
    do r = 1, d%neq
       row_max = maxval(abs(val(row_ptr(r):row_ptr(r + 1) - 1)))
       if (row_max == 0.0_dp) cycle
       do k = row_ptr(r), row_ptr(r + 1) - 1
          worst = max(worst, abs(d%vals(k) - val(k)) / row_max)
       end do
    end do
    print '(a,i0,a,i0)', 'entries differing at all: ', count(d%vals /= val), ' of ', d%pat%nnz
    call check_report('values equal, relative to the row''s largest entry', worst, value_tol, nfail)
  end subroutine compare_with_coo

  !> Stop on a failed C call.
  subroutine c_call(code, name)
    integer, intent(in)          :: code  !< return code
    character(len=*), intent(in) :: name  !< the C function
    if (code == PK_OK) return
    print '(a)', 'FAIL  '//name//': '//pk_error_text()
    error stop 1
  end subroutine c_call
end program test_direct_csr
