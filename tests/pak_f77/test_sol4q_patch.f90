!> Test: large-deformation patch test of SOL4Q on a patch of 4 distorted quads (9 nodes, one
!> interior node). A homogeneous deformation is imposed on every node: plane strain
!> F = R(60 deg) [1.5 0.5; 0 0.9] (stretch, shear and rotation; J = 1.35) with the velocity
!> gradient Fdot = [0.2 -0.3; 0.1 0.4]; axisymmetric F = diag(1.5, 0.8, 0.8) in (x, r, theta)
!> (u_x = 0.5 X, u_r = -0.2 R) with Fdot = diag(0.3, -0.2, -0.2). Every material x formulation.
!> Checks (reference: a homogeneous stress is in equilibrium, so the assembled internal force on
!> the interior node vanishes; the Cauchy stress follows from the material law):
!>   |sum_e FINT at the interior node| <= 1e-10 max|FINT|,
!>   max|SIG - sigma_exact| <= 1e-10 max|sigma_exact| in every element (SOL4ST), and det F = J,
!> sigma_exact computed here independently of the kernel:
!>   SVK:  sigma = F (lambda tr E I + 2 mu E) F^T / J;
!>   NH:   sigma = mu J^(-5/3) dev(F F^T) + kappa (J - 1) I;
!>   KV:   + 2 eta dev(sym(Fdot F^-1));   incompressible: the lambda/kappa term -> PE I.
program test_sol4q_patch
  use pakf77_test_kit
  implicit none
  real(dp), parameter :: tol_force = 1.0e-10_dp, tol_stress = 1.0e-10_dp
  real(dp), parameter :: young = 2.0e3_dp, nu_c = 0.45_dp, eta = 40.0_dp, rho0 = 1.0e3_dp
  real(dp), parameter :: pe = -250.0_dp
  real(dp), parameter :: pi = 3.14159265358979324_dp
  ! patch nodes (distorted, all with y >= 0.5) and element connectivity (counter-clockwise)
  real(dp), parameter :: xn(2,9) = reshape([0.0_dp, 0.5_dp,  0.9_dp, 0.5_dp,  2.0_dp, 0.5_dp, &
    0.0_dp, 1.6_dp,  1.15_dp, 1.3_dp,  2.0_dp, 1.4_dp,  0.0_dp, 2.5_dp,  1.2_dp, 2.5_dp, &
    2.0_dp, 2.5_dp], [2,9])
  integer, parameter :: conn(4,4) = reshape([1,2,5,4, 2,3,6,5, 4,5,8,7, 5,6,9,8], [4,4])
  integer, parameter :: interior = 5
  real(dp) :: f3(3,3), fd3(3,3), rot(2,2), c, s
  integer :: imat, iaxi, iform, nfail

  nfail = 0
  write(*,'(a)') 'SOL4Q patch test: 4 distorted quads, homogeneous F imposed on all 9 nodes'
  do iaxi = 0, 1
    f3 = 0.0_dp
    fd3 = 0.0_dp
    if (iaxi == 0) then
      c = cos(60.0_dp*pi/180.0_dp)
      s = sin(60.0_dp*pi/180.0_dp)
      rot = reshape([c, s, -s, c], [2,2])
      f3(1:2,1:2) = matmul(rot, reshape([1.5_dp, 0.0_dp, 0.5_dp, 0.9_dp], [2,2]))
      f3(3,3) = 1.0_dp
      fd3(1:2,1:2) = reshape([0.2_dp, 0.1_dp, -0.3_dp, 0.4_dp], [2,2])
      write(*,'(a)') 'plane strain, F = R(60 deg) [1.5 0.5; 0 0.9]'
    else
      f3 = reshape([1.5_dp, 0.0_dp, 0.0_dp, 0.0_dp, 0.8_dp, 0.0_dp, 0.0_dp, 0.0_dp, 0.8_dp], [3,3])
      fd3 = reshape([0.3_dp, 0.0_dp, 0.0_dp, 0.0_dp, -0.2_dp, 0.0_dp, 0.0_dp, 0.0_dp, -0.2_dp], [3,3])
      write(*,'(a)') 'axisymmetric, F = diag(1.5, 0.8, 0.8) in (x, r, theta)'
    end if
    do imat = 1, 3
      do iform = 0, 2
        call run_patch(imat, iaxi, iform, f3, fd3, nfail)
      end do
    end do
  end do
  call finish_checks(nfail)

