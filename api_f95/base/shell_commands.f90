!> Purpose: the few shell commands pakfsi runs (folders, subprocesses), with every path quoted
!> so that blanks or quotes in a name cannot break or change the command.
module shell_commands
  use error_handling, only: fatal_error, exit_internal
  implicit none
  private
  public :: shell_quoted, make_directory

contains

  !> The argument in single quotes for the shell, with each ' written as '\''.
  function shell_quoted(arg) result(q)
    character(len=*), intent(in) :: arg  !< one argument
    character(len=:), allocatable :: q
    integer :: k
    q = "'"
    do k = 1, len(arg)
       if (arg(k:k) == "'") then
          q = q//"'\''"
       else
          q = q//arg(k:k)
       end if
    end do
    q = q//"'"
  end function shell_quoted

  !> Create folder `path` and its parents (mkdir -p); failure is fatal (exit 1).
  subroutine make_directory(path)
    character(len=*), intent(in) :: path  !< the folder
    integer :: estat, cstat
    call execute_command_line('mkdir -p '//shell_quoted(path), exitstat=estat, cmdstat=cstat)
    if (cstat /= 0 .or. estat /= 0) call fatal_error('make_directory', &
         'cannot create the folder '//path, exit_internal)
  end subroutine make_directory
end module shell_commands
