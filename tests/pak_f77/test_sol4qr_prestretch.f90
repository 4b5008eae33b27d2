!> Test: SOL4QR / SOL4SR, the solid quad on a pre-stretched reference (stretch V0 per Gauss point,
!> total gradient F = F_r V0). References and pass criteria:
!> 1 identity stretches: SOL4QR = SOL4Q and SOL4SR = SOL4ST exactly (every output, 3 materials x
!>   2 geometries x 3 formulations, distorted quad, strong non-homogeneous u and v, and an error
!>   case); pass: zero differing entries.
!> 2 invariance under the choice of reference: element A (reference XA, displacement UA) and
!>   element B with reference XB = F1 XA + c, V0 = sqrt(F1 F1^T) (hoop: the hoop stretch of F1),
!>   UB = XA + UA - XB (same current nodes), VB = VA: every output of B equals that of A (stress
!>   of SOL4SR too); plane strain with a rotating F1, axisymmetric with an axis-preserving F1
!>   (x' = a x + b y + c, y' = d y: hoop stretch d). Pass: max|B - A| <= 1e-10 max|A| per output
!>   (CVOL: relative to the reference volume): A and B are the same sums in different rounding,
!>   through F1^-1 in the gradients of B and the square root in V0, ~1e-15 expected.
!> 3 SKU = dFINT/dUE, SKV = dFINT/dVE, GVOL = dCVOL/dUE = dFINT/dPE of SOL4QR with a different
!>   V0 (J0 /= 1) at each Gauss point vs central differences; pass: max|K - K_fd| <= 1e-6 max|K|
!>   (step 1e-6 relative: truncation ~1e-12, rounding ~1e-10; the tolerance of
!>   test_sol4q_tangent); and the element mass sum(SM) = 2 rho0 int dV_r/J0 to 1e-13 relative.
!> 4 bad stretch at one Gauss point (not symmetric, not positive definite, non-zero (1,3) or
!>   (3,2), hoop <= 0): IERR = 3 and all outputs zero, SOL4QR and SOL4SR.
program test_sol4qr_prestretch
  use pakf77_test_kit
  implicit none
  !> All outputs of one SOL4Q(R) call plus the SOL4ST/SR stress, in one record.
  type :: elem_out
    real(dp) :: fint(8), sku(8,8), skv(8,8), sm(8,8), fb(8), gvol(8), cvol, sig(4), detf
    integer :: ierr, ierr2
  end type elem_out
  real(dp), parameter :: tol_inv = 1.0e-10_dp     ! check 2, relative to max|A|
  real(dp), parameter :: tol_fd = 1.0e-6_dp       ! check 3, relative to max|K|
  real(dp), parameter :: tol_mass = 1.0e-13_dp    ! check 3, element mass, relative
  real(dp), parameter :: rel_step = 1.0e-6_dp     ! FD step relative to the entry size
  real(dp), parameter :: vel_step = 1.0e-2_dp     ! FD step in VE (FINT is linear in VE)
  real(dp), parameter :: young = 1.0e3_dp, eta = 50.0_dp, rho0 = 1.0e3_dp, pe = 300.0_dp
  integer :: nfail

  nfail = 0
  call check_identity(nfail)
  call check_invariance(nfail)
  call check_fd(nfail)
  call check_bad(nfail)
  call finish_checks(nfail)

