!> Benchmark driver (not a test): the field transfer of api_f95/mesh/field_transfer on given meshes,
!> for bench/fsi_bench.py (transfer error per remesh, its accumulation, cost against n).
!> usage: transfer_bench chain MESH0 MESH1 ... MESHK
!>          smooth field f(x, y) = sin(3x) cos(2y) + x y / 2 given at MESH0's nodes, carried
!>          MESH0 -> MESH1 -> ... -> MESHK; per remesh k one line
!>          "remesh k nnode_old nnode_new unresolved time_s err_step err_chain", err_step the
!>          max error of the transfer of the exact field from MESH(k-1), err_chain that of the
!>          carried field (nodes in no old element, where a hole moved, take the exact value, as
!>          the solver gives them the solid's velocity: the error is the transfer's alone).
!>        transfer_bench roundtrip MESHA FIELDA MESHB
!>          the nodal field in FIELDA ("pakfsi-field 1", "nodes N ncomp", then N lines of ncomp
!>          values) carried A -> B -> A; prints "roundtrip nnode_a nnode_b unresolved
!>          max|f_back - f| max|f|" over the nodes found both ways.
!> Exit 0 ok, 2 bad command line or input file (one *ERROR line).
program transfer_bench
  use pakfsi_kinds, only: dp
  use mesh_types, only: quad_mesh
  use mesh_io, only: read_quad_mesh
  use field_transfer, only: transfer_report, transfer_fields
  use run_timers, only: wall_time
  use error_handling, only: fatal_error, exit_bad_input
  implicit none
  character(len=512) :: mode, arg
  integer :: nargs
  nargs = command_argument_count()
  if (nargs < 1) call usage_error()
  call get_command_argument(1, mode)
  select case (trim(mode))
  case ('chain')
     if (nargs < 3) call usage_error()
     call run_chain(nargs - 1)
  case ('roundtrip')
     if (nargs /= 4) call usage_error()
     call run_roundtrip()
  case default
     call usage_error()
  end select

