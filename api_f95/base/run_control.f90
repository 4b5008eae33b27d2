!> Purpose: how the command line asks a run to proceed (progress lines, restart from the last
!> checkpoint, a limited number of steps for an external step loop, deck parameter overrides).
module run_control
  implicit none
  private

  integer, parameter, public :: setting_len = 320  !< longest --set NAME=VALUE text [characters]

  !> Options of one run, from the command line.
  type, public :: run_options
     logical :: quiet = .false.      !< no progress lines on stderr
     logical :: restart = .false.    !< continue from DIR/checkpoint.bin
     integer :: max_steps = 0        !< stop (with a checkpoint) after this many steps; 0 = all
     character(len=setting_len), allocatable :: settings(:)  !< --set NAME=VALUE texts, in
                                                             !< command-line order
  end type run_options
end module run_control
