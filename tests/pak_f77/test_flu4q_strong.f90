!> Test: the strong viscous operator FLDVIS (used in the PSPG/SUPG momentum residual), including
!> the axisymmetric hoop terms. On the rectangle [0.5,2] x [1,1.75] the bilinear field
!> vx = x y + 0.3 x, vy = 2 x y - y + 0.5 x is represented exactly, and (y = r):
!>  planar Laplacian     mu Lap v                  = (0, 0)
!>  planar stress        mu (Lap v + grad div v)   = mu (2, 1)
!>  axisym. Laplacian    mu (vx,r/r, vy,r/r - vy/r^2)            = mu (x/r, -0.5 x/r^2)
!>  axisym. stress       mu (x/r + 2 + (2r+0.5)/r, 1 - x/r^2)
!> evaluated at the 3x3 Gauss points. Pass: max error <= 1e-13 * mu * max|reference| (scale 1).
program test_flu4q_strong
  use pakf77_test_kit
  implicit none
  real(dp), parameter :: tol_rel = 1.0e-13_dp, mu = 0.7_dp
  real(dp) :: xr(2,4), ve(2,4), xg(3), wg(3), sn(4), dnxi(2,4), d2nxi(3,4), dnx(2,4), d2nx(3,4)
  real(dp) :: dm(2,2,4), detj, x, r, rinv, dcalc(2), dref(2), err
  integer :: iaxi, ivisc, ig, jg, ierr, nfail, i, b
  character(len=60) :: label

  nfail = 0
  xr = reshape([0.5_dp, 1.0_dp, 2.0_dp, 1.0_dp, 2.0_dp, 1.75_dp, 0.5_dp, 1.75_dp], [2,4])
  ve(1,:) = xr(1,:)*xr(2,:) + 0.3_dp*xr(1,:)
  ve(2,:) = 2.0_dp*xr(1,:)*xr(2,:) - xr(2,:) + 0.5_dp*xr(1,:)
  call gauss1(3, xg, wg, ierr)
  do iaxi = 0, 1
  do ivisc = 0, 1
    err = 0.0_dp
    do ig = 1, 3
    do jg = 1, 3
      call shp4q(xg(ig), xg(jg), sn, dnxi, d2nxi)
      call jac4q(xr, dnxi, d2nxi, dnx, d2nx, detj, ierr)
      x = sum(sn*xr(1,:))
      r = sum(sn*xr(2,:))
      rinv = merge(1.0_dp/r, 0.0_dp, iaxi == 1)
      call fldvis(ivisc, mu, rinv, sn, dnx, d2nx, dm)
      dcalc = 0.0_dp
      do b = 1, 4
        do i = 1, 2
          dcalc(i) = dcalc(i) + dm(i,1,b)*ve(1,b) + dm(i,2,b)*ve(2,b)
        end do
      end do
      if (iaxi == 0 .and. ivisc == 0) dref = [0.0_dp, 0.0_dp]
      if (iaxi == 0 .and. ivisc == 1) dref = [2.0_dp, 1.0_dp]
      if (iaxi == 1 .and. ivisc == 0) dref = [x/r, -0.5_dp*x/r**2]
      if (iaxi == 1 .and. ivisc == 1) dref = [x/r + 2.0_dp + (2.0_dp*r + 0.5_dp)/r, 1.0_dp - x/r**2]
      err = max(err, maxval(abs(dcalc - mu*dref))/mu)
    end do
    end do
    write(label,'(a,i1,a,i1)') 'div(visc), axi ', iaxi, ' stress ', ivisc
    call check_le(trim(label)//': max |D - D_exact|/mu [1/(m s)]', err, tol_rel, nfail)
  end do
  end do
  call finish_checks(nfail)
end program test_flu4q_strong
