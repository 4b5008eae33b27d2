!> Purpose: read_quad_mesh on the two examples of docs/mesh_formats.md (the two-triangle unit
!> square through tri2quad: pakfsi-quadmesh 1, 11 nodes, and --nodes 9: pakfsi-quadmesh 2, 33
!> nodes). Reference: the example files' numbers, typed in below from that document; every check
!> is exact (tolerance 0) except the node coordinates, which must round-trip to 1e-15 m (the
!> writer's 17 digits make text -> double exact; the tolerance only absorbs the literals below).
program test_quad_mesh_read
  use pakfsi_kinds, only: dp
  use mesh_types, only: quad_mesh
  use mesh_io, only: read_quad_mesh
  use api_test_kit, only: check_report, finish_checks
  implicit none
  type(quad_mesh) :: q4, q9
  integer :: nfail
  nfail = 0
  call write_four_node_example('square4.quad')
  call write_nine_node_example('square9.quad')
  call read_quad_mesh('square4.quad', q4)
  call read_quad_mesh('square9.quad', q9)
  call check_report('4-node: nen 4, nen_edge 2           ', &
       real(abs(q4%nen - 4) + abs(q4%nen_edge - 2), dp), 0.0_dp, nfail)
  call check_report('4-node: 11 nodes, 6 quads, 8 edges   ', &
       real(abs(q4%nnode - 11) + abs(q4%nelem - 6) + abs(q4%nedge - 8), dp), 0.0_dp, nfail)
  call check_report('4-node: conn shape (4, 6), quad 2    ', real(count(shape(q4%conn) /= [4, 6]) &
       + count(q4%conn(:, 2) /= [2, 6, 10, 5]), dp), 0.0_dp, nfail)
  call check_report('9-node: nen 9, nen_edge 3           ', &
       real(abs(q9%nen - 9) + abs(q9%nen_edge - 3), dp), 0.0_dp, nfail)
  call check_report('9-node: 33 nodes, 6 quads, 8 edges   ', &
       real(abs(q9%nnode - 33) + abs(q9%nelem - 6) + abs(q9%nedge - 8), dp), 0.0_dp, nfail)
  call check_report('9-node: conn shape (9, 6), quad 2    ', real(count(shape(q9%conn) /= [9, 6]) &
       + count(q9%conn(:, 2) /= [2, 6, 10, 5, 16, 17, 13, 18, 29]), dp), 0.0_dp, nfail)
  call check_report('9-node: edge shape (3, 8), edge 2    ', real(count(shape(q9%edge) /= [3, 8]) &
       + count(q9%edge(:, 2) /= [5, 2, 18]) + abs(q9%edge_marker(2) - 1), dp), 0.0_dp, nfail)
  call check_report('9-node: corners as in the 4-node file', &
       real(count(q9%conn(1:4, :) /= q4%conn), dp), 0.0_dp, nfail)
  call check_report('9-node: midside 5 of quad 1 at (0.25,0) [m]', &
       maxval(abs(q9%x(:, q9%conn(5, 1)) - [0.25_dp, 0.0_dp])), 1.0e-15_dp, nfail)
  call check_report('9-node: centre of quad 1 = mean of corners [m]', maxval(abs(q9%x(:, q9%conn(9, 1)) &
       - 0.25_dp * sum(q9%x(:, q9%conn(1:4, 1)), dim=2))), 1.0e-15_dp, nfail)
  call finish_checks('test_quad_mesh_read', nfail)

contains

  !> Write the pakfsi-quadmesh 1 example of docs/mesh_formats.md to `path`.
  subroutine write_four_node_example(path)
    character(len=*), intent(in) :: path  !< file to (over)write
    call write_example(path, 'pakfsi-quadmesh 1', 11, [character(len=40) :: 'quads 6', &
         '1 1 5 10 7', '2 2 6 10 5', '3 3 7 10 6', '4 1 7 11 9', '5 3 8 11 7', '6 4 9 11 8', &
         'edges 8', '1 1 5 1', '2 5 2 1', '3 2 6 1', '4 6 3 1', '5 3 8 1', '6 8 4 1', '7 4 9 1', '8 9 1 1'])
  end subroutine write_four_node_example

  !> Write the pakfsi-quadmesh 2 example of docs/mesh_formats.md (all 33 nodes) to `path`.
  subroutine write_nine_node_example(path)
    character(len=*), intent(in) :: path  !< file to (over)write
    call write_example(path, 'pakfsi-quadmesh 2', 33, [character(len=40) :: 'quads 6', &
         '1 1 5 10 7 12 13 14 15 28', '2 2 6 10 5 16 17 13 18 29', '3 3 7 10 6 19 14 17 20 30', &
         '4 1 7 11 9 15 21 22 23 31', '5 3 8 11 7 24 25 21 19 32', '6 4 9 11 8 26 22 25 27 33', &
         'edges 8', '1 1 5 12 1', '2 5 2 18 1', '3 2 6 16 1', '4 6 3 20 1', '5 3 8 24 1', &
         '6 8 4 27 1', '7 4 9 26 1', '8 9 1 23 1'])
  end subroutine write_nine_node_example

  !> Write a header line, the first n nodes of the examples and the given quads/edges lines.
  subroutine write_example(path, header, n, tail)
    character(len=*), intent(in) :: path     !< file to (over)write
    character(len=*), intent(in) :: header   !< format line
    integer, intent(in)          :: n        !< nodes to write (11 or 33)
    character(len=*), intent(in) :: tail(:)  !< the quads and edges sections, line by line
    integer :: u, i
    open (newunit=u, file=path, status='replace', action='write')
    write (u, '(a)') header
    call write_square_nodes(u, n)
    do i = 1, size(tail)
       write (u, '(a)') trim(tail(i))
    end do
    close (u)
  end subroutine write_example

  !> Write the "nodes" section of the examples: their first n nodes (n = 11 or 33).
  subroutine write_square_nodes(u, n)
    integer, intent(in) :: u  !< open unit
    integer, intent(in) :: n  !< how many nodes
    character(len=48), parameter :: rows(33) = [character(len=48) :: &
         '1 0 0 1', '2 1 0 1', '3 1 1 1', '4 0 1 1', '5 0.5 0 1', '6 1 0.5 1', '7 0.5 0.5 0', &
         '8 0.5 1 1', '9 0 0.5 1', '10 0.66666666666666663 0.33333333333333331 0', &
         '11 0.33333333333333331 0.66666666666666663 0', '12 0.25 0 1', &
         '13 0.58333333333333326 0.16666666666666666 0', '14 0.58333333333333326 0.41666666666666663 0', &
         '15 0.25 0.25 0', '16 1 0.25 1', '17 0.83333333333333326 0.41666666666666663 0', &
         '18 0.75 0 1', '19 0.75 0.75 0', '20 1 0.75 1', '21 0.41666666666666663 0.58333333333333326 0', &
         '22 0.16666666666666666 0.58333333333333326 0', '23 0 0.25 1', '24 0.75 1 1', &
         '25 0.41666666666666663 0.83333333333333326 0', '26 0 0.75 1', '27 0.25 1 1', &
         '28 0.41666666666666663 0.20833333333333331 0', '29 0.79166666666666663 0.20833333333333331 0', &
         '30 0.79166666666666663 0.58333333333333326 0', '31 0.20833333333333331 0.41666666666666663 0', &
         '32 0.58333333333333326 0.79166666666666663 0', '33 0.20833333333333331 0.79166666666666663 0']
    integer :: i
    write (u, '(a,i0)') 'nodes ', n
    do i = 1, n
       write (u, '(a)') trim(rows(i))
    end do
  end subroutine write_square_nodes
end program test_quad_mesh_read
