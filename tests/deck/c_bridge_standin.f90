!> Purpose: stand-in for api_f95/solver/c_bridge.f90 (written by another engineer) so that the deck
!> tests link without the C solver layer: only pk_abort, which ends the process with a code.
module c_bridge
  use, intrinsic :: iso_c_binding, only: c_int
  implicit none
  private
  public :: pk_abort

  interface
     !> C library exit(3): flushes stdio and ends the process with `status`.
     subroutine c_exit(status) bind(C, name='exit')
       import :: c_int
       integer(c_int), value :: status  !< process exit code
     end subroutine c_exit
  end interface

contains

  !> End the program with exit code `code` (Fortran units are closed by the runtime's exit hook).
  subroutine pk_abort(code)
    integer, intent(in) :: code  !< process exit code (see error_handling: exit_*)
    call c_exit(int(code, c_int))
  end subroutine pk_abort
end module c_bridge
