!> Purpose: what the compiled API tests share: one line per check (ok/FAIL, the error, the
!> tolerance), the final verdict (exit 1 when a check failed) and the repository root.
module api_test_kit
  use pakfsi_kinds, only: dp
  implicit none
  private
  public :: check_report, finish_checks, repo_root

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

  !> The repository root the test reads its decks from: $PAKFSI_ROOT, or '.' when it is unset.
  function repo_root() result(root)
    character(len=:), allocatable :: root  !< the folder, no trailing blanks
    character(len=1024) :: value
    call get_environment_variable('PAKFSI_ROOT', value)
    if (len_trim(value) == 0) value = '.'
    root = trim(value)
  end function repo_root
end module api_test_kit
