!> Purpose: the analysis and solution-control cards of a deck: *STEADY or *TRANSIENT (the time
!> frame), *NEWTON, *SOLVER, *STABILIZATION, *COUPLING, *REMESH and *INITIAL_VELOCITY.
module deck_analysis
  use pakfsi_kinds, only: dp
  use model_types, only: coupling_monolithic, coupling_partitioned, hsize_area, hsize_diagonal, &
       hsize_flow, model, remesh_every_step, remesh_on_demand, scheme_euler, scheme_trapezoidal, &
       solver_mumps, solver_umfpack
  use deck_reader, only: card_check, deck, get_choice, get_integer, get_real, get_yes_no, &
       int_text, real_text
  use deck_lookup, only: check_params_no_data, get_coded_choice, kw
  implicit none
  private
  public :: read_coupling, read_initial_velocity, read_newton, read_remesh, read_solver, &
       read_stabilization, read_steady, read_transient

  real(dp), parameter :: default_rtol = 1.0e-10_dp        !< *NEWTON RTOL [-]
  real(dp), parameter :: default_atol = 0.0_dp            !< *NEWTON ATOL [residual units]
  real(dp), parameter :: default_utol = 1.0e-8_dp         !< *NEWTON UTOL [-]
  integer, parameter :: default_max_iter = 25             !< *NEWTON MAX_ITER
  real(dp), parameter :: default_tau_scale = 0.25_dp      !< *STABILIZATION TAU_SCALE [-] (bench/stabilization.csv)
  real(dp), parameter :: default_move_fraction = 0.3_dp   !< *REMESH MOVE_FRACTION [-]
  real(dp), parameter :: default_min_quality = 0.2_dp     !< *REMESH MIN_QUALITY [-]

