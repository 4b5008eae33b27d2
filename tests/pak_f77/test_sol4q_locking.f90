!> Test: volumetric locking, element level. A plane-strain cantilever (L = 10, H = 1, 20 x 2
!> SOL4Q elements, clamped at x = 0, shear load P at x = L) solved linearly with the tangent SKU
!> at u = 0, neo-Hookean, nu = 0.3 and 0.4999, displacement vs mean-dilatation formulation.
!> Reference: Timoshenko beam in plane strain, delta = P L^3/(3 E' I) + P L/(k G A), E' =
!> E/(1 - nu^2), I = H^3/12, k = 5/6. The bilinear quad is too stiff in bending even without
!> locking (parasitic shear), so the check compares ratios r = delta/delta_ref:
!>   mean dilatation:  |r(0.4999)/r(0.3) - 1| <= 0.1 (no volumetric locking; the 0.1 allows for
!>                     beam theory itself, which misses the nu-dependent 2D effect of the fully
!>                     clamped end at L/H = 10; measured 0.04);
!>   displacement:     r(0.4999)/r(0.3) <= 0.2 (locks: the check sees locking).
program test_sol4q_locking
  use pakf77_test_kit
  implicit none
  integer, parameter :: nx = 20, ny = 2, nnode = (nx + 1)*(ny + 1), ndof = 2*nnode
  real(dp), parameter :: blen = 10.0_dp, hgt = 1.0_dp, young = 1.0e3_dp, pload = 1.0e-3_dp
  real(dp), parameter :: nus(2) = [0.3_dp, 0.4999_dp]
  real(dp), parameter :: tol_md = 0.1_dp, max_lock = 0.2_dp
  real(dp) :: r(2,0:1), ratio_md, ratio_disp
  integer :: iform, inu, nfail

  nfail = 0
  write(*,'(a,i3,a,i2,a)') 'cantilever, plane strain, ', nx, ' x ', ny, &
    ' SOL4Q, delta/delta_Timoshenko (neo-Hookean, linearised at u = 0)'
  do iform = 0, 1
    do inu = 1, 2
      r(inu,iform) = tip_ratio(iform, nus(inu))
      write(*,'(a,i1,a,f7.4,a,f8.4)') '  formulation ', iform, ' nu ', nus(inu), &
        ': delta/delta_ref = ', r(inu,iform)
    end do
  end do
  ratio_md = r(2,1)/r(1,1)
  ratio_disp = r(2,0)/r(1,0)
  call check_le('mean dilatation |r(0.4999)/r(0.3) - 1| (ref 0)', abs(ratio_md - 1.0_dp), &
    tol_md, nfail)
  call check_le('displacement r(0.4999)/r(0.3) (locks: must be small)', ratio_disp, max_lock, nfail)
  call finish_checks(nfail)

contains

  !> Tip deflection of the cantilever divided by the Timoshenko value.
  real(dp) function tip_ratio(iform, pnu)
    integer, intent(in) :: iform     !< formulation (0 displacement, 1 mean dilatation)
    real(dp), intent(in) :: pnu      !< Poisson ratio [-]
    real(dp), allocatable :: k(:,:)
    real(dp) :: xn(2,nnode), f(ndof), prm(nprm), xe0(2,4), z(2,4)
    real(dp) :: fint(8), sku(8,8), skv(8,8), sm(8,8), fb(8), gvol(8), cvol, dref, amu, epl
    real(dp) :: tip
    integer :: iopt(nopt), i, j, e, a, b, ia, ib, dofs(8), node(4), ierr
    logical :: fixed(ndof)
    do j = 0, ny
      do i = 0, nx
        xn(:,j*(nx+1)+i+1) = [blen*i/nx, hgt*j/ny]
      end do
    end do
    prm = 0.0_dp
    prm(1:3) = [1.0_dp, young, pnu]
    iopt = 0
    iopt(1:3) = [2, 0, iform]
    z = 0.0_dp
    allocate(k(ndof,ndof))
    k = 0.0_dp
    do j = 0, ny - 1
      do i = 0, nx - 1
        e = j*(nx+1) + i + 1
        node = [e, e + 1, e + nx + 2, e + nx + 1]
        do a = 1, 4
          xe0(:,a) = xn(:,node(a))
          dofs(2*a-1:2*a) = [2*node(a)-1, 2*node(a)]
        end do
        call sol4q(xe0, z, z, 0.0_dp, prm, iopt, fint, sku, skv, sm, fb, gvol, cvol, ierr)
        if (ierr /= 0) then
          write(*,'(a,i2)') 'FAIL: SOL4Q IERR ', ierr
          call exit(1)
        end if
        do a = 1, 8
          do b = 1, 8
            k(dofs(a),dofs(b)) = k(dofs(a),dofs(b)) + sku(a,b)
          end do
        end do
      end do
    end do
    ! load: P shared by the nodes of the tip edge (trapezoidal), clamp x = 0
    f = 0.0_dp
    fixed = .false.
    do j = 0, ny
      ia = j*(nx+1) + nx + 1
      f(2*ia) = pload/ny*merge(0.5_dp, 1.0_dp, j == 0 .or. j == ny)
      ib = j*(nx+1) + 1
      fixed(2*ib-1:2*ib) = .true.
    end do
    do ia = 1, ndof
      if (fixed(ia)) then
        k(ia,:) = 0.0_dp
        k(:,ia) = 0.0_dp
        k(ia,ia) = 1.0_dp
      end if
    end do
    call dense_solve(size(f), k, f)
    tip = 0.0_dp
    do j = 0, ny
      tip = tip + f(2*(j*(nx+1) + nx + 1))/(ny + 1)
    end do
    amu = young/(2.0_dp*(1.0_dp + pnu))
    epl = young/(1.0_dp - pnu**2)
    dref = pload*blen**3/(3.0_dp*epl*hgt**3/12.0_dp) + pload*blen/(5.0_dp/6.0_dp*amu*hgt)
    tip_ratio = tip/dref
  end function tip_ratio
end program test_sol4q_locking
