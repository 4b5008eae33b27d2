!> Purpose: field transfer between unrelated unstructured quad meshes (meshgen + tri2quad).
!> Checks (reference: interpolation theory for bilinear elements):
!>  1. a linear field f = 1 + 2x - 3y is carried exactly (max error <= 1e-12 relative);
!>  2. a smooth field f = sin(pi x) cos(pi y) converges O(h^2) in the max nodal error when the
!>     old mesh is refined (observed order between the two finest levels >= 1.8);
!>  3. with a hole that moved between the meshes, the nodes in the zone the hole left are
!>     reported unresolved (count > 0) and fill_from_nearest leaves none without a value.
!> The cost per node is printed (not asserted: timings belong in make bench).
program test_transfer
  use pakfsi_kinds, only: dp
  use model_types, only: model, obstacle_circle, bc_noslip, boundary_part, obstacle
  use mesh_types, only: quad_mesh
  use deck_model, only: read_model
  use fluid_mesh_builder, only: make_fluid_mesh
  use field_transfer, only: transfer_report, transfer_fields, fill_from_nearest
  use run_timers, only: phase_times, wall_time
  use c_bridge, only: pk_parallel_init, pk_parallel_finalize
  use api_test_kit, only: finish_checks, repo_root
  implicit none
  real(dp), parameter :: pi = 3.141592653589793238462643383279_dp
  real(dp), parameter :: old_sizes(3) = [0.08_dp, 0.04_dp, 0.02_dp]
  type(model) :: m
  type(quad_mesh) :: q_new, q_old
  type(phase_times) :: times
  type(transfer_report) :: rep
  real(dp), allocatable :: f_old(:,:), f_new(:,:)
  logical, allocatable :: found(:)
  real(dp) :: err(3), h(3), t0, lin_err, order
  integer :: lev, nfail, rc, i
  integer(4) :: rank, nranks
  character(len=1024) :: root

  rc = pk_parallel_init(rank, nranks)
  root = repo_root()
  nfail = 0
  call read_model(trim(root)//'/tests/api_f95/decks/mms_square.dat', m)
  m%mesh%size = 0.033_dp
  call execute_command_line('mkdir -p new old1 old2 old3 hole_a hole_b')
  call make_fluid_mesh(m, 'new', 'new mesh', q_new, times)
  allocate (f_new(1, q_new%nnode), found(q_new%nnode))
  write (*, '(a)') '  old h     old nodes  new nodes  linear err     smooth err    us/node'
  do lev = 1, 3
     m%mesh%size = old_sizes(lev)
     call make_fluid_mesh(m, 'old'//achar(48 + lev), 'old mesh', q_old, times)
     allocate (f_old(1, q_old%nnode))
     do i = 1, q_old%nnode
        f_old(1, i) = linear(q_old%x(:, i))
     end do
     t0 = wall_time()
     call transfer_fields(q_old, f_old, q_new, f_new, found, rep)
     t0 = wall_time() - t0
     lin_err = maxval([(abs(f_new(1, i) - linear(q_new%x(:, i))), i = 1, q_new%nnode)])
     do i = 1, q_old%nnode
        f_old(1, i) = smooth(q_old%x(:, i))
     end do
     call transfer_fields(q_old, f_old, q_new, f_new, found, rep)
     err(lev) = maxval([(abs(f_new(1, i) - smooth(q_new%x(:, i))), i = 1, q_new%nnode)])
     h(lev) = sqrt(1.0_dp / q_old%nelem)
     write (*, '(f8.4,2i11,2es14.4,f10.3)') old_sizes(lev), q_old%nnode, q_new%nnode, lin_err, &
          err(lev), 1.0e6_dp * t0 / q_new%nnode
     if (lin_err > 1.0e-12_dp * 4.0_dp .or. rep%unresolved > 0) then
        write (*, '(a)') '  FAIL linear field not exact (tolerance 4e-12 = 1e-12 x max|f|) or nodes unresolved'
        nfail = nfail + 1
     end if
     deallocate (f_old)
  end do
  order = log(err(2) / err(3)) / log(h(2) / h(3))
  write (*, '(a,f6.3,a)') '  smooth field: observed order ', order, ' (reference 2, pass >= 1.8)'
  if (order < 1.8_dp) nfail = nfail + 1
  call moved_hole_check(m, nfail)
  call pk_parallel_finalize()
  call finish_checks('test_transfer', nfail)

contains

  !> f = 1 + 2x - 3y.
  pure real(dp) function linear(x)
    real(dp), intent(in) :: x(2)
    linear = 1.0_dp + 2.0_dp * x(1) - 3.0_dp * x(2)
  end function linear

  !> f = sin(pi x) cos(pi y).
  pure real(dp) function smooth(x)
    real(dp), intent(in) :: x(2)
    smooth = sin(pi * x(1)) * cos(pi * x(2))
  end function smooth

  !> A circular hole at (0.45, 0.5) in the old mesh and at (0.55, 0.5) in the new one.
  subroutine moved_hole_check(m, nfail)
    type(model), intent(inout) :: m      !< the square model (a hole part is added)
    integer, intent(inout)     :: nfail  !< failed checks
    type(quad_mesh) :: qa, qb
    type(boundary_part) :: hole_part
    real(dp), allocatable :: fa(:,:), fb(:,:)
    logical, allocatable :: fnd(:)
    integer :: i
    hole_part%name = 'hole'
    hole_part%bc = bc_noslip
    m%parts = [m%parts, hole_part]
    if (allocated(m%obstacles)) deallocate (m%obstacles)
    allocate (m%obstacles(1))
    m%obstacles(1)%kind = obstacle_circle
    m%obstacles(1)%part = size(m%parts)
    m%obstacles(1)%radius = 0.15_dp
    m%mesh%size = 0.03_dp
    m%obstacles(1)%center = [0.45_dp, 0.5_dp]
    call make_fluid_mesh(m, 'hole_a', 'hole a', qa, times)
    m%obstacles(1)%center = [0.55_dp, 0.5_dp]
    call make_fluid_mesh(m, 'hole_b', 'hole b', qb, times)
    allocate (fa(1, qa%nnode), fb(1, qb%nnode), fnd(qb%nnode))
    do i = 1, qa%nnode
       fa(1, i) = linear(qa%x(:, i))
    end do
    call transfer_fields(qa, fa, qb, fb, fnd, rep)
    write (*, '(a,i0,a,i0,a)') '  moved hole: ', rep%interpolated, ' nodes interpolated, ', &
         rep%unresolved, ' in the zone the hole left'
    if (rep%unresolved == 0) then
       write (*, '(a)') '  FAIL expected unresolved nodes behind the moved hole'
       nfail = nfail + 1
    end if
    call fill_from_nearest(qb%x, fb, fnd)
    if (.not. all(fnd)) then
       write (*, '(a)') '  FAIL nodes left without a value'
       nfail = nfail + 1
    end if
  end subroutine moved_hole_check
end program test_transfer
