!> Test: edge traction load FLU2TR. A constant traction t on a straight edge of length L gives the
!> total force t L (planar) and t L r_mid (axisymmetric, r linear along the edge so exact); a
!> linear traction gives the consistent nodal forces L (2 t1 + t2)/6 and L (t1 + 2 t2)/6 (planar).
!> Pass: relative error <= 1e-14.
program test_flu2tr
  use pakf77_test_kit
  implicit none
  real(dp), parameter :: tol_rel = 1.0e-14_dp
  real(dp) :: xe(2,2), tr(2,2), fe(4), elen, rmid, tc(2), ref(4), err
  integer :: nfail, i

  nfail = 0
  xe = reshape([0.5_dp, 1.0_dp, 2.5_dp, 2.5_dp], [2,2])
  elen = sqrt(sum((xe(:,2) - xe(:,1))**2))
  rmid = 0.5_dp*(xe(2,1) + xe(2,2))
  tc = [3.0_dp, -2.0_dp]
  tr(:,1) = tc
  tr(:,2) = tc
  call flu2tr(xe, tr, 0, fe)
  err = 0.0_dp
  do i = 1, 2
    err = max(err, abs(fe(i) + fe(i+2) - tc(i)*elen)/abs(tc(i)*elen))
  end do
  write(*,'(a,2f10.6,a,2f10.6)') 'planar total force ', fe(1) + fe(3), fe(2) + fe(4), &
    ' ref t L =', tc*elen
  call check_le('planar constant traction: |sum F - t L|/|t L|', err, tol_rel, nfail)
  call flu2tr(xe, tr, 1, fe)
  err = 0.0_dp
  do i = 1, 2
    err = max(err, abs(fe(i) + fe(i+2) - tc(i)*elen*rmid)/abs(tc(i)*elen*rmid))
  end do
  write(*,'(a,2f10.6,a,2f10.6)') 'axisymmetric total force ', fe(1) + fe(3), fe(2) + fe(4), &
    ' ref t L r_mid =', tc*elen*rmid
  call check_le('axisymmetric constant traction: |sum F - t L r_mid|/|t L r_mid|', err, tol_rel, nfail)
  tr = reshape([1.0_dp, -4.0_dp, 5.0_dp, 2.0_dp], [2,2])
  call flu2tr(xe, tr, 0, fe)
  ref(1:2) = elen*(2.0_dp*tr(:,1) + tr(:,2))/6.0_dp
  ref(3:4) = elen*(tr(:,1) + 2.0_dp*tr(:,2))/6.0_dp
  err = maxval(abs(fe - ref))/maxval(abs(ref))
  call check_le('planar linear traction: nodal forces vs L(2t1+t2)/6, L(t1+2t2)/6', err, tol_rel, nfail)
  call finish_checks(nfail)
end program test_flu2tr