contains

  !> Fatal: bad command line.
  subroutine usage_error()
    call fatal_error('transfer_bench', 'usage: transfer_bench chain MESH0 MESH1 ... | '// &
         'roundtrip MESHA FIELDA MESHB', exit_bad_input)
  end subroutine usage_error

  !> The smooth test field at the nodes of q [-].
  subroutine exact_field(q, f)
    type(quad_mesh), intent(in)        :: q        !< the mesh
    real(dp), allocatable, intent(out) :: f(:,:)   !< (1, nnode) field values
    allocate (f(1, q%nnode))
    f(1, :) = sin(3.0_dp * q%x(1, :)) * cos(2.0_dp * q%x(2, :)) + 0.5_dp * q%x(1, :) * q%x(2, :)
  end subroutine exact_field

  !> Carry the smooth field through nmesh meshes given on the command line (arguments 2...).
  subroutine run_chain(nmesh)
    integer, intent(in) :: nmesh   !< number of mesh files
    type(quad_mesh) :: q_old, q_new
    type(transfer_report) :: rep
    real(dp), allocatable :: f_exact_old(:,:), f_exact_new(:,:), f_chain(:,:), f_step(:,:), g(:,:)
    logical, allocatable :: found(:)
    real(dp) :: t0, dt_transfer, err_step, err_chain
    integer :: k
    call get_command_argument(2, arg)
    call read_quad_mesh(trim(arg), q_old)
    call exact_field(q_old, f_exact_old)
    f_chain = f_exact_old
    do k = 1, nmesh - 1
       call get_command_argument(k + 2, arg)
       call read_quad_mesh(trim(arg), q_new)
       call exact_field(q_new, f_exact_new)
       allocate (f_step(1, q_new%nnode), g(1, q_new%nnode), found(q_new%nnode))
       t0 = wall_time()
       call transfer_fields(q_old, f_exact_old, q_new, f_step, found, rep)
       dt_transfer = wall_time() - t0
       call transfer_fields(q_old, f_chain, q_new, g, found, rep)
       where (.not. spread(found, 1, 1)) g = f_exact_new
       err_step = maxval(abs(f_step(1, :) - f_exact_new(1, :)), mask=found)
       err_chain = maxval(abs(g(1, :) - f_exact_new(1, :)))
       write (*, '(a,i0,1x,i0,1x,i0,1x,i0,4(1x,es12.5))') 'remesh ', k, q_old%nnode, &
            q_new%nnode, rep%unresolved, dt_transfer, err_step, err_chain
       q_old = q_new
       f_exact_old = f_exact_new
       f_chain = g
       deallocate (f_step, g, found)
    end do
  end subroutine run_chain

  !> Read a pakfsi-field 1 file (nodal values) of nnode nodes.
  subroutine read_field(path, nnode, f)
    character(len=*), intent(in)       :: path    !< the file
    integer, intent(in)                :: nnode   !< nodes expected
    real(dp), allocatable, intent(out) :: f(:,:)  !< (ncomp, nnode)
    character(len=64) :: word
    integer :: u, ios, n, ncomp, i
    open (newunit=u, file=path, status='old', action='read', iostat=ios)
    if (ios /= 0) call fatal_error('transfer_bench', 'cannot open '//path, exit_bad_input)
    read (u, '(a)', iostat=ios) word
    if (ios /= 0 .or. word /= 'pakfsi-field 1') call fatal_error('transfer_bench', path// &
         ': expected "pakfsi-field 1"', exit_bad_input)
    read (u, *, iostat=ios) word, n, ncomp
    if (ios /= 0 .or. word /= 'nodes' .or. n /= nnode .or. ncomp < 1) call fatal_error( &
         'transfer_bench', path//': expected "nodes N ncomp" with N the mesh''s nodes', &
         exit_bad_input)
    allocate (f(ncomp, n))
    do i = 1, n
       read (u, *, iostat=ios) f(:, i)
       if (ios /= 0) call fatal_error('transfer_bench', path//': bad value line', exit_bad_input)
    end do
    close (u)
  end subroutine read_field

  !> Carry a given nodal field A -> B -> A and report the difference.
  subroutine run_roundtrip()
    type(quad_mesh) :: qa, qb
    type(transfer_report) :: rep_ab, rep_ba
    real(dp), allocatable :: fa(:,:), fb(:,:), fback(:,:)
    logical, allocatable :: found_b(:), found_a(:), ok_a(:)
    integer :: ia, e
    call get_command_argument(2, arg)
    call read_quad_mesh(trim(arg), qa)
    call get_command_argument(3, arg)
    call read_field(trim(arg), qa%nnode, fa)
    call get_command_argument(4, arg)
    call read_quad_mesh(trim(arg), qb)
    allocate (fb(size(fa, 1), qb%nnode), fback(size(fa, 1), qa%nnode), found_b(qb%nnode), &
         found_a(qa%nnode))
    call transfer_fields(qa, fa, qb, fb, found_b, rep_ab)
    call transfer_fields(qb, fb, qa, fback, found_a, rep_ba)
    ! A node of A counts when it was found in B and every node of its B element was found in A.
    ok_a = found_a
    do ia = 1, qa%nnode
       if (.not. ok_a(ia)) cycle
       do e = 1, size(fa, 1)
          if (.not. (abs(fback(e, ia)) <= huge(1.0_dp))) ok_a(ia) = .false.
       end do
    end do
    write (*, '(a,i0,1x,i0,1x,i0,2(1x,es12.5))') 'roundtrip ', qa%nnode, qb%nnode, &
         rep_ab%unresolved + rep_ba%unresolved, &
         maxval(abs(fback - fa), mask=spread(ok_a .and. unresolved_free(qb, found_b, qa), 1, &
         size(fa, 1))), maxval(abs(fa))
  end subroutine run_roundtrip

  !> Nodes of A away from B's unresolved nodes: A nodes whose value came back only from found B
  !> nodes cannot be told cheaply, so all A nodes count when B had no unresolved node, and
  !> otherwise those farther than 3 local sizes from every unresolved B node.
  function unresolved_free(qb, found_b, qa) result(ok)
    type(quad_mesh), intent(in) :: qb, qa      !< meshes B and A
    logical, intent(in)         :: found_b(:)  !< B nodes found in A
    logical :: ok(qa%nnode)
    real(dp), allocatable :: xb(:,:)
    real(dp) :: reach
    integer :: i
    ok = .true.
    if (all(found_b)) return
    xb = qb%x(:, pack([(i, i = 1, qb%nnode)], .not. found_b))
    reach = 3.0_dp * maxval(norm2(qb%x(:, qb%conn(1, :)) - qb%x(:, qb%conn(3, :)), dim=1))
    do i = 1, qa%nnode
       ok(i) = minval(norm2(xb - spread(qa%x(:, i), 2, size(xb, 2)), dim=1)) > reach
    end do
  end function unresolved_free
end program transfer_bench
