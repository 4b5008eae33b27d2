!> Test: element mass balance of FLU9Q (Q2/P1disc). The first continuity row is
!>   R_19 = int_e div v dOmega = closed integral of v.n ds (times r in axisymmetry),
!> the element's net outflow; R_20, R_21 test div v with x - xc, y - yc. How mass balance per element
!> is checked: (a) for arbitrary nodal velocities (a non-solenoidal Q2 field) R_19 equals the outflow
!> through the element's four three-node sides, integrated by 3-point Gauss along each side (exact:
!> the trace of v is quadratic, the side's normal times ds linear (straight) or quadratic (curved),
!> r linear or quadratic; and the element's 3x3 rule is exact for div v det J (times r), a
!> polynomial of degree <= 5 per direction), on straight-sided distorted and curved elements, planar
!> and axisymmetric; so R_19 = 0 is the element's mass balance. (b) For fields that are
!> divergence-free and lie in the element's velocity space, all three continuity rows vanish: on the
!> straight element v = curl psi with a cubic stream function (planar) and the quadratic
!> Stokes-stream-function field vx = 2a + 2bx + 3cr + 2dx^2 + 3exr + 4fr^2, vr = -br - 2dxr - er^2
!> (axisymmetric: vx,x + vr,r + vr/r = 0); on the curved element linear solenoidal fields (P1 is in
!> the isoparametric space; Q2 quadratics are not). Pass: |R_19 - outflow| and max|R_19..21| are
!> <= 1e-13 times the element's boundary flux int |v.n| (r) ds (round-off).
program test_flu9q_mass
  use pakf77_test_kit, only: dp, check_le, straight_quad9, curved_quad9, quad9_element, stop_on_ierr, &
                             finish_checks, quad9_outflow
  use pak_kernels, only: flu9q
  implicit none
  real(dp), parameter :: tol = 1.0e-13_dp
  real(dp) :: xe(2,9), ve(2,9), pe(3), z(2,9), prm(8), ske(21,21), re(21), outflow, flux, x, y
  integer :: iopt(8), igeo, iaxi, a, nfail
  character(len=*), parameter :: geo(0:1) = ['straight', 'curved  '], axi(0:1) = ['planar      ', &
                                                                                   'axisymmetric']

  nfail = 0
  z = 0.0_dp
  pe = [1.0_dp, -2.0_dp, 0.5_dp]
  prm = 0.0_dp
  prm(1:2) = [1.0_dp, 1.0_dp]
  ! --- (a) R_19 = net outflow, arbitrary nodal velocities
  do igeo = 0, 1
    call quad9_element(igeo, xe)
    do a = 1, 9
      ve(:,a) = [0.8_dp + 0.3_dp*sin(1.7_dp*a), -0.4_dp + 0.5_dp*cos(2.3_dp*a)]
    end do
    do iaxi = 0, 1
      call continuity_rows(xe, ve, iaxi, re)
      call quad9_outflow(xe, ve, iaxi, outflow, flux)
      write(*,'(a,a,a,a,es11.3,a,es10.3)') trim(geo(igeo)), ' element, ', trim(axi(iaxi)), &
        ': R_19 =', re(19), ', boundary flux int |v.n| =', flux
      call check_le('  non-solenoidal field: |R_19 - outflow through the sides| / flux (ref 0)', &
                    abs(re(19) - outflow)/flux, tol, nfail)
    end do
  end do
  ! --- (b) discretely divergence-free fields: R_19..21 = 0
  call straight_quad9(xe)
  do a = 1, 9
    x = xe(1,a)
    y = xe(2,a)
    ! psi = 0.3 x^2 y - 0.5 x y^2 + 0.2 y^3 + 0.7 x^3 + 1.1 y - 0.6 x
    ve(:,a) = [0.3_dp*x**2 - x*y + 0.6_dp*y**2 + 1.1_dp, -(0.6_dp*x*y - 0.5_dp*y**2 + 2.1_dp*x**2 - 0.6_dp)]
  end do
  call check_solenoidal('straight element, planar, v = curl psi, psi cubic', xe, ve, 0, nfail)
  do a = 1, 9
    x = xe(1,a)
    y = xe(2,a)
    ! a, b, c, d, e, f = 0.5, -0.3, 0.2, 0.4, -0.25, 0.15
    ve(:,a) = [1.0_dp - 0.6_dp*x + 0.6_dp*y + 0.8_dp*x**2 - 0.75_dp*x*y + 0.6_dp*y**2, &
               0.3_dp*y - 0.8_dp*x*y + 0.25_dp*y**2]
  end do
  call check_solenoidal('straight element, axisymmetric, Stokes stream function field', xe, ve, 1, nfail)
  call curved_quad9(xe)
  do a = 1, 9
    ve(:,a) = [0.4_dp + 0.7_dp*xe(1,a) - 0.2_dp*xe(2,a), -0.3_dp + 0.5_dp*xe(1,a) - 0.7_dp*xe(2,a)]
  end do
  call check_solenoidal('curved element, planar, linear solenoidal field', xe, ve, 0, nfail)
  do a = 1, 9
    ve(:,a) = [0.9_dp + 1.2_dp*xe(1,a), -0.6_dp*xe(2,a)]
  end do
  call check_solenoidal('curved element, axisymmetric, vx = 0.9 + 1.2 x, vr = -0.6 r', xe, ve, 1, nfail)
  call finish_checks(nfail)

contains

  !> FLU9Q residual (Stokes, steady) of the field ve: its rows 19..21 are the continuity rows.
  subroutine continuity_rows(xe, ve, iaxi, re)
    real(dp), intent(in) :: xe(2,9), ve(2,9)   !< nodes [m], nodal velocities [m/s]
    integer, intent(in) :: iaxi                !< 0 planar, 1 axisymmetric
    real(dp), intent(out) :: re(21)            !< residual
    integer :: ierr
    iopt = 0
    iopt(2) = iaxi
    call flu9q(xe, ve, pe, z, z, z, prm, iopt, ske, re, ierr)
    call stop_on_ierr(ierr, 'FLU9Q')
  end subroutine continuity_rows

  !> Check that the continuity rows of a divergence-free field in the element's space vanish.
  subroutine check_solenoidal(what, xe, ve, iaxi, nfail)
    character(len=*), intent(in) :: what       !< description
    real(dp), intent(in) :: xe(2,9), ve(2,9)   !< nodes [m], nodal velocities [m/s]
    integer, intent(in) :: iaxi                !< 0 planar, 1 axisymmetric
    integer, intent(inout) :: nfail            !< failure counter
    real(dp) :: r(21), outf, scl
    call continuity_rows(xe, ve, iaxi, r)
    call quad9_outflow(xe, ve, iaxi, outf, scl)
    call check_le(what//': max|R_19..21| / flux (ref 0)', maxval(abs(r(19:21)))/scl, tol, nfail)
  end subroutine check_solenoidal

end program test_flu9q_mass
