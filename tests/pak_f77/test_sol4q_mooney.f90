!> Test: the Mooney-Rivlin law of SOL4Q (IOPT(1) = 4; W = C10 (I1bar - 3) + C01 (I2bar - 3)
!> + kappa/2 (J - 1)^2, C10 = mu/2 - C01, mu = E/(2(1+nu)), C01 = PRM(7)).
!> 1. Uniaxial stretch, incompressible: one axisymmetric element (a ring X in [0, L], R in
!>    [R0, R1]) under the homogeneous stretch x = lambda X, r = lambda^(-1/2) R (J = 1), the
!>    element pressure PE chosen by least squares so that the radial nodal forces vanish (free
!>    lateral surfaces). Reference: the closed form of the nominal stress of an incompressible
!>    Mooney-Rivlin solid in uniaxial tension, P = 2 (lambda - lambda^-2) (C10 + C01/lambda)
!>    (e.g. Ogden, Non-linear elastic deformations, eq. 7.2.27 with alpha = 2, -2), times the
!>    area of the ring per radian (R1^2 - R0^2)/2 = the axial force on the end X = L. A bilinear
!>    element holds this field exactly and 2x2 Gauss integrates R exactly, so the tolerance is
!>    round-off: |F - F_ref| <= 1e-10 |F_ref| (and the radial residual <= 1e-10 of the axial
!>    force: radial and hoop stress vanish with one PE, a check of the lateral isotropy).
!> 2. C01 = 0 is the neo-Hookean law (IOPT(1) = 2) bit for bit (FINT, SKU at a strong state,
!>    every geometry and formulation). Reference: SOLMRD reduces to SOLNHD; tolerance 0.
!> 3. Tangents against central finite differences at the strong state of test_sol4q_tangent
!>    (stretch ~2, shear, rotation 40 deg), C01 = 0.6 mu/2, every geometry x formulation
!>    (nu = 0.3, 0.49 when compressible): SKU = dFINT/dUE, and for the incompressible
!>    formulation GVOL = dCVOL/dUE = dFINT/dPE. Pass: max|K - K_fd| <= 1e-6 max|K| (as
!>    test_sol4q_tangent).
program test_sol4q_mooney
  use pakf77_test_kit
  implicit none
  integer, parameter :: mat_nh = 2, mat_mr = 4, form_inc = 2
  real(dp), parameter :: c10 = 100.0_dp, c01 = 40.0_dp     ! [Pa]
  real(dp), parameter :: uni_tol = 1.0e-10_dp, fd_tol = 1.0e-6_dp
  real(dp), parameter :: rel_step = 1.0e-6_dp, vel_step = 1.0e-2_dp
  integer :: nfail

  nfail = 0
  call check_uniaxial(nfail)
  call check_neohooke_limit(nfail)
  call check_tangents(nfail)
  call finish_checks(nfail)

