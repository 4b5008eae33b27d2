!> Purpose: stream a nested JSON object (DIR/summary.json) with correct commas and indentation.
!> Reals are written with 17 significant digits, non-finite reals as null (and counted, so the
!> caller can fail the run); keys and strings are escaped. The document is written to
!> <path>.tmp and renamed to <path> by json_close, so a killed run never leaves half a file.
!> Deterministic: the module writes only what the caller adds (no dates, hosts or paths).
!> Errors are returned as stat (0 ok, json_bad_input, json_io_error) plus a message.
!>
!> Usage:
!>   type(json_doc) :: doc
!>   call json_open(doc, trim(dir)//'/summary.json', stat, msg)
!>   call json_add(doc, 'drag', 5.57_dp, stat, msg)          ! generic: real, integer, logical,
!>   call json_begin_object(doc, 'timing', stat, msg)        ! string, real(:) array
!>   call json_add(doc, 'solve_s', t_solve, stat, msg)
!>   call json_end_object(doc, stat, msg)
!>   call json_close(doc, stat, msg)
!>   if (json_nonfinite_count(doc) > 0) ...                 ! a null was written
module json_writer
  use pakfsi_kinds, only: dp
  use output_status, only: set_error, int_text
  use, intrinsic :: ieee_arithmetic, only: ieee_is_finite, ieee_is_nan
  implicit none
  private
  public :: json_doc, json_open, json_close, json_begin_object, json_end_object
  public :: json_add, json_add_real, json_add_integer, json_add_logical, json_add_string
  public :: json_add_real_array, json_nonfinite_count
  public :: json_max_depth, json_bad_input, json_io_error

  integer, parameter :: json_max_depth = 32   !< deepest nesting of objects allowed
  integer, parameter :: json_bad_input = 2    !< stat: misuse (bad nesting, document not open)
  integer, parameter :: json_io_error  = 1    !< stat: file could not be written or renamed
  integer, parameter :: indent_width   = 2    !< spaces per nesting level
  integer, parameter :: real_width     = 25   !< field width of ES25.16E3 (17 significant digits)
  character(len=*), parameter :: real_format = '(ES25.16E3)'
  character(len=*), parameter :: tmp_suffix = '.tmp'
  integer, parameter :: first_control_char = 0   !< JSON must escape code points 0..31
  integer, parameter :: last_control_char  = 31

  !> One JSON document being written: file, nesting state and the count of non-finite reals.
  type :: json_doc
    private
    integer :: unit = -1                         !< Fortran unit of <path>.tmp (-1: closed)
    integer :: depth = 0                         !< current nesting level (1 = top object)
    logical :: is_open = .false.                 !< json_open succeeded and json_close not yet
    logical :: empty(json_max_depth) = .true.    !< no member written yet at this level
    integer :: n_nonfinite = 0                   !< reals written as null
    character(len=:), allocatable :: path        !< final file name
  end type json_doc

  !> Add one member "key": value; value is real(dp), integer, logical, character or real(dp)(:).
  interface json_add
    module procedure json_add_real, json_add_integer, json_add_logical, json_add_string, &
                     json_add_real_array
  end interface json_add

contains

  !> Create <path>.tmp and open the top-level object.
  subroutine json_open(doc, path, stat, msg)
    type(json_doc), intent(inout)   :: doc   !< document; must not be open
    character(len=*), intent(in)    :: path  !< final file name, e.g. DIR/summary.json
    integer, intent(out)            :: stat  !< 0 ok, json_bad_input, json_io_error
    character(len=*), intent(inout) :: msg   !< error message when stat /= 0
    integer :: ios
    if (doc%is_open) then
      call set_error(stat, msg, json_bad_input, 'json_open: document already open ('//doc%path//')')
      return
    end if
    open (newunit=doc%unit, file=path//tmp_suffix, status='replace', action='write', &
          form='formatted', iostat=ios)
    if (ios /= 0) then
      call set_error(stat, msg, json_io_error, 'json_open: cannot create '//path//tmp_suffix)
      doc%unit = -1
      return
    end if
    doc%path = path
    doc%is_open = .true.
    doc%n_nonfinite = 0
    doc%depth = 1
    doc%empty = .true.
    write (doc%unit, '(a)', advance='no', iostat=ios) '{'
    call check_io(ios, 'json_open', doc, stat, msg)
  end subroutine json_open

  !> Close the top-level object, close the file and rename <path>.tmp to <path>.
  subroutine json_close(doc, stat, msg)
    type(json_doc), intent(inout)   :: doc   !< open document, every nested object closed
    integer, intent(out)            :: stat  !< 0 ok, json_bad_input, json_io_error
    character(len=*), intent(inout) :: msg   !< error message when stat /= 0
    integer :: ios
    if (.not. check_open(doc, 'json_close', stat, msg)) return
    if (doc%depth /= 1) then
      call set_error(stat, msg, json_bad_input, 'json_close: '//int_text(doc%depth - 1)// &
                     ' nested object(s) still open in '//doc%path)
      return
    end if
    call write_closing_brace(doc, stat, msg)
    if (stat /= 0) return
    write (doc%unit, '(a)', iostat=ios) ''
    close (doc%unit, iostat=ios)
    doc%unit = -1
    doc%is_open = .false.
    doc%depth = 0
    if (ios /= 0) then
      call set_error(stat, msg, json_io_error, 'json_close: cannot close '//doc%path//tmp_suffix)
      return
    end if
    call rename(doc%path//tmp_suffix, doc%path, ios)
    if (ios /= 0) call set_error(stat, msg, json_io_error, 'json_close: cannot rename '// &
                                 doc%path//tmp_suffix//' to '//doc%path)
  end subroutine json_close

  !> Number of non-finite reals (NaN, +-Inf) written as null so far.
  integer function json_nonfinite_count(doc)
    type(json_doc), intent(in) :: doc   !< document (open or closed)
    json_nonfinite_count = doc%n_nonfinite
  end function json_nonfinite_count

  !> Open a nested object "key": { ... } (closed by json_end_object).
  subroutine json_begin_object(doc, key, stat, msg)
    type(json_doc), intent(inout)   :: doc   !< open document
    character(len=*), intent(in)    :: key   !< member name (escaped on output)
    integer, intent(out)            :: stat  !< 0 ok, json_bad_input, json_io_error
    character(len=*), intent(inout) :: msg   !< error message when stat /= 0
    integer :: ios
    if (.not. check_open(doc, 'json_begin_object', stat, msg)) return
    if (doc%depth >= json_max_depth) then
      call set_error(stat, msg, json_bad_input, 'json_begin_object: nesting deeper than '// &
                     int_text(json_max_depth)//' at key "'//key//'"')
      return
    end if
    call write_key(doc, key, stat, msg)
    if (stat /= 0) return
    write (doc%unit, '(a)', advance='no', iostat=ios) '{'
    doc%depth = doc%depth + 1
    doc%empty(doc%depth) = .true.
    call check_io(ios, 'json_begin_object', doc, stat, msg)
  end subroutine json_begin_object

  !> Close the innermost nested object.
  subroutine json_end_object(doc, stat, msg)
    type(json_doc), intent(inout)   :: doc   !< open document with a nested object open
    integer, intent(out)            :: stat  !< 0 ok, json_bad_input, json_io_error
    character(len=*), intent(inout) :: msg   !< error message when stat /= 0
    if (.not. check_open(doc, 'json_end_object', stat, msg)) return
    if (doc%depth <= 1) then
      call set_error(stat, msg, json_bad_input, 'json_end_object: no nested object open in '// &
                     doc%path)
      return
    end if
    call write_closing_brace(doc, stat, msg)
  end subroutine json_end_object

  !> Add "key": real (17 significant digits; null if not finite, counted).
  subroutine json_add_real(doc, key, value, stat, msg)
    type(json_doc), intent(inout)   :: doc    !< open document
    character(len=*), intent(in)    :: key    !< member name
    real(dp), intent(in)            :: value  !< value, in the unit the key names
    integer, intent(out)            :: stat   !< 0 ok, json_bad_input, json_io_error
    character(len=*), intent(inout) :: msg    !< error message when stat /= 0
    integer :: ios
    call write_key(doc, key, stat, msg)
    if (stat /= 0) return
    write (doc%unit, '(a)', advance='no', iostat=ios) real_text(doc, value)
    call check_io(ios, 'json_add_real', doc, stat, msg)
  end subroutine json_add_real

  !> Add "key": integer.
  subroutine json_add_integer(doc, key, value, stat, msg)
    type(json_doc), intent(inout)   :: doc    !< open document
    character(len=*), intent(in)    :: key    !< member name
    integer, intent(in)             :: value  !< value (count, step number, ...)
    integer, intent(out)            :: stat   !< 0 ok, json_bad_input, json_io_error
    character(len=*), intent(inout) :: msg    !< error message when stat /= 0
    integer :: ios
    call write_key(doc, key, stat, msg)
    if (stat /= 0) return
    write (doc%unit, '(a)', advance='no', iostat=ios) int_text(value)
    call check_io(ios, 'json_add_integer', doc, stat, msg)
  end subroutine json_add_integer

  !> Add "key": true / false.
  subroutine json_add_logical(doc, key, value, stat, msg)
    type(json_doc), intent(inout)   :: doc    !< open document
    character(len=*), intent(in)    :: key    !< member name
    logical, intent(in)             :: value  !< value
    integer, intent(out)            :: stat   !< 0 ok, json_bad_input, json_io_error
    character(len=*), intent(inout) :: msg    !< error message when stat /= 0
    integer :: ios
    call write_key(doc, key, stat, msg)
    if (stat /= 0) return
    if (value) then
      write (doc%unit, '(a)', advance='no', iostat=ios) 'true'
    else
      write (doc%unit, '(a)', advance='no', iostat=ios) 'false'
    end if
    call check_io(ios, 'json_add_logical', doc, stat, msg)
  end subroutine json_add_logical

  !> Add "key": "string" (escaped; trailing blanks of value are kept: pass trim(s) to drop them).
  subroutine json_add_string(doc, key, value, stat, msg)
    type(json_doc), intent(inout)   :: doc    !< open document
    character(len=*), intent(in)    :: key    !< member name
    character(len=*), intent(in)    :: value  !< text
    integer, intent(out)            :: stat   !< 0 ok, json_bad_input, json_io_error
    character(len=*), intent(inout) :: msg    !< error message when stat /= 0
    integer :: ios
    call write_key(doc, key, stat, msg)
    if (stat /= 0) return
    write (doc%unit, '(a)', advance='no', iostat=ios) quoted(value)
    call check_io(ios, 'json_add_string', doc, stat, msg)
  end subroutine json_add_string

  !> Add "key": [v1, v2, ...] (each as json_add_real; an empty array gives []).
  subroutine json_add_real_array(doc, key, values, stat, msg)
    type(json_doc), intent(inout)   :: doc        !< open document
    character(len=*), intent(in)    :: key        !< member name
    real(dp), intent(in)            :: values(:)  !< values, in the unit the key names
    integer, intent(out)            :: stat       !< 0 ok, json_bad_input, json_io_error
    character(len=*), intent(inout) :: msg        !< error message when stat /= 0
    integer :: ios, i
    call write_key(doc, key, stat, msg)
    if (stat /= 0) return
    write (doc%unit, '(a)', advance='no', iostat=ios) '['
    do i = 1, size(values)
      if (ios /= 0) exit
      if (i > 1) write (doc%unit, '(a)', advance='no', iostat=ios) ', '
      write (doc%unit, '(a)', advance='no', iostat=ios) real_text(doc, values(i))
    end do
    if (ios == 0) write (doc%unit, '(a)', advance='no', iostat=ios) ']'
    call check_io(ios, 'json_add_real_array', doc, stat, msg)
  end subroutine json_add_real_array

  ! ---------------------------------------------------------------------------------------------

  !> Write the separator, newline, indentation and "key": of a new member at the current level.
  subroutine write_key(doc, key, stat, msg)
    type(json_doc), intent(inout)   :: doc   !< open document
    character(len=*), intent(in)    :: key   !< member name
    integer, intent(out)            :: stat  !< 0 ok, json_bad_input, json_io_error
    character(len=*), intent(inout) :: msg   !< error message when stat /= 0
    integer :: ios
    if (.not. check_open(doc, 'json_add ("'//key//'")', stat, msg)) return
    if (.not. doc%empty(doc%depth)) then
      write (doc%unit, '(a)', advance='no', iostat=ios) ','
      if (ios /= 0) then
        call check_io(ios, 'json_add', doc, stat, msg)
        return
      end if
    end if
    doc%empty(doc%depth) = .false.
    write (doc%unit, '(a)', iostat=ios) ''
    if (ios == 0) write (doc%unit, '(a)', advance='no', iostat=ios) &
      repeat(' ', indent_width * doc%depth)//quoted(key)//': '
    call check_io(ios, 'json_add', doc, stat, msg)
  end subroutine write_key

  !> Close the current level's brace (on its own line unless the object is empty).
  subroutine write_closing_brace(doc, stat, msg)
    type(json_doc), intent(inout)   :: doc   !< open document, depth >= 1
    integer, intent(out)            :: stat  !< 0 ok, json_io_error
    character(len=*), intent(inout) :: msg   !< error message when stat /= 0
    integer :: ios
    ios = 0
    if (.not. doc%empty(doc%depth)) then
      write (doc%unit, '(a)', iostat=ios) ''
      if (ios == 0) write (doc%unit, '(a)', advance='no', iostat=ios) &
        repeat(' ', indent_width * (doc%depth - 1))
    end if
    if (ios == 0) write (doc%unit, '(a)', advance='no', iostat=ios) '}'
    doc%depth = doc%depth - 1
    call check_io(ios, 'json_end_object', doc, stat, msg)
  end subroutine write_closing_brace

  !> JSON text of a real: 17 significant digits, or null (counted) when not finite.
  function real_text(doc, value) result(text)
    type(json_doc), intent(inout) :: doc    !< document (its non-finite count is updated)
    real(dp), intent(in)          :: value  !< value to print
    character(len=:), allocatable :: text   !< e.g. "1.0000000000000000E+000" or "null"
    character(len=real_width) :: buffer
    if (ieee_is_nan(value) .or. .not. ieee_is_finite(value)) then
      doc%n_nonfinite = doc%n_nonfinite + 1
      text = 'null'
      return
    end if
    write (buffer, real_format) value
    text = trim(adjustl(buffer))
  end function real_text

  !> The text in double quotes with ", \ and control characters escaped (JSON rules).
  function quoted(raw) result(text)
    character(len=*), intent(in) :: raw   !< unescaped text
    character(len=:), allocatable :: text !< "escaped text"
    character(len=6) :: uescape
    integer :: i, code
    text = '"'
    do i = 1, len(raw)
      code = iachar(raw(i:i))
      select case (raw(i:i))
      case ('"')
        text = text//'\"'
      case ('\')
        text = text//'\\'
      case default
        if (code >= first_control_char .and. code <= last_control_char) then
          write (uescape, '(a,z4.4)') '\u', code
          text = text//uescape
        else
          text = text//raw(i:i)
        end if
      end select
    end do
    text = text//'"'
  end function quoted

  !> True when the document is open; otherwise set stat/msg and return false.
  logical function check_open(doc, where, stat, msg)
    type(json_doc), intent(in)      :: doc    !< document
    character(len=*), intent(in)    :: where  !< calling routine (for the message)
    integer, intent(out)            :: stat   !< 0 ok, json_bad_input
    character(len=*), intent(inout) :: msg    !< error message when stat /= 0
    check_open = doc%is_open
    stat = 0
    if (.not. check_open) call set_error(stat, msg, json_bad_input, where// &
                                         ': document is not open')
  end function check_open

  !> Turn an iostat into stat/msg (json_io_error naming the file when ios /= 0).
  subroutine check_io(ios, where, doc, stat, msg)
    integer, intent(in)             :: ios    !< iostat of the last write
    character(len=*), intent(in)    :: where  !< calling routine
    type(json_doc), intent(in)      :: doc    !< document (for the file name)
    integer, intent(out)            :: stat   !< 0 ok, json_io_error
    character(len=*), intent(inout) :: msg    !< error message when stat /= 0
    stat = 0
    if (ios /= 0) call set_error(stat, msg, json_io_error, where//': write failed on '// &
                                 doc%path//tmp_suffix//' (iostat '//int_text(ios)//')')
  end subroutine check_io
end module json_writer
