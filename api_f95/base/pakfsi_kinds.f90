!> Purpose: kinds shared by every pakfsi module: real precision and the integer width of
!> equation and nonzero indices (the same switch, PK_INDEX_BITS, sizes pk_idx in C).
module pakfsi_kinds
  use, intrinsic :: iso_c_binding, only: c_double, c_int32_t, c_int64_t
  implicit none
  private
  public :: dp, ik

  !> Real kind of every floating-point quantity (same as C double).
  integer, parameter :: dp = c_double
#if PK_INDEX_BITS == 64
  !> Integer kind of equation numbers and nonzero counts (64-bit build).
  integer, parameter :: ik = c_int64_t
#else
  !> Integer kind of equation numbers and nonzero counts (32-bit build).
  integer, parameter :: ik = c_int32_t
#endif
end module pakfsi_kinds
