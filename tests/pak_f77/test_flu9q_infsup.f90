!> Test (inf-sup sanity): the discrete inf-sup constant of FLU9Q's Q2/P1disc pair on distorted
!> straight-sided 9-node meshes of the unit square, n x n, n = 2, 4, 8 (quad9_grid_nodes), with the
!> velocity prescribed on the whole boundary:
!>   beta_h^2 = smallest non-zero eigenvalue lambda of  B A^-1 B^T q = lambda M_p q,
!> A the Stokes velocity block (mu = 1, Laplacian form: the vector H1 seminorm), B the continuity
!> rows of FLU9Q (int psi_k div v), M_p the pressure mass matrix (int psi_k psi_l per element),
!> eigenvalues by LAPACK (dgesv, dsygv). References: the constant pressure is the one null mode
!> (int div v = 0 for v = 0 on the boundary), so exactly one lambda vanishes; a stable pair has
!> beta_h bounded below independently of h, whereas an unstable one has spurious modes (more zero
!> eigenvalues) or beta_h -> 0 like h (a factor 4 from n = 2 to n = 8). Pass: one eigenvalue
!> below 1e-10 lambda_max on every mesh, and beta_h(n = 8) >= 0.5 beta_h(n = 2).
program test_flu9q_infsup
  use pakf77_test_kit, only: dp, check_le, stop_on_ierr, finish_checks, quad9_grid_nodes, &
                             quad9_grid_element
  use pak_kernels, only: flu9q, flu9gp
  implicit none
  integer, parameter :: nlev = 3, n_coarse = 2
  real(dp), parameter :: tol_zero = 1.0e-10_dp, min_ratio = 0.5_dp
  real(dp) :: beta(nlev)
  integer :: lev, nzero, nfail, worst_extra

  nfail = 0
  worst_extra = 0
  do lev = 1, nlev
    call infsup(n_coarse*2**(lev-1), beta(lev), nzero)
    write(*,'(a,i3,a,f8.5,a,i3)') 'n =', n_coarse*2**(lev-1), ': beta_h =', beta(lev), &
      ', eigenvalues below 1e-10 lambda_max:', nzero
    worst_extra = max(worst_extra, abs(nzero - 1))
  end do
  call check_le('pressure null modes other than the constant, worst mesh (ref 0)', real(worst_extra, dp), &
                0.0_dp, nfail)
  call check_le('1 - beta_h(n=8)/beta_h(n=2) (pass: ratio >= 0.5)', 1.0_dp - beta(nlev)/beta(1), &
                1.0_dp - min_ratio, nfail)
  call finish_checks(nfail)

contains

  !> beta_h and the number of (numerically) zero eigenvalues on the n x n mesh.
  subroutine infsup(n, beta_h, nzero)
    integer, intent(in) :: n             !< elements per direction
    real(dp), intent(out) :: beta_h      !< discrete inf-sup constant [-]
    integer, intent(out) :: nzero        !< eigenvalues below tol_zero * lambda_max
    real(dp), allocatable :: xn(:,:), a(:,:), bt(:,:), s(:,:), mp(:,:), lam(:), work(:)
    integer, allocatable :: ifree(:), ipiv(:)
    real(dp) :: xe(2,9), z(2,9), pz(3), prm(8), ske(21,21), re(21), me(3,3)
    integer :: iopt(8), nn, nv, np, m, k, i, j, ie, je, e, nodes(9), ra, rb, ia, ib, ierr, lwork, ge(18)
    m = 2*n + 1
    nn = m*m
    np = 3*n*n
    allocate(xn(2,nn), ifree(2*nn))
    call quad9_grid_nodes(n, 0.0_dp, .true., xn)
    ! free velocity dofs: the interior nodes
    nv = 0
    ifree = 0
    do k = 1, nn
      i = mod(k - 1, m)
      j = (k - 1)/m
      if (i > 0 .and. i < 2*n .and. j > 0 .and. j < 2*n) then
        ifree(2*k-1) = nv + 1
        ifree(2*k) = nv + 2
        nv = nv + 2
      end if
    end do
    allocate(a(nv,nv), bt(nv,np), s(np,np), mp(np,np), lam(np), ipiv(nv))
    a = 0.0_dp
    bt = 0.0_dp
    mp = 0.0_dp
    z = 0.0_dp
    pz = 0.0_dp
    prm = 0.0_dp
    prm(2) = 1.0_dp
    iopt = 0
    do je = 0, n - 1
      do ie = 0, n - 1
        e = je*n + ie + 1
        nodes = quad9_grid_element(n, ie, je)
        xe = xn(:,nodes)
        call flu9q(xe, z, pz, z, z, z, prm, iopt, ske, re, ierr)
        call stop_on_ierr(ierr, 'FLU9Q')
        call pressure_mass(xe, me)
        mp(3*e-2:3*e,3*e-2:3*e) = me
        ! element velocity dof ia = 2(node - 1) + component; its free global index
        do ia = 1, 18
          ge(ia) = ifree(2*(nodes(node_of(ia)) - 1) + ia - 2*(node_of(ia) - 1))
        end do
        do ia = 1, 18
          ra = ge(ia)
          if (ra == 0) cycle
          bt(ra,3*e-2:3*e) = bt(ra,3*e-2:3*e) + ske(19:21,ia)
          do ib = 1, 18
            rb = ge(ib)
            if (rb > 0) a(ra,rb) = a(ra,rb) + ske(ia,ib)
          end do
        end do
      end do
    end do
    s = bt
    call dgesv(nv, np, a, nv, ipiv, bt, nv, ierr)
    call stop_on_ierr(ierr, 'DGESV')
    s = matmul(transpose(s(1:nv,1:np)), bt)
    s = 0.5_dp*(s + transpose(s))
    lwork = 3*np
    allocate(work(lwork))
    call dsygv(1, 'N', 'U', np, s, np, mp, np, lam, work, lwork, ierr)
    call stop_on_ierr(ierr, 'DSYGV')
    nzero = count(lam < tol_zero*lam(np))
    beta_h = sqrt(lam(min(nzero + 1, np)))
  end subroutine infsup

  !> Element node of FLU9Q's velocity unknown ia (order vx1, vy1, vx2, ...).
  pure integer function node_of(ia)
    integer, intent(in) :: ia            !< velocity unknown, 1..18
    node_of = (ia + 1)/2
  end function node_of

  !> Pressure mass matrix of one element, int psi_k psi_l dA, psi = (1, x - x9, y - y9), at FLU9GP's
  !> 3x3 Gauss points.
  subroutine pressure_mass(xe, me)
    real(dp), intent(in) :: xe(2,9)      !< node coordinates [m]
    real(dp), intent(out) :: me(3,3)     !< [m^2, m^3, m^4]
    real(dp) :: xg(2,9), wg(9), ug(3,9), psi(3), z(2,9)
    integer :: g, ierr, k
    z = 0.0_dp
    call flu9gp(xe, z, [1.0_dp, 0.0_dp, 0.0_dp], 0, xg, wg, ug, ierr)
    call stop_on_ierr(ierr, 'FLU9GP')
    me = 0.0_dp
    do g = 1, 9
      psi = [1.0_dp, xg(1,g) - xe(1,9), xg(2,g) - xe(2,9)]
      do k = 1, 3
        me(:,k) = me(:,k) + wg(g)*psi*psi(k)
      end do
    end do
  end subroutine pressure_mass

end program test_flu9q_infsup
