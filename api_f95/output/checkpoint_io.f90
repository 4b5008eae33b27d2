!> Purpose: checkpoints of a transient run: named real and integer 2-D arrays written to one
!> binary file (stream access, first record "pakfsi-checkpoint 1") through <file>.tmp and a
!> rename, so a run killed at any moment leaves the previous checkpoint whole. Generic: the
!> drivers decide what they store (meshes, states, step and time).
module checkpoint_io
  use pakfsi_kinds, only: dp
  use error_handling, only: fatal_error, exit_internal, exit_bad_input
  implicit none
  private
  public :: checkpoint, ckpt_put_real, ckpt_put_int, ckpt_write, ckpt_read, ckpt_get_real, &
       ckpt_get_int, ckpt_has

  character(len=*), parameter :: magic = 'pakfsi-checkpoint 1     '
  integer, parameter :: key_len = 48

  !> One named array (real or integer, stored 2-D).
  type :: ckpt_entry
     character(len=key_len) :: name = ' '
     logical :: is_real = .true.
     real(dp), allocatable :: r(:,:)
     integer, allocatable :: i(:,:)
  end type ckpt_entry

  !> A checkpoint being built or read.
  type, public :: checkpoint
     type(ckpt_entry), allocatable :: entries(:)
  end type checkpoint

contains

  !> Add (or replace) real array `name`.
  subroutine ckpt_put_real(ck, name, a)
    type(checkpoint), intent(inout) :: ck      !< the checkpoint
    character(len=*), intent(in)    :: name    !< key
    real(dp), intent(in)            :: a(:,:)  !< data
    type(ckpt_entry) :: e
    e%name = name
    e%is_real = .true.
    e%r = a
    call add_entry(ck, e)
  end subroutine ckpt_put_real

  !> Add (or replace) integer array `name`.
  subroutine ckpt_put_int(ck, name, a)
    type(checkpoint), intent(inout) :: ck      !< the checkpoint
    character(len=*), intent(in)    :: name    !< key
    integer, intent(in)             :: a(:,:)  !< data
    type(ckpt_entry) :: e
    e%name = name
    e%is_real = .false.
    e%i = a
    call add_entry(ck, e)
  end subroutine ckpt_put_int

  !> Append or replace an entry.
  subroutine add_entry(ck, e)
    type(checkpoint), intent(inout) :: ck  !< the checkpoint
    type(ckpt_entry), intent(in)    :: e   !< the entry
    integer :: k
    if (.not. allocated(ck%entries)) allocate (ck%entries(0))
    k = find(ck, e%name)
    if (k > 0) then
       ck%entries(k) = e
    else
       ck%entries = [ck%entries, e]
    end if
  end subroutine add_entry

  !> Index of entry `name` (0 if absent).
  integer function find(ck, name)
    type(checkpoint), intent(in) :: ck    !< the checkpoint
    character(len=*), intent(in) :: name  !< key
    integer :: k
    find = 0
    if (.not. allocated(ck%entries)) return
    do k = 1, size(ck%entries)
       if (ck%entries(k)%name == name) then
          find = k
          return
       end if
    end do
  end function find

  !> True when the checkpoint holds `name`.
  logical function ckpt_has(ck, name)
    type(checkpoint), intent(in) :: ck    !< the checkpoint
    character(len=*), intent(in) :: name  !< key
    ckpt_has = find(ck, name) > 0
  end function ckpt_has

  !> Write the checkpoint to path (atomically: path.tmp, then rename).
  subroutine ckpt_write(ck, path)
    type(checkpoint), intent(in) :: ck    !< the checkpoint
    character(len=*), intent(in) :: path  !< file
    integer :: u, ios, k
    open (newunit=u, file=path//'.tmp', access='stream', form='unformatted', status='replace', &
         action='write', iostat=ios)
    if (ios /= 0) call fatal_error('ckpt_write', 'cannot write '//path//'.tmp', exit_internal)
    write (u) magic, size(ck%entries)
    do k = 1, size(ck%entries)
       associate (e => ck%entries(k))
         if (e%is_real) then
            write (u) e%name, 1, shape(e%r)
            write (u) e%r
         else
            write (u) e%name, 0, shape(e%i)
            write (u) e%i
         end if
       end associate
    end do
    close (u)
    call rename(path//'.tmp', path, ios)
    if (ios /= 0) call fatal_error('ckpt_write', 'cannot rename '//path//'.tmp', exit_internal)
  end subroutine ckpt_write

  !> Read a checkpoint written by ckpt_write (a bad or missing file: exit 2 naming it).
  subroutine ckpt_read(ck, path)
    type(checkpoint), intent(out) :: ck    !< the checkpoint
    character(len=*), intent(in)  :: path  !< file
    character(len=len(magic)) :: head
    integer :: u, ios, n, k, kind, shp(2)
    open (newunit=u, file=path, access='stream', form='unformatted', status='old', &
         action='read', iostat=ios)
    if (ios /= 0) call fatal_error('ckpt_read', 'cannot open the checkpoint '//path// &
         ' (was the run started with checkpoints, i.e. *TRANSIENT?)', exit_bad_input)
    read (u, iostat=ios) head, n
    if (ios /= 0 .or. head /= magic) call fatal_error('ckpt_read', path// &
         ': not a pakfsi-checkpoint 1 file', exit_bad_input)
    allocate (ck%entries(n))
    do k = 1, n
       associate (e => ck%entries(k))
         read (u, iostat=ios) e%name, kind, shp
         if (ios /= 0) exit
         e%is_real = kind == 1
         if (e%is_real) then
            allocate (e%r(shp(1), shp(2)))
            read (u, iostat=ios) e%r
         else
            allocate (e%i(shp(1), shp(2)))
            read (u, iostat=ios) e%i
         end if
       end associate
       if (ios /= 0) exit
    end do
    close (u)
    if (ios /= 0) call fatal_error('ckpt_read', path//': truncated checkpoint', exit_bad_input)
  end subroutine ckpt_read

  !> Real array `name` (fatal if absent).
  subroutine ckpt_get_real(ck, name, a)
    type(checkpoint), intent(in)       :: ck      !< the checkpoint
    character(len=*), intent(in)       :: name    !< key
    real(dp), allocatable, intent(out) :: a(:,:)  !< data
    integer :: k
    k = find(ck, name)
    if (k == 0) call fatal_error('ckpt_get_real', 'the checkpoint has no '//name, exit_bad_input)
    a = ck%entries(k)%r
  end subroutine ckpt_get_real

  !> Integer array `name` (fatal if absent).
  subroutine ckpt_get_int(ck, name, a)
    type(checkpoint), intent(in)      :: ck      !< the checkpoint
    character(len=*), intent(in)      :: name    !< key
    integer, allocatable, intent(out) :: a(:,:)  !< data
    integer :: k
    k = find(ck, name)
    if (k == 0) call fatal_error('ckpt_get_int', 'the checkpoint has no '//name, exit_bad_input)
    a = ck%entries(k)%i
  end subroutine ckpt_get_int
end module checkpoint_io
