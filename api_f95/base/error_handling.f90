!> Purpose: the one error and warning routine of the Fortran side. Every message is one
!> grep-able line "*ERROR in <routine>: <message>" (or "*WARNING in ..."), on standard error.
!> Fatal errors flush open units and stop the whole program (all MPI ranks) with a documented
!> exit code (see exit_* below and docs/deck.md).
module error_handling
  use, intrinsic :: iso_fortran_env, only: error_unit
  use c_bridge, only: pk_abort
  implicit none
  private
  public :: fatal_error, warning_message, info_message
  public :: exit_ok, exit_internal, exit_bad_input, exit_numerical

  integer, parameter :: exit_ok        = 0  !< run finished
  integer, parameter :: exit_internal  = 1  !< internal or environment failure (a tool missing, I/O)
  integer, parameter :: exit_bad_input = 2  !< bad deck, bad command line, impossible geometry
  integer, parameter :: exit_numerical = 3  !< run failed numerically (Newton, inverted element)

contains

  !> Print "*ERROR in routine: message" and stop every rank with exit code `code`.
  subroutine fatal_error(routine, message, code)
    character(len=*), intent(in) :: routine  !< name of the reporting routine
    character(len=*), intent(in) :: message  !< what went wrong, and where (file, line, step)
    integer, intent(in)          :: code     !< exit code: exit_bad_input, exit_numerical, ...
    write (error_unit, '(4a)') '*ERROR in ', trim(routine), ': ', trim(message)
    flush (error_unit)
    flush (6)
    call pk_abort(int(code, kind=kind(code)))
  end subroutine fatal_error

  !> Print "*WARNING in routine: message" and go on.
  subroutine warning_message(routine, message)
    character(len=*), intent(in) :: routine  !< name of the reporting routine
    character(len=*), intent(in) :: message  !< what is suspicious
    write (error_unit, '(4a)') '*WARNING in ', trim(routine), ': ', trim(message)
    flush (error_unit)
  end subroutine warning_message

  !> Print an informational line on standard error (the run log).
  subroutine info_message(message)
    character(len=*), intent(in) :: message  !< text of the line
    write (error_unit, '(a)') trim(message)
    flush (error_unit)
  end subroutine info_message
end module error_handling
