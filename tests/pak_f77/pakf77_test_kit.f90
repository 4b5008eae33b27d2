!> Explicit interfaces of the pak_f77 kernels used by the tests in tests/pak_f77, and small helpers
!> shared by those tests (fixed test geometries, check reporting). Test-only module.
module pakf77_test_kit
  implicit none
  private
  public :: shp4q, gauss1, jac4q, fldvis, flu4q, flu2tr, flu4gp
  public :: sol4q, sol4st, sol4vl, sol4qr, sol4sr
  public :: finish_checks
  public :: dp, distorted_quad, check_le, nopt, nprm, fixed_mesh, strong_state, rotation, identity_stretch, fd_tangent_errors, &
       central_pair, straight_quad9, curved_quad9, quad9_edge, quad9_element, stop_on_ierr, &
       dense_solve, quad9_outflow, scatter_element, newton_update, &
       quad9_grid_nodes, quad9_grid_element, varied_mesh_velocity, quad_area_moment

  integer, parameter :: dp = kind(1.0d0)
  real(dp), parameter :: pi = 3.14159265358979324_dp
  integer, parameter :: nopt = 8   !< length of IOPT
  integer, parameter :: nprm = 8   !< length of PRM
  !> Nodal mesh velocity WE of FLU4Q on a fixed (Eulerian) mesh [m/s].
  real(dp), parameter :: fixed_mesh(2,4) = 0.0_dp

  interface
    subroutine shp4q(xi, eta, sn, dnxi, d2nxi)
      import :: dp
      real(dp), intent(in) :: xi, eta
      real(dp), intent(out) :: sn(4), dnxi(2,4), d2nxi(3,4)
    end subroutine shp4q
    subroutine gauss1(ng, xg, wg, ierr)
      import :: dp
      integer, intent(in) :: ng
      real(dp), intent(out) :: xg(3), wg(3)
      integer, intent(out) :: ierr
    end subroutine gauss1
    subroutine jac4q(xe, dnxi, d2nxi, dnx, d2nx, detj, ierr)
      import :: dp
      real(dp), intent(in) :: xe(2,4), dnxi(2,4), d2nxi(3,4)
      real(dp), intent(out) :: dnx(2,4), d2nx(3,4), detj
      integer, intent(out) :: ierr
    end subroutine jac4q
    subroutine fldvis(ivisc, amu, rinv, sn, dnx, d2nx, dm)
      import :: dp
      integer, intent(in) :: ivisc
      real(dp), intent(in) :: amu, rinv, sn(4), dnx(2,4), d2nx(3,4)
      real(dp), intent(out) :: dm(2,2,4)
    end subroutine fldvis
    subroutine flu4q(xe, ue, vold, we, bf, prm, iopt, ske, re, ierr)
      import :: dp
      real(dp), intent(in) :: xe(2,4), ue(3,4), vold(2,4), we(2,4), bf(2,4), prm(8)
      integer, intent(in) :: iopt(8)
      real(dp), intent(out) :: ske(12,12), re(12)
      integer, intent(out) :: ierr
    end subroutine flu4q
    subroutine flu2tr(xe, tr, iaxi, fe)
      import :: dp
      real(dp), intent(in) :: xe(2,2), tr(2,2)
      integer, intent(in) :: iaxi
      real(dp), intent(out) :: fe(4)
    end subroutine flu2tr
    subroutine flu4gp(xe, ue, iaxi, ngp, xg, wg, ug, ierr)
      import :: dp
      real(dp), intent(in) :: xe(2,4), ue(3,4)
      integer, intent(in) :: iaxi, ngp
      real(dp), intent(out) :: xg(2,9), wg(9), ug(3,9)
      integer, intent(out) :: ierr
    end subroutine flu4gp
    subroutine sol4q(xe0, ue, ve, pe, prm, iopt, fint, sku, skv, sm, fb, gvol, cvol, ierr)
      import :: dp
      real(dp), intent(in) :: xe0(2,4), ue(2,4), ve(2,4), pe, prm(8)
      integer, intent(in) :: iopt(8)
      real(dp), intent(out) :: fint(8), sku(8,8), skv(8,8), sm(8,8), fb(8), gvol(8), cvol
      integer, intent(out) :: ierr
    end subroutine sol4q
    subroutine sol4qr(xe0, ue, ve, pe, prm, iopt, vre, fint, sku, skv, sm, fb, gvol, cvol, ierr)
      import :: dp
      real(dp), intent(in) :: xe0(2,4), ue(2,4), ve(2,4), pe, prm(8), vre(3,3,4)
      integer, intent(in) :: iopt(8)
      real(dp), intent(out) :: fint(8), sku(8,8), skv(8,8), sm(8,8), fb(8), gvol(8), cvol
      integer, intent(out) :: ierr
    end subroutine sol4qr
    subroutine sol4sr(xe0, ue, ve, pe, prm, iopt, vre, sig, detf, ierr)
      import :: dp
      real(dp), intent(in) :: xe0(2,4), ue(2,4), ve(2,4), pe, prm(8), vre(3,3,4)
      integer, intent(in) :: iopt(8)
      real(dp), intent(out) :: sig(4), detf
      integer, intent(out) :: ierr
    end subroutine sol4sr
    subroutine sol4st(xe0, ue, ve, pe, prm, iopt, sig, detf, ierr)
      import :: dp
      real(dp), intent(in) :: xe0(2,4), ue(2,4), ve(2,4), pe, prm(8)
      integer, intent(in) :: iopt(8)
      real(dp), intent(out) :: sig(4), detf
      integer, intent(out) :: ierr
    end subroutine sol4st
    subroutine sol4vl(xe0, ue, iaxi, vol0, vol, ierr)
      import :: dp
      real(dp), intent(in) :: xe0(2,4), ue(2,4)
      integer, intent(in) :: iaxi
      real(dp), intent(out) :: vol0, vol
      integer, intent(out) :: ierr
    end subroutine sol4vl
  end interface

