!> Test: mass matrix, body-force load and volumes of SOL4Q / SOL4VL.
!> References: rectangle a x b: SM = rho0 a b/36 [4 2 1 2; 2 4 2 1; 1 2 4 2; 2 1 2 4] per
!> component; distorted quad: sum of the x-block of SM = rho0 A (plane strain) and
!> rho0 A R_c (axisymmetric, R_c the centroid radius: int R dA = A R_c), SM symmetric;
!> sum FB_i = mass b_i; SOL4VL: VOL0 = A (or A R_c), deformed VOL = area (or A' r_c') of the
!> deformed quad from its node positions (shoelace and polygon-centroid formulas), and
!> VOL = J VOL0 for the homogeneous F = diag(1.5, 0.8, 0.8) in axisymmetry.
!> Pass: relative 1e-13.
program test_sol4q_mass
  use pakf77_test_kit
  implicit none
  real(dp), parameter :: tol = 1.0e-13_dp
  real(dp), parameter :: rho0 = 1.05e3_dp, bx = 0.5_dp, by = -9.81_dp
  real(dp), parameter :: ra = 2.0_dp, rb = 0.5_dp, rx = 0.3_dp, ry = 1.0_dp
  integer, parameter :: pattern(4,4) = reshape([4,2,1,2, 2,4,2,1, 1,2,4,2, 2,1,2,4], [4,4])
  real(dp) :: xe0(2,4), ue(2,4), ve(2,4), prm(nprm), fint(8), sku(8,8), skv(8,8), sm(8,8), fb(8)
  real(dp) :: gvol(8), cvol, area, rc, amass, err, vol0, vol, xd(2,4), ad, rcd, moment(2)
  integer :: iopt(nopt), ierr, nfail, iaxi, a, b, i
  character(len=40) :: geo

  nfail = 0
  prm = 0.0_dp
  prm(1:6) = [rho0, 1.0e3_dp, 0.3_dp, 0.0_dp, bx, by]
  ue = 0.0_dp
  ve = 0.0_dp
  ! rectangle, plane strain: the textbook consistent mass matrix
  xe0 = reshape([rx, ry, rx + ra, ry, rx + ra, ry + rb, rx, ry + rb], [2,4])
  iopt = 0
  iopt(1) = 2
  call sol4q(xe0, ue, ve, 0.0_dp, prm, iopt, fint, sku, skv, sm, fb, gvol, cvol, ierr)
  err = 0.0_dp
  do a = 1, 4
    do b = 1, 4
      do i = 1, 2
        err = max(err, abs(sm(2*a-2+i,2*b-2+i) - rho0*ra*rb/36.0_dp*pattern(a,b)))
      end do
      err = max(err, abs(sm(2*a-1,2*b)) + abs(sm(2*a,2*b-1)))
    end do
  end do
  call check_le('rectangle: max|SM - rho0 A/36 [4 2 1 2 ...]|/(rho0 A)', err/(rho0*ra*rb) &
    + abs(ierr), tol, nfail)
  ! distorted quad, both geometries
  call distorted_quad(xe0)
  call quad_area_moment(xe0, area, moment)
  rc = moment(2)/area
  do iaxi = 0, 1
    iopt(2) = iaxi
    geo = merge('axisymmetric:', 'plane strain:', iaxi == 1)
    amass = rho0*area
    if (iaxi == 1) amass = amass*rc
    call sol4q(xe0, ue, ve, 0.0_dp, prm, iopt, fint, sku, skv, sm, fb, gvol, cvol, ierr)
    write(*,'(a,a,es14.6)') trim(geo), ' reference mass rho0 A (x R_c) =', amass
    call check_le(trim(geo)//' |sum SM(x-block) - mass|/mass', &
      abs(sum(sm(1:8:2,1:8:2)) - amass)/amass + abs(ierr), tol, nfail)
    call check_le(trim(geo)//' |sum SM - 2 mass|/mass', abs(sum(sm) - 2.0_dp*amass)/amass, tol, nfail)
    call check_le(trim(geo)//' max|SM - SM^T|/mass', maxval(abs(sm - transpose(sm)))/amass, tol, nfail)
    call check_le(trim(geo)//' |sum FB_x - mass bx|/(mass |b|)', &
      abs(sum(fb(1:8:2)) - amass*bx)/(amass*abs(by)), tol, nfail)
    call check_le(trim(geo)//' |sum FB_y - mass by|/(mass |b|)', &
      abs(sum(fb(2:8:2)) - amass*by)/(amass*abs(by)), tol, nfail)
    ! volumes: reference, and a non-homogeneous deformation against the deformed polygon
    do a = 1, 4
      ue(:,a) = [0.3_dp*xe0(1,a)*xe0(2,a) - 0.1_dp, -0.2_dp*xe0(2,a) + 0.15_dp*xe0(1,a)**2]
    end do
    xd = xe0 + ue
    call quad_area_moment(xd, ad, moment)
    rcd = moment(2)/ad
    call sol4vl(xe0, ue, iaxi, vol0, vol, ierr)
    if (iaxi == 0) then
      call check_le(trim(geo)//' |VOL0 - A|/A', abs(vol0 - area)/area + abs(ierr), tol, nfail)
      call check_le(trim(geo)//' |VOL - A_deformed|/A_deformed', abs(vol - ad)/ad, tol, nfail)
    else
      call check_le(trim(geo)//' |VOL0 - A R_c|/(A R_c)', abs(vol0 - area*rc)/(area*rc) + abs(ierr), &
        tol, nfail)
      call check_le(trim(geo)//' |VOL - A'' r_c''|/(A'' r_c'')', abs(vol - ad*rcd)/(ad*rcd), tol, nfail)
      do a = 1, 4
        ue(:,a) = [0.5_dp*xe0(1,a), -0.2_dp*xe0(2,a)]
      end do
      call sol4vl(xe0, ue, iaxi, vol0, vol, ierr)
      call check_le(trim(geo)//' F = diag(1.5,0.8,0.8): |VOL - 0.96 VOL0|/VOL0', &
        abs(vol - 1.5_dp*0.8_dp**2*vol0)/vol0 + abs(ierr), tol, nfail)
    end if
    ue = 0.0_dp
  end do
  call finish_checks(nfail)
end program test_sol4q_mass