contains

  !> Assemble the patch for one material/formulation and check the interior force and stresses.
  subroutine run_patch(imat, iaxi, iform, f3, fd3, nfail)
    integer, intent(in) :: imat, iaxi, iform    !< material, geometry, formulation
    real(dp), intent(in) :: f3(3,3), fd3(3,3)   !< imposed F [-] and its rate [1/s]
    integer, intent(inout) :: nfail             !< failure counter
    real(dp) :: prm(nprm), xe0(2,4), ue(2,4), ve(2,4), fint(8), sku(8,8), skv(8,8), sm(8,8)
    real(dp) :: fb(8), gvol(8), cvol, sig(4), detf, sex(4), fnode(2), fmax, serr, jerr
    integer :: iopt(nopt), e, a, ierr
    character(len=72) :: label
    prm = 0.0_dp
    prm(1:4) = [rho0, young, merge(0.5_dp, nu_c, iform == 2), eta]
    iopt = 0
    iopt(1:3) = [imat, iaxi, iform]
    call exact_cauchy(imat, iform, prm, f3, fd3, sex)
    fnode = 0.0_dp
    fmax = 0.0_dp
    serr = 0.0_dp
    jerr = 0.0_dp
    do e = 1, 4
      do a = 1, 4
        xe0(:,a) = xn(:,conn(a,e))
        ue(:,a) = matmul(f3(1:2,1:2), xe0(:,a)) - xe0(:,a)
        ve(:,a) = matmul(fd3(1:2,1:2), xe0(:,a))
      end do
      call sol4q(xe0, ue, ve, pe, prm, iopt, fint, sku, skv, sm, fb, gvol, cvol, ierr)
      call sol4st(xe0, ue, ve, pe, prm, iopt, sig, detf, ierr)
      if (ierr /= 0) then
        write(*,'(a,i2)') 'FAIL: IERR ', ierr
        nfail = nfail + 1
        return
      end if
      fmax = max(fmax, maxval(abs(fint)))
      do a = 1, 4
        if (conn(a,e) == interior) fnode = fnode + fint(2*a-1:2*a)
      end do
      serr = max(serr, maxval(abs(sig - sex)))
      jerr = max(jerr, abs(detf - det3(f3)))
    end do
    write(label,'(a,i1,a,i1,a,i1,a)') 'mat ', imat, ' axi ', iaxi, ' form ', iform, ':'
    write(*,'(2x,a,a,4es11.3)') trim(label), ' exact sigma (xx yy xy zz) [Pa]', sex
    call check_le(trim(label)//' |interior-node force|/max|FINT| (ref 0)', &
      maxval(abs(fnode))/fmax, tol_force, nfail)
    call check_le(trim(label)//' max|sigma - exact|/max|exact|', serr/maxval(abs(sex)), &
      tol_stress, nfail)
    call check_le(trim(label)//' |det F - J|', jerr, tol_stress, nfail)
  end subroutine run_patch

  !> Exact Cauchy stress (xx, yy, xy, zz) of a homogeneous state, from the material formulas.
  subroutine exact_cauchy(imat, iform, prm, f, fd, sex)
    integer, intent(in) :: imat, iform        !< material, formulation
    real(dp), intent(in) :: prm(8)            !< material parameters (SOL4Q layout)
    real(dp), intent(in) :: f(3,3), fd(3,3)   !< F [-], Fdot [1/s]
    real(dp), intent(out) :: sex(4)           !< exact Cauchy stress [Pa]
    real(dp) :: sg(3,3), ee(3,3), ss(3,3), b(3,3), d(3,3), eye(3,3), amu, alam, akap, aj
    integer :: i
    eye = 0.0_dp
    do i = 1, 3
      eye(i,i) = 1.0_dp
    end do
    amu = prm(2)/(2.0_dp*(1.0_dp + prm(3)))
    aj = det3(f)
    if (imat == 1) then
      alam = 0.0_dp
      if (iform /= 2) alam = prm(2)*prm(3)/((1.0_dp + prm(3))*(1.0_dp - 2.0_dp*prm(3)))
      ee = 0.5_dp*(matmul(transpose(f), f) - eye)
      ss = alam*trace3(ee)*eye + 2.0_dp*amu*ee
      sg = matmul(f, matmul(ss, transpose(f)))/aj
    else
      akap = 0.0_dp
      if (iform /= 2) akap = prm(2)/(3.0_dp*(1.0_dp - 2.0_dp*prm(3)))
      b = matmul(f, transpose(f))
      sg = amu*aj**(-5.0_dp/3.0_dp)*(b - trace3(b)/3.0_dp*eye) + akap*(aj - 1.0_dp)*eye
    end if
    if (iform == 2) sg = sg + pe*eye
    if (imat == 3) then
      d = matmul(fd, inv3(f))
      d = 0.5_dp*(d + transpose(d))
      sg = sg + 2.0_dp*prm(4)*(d - trace3(d)/3.0_dp*eye)
    end if
    sex = [sg(1,1), sg(2,2), sg(1,2), sg(3,3)]
  end subroutine exact_cauchy

  !> Trace of a 3x3 matrix.
  real(dp) function trace3(a)
    real(dp), intent(in) :: a(3,3)   !< matrix
    trace3 = a(1,1) + a(2,2) + a(3,3)
  end function trace3

  !> Determinant of a 3x3 matrix.
  real(dp) function det3(a)
    real(dp), intent(in) :: a(3,3)   !< matrix
    det3 = a(1,1)*(a(2,2)*a(3,3) - a(2,3)*a(3,2)) - a(1,2)*(a(2,1)*a(3,3) - a(2,3)*a(3,1)) &
         + a(1,3)*(a(2,1)*a(3,2) - a(2,2)*a(3,1))
  end function det3

  !> Inverse of a block-diagonal 3x3 matrix (2x2 in-plane block, (3,3) entry).
  function inv3(a) result(ai)
    real(dp), intent(in) :: a(3,3)   !< matrix with a(1:2,3) = a(3,1:2) = 0
    real(dp) :: ai(3,3)
    real(dp) :: d2
    d2 = a(1,1)*a(2,2) - a(1,2)*a(2,1)
    ai = 0.0_dp
    ai(1,1) = a(2,2)/d2
    ai(2,2) = a(1,1)/d2
    ai(1,2) = -a(1,2)/d2
    ai(2,1) = -a(2,1)/d2
    ai(3,3) = 1.0_dp/a(3,3)
  end function inv3

end program test_sol4q_patch
