!> Test: forces and tangent of the elastic-support kernel SUP2SG just inside and just beyond a
!> segment end, for both force directions beyond an end (IOPT(3)).
!> Reference (docs/theory.md 4.1): with the radial direction (0) the force is continuous across
!> the end but its derivative jumps by f (I - n n^T)/g (the normal starts to turn about the end):
!> dF_t/dx_t jumps by f/g, f the force magnitude, g the gap. With the segment normal (1) the force
!> on P and its derivative (P's rows, all columns: what a wall support assembles) are continuous;
!> the rows of the segment's nodes still jump through the clamped weight s. Geometry: segment (0,0)-(1,0), node at the gap g = 0.5 d on the
!> normal side, at s = 1 -/+ delta and s = -/+ delta (delta = 1e-8 of the segment length).
!> Tolerances: force jump <= 1e-6 max|FE| for both; tangent jump <= 1e-6 max|SKE| with the segment
!> normal (P's rows); the radial jump of dF_t/dx_t equal to f/g within 1e-6 relative.
program test_ssi_end_continuity
  use pakfsi_kinds, only: dp
  use pak_kernels, only: sup2sg
  use ssi_supports, only: ssi_law_linear, ssi_normal_oriented, ssi_ends_radial, ssi_ends_segment
  use ssi_test_kit, only: check_le, finish
  implicit none
  real(dp), parameter :: dist = 0.3_dp        !< interaction distance d [m]
  real(dp), parameter :: stiff = 2.0e3_dp     !< stiffness k [N/m/m]
  real(dp), parameter :: onset = 0.1_dp * dist  !< onset width of the linear law [m]
  real(dp), parameter :: gap = 0.5_dp * dist  !< gap of the node [m]
  real(dp), parameter :: delta = 1.0e-8_dp    !< distance of the node from the end along the segment [m]
  real(dp), parameter :: tol = 1.0e-6_dp      !< relative tolerance
  integer :: nfail, iend
  real(dp) :: xend

  nfail = 0
  do iend = 1, 2
     ! End B at x = 1 (inside: x < 1), end A at x = 0 (inside: x > 0).
     xend = merge(1.0_dp, 0.0_dp, iend == 1)
     call check_end(xend, merge(-1.0_dp, 1.0_dp, iend == 1), merge('end b', 'end a', iend == 1))
  end do
  call finish('test_ssi_end_continuity', nfail)

contains

  !> Compare the kernel's output on both sides of one end; inward: the direction into the segment.
  subroutine check_end(xend, inward, name)
    real(dp), intent(in)         :: xend    !< x of the end [m]
    real(dp), intent(in)         :: inward  !< +1 or -1: direction of the segment from the end
    character(len=*), intent(in) :: name    !< for the labels
    real(dp) :: fin(6), fout(6), kin(6,6), kout(6,6), force
    integer :: ends
    character(len=100) :: label
    do ends = ssi_ends_radial, ssi_ends_segment
       call support_at(xend + inward * delta, ends, fin, kin)
       call support_at(xend - inward * delta, ends, fout, kout)
       write (label, '(3a,i0,a)') 'force jump across ', name, ' (ends ', ends, ') / max|FE|'
       call check_le(trim(label), maxval(abs(fin - fout)) / maxval(abs(fin)), tol, nfail)
       force = norm2(fin(1:2))
       if (ends == ssi_ends_segment) then
          write (label, '(3a)') 'tangent jump across ', name, ' (segment normal), rows of P / max|SKE|'
          call check_le(trim(label), maxval(abs(kin(1:2, :) - kout(1:2, :))) / maxval(abs(kin)), &
               tol, nfail)
       else
          ! Tangential row and column of P (x): 0 inside, f/g beyond.
          write (label, '(3a)') '|jump of dFx/dxp - f/g| / (f/g) across ', name, ' (radial)'
          call check_le(trim(label), abs(abs(kout(1, 1) - kin(1, 1)) - force / gap) / &
               (force / gap), tol, nfail)
       end if
    end do
  end subroutine check_end

  !> Forces and tangent of the support of a node at (x, -gap) on the segment (0,0)-(1,0), whose
  !> oriented normal (t_y, -t_x) points to y < 0.
  subroutine support_at(x, ends, fe, ske)
    real(dp), intent(in)  :: x          !< node abscissa [m]
    integer, intent(in)   :: ends       !< IOPT(3)
    real(dp), intent(out) :: fe(6)      !< forces [N/m]
    real(dp), intent(out) :: ske(6,6)   !< tangent [N/m/m]
    real(dp) :: xe(2,3), gs(2)
    integer :: ierr
    xe(:, 1) = [x, -gap]
    xe(:, 2) = [0.0_dp, 0.0_dp]
    xe(:, 3) = [1.0_dp, 0.0_dp]
    call sup2sg(xe, [dist, stiff, onset, 0.0_dp], [ssi_law_linear, ssi_normal_oriented, ends, 0], &
         fe, ske, gs, ierr)
    if (ierr /= 0) then
       write (*, '(a,i0)') '  unexpected SUP2SG error ', ierr
       fe = huge(1.0_dp)
       ske = huge(1.0_dp)
    end if
  end subroutine support_at
end program test_ssi_end_continuity