contains

  !> *STEADY: a steady analysis in LOAD_STEPS load increments.
  subroutine read_steady(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    call check_params_no_data(d, ic, [character(len=kw) :: 'LOAD_STEPS'])
    m%time%steady = .true.
    call get_integer(d, ic, 'LOAD_STEPS', m%time%load_steps, 1)
    call card_check(d, ic, m%time%load_steps >= 1, 'LOAD_STEPS must be >= 1, found '// &
         int_text(m%time%load_steps))
  end subroutine read_steady

  !> *TRANSIENT: time step, end time, output interval, time scheme of the solids.
  subroutine read_transient(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    call check_params_no_data(d, ic, [character(len=kw) :: 'DT', 'END', 'OUTPUT_EVERY', &
         'SCHEME', 'DT_MIN', 'MAX_MOVE'])
    m%time%steady = .false.
    call get_real(d, ic, 'DT', m%time%dt)
    call card_check(d, ic, m%time%dt > 0.0_dp, 'DT must be > 0')
    call get_real(d, ic, 'END', m%time%end_time)
    call card_check(d, ic, m%time%end_time >= m%time%dt, 'END must be >= DT')
    call get_integer(d, ic, 'OUTPUT_EVERY', m%time%output_every, 1)
    call card_check(d, ic, m%time%output_every >= 1, 'OUTPUT_EVERY must be >= 1')
    call get_coded_choice(d, ic, 'SCHEME', [character(len=kw) :: 'EULER', 'TRAPEZOIDAL'], &
         [scheme_euler, scheme_trapezoidal], m%time%scheme, 1)
    call get_real(d, ic, 'DT_MIN', m%time%dt_min, m%time%dt / 1024.0_dp)
    call card_check(d, ic, m%time%dt_min > 0.0_dp .and. m%time%dt_min <= m%time%dt, &
         'DT_MIN must be > 0 and <= DT')
    call get_real(d, ic, 'MAX_MOVE', m%time%max_move, 0.0_dp)
    call card_check(d, ic, m%time%max_move >= 0.0_dp, 'MAX_MOVE must be >= 0 (0: fixed DT)')
  end subroutine read_transient

  !> *NEWTON: convergence tolerances and iteration limit.
  subroutine read_newton(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    call check_params_no_data(d, ic, [character(len=kw) :: 'RTOL', 'ATOL', 'UTOL', 'MAX_ITER', &
         'REUSE', 'PREDICTOR', 'LINE_SEARCH'])
    call get_real(d, ic, 'RTOL', m%newton%rtol, default_rtol)
    call get_real(d, ic, 'ATOL', m%newton%atol, default_atol)
    call get_real(d, ic, 'UTOL', m%newton%utol, default_utol)
    call card_check(d, ic, m%newton%rtol >= 0.0_dp .and. m%newton%atol >= 0.0_dp .and. &
         m%newton%utol >= 0.0_dp, 'RTOL, ATOL and UTOL must be >= 0')
    call get_integer(d, ic, 'MAX_ITER', m%newton%max_iter, default_max_iter)
    call card_check(d, ic, m%newton%max_iter >= 1, 'MAX_ITER must be >= 1')
    call get_yes_no(d, ic, 'REUSE', m%newton%reuse, .true.)
    call read_newton_safeguards(d, ic, m)
  end subroutine read_newton

  !> *NEWTON PREDICTOR=YES|NO (YES): the first iterate of an FSI step extrapolated from the last
  !> two steps (fsi_predictor), or the state at the step's start; LINE_SEARCH=YES|NO (NO): a
  !> Newton step that does not reduce ||R|| is halved (newton_solver).
  subroutine read_newton_safeguards(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    call get_yes_no(d, ic, 'PREDICTOR', m%newton%predictor, .true.)
    call get_yes_no(d, ic, 'LINE_SEARCH', m%newton%line_search, .false.)
  end subroutine read_newton_safeguards

  !> *SOLVER: the sparse direct solver (MUMPS or UMFPACK).
  subroutine read_solver(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    call check_params_no_data(d, ic, [character(len=kw) :: 'TYPE'])
    call get_coded_choice(d, ic, 'TYPE', [character(len=kw) :: 'MUMPS', 'UMFPACK'], &
         [solver_mumps, solver_umfpack], m%solver%kind, 1)
  end subroutine read_solver

  !> *STABILIZATION: tau factor, element size, viscous term in the residual.
  subroutine read_stabilization(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    call check_params_no_data(d, ic, [character(len=kw) :: 'TAU_SCALE', 'ELEMENT_SIZE', &
         'VISCOUS_RESIDUAL', 'TAU_DT'])
    call get_real(d, ic, 'TAU_SCALE', m%stab%tau_scale, default_tau_scale)
    call card_check(d, ic, m%stab%tau_scale > 0.0_dp, 'TAU_SCALE must be > 0')
    call get_coded_choice(d, ic, 'ELEMENT_SIZE', &
         [character(len=kw) :: 'DIAGONAL', 'AREA', 'FLOW'], &
         [hsize_diagonal, hsize_area, hsize_flow], m%stab%element_size, 2)
    call get_yes_no(d, ic, 'VISCOUS_RESIDUAL', m%stab%viscous_in_residual, .true.)
    call get_yes_no(d, ic, 'TAU_DT', m%stab%tau_dt, .true.)
  end subroutine read_stabilization

  !> *COUPLING: monolithic or partitioned FSI steps, follower or frozen fluid pressure.
  subroutine read_coupling(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    integer :: choice
    call check_params_no_data(d, ic, [character(len=kw) :: 'TYPE', 'PRESSURE'])
    call get_choice(d, ic, 'TYPE', [character(len=kw) :: 'MONOLITHIC', 'PARTITIONED'], choice, 1)
    m%time%coupling = merge(coupling_monolithic, coupling_partitioned, choice == 1)
    call get_choice(d, ic, 'PRESSURE', [character(len=kw) :: 'FOLLOWER', 'FROZEN'], choice, 1)
    m%time%follower_pressure = choice == 1
  end subroutine read_coupling

  !> *REMESH: when the fluid mesh of an FSI run is rebuilt (every step, or on demand with ALE
  !> motion in between) and the on-demand criterion.
  subroutine read_remesh(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    call check_params_no_data(d, ic, [character(len=kw) :: 'STRATEGY', 'MOVE_FRACTION', &
         'MIN_QUALITY'])
    call get_coded_choice(d, ic, 'STRATEGY', [character(len=kw) :: 'EVERY_STEP', 'ON_DEMAND'], &
         [remesh_every_step, remesh_on_demand], m%remesh%strategy, 1)
    call get_real(d, ic, 'MOVE_FRACTION', m%remesh%move_fraction, default_move_fraction)
    call card_check(d, ic, m%remesh%move_fraction > 0.0_dp, 'MOVE_FRACTION must be > 0, found '// &
         real_text(m%remesh%move_fraction))
    call get_real(d, ic, 'MIN_QUALITY', m%remesh%min_quality, default_min_quality)
    call card_check(d, ic, m%remesh%min_quality >= 0.0_dp .and. m%remesh%min_quality < 1.0_dp, &
         'MIN_QUALITY must be in [0, 1), found '//real_text(m%remesh%min_quality))
  end subroutine read_remesh

  !> *INITIAL_VELOCITY: the uniform fluid velocity at t = 0 [m/s].
  subroutine read_initial_velocity(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    call check_params_no_data(d, ic, [character(len=kw) :: 'VX', 'VY'])
    call get_real(d, ic, 'VX', m%initial_velocity(1), 0.0_dp)
    call get_real(d, ic, 'VY', m%initial_velocity(2), 0.0_dp)
  end subroutine read_initial_velocity
end module deck_analysis
