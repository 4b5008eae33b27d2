!> Purpose: the *UNITS card: the factors that convert deck lengths and pressures to SI (metres,
!> pascals), which every card reader applies to its dimensional parameters.
module deck_unit_conversion
  use pakfsi_kinds, only: dp
  use deck_reader, only: deck, get_choice
  use deck_lookup, only: check_params_no_data, kw
  implicit none
  private
  public :: read_units

  real(dp), parameter :: metres_per_mm = 1.0e-3_dp
  real(dp), parameter :: metres_per_um = 1.0e-6_dp
  real(dp), parameter :: pascals_per_cmh2o = 98.0665_dp   !< conventional cmH2O [Pa]
  !> Conversion factors from deck units to SI.
  type, public :: deck_units
     real(dp) :: length = 1.0_dp    !< metres per deck length unit
     real(dp) :: pressure = 1.0_dp  !< pascals per deck pressure unit
  end type deck_units

contains

  !> Conversion factors of the *UNITS card (SI if there is none).
  subroutine read_units(d, units)
    type(deck), intent(in)        :: d      !< the deck
    type(deck_units), intent(out) :: units  !< conversion factors to SI
    integer, parameter :: unit_m = 1, unit_mm = 2, unit_um = 3, unit_pa = 1, unit_cmh2o = 2
    integer :: ic, choice
    do ic = 1, d%ncards
       if (d%cards(ic)%keyword /= 'UNITS') cycle
       call check_params_no_data(d, ic, [character(len=kw) :: 'LENGTH', 'PRESSURE'])
       call get_choice(d, ic, 'LENGTH', [character(len=kw) :: 'M', 'MM', 'UM'], choice, unit_m)
       if (choice == unit_mm) units%length = metres_per_mm
       if (choice == unit_um) units%length = metres_per_um
       call get_choice(d, ic, 'PRESSURE', [character(len=kw) :: 'PA', 'CMH2O'], choice, unit_pa)
       if (choice == unit_cmh2o) units%pressure = pascals_per_cmh2o
    end do
  end subroutine read_units
end module deck_unit_conversion
