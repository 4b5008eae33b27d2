!> Purpose: how the command line asks a run to proceed (progress lines, restart from the last
!> checkpoint, a limited number of steps for an external step loop).
module run_control
  implicit none
  private

  !> Options of one run, from the command line.
  type, public :: run_options
     logical :: quiet = .false.      !< no progress lines on stderr
     logical :: restart = .false.    !< continue from DIR/checkpoint.bin
     integer :: max_steps = 0        !< stop (with a checkpoint) after this many steps; 0 = all
  end type run_options
end module run_control
