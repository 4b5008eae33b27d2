!> Helpers shared by the SSI tests in tests/ssi: check reporting (check_le, from the kernel tests'
!> kit), the final verdict, the setup-failure exit, seeded
!> random numbers, and a random valid support configuration. Test-only module.
module ssi_test_kit
  use pakfsi_kinds, only: dp
  use pakf77_test_kit, only: check_le
  implicit none
  private
  public :: check_le, finish, setup_failure, seed_random, uniform, segment_normal

contains

  !> Print the verdict and exit 0 when nfail = 0, else 1.
  subroutine finish(name, nfail)
    character(len=*), intent(in) :: name   !< test name
    integer, intent(in)          :: nfail  !< number of failed checks
    if (nfail /= 0) then
       write (*, '(3a,i0,a)') 'FAIL ', name, ': ', nfail, ' checks failed'
       call exit(1)
    end if
    write (*, '(3a)') 'PASS ', name, ': all checks passed'
  end subroutine finish

  !> Report a failure to set up a test case ('*ERROR in <name>: <message>' on stderr) and exit 1.
  subroutine setup_failure(name, message)
    character(len=*), intent(in) :: name     !< test name
    character(len=*), intent(in) :: message  !< what failed
    write (0, '(3a)') '*ERROR in ', name, ': '//trim(message)
    call exit(1)
  end subroutine setup_failure

  !> Seed the intrinsic generator reproducibly.
  subroutine seed_random(seed)
    integer, intent(in) :: seed  !< seed value
    integer :: n, i
    integer, allocatable :: put(:)
    call random_seed(size=n)
    allocate (put(n))
    do i = 1, n
       put(i) = seed + 7919 * i
    end do
    call random_seed(put=put)
  end subroutine seed_random

  !> A uniform random number in [lo, hi).
  real(dp) function uniform(lo, hi)
    real(dp), intent(in) :: lo, hi  !< bounds
    real(dp) :: r
    call random_number(r)
    uniform = lo + (hi - lo) * r
  end function uniform

  !> Unit tangent and oriented outward normal (t_y, -t_x) of segment a -> b.
  pure subroutine segment_normal(xa, xb, th, an)
    real(dp), intent(in)  :: xa(2), xb(2)  !< segment ends [m]
    real(dp), intent(out) :: th(2), an(2)  !< unit tangent, unit normal [-]
    th = (xb - xa) / norm2(xb - xa)
    an = [th(2), -th(1)]
  end subroutine segment_normal
end module ssi_test_kit
