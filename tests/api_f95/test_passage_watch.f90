!> Purpose: the *PASSAGE rules of passage_watch on prescribed motions of a 4-node body (no
!> solver): the reference is the rule itself, stated in docs/deck.md.
!> Motion: the body moves at V = 1e-4 m/s for 0.01 s (the peak speed), then its centroid drifts
!> at D m/s while its nodes carry a velocity noise of +-0.03 V that changes sign every step
!> (what remeshing and contact leave in a held cell's velocities), steps of 1e-4 s,
!> ARREST_TIME = 0.01 s, ARREST_FRACTION = 0.01.
!> Checks (each exact, decided by the rule, no tolerance but the step):
!>  1. NODES, held cell (D = 0) with noise: never arrested (the noise is 3 % of V > 1 %);
!>  2. CENTROID, the same: arrested one ARREST_TIME after the slowdown, at 0.02 s +- 1 step;
!>  3. CENTROID, creeping at D = 0.02 V: not arrested; with ARREST_FRACTION = 0.05: arrested;
!>  4. passage: the rear beyond X = 0.5e-6 m makes `passed` at the step it happens, not arrested;
!>  5. a watch packed and unpacked half-way (checkpoint) ends with the same arrest time.
program test_passage_watch
  use pakfsi_kinds, only: dp
  use model_types, only: passage_spec, arrest_by_nodes, arrest_by_centroid
  use solid_problem, only: solid_body
  use passage_watch, only: watch_state, watch_step, watch_pack, watch_unpack, watch_nvalues
  use api_test_kit, only: finish_checks
  implicit none
  real(dp), parameter :: speed = 1.0e-4_dp, dt = 1.0e-4_dp, t_fast = 0.01_dp
  real(dp), parameter :: t_end = 0.05_dp, window = 0.01_dp
  type(passage_spec) :: spec
  type(watch_state) :: w
  integer :: nfail

  nfail = 0
  spec%pass_x = 1.0_dp    ! far: no passage in checks 1-3, 5
  spec%arrest_fraction = 0.01_dp
  spec%arrest_time = window

  spec%measure = arrest_by_nodes
  call run_motion(spec, 0.0_dp, w)
  call expect('1 NODES, held cell with 3 % velocity noise: not arrested', .not. w%arrested)

  spec%measure = arrest_by_centroid
  call run_motion(spec, 0.0_dp, w)
  call expect('2 CENTROID, held cell: arrested at t_fast + ARREST_TIME (+- 1 step)', &
       w%arrested .and. abs(w%time_arrested - (t_fast + window)) <= 1.0001_dp * dt)
  write (*, '(a,es12.5,a)') '    arrest time ', w%time_arrested, ' s'

  call run_motion(spec, 0.02_dp * speed, w)
  call expect('3a CENTROID, creep at 2 % of the peak, fraction 1 %: not arrested', &
       .not. w%arrested)
  spec%arrest_fraction = 0.05_dp
  call run_motion(spec, 0.02_dp * speed, w)
  call expect('3b CENTROID, creep at 2 % of the peak, fraction 5 %: arrested', w%arrested)
  spec%arrest_fraction = 0.01_dp

  spec%pass_x = 0.5e-6_dp
  call run_motion(spec, 0.0_dp, w)
  call expect('4 rear beyond X: passed at the step it crosses, not arrested', w%passed .and. &
       .not. w%arrested .and. abs(w%time_passed - 0.5e-6_dp / speed) <= 1.0001_dp * dt)
  spec%pass_x = 1.0_dp

  call restart_check(spec)

  call finish_checks('test_passage_watch', nfail)

contains

  !> Record one check.
  subroutine expect(what, ok)
    character(len=*), intent(in) :: what  !< the check
    logical, intent(in)          :: ok    !< its outcome
    write (*, '(a,a)') merge('  ok   ', '  FAIL ', ok), what
    if (.not. ok) nfail = nfail + 1
  end subroutine expect

  !> A unit square body (1e-6 m) at the origin, at rest.
  subroutine make_body(body)
    type(solid_body), intent(out) :: body  !< the body
    body%mesh%nnode = 4
    body%mesh%x0 = 1.0e-6_dp * reshape([0, 0, 1, 0, 1, 1, 0, 1], [2, 4])
    allocate (body%u(2, 4), body%v(2, 4))
    body%u = 0.0_dp
    body%v = 0.0_dp
  end subroutine make_body

  !> The state at step k: displacement and velocities of the prescribed motion.
  subroutine set_motion(k, drift, body, xc, vc)
    integer, intent(in)             :: k       !< step
    real(dp), intent(in)            :: drift   !< centroid speed after t_fast [m/s]
    type(solid_body), intent(inout) :: body    !< the body
    real(dp), intent(out)           :: xc(2)   !< centroid [m]
    real(dp), intent(out)           :: vc(2)   !< mean velocity [m/s]
    real(dp) :: t, shift, noise
    t = k * dt
    if (t <= t_fast * (1.0_dp + 1.0e-12_dp)) then
       shift = speed * t
       vc = [speed, 0.0_dp]
       noise = 0.0_dp
    else
       shift = speed * t_fast + drift * (t - t_fast)
       vc = [drift, 0.0_dp]
       noise = 0.03_dp * speed * merge(1.0_dp, -1.0_dp, mod(k, 2) == 0)
    end if
    body%u(1, :) = shift
    body%v(1, :) = vc(1)
    body%v(2, :) = [noise, -noise, noise, -noise]   ! mean zero: the centroid does not see it
    xc = [0.5e-6_dp + shift, 0.5e-6_dp]
  end subroutine set_motion

  !> Watch the prescribed motion from t = 0 to t_end (or until decided).
  subroutine run_motion(spec, drift, w, k_first, k_last)
    type(passage_spec), intent(in)   :: spec     !< the rule
    real(dp), intent(in)             :: drift    !< centroid speed after t_fast [m/s]
    type(watch_state), intent(inout) :: w        !< the watch (reset unless k_first is given)
    integer, intent(in), optional    :: k_first  !< first step (default 1, fresh watch)
    integer, intent(in), optional    :: k_last   !< last step (default t_end / dt)
    type(solid_body) :: body
    real(dp) :: xc(2), vc(2)
    integer :: k, k0, k1
    k0 = 1
    if (present(k_first)) then
       k0 = k_first
    else
       w = watch_state()
    end if
    k1 = nint(t_end / dt)
    if (present(k_last)) k1 = k_last
    call make_body(body)
    do k = k0, k1
       call set_motion(k, drift, body, xc, vc)
       call watch_step(spec, body, xc, vc, 0.0_dp, k * dt, w)
       if (w%passed .or. w%arrested) exit
    end do
  end subroutine run_motion

  !> Check 5: the run cut at 0.015 s, the watch packed and unpacked, continued.
  subroutine restart_check(spec)
    type(passage_spec), intent(in) :: spec   !< the CENTROID rule
    type(watch_state) :: w_full, w_cut, w_back(1)
    real(dp) :: packed(watch_nvalues, 1)
    integer :: k_cut
    call run_motion(spec, 0.0_dp, w_full)
    k_cut = nint(0.015_dp / dt)
    call run_motion(spec, 0.0_dp, w_cut, k_last=k_cut)
    packed = watch_pack([w_cut])
    call watch_unpack(packed, w_back)
    call run_motion(spec, 0.0_dp, w_back(1), k_first=k_cut + 1)
    call expect('5 packed and unpacked half-way: the same arrest time', w_back(1)%arrested &
         .and. w_back(1)%time_arrested == w_full%time_arrested)
  end subroutine restart_check
end program test_passage_watch