contains

  !> PRM of a Mooney-Rivlin solid with constants c10m, c01m and Poisson's ratio nu: E from the
  !> small-strain shear modulus mu = 2 (C10 + C01); no viscosity, no body force.
  function mooney_prm(c10m, c01m, nu) result(prm)
    real(dp), intent(in) :: c10m, c01m    !< Mooney-Rivlin constants [Pa]
    real(dp), intent(in) :: nu            !< Poisson's ratio [-]
    real(dp) :: prm(nprm)                 !< SOL4Q parameters
    prm = 0.0_dp
    prm(1) = 1.0e3_dp
    prm(2) = 2.0_dp * (1.0_dp + nu) * 2.0_dp * (c10m + c01m)
    prm(3) = nu
    prm(7) = c01m
  end function mooney_prm

  !> Check 1: axial end force of the uniaxially stretched incompressible ring vs the closed form.
  subroutine check_uniaxial(nfail)
    integer, intent(inout) :: nfail    !< failure counter
    real(dp), parameter :: len0 = 2.0_dp, r0 = 0.5_dp, r1 = 1.5_dp   ! [m]
    real(dp), parameter :: stretches(5) = [0.6_dp, 0.9_dp, 1.3_dp, 2.0_dp, 3.0_dp]
    real(dp) :: xe0(2,4), ue(2,4), ve(2,4), prm(nprm), f0(8), f1(8), gvol(8)
    real(dp) :: lam, mu_lat, pe, force, ref, radial
    integer :: iopt(nopt), k, ierr
    character(len=80) :: label
    xe0 = reshape([0.0_dp, r0, len0, r0, len0, r1, 0.0_dp, r1], [2,4])
    ve = 0.0_dp
    prm = mooney_prm(c10, c01, 0.5_dp)
    iopt = 0
    iopt(1:3) = [mat_mr, 1, form_inc]
    write(*,'(a)') 'uniaxial stretch, incompressible Mooney-Rivlin (C10 = 100 Pa, C01 = 40 Pa):'
    write(*,'(a)') '  end force vs 2 (lambda - lambda^-2)(C10 + C01/lambda) (R1^2 - R0^2)/2'
    do k = 1, size(stretches)
      lam = stretches(k)
      mu_lat = 1.0_dp / sqrt(lam)
      ue(1,:) = (lam - 1.0_dp) * xe0(1,:)
      ue(2,:) = (mu_lat - 1.0_dp) * xe0(2,:)
      call element_forces(xe0, ue, ve, 0.0_dp, prm, iopt, f0, gvol, ierr)
      if (ierr /= 0) exit
      ! FINT = f0 + PE gvol: the PE that cancels the radial forces best.
      pe = -dot_product(gvol(2:8:2), f0(2:8:2)) / dot_product(gvol(2:8:2), gvol(2:8:2))
      call element_forces(xe0, ue, ve, pe, prm, iopt, f1, gvol, ierr)
      if (ierr /= 0) exit
      force = f1(3) + f1(5)                  ! nodes 2 and 3 lie on X = L
      ref = 2.0_dp * (lam - lam**(-2)) * (c10 + c01 / lam) * (r1**2 - r0**2) / 2.0_dp
      radial = maxval(abs(f1(2:8:2)))
      write(*,'(a,f4.1,3(a,es13.6))') '  lambda ', lam, ': force ', force, ' ref ', ref, &
           '  PE ', pe
      write(label,'(a,f4.1,a)') 'lambda ', lam, ': |F - F_ref| / |F_ref|'
      call check_le(trim(label), abs(force - ref) / abs(ref), uni_tol, nfail)
      write(label,'(a,f4.1,a)') 'lambda ', lam, ': max radial force / |F_ref|'
      call check_le(trim(label), radial / abs(ref), uni_tol, nfail)
      write(label,'(a,f4.1,a)') 'lambda ', lam, ': |F(X=0) + F(X=L)| / |F_ref| (equilibrium)'
      call check_le(trim(label), abs(f1(1) + f1(7) + force) / abs(ref), uni_tol, nfail)
    end do
    if (ierr /= 0) then
      write(*,'(a,i2)') 'FAIL uniaxial stretch: SOL4Q IERR ', ierr
      nfail = nfail + 1
    end if
  end subroutine check_uniaxial

  !> FINT and GVOL of SOL4Q at one state.
  subroutine element_forces(xe0, ue, ve, pe, prm, iopt, fint, gvol, ierr)
    real(dp), intent(in) :: xe0(2,4), ue(2,4), ve(2,4)   !< reference, state [m, m, m/s]
    real(dp), intent(in) :: pe, prm(nprm)                !< pressure [Pa], parameters
    integer, intent(in) :: iopt(nopt)                    !< options
    real(dp), intent(out) :: fint(8), gvol(8)            !< forces [N/rad], volume row [m^2]
    integer, intent(out) :: ierr                         !< IERR of SOL4Q
    real(dp) :: sku(8,8), skv(8,8), sm(8,8), fb(8), cvol
    call sol4q(xe0, ue, ve, pe, prm, iopt, fint, sku, skv, sm, fb, gvol, cvol, ierr)
  end subroutine element_forces

  !> Check 2: C01 = 0 gives the neo-Hookean element exactly.
  subroutine check_neohooke_limit(nfail)
    integer, intent(inout) :: nfail    !< failure counter
    real(dp) :: xe0(2,4), ue(2,4), ve(2,4), prm(nprm), fm(8), fn(8), km(8,8), kn(8,8), diff
    integer :: iopt(nopt), iaxi, iform, ierr1, ierr2
    call distorted_quad(xe0)
    call strong_state(xe0, ue, ve)
    diff = 0.0_dp
    do iaxi = 0, 1
      do iform = 0, 2
        prm = mooney_prm(c10, 0.0_dp, merge(0.5_dp, 0.3_dp, iform == form_inc))
        iopt = 0
        iopt(1:3) = [mat_mr, iaxi, iform]
        call state_tangent(xe0, ue, ve, prm, iopt, fm, km, ierr1)
        iopt(1) = mat_nh
        call state_tangent(xe0, ue, ve, prm, iopt, fn, kn, ierr2)
        if (ierr1 /= 0 .or. ierr2 /= 0) diff = huge(1.0_dp)
        diff = max(diff, maxval(abs(fm - fn)), maxval(abs(km - kn)))
      end do
    end do
    call check_le('C01 = 0 vs neo-Hookean: max|FINT, SKU difference| (6 combinations)', diff, &
         0.0_dp, nfail)
  end subroutine check_neohooke_limit

  !> FINT and SKU of SOL4Q at one state (PE = 300 Pa).
  subroutine state_tangent(xe0, ue, ve, prm, iopt, fint, sku, ierr)
    real(dp), intent(in) :: xe0(2,4), ue(2,4), ve(2,4), prm(nprm)  !< SOL4Q inputs
    integer, intent(in) :: iopt(nopt)                              !< options
    real(dp), intent(out) :: fint(8), sku(8,8)                     !< forces, tangent
    integer, intent(out) :: ierr                                   !< IERR of SOL4Q
    real(dp) :: skv(8,8), sm(8,8), fb(8), gvol(8), cvol
    call sol4q(xe0, ue, ve, 300.0_dp, prm, iopt, fint, sku, skv, sm, fb, gvol, cvol, ierr)
  end subroutine state_tangent

  !> Check 3: SKU (and GVOL) against central differences, every geometry x formulation.
  subroutine check_tangents(nfail)
    integer, intent(inout) :: nfail    !< failure counter
    real(dp), parameter :: nus(2) = [0.3_dp, 0.49_dp]
    real(dp) :: xe0(2,4), ue(2,4), ve(2,4), prm(nprm), vre(3,3,4), e(4), sm(8,8), nu, half_mu
    integer :: iopt(nopt), iaxi, iform, inu, ierr
    character(len=80) :: label
    call distorted_quad(xe0)
    call strong_state(xe0, ue, ve)
    call identity_stretch(vre)
    do iaxi = 0, 1
      do iform = 0, 2
        do inu = 1, 2
          if (iform == form_inc .and. inu == 2) cycle
          nu = merge(0.5_dp, nus(inu), iform == form_inc)
          half_mu = c10 + c01
          prm = mooney_prm(0.4_dp * half_mu, 0.6_dp * half_mu, nu)
          iopt = 0
          iopt(1:3) = [mat_mr, iaxi, iform]
          call fd_tangent_errors(xe0, ue, ve, 300.0_dp, prm, iopt, vre, rel_step, vel_step, &
               e, sm, ierr)
          write(label,'(a,i1,a,i1,a,f5.2)') 'Mooney-Rivlin axi ', iaxi, ' form ', iform, &
               ' nu ', nu
          if (ierr /= 0) then
            write(*,'(a,a,i2)') 'FAIL: SOL4Q IERR for ', trim(label), ierr
            nfail = nfail + 1
            cycle
          end if
          call check_le(trim(label)//': SKU vs FD', e(1), fd_tol, nfail)
          call check_le(trim(label)//': SKV = 0 (elastic)', e(2), fd_tol, nfail)
          if (iform == form_inc) then
            call check_le(trim(label)//': GVOL vs dCVOL/dUE', e(3), fd_tol, nfail)
            call check_le(trim(label)//': GVOL vs dFINT/dPE', e(4), fd_tol, nfail)
          end if
        end do
      end do
    end do
  end subroutine check_tangents

end program test_sol4q_mooney
