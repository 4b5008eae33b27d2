!> Purpose: run the mesh tools (meshgen, tri2quad) as subprocesses and check their exit codes.
!> The tools are looked up next to the running pakfsi program (bin/), or on PATH.
module mesh_tools
  use error_handling, only: fatal_error, exit_bad_input, exit_internal
  use shell_commands, only: shell_quoted
  implicit none
  private
  public :: tool_path, try_tool, stop_on_tool_failure, tool_failure_text

  integer, parameter :: cmd_len = 4096

contains

  !> Full command name of tool `name`: $PAKFSI_BIN/name, else <directory of this program>/name
  !> when that exists, else the bare name (found on PATH).
  function tool_path(name) result(path)
    character(len=*), intent(in) :: name  !< tool name, e.g. 'meshgen'
    character(len=:), allocatable :: path
    character(len=cmd_len) :: self
    integer :: slash, status
    logical :: found
    call get_environment_variable('PAKFSI_BIN', self, status=status)
    if (status == 0 .and. len_trim(self) > 0) then
       inquire (file=trim(self)//'/'//name, exist=found)
       if (found) then
          path = trim(self)//'/'//name
          return
       end if
    end if
    call get_command_argument(0, self)
    slash = index(self, '/', back=.true.)
    path = name
    if (slash > 0) then
       inquire (file=self(1:slash)//name, exist=found)
       if (found) path = self(1:slash)//name
    end if
  end function tool_path

  !> Stop after a failed try_tool: exit code 2 of a tool (bad input, e.g. an impossible
  !> geometry) becomes pakfsi's exit 2, anything else exit 1. The message line starts
  !> "*ERROR in run_tool:", the name under which tool failures are reported, and ends with the
  !> log's last error line.
  subroutine stop_on_tool_failure(why, estat, log)
    character(len=*), intent(in) :: why    !< try_tool's reason
    integer, intent(in)          :: estat  !< try_tool's exit code (-1: not started)
    character(len=*), intent(in) :: log    !< the tool's log file
    if (estat < 0) call fatal_error('run_tool', trim(why), exit_internal)
    call fatal_error('run_tool', tool_failure_text(why, log), &
         merge(exit_bad_input, exit_internal, estat == exit_bad_input))
  end subroutine stop_on_tool_failure

  !> A failed tool in one line: try_tool's reason and the log's last error line.
  function tool_failure_text(why, log) result(text)
    character(len=*), intent(in) :: why  !< try_tool's reason
    character(len=*), intent(in) :: log  !< the tool's log file
    character(len=:), allocatable :: text
    text = trim(why)//': '//last_error_line(log)
  end function tool_failure_text

  !> Run `tool args`, its output appended to `log`, and report instead of stopping: ok = .false.
  !> with the reason in why when it cannot be started (estat = -1) or exits non-zero (estat =
  !> its exit code).
  subroutine try_tool(tool, args, log, context, ok, why, estat)
    character(len=*), intent(in)  :: tool     !< tool name ('meshgen', 'tri2quad')
    character(len=*), intent(in)  :: args     !< its arguments, each quoted (shell_quoted)
    character(len=*), intent(in)  :: log      !< file that receives its stdout and stderr
    character(len=*), intent(in)  :: context  !< where in the run, for messages
    logical, intent(out)          :: ok       !< started and exited 0
    character(len=*), intent(out) :: why      !< reason when not
    integer, intent(out)          :: estat    !< exit code; -1 when it could not be started
    integer :: cstat
    character(len=256) :: cmsg
    cmsg = ' '
    estat = 0
    why = ' '
    call execute_command_line(shell_quoted(tool_path(tool))//' '//args//' >> '//shell_quoted(log)//' 2>&1', &
         exitstat=estat, cmdstat=cstat, cmdmsg=cmsg)
    if (cstat /= 0) then
       estat = -1
       why = trim(context)//': cannot run '//tool//': '//trim(cmsg)
    else if (estat /= 0) then
       write (why, '(a,i0,a)') trim(context)//': '//tool//' failed (exit ', estat, '), see '//log
    end if
    ok = cstat == 0 .and. estat == 0
  end subroutine try_tool

  !> The last line of `log` that starts with "*ERROR" (or its last line), for messages.
  function last_error_line(log) result(line)
    character(len=*), intent(in) :: log  !< the tool's log file
    character(len=:), allocatable :: line
    character(len=1024) :: buf, last, lasterr
    integer :: u, ios
    last = ' '
    lasterr = ' '
    open (newunit=u, file=log, status='old', action='read', iostat=ios)
    if (ios /= 0) then
       line = '(no log)'
       return
    end if
    do
       read (u, '(a)', iostat=ios) buf
       if (ios /= 0) exit
       last = buf
       if (index(buf, '*ERROR') == 1) lasterr = buf
    end do
    close (u)
    if (len_trim(lasterr) > 0) then
       line = trim(lasterr)
    else
       line = trim(last)
    end if
  end function last_error_line
end module mesh_tools