contains

  !> Material parameters and options of one combination (nu 0.5 for the incompressible one).
  subroutine combination(imat, iaxi, iform, pnu, prm, iopt)
    integer, intent(in) :: imat, iaxi, iform     !< material, geometry, formulation
    real(dp), intent(in) :: pnu                  !< nu of the compressible formulations [-]
    real(dp), intent(out) :: prm(8)              !< SOL4Q parameters
    integer, intent(out) :: iopt(8)              !< SOL4Q options
    prm = 0.0_dp
    prm(1:6) = [rho0, young, merge(0.5_dp, pnu, iform == 2), eta, 0.3_dp, -9.81_dp]
    iopt = 0
    iopt(1:3) = [imat, iaxi, iform]
  end subroutine combination

  !> SOL4Q + SOL4ST (vre absent) or SOL4QR + SOL4SR (vre present) into one record.
  subroutine run_elem(xe0, ue, ve, p, prm, iopt, o, vre)
    real(dp), intent(in) :: xe0(2,4), ue(2,4), ve(2,4), p, prm(8)   !< element inputs
    integer, intent(in) :: iopt(8)                     !< options
    type(elem_out), intent(out) :: o                   !< outputs
    real(dp), intent(in), optional :: vre(3,3,4)       !< reference stretches [-]
    if (present(vre)) then
      call sol4qr(xe0, ue, ve, p, prm, iopt, vre, o%fint, o%sku, o%skv, o%sm, o%fb, o%gvol, &
                  o%cvol, o%ierr)
      call sol4sr(xe0, ue, ve, p, prm, iopt, vre, o%sig, o%detf, o%ierr2)
    else
      call sol4q(xe0, ue, ve, p, prm, iopt, o%fint, o%sku, o%skv, o%sm, o%fb, o%gvol, o%cvol, &
                 o%ierr)
      call sol4st(xe0, ue, ve, p, prm, iopt, o%sig, o%detf, o%ierr2)
    end if
  end subroutine run_elem

  !> Number of entries in which two records differ (== comparison; IERR included).
  integer function ndiff(a, b)
    type(elem_out), intent(in) :: a, b   !< the two records
    ndiff = count(a%fint /= b%fint) + count(a%sku /= b%sku) + count(a%skv /= b%skv) &
          + count(a%sm /= b%sm) + count(a%fb /= b%fb) + count(a%gvol /= b%gvol) &
          + count(a%sig /= b%sig) + merge(1, 0, a%cvol /= b%cvol) + merge(1, 0, a%detf /= b%detf) &
          + merge(1, 0, a%ierr /= b%ierr) + merge(1, 0, a%ierr2 /= b%ierr2)
  end function ndiff

  !> Check 1: identity stretches reproduce SOL4Q and SOL4ST exactly.
  subroutine check_identity(nfail)
    integer, intent(inout) :: nfail      !< failure counter
    real(dp), parameter :: nus(2) = [0.3_dp, 0.49_dp]
    real(dp) :: xe0(2,4), ue(2,4), ve(2,4), vre(3,3,4), prm(8), ufold(2,4)
    type(elem_out) :: oq, oqr
    integer :: iopt(8), imat, iaxi, iform, inu, nd, ncomb, nval, a
    character(len=100) :: what
    write(*,'(a)') 'check 1: SOL4QR/SOL4SR with V0 = I vs SOL4Q/SOL4ST, exact equality'
    call distorted_quad(xe0)
    call strong_state(xe0, ue, ve)
    call identity_stretch(vre)
    nd = 0
    ncomb = 0
    nval = 0
    do imat = 1, 3
    do iaxi = 0, 1
    do iform = 0, 2
    do inu = 1, 2
      if (iform == 2 .and. inu == 2) cycle
      call combination(imat, iaxi, iform, nus(inu), prm, iopt)
      call run_elem(xe0, ue, ve, pe, prm, iopt, oq)
      call run_elem(xe0, ue, ve, pe, prm, iopt, oqr, vre)
      if (oq%ierr /= 0 .or. oq%ierr2 /= 0) then
        write(*,'(a,3i2,a,2i3)') 'FAIL: SOL4Q/SOL4ST IERR for mat/axi/form', imat, iaxi, iform, &
          ':', oq%ierr, oq%ierr2
        nfail = nfail + 1
      end if
      nd = nd + ndiff(oq, oqr)
      ncomb = ncomb + 1
      nval = nval + 8 + 3*64 + 8 + 8 + 1 + 4 + 1
    end do
    end do
    end do
    end do
    ! an error case must agree too: the element folded (det F < 0)
    do a = 1, 4
      ufold(:,a) = [0.0_dp, -2.0_dp*xe0(2,a) + 3.0_dp]
    end do
    call combination(3, 1, 2, 0.3_dp, prm, iopt)
    call run_elem(xe0, ufold, ve, pe, prm, iopt, oq)
    call run_elem(xe0, ufold, ve, pe, prm, iopt, oqr, vre)
    nd = nd + ndiff(oq, oqr)
    write(what,'(a,i3,a,i6,a)') 'differing entries in', ncomb + 1, ' combinations (', nval, &
      ' values + error case), reference 0'
    call check_le(trim(what), real(nd, dp), 0.0_dp, nfail)
  end subroutine check_identity

  !> Symmetric square root of a 2x2 symmetric positive definite matrix:
  !> sqrt(M) = (M + s I)/t, s = sqrt(det M), t = sqrt(tr M + 2 s).
  function sqrt2(m) result(v)
    real(dp), intent(in) :: m(2,2)       !< SPD matrix
    real(dp) :: v(2,2), s, t
    s = sqrt(m(1,1)*m(2,2) - m(1,2)*m(2,1))
    t = sqrt(m(1,1) + m(2,2) + 2.0_dp*s)
    v = m/t
    v(1,1) = v(1,1) + s/t
    v(2,2) = v(2,2) + s/t
    v(1,2) = 0.5_dp*(v(1,2) + v(2,1))
    v(2,1) = v(1,2)
  end function sqrt2

  !> Check 2: element B on the image XB = F1 XA + c with V0 = sqrt(F1 F1^T) equals element A.
  subroutine check_invariance(nfail)
    integer, intent(inout) :: nfail      !< failure counter
    real(dp) :: xa(2,4), ua(2,4), va(2,4), xb(2,4), ub(2,4), vre(3,3,4), prm(8), f1(2,2)
    real(dp) :: shift(2), hoop, v2(2,2), vol0, vol, worst, rot(2,2)
    type(elem_out) :: oa, ob
    integer :: iopt(8), imat, iaxi, iform, a, g, ierr
    character(len=100) :: what
    write(*,'(a)') 'check 2: element on XB = F1 XA + c with V0 = sqrt(F1 F1^T), same current ' &
      // 'nodes, vs element on XA'
    write(*,'(a,es8.1,a)') '  pass: max|B - A| <= ', tol_inv, ' max|A| per output (CVOL: ' &
      // 'relative to int dV0)'
    call distorted_quad(xa)
    worst = 0.0_dp
    do iaxi = 0, 1
      if (iaxi == 0) then
        ! plane strain: rotation 35 deg times a stretch with shear; no out-of-plane stretch
        rot = rotation(35.0_dp)
        f1 = matmul(rot, reshape([1.3_dp, 0.1_dp, 0.2_dp, 0.8_dp], [2,2]))
        shift = [0.7_dp, -0.4_dp]
        hoop = 1.0_dp
      else
        ! axisymmetric: the axis (y = 0) must stay the axis: x' = a x + b y + c, y' = d y;
        ! homogeneous in the meridian plane, hoop stretch y'/y = d
        f1 = reshape([1.25_dp, 0.0_dp, 0.3_dp, 0.85_dp], [2,2])
        shift = [0.6_dp, 0.0_dp]
        hoop = f1(2,2)
      end if
      v2 = sqrt2(matmul(f1, transpose(f1)))
      vre = 0.0_dp
      do g = 1, 4
        vre(1:2,1:2,g) = v2
        vre(3,3,g) = hoop
      end do
      do a = 1, 4
        xb(:,a) = matmul(f1, xa(:,a)) + shift
        ! non-homogeneous motion of A (moderate, stays valid in axisymmetry)
        ua(1,a) = 0.2_dp*xa(1,a) + 0.3_dp*xa(2,a) + 0.1_dp*xa(1,a)*xa(2,a) - 0.1_dp
        ua(2,a) = -0.15_dp*xa(1,a) + 0.25_dp*xa(2,a) - 0.05_dp*xa(2,a)**2 + 0.05_dp*a
        va(1,a) = 0.4_dp + 0.3_dp*xa(1,a) - 0.5_dp*xa(2,a)**2
        va(2,a) = -0.2_dp + 0.6_dp*xa(1,a)*xa(2,a) + 0.1_dp*a
        ub(:,a) = xa(:,a) + ua(:,a) - xb(:,a)
      end do
      call sol4vl(xa, ua, iaxi, vol0, vol, ierr)
      write(*,'(a,i1,a,4f8.4,a,3f9.5)') '  axi ', iaxi, ': F1 =', f1, ', V0 (11 12 22) =', &
        v2(1,1), v2(1,2), v2(2,2)
      do imat = 1, 3
      do iform = 0, 2
        call combination(imat, iaxi, iform, 0.3_dp, prm, iopt)
        call run_elem(xa, ua, va, pe, prm, iopt, oa)
        call run_elem(xb, ub, va, pe, prm, iopt, ob, vre)
        write(what,'(a,i1,a,i1,a,i1)') 'B = A: mat ', imat, ' axi ', iaxi, ' form ', iform
        call compare(trim(what), oa, ob, vol0, nfail, worst)
      end do
      end do
    end do
    write(*,'(a,es10.3)') '  check 2 worst relative difference ', worst
  end subroutine check_invariance

  !> Compare two records output by output (relative to the largest entry of A's output).
  subroutine compare(what, oa, ob, vol0, nfail, worst)
    character(len=*), intent(in) :: what      !< case name
    type(elem_out), intent(in) :: oa, ob      !< reference (A) and tested (B) outputs
    real(dp), intent(in) :: vol0              !< reference volume of A (scale of CVOL) [m^2; m^3]
    integer, intent(inout) :: nfail           !< failure counter
    real(dp), intent(inout) :: worst          !< worst relative difference so far
    real(dp) :: e(9), emax
    e(1) = rel(oa%fint, ob%fint)
    e(2) = rel(reshape(oa%sku, [64]), reshape(ob%sku, [64]))
    e(3) = rel(reshape(oa%skv, [64]), reshape(ob%skv, [64]))
    e(4) = rel(reshape(oa%sm, [64]), reshape(ob%sm, [64]))
    e(5) = rel(oa%fb, ob%fb)
    e(6) = rel(oa%gvol, ob%gvol)
    e(7) = abs(ob%cvol - oa%cvol)/vol0
    e(8) = rel(oa%sig, ob%sig)
    e(9) = abs(ob%detf - oa%detf)/abs(oa%detf)
    emax = maxval(e)
    if (oa%ierr /= 0 .or. ob%ierr /= 0 .or. oa%ierr2 /= 0 .or. ob%ierr2 /= 0) emax = huge(1.0_dp)
    write(*,'(a,a,a,9es9.1)') '  ', what, ' FINT SKU SKV SM FB GVOL CVOL SIG DETF:', e
    call check_le(what // ' (max over outputs)', emax, tol_inv, nfail)
    if (.not. (emax <= worst)) worst = emax
  end subroutine compare

  !> max|b - a| / max|a| (0 when both vanish).
  real(dp) function rel(a, b)
    real(dp), intent(in) :: a(:), b(:)   !< reference and tested arrays
    real(dp) :: s
    s = maxval(abs(a))
    if (s == 0.0_dp) then
      rel = maxval(abs(b))
    else
      rel = maxval(abs(b - a))/s
    end if
  end function rel

  !> A different stretch at each Gauss point (J0 /= 1, rotation of principal axes varies).
  subroutine varying_stretch(vre)
    real(dp), intent(out) :: vre(3,3,4)  !< V0 per Gauss point [-]
    integer :: g
    vre = 0.0_dp
    do g = 1, 4
      vre(1,1,g) = 1.2_dp + 0.1_dp*g
      vre(2,2,g) = 0.9_dp - 0.07_dp*g
      vre(1,2,g) = 0.15_dp - 0.08_dp*g
      vre(2,1,g) = vre(1,2,g)
      vre(3,3,g) = 1.1_dp - 0.06_dp*g
    end do
  end subroutine varying_stretch

  !> Check 3: tangents of SOL4QR vs central differences, non-uniform V0; element mass.
  subroutine check_fd(nfail)
    integer, intent(inout) :: nfail      !< failure counter
    real(dp) :: xe0(2,4), ue(2,4), ve(2,4), vre(3,3,4), prm(8), worst
    integer :: iopt(8), imat, iaxi, iform
    write(*,'(a)') 'check 3: SOL4QR tangents vs central FD, V0 different at each Gauss point'
    write(*,'(a,es8.1,a,es8.1,a,es8.1,a)') '  relative FD step ', rel_step, ' (in VE ', vel_step, &
      '), pass: max|K-Kfd| <= ', tol_fd, ' max|K|'
    call distorted_quad(xe0)
    call strong_state(xe0, ue, ve)
    call varying_stretch(vre)
    worst = 0.0_dp
    do imat = 1, 3
    do iaxi = 0, 1
    do iform = 0, 2
      call combination(imat, iaxi, iform, 0.3_dp, prm, iopt)
      call fd_combination(xe0, ue, ve, vre, prm, iopt, nfail, worst)
    end do
    end do
    end do
    write(*,'(a,es10.3)') '  check 3 worst relative FD error ', worst
  end subroutine check_fd

  !> FD check of one combination, and the element mass against rho0 int dV_r / J0.
  subroutine fd_combination(xe0, ue, ve, vre, prm, iopt, nfail, worst)
    real(dp), intent(in) :: xe0(2,4), ue(2,4), ve(2,4), vre(3,3,4), prm(8)  !< inputs
    integer, intent(in) :: iopt(8)             !< options
    integer, intent(inout) :: nfail            !< failure counter
    real(dp), intent(inout) :: worst           !< worst relative error so far
    real(dp) :: sm(8,8), e(4), mass, mref
    integer :: ierr
    character(len=100) :: what
    call fd_tangent_errors(xe0, ue, ve, pe, prm, iopt, vre, rel_step, vel_step, e, sm, ierr)
    if (ierr /= 0) then
      write(*,'(a,i2)') 'FAIL: SOL4QR IERR ', ierr
      nfail = nfail + 1
      return
    end if
    write(what,'(a,i1,a,i1,a,i1)') 'mat ', iopt(1), ' axi ', iopt(2), ' form ', iopt(3)
    write(*,'(a,a,4(a,es9.2))') '  ', trim(what), ': SKU ', e(1), '  SKV ', e(2), '  GVOL ', &
      e(3), '  dF/dPE ', e(4)
    call check_le(trim(what) // ' FD (max of SKU, SKV, GVOL, dF/dPE)', maxval(e), tol_fd, nfail)
    if (.not. (maxval(e) <= worst)) worst = maxval(e)
    mass = sum(sm)
    mref = 2.0_dp*prm(1)*stress_free_volume(xe0, vre, iopt(2))
    call check_le(trim(what) // ' sum(SM) vs 2 rho0 int dV_r/J0, relative', &
      abs(mass - mref)/mref, tol_mass, nfail)
  end subroutine fd_combination

  !> int dV_r / J0 over the element by 2x2 Gauss (Gauss point order of SOL4QR), computed here
  !> from the shape functions: the stress-free volume of the element.
  real(dp) function stress_free_volume(xe0, vre, iaxi)
    real(dp), intent(in) :: xe0(2,4), vre(3,3,4)   !< reference nodes [m], stretches [-]
    integer, intent(in) :: iaxi                   !< 0 plane strain, 1 axisymmetric
    real(dp) :: xg(3), wg(3), sn(4), dnxi(2,4), d2nxi(3,4), dnx(2,4), d2nx(3,4), detj, dv, j0
    integer :: ig, jg, g, ierr
    call gauss1(2, xg, wg, ierr)
    stress_free_volume = 0.0_dp
    g = 0
    do ig = 1, 2
      do jg = 1, 2
        g = g + 1
        call shp4q(xg(ig), xg(jg), sn, dnxi, d2nxi)
        call jac4q(xe0, dnxi, d2nxi, dnx, d2nx, detj, ierr)
        dv = wg(ig)*wg(jg)*detj
        if (iaxi == 1) dv = dv*dot_product(sn, xe0(2,:))
        j0 = (vre(1,1,g)*vre(2,2,g) - vre(1,2,g)**2)*vre(3,3,g)
        stress_free_volume = stress_free_volume + dv/j0
      end do
    end do
  end function stress_free_volume

  !> Check 4: a bad stretch at Gauss point 3 gives IERR = 3 and zero outputs.
  subroutine check_bad(nfail)
    integer, intent(inout) :: nfail      !< failure counter
    real(dp) :: xe0(2,4), ue(2,4), ve(2,4), vgood(3,3,4), prm(8)
    integer :: iopt(8), iform
    write(*,'(a)') 'check 4: bad stretch at Gauss point 3: IERR = 3, all outputs zero'
    call distorted_quad(xe0)
    call strong_state(xe0, ue, ve)
    call varying_stretch(vgood)
    do iform = 0, 2
      call combination(3, 1, iform, 0.3_dp, prm, iopt)
      call expect_bad('control: valid stretches', xe0, ue, ve, prm, iopt, vgood, 0, nfail)
      call expect_bad('not symmetric, V(1,2) /= V(2,1)', xe0, ue, ve, prm, iopt, &
        modified(vgood, 1, 2, 0.2_dp), 3, nfail)
      call expect_bad('indefinite, V = [1 2; 2 1]', xe0, ue, ve, prm, iopt, &
        modified(modified(modified(modified(vgood, 1, 1, 1.0_dp), 2, 2, 1.0_dp), 1, 2, &
        2.0_dp), 2, 1, 2.0_dp), 3, nfail)
      call expect_bad('negative definite in-plane block, V = -I', xe0, ue, ve, prm, iopt, &
        modified(modified(modified(modified(vgood, 1, 1, -1.0_dp), 2, 2, -1.0_dp), 1, 2, &
        0.0_dp), 2, 1, 0.0_dp), 3, nfail)
      call expect_bad('hoop stretch 0', xe0, ue, ve, prm, iopt, modified(vgood, 3, 3, 0.0_dp), &
        3, nfail)
      call expect_bad('hoop stretch < 0', xe0, ue, ve, prm, iopt, &
        modified(vgood, 3, 3, -1.0_dp), 3, nfail)
      call expect_bad('coupling V(1,3) /= 0', xe0, ue, ve, prm, iopt, &
        modified(vgood, 1, 3, 1.0e-3_dp), 3, nfail)
      call expect_bad('coupling V(3,2) /= 0', xe0, ue, ve, prm, iopt, &
        modified(vgood, 3, 2, 1.0e-3_dp), 3, nfail)
    end do
  end subroutine check_bad

  !> Copy of vre with entry (i,j) of Gauss point 3 set to val.
  function modified(vre, i, j, val) result(vout)
    real(dp), intent(in) :: vre(3,3,4)   !< stretches [-]
    integer, intent(in) :: i, j          !< entry
    real(dp), intent(in) :: val          !< new value [-]
    real(dp) :: vout(3,3,4)
    vout = vre
    vout(i,j,3) = val
  end function modified

  !> Call SOL4QR and SOL4SR; check IERR and, on error, that every output is zero.
  subroutine expect_bad(what, xe0, ue, ve, prm, iopt, vre, iexp, nfail)
    character(len=*), intent(in) :: what                 !< description
    real(dp), intent(in) :: xe0(2,4), ue(2,4), ve(2,4), prm(8), vre(3,3,4)   !< inputs
    integer, intent(in) :: iopt(8)                       !< options
    integer, intent(in) :: iexp                          !< expected IERR
    integer, intent(inout) :: nfail                      !< failure counter
    type(elem_out) :: o
    real(dp) :: onorm
    character(len=4) :: verdict
    call run_elem(xe0, ue, ve, pe, prm, iopt, o, vre)
    onorm = maxval(abs(o%fint)) + maxval(abs(o%sku)) + maxval(abs(o%skv)) + maxval(abs(o%sm)) &
          + maxval(abs(o%fb)) + maxval(abs(o%gvol)) + abs(o%cvol) + maxval(abs(o%sig)) &
          + abs(o%detf)
    verdict = 'PASS'
    if (o%ierr /= iexp .or. o%ierr2 /= iexp .or. (iexp /= 0 .and. .not. (onorm == 0.0_dp)) &
        .or. (iexp == 0 .and. .not. (onorm > 0.0_dp))) then
      verdict = 'FAIL'
      nfail = nfail + 1
    end if
    write(*,'(a,1x,a,a,i1,a,i2,a,2i2,a,es9.2)') verdict, what, ' (form ', iopt(3), &
      '): expected IERR', iexp, ', got', o%ierr, o%ierr2, ', max|outputs|', onorm
  end subroutine expect_bad

end program test_sol4qr_prestretch
