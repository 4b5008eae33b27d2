!> Test: solid_mesh_name, the name of a body's current mesh in results.h5, for the built mesh
!> and after k remeshes: solid_<name> for k = 0, solid_<name>_m<k> with at least 3 digits after.
!> A fixed 3-digit format (i3.3) names no more than 999 remeshes: a 28 um cell near its critical
!> pressure (70 cmH2O, docs/validation.md, "Figure 16") has about 1 500, and with i3.3 its
!> 1000th would be named "solid_cell_m***".
!> Reference: the naming rule above; exact string equality.
program test_solid_mesh_name
  use pakfsi_kinds, only: dp
  use model_types, only: model
  use solid_problem, only: solid_body
  use solid_output, only: solid_mesh_name
  use api_test_kit, only: check_report, finish_checks
  implicit none
  type(model) :: m
  type(solid_body) :: body
  integer :: nfail
  nfail = 0
  allocate (m%solids(1))
  m%solids(1)%name = 'cell'
  body%spec = 1
  call expect_name(0, 'solid_cell')
  call expect_name(7, 'solid_cell_m007')
  call expect_name(999, 'solid_cell_m999')
  call expect_name(1000, 'solid_cell_m1000')
  call expect_name(123456, 'solid_cell_m123456')
  call finish_checks('test_solid_mesh_name', nfail)
contains
  !> Check the name after `generation` remeshes (error 1 when it differs, tolerance 0).
  subroutine expect_name(generation, expected)
    integer, intent(in)          :: generation  !< remeshes so far
    character(len=*), intent(in) :: expected    !< the name the rule gives
    character(len=:), allocatable :: name
    character(len=12) :: number
    real(dp) :: err
    body%generation = generation
    name = solid_mesh_name(m, body)
    err = merge(0.0_dp, 1.0_dp, name == expected)
    write (number, '(i0)') generation
    call check_report('after '//trim(number)//' remeshes: "'//name//'" (expected "'// &
         expected//'")', err, 0.0_dp, nfail)
  end subroutine expect_name
end program test_solid_mesh_name
