!> Test: the tangent SKE of the elastic-support kernel SUP2SG against central finite
!> differences of FE, at random non-degenerate configurations, for both force laws and both
!> normal choices: node projecting inside the segment, near an end (s = 0.97..0.995) and beyond
!> each end (end-point branch, with both force directions there: radial and segment normal,
!> IOPT(3) = 0 and 1), and penetrating (g < 0, linear law, oriented normal).
!> Reference: dFE/dx by central differences, step h = 1e-6 d. Tolerance: 1e-6 max|SKE| per
!> configuration (the truncation error is ~ h^2 |F'''| ~ 1e-11 of it).
program test_ssi_kernel_tangent
  use pakfsi_kinds, only: dp
  use pak_kernels, only: sup2sg
  use ssi_supports, only: ssi_law_linear, ssi_law_barrier, ssi_normal_oriented, &
       ssi_normal_side, ssi_ends_radial, ssi_ends_segment
  use ssi_test_kit, only: check_le, finish, seed_random, uniform, segment_normal
  implicit none
  integer, parameter :: ntrial = 40            !< random configurations per case
  integer, parameter :: ncase = 5              !< placement cases, see case_name
  real(dp), parameter :: dist = 0.3_dp         !< interaction distance d [m]
  real(dp), parameter :: stiff = 2.0e3_dp      !< stiffness k [N/m/m]
  real(dp), parameter :: rel_step = 1.0e-6_dp  !< FD step / d
  real(dp), parameter :: tol_rel = 1.0e-6_dp   !< tolerance / max|SKE|
  real(dp), parameter :: onset_fraction = 0.9_dp  !< onset width of the smoothed linear law / d
  character(len=*), parameter :: case_name(ncase) = [character(len=22) :: &
       'inside the segment', 'near end b (s < 1)', 'beyond end b (s > 1)', &
       'beyond end a (s < 0)', 'penetrating (g < 0)']
  integer :: law, nrm, icase, nfail, ntest, ion, ends
  real(dp) :: worst, onset
  character(len=120) :: label

  nfail = 0
  call seed_random(12345)
  do law = ssi_law_linear, ssi_law_barrier
   do ion = 0, merge(1, 0, law == ssi_law_linear)
     ! The linear law plain (kink at g = d) and with the C1 onset width 0.9 d (most random
     ! gaps then fall in its quadratic part).
     onset = ion * onset_fraction * dist
     do nrm = ssi_normal_oriented, ssi_normal_side
        do icase = 1, ncase
         do ends = ssi_ends_radial, merge(ssi_ends_segment, ssi_ends_radial, icase == 3 .or. icase == 4)
           if (icase == 5 .and. (law == ssi_law_barrier .or. nrm == ssi_normal_side)) cycle
           call run_case(law, nrm, ends, icase, onset, worst, ntest)
           write (label, '(a,i0,a,f4.2,a,i0,a,i0,3a,i0,a)') 'law ', law, ' onset/d ', onset / dist, &
                ' normal ', nrm, ' ends ', ends, ', ', trim(case_name(icase)), &
                ': max |SKE - FD|/max|SKE| over ', ntest, ' configs'
           call check_le(trim(label), worst, tol_rel, nfail)
         end do
        end do
     end do
   end do
  end do
  call finish('test_ssi_kernel_tangent', nfail)

contains

  !> Worst relative tangent error over ntrial random configurations of one case.
  subroutine run_case(law, nrm, ends, icase, onset, worst, ntest)
    integer, intent(in)   :: law, nrm, ends   !< kernel law, normal choice, direction beyond ends
    integer, intent(in)   :: icase            !< placement case
    real(dp), intent(in)  :: onset            !< onset width of the linear law [m]
    real(dp), intent(out) :: worst            !< worst relative error [-]
    integer, intent(out)  :: ntest            !< configurations tested (active supports)
    real(dp) :: xe(2,3), prm(4), fe(6), ske(6,6), gs(2), kfd(6,6), err
    integer :: iopt(4), it, ierr
    prm = [dist, stiff, onset, 0.0_dp]
    iopt = [law, nrm, ends, 0]
    worst = 0.0_dp
    ntest = 0
    do it = 1, ntrial
       call random_configuration(icase, xe)
       call sup2sg(xe, prm, iopt, fe, ske, gs, ierr)
       if (ierr /= 0 .or. maxval(abs(ske)) == 0.0_dp) then
          write (*, '(a,i0,a,es10.3)') '  unexpected: ierr ', ierr, ' or inactive, gap ', gs(1)
          worst = huge(1.0_dp)
          return
       end if
       call fd_tangent(xe, prm, iopt, kfd)
       err = maxval(abs(ske - kfd)) / maxval(abs(ske))
       if (.not. (err <= worst)) worst = err
       ntest = ntest + 1
    end do
  end subroutine run_case

  !> Central finite-difference derivative of FE with respect to the 6 coordinates.
  subroutine fd_tangent(xe, prm, iopt, kfd)
    real(dp), intent(in)  :: xe(2,3)    !< coordinates [m]
    real(dp), intent(in)  :: prm(4)     !< kernel parameters
    integer, intent(in)   :: iopt(4)    !< kernel options
    real(dp), intent(out) :: kfd(6,6)   !< dFE/dx [N/m/m]
    real(dp) :: xp(2,3), xm(2,3), fp(6), fm(6), sk(6,6), gs(2), h
    integer :: q, ierr, ic, jn
    h = rel_step * dist
    do jn = 1, 3
     do ic = 1, 2
       q = 2 * (jn - 1) + ic
       xp = xe
       xm = xe
       xp(ic, jn) = xp(ic, jn) + h
       xm(ic, jn) = xm(ic, jn) - h
       call sup2sg(xp, prm, iopt, fp, sk, gs, ierr)
       call sup2sg(xm, prm, iopt, fm, sk, gs, ierr)
       kfd(:, q) = (fp - fm) / (2.0_dp * h)
     end do
    end do
  end subroutine fd_tangent

  !> A random segment (length 0.5..1.5, any direction) and a node P placed per case, with a
  !> gap 0.15 d .. 0.9 d (|gap| for case 5) on the outward side.
  subroutine random_configuration(icase, xe)
    integer, intent(in)   :: icase    !< placement case
    real(dp), intent(out) :: xe(2,3)  !< P, A, B [m]
    real(dp) :: ang, len, th(2), an(2), s, g, r, phi
    ang = uniform(0.0_dp, 8.0_dp * atan(1.0_dp))
    len = uniform(0.5_dp, 1.5_dp)
    xe(:, 2) = [uniform(-1.0_dp, 1.0_dp), uniform(-1.0_dp, 1.0_dp)]
    xe(:, 3) = xe(:, 2) + len * [cos(ang), sin(ang)]
    call segment_normal(xe(:, 2), xe(:, 3), th, an)
    g = uniform(0.15_dp, 0.9_dp) * dist
    select case (icase)
    case (1)
       s = uniform(0.05_dp, 0.95_dp)
       xe(:, 1) = xe(:, 2) + s * len * th + g * an
    case (2)
       s = uniform(0.97_dp, 0.995_dp)
       xe(:, 1) = xe(:, 2) + s * len * th + g * an
    case (3, 4)
       ! beyond an end: P = end + r (cos(phi) e + sin(phi) n), e pointing away from the segment
       r = g
       phi = uniform(0.2_dp, 1.3_dp)
       if (icase == 3) then
          xe(:, 1) = xe(:, 3) + r * (cos(phi) * th + sin(phi) * an)
       else
          xe(:, 1) = xe(:, 2) + r * (-cos(phi) * th + sin(phi) * an)
       end if
    case default
       s = uniform(0.05_dp, 0.95_dp)
       xe(:, 1) = xe(:, 2) + s * len * th - g * an
    end select
  end subroutine random_configuration
end program test_ssi_kernel_tangent
