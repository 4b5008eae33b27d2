!> Purpose: write the PSLG file meshgen reads and read the quad mesh tri2quad writes
!> (formats pakfsi-pslg 1, pakfsi-quadmesh 1 with 4-node and 2 with 9-node quads,
!> docs/mesh_formats.md).
module mesh_io
  use pakfsi_kinds, only: dp
  use mesh_types, only: pslg, quad_mesh
  use error_handling, only: fatal_error, exit_internal
  implicit none
  private
  public :: write_pslg, read_quad_mesh

  integer, parameter :: line_len = 512

contains

  !> Write `g` to `path` in the pakfsi-pslg 1 format (17 significant digits).
  subroutine write_pslg(path, g)
    character(len=*), intent(in) :: path   !< file to (over)write
    type(pslg), intent(in)       :: g      !< the graph
    integer :: u, i, ios
    open (newunit=u, file=path, status='replace', action='write', iostat=ios)
    if (ios /= 0) call fatal_error('write_pslg', 'cannot write '//trim(path), exit_internal)
    write (u, '(a)') 'pakfsi-pslg 1'
    write (u, '(a,i0)') 'nodes ', g%nnode
    do i = 1, g%nnode
       write (u, '(i0,2(1x,es24.16e3))') i, g%x(:, i)
    end do
    write (u, '(a,i0)') 'segments ', g%nseg
    do i = 1, g%nseg
       write (u, '(i0,3(1x,i0))') i, g%seg(:, i), g%seg_marker(i)
    end do
    write (u, '(a,i0)') 'holes ', g%nhole
    do i = 1, g%nhole
       write (u, '(i0,2(1x,es24.16e3))') i, g%hole(:, i)
    end do
    write (u, '(a,es24.16e3)') 'size ', g%size
    write (u, '(a,es24.16e3)') 'min_angle ', g%min_angle
    write (u, '(a,i0)') 'refine ', g%nrefine
    do i = 1, g%nrefine
       write (u, '(i0,3(1x,es24.16e3))') g%refine_marker(i), g%refine(:, i)
    end do
    close (u)
  end subroutine write_pslg

  !> Read a pakfsi-quadmesh 1 (4-node) or 2 (9-node) file into `q`; a malformed file is a fatal
  !> error naming the line.
  subroutine read_quad_mesh(path, q)
    character(len=*), intent(in)  :: path  !< file written by tri2quad
    type(quad_mesh), intent(out)  :: q     !< the mesh (q%nen, q%nen_edge from the version)
    integer :: u, ios, i, id, lineno
    character(len=line_len) :: line
    open (newunit=u, file=path, status='old', action='read', iostat=ios)
    if (ios /= 0) call fatal_error('read_quad_mesh', 'cannot open '//trim(path), exit_internal)
    lineno = 0
    call next_line(u, path, lineno, line)
    call read_quad_header(path, lineno, line, q%nen, q%nen_edge)
    q%nnode = read_count(u, path, lineno, 'nodes')
    allocate (q%x(2, q%nnode), q%node_marker(q%nnode))
    do i = 1, q%nnode
       call next_line(u, path, lineno, line)
       read (line, *, iostat=ios) id, q%x(:, i), q%node_marker(i)
       if (ios /= 0 .or. id /= i) call bad_line(path, lineno, 'expected "id x y marker"')
    end do
    q%nelem = read_count(u, path, lineno, 'quads')
    allocate (q%conn(q%nen, q%nelem))
    do i = 1, q%nelem
       call next_line(u, path, lineno, line)
       read (line, *, iostat=ios) id, q%conn(:, i)
       if (ios /= 0 .or. id /= i) call bad_line(path, lineno, 'expected "id" and '//count_text(q%nen)//' node ids')
       call check_node_ids(path, lineno, q%conn(:, i), q%nnode)
    end do
    q%nedge = read_count(u, path, lineno, 'edges')
    allocate (q%edge(q%nen_edge, q%nedge), q%edge_marker(q%nedge))
    do i = 1, q%nedge
       call next_line(u, path, lineno, line)
       read (line, *, iostat=ios) id, q%edge(:, i), q%edge_marker(i)
       if (ios /= 0 .or. id /= i) &
            call bad_line(path, lineno, 'expected "id", '//count_text(q%nen_edge)//' node ids and "marker"')
       call check_node_ids(path, lineno, q%edge(:, i), q%nnode)
    end do
    close (u)
  end subroutine read_quad_mesh

  !> Nodes per element and per boundary edge from the header line of a quad-mesh file.
  subroutine read_quad_header(path, lineno, line, nen, nen_edge)
    character(len=*), intent(in) :: path      !< file name, for messages
    integer, intent(in)          :: lineno    !< line number of `line`
    character(len=*), intent(in) :: line      !< the header line
    integer, intent(out)         :: nen       !< nodes per element (4 or 9)
    integer, intent(out)         :: nen_edge  !< nodes per boundary edge (2 or 3)
    select case (trim(line))
    case ('pakfsi-quadmesh 1')
       nen = 4
       nen_edge = 2
    case ('pakfsi-quadmesh 2')
       nen = 9
       nen_edge = 3
    case default
       nen = 0
       nen_edge = 0
       call bad_line(path, lineno, 'expected "pakfsi-quadmesh 1" or "pakfsi-quadmesh 2"')
    end select
  end subroutine read_quad_header

  !> Stop (naming the line) unless every id in `ids` lies in 1..nnode.
  subroutine check_node_ids(path, lineno, ids, nnode)
    character(len=*), intent(in) :: path    !< file name, for messages
    integer, intent(in)          :: lineno  !< line number
    integer, intent(in)          :: ids(:)  !< node ids of one record
    integer, intent(in)          :: nnode   !< number of nodes
    if (any(ids < 1) .or. any(ids > nnode)) call bad_line(path, lineno, 'node index out of range')
  end subroutine check_node_ids

  !> The integer n as text (for messages).
  function count_text(n) result(text)
    integer, intent(in) :: n     !< the number
    character(len=:), allocatable :: text
    character(len=16) :: buf
    write (buf, '(i0)') n
    text = trim(buf)
  end function count_text

  !> Read the next line that is not blank and not a '#' comment.
  subroutine next_line(u, path, lineno, line)
    integer, intent(in)                :: u       !< open unit
    character(len=*), intent(in)       :: path    !< file name, for messages
    integer, intent(inout)             :: lineno  !< line counter
    character(len=line_len), intent(out) :: line  !< the line, left-adjusted
    integer :: ios
    do
       read (u, '(a)', iostat=ios) line
       if (ios /= 0) call bad_line(path, lineno, 'unexpected end of file')
       lineno = lineno + 1
       line = adjustl(line)
       if (len_trim(line) > 0 .and. line(1:1) /= '#') exit
    end do
  end subroutine next_line

  !> Read a section header "<keyword> <count>" and return the count.
  integer function read_count(u, path, lineno, keyword) result(n)
    integer, intent(in)          :: u        !< open unit
    character(len=*), intent(in) :: path     !< file name, for messages
    integer, intent(inout)       :: lineno   !< line counter
    character(len=*), intent(in) :: keyword  !< expected section keyword
    character(len=line_len) :: line
    character(len=32) :: word
    integer :: ios
    call next_line(u, path, lineno, line)
    read (line, *, iostat=ios) word, n
    if (ios /= 0 .or. trim(word) /= keyword .or. n < 0) &
         call bad_line(path, lineno, 'expected "'//keyword//' <count>"')
  end function read_count

  !> Stop with a message naming the file and line.
  subroutine bad_line(path, lineno, what)
    character(len=*), intent(in) :: path    !< file name
    integer, intent(in)          :: lineno  !< line number
    character(len=*), intent(in) :: what    !< what was expected
    character(len=16) :: num
    write (num, '(i0)') lineno
    call fatal_error('read_quad_mesh', trim(path)//':'//trim(num)//': '//what, exit_internal)
  end subroutine bad_line
end module mesh_io
