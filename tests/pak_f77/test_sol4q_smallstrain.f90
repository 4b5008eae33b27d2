!> Test: small-strain limit of SOL4Q. Every material with the displacement formulation, plane
!> strain and axisymmetric, on a distorted quad.
!> Reference: linear elasticity, K_lin = int B^T D B dV0 (2x2 Gauss) with the isotropic D of
!> lambda = E nu/((1+nu)(1-2nu)), mu = E/(2(1+nu)) on (e_xx, e_yy, gamma_xy, e_zz), e_zz = 0
!> (plane strain) or u_r/R (hoop), built here independently of the kernel.
!> Checks: (1) SKU at u = 0 equals K_lin (relative 1e-12: the tangent of every material reduces
!> to linear elasticity); (2) for u = eps u_hat, |FINT - K_lin u|/|K_lin u| = O(eps): below
!> 5 eps for eps = 1e-4, and the ratio of the errors at eps = 1e-4 and 1e-5 between 5 and 20
!> (first order in eps).
program test_sol4q_smallstrain
  use pakf77_test_kit
  implicit none
  real(dp), parameter :: young = 1.4e6_dp, pnu = 0.4_dp
  real(dp), parameter :: tol_k = 1.0e-12_dp, c_eps = 5.0_dp
  real(dp), parameter :: eps1 = 1.0e-4_dp, eps2 = 1.0e-5_dp
  real(dp) :: xe0(2,4), uhat(2,4), ve(2,4), klin(8,8), prm(nprm), e1, e2, ek
  integer :: iopt(nopt), imat, iaxi, nfail, a
  character(len=60) :: label

  nfail = 0
  call distorted_quad(xe0)
  do a = 1, 4
    uhat(:,a) = [0.3_dp*xe0(1,a) - 0.7_dp*xe0(2,a)**2 + 0.1_dp*a, &
                 -0.4_dp*xe0(1,a)*xe0(2,a) + 0.5_dp*xe0(2,a) - 0.05_dp*a**2]
  end do
  ve = 0.0_dp
  prm = 0.0_dp
  prm(1:4) = [1.0e3_dp, young, pnu, 0.0_dp]
  write(*,'(a,es9.2,a,f4.2)') 'SOL4Q small-strain limit vs linear elasticity, E =', young, &
    ', nu = ', pnu
  do iaxi = 0, 1
    call linear_stiffness(xe0, iaxi, young, pnu, klin)
    do imat = 1, 3
      iopt = 0
      iopt(1:3) = [imat, iaxi, 0]
      write(label,'(a,i1,a,i1,a)') 'mat ', imat, ' axi ', iaxi, ':'
      call errors(xe0, uhat, ve, prm, iopt, klin, ek, e1, e2)
      call check_le(trim(label)//' max|SKU(0) - K_lin|/max|K_lin|', ek, tol_k, nfail)
      call check_le(trim(label)//' |FINT - K_lin u|/|K_lin u| at eps 1e-4, tol 5 eps', e1, &
        c_eps*eps1, nfail)
      write(*,'(4x,a,es10.3,a,f6.2,a)') 'error at eps 1e-5: ', e2, '; ratio ', e1/e2, &
        '  (first order: 10; pass 5..20)'
      if (.not. (e1/e2 >= 5.0_dp .and. e1/e2 <= 20.0_dp)) then
        write(*,'(a)') 'FAIL: not first order in eps'
        nfail = nfail + 1
      end if
    end do
  end do
  call finish_checks(nfail)

contains

  !> Tangent error at u = 0 and relative force errors at the two strain levels.
  subroutine errors(xe0, uhat, ve, prm, iopt, klin, ek, e1, e2)
    real(dp), intent(in) :: xe0(2,4), uhat(2,4), ve(2,4), prm(8)   !< element inputs
    integer, intent(in) :: iopt(8)          !< options
    real(dp), intent(in) :: klin(8,8)       !< linear stiffness [N/m^2]
    real(dp), intent(out) :: ek, e1, e2     !< relative errors [-]
    real(dp) :: fint(8), sku(8,8), skv(8,8), sm(8,8), fb(8), gvol(8), cvol, u0(2,4), flin(8)
    integer :: ierr
    u0 = 0.0_dp
    call sol4q(xe0, u0, ve, 0.0_dp, prm, iopt, fint, sku, skv, sm, fb, gvol, cvol, ierr)
    ek = maxval(abs(sku - klin))/maxval(abs(klin)) + abs(ierr)
    flin = matmul(klin, reshape(eps1*uhat, [8]))
    call sol4q(xe0, eps1*uhat, ve, 0.0_dp, prm, iopt, fint, sku, skv, sm, fb, gvol, cvol, ierr)
    e1 = norm2(fint - flin)/norm2(flin) + abs(ierr)
    flin = matmul(klin, reshape(eps2*uhat, [8]))
    call sol4q(xe0, eps2*uhat, ve, 0.0_dp, prm, iopt, fint, sku, skv, sm, fb, gvol, cvol, ierr)
    e2 = norm2(fint - flin)/norm2(flin) + abs(ierr)
  end subroutine errors

  !> Linear-elastic stiffness int B^T D B dV0 of the quad (2x2 Gauss), plane strain or
  !> axisymmetric (strain order e_xx, e_yy, gamma_xy, e_zz).
  subroutine linear_stiffness(xe0, iaxi, young, pnu, klin)
    real(dp), intent(in) :: xe0(2,4)     !< reference coordinates [m]
    integer, intent(in) :: iaxi          !< 0 plane strain, 1 axisymmetric
    real(dp), intent(in) :: young, pnu   !< E [Pa], nu [-]
    real(dp), intent(out) :: klin(8,8)   !< stiffness [N/m^2 or N/(m rad)]
    real(dp) :: xg(3), wg(3), sn(4), dnxi(2,4), d2nxi(3,4), dnx(2,4), d2nx(3,4), detj
    real(dp) :: b(4,8), d(4,4), alam, amu, r, w
    integer :: ig, jg, a, ierr
    alam = young*pnu/((1.0_dp + pnu)*(1.0_dp - 2.0_dp*pnu))
    amu = young/(2.0_dp*(1.0_dp + pnu))
    d = 0.0_dp
    d([1,2,4],[1,2,4]) = alam
    d(1,1) = alam + 2.0_dp*amu
    d(2,2) = alam + 2.0_dp*amu
    d(4,4) = alam + 2.0_dp*amu
    d(3,3) = amu
    klin = 0.0_dp
    call gauss1(2, xg, wg, ierr)
    do ig = 1, 2
      do jg = 1, 2
        call shp4q(xg(ig), xg(jg), sn, dnxi, d2nxi)
        call jac4q(xe0, dnxi, d2nxi, dnx, d2nx, detj, ierr)
        r = dot_product(sn, xe0(2,:))
        b = 0.0_dp
        do a = 1, 4
          b(1,2*a-1) = dnx(1,a)
          b(2,2*a) = dnx(2,a)
          b(3,2*a-1) = dnx(2,a)
          b(3,2*a) = dnx(1,a)
          if (iaxi == 1) b(4,2*a) = sn(a)/r
        end do
        w = wg(ig)*wg(jg)*detj
        if (iaxi == 1) w = w*r
        klin = klin + w*matmul(transpose(b), matmul(d, b))
      end do
    end do
  end subroutine linear_stiffness

end program test_sol4q_smallstrain