contains

  !> Node coordinates of a strongly distorted, non-parallelogram, convex quad lying in y > 0
  !> (so that it is valid for the axisymmetric element too), counter-clockwise.
  subroutine distorted_quad(xe)
    real(dp), intent(out) :: xe(2,4)   !< node coordinates [m]
    xe = reshape([0.0_dp, 0.3_dp,  1.2_dp, 0.5_dp,  0.9_dp, 1.4_dp,  0.1_dp, 1.0_dp], [2,4])
  end subroutine distorted_quad

  !> A strongly deformed element state: u = (F0 - I) X + a quadratic part + a translation,
  !> F0 = R(40 deg) [2 0.5; 0.1 1.2]; v a non-uniform velocity field (solid tangent tests).
  subroutine strong_state(xe0, ue, ve)
    real(dp), intent(in) :: xe0(2,4)     !< reference coordinates [m]
    real(dp), intent(out) :: ue(2,4)     !< nodal displacements [m]
    real(dp), intent(out) :: ve(2,4)     !< nodal velocities [m/s]
    real(dp) :: f0(2,2), rot(2,2)
    integer :: a
    rot = rotation(40.0_dp)
    f0 = matmul(rot, reshape([2.0_dp, 0.1_dp, 0.5_dp, 1.2_dp], [2,2]))
    do a = 1, 4
      ue(:,a) = matmul(f0, xe0(:,a)) - xe0(:,a)
      ue(1,a) = ue(1,a) + 0.15_dp*xe0(2,a)**2 - 0.2_dp
      ue(2,a) = ue(2,a) - 0.1_dp*xe0(1,a)*xe0(2,a) + 0.8_dp
      ve(1,a) = 0.4_dp + 0.3_dp*xe0(1,a) - 0.5_dp*xe0(2,a)**2
      ve(2,a) = -0.2_dp + 0.6_dp*xe0(1,a)*xe0(2,a) + 0.1_dp*a
    end do
  end subroutine strong_state

  !> 2x2 rotation by deg degrees.
  pure function rotation(deg) result(rot)
    real(dp), intent(in) :: deg          !< angle [deg]
    real(dp) :: rot(2,2)
    rot = reshape([cos(deg*pi/180.0_dp), sin(deg*pi/180.0_dp), &
                   -sin(deg*pi/180.0_dp), cos(deg*pi/180.0_dp)], [2,2])
  end function rotation

  !> Identity stretches at the four Gauss points (SOL4QR on a stress-free reference = SOL4Q).
  subroutine identity_stretch(vre)
    real(dp), intent(out) :: vre(3,3,4)  !< V0 = I [-]
    integer :: g, i
    vre = 0.0_dp
    do g = 1, 4
      do i = 1, 3
        vre(i,i,g) = 1.0_dp
      end do
    end do
  end subroutine identity_stretch

  !> Area and first moments (int x dA, int y dA) of a quadrilateral (shoelace and polygon-centroid
  !> formulas; the centroid is moment/area).
  subroutine quad_area_moment(x, area, moment)
    real(dp), intent(in) :: x(2,4)       !< vertices, counter-clockwise [m]
    real(dp), intent(out) :: area        !< area [m^2]
    real(dp), intent(out) :: moment(2)   !< (int x dA, int y dA) [m^3]
    real(dp) :: cr
    integer :: k, k1
    area = 0.0_dp
    moment = 0.0_dp
    do k = 1, 4
      k1 = mod(k, 4) + 1
      cr = x(1,k)*x(2,k1) - x(1,k1)*x(2,k)
      area = area + 0.5_dp*cr
      moment = moment + cr*(x(:,k) + x(:,k1))/6.0_dp
    end do
  end subroutine quad_area_moment

  !> Nodal mesh velocity of an element's nodes for the fluid tangent tests: 0 (iw = 0), or of the
  !> size of v and different at every node a (iw = 1):
  !> w = (0.6 - 0.2 y + 0.07 a, -0.3 + 0.25 x - c a^2), c = a2_coef.
  subroutine varied_mesh_velocity(iw, a2_coef, xe, we)
    integer, intent(in) :: iw                        !< 0 fixed mesh, 1 moving mesh
    real(dp), intent(in) :: a2_coef                  !< c, coefficient of a^2 in w_y [m/s]
    real(dp), intent(in) :: xe(:,:)                  !< node coordinates (2, nodes) [m]
    real(dp), intent(out) :: we(2,size(xe,2))        !< nodal mesh velocity [m/s]
    integer :: a
    we = 0.0_dp
    if (iw == 0) return
    do a = 1, size(xe,2)
      we(1,a) = 0.6_dp - 0.2_dp*xe(2,a) + 0.07_dp*a
      we(2,a) = -0.3_dp + 0.25_dp*xe(1,a) - a2_coef*a**2
    end do
  end subroutine varied_mesh_velocity

  !> The two states of a central difference in nodal dof k of x (dof order: the size(x,1)
  !> components of node 1, then of node 2, ...): xp, xm = x with that dof moved by +dlt, -dlt,
  !> dlt = rel_step * max(|x_k|, 1).
  subroutine central_pair(x, k, rel_step, xp, xm, dlt)
    real(dp), intent(in) :: x(:,:)                         !< nodal values
    integer, intent(in) :: k                               !< the dof, 1 .. size(x)
    real(dp), intent(in) :: rel_step                       !< relative step [-]
    real(dp), intent(out) :: xp(size(x,1),size(x,2))       !< x + dlt e_k
    real(dp), intent(out) :: xm(size(x,1),size(x,2))       !< x - dlt e_k
    real(dp), intent(out) :: dlt                           !< the step
    integer :: a, i
    a = (k - 1)/size(x,1) + 1
    i = k - size(x,1)*(a - 1)
    dlt = rel_step*max(abs(x(i,a)), 1.0_dp)
    xp = x
    xm = x
    xp(i,a) = x(i,a) + dlt
    xm(i,a) = x(i,a) - dlt
  end subroutine central_pair

  !> Relative errors of the tangents of SOL4QR at one state against central differences:
  !> e(1) SKU = dFINT/dUE, e(2) SKV = dFINT/dVE (elastic materials: |SKV| + |FD| relative to
  !> SKU, both must vanish), e(3) GVOL = dCVOL/dUE and e(4) GVOL = dFINT/dPE (incompressible
  !> formulation only, else 0), each max|K - K_fd| / max|K|; also the mass matrix of the state.
  subroutine fd_tangent_errors(xe0, ue, ve, pe, prm, iopt, vre, rel_step, vel_step, e, sm, ierr)
    real(dp), intent(in) :: xe0(2,4), ue(2,4), ve(2,4)  !< reference [m], state [m, m/s]
    real(dp), intent(in) :: pe, prm(8), vre(3,3,4)      !< pressure [Pa], parameters, V0 [-]
    integer, intent(in) :: iopt(8)                      !< options
    real(dp), intent(in) :: rel_step                    !< FD step in UE and PE, relative [-]
    real(dp), intent(in) :: vel_step                    !< FD step in VE, relative [-]
    real(dp), intent(out) :: e(4)                       !< relative errors [-]
    real(dp), intent(out) :: sm(8,8)                    !< SM at the state [kg/m; kg/rad]
    integer, intent(out) :: ierr                        !< IERR of SOL4QR at the state
    real(dp) :: fint(8), sku(8,8), skv(8,8), fb(8), gvol(8), cvol, smd(8,8)
    real(dp) :: fp(8), fm(8), kd(8,8), ks(8,8), kv(8,8), gd(8), gp(8), cp, cm, up(2,4), um(2,4)
    real(dp) :: dlt
    integer :: m, ierr2
    e = 0.0_dp
    call sol4qr(xe0, ue, ve, pe, prm, iopt, vre, fint, sku, skv, sm, fb, gvol, cvol, ierr)
    if (ierr /= 0) return
    do m = 1, 8
      call central_pair(ue, m, rel_step, up, um, dlt)
      call sol4qr(xe0, up, ve, pe, prm, iopt, vre, fp, ks, kv, smd, fb, gp, cp, ierr2)
      call sol4qr(xe0, um, ve, pe, prm, iopt, vre, fm, ks, kv, smd, fb, gp, cm, ierr2)
      kd(:,m) = (fp - fm)/(2.0_dp*dlt)
      gd(m) = (cp - cm)/(2.0_dp*dlt)
    end do
    e(1) = maxval(abs(kd - sku))/maxval(abs(sku))
    if (iopt(3) == 2) e(3) = maxval(abs(gd - gvol))/maxval(abs(gvol))
    do m = 1, 8
      call central_pair(ve, m, vel_step, up, um, dlt)
      call sol4qr(xe0, ue, up, pe, prm, iopt, vre, fp, ks, kv, smd, fb, gp, cp, ierr2)
      call sol4qr(xe0, ue, um, pe, prm, iopt, vre, fm, ks, kv, smd, fb, gp, cm, ierr2)
      kd(:,m) = (fp - fm)/(2.0_dp*dlt)
    end do
    if (iopt(1) == 3) then
      e(2) = maxval(abs(kd - skv))/maxval(abs(skv))
    else
      e(2) = (maxval(abs(kd)) + maxval(abs(skv)))/maxval(abs(sku))
    end if
    if (iopt(3) == 2) then
      dlt = rel_step*abs(pe)
      call sol4qr(xe0, ue, ve, pe + dlt, prm, iopt, vre, fp, ks, kv, smd, fb, gp, cp, ierr2)
      call sol4qr(xe0, ue, ve, pe - dlt, prm, iopt, vre, fm, ks, kv, smd, fb, gp, cm, ierr2)
      e(4) = maxval(abs((fp - fm)/(2.0_dp*dlt) - gvol))/maxval(abs(gvol))
    end if
  end subroutine fd_tangent_errors

  !> The 9-node element with the corners of distorted_quad, midside nodes at the midpoints of the
  !> sides and node 9 at the mean of the corners: straight sides, a bilinear (non-affine) map, so
  !> every polynomial of degree 2 in x, y lies in its isoparametric Q2 space. SHP9Q node order.
  subroutine straight_quad9(xe)
    real(dp), intent(out) :: xe(2,9)   !< node coordinates [m]
    integer :: k
    call distorted_quad(xe(:,1:4))
    do k = 1, 4
      xe(:,k+4) = 0.5_dp*(xe(:,k) + xe(:,mod(k,4)+1))
    end do
    xe(:,9) = 0.25_dp*sum(xe(:,1:4), dim=2)
  end subroutine straight_quad9

  !> straight_quad9 with curved sides: every midside node moved off its chord (by 6-12 % of the
  !> side length, outwards and inwards) and node 9 moved off the centre; a biquadratic map, still
  !> in y > 0 and with det J > 0 throughout. SHP9Q node order.
  subroutine curved_quad9(xe)
    real(dp), intent(out) :: xe(2,9)   !< node coordinates [m]
    call straight_quad9(xe)
    xe(:,5) = xe(:,5) + [0.03_dp, -0.08_dp]
    xe(:,6) = xe(:,6) + [0.07_dp, 0.02_dp]
    xe(:,7) = xe(:,7) + [-0.02_dp, -0.06_dp]
    xe(:,8) = xe(:,8) + [-0.05_dp, 0.03_dp]
    xe(:,9) = xe(:,9) + [0.04_dp, -0.03_dp]
  end subroutine curved_quad9

  !> The 9-node test element: igeo = 0 straight_quad9, 1 curved_quad9.
  subroutine quad9_element(igeo, xe)
    integer, intent(in) :: igeo          !< 0 straight-sided distorted, 1 curved
    real(dp), intent(out) :: xe(2,9)     !< node coordinates [m]
    if (igeo == 0) then
      call straight_quad9(xe)
    else
      call curved_quad9(xe)
    end if
  end subroutine quad9_element

  !> Stop the test with a failure (exit 1) if the kernel named who returned an error code.
  subroutine stop_on_ierr(ierr, who)
    integer, intent(in) :: ierr            !< error code returned by the kernel
    character(len=*), intent(in) :: who    !< kernel name
    if (ierr /= 0) then
      write(*,'(a,a,a,i3)') 'FAIL: ', who, ' returned IERR =', ierr
      call exit(1)
    end if
  end subroutine stop_on_ierr

  !> A point of side k of a 9-node element (SHP9Q order; side k runs counter-clockwise from corner
  !> k through midside node k+4 to the next corner), at the 1-D reference coordinate s in [-1,1]:
  !> its local nodes, their 1-D quadratic shape functions (the traces of the N_a), the position
  !> and dx/ds. The outward normal times ds is (dy/ds, -dx/ds) ds.
  subroutine quad9_edge(xe, k, s, nodes, sl, x, dxds)
    real(dp), intent(in) :: xe(2,9)     !< node coordinates [m]
    integer, intent(in) :: k            !< side, 1..4
    real(dp), intent(in) :: s           !< reference coordinate on the side [-]
    integer, intent(out) :: nodes(3)    !< local nodes at s = -1, 0, 1
    real(dp), intent(out) :: sl(3)      !< their shape functions at s [-]
    real(dp), intent(out) :: x(2)       !< position [m]
    real(dp), intent(out) :: dxds(2)    !< tangent dx/ds [m]
    real(dp) :: dl(3)
    integer :: j
    nodes = [k, k + 4, mod(k,4) + 1]
    sl = [0.5_dp*s*(s - 1.0_dp), 1.0_dp - s*s, 0.5_dp*s*(s + 1.0_dp)]
    dl = [s - 0.5_dp, -2.0_dp*s, s + 0.5_dp]
    x = 0.0_dp
    dxds = 0.0_dp
    do j = 1, 3
      x = x + sl(j)*xe(:,nodes(j))
      dxds = dxds + dl(j)*xe(:,nodes(j))
    end do
  end subroutine quad9_edge

  !> Solve A x = b by Gaussian elimination with partial pivoting (b is overwritten by x).
  subroutine dense_solve(n, a, b)
    integer, intent(in) :: n            !< order
    real(dp), intent(inout) :: a(n,n)   !< matrix, destroyed
    real(dp), intent(inout) :: b(n)     !< right-hand side in, solution out
    real(dp) :: rowt(n), t, f
    integer :: k, p, i
    do k = 1, n
      p = k - 1 + maxloc(abs(a(k:n,k)), dim=1)
      if (a(p,k) == 0.0_dp) then
        write(*,'(a)') 'FAIL: singular system in dense_solve'
        call exit(1)
      end if
      if (p /= k) then
        rowt = a(k,:)
        a(k,:) = a(p,:)
        a(p,:) = rowt
        t = b(k)
        b(k) = b(p)
        b(p) = t
      end if
      do i = k + 1, n
        f = a(i,k)/a(k,k)
        if (f /= 0.0_dp) then
          a(i,k:n) = a(i,k:n) - f*a(k,k:n)
          b(i) = b(i) - f*b(k)
        end if
      end do
    end do
    do k = n, 1, -1
      b(k) = (b(k) - dot_product(a(k,k+1:n), b(k+1:n)))/a(k,k)
    end do
  end subroutine dense_solve

  !> Net outflow int v.n ds and flux scale int |v.n| ds (times r if axisymmetric) of the nodal
  !> velocity field ve through the four three-node sides of a 9-node element, 3-point Gauss per side
  !> (exact for the polynomial integrands of straight and curved sides).
  subroutine quad9_outflow(xe, ve, iaxi, outflow, flux)
    real(dp), intent(in) :: xe(2,9), ve(2,9)   !< nodes [m], nodal velocities [m/s]
    integer, intent(in) :: iaxi                !< 0 planar, 1 axisymmetric
    real(dp), intent(out) :: outflow, flux     !< [m^2/s; m^3/s per rad]
    real(dp) :: sg(3), wg(3), sl(3), xs(2), dxds(2), vs(2), vn
    integer :: k, ig, j, nodes(3), ie
    call gauss1(3, sg, wg, ie)
    outflow = 0.0_dp
    flux = 0.0_dp
    do k = 1, 4
      do ig = 1, 3
        call quad9_edge(xe, k, sg(ig), nodes, sl, xs, dxds)
        vs = 0.0_dp
        do j = 1, 3
          vs = vs + sl(j)*ve(:,nodes(j))
        end do
        vn = wg(ig)*(vs(1)*dxds(2) - vs(2)*dxds(1))
        if (iaxi == 1) vn = vn*xs(2)
        outflow = outflow + vn
        flux = flux + abs(vn)
      end do
    end do
  end subroutine quad9_outflow

  !> Add an element's residual and tangent to the global arrays (dense, test-only): rhs = -R, ak = K.
  subroutine scatter_element(dofs, ske, re, ak, rhs)
    integer, intent(in) :: dofs(:)                          !< global dof of each element unknown
    real(dp), intent(in) :: ske(size(dofs),size(dofs))      !< element tangent
    real(dp), intent(in) :: re(size(dofs))                  !< element residual
    real(dp), intent(inout) :: ak(:,:)                      !< global tangent
    real(dp), intent(inout) :: rhs(:)                       !< global right-hand side -R
    integer :: a
    do a = 1, size(dofs)
      rhs(dofs(a)) = rhs(dofs(a)) - re(a)
      ak(dofs(a),dofs) = ak(dofs(a),dofs) + ske(a,:)
    end do
  end subroutine scatter_element

  !> One Newton update of the assembled system: Dirichlet rows (fixed dofs keep their values) made
  !> identity rows with zero right-hand side, K du = -R solved densely, u = u + du; rhs returns du.
  subroutine newton_update(fixed, ak, rhs, u)
    logical, intent(in) :: fixed(:)                !< prescribed dofs
    real(dp), intent(inout) :: ak(:,:)             !< global tangent, destroyed
    real(dp), intent(inout) :: rhs(:)              !< -R in, du out
    real(dp), intent(inout) :: u(:)                !< unknowns, updated
    integer :: a
    do a = 1, size(u)
      if (fixed(a)) then
        ak(a,:) = 0.0_dp
        ak(a,a) = 1.0_dp
        rhs(a) = 0.0_dp
      end if
    end do
    call dense_solve(size(u), ak, rhs)
    u = u + rhs
  end subroutine newton_update

  !> Nodes of an n x n grid of straight-sided 9-node quads: (2n+1)^2 nodes, node (i,j), i, j = 0..2n,
  !> numbered j*(2n+1)+i+1 (corners at even i and j). With place_corners the corners are those of
  !> the square [0,1] x [y0,y0+1], the interior ones moved alternately by 0.2 h in x and 0.15 h in y
  !> (h = 1/n; no element is a parallelogram); without, the corners already in xn are kept. Midside
  !> nodes are then put at the midpoints of the sides and centre nodes at the means of the corners.
  subroutine quad9_grid_nodes(n, y0, place_corners, xn)
    integer, intent(in) :: n                 !< elements per direction
    real(dp), intent(in) :: y0               !< lower side of the square [m]
    logical, intent(in) :: place_corners     !< set the corner nodes (else keep them)
    real(dp), intent(inout) :: xn(:,:)       !< node coordinates (2, (2n+1)^2) [m]
    integer :: i, j, m
    real(dp) :: h
    m = 2*n + 1
    h = 1.0_dp/n
    if (place_corners) then
      do j = 0, 2*n, 2
        do i = 0, 2*n, 2
          xn(:,j*m+i+1) = [0.5_dp*i*h, y0 + 0.5_dp*j*h]
          if (i > 0 .and. i < 2*n .and. j > 0 .and. j < 2*n) xn(:,j*m+i+1) = xn(:,j*m+i+1) &
            + [0.2_dp*h*(-1)**((i+j)/2), 0.15_dp*h*(-1)**(i/2)]
        end do
      end do
    end if
    do j = 0, 2*n
      do i = 0, 2*n
        if (mod(i,2) == 1 .and. mod(j,2) == 0) xn(:,j*m+i+1) = 0.5_dp*(xn(:,j*m+i) + xn(:,j*m+i+2))
        if (mod(i,2) == 0 .and. mod(j,2) == 1) xn(:,j*m+i+1) = 0.5_dp*(xn(:,(j-1)*m+i+1) + xn(:,(j+1)*m+i+1))
      end do
    end do
    do j = 1, 2*n, 2
      do i = 1, 2*n, 2
        xn(:,j*m+i+1) = 0.25_dp*(xn(:,(j-1)*m+i) + xn(:,(j-1)*m+i+2) + xn(:,(j+1)*m+i) + xn(:,(j+1)*m+i+2))
      end do
    end do
  end subroutine quad9_grid_nodes

  !> Global node numbers of element (ie, je) of quad9_grid_nodes' grid, SHP9Q order.
  function quad9_grid_element(n, ie, je) result(nodes)
    integer, intent(in) :: n, ie, je     !< elements per direction; element indices 0..n-1
    integer :: nodes(9)
    integer :: m, i, j
    m = 2*n + 1
    i = 2*ie
    j = 2*je
    nodes = [j*m+i+1, j*m+i+3, (j+2)*m+i+3, (j+2)*m+i+1, j*m+i+2, (j+1)*m+i+3, (j+2)*m+i+2, &
             (j+1)*m+i+1, (j+1)*m+i+2]
  end function quad9_grid_element

  !> End a test: print 'FAIL: n checks failed' and exit 1 if nfail > 0, else print 'PASS'.
  subroutine finish_checks(nfail)
    integer, intent(in) :: nfail  !< failed checks
    if (nfail /= 0) then
      write(*,'(a,i3,a)') 'FAIL: ', nfail, ' checks failed'
      call exit(1)
    end if
    write(*,'(a)') 'PASS'
  end subroutine finish_checks

  !> Print one check line (what, measured, tolerance, PASS/FAIL) and count a failure.
  subroutine check_le(what, measured, tol, nfail)
    character(len=*), intent(in) :: what   !< description of the check, with its reference
    real(dp), intent(in) :: measured       !< measured deviation (same unit as tol)
    real(dp), intent(in) :: tol            !< tolerance: pass when measured <= tol
    integer, intent(inout) :: nfail        !< failure counter, incremented on failure
    character(len=4) :: verdict
    if (measured <= tol) then
      verdict = 'PASS'
    else
      verdict = 'FAIL'
      nfail = nfail + 1
    end if
    write(*,'(a,1x,a,": measured ",es10.3,"  tol ",es9.2)') verdict, what, measured, tol
  end subroutine check_le

end module pakf77_test_kit
