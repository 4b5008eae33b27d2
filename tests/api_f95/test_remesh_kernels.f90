!> Purpose: the F77 kernels that carry a solid's deformation onto a new mesh (pak_f77/solid:
!> SOL4GX, SOL4BX with SOLFRX, SOL4VX, SOLCGB; SOLISF, SOLISE, SOLBER, SOLVSQ), called through
!> their explicit interfaces (solver/pak_kernels). Element: a distorted quad of about 1 um.
!> References and tolerances (relative to the quantity's size; rounding ~1e-16 expected):
!>  1. SOL4GX: the weights sum to the area (plane) and to int y dA (axisymmetric, per radian),
!>     and the weighted mean of the points is the polygon's centroid (2x2 Gauss is exact for
!>     these bilinear and biquadratic integrands): 1e-13;
!>  2. SOL4BX, homogeneous map x = A X + c (plane; axisymmetric with A(2,1) = 0 and the hoop
!>     stretch A(2,2)) and a uniform V0: b = F V0 V0^T F^T with F = A (hoop A(2,2)) at interior
!>     and extrapolated points, rdet = |det A det V0| (in-plane blocks): 1e-13;
!>  3. SOL4BX, no motion, V0 at the Gauss points sampled from a field linear in (xi, eta): b =
!>     V0(xi, eta)^2 at any point (bilinear interpolation is exact for linear fields): 1e-13;
!>  4. SOLISE: 0 for a pure volume change b = s I; tr b_iso - 3 of an isochoric uniaxial stretch
!>     l: l^2 + 2/l - 3 (axisymmetric, b = diag(l^2, 1/l, 1/l)), l^2 + 1/l^2 - 2 (plane strain,
!>     b = diag(l^2, 1/l^2, 1)); and SOLISF: det(c b) = 1 (axisymmetric), det(c b_2D) = 1: 1e-13;
!>  5. SOLBER (target 1.2 times b's isochoric strain; plane strain with b33 = 1, as the solid
!>     has it): the isochoric strain of the result equals the target, its det and its principal
!>     directions (b bnew = bnew b) are those of b: 1e-12; a target below b's strain leaves b
!>     unchanged exactly;
!>  6. SOLVSQ: V V = b (compressible); det V = 1 and V V = c^2 b (incompressible): 1e-13.
program test_remesh_kernels
  use pakfsi_kinds, only: dp
  use api_test_kit, only: check_report, finish_checks
  use pakf77_test_kit, only: quad_area_moment
  use pak_kernels, only: sol4gx, sol4bx, solisf, solise, solber, solvsq
  implicit none
  real(dp), parameter :: tol = 1.0e-13_dp, tol_ber = 1.0e-12_dp
  !> A distorted counter-clockwise quad off the axis [m].
  real(dp), parameter :: xe0(2, 4) = reshape([1.0e-6_dp, 0.5e-6_dp, 2.1e-6_dp, 0.6e-6_dp, &
       2.3e-6_dp, 1.7e-6_dp, 0.9e-6_dp, 1.4e-6_dp], [2, 4])
  integer :: nfail
  nfail = 0
  call check_gauss_points(nfail)
  call check_homogeneous(nfail)
  call check_interpolation(nfail)
  call check_isochoric(nfail)
  call check_energy_restored(nfail)
  call check_square_root(nfail)
  call finish_checks('test_remesh_kernels', nfail)

