!> Purpose: what the compiled API tests share: one line per check (ok/FAIL, the error, the
!> tolerance) and the final verdict (exit 1 when a check failed).
module api_test_kit
  use pakfsi_kinds, only: dp
  implicit none
  private
  public :: check_report, finish_checks

contains

  !> Print one check and count it as failed when err > tol.
  subroutine check_report(name, err, tol, nfail)
    character(len=*), intent(in) :: name      !< what was checked
    real(dp), intent(in)         :: err, tol  !< error and tolerance (same units) [-]
    integer, intent(inout)       :: nfail     !< failed checks so far
    if (err <= tol) then
       print '(a,a,es10.3)', 'ok    ', name, err
    else
       print '(a,a,es10.3,a,es10.3)', 'FAIL  ', name, err, ' > ', tol
       nfail = nfail + 1
    end if
  end subroutine check_report

  !> Print the verdict of program `program_name`; stop with exit code 1 if a check failed.
  subroutine finish_checks(program_name, nfail)
    character(len=*), intent(in) :: program_name  !< the test program
    integer, intent(in)          :: nfail         !< failed checks
    if (nfail == 0) then
       print '(a)', program_name//': all checks passed'
    else
       print '(a,i0,a)', program_name//': ', nfail, ' check(s) FAILED'
       error stop 1
    end if
  end subroutine finish_checks
end module api_test_kit
