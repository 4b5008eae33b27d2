!> Purpose: the new cell mesh and the state transfer of solid_remesh on the CTC's half disk
!> (axisymmetric O-grid, radius 5 um, centre on the axis, CONTOUR 48 = 25 contour nodes from
!> pole to pole, 3 layers). Each check prints what it measured; the tolerance follows.
!>  1. remesh_solid_interior after the volume-preserving stretch x = c + F (X - c),
!>     F = diag(1/s^2, s), hoop s, s = 0.6: the contour nodes are the old current contour
!>     points (exactly: they are copied) in the same order; no quad has a corner with a
!>     non-positive cross product; the r-weighted volume of the quads (2x2 Gauss, exact on
!>     straight-sided quads) equals that of the contour polygon closed by the axis (1e-12
!>     relative: rounding only); edge sets 'contour' (contour order) and 'axis' (y = 0, from the
!>     last pole to the first), every boundary edge an edge of exactly one quad with the quad on
!>     its left and every such edge a boundary edge; the work files removed.
!>  2. transfer_solid_state from the built mesh (V0 = I) with that homogeneous F and with a
!>     sheared one, F = [1/s^2 0.4; 0 s] (both det F = 1 with the hoop s, both keep the axis):
!>     V0_new = sqrt(F F^T) at every new Gauss point (reference: an eigen-decomposition),
!>     det V0_new = 1, a linear velocity field v = A x + c reproduced, the uniform pressure kept
!>     (1e-12: exact maps, rounding only); the stored shear strain int (tr b_iso - 3) dV the
!>     same before and after (transfer_stats, 1e-12 relative).
!>  3. SOL4SR on every new element (u = 0, the transferred v, p, V0) gives SOL4ST's Cauchy stress
!>     on the old elements (neo-Hookean + Kelvin-Voigt, incompressible Q1-P0), 1e-10 relative.
!>  4. A non-homogeneous map phi = phi2(phi1(X)) that keeps the axis (phi1: r = R (1 + beta
!>     (Z - cx) / R0); phi2: z = z' + alpha r^2 / R0): old -> new1 after phi1, new1 -> new2
!>     after phi2 (V0 of new1 carried on), at the Gauss points of new2 the transferred b = V0^2
!>     against the exact b = grad phi grad phi^T (hoop (r/R)^2), for CONTOUR 96 / LAYERS 6 and
!>     192 / 12: the RMS error over the Gauss points must fall with the expected first order in
!>     the mean quad size h of new2 (bilinear gradients away from the element centre are O(h));
!>     required observed order >= 0.8. The largest error and its order are printed too (on
!>     these unstructured meshes it is noisier: from 48 to 96 it fell by 11 % only, from 96 to
!>     192 and to 384 at order 1.2 and 1.0). The stored shear strain energy int (tr b_iso - 3)
!>     dV (transfer_stats) kept by the two transfers: |loss| <= 1e-6 (SOLBER puts back
!>     what the element means lose; without it they lose 3.0e-3 and 9.6e-4, order 2.07;
!>     with it -1.9e-7 and -4.4e-8, a gain at the level of the stretch roots' rounding).
!>  5. A new mesh node far outside the old mesh gives ok = .false. and a message; an axis node
!>     moved 1e-3 R below the axis is clamped onto the old mesh and counted (ok); a contour node
!>     moved 0.06 R outwards (0.3 um, about 0.3 element diameters) is refused, but clamped with
!>     outside_slack = 0.08 R (the pocket of a cut crease, contour_creases); a contour that
!>     crosses the axis makes meshgen fail: ok = .false. and the work files kept.
!>  6. A full disk in plane strain (closed contour, CONTOUR 48), x = c + F (X - c) with a
!>     rotating F of det 1: contour kept exactly, corners positive, area = polygon area (1e-12),
!>     every contour edge in set 'contour' with the quad on its left; transfer (incompressible)
!>     V0_new = sqrt(F F^T) in plane, out-of-plane stretch 1, det 1 (1e-12).
program test_solid_remesh
  use pakfsi_kinds, only: dp
  use api_test_kit, only: check_report, finish_checks
  use model_types, only: solid_spec, shape_disk
  use mesh_types, only: solid_mesh
  use solid_meshes, only: build_solid_mesh, edge_set_index
  use solid_remesh, only: remesh_solid_interior, transfer_solid_state, transfer_stats
  use quad_quality, only: worst_corner
  use pak_kernels, only: sol4st, sol4sr, sol4vl
  implicit none
  real(dp), parameter :: radius = 5.0e-6_dp, cx = 2.0e-5_dp, s = 0.6_dp, shear = 0.4_dp
  real(dp), parameter :: beta = 0.3_dp, alpha = 0.5_dp
  real(dp), parameter :: p0 = -50.0_dp                    ! element pressure PE [Pa]
  real(dp), parameter :: prm(8) = [1000.0_dp, 1000.0_dp, 0.5_dp, 0.1_dp, 0.0_dp, 0.0_dp, &
       0.0_dp, 0.0_dp]                                     ! rho, E [Pa], nu, eta [Pa s]
  integer, parameter :: iopt(8) = [3, 1, 2, 0, 0, 0, 0, 0] ! NH + KV, axisymmetric, Q1-P0
  type(solid_mesh) :: built, new
  real(dp), allocatable :: x(:,:)
  real(dp) :: f(2, 2), err(2), err_max(2), h(2), order, loss(2)
  integer :: nfail
  logical :: ok
  character(len=400) :: why

  nfail = 0
  call build_half_disk(48, 3, built)
  print '(a,i0,a,i0,a,i0,a)', '      built half disk: ', built%nnode, ' nodes, ', built%nelem, &
       ' quads, ', size(built%contour), ' contour nodes'

  ! ---------------------------------------------------------------- 1. remesh
  f = reshape([1.0_dp / s**2, 0.0_dp, 0.0_dp, s], [2, 2])
  x = affine(built%x0, f)
  call remesh_solid_interior(built, x(:, built%contour), '.', 'test 1', new, ok, why)
  call check('1. remesh succeeds', merge(0.0_dp, 1.0_dp, ok), 0.0_dp, nfail)
  if (.not. ok) then
     print '(a)', '      why: '//trim(why)
     call finish_checks('test_solid_remesh', nfail)
  end if
  call check_remeshed(built, x, new, nfail)

  ! ---------------------------------------------------------------- 2., 3. homogeneous transfer
  call check_homogeneous('diag', f, built, new, nfail)
  f(1, 2) = shear
  x = affine(built%x0, f)
  call remesh_solid_interior(built, x(:, built%contour), '.', 'test 2 (sheared)', new, ok, why)
  call check('2. sheared: remesh succeeds', merge(0.0_dp, 1.0_dp, ok), 0.0_dp, nfail)
  if (ok) call check_homogeneous('sheared', f, built, new, nfail)

  ! ---------------------------------------------------------------- 4. convergence
  call two_step_errors(96, 6, nfail, err(1), err_max(1), h(1), loss(1))
  call two_step_errors(192, 12, nfail, err(2), err_max(2), h(2), loss(2))
  order = log(err(1) / err(2)) / log(h(1) / h(2))
  print '(a,2es10.3,a,f5.2)', '      4. RMS over the Gauss points of |b - b_exact| / |b_exact|: ', &
       err, '; observed order ', order
  print '(a,2es10.3,a,f5.2)', '      4. largest |b - b_exact| / |b_exact|:                    ', &
       err_max, '; observed order ', log(err_max(1) / err_max(2)) / log(h(1) / h(2))
  call check('4. RMS error falls at first order in h (0.8 - order)', &
       max(0.0_dp, 0.8_dp - order), 0.0_dp, nfail)
  order = log(loss(1) / loss(2)) / log(h(1) / h(2))
  print '(a,2es10.3,a,f5.2)', '      4. shear strain energy lost by the two transfers:        ', &
       loss, '; observed order ', order
  call check('4. shear strain energy kept by both transfers (|loss|)', maxval(abs(loss)), &
       1.0e-6_dp, nfail)

  ! ---------------------------------------------------------------- 5. failure paths
  call check_failures(built, nfail)

  ! ---------------------------------------------------------------- 6. full disk, plane strain
  call check_plane_disk(nfail)

  call finish_checks('test_solid_remesh', nfail)

contains

  !> check_report with the tolerance in the line: "<name> [tol <tol>] <measured>".
  subroutine check(name, err, tol, nfail)
    character(len=*), intent(in) :: name
    real(dp), intent(in)         :: err, tol
    integer, intent(inout)       :: nfail
    character(len=12) :: t
    write (t, '(es9.2)') tol
    call check_report(name//' [tol '//trim(adjustl(t))//']', err, tol, nfail)
  end subroutine check

  !> The half disk of radius `radius` centred at (cx, 0) with CONTOUR nc and LAYERS nl.
  subroutine build_half_disk(nc, nl, mesh)
    integer, intent(in)           :: nc, nl
    type(solid_mesh), intent(out) :: mesh
    type(solid_spec) :: spec
    spec%name = 'cell'
    spec%shape = shape_disk
    spec%center = [cx, 0.0_dp]
    spec%radius = radius
    spec%n_contour = nc
    spec%n_layers = nl
    call build_solid_mesh(spec, .true., mesh)
    mesh%x_built = mesh%x0
  end subroutine build_half_disk

  !> x = c + F (X - c), c = (cx, 0), for every column of x0.
  pure function affine(x0, fm) result(x)
    real(dp), intent(in) :: x0(:,:), fm(2, 2)
    real(dp) :: x(2, size(x0, 2))
    integer :: i
    do i = 1, size(x0, 2)
       x(:, i) = [cx, 0.0_dp] + matmul(fm, x0(:, i) - [cx, 0.0_dp])
    end do
  end function affine

  !> Checks 1 on the remeshed new of mesh `old` in positions x.
  subroutine check_remeshed(old, x, new, nfail)
    type(solid_mesh), intent(in) :: old, new
    real(dp), intent(in)         :: x(:,:)
    integer, intent(inout)       :: nfail
    real(dp) :: e, vol_mesh, vol_poly
    character(len=*), parameter :: work_files(4) = [character(len=17) :: 'solid_remesh.pslg', &
         'solid_remesh.tri', 'solid_remesh.quad', 'solid_remesh.log']
    integer :: k, icont, iaxis
    logical :: exists, any_file
    print '(a,i0,a,i0,a,f6.3)', '      new mesh: ', new%nnode, ' nodes, ', new%nelem, &
         ' quads, worst corner sine ', worst_corner(new%conn, new%x0)
    call check('1. same number of contour nodes', &
         real(abs(size(new%contour) - size(old%contour)), dp), 0.0_dp, nfail)
    e = contour_shift(old, x, new)
    call check('1. contour nodes = old current contour points, same order (rel.)', &
         e / maxval(abs(x)), 1.0e-15_dp, nfail)
    call check('1. x_built = x0', maxval(abs(new%x_built - new%x0)), 0.0_dp, nfail)
    call check('1. every corner positive (1 - [worst sine > 0])', &
         merge(0.0_dp, 1.0_dp, worst_corner(new%conn, new%x0) > 0.0_dp), 0.0_dp, nfail)
    vol_mesh = reference_volume(new, 1)
    vol_poly = polygon_r_volume(x(:, old%contour))
    print '(a,es22.15,a,es22.15,a)', '      r-weighted volume: quads ', vol_mesh, &
         ', contour polygon ', vol_poly, ' m^3/rad'
    call check('1. r-weighted volume = polygon volume (rel.)', &
         abs(vol_mesh - vol_poly) / vol_poly, 1.0e-12_dp, nfail)
    icont = edge_set_index(new, 'contour')
    iaxis = edge_set_index(new, 'axis')
    call check('1. edge sets contour and axis present', &
         merge(0.0_dp, 1.0_dp, icont > 0 .and. iaxis > 0), 0.0_dp, nfail)
    call check('1. contour edges in contour order, axis edges on y = 0 towards +x', &
         real(bad_set_edges(new, icont, iaxis), dp), 0.0_dp, nfail)
    call check('1. boundary edges = single-quad edges, quad on the left', &
         real(bad_boundary_edges(new), dp), 0.0_dp, nfail)
    any_file = .false.
    do k = 1, size(work_files)
       inquire (file=trim(work_files(k)), exist=exists)
       any_file = any_file .or. exists
    end do
    call check('1. work files removed', merge(1.0_dp, 0.0_dp, any_file), 0.0_dp, nfail)
  end subroutine check_remeshed

  !> Largest coordinate difference between the new mesh's contour nodes and the old mesh's
  !> current contour points x(:, old%contour), taken in the same order [m].
  real(dp) function contour_shift(old, x, new) result(e)
    type(solid_mesh), intent(in) :: old, new  !< the mesh before and after the remesh
    real(dp), intent(in)         :: x(:,:)    !< current coordinates of the old mesh [m]
    integer :: k
    e = 0.0_dp
    do k = 1, size(old%contour)
       e = max(e, maxval(abs(new%x0(:, new%contour(k)) - x(:, old%contour(k)))))
    end do
  end function contour_shift

  !> Sum of SOL4VL's reference volumes over the elements of a mesh: the area [m^2] (iaxi = 0) or
  !> the r-weighted volume [m^3/rad] (iaxi = 1) of the quads at x0.
  real(dp) function reference_volume(mesh, iaxi) result(v)
    type(solid_mesh), intent(in) :: mesh  !< the mesh
    integer, intent(in)          :: iaxi  !< 0 plane, 1 axisymmetric
    real(dp) :: vol0, vol, ue(2, 4)
    integer :: k, ierr
    v = 0.0_dp
    ue = 0.0_dp
    do k = 1, mesh%nelem
       call sol4vl(mesh%x0(:, mesh%conn(:, k)), ue, iaxi, vol0, vol, ierr)
       v = v + vol0
    end do
  end function reference_volume

  !> int y dA over the polygon xc (from axis to axis, closed by the axis) [m^3/rad].
  pure real(dp) function polygon_r_volume(xc) result(v)
    real(dp), intent(in) :: xc(:,:)
    integer :: k, n, k1
    n = size(xc, 2)
    v = 0.0_dp
    do k = 1, n
       k1 = modulo(k, n) + 1
       v = v + (xc(1, k) * xc(2, k1) - xc(1, k1) * xc(2, k)) * (xc(2, k) + xc(2, k1))
    end do
    v = v / 6.0_dp
  end function polygon_r_volume

  !> Contour-set edges not from contour node k to k + 1 (or, without an axis set, from the last
  !> to the first); axis-set edges not on y = 0 or not towards +x; edges in neither set.
  integer function bad_set_edges(mesh, icont, iaxis) result(nbad)
    type(solid_mesh), intent(in) :: mesh
    integer, intent(in)          :: icont, iaxis
    integer :: e, ka, kb
    nbad = 0
    do e = 1, mesh%nedge
       associate (a => mesh%edge(1, e), b => mesh%edge(2, e))
         if (mesh%edge_set(e) == icont) then
            ka = findloc(mesh%contour, a, dim=1)
            kb = findloc(mesh%contour, b, dim=1)
            if (ka == 0 .or. .not. (kb == ka + 1 .or. (iaxis <= 0 .and. ka == size(mesh%contour) &
                 .and. kb == 1))) nbad = nbad + 1
         else if (mesh%edge_set(e) == iaxis) then
            if (mesh%x0(2, a) /= 0.0_dp .or. mesh%x0(2, b) /= 0.0_dp .or. &
                mesh%x0(1, b) <= mesh%x0(1, a)) nbad = nbad + 1
         else
            nbad = nbad + 1
         end if
       end associate
    end do
  end function bad_set_edges

  !> Boundary edges that are not an edge (a -> b counter-clockwise) of exactly one quad, plus
  !> quad edges used by one quad only that are not boundary edges.
  integer function bad_boundary_edges(mesh) result(nbad)
    type(solid_mesh), intent(in) :: mesh
    integer :: e, k, j, kk, uses, nsingle
    nbad = 0
    do e = 1, mesh%nedge
       uses = 0
       do j = 1, mesh%nelem
          do k = 1, 4
             if (mesh%conn(k, j) == mesh%edge(1, e) .and. &
                 mesh%conn(modulo(k, 4) + 1, j) == mesh%edge(2, e)) uses = uses + 1
             if (mesh%conn(k, j) == mesh%edge(2, e) .and. &
                 mesh%conn(modulo(k, 4) + 1, j) == mesh%edge(1, e)) uses = uses + 10
          end do
       end do
       if (uses /= 1) nbad = nbad + 1
    end do
    nsingle = 0
    do j = 1, mesh%nelem
       do k = 1, 4
          uses = 0
          do e = 1, mesh%nelem
             do kk = 1, 4
                if (mesh%conn(kk, e) == mesh%conn(modulo(k, 4) + 1, j) .and. &
                    mesh%conn(modulo(kk, 4) + 1, e) == mesh%conn(k, j)) uses = uses + 1
             end do
          end do
          if (uses == 0) nsingle = nsingle + 1
       end do
    end do
    nbad = nbad + abs(nsingle - mesh%nedge)
  end function bad_boundary_edges

  !> Checks 2 and 3 for the homogeneous map x = c + F (X - c) from the built mesh old onto new.
  subroutine check_homogeneous(label, fm, old, new, nfail)
    character(len=*), intent(in) :: label
    real(dp), intent(in)         :: fm(2, 2)
    type(solid_mesh), intent(in) :: old, new
    integer, intent(inout)       :: nfail
    real(dp), parameter :: a(2, 2) = reshape([300.0_dp, 0.0_dp, -120.0_dp, 150.0_dp], [2, 2])
    real(dp), parameter :: c(2) = [2.0e-3_dp, 0.0_dp]
    real(dp), allocatable :: u_old(:,:), v_old(:,:), p_old(:), vre_old(:,:,:,:)
    real(dp), allocatable :: v_new(:,:), p_new(:), vre_new(:,:,:,:)
    real(dp) :: vex(3, 3), e_v, e_det, e_vel, vscale, sig_ref(4), sig(4), e_sig, detf, ue(2, 4)
    type(transfer_stats) :: stats
    logical :: ok
    character(len=400) :: why
    integer :: i, e, ierr
    allocate (u_old(2, old%nnode), v_old(2, old%nnode), p_old(old%nelem), &
         vre_old(3, 3, 4, old%nelem))
    u_old = affine(old%x0, fm) - old%x0
    do i = 1, old%nnode
       v_old(:, i) = matmul(a, old%x0(:, i) + u_old(:, i)) + c
    end do
    p_old = p0
    vre_old = 0.0_dp
    do i = 1, 3
       vre_old(i, i, :, :) = 1.0_dp
    end do
    call transfer_solid_state(old, u_old, v_old, p_old, vre_old, .true., .true., new, v_new, &
         p_new, vre_new, stats, ok, why)
    call check('2. '//label//': transfer succeeds', merge(0.0_dp, 1.0_dp, ok), 0.0_dp, &
         nfail)
    if (.not. ok) then
       print '(a)', '      why: '//trim(why)
       return
    end if
    print '(a,i0,a,i0,a,es10.3)', '      points located: ', stats%n_points, ', outside: ', &
         stats%n_outside, ', largest det correction |c - 1|: ', stats%max_det_correction
    vex = 0.0_dp
    vex(1:2, 1:2) = spd_root_eigen(matmul(fm, transpose(fm)))
    vex(3, 3) = fm(2, 2)
    call stretch_errors(vre_new, vex, e_v, e_det)
    call check('2. '//label//': V0_new = sqrt(F F^T) at every Gauss point', e_v, &
         1.0e-12_dp, nfail)
    call check('2. '//label//': det V0_new = 1', e_det, 1.0e-12_dp, nfail)
    vscale = maxval(abs(v_old))
    e_vel = 0.0_dp
    do i = 1, new%nnode
       e_vel = max(e_vel, maxval(abs(v_new(:, i) - matmul(a, new%x0(:, i)) - c)))
    end do
    call check('2. '//label//': linear velocity field transferred (rel.)', e_vel / vscale, &
         1.0e-12_dp, nfail)
    call check('2. '//label//': uniform pressure kept (rel.)', &
         maxval(abs(p_new - p0)) / abs(p0), 1.0e-12_dp, nfail)
    print '(a,2es12.4)', '      shear strain before / after: ', stats%strain_before, &
         stats%strain_after
    call check('2. '//label//': shear strain energy kept (rel.)', abs(stats%strain_after - &
         stats%strain_before) / stats%strain_before, 1.0e-12_dp, nfail)
    ! 3. Stress consistency with the element routines.
    call sol4st(old%x0(:, old%conn(:, 1)), u_old(:, old%conn(:, 1)), v_old(:, old%conn(:, 1)), &
         p_old(1), prm, iopt, sig_ref, detf, ierr)
    e_sig = real(ierr, dp)
    do e = 1, old%nelem
       call sol4st(old%x0(:, old%conn(:, e)), u_old(:, old%conn(:, e)), &
            v_old(:, old%conn(:, e)), p_old(e), prm, iopt, sig, detf, ierr)
       e_sig = max(e_sig, maxval(abs(sig - sig_ref)) / maxval(abs(sig_ref)) + ierr)
    end do
    print '(a,4es12.4,a)', '      SOL4ST on the old elements: sigma = ', sig_ref, ' Pa'
    call check('3. '//label//': old elements all give that stress (rel.)', e_sig, &
         1.0e-10_dp, nfail)
    ue = 0.0_dp
    e_sig = 0.0_dp
    do e = 1, new%nelem
       call sol4sr(new%x0(:, new%conn(:, e)), ue, v_new(:, new%conn(:, e)), p_new(e), prm, iopt, &
            vre_new(:, :, :, e), sig, detf, ierr)
       e_sig = max(e_sig, maxval(abs(sig - sig_ref)) / maxval(abs(sig_ref)) + ierr)
    end do
    call check('3. '//label//': SOL4SR on the new elements = SOL4ST on the old (rel.)', &
         e_sig, 1.0e-10_dp, nfail)
  end subroutine check_homogeneous

  !> sqrt of a 2x2 SPD matrix by its eigen-decomposition (independent of the module's formula).
  pure function spd_root_eigen(m) result(r)
    real(dp), intent(in) :: m(2, 2)
    real(dp) :: r(2, 2)
    real(dp) :: theta, q(2, 2), l1, l2, mean, dev
    theta = 0.5_dp * atan2(2.0_dp * m(1, 2), m(1, 1) - m(2, 2))
    q = reshape([cos(theta), sin(theta), -sin(theta), cos(theta)], [2, 2])
    mean = 0.5_dp * (m(1, 1) + m(2, 2))
    dev = sqrt((0.5_dp * (m(1, 1) - m(2, 2)))**2 + m(1, 2)**2)
    l1 = mean + dev
    l2 = mean - dev
    r = matmul(q, matmul(reshape([sqrt(l1), 0.0_dp, 0.0_dp, sqrt(l2)], [2, 2]), transpose(q)))
  end function spd_root_eigen

  !> Remesh a half disk whose nodes are at x (the mesh built from its contour) and carry its state
  !> over (axisymmetric, compressible); a failure prints its reason.
  subroutine remesh_and_transfer(old, x, label, v, p, vre, new, v_new, p_new, vre_new, st, ok)
    type(solid_mesh), intent(in)       :: old                 !< the mesh before
    real(dp), intent(in)               :: x(:,:)              !< its current coordinates [m]
    character(len=*), intent(in)       :: label               !< names the remesh in messages
    real(dp), intent(in)               :: v(:,:), p(:)        !< nodal velocity [m/s], pressure [Pa]
    real(dp), intent(in)               :: vre(:,:,:,:)        !< V0 per Gauss point [-]
    type(solid_mesh), intent(out)      :: new                 !< the mesh after
    real(dp), allocatable, intent(out) :: v_new(:,:), p_new(:), vre_new(:,:,:,:)  !< on new
    type(transfer_stats), intent(out)  :: st                  !< what the transfer approximated
    logical, intent(out)               :: ok                  !< remesh and transfer succeeded
    character(len=400) :: why
    call remesh_solid_interior(old, x(:, old%contour), '.', label, new, ok, why)
    if (ok) call transfer_solid_state(old, x - old%x0, v, p, vre, .true., .false., new, v_new, &
         p_new, vre_new, st, ok, why)
    if (.not. ok) print '(a)', '      why: '//trim(why)
  end subroutine remesh_and_transfer

  !> Largest deviation of the transferred stretches V0 from the exact one over every Gauss point
  !> of every element, and the largest |det V0 - 1|.
  subroutine stretch_errors(vre, vex, e_v, e_det)
    real(dp), intent(in)  :: vre(:, :, :, :)  !< V0 per (3, 3, Gauss point, element) [-]
    real(dp), intent(in)  :: vex(3, 3)        !< the exact V0 [-]
    real(dp), intent(out) :: e_v              !< max |V0 - vex| [-]
    real(dp), intent(out) :: e_det            !< max |det V0 - 1| [-]
    integer :: e, g
    e_v = 0.0_dp
    e_det = 0.0_dp
    do e = 1, size(vre, 4)
       do g = 1, size(vre, 3)
          e_v = max(e_v, maxval(abs(vre(:, :, g, e) - vex)))
          e_det = max(e_det, abs(det3(vre(:, :, g, e)) - 1.0_dp))
       end do
    end do
  end subroutine stretch_errors

  !> Determinant of a 3 x 3 matrix.
  pure real(dp) function det3(v)
    real(dp), intent(in) :: v(3, 3)
    det3 = (v(1, 1) * v(2, 2) - v(1, 2) * v(2, 1)) * v(3, 3)
  end function det3

  !> phi1: r = R (1 + beta (Z - cx) / R0), z = Z.
  pure function phi1(p) result(q)
    real(dp), intent(in) :: p(2)
    real(dp) :: q(2)
    q = [p(1), p(2) * (1.0_dp + beta * (p(1) - cx) / radius)]
  end function phi1

  !> phi2: z = z' + alpha r'^2 / R0, r = r'.
  pure function phi2(p) result(q)
    real(dp), intent(in) :: p(2)
    real(dp) :: q(2)
    q = [p(1) + alpha * p(2)**2 / radius, p(2)]
  end function phi2

  !> Exact b (in-plane block and hoop, as b(3,3)) of phi2 o phi1 at the current point x.
  pure function exact_b(x) result(b)
    real(dp), intent(in) :: x(2)
    real(dp) :: b(3, 3)
    real(dp) :: xm(2), xr(2), g1(2, 2), g2(2, 2), g(2, 2), k
    xm = [x(1) - alpha * x(2)**2 / radius, x(2)]        ! phi2^-1
    k = 1.0_dp + beta * (xm(1) - cx) / radius
    xr = [xm(1), xm(2) / k]                               ! phi1^-1
    g1 = reshape([1.0_dp, beta * xr(2) / radius, 0.0_dp, k], [2, 2])
    g2 = reshape([1.0_dp, 0.0_dp, 2.0_dp * alpha * xm(2) / radius, 1.0_dp], [2, 2])
    g = matmul(g2, g1)
    b = 0.0_dp
    b(1:2, 1:2) = matmul(g, transpose(g))
    b(3, 3) = k**2
  end function exact_b

  !> Check 4 at one resolution: the RMS and the largest relative error of b over the Gauss
  !> points of new2, and new2's mean element size h = sqrt(meridian area / quads) [m].
  subroutine two_step_errors(nc, nl, nfail, err, err_max, h, loss)
    integer, intent(in)    :: nc, nl
    integer, intent(inout) :: nfail
    real(dp), intent(out)  :: err, err_max, h
    real(dp), intent(out)  :: loss   !< share of the shear strain energy both transfers lost [-]
    type(solid_mesh) :: m0, m1, m2
    real(dp), allocatable :: x(:,:), v(:,:), p(:), vre0(:,:,:,:), vre1(:,:,:,:), &
         vre2(:,:,:,:), v1(:,:), p1(:), v2(:,:), p2(:)
    real(dp) :: xgp(2), bn(3, 3), sn(4), xi(2), ek, area, jm(2, 2)
    type(transfer_stats) :: st1, st2
    logical :: ok
    character(len=32) :: tag
    integer :: i, e, ig, jg, gp
    write (tag, '(a,i0)') '4. CONTOUR ', nc
    call build_half_disk(nc, nl, m0)
    allocate (x(2, m0%nnode))
    do i = 1, m0%nnode
       x(:, i) = phi1(m0%x0(:, i))
    end do
    allocate (v(2, m0%nnode), p(m0%nelem), vre0(3, 3, 4, m0%nelem))
    v = 0.0_dp
    p = 0.0_dp
    vre0 = 0.0_dp
    do i = 1, 3
       vre0(i, i, :, :) = 1.0_dp
    end do
    call remesh_and_transfer(m0, x, trim(tag)//' remesh 1', v, p, vre0, m1, v1, p1, vre1, st1, ok)
    if (ok) then
       deallocate (x)
       allocate (x(2, m1%nnode))
       do i = 1, m1%nnode
          x(:, i) = phi2(m1%x0(:, i))
       end do
       call remesh_and_transfer(m1, x, trim(tag)//' remesh 2', v1, p1, vre1, m2, v2, p2, vre2, &
            st2, ok)
    end if
    call check(trim(tag)//': both remeshes and transfers succeed', &
         merge(0.0_dp, 1.0_dp, ok), 0.0_dp, nfail)
    err = huge(1.0_dp)
    err_max = huge(1.0_dp)
    h = 1.0_dp
    loss = 0.0_dp
    if (.not. ok) return
    loss = 1.0_dp - st1%strain_after / st1%strain_before * st2%strain_after / st2%strain_before
    print '(7(a,i0),a)', '      CONTOUR ', nc, ': quads ', m0%nelem, &
         ' -> ', m1%nelem, ' -> ', m2%nelem, '; points outside the old mesh ', st1%n_outside, &
         ', ', st2%n_outside, ' (of ', st1%n_points + st2%n_points, ')'
    err = 0.0_dp
    err_max = 0.0_dp
    area = 0.0_dp
    do e = 1, m2%nelem
       do ig = 1, 2
          do jg = 1, 2
             gp = 2 * (ig - 1) + jg
             xi = [merge(-1.0_dp, 1.0_dp, ig == 1), merge(-1.0_dp, 1.0_dp, jg == 1)] / sqrt(3.0_dp)
             sn = 0.25_dp * [(1 - xi(1)) * (1 - xi(2)), (1 + xi(1)) * (1 - xi(2)), &
                  (1 + xi(1)) * (1 + xi(2)), (1 - xi(1)) * (1 + xi(2))]
             xgp = matmul(m2%x0(:, m2%conn(:, e)), sn)
             bn = matmul(vre2(:, :, gp, e), vre2(:, :, gp, e))
             ek = norm2(bn - exact_b(xgp)) / norm2(exact_b(xgp))
             err = err + ek**2
             err_max = max(err_max, ek)
             jm = matmul(m2%x0(:, m2%conn(:, e)), transpose(0.25_dp * reshape([-(1 - xi(2)), &
                  -(1 - xi(1)), 1 - xi(2), -(1 + xi(1)), 1 + xi(2), 1 + xi(1), -(1 + xi(2)), &
                  1 - xi(1)], [2, 4])))
             area = area + jm(1, 1) * jm(2, 2) - jm(1, 2) * jm(2, 1)
          end do
       end do
    end do
    err = sqrt(err / (4 * m2%nelem))
    h = sqrt(area / m2%nelem)
  end subroutine two_step_errors

  !> Checks 5: a node far outside the old mesh; a contour meshgen refuses.
  subroutine check_failures(old, nfail)
    type(solid_mesh), intent(in) :: old
    integer, intent(inout)       :: nfail
    type(solid_mesh) :: new, bad
    real(dp), allocatable :: u(:,:), v(:,:), p(:), vre(:,:,:,:), v_new(:,:), p_new(:), &
         vre_new(:,:,:,:), x(:,:)
    type(transfer_stats) :: stats
    logical :: ok, exists
    character(len=400) :: why
    real(dp) :: centre(2)
    integer :: i, inner
    call remesh_solid_interior(old, old%x0(:, old%contour), '.', 'test 5', new, ok, why)
    allocate (u(2, old%nnode), v(2, old%nnode), p(old%nelem), vre(3, 3, 4, old%nelem))
    u = 0.0_dp
    v = 0.0_dp
    p = 0.0_dp
    vre = 0.0_dp
    do i = 1, 3
       vre(i, i, :, :) = 1.0_dp
    end do
    bad = new
    inner = 0
    do i = 1, bad%nnode
       if (all(bad%contour /= i) .and. bad%x0(2, i) > 0.0_dp) inner = i
    end do
    bad%x0(:, inner) = bad%x0(:, inner) + [0.0_dp, 3.0_dp * radius]
    call transfer_solid_state(old, u, v, p, vre, .true., .true., bad, v_new, p_new, vre_new, &
         stats, ok, why)
    print '(a)', '      5. message: '//trim(why)
    call check('5. node far outside: ok = .false. with a message', merge(0.0_dp, 1.0_dp, &
         .not. ok .and. index(why, 'outside the old mesh') > 0), 0.0_dp, nfail)
    bad = new
    inner = 0
    do i = 1, bad%nnode
       if (all(bad%contour /= i) .and. bad%x0(2, i) == 0.0_dp) inner = i
    end do
    bad%x0(2, inner) = -1.0e-3_dp * radius
    call transfer_solid_state(old, u, v, p, vre, .true., .true., bad, v_new, p_new, vre_new, &
         stats, ok, why)
    print '(a,i0,a,es10.3,a)', '      5. axis node 1e-3 R below the axis: ', stats%n_outside, &
         ' point(s) outside, by ', stats%max_outside, ' of the element diameter'
    call check('5. slightly outside: clamped and counted, ok', merge(0.0_dp, 1.0_dp, &
         ok .and. stats%n_outside == 1 .and. stats%max_outside > 0.0_dp), 0.0_dp, nfail)
    bad = new
    inner = bad%contour(size(bad%contour) / 2)
    centre = 0.5_dp * (old%x0(:, old%contour(1)) + old%x0(:, old%contour(size(old%contour))))
    bad%x0(:, inner) = bad%x0(:, inner) + 0.06_dp * radius * (bad%x0(:, inner) - centre) / &
         norm2(bad%x0(:, inner) - centre)
    call transfer_solid_state(old, u, v, p, vre, .true., .true., bad, v_new, p_new, vre_new, &
         stats, ok, why)
    call check('5. contour node 0.06 R outside: refused without a slack', merge(0.0_dp, 1.0_dp, &
         .not. ok), 0.0_dp, nfail)
    call transfer_solid_state(old, u, v, p, vre, .true., .true., bad, v_new, p_new, vre_new, &
         stats, ok, why, outside_slack=0.08_dp * radius)
    print '(a,i0,a)', '      5. with a slack of 0.08 R: ', stats%n_outside, ' point(s) outside'
    call check('5. ... clamped with a slack of 0.08 R (a closed crease), ok', merge(0.0_dp, &
         1.0_dp, ok .and. stats%n_outside >= 1), 0.0_dp, nfail)
    x = old%x0
    x(2, old%contour(3)) = -0.5_dp * radius
    call remesh_solid_interior(old, x(:, old%contour), '.', 'test 5b', new, ok, why)
    print '(a)', '      5. message: '//trim(why)
    inquire (file='solid_remesh.log', exist=exists)
    call check('5. contour across the axis: ok = .false., log kept', merge(0.0_dp, 1.0_dp, &
         .not. ok .and. exists .and. index(why, 'meshgen failed') > 0), 0.0_dp, nfail)
  end subroutine check_failures

  !> Checks 6: a full disk in plane strain.
  subroutine check_plane_disk(nfail)
    integer, intent(inout) :: nfail
    real(dp), parameter :: fm(2, 2) = reshape([1.5_dp, -0.2_dp, 0.3_dp, 0.94_dp / 1.5_dp], [2, 2])
    type(solid_spec) :: spec
    type(solid_mesh) :: old, new
    real(dp), allocatable :: x(:,:), u(:,:), v(:,:), p(:), vre(:,:,:,:), v_new(:,:), p_new(:), &
         vre_new(:,:,:,:), xc(:,:)
    real(dp) :: vex(3, 3), e_c, e_v, e_det, area, area_poly
    type(transfer_stats) :: stats
    logical :: ok
    character(len=400) :: why
    integer :: i, k, n
    spec%name = 'disk'
    spec%shape = shape_disk
    spec%center = [cx, 0.0_dp]
    spec%radius = radius
    spec%n_contour = 48
    spec%n_layers = 3
    call build_solid_mesh(spec, .false., old)
    old%x_built = old%x0
    x = affine(old%x0, fm)
    call remesh_solid_interior(old, x(:, old%contour), '.', 'test 6', new, ok, why)
    call check('6. full disk: remesh succeeds', merge(0.0_dp, 1.0_dp, ok), 0.0_dp, nfail)
    if (.not. ok) then
       print '(a)', '      why: '//trim(why)
       return
    end if
    print '(a,i0,a,i0,a,f6.3)', '      full disk: ', old%nelem, ' -> ', new%nelem, &
         ' quads, worst corner sine ', worst_corner(new%conn, new%x0)
    e_c = contour_shift(old, x, new)
    call check('6. full disk: contour kept, same order', e_c + &
         abs(size(new%contour) - size(old%contour)), 0.0_dp, nfail)
    call check('6. full disk: every corner positive', &
         merge(0.0_dp, 1.0_dp, worst_corner(new%conn, new%x0) > 0.0_dp), 0.0_dp, nfail)
    area = reference_volume(new, 0)
    xc = x(:, old%contour)
    n = size(xc, 2)
    area_poly = 0.5_dp * sum([(xc(1, k) * xc(2, modulo(k, n) + 1) - &
         xc(1, modulo(k, n) + 1) * xc(2, k), k = 1, n)])
    call check('6. full disk: area = polygon area (rel.)', abs(area - area_poly) / area_poly, &
         1.0e-12_dp, nfail)
    call check('6. full disk: contour edges in order, quad on the left', &
         real(bad_set_edges(new, edge_set_index(new, 'contour'), -1) + &
         bad_boundary_edges(new) + abs(new%nedge - n), dp), 0.0_dp, nfail)
    allocate (v(2, old%nnode), p(old%nelem), vre(3, 3, 4, old%nelem))
    u = x - old%x0
    v = 0.0_dp
    p = 0.0_dp
    vre = 0.0_dp
    do i = 1, 3
       vre(i, i, :, :) = 1.0_dp
    end do
    call transfer_solid_state(old, u, v, p, vre, .false., .true., new, v_new, p_new, vre_new, &
         stats, ok, why)
    vex = 0.0_dp
    vex(1:2, 1:2) = spd_root_eigen(matmul(fm, transpose(fm)))
    vex(3, 3) = 1.0_dp
    e_v = 0.0_dp
    e_det = 0.0_dp
    if (ok) call stretch_errors(vre_new, vex, e_v, e_det)
    call check('6. full disk: V0_new = sqrt(F F^T), out-of-plane 1', &
         merge(e_v, 1.0_dp, ok), 1.0e-12_dp, nfail)
    call check('6. full disk: det V0_new = 1', merge(e_det, 1.0_dp, ok), 1.0e-12_dp, nfail)
  end subroutine check_plane_disk
end program test_solid_remesh
