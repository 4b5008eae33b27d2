!> Purpose: the equation numbering of 9-node (Q2P1) fluid meshes (number_fluid_equations):
!> velocity dofs at every node, 3 pressure dofs per element, p0 of element 1 pinned where the
!> pressure level is free; and the 4-node numbering beside it. Decks: the DFG channel
!> (tests/api_f95/decks/nine_node_cylinder.dat: velocity inlet, no-slip walls and cylinder, do-
!> nothing outlet) and the no-slip unit square (tests/api_f95/decks/mms_square.dat, size 0.25).
!> Reference: the counts from the mesh, done here independently: with F the nodes on the edges
!> (all their nodes) of VELOCITY/NOSLIP parts, neq = 2 (N - F) + 3 E - pin (9-node) and
!> 3 N - 2 F - pin (4-node), pin = 1 without an outflow/traction part; every equation number
!> 1..neq used exactly once; no nodal pressure dof on 9-node meshes. All checks exact.
program test_fluid_dofs_q2p1
  use pakfsi_kinds, only: dp, ik
  use model_types, only: model, bc_velocity, bc_noslip
  use mesh_types, only: quad_mesh
  use deck_model, only: read_model
  use fluid_mesh_builder, only: make_fluid_mesh
  use fluid_dofs, only: dof_map, number_fluid_equations
  use run_timers, only: phase_times
  use api_test_kit, only: check_report, finish_checks, repo_root
  implicit none
  character(len=1024) :: root
  integer :: nfail
  nfail = 0
  root = repo_root()
  call check_deck(trim(root)//'/tests/api_f95/decks/nine_node_cylinder.dat', 0.0_dp, 'channel', 0, nfail)
  call check_deck(trim(root)//'/tests/api_f95/decks/mms_square.dat', 0.25_dp, 'square', 1, nfail)
  call finish_checks('test_fluid_dofs_q2p1', nfail)

contains

  !> Mesh the deck with 4 and 9 nodes, number both, check against the independent counts.
  subroutine check_deck(path, hsize, label, pin, nfail)
    character(len=*), intent(in) :: path   !< deck file
    real(dp), intent(in)         :: hsize  !< mesh size to impose [m] (0: the deck's)
    character(len=*), intent(in) :: label  !< name for the printout and the work folders
    integer, intent(in)          :: pin    !< expected pinned pressure dofs (0 or 1)
    integer, intent(inout)       :: nfail  !< failed checks
    type(model) :: m
    type(quad_mesh) :: q4, q9
    type(dof_map) :: d4, d9
    type(phase_times) :: times
    integer :: f4, f9
    call read_model(path, m)
    if (hsize > 0.0_dp) m%mesh%size = hsize
    call execute_command_line('mkdir -p '//label//'4 '//label//'9')
    call make_fluid_mesh(m, label//'4', label//' 4-node', q4, times)
    call make_fluid_mesh(m, label//'9', label//' 9-node', q9, times, nen=9)
    call number_fluid_equations(m, q4, d4)
    call number_fluid_equations(m, q9, d9)
    f4 = count(dirichlet_nodes(m, q4))
    f9 = count(dirichlet_nodes(m, q9))
    print '(a,a,i0,a,i0,a,i0,a,i0,a)', label, ': 4-node neq ', d4%neq, ' (F ', f4, '), 9-node neq ', &
         d9%neq, ' (F ', f9, ')'
    call check_report(label//': 4-node neq = 3 N - 2 F - pin', real(abs(d4%neq &
         - (3 * q4%nnode - 2 * f4 - pin)), dp), 0.0_dp, nfail)
    call check_report(label//': 4-node has no element pressures', &
         merge(0.0_dp, 1.0_dp, .not. allocated(d4%pid)), 0.0_dp, nfail)
    call check_report(label//': 9-node neq = 2 (N - F) + 3 E - pin', real(abs(d9%neq &
         - (2 * (q9%nnode - f9) + 3 * q9%nelem - pin)), dp), 0.0_dp, nfail)
    call check_report(label//': 9-node has no nodal pressure dof', &
         real(count(d9%id(3, :) /= 0) + d9%pinned_node, dp), 0.0_dp, nfail)
    call check_report(label//': 9-node pinned element and its p0', real(abs(d9%pinned_element - pin) &
         + merge(abs(d9%pid(1, 1)), 0_ik, pin == 1), dp), 0.0_dp, nfail)
    call check_report(label//': 9-node velocity fixed exactly on F', real(count( &
         dirichlet_nodes(m, q9) .neqv. all(d9%id(1:2, :) == 0, dim=1)), dp), 0.0_dp, nfail)
    call check_report(label//': 9-node numbers 1..neq each once', real(numbering_defects(d9), dp), &
         0.0_dp, nfail)
  end subroutine check_deck

  !> Nodes on the boundary edges (every node of an edge) of VELOCITY and NOSLIP parts.
  function dirichlet_nodes(m, q) result(on)
    type(model), intent(in)     :: m  !< the model
    type(quad_mesh), intent(in) :: q  !< the mesh
    logical :: on(q%nnode)
    integer :: e, bc
    on = .false.
    do e = 1, q%nedge
       bc = m%parts(q%edge_marker(e))%bc
       if (bc == bc_velocity .or. bc == bc_noslip) on(q%edge(:, e)) = .true.
    end do
  end function dirichlet_nodes

  !> Equation numbers 1..neq not used exactly once by d%id and d%pid, plus numbers out of range.
  integer function numbering_defects(d) result(ndef)
    type(dof_map), intent(in) :: d  !< a 9-node numbering
    integer(ik) :: all_numbers(size(d%id) + size(d%pid))
    integer :: uses(d%neq)
    integer :: i
    all_numbers(1:size(d%id)) = reshape(d%id, [size(d%id)])
    all_numbers(size(d%id) + 1:) = reshape(d%pid, [size(d%pid)])
    ndef = count(all_numbers < 0 .or. all_numbers > d%neq)
    uses = 0
    do i = 1, size(all_numbers)
       if (all_numbers(i) >= 1 .and. all_numbers(i) <= d%neq) uses(all_numbers(i)) = uses(all_numbers(i)) + 1
    end do
    ndef = ndef + count(uses /= 1)
  end function numbering_defects
end program test_fluid_dofs_q2p1
