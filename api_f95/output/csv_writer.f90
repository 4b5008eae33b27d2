!> Purpose: write a table of reals as CSV (DIR/history.csv): one header line of column names,
!> then one row per call, 17 significant digits, comma separated, no padding, flushed after every
!> row so that a killed run keeps every finished row. Non-finite values are written as nan, inf
!> or -inf and counted (csv_nonfinite_count). csv_reopen continues a file after a restart, after
!> checking that its header matches, optionally dropping rows written after the checkpoint.
!> Column names must be non-empty and hold no comma, quote, blank or control character.
!> Errors are returned as stat (0 ok, csv_bad_input, csv_io_error) plus a message.
!>
!> Usage:
!>   type(csv_file) :: hist
!>   call csv_open(hist, trim(dir)//'/history.csv', [character(len=16) :: 'time', 'dt'], stat, msg)
!>   call csv_append_row(hist, [t, dt], stat, msg)
!>   call csv_close(hist, stat, msg)
module csv_writer
  use pakfsi_kinds, only: dp
  use output_status, only: set_error, int_text
  use, intrinsic :: ieee_arithmetic, only: ieee_is_finite, ieee_is_nan
  implicit none
  private
  public :: csv_file, csv_open, csv_reopen, csv_append_row, csv_close
  public :: csv_row_count, csv_nonfinite_count, csv_bad_input, csv_io_error

  integer, parameter :: csv_bad_input = 2   !< stat: bad column names, row length, header mismatch
  integer, parameter :: csv_io_error  = 1   !< stat: file could not be read, written or renamed
  integer, parameter :: real_width    = 25  !< width of ES25.16E3 (17 significant digits)
  integer, parameter :: line_chunk    = 4096 !< characters read per non-advancing read
  integer, parameter :: last_control_char = 32  !< codes 0..32 (controls and blank) not allowed
  character(len=*), parameter :: real_format = '(ES25.16E3)'
  character(len=*), parameter :: separator = ','
  character(len=*), parameter :: tmp_suffix = '.tmp'

  !> One CSV file being written.
  type :: csv_file
    private
    integer :: unit = -1                     !< Fortran unit (-1: closed)
    integer :: n_columns = 0                 !< values per row
    integer :: n_rows = 0                    !< data rows in the file (excluding the header)
    integer :: n_nonfinite = 0               !< values written as nan/inf by this writer
    logical :: is_open = .false.             !< opened and not yet closed
    character(len=:), allocatable :: path    !< file name
  end type csv_file

contains

  !> Create (truncate) the file and write the header line.
  subroutine csv_open(cf, path, columns, stat, msg)
    type(csv_file), intent(inout)   :: cf          !< writer; must not be open
    character(len=*), intent(in)    :: path        !< file name, e.g. DIR/history.csv
    character(len=*), intent(in)    :: columns(:)  !< column names (trailing blanks ignored)
    integer, intent(out)            :: stat        !< 0 ok, csv_bad_input, csv_io_error
    character(len=*), intent(inout) :: msg         !< error message when stat /= 0
    character(len=:), allocatable :: header
    integer :: ios
    call build_header(columns, header, stat, msg)
    if (stat /= 0) return
    if (cf%is_open) then
      call set_error(stat, msg, csv_bad_input, 'csv_open: already open ('//cf%path//')')
      return
    end if
    open (newunit=cf%unit, file=path, status='replace', action='write', form='formatted', &
          iostat=ios)
    if (ios /= 0) then
      call set_error(stat, msg, csv_io_error, 'csv_open: cannot create '//path)
      cf%unit = -1
      return
    end if
    write (cf%unit, '(a)', iostat=ios) header
    if (ios == 0) flush (cf%unit, iostat=ios)
    call start_writer(cf, path, size(columns), 0)
    call check_io(ios, 'csv_open', path, stat, msg)
  end subroutine csv_open

  !> Open an existing file for appending after a restart; its header must equal the columns.
  !> With keep_rows, only the first keep_rows data rows are kept (rows written after the
  !> checkpoint are dropped; the file is rewritten through <path>.tmp and renamed).
  subroutine csv_reopen(cf, path, columns, stat, msg, keep_rows)
    type(csv_file), intent(inout)   :: cf          !< writer; must not be open
    character(len=*), intent(in)    :: path        !< existing file written by csv_open
    character(len=*), intent(in)    :: columns(:)  !< expected column names
    integer, intent(out)            :: stat        !< 0 ok, csv_bad_input, csv_io_error
    character(len=*), intent(inout) :: msg         !< error message when stat /= 0
    integer, intent(in), optional   :: keep_rows   !< data rows to keep (>= 0); default all
    character(len=:), allocatable :: header, line
    integer :: in_unit, ios, n_rows
    call build_header(columns, header, stat, msg)
    if (stat /= 0) return
    if (cf%is_open) then
      call set_error(stat, msg, csv_bad_input, 'csv_reopen: already open ('//cf%path//')')
      return
    end if
    open (newunit=in_unit, file=path, status='old', action='read', form='formatted', iostat=ios)
    if (ios /= 0) then
      call set_error(stat, msg, csv_io_error, 'csv_reopen: cannot open '//path)
      return
    end if
    call read_line(in_unit, line, ios)
    if (ios /= 0 .or. line /= header) then
      close (in_unit)
      call set_error(stat, msg, csv_bad_input, 'csv_reopen: header of '//path// &
                     ' does not match the columns (expected "'//header//'")')
      return
    end if
    if (present(keep_rows)) then
      call copy_first_rows(in_unit, path, header, keep_rows, n_rows, stat, msg)
      close (in_unit)
      if (stat /= 0) return
    else
      n_rows = count_remaining_lines(in_unit)
      close (in_unit)
    end if
    open (newunit=cf%unit, file=path, status='old', position='append', action='write', &
          form='formatted', iostat=ios)
    if (ios /= 0) then
      call set_error(stat, msg, csv_io_error, 'csv_reopen: cannot append to '//path)
      cf%unit = -1
      return
    end if
    call start_writer(cf, path, size(columns), n_rows)
  end subroutine csv_reopen

  !> Append one row (one value per column) and flush it to disk.
  subroutine csv_append_row(cf, values, stat, msg)
    type(csv_file), intent(inout)   :: cf         !< open writer
    real(dp), intent(in)            :: values(:)  !< row, size = number of columns
    integer, intent(out)            :: stat       !< 0 ok, csv_bad_input, csv_io_error
    character(len=*), intent(inout) :: msg        !< error message when stat /= 0
    character(len=:), allocatable :: row
    integer :: i, ios
    stat = 0
    if (.not. cf%is_open) then
      call set_error(stat, msg, csv_bad_input, 'csv_append_row: file is not open')
      return
    end if
    if (size(values) /= cf%n_columns) then
      call set_error(stat, msg, csv_bad_input, 'csv_append_row: '//int_text(size(values))// &
                     ' values for '//int_text(cf%n_columns)//' columns in '//cf%path)
      return
    end if
    row = ''
    do i = 1, size(values)
      if (i > 1) row = row//separator
      row = row//value_text(cf, values(i))
    end do
    write (cf%unit, '(a)', iostat=ios) row
    if (ios == 0) flush (cf%unit, iostat=ios)
    if (ios == 0) cf%n_rows = cf%n_rows + 1
    call check_io(ios, 'csv_append_row', cf%path, stat, msg)
  end subroutine csv_append_row

  !> Close the file.
  subroutine csv_close(cf, stat, msg)
    type(csv_file), intent(inout)   :: cf    !< open writer
    integer, intent(out)            :: stat  !< 0 ok, csv_bad_input, csv_io_error
    character(len=*), intent(inout) :: msg   !< error message when stat /= 0
    integer :: ios
    stat = 0
    if (.not. cf%is_open) then
      call set_error(stat, msg, csv_bad_input, 'csv_close: file is not open')
      return
    end if
    close (cf%unit, iostat=ios)
    cf%unit = -1
    cf%is_open = .false.
    call check_io(ios, 'csv_close', cf%path, stat, msg)
  end subroutine csv_close

  !> Number of data rows in the file (kept rows after csv_reopen plus rows appended since).
  integer function csv_row_count(cf)
    type(csv_file), intent(in) :: cf   !< writer
    csv_row_count = cf%n_rows
  end function csv_row_count

  !> Number of non-finite values (written as nan, inf, -inf) since the file was (re)opened.
  integer function csv_nonfinite_count(cf)
    type(csv_file), intent(in) :: cf   !< writer
    csv_nonfinite_count = cf%n_nonfinite
  end function csv_nonfinite_count

  ! ---------------------------------------------------------------------------------------------

  !> Record the state of a freshly opened writer.
  subroutine start_writer(cf, path, n_columns, n_rows)
    type(csv_file), intent(inout) :: cf         !< writer whose unit is open
    character(len=*), intent(in)  :: path       !< file name
    integer, intent(in)           :: n_columns  !< values per row
    integer, intent(in)           :: n_rows     !< data rows already in the file
    cf%path = path
    cf%n_columns = n_columns
    cf%n_rows = n_rows
    cf%n_nonfinite = 0
    cf%is_open = .true.
  end subroutine start_writer

  !> Join the trimmed column names with commas, checking each name.
  subroutine build_header(columns, header, stat, msg)
    character(len=*), intent(in)               :: columns(:)  !< column names
    character(len=:), allocatable, intent(out) :: header      !< "name1,name2,..."
    integer, intent(out)                       :: stat        !< 0 ok, csv_bad_input
    character(len=*), intent(inout)            :: msg         !< error message when stat /= 0
    integer :: i, j
    stat = 0
    header = ''
    if (size(columns) == 0) then
      call set_error(stat, msg, csv_bad_input, 'csv_open: no columns given')
      return
    end if
    do i = 1, size(columns)
      if (len_trim(columns(i)) == 0) then
        call set_error(stat, msg, csv_bad_input, 'csv_open: column '//int_text(i)//' has no name')
        return
      end if
      do j = 1, len_trim(columns(i))
        if (iachar(columns(i)(j:j)) <= last_control_char .or. columns(i)(j:j) == separator &
            .or. columns(i)(j:j) == '"') then
          call set_error(stat, msg, csv_bad_input, 'csv_open: column name "'// &
                         trim(columns(i))//'" holds a blank, comma, quote or control character')
          return
        end if
      end do
      if (i > 1) header = header//separator
      header = header//trim(columns(i))
    end do
  end subroutine build_header

  !> Copy the header and the first keep_rows data rows of an open file to <path>.tmp, rename it.
  subroutine copy_first_rows(in_unit, path, header, keep_rows, n_rows, stat, msg)
    integer, intent(in)             :: in_unit    !< unit positioned after the header line
    character(len=*), intent(in)    :: path       !< file name
    character(len=*), intent(in)    :: header     !< header line
    integer, intent(in)             :: keep_rows  !< data rows to keep
    integer, intent(out)            :: n_rows     !< data rows kept (fewer if the file is shorter)
    integer, intent(out)            :: stat       !< 0 ok, csv_bad_input, csv_io_error
    character(len=*), intent(inout) :: msg        !< error message when stat /= 0
    character(len=:), allocatable :: line
    integer :: out_unit, ios, ios_read
    n_rows = 0
    stat = 0
    if (keep_rows < 0) then
      call set_error(stat, msg, csv_bad_input, 'csv_reopen: keep_rows < 0')
      return
    end if
    open (newunit=out_unit, file=path//tmp_suffix, status='replace', action='write', &
          form='formatted', iostat=ios)
    if (ios /= 0) then
      call set_error(stat, msg, csv_io_error, 'csv_reopen: cannot create '//path//tmp_suffix)
      return
    end if
    write (out_unit, '(a)', iostat=ios) header
    do while (ios == 0 .and. n_rows < keep_rows)
      call read_line(in_unit, line, ios_read)
      if (ios_read /= 0) exit
      write (out_unit, '(a)', iostat=ios) line
      n_rows = n_rows + 1
    end do
    close (out_unit)
    if (ios /= 0) then
      call set_error(stat, msg, csv_io_error, 'csv_reopen: cannot write '//path//tmp_suffix)
      return
    end if
    call rename(path//tmp_suffix, path, ios)
    if (ios /= 0) call set_error(stat, msg, csv_io_error, 'csv_reopen: cannot rename '// &
                                 path//tmp_suffix//' to '//path)
  end subroutine copy_first_rows

  !> Number of lines left to read on an open unit.
  integer function count_remaining_lines(unit)
    integer, intent(in) :: unit   !< formatted sequential unit open for reading
    character(len=:), allocatable :: line
    integer :: ios
    count_remaining_lines = 0
    do
      call read_line(unit, line, ios)
      if (ios /= 0) exit
      count_remaining_lines = count_remaining_lines + 1
    end do
  end function count_remaining_lines

  !> Read one whole line of any length from a formatted unit.
  subroutine read_line(unit, line, ios)
    integer, intent(in)                        :: unit  !< unit open for reading
    character(len=:), allocatable, intent(out) :: line  !< the line, without its newline
    integer, intent(out)                       :: ios   !< 0 ok, /= 0 at end of file or error
    character(len=line_chunk) :: chunk
    integer :: n_read
    line = ''
    do
      read (unit, '(a)', advance='no', iostat=ios, size=n_read) chunk
      line = line//chunk(1:n_read)
      if (ios /= 0) exit
    end do
    if (is_iostat_eor(ios)) ios = 0
  end subroutine read_line

  !> CSV text of one value: 17 significant digits, or nan / inf / -inf (counted).
  function value_text(cf, value) result(text)
    type(csv_file), intent(inout) :: cf     !< writer (its non-finite count is updated)
    real(dp), intent(in)          :: value  !< value
    character(len=:), allocatable :: text   !< e.g. "1.5000000000000000E+000"
    character(len=real_width) :: buffer
    if (ieee_is_nan(value)) then
      text = 'nan'
    else if (.not. ieee_is_finite(value)) then
      if (value > 0.0_dp) then
        text = 'inf'
      else
        text = '-inf'
      end if
    else
      write (buffer, real_format) value
      text = trim(adjustl(buffer))
      return
    end if
    cf%n_nonfinite = cf%n_nonfinite + 1
  end function value_text

  !> Turn an iostat into stat/msg.
  subroutine check_io(ios, where, path, stat, msg)
    integer, intent(in)             :: ios    !< iostat of the last I/O statement
    character(len=*), intent(in)    :: where  !< calling routine
    character(len=*), intent(in)    :: path   !< file name
    integer, intent(out)            :: stat   !< 0 ok, csv_io_error
    character(len=*), intent(inout) :: msg    !< error message when stat /= 0
    stat = 0
    if (ios /= 0) call set_error(stat, msg, csv_io_error, where//': I/O error on '//path// &
                                 ' (iostat '//int_text(ios)//')')
  end subroutine check_io
end module csv_writer
