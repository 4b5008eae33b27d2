!> Purpose: the error convention the output writers share (json_writer, csv_writer, results_hdf5):
!> a routine that can fail returns stat (0 ok, else the writer's own code for bad input or an I/O
!> failure) and a message, and never stops the program; the caller decides. Also the integer
!> text their messages and files use. No state.
module output_status
  implicit none
  private
  public :: set_error, int_text

contains

  !> Set stat to code and msg to text.
  subroutine set_error(stat, msg, code, text)
    integer, intent(inout)          :: stat  !< status returned to the caller
    character(len=*), intent(inout) :: msg   !< message returned to the caller (truncated to len)
    integer, intent(in)             :: code  !< the writer's bad-input or I/O-error code
    character(len=*), intent(in)    :: text  !< message
    stat = code
    msg = text
  end subroutine set_error

  !> Text of an integer without blanks.
  pure function int_text(value) result(text)
    integer, intent(in) :: value           !< value
    character(len=:), allocatable :: text  !< e.g. "12"
    character(len=24) :: buffer
    write (buffer, '(i0)') value
    text = trim(buffer)
  end function int_text
end module output_status
