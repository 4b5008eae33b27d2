!> Purpose: wall-clock timers of the phases of a run (seconds), kept in a value the caller owns.
module run_timers
  use, intrinsic :: iso_fortran_env, only: int64
  use pakfsi_kinds, only: dp
  implicit none
  private
  public :: wall_time

  !> Accumulated wall time per phase [s].
  type, public :: phase_times
     real(dp) :: startup = 0.0_dp    !< command line and MPI start-up
     real(dp) :: deck = 0.0_dp       !< reading and checking the deck
     real(dp) :: pslg = 0.0_dp       !< building the PSLG
     real(dp) :: meshgen = 0.0_dp    !< meshgen subprocess
     real(dp) :: tri2quad = 0.0_dp   !< tri2quad subprocess
     real(dp) :: numbering = 0.0_dp  !< reading the mesh, numbering, pattern, solver pattern
     real(dp) :: transfer = 0.0_dp   !< field transfer to a new fluid mesh
     real(dp) :: assembly = 0.0_dp   !< element loop (residual and tangent)
     real(dp) :: factor = 0.0_dp     !< set values + analysis + factorisation (from the solver)
     real(dp) :: solve = 0.0_dp      !< triangular solves (from the solver)
     real(dp) :: output = 0.0_dp     !< results.h5, history.csv, summary.json
     real(dp) :: total = 0.0_dp      !< the whole run (start-up and deck included)
  end type phase_times

contains

  !> Seconds since an arbitrary origin (monotonic wall clock).
  real(dp) function wall_time()
    integer(int64) :: count, rate
    call system_clock(count, rate)
    wall_time = real(count, dp) / real(rate, dp)
  end function wall_time
end module run_timers