contains

  !> Check 1.
  subroutine check_gauss_points(nfail)
    integer, intent(inout) :: nfail  !< failed checks
    real(dp) :: xgp(2, 4), wgp(4), area, moments(2), moment, cx(2)
    integer :: ierr
    call quad_area_moment(xe0, area, moments)
    moment = moments(2)
    cx = moments / area
    call sol4gx(xe0, 0, xgp, wgp, ierr)
    call check_report('1. SOL4GX plane: sum of weights = area', abs(sum(wgp) / area - 1.0_dp) + &
         ierr, tol, nfail)
    call check_report('1. SOL4GX plane: weighted mean point = centroid', &
         maxval(abs(matmul(xgp, wgp) / sum(wgp) - cx)) / maxval(abs(cx)), tol, nfail)
    call sol4gx(xe0, 1, xgp, wgp, ierr)
    call check_report('1. SOL4GX axisymmetric: sum of weights = int y dA', &
         abs(sum(wgp) / moment - 1.0_dp) + ierr, tol, nfail)
  end subroutine check_gauss_points

  !> Check 2.
  subroutine check_homogeneous(nfail)
    integer, intent(inout) :: nfail  !< failed checks
    real(dp) :: amap(2, 2), xe(2, 4), vre(3, 3, 4), v0(3, 3), f(3, 3), b(3, 3), b_ref(3, 3)
    real(dp) :: rdet, err_b, err_d, xi(2, 3)
    integer :: iaxi, ierr, k, g
    xi = reshape([0.3_dp, -0.7_dp, -1.2_dp, 1.1_dp, 0.0_dp, 0.0_dp], [2, 3])
    v0 = 0.0_dp
    v0(1:2, 1:2) = reshape([1.2_dp, 0.15_dp, 0.15_dp, 0.9_dp], [2, 2])
    v0(3, 3) = 1.05_dp
    do g = 1, 4
       vre(:, :, g) = v0
    end do
    do iaxi = 0, 1
       amap = reshape([1.3_dp, -0.2_dp, 0.4_dp, 0.8_dp], [2, 2])
       if (iaxi == 1) amap(2, 1) = 0.0_dp
       xe = matmul(amap, xe0)
       xe(1, :) = xe(1, :) + 3.0e-6_dp
       if (iaxi == 0) xe(2, :) = xe(2, :) - 1.0e-6_dp
       f = 0.0_dp
       f(1:2, 1:2) = amap
       f(3, 3) = merge(amap(2, 2), 1.0_dp, iaxi == 1)
       b_ref = matmul(matmul(f, v0), transpose(matmul(f, v0)))
       err_b = 0.0_dp
       err_d = 0.0_dp
       do k = 1, 3
          call sol4bx(xe0, xe, vre, xi(1, k), xi(2, k), iaxi, b, rdet, ierr)
          err_b = max(err_b, maxval(abs(b - b_ref)) / maxval(abs(b_ref)) + ierr)
          err_d = max(err_d, abs(rdet / abs((amap(1, 1) * amap(2, 2) - amap(1, 2) * amap(2, 1)) * &
               (v0(1, 1) * v0(2, 2) - v0(1, 2) * v0(2, 1))) - 1.0_dp))
       end do
       call check_report('2. SOL4BX homogeneous map, iaxi '//achar(48 + iaxi)//': b = F V0 V0^T F^T', &
            err_b, tol, nfail)
       call check_report('2. SOL4BX homogeneous map, iaxi '//achar(48 + iaxi)//': rdet', err_d, &
            tol, nfail)
    end do
  end subroutine check_homogeneous

  !> Check 3.
  subroutine check_interpolation(nfail)
    integer, intent(inout) :: nfail  !< failed checks
    real(dp), parameter :: g = 0.577350269189625764509148780502_dp  ! 1/sqrt(3), the 2x2 rule
    real(dp) :: vre(3, 3, 4), b(3, 3), v(3, 3), rdet, err, pts(2, 3)
    integer :: ig, jg, k, ierr
    pts = reshape([0.2_dp, 0.9_dp, -1.0_dp, -1.0_dp, 0.6_dp, -0.3_dp], [2, 3])
    do ig = 1, 2
       do jg = 1, 2
          vre(:, :, 2 * (ig - 1) + jg) = linear_stretch(merge(-g, g, ig == 1), merge(-g, g, jg == 1))
       end do
    end do
    err = 0.0_dp
    do k = 1, 3
       call sol4bx(xe0, xe0, vre, pts(1, k), pts(2, k), 1, b, rdet, ierr)
       v = linear_stretch(pts(1, k), pts(2, k))
       err = max(err, maxval(abs(b - matmul(v, v))) / maxval(abs(matmul(v, v))) + ierr)
    end do
    call check_report('3. SOL4BX no motion: V0 of a linear field interpolated exactly', err, &
         1.0e-13_dp, nfail)
  end subroutine check_interpolation

  !> A symmetric stretch linear in the reference coordinates [-].
  pure function linear_stretch(xi, eta) result(v)
    real(dp), intent(in) :: xi, eta  !< reference coordinates [-]
    real(dp) :: v(3, 3)
    v = 0.0_dp
    v(1, 1) = 1.1_dp + 0.1_dp * xi
    v(2, 2) = 0.95_dp - 0.05_dp * eta
    v(1, 2) = 0.02_dp * (xi + eta)
    v(2, 1) = v(1, 2)
    v(3, 3) = 1.0_dp + 0.04_dp * eta
  end function linear_stretch

  !> Check 4.
  subroutine check_isochoric(nfail)
    integer, intent(inout) :: nfail  !< failed checks
    real(dp), parameter :: l = 1.7_dp
    real(dp) :: b(3, 3), s, c, err
    b = diag3(2.3_dp, 2.3_dp, 2.3_dp)
    call solise(b, 1, s)
    err = abs(s)
    b(3, 3) = 1.0_dp
    call solise(b, 0, s)
    err = max(err, abs(s))
    call check_report('4. SOLISE: pure volume change has no isochoric strain', err, tol, nfail)
    call solise(diag3(l**2, 1.0_dp / l, 1.0_dp / l), 1, s)
    err = abs(s / (l**2 + 2.0_dp / l - 3.0_dp) - 1.0_dp)
    call solise(diag3(l**2, 1.0_dp / l**2, 1.0_dp), 0, s)
    err = max(err, abs(s / (l**2 + 1.0_dp / l**2 - 2.0_dp) - 1.0_dp))
    call check_report('4. SOLISE: isochoric uniaxial stretch, closed form', err, tol, nfail)
    b = sample_b()
    call solisf(b, sqrt(b(1, 1) * b(2, 2) - b(1, 2)**2), 1, c)
    err = abs(c**3 * det2(b) * b(3, 3) - 1.0_dp)
    call solisf(b, sqrt(b(1, 1) * b(2, 2) - b(1, 2)**2), 0, c)
    err = max(err, abs(c**2 * det2(b) - 1.0_dp))
    call check_report('4. SOLISF: det of the scaled b is 1', err, tol, nfail)
  end subroutine check_isochoric

  !> Check 5.
  subroutine check_energy_restored(nfail)
    integer, intent(inout) :: nfail  !< failed checks
    real(dp) :: b(3, 3), bnew(3, 3), s0, s1, comm(3, 3), err_s, err_d, err_c
    integer :: iaxi
    logical :: same
    b = sample_b()
    err_s = 0.0_dp
    err_d = 0.0_dp
    err_c = 0.0_dp
    same = .true.
    do iaxi = 0, 1
       if (iaxi == 0) b(3, 3) = 1.0_dp  ! plane strain: no out-of-plane stretch
       if (iaxi == 1) b = sample_b()
       call solise(b, iaxi, s0)
       call solber(b, 1.2_dp * s0, iaxi, bnew)
       call solise(bnew, iaxi, s1)
       err_s = max(err_s, abs(s1 / (1.2_dp * s0) - 1.0_dp))
       if (iaxi == 1) then
          err_d = max(err_d, abs(det2(bnew) * bnew(3, 3) / (det2(b) * b(3, 3)) - 1.0_dp))
       else
          err_d = max(err_d, abs(det2(bnew) / det2(b) - 1.0_dp) + abs(bnew(3, 3) - b(3, 3)))
       end if
       comm = matmul(b, bnew) - matmul(bnew, b)
       err_c = max(err_c, maxval(abs(comm)) / maxval(abs(matmul(b, bnew))))
       call solber(b, 0.9_dp * s0, iaxi, bnew)
       same = same .and. all(bnew == b)
    end do
    call check_report('5. SOLBER: isochoric strain = target', err_s, tol_ber, nfail)
    call check_report('5. SOLBER: volumetric part kept (det)', err_d, tol_ber, nfail)
    call check_report('5. SOLBER: principal directions kept (b bnew = bnew b)', err_c, tol_ber, &
         nfail)
    call check_report('5. SOLBER: target already met, b unchanged', merge(0.0_dp, 1.0_dp, same), &
         0.0_dp, nfail)
  end subroutine check_energy_restored

  !> Check 6.
  subroutine check_square_root(nfail)
    integer, intent(inout) :: nfail  !< failed checks
    real(dp) :: b(3, 3), v(3, 3), c, rdet, err, err_det
    integer :: iaxi
    b = sample_b()
    rdet = sqrt(det2(b))
    call solvsq(b, rdet, 0, 1, v, c)
    call check_report('6. SOLVSQ compressible: V V = b', maxval(abs(matmul(v, v) - b)) / &
         maxval(abs(b)) + abs(c - 1.0_dp), tol, nfail)
    err = 0.0_dp
    err_det = 0.0_dp
    do iaxi = 0, 1
       call solvsq(b, rdet, 1, iaxi, v, c)
       if (iaxi == 1) then
          err_det = max(err_det, abs(det2(v) * v(3, 3) - 1.0_dp))
          err = max(err, maxval(abs(matmul(v, v) - c**2 * b)) / maxval(abs(c**2 * b)))
       else
          err_det = max(err_det, abs(det2(v) - 1.0_dp) + abs(v(3, 3) - sqrt(b(3, 3))))
          err = max(err, maxval(abs(matmul(v(1:2, 1:2), v(1:2, 1:2)) - c**2 * b(1:2, 1:2))) / &
               maxval(abs(c**2 * b(1:2, 1:2))))
       end if
    end do
    call check_report('6. SOLVSQ incompressible: det V = 1', err_det, tol, nfail)
    call check_report('6. SOLVSQ incompressible: V V = c^2 b', err, tol, nfail)
  end subroutine check_square_root

  !> A sheared, stretched left Cauchy-Green tensor (det of the in-plane block 1.9) [-].
  pure function sample_b() result(b)
    real(dp) :: b(3, 3)
    b = diag3(2.1_dp, 1.0_dp, 0.8_dp)
    b(1, 2) = 0.5_dp
    b(2, 1) = 0.5_dp
  end function sample_b

  pure function diag3(a, b, c) result(d)
    real(dp), intent(in) :: a, b, c  !< the diagonal [-]
    real(dp) :: d(3, 3)
    d = 0.0_dp
    d(1, 1) = a
    d(2, 2) = b
    d(3, 3) = c
  end function diag3

  !> Determinant of the in-plane block [-].
  pure real(dp) function det2(a)
    real(dp), intent(in) :: a(3, 3)  !< the tensor
    det2 = a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1)
  end function det2
end program test_remesh_kernels
