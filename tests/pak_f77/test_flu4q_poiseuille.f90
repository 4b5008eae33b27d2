!> Test (verification): axisymmetric Hagen-Poiseuille flow with FLU4Q, Stokes, PSPG, both viscous
!> forms, on distorted (non-parallelogram) meshes of the pipe section x in [0,L], r in [0,R].
!> Exact: vx = G (R^2 - r^2)/(4 mu), vr = 0, p = -G x (here G = 4 Pa/m, mu = 1 Pa s, R = L = 0.5 m).
!> BCs: wall r = R no-slip; axis r = 0: vr = 0; inlet/outlet: exact vx, vr = 0; p fixed at one
!> node. Dense Gaussian elimination (newton_update of the test kit). Meshes nr = 4, 8, 16. References: velocity error
!> O(h^2) for bilinear elements (pass: observed order >= 1.7; finest error <= 6e-3 = 2 x the
!> coarse error 5e-2 scaled by (1/4)^2); pressure error O(h): the PSPG residual misses mu vx,rr,
!> which the bilinear interpolant cannot represent (docs/theory.md), so the pressure carries an
!> O(tau G/h) = O(h) perturbation (pass: order >= 0.8, finest error <= 0.1 G L).
program test_flu4q_poiseuille
  use pakf77_test_kit
  implicit none
  real(dp), parameter :: rad = 0.5_dp, len = 0.5_dp, mu = 1.0_dp, rho = 1.0_dp, grad_p = 4.0_dp
  real(dp), parameter :: tol_v = 6.0e-3_dp, tol_p = 0.1_dp, min_order = 1.7_dp, min_order_p = 0.8_dp
  integer, parameter :: nlev = 3, nr_coarse = 4
  real(dp) :: ev(nlev), ep(nlev), order, order_p
  integer :: ivisc, lev, nfail
  character(len=12), parameter :: form(0:1) = ['Laplacian   ', 'stress      ']

  nfail = 0
  write(*,'(a)') 'axisymmetric Poiseuille, Stokes + PSPG (tau: area size, viscous term in R_M)'
  do ivisc = 0, 1
    do lev = 1, nlev
      call solve_pipe(nr_coarse*2**(lev-1), ivisc, ev(lev), ep(lev))
      write(*,'(3x,a,a,i3,a,es10.3,a,es10.3)') trim(form(ivisc)), ' form, nr =', &
        nr_coarse*2**(lev-1), ': max|v - v_ex|/vmax =', ev(lev), '  max|p - p_ex|/(G L) =', ep(lev)
    end do
    order = log(ev(nlev-1)/ev(nlev))/log(2.0_dp)
    call check_le(trim(form(ivisc))//' form: finest-mesh velocity error / vmax', ev(nlev), tol_v, nfail)
    call check_le(trim(form(ivisc))//' form: finest-mesh pressure error / (G L)', ep(nlev), tol_p, nfail)
    order_p = log(ep(nlev-1)/ep(nlev))/log(2.0_dp)
    write(*,'(3x,a,f6.3,a,f4.2)') 'observed order of the velocity error ', order, ', reference 2, pass >= ', &
      min_order
    write(*,'(3x,a,f6.3,a,f4.2)') 'observed order of the pressure error ', order_p, ', reference 1, pass >= ', &
      min_order_p
    if (.not. (order >= min_order)) nfail = nfail + 1
    if (.not. (order_p >= min_order_p)) nfail = nfail + 1
  end do
  call finish_checks(nfail)

contains

  !> Exact axial velocity of Hagen-Poiseuille flow [m/s].
  real(dp) function vx_exact(r)
    real(dp), intent(in) :: r   !< radius [m]
    vx_exact = grad_p*(rad**2 - r**2)/(4.0_dp*mu)
  end function vx_exact

  !> Assemble and solve the pipe problem on an nr x nr distorted mesh; return the errors.
  subroutine solve_pipe(nr, ivisc, errv, errp)
    integer, intent(in) :: nr        !< elements per direction
    integer, intent(in) :: ivisc     !< 0 Laplacian, 1 stress form
    real(dp), intent(out) :: errv    !< max nodal |v - v_exact| / vmax
    real(dp), intent(out) :: errp    !< max nodal |p - p_exact| / (G L)
    real(dp), allocatable :: xn(:,:), u(:), ak(:,:), rhs(:)
    logical, allocatable :: fixed(:)
    real(dp) :: xe(2,4), ue(3,4), vz(2,4), ske(12,12), re(12), prm(nprm), hx, hr
    integer :: iopt(nopt), nn, neq, i, j, n, e, a, dofs(12), ierr
    nn = (nr + 1)**2
    neq = 3*nn
    allocate(xn(2,nn), u(neq), ak(neq,neq), rhs(neq), fixed(neq))
    hx = len/nr
    hr = rad/nr
    do j = 0, nr
      do i = 0, nr
        n = j*(nr + 1) + i + 1
        xn(:,n) = [i*hx, j*hr]
        if (i > 0 .and. i < nr .and. j > 0 .and. j < nr) &
          xn(:,n) = xn(:,n) + [0.2_dp*hx*(-1)**(i+j), 0.15_dp*hr*(-1)**i]
      end do
    end do
    ! Dirichlet conditions and initial iterate
    u = 0.0_dp
    fixed = .false.
    do n = 1, nn
      i = mod(n - 1, nr + 1)
      j = (n - 1)/(nr + 1)
      if (j == nr .or. i == 0 .or. i == nr) then
        fixed(3*n-2:3*n-1) = .true.
        u(3*n-2) = vx_exact(xn(2,n))
      end if
      if (j == 0) fixed(3*n-1) = .true.
    end do
    fixed(3*nn) = .true.
    u(3*nn) = -grad_p*xn(1,nn)
    ! assemble K and R (Stokes is linear: one Newton step from u is exact)
    prm = 0.0_dp
    prm(1) = rho
    prm(2) = mu
    iopt = [0, 1, ivisc, 2, 1, 1, 0, 2]
    vz = 0.0_dp
    ak = 0.0_dp
    rhs = 0.0_dp
    do j = 0, nr - 1
      do i = 0, nr - 1
        e = j*(nr + 1) + i + 1
        dofs(1:3) = [3*e-2, 3*e-1, 3*e]
        dofs(4:6) = dofs(1:3) + 3
        dofs(7:9) = dofs(4:6) + 3*(nr + 1)
        dofs(10:12) = dofs(1:3) + 3*(nr + 1)
        do a = 1, 4
          xe(:,a) = xn(:,(dofs(3*a) + 2)/3)
          ue(:,a) = u(dofs(3*a-2:3*a))
        end do
        call flu4q(xe, ue, vz, fixed_mesh, vz, prm, iopt, ske, re, ierr)
        if (ierr /= 0) then
          write(*,'(a,i2)') 'FAIL: FLU4Q returned IERR =', ierr
          call exit(1)
        end if
        call scatter_element(dofs, ske, re, ak, rhs)
      end do
    end do
    call newton_update(fixed, ak, rhs, u)
    errv = 0.0_dp
    errp = 0.0_dp
    do n = 1, nn
      errv = max(errv, abs(u(3*n-2) - vx_exact(xn(2,n))), abs(u(3*n-1)))
      errp = max(errp, abs(u(3*n) + grad_p*xn(1,n)))
    end do
    errv = errv/vx_exact(0.0_dp)
    errp = errp/(grad_p*len)
  end subroutine solve_pipe

end program test_flu4q_poiseuille
