!> Purpose: a new mesh for a solid body in its current configuration, and the transfer of its
!> material state onto it (docs/theory.md 3.8, 2.9 SOL4QR); called between steps by
!> solid_remesh_step (*SOLID REZONE_MODE=REMESH).
!>
!> remesh_solid_interior meshes the body's current shape afresh (mesh_pipeline, as the fluid
!> every step): the PSLG goes through every other current contour node (for a half disk
!> on the axis closed along the axis between the two poles), a size field per contour segment
!> gives interior quads about the local contour spacing near the contour that grow inwards, and
!> the tri2quad midpoints of the contour segments are put exactly on the contour nodes in
!> between. So the new mesh has the same contour nodes at the same places in the same order
!> (the FSI interface and contact, keyed on the contour index, are unchanged), a fresh
!> interior, and its boundary is the old boundary polygon exactly. It becomes the new
!> reference: x0 = x_built = the current positions.
!>
!> transfer_solid_state carries the state onto the new mesh: nodal fields (velocity, and what
!> else the caller carries) interpolated (contour nodes at their old places copied), element
!> pressures averaged, and at every new Gauss point the total
!> left Cauchy-Green tensor b = F_r V0 V0^T F_r^T of the old element there, averaged over the new
!> element and stored as the left stretch V0_new = sqrt(b) of the new reference (SOL4QR's VRE): isotropic materials need no
!> rotation, and with zero displacement on the new mesh SOL4QR sees the old total stretch.
!> For an incompressible body V0_new is scaled to det V0_new = 1 (the isochoric part of b kept).
!> The continuum mechanics of the transfer are F77 kernels in pak_f77/solid: SOL4GX (Gauss points),
!> SOL4BX (b at a point of an old element), SOLISF and SOLISE (isochoric factor and strain),
!> SOLBER (the element mean's energy put back), SOLVSQ (V0 = sqrt(b)).
!>
!> Work files (remesh_solid_interior): <workdir>/solid_remesh.pslg, .tri, .quad and the tools'
!> log solid_remesh.log; each call overwrites them (the log is removed first), so bodies are
!> remeshed one after the other in one folder. They are removed when the remesh succeeds and
!> kept, named in the message, when it fails. A failing tool, a mesh that does not match the
!> PSLG or an inverted quad give ok = .false. (the caller may go on with the old mesh); only a
!> malformed tri2quad file is fatal (read_quad_mesh, exit 1).
module solid_remesh
  use pakfsi_kinds, only: dp
  use mesh_types, only: pslg, quad_mesh, solid_mesh
  use mesh_pipeline, only: quads_of_pslg
  use quad_quality, only: first_folded_corner
  use solid_meshes, only: contour_closed, edge_set_index
  use point_location, only: bucket_grid, build_bucket_grid, locate_point, interpolate_nodal
  use pak_kernels, only: sol4gx, sol4bx, solisf, solise, solber, solvsq
  use boundary_geometry, only: segment_distance
  implicit none
  private
  public :: remesh_solid_interior, transfer_solid_state

  !> What transfer_solid_state had to approximate.
  type, public :: transfer_stats
     integer :: n_points = 0                  !< new nodes and Gauss points located in the old mesh
     integer :: n_outside = 0                 !< of them outside it (clamped to the nearest element)
     real(dp) :: max_outside = 0.0_dp         !< largest distance of those beyond the slack over
                                              !< the nearest old element's diameter [-]
     real(dp) :: max_det_correction = 0.0_dp  !< incompressible: largest |c - 1| of the factors c
                                              !< that scale an old b to det 1 [-]
     !> int (tr b_iso - 3) dV (b_iso: b at det 1; 2 W / mu of a neo-Hookean solid) of the old
     !> state at the new Gauss points, and of the new reference stretches: their ratio is the
     !> share of the stored shear energy the transfer keeps [m^2; m^3/rad]
     real(dp) :: strain_before = 0.0_dp
     real(dp) :: strain_after = 0.0_dp
  end type transfer_stats

  character(len=*), parameter :: work_stem = 'solid_remesh'
  !> Growth of the triangle size away from the contour [m/m] (the fluid's SOLID_GROWTH default).
  real(dp), parameter :: interior_growth = 0.2_dp
  !> Largest triangle edge over the mean PSLG contour segment [-]: the interior is at most this
  !> much coarser than the contour, so it is refined with the contour.
  real(dp), parameter :: global_size_ratio = 2.0_dp
  !> Samples of the size field along the axis for the placement of the axis nodes.
  integer, parameter :: axis_samples = 400
  !> A contour node read back from the tools may differ from the one written by this fraction of
  !> the body's extent (written and read with 17 digits: it comes back bit for bit) [-].
  real(dp), parameter :: roundtrip_tol = 1.0e-12_dp
  !> A new node or Gauss point outside the old mesh by more than this fraction of the nearest old
  !> element's diameter is a failure; closer ones are clamped onto that element [-].
  real(dp), parameter :: outside_tol = 0.1_dp

contains

  ! ================================================================ remesh

  !> A new mesh of a body in its current shape, given by its contour points xc (the current
  !> contour nodes, or a resampling of them, from the first pole or node 1 on): these become the
  !> new contour nodes (positions, order), with a fresh interior (meshgen + tri2quad in workdir),
  !> the same edge-set names, reference = current. ok = .false. (new undefined) with the reason
  !> in why when the contour cannot be meshed so.
  subroutine remesh_solid_interior(mesh, xc, workdir, context, new, ok, why)
    type(solid_mesh), intent(in)  :: mesh     !< the body's mesh (closed or on the axis, edge sets)
    real(dp), intent(in)          :: xc(:,:)  !< (2, ncontour) the new contour points [m]; with a
                                              !< count other than the old one, the old contour
                                              !< edges must all be in one edge set
    character(len=*), intent(in)  :: workdir  !< existing folder for the work files
    character(len=*), intent(in)  :: context  !< e.g. 'step 12, solid cell', for messages
    type(solid_mesh), intent(out) :: new      !< the new mesh (x0 = x_built = current) [m]
    logical, intent(out)          :: ok       !< a valid mesh was made
    character(len=*), intent(out) :: why      !< reason when not
    type(pslg) :: g
    type(quad_mesh) :: q
    character(len=:), allocatable :: base, log
    integer :: nseg_contour, estat
    why = ' '
    call check_contour(mesh, xc, context, ok, why)
    if (.not. ok) return
    call build_contour_pslg(xc, contour_closed(mesh), g, nseg_contour)
    base = trim(workdir)//'/'//work_stem
    log = base//'.log'
    call delete_file(log)
    call quads_of_pslg(g, base, log, context, q, ok, why, estat)
    if (.not. ok) return
    call place_contour_nodes(q, g, xc, nseg_contour, context, ok, why)
    if (ok) call check_orientation(q, context, ok, why)
    if (.not. ok) then
       why = trim(why)//' (work files '//base//'.*)'
       return
    end if
    call assemble_new_mesh(mesh, q, g, nseg_contour, size(xc, 2), new, ok, why)
    if (.not. ok) then
       why = context//': '//trim(why)
       return
    end if
    call delete_file(base//'.pslg')
    call delete_file(base//'.tri')
    call delete_file(base//'.quad')
    call delete_file(log)
  end subroutine remesh_solid_interior

  !> The contour must have an even number of segments (the PSLG takes every other node); the
  !> poles of a half disk must lie on the axis (y = 0 exactly, as the solver prescribes).
  subroutine check_contour(mesh, xc, context, ok, why)
    type(solid_mesh), intent(in)  :: mesh      !< the mesh
    real(dp), intent(in)          :: xc(:,:)   !< (2, ncontour) current contour points [m]
    character(len=*), intent(in)  :: context   !< for messages
    logical, intent(out)          :: ok        !< acceptable
    character(len=*), intent(out) :: why       !< reason when not
    integer :: nc, nseg
    nc = size(xc, 2)
    nseg = nc - 1
    if (contour_closed(mesh)) nseg = nc
    ok = modulo(nseg, 2) == 0 .and. nseg >= 4
    if (.not. ok) then
       write (why, '(a,i0,a)') context//': the contour has ', nseg, ' segments; a remesh needs '// &
            'an even number, at least 4'
       return
    end if
    if (.not. contour_closed(mesh)) then
       ok = xc(2, 1) == 0.0_dp .and. xc(2, nc) == 0.0_dp
       if (.not. ok) why = context//': the poles of the half disk are not on the axis (y /= 0)'
    end if
  end subroutine check_contour

  !> The PSLG of the body: contour nodes 1, 3, 5, ... as nodes 1, 2, 3, ...; contour segment j
  !> (from node j) has marker j and a refine entry of its own length (so the quads next to it,
  !> half the triangles' size, have about the local contour spacing), growing inwards; an open
  !> contour is closed along the axis, from the last pole to the first, by nodes spaced by the
  !> same size field (marker nseg_contour + 1, no refine entry).
  subroutine build_contour_pslg(xc, closed, g, nseg_contour)
    real(dp), intent(in)     :: xc(:,:)       !< (2, ncontour) current contour points [m]
    logical, intent(in)      :: closed        !< a closed loop (else a half disk on the axis)
    type(pslg), intent(out)  :: g             !< the graph
    integer, intent(out)     :: nseg_contour  !< its contour segments (the first ones)
    real(dp), allocatable :: xp(:,:), h(:), axis(:,:)
    integer :: nc, m, j, naxis
    nc = size(xc, 2)
    if (closed) then
       m = nc / 2
       xp = xc(:, 1:nc - 1:2)
       nseg_contour = m
    else
       m = (nc + 1) / 2
       xp = xc(:, 1:nc:2)
       nseg_contour = m - 1
    end if
    allocate (h(nseg_contour))
    do j = 1, nseg_contour
       h(j) = norm2(xp(:, modulo(j, m) + 1) - xp(:, j))
    end do
    g%size = global_size_ratio * sum(h) / size(h)
    naxis = 0
    if (.not. closed) then
       call axis_points(xp(:, m), xp(:, 1), xp, h, g%size, axis)
       naxis = size(axis, 2)
    end if
    g%nnode = m + naxis
    allocate (g%x(2, g%nnode))
    g%x(:, 1:m) = xp
    if (naxis > 0) g%x(:, m + 1:) = axis
    g%nseg = nseg_contour
    if (.not. closed) g%nseg = nseg_contour + naxis + 1
    allocate (g%seg(2, g%nseg), g%seg_marker(g%nseg))
    do j = 1, nseg_contour
       g%seg(:, j) = [j, modulo(j, m) + 1]
       g%seg_marker(j) = j
    end do
    if (.not. closed) then
       ! Axis: pole m -> axis nodes m+1, ..., m+naxis -> pole 1.
       do j = 1, naxis + 1
          g%seg(:, nseg_contour + j) = [merge(m, m + j - 1, j == 1), &
               merge(1, m + j, j == naxis + 1)]
       end do
       g%seg_marker(nseg_contour + 1:) = nseg_contour + 1
    end if
    g%nhole = 0
    allocate (g%hole(2, 0))
    g%nrefine = nseg_contour
    g%refine_marker = [(j, j = 1, nseg_contour)]
    allocate (g%refine(3, nseg_contour))
    g%refine(1, :) = h
    g%refine(2, :) = 0.0_dp
    g%refine(3, :) = interior_growth
  end subroutine build_contour_pslg

  !> Nodes strictly between the poles pa and pb on the axis, spaced by the size field of the
  !> contour segments (equidistributing int ds / h), so the axis edges match the local size.
  subroutine axis_points(pa, pb, xp, h, h_global, axis)
    real(dp), intent(in)               :: pa(2), pb(2)  !< first and last pole [m]
    real(dp), intent(in)               :: xp(:,:)       !< (2, m) PSLG contour nodes [m]
    real(dp), intent(in)               :: h(:)          !< (m - 1) their segments' sizes [m]
    real(dp), intent(in)               :: h_global      !< the size cap [m]
    real(dp), allocatable, intent(out) :: axis(:,:)     !< (2, naxis) the nodes, pa to pb [m]
    real(dp) :: cum(0:axis_samples), t(0:axis_samples), f0, f1, target, s
    integer :: i, k, n
    do i = 0, axis_samples
       t(i) = real(i, dp) / axis_samples
    end do
    f0 = 1.0_dp / size_field(pa, xp, h, h_global)
    cum(0) = 0.0_dp
    do i = 1, axis_samples
       f1 = 1.0_dp / size_field(pa + t(i) * (pb - pa), xp, h, h_global)
       cum(i) = cum(i - 1) + 0.5_dp * (f0 + f1) * (t(i) - t(i - 1)) * norm2(pb - pa)
       f0 = f1
    end do
    n = max(1, nint(cum(axis_samples)))
    allocate (axis(2, n - 1))
    k = 1
    do i = 1, n - 1
       target = cum(axis_samples) * real(i, dp) / n
       do while (cum(k) < target)
          k = k + 1
       end do
       s = t(k - 1) + (t(k) - t(k - 1)) * (target - cum(k - 1)) / (cum(k) - cum(k - 1))
       axis(:, i) = pa + s * (pb - pa)
    end do
  end subroutine axis_points

  !> meshgen's size field of the PSLG at p: min(h_global, min_j h_j + g dist(p, segment j))
  !> (docs/mesh_formats.md; r_j = 0, g = interior_growth) [m].
  pure real(dp) function size_field(p, xp, h, h_global) result(hp)
    real(dp), intent(in) :: p(2)      !< the point [m]
    real(dp), intent(in) :: xp(:,:)   !< (2, m) PSLG contour nodes [m]
    real(dp), intent(in) :: h(:)      !< sizes of the segments xp(j) -> xp(j + 1) [m]
    real(dp), intent(in) :: h_global  !< the cap [m]
    integer :: j
    hp = h_global
    do j = 1, size(h)
       hp = min(hp, h(j) + interior_growth * &
            segment_distance(p, xp(:, j), xp(:, modulo(j, size(xp, 2)) + 1)))
    end do
  end function size_field

  !> Put the contour nodes of the quad mesh exactly at the contour points: the PSLG nodes (which
  !> come back unchanged) and the tri2quad midpoint of each contour segment's two quad edges
  !> (moved from the chord onto the contour node between the segment's ends).
  subroutine place_contour_nodes(q, g, xc, nseg_contour, context, ok, why)
    type(quad_mesh), intent(inout) :: q             !< tri2quad's mesh (contour nodes set)
    type(pslg), intent(in)         :: g             !< the PSLG it was made from
    real(dp), intent(in)           :: xc(:,:)       !< (2, ncontour) contour points [m]
    integer, intent(in)            :: nseg_contour  !< contour segments (the first in g)
    character(len=*), intent(in)   :: context       !< for messages
    logical, intent(out)           :: ok            !< the mesh matches the PSLG
    character(len=*), intent(out)  :: why           !< reason when not
    real(dp) :: scale
    integer :: j, mid
    why = ' '
    scale = maxval(abs(xc))
    ok = q%nnode >= g%nnode .and. q%nedge == 2 * g%nseg
    if (ok) ok = maxval(abs(q%x(:, 1:g%nnode) - g%x)) <= roundtrip_tol * scale
    if (.not. ok) then
       why = context//': tri2quad''s mesh does not start with the PSLG''s nodes and edges'
       return
    end if
    do j = 1, nseg_contour
       ok = all(q%edge(:, 2 * j - 1) /= 0) .and. q%edge(1, 2 * j - 1) == g%seg(1, j) .and. &
            q%edge(2, 2 * j) == g%seg(2, j) .and. q%edge(2, 2 * j - 1) == q%edge(1, 2 * j)
       if (.not. ok) then
          write (why, '(a,i0,a)') context//': boundary edges of contour segment ', j, &
               ' not where the format puts them'
          return
       end if
       mid = q%edge(2, 2 * j - 1)
       q%x(:, g%seg(1, j)) = xc(:, 2 * j - 1)
       q%x(:, mid) = xc(:, 2 * j)
    end do
  end subroutine place_contour_nodes

  !> Every corner of every quad must turn counter-clockwise (positive corner cross product,
  !> quad_quality) after the contour nodes were placed.
  subroutine check_orientation(q, context, ok, why)
    type(quad_mesh), intent(in)   :: q        !< the mesh
    character(len=*), intent(in)  :: context  !< for messages
    logical, intent(out)          :: ok       !< no inverted or degenerate corner
    character(len=*), intent(out) :: why      !< names the first bad element
    real(dp) :: c(2)
    integer :: e, k
    why = ' '
    call first_folded_corner(q, e, k)
    ok = e == 0
    if (ok) return
    c = sum(q%x(:, q%conn(:, e)), dim=2) / 4.0_dp
    write (why, '(a,i0,a,i0,a,es12.5,a,es12.5,a)') context//': new solid element ', e, &
         ' inverted at its corner ', k, ' after placing the contour midpoints, centre (', &
         c(1), ', ', c(2), ') m'
  end subroutine check_orientation

  !> The solid_mesh of the quads: nodes, elements, contour (PSLG node j is contour node 2j - 1,
  !> the midpoint of segment j contour node 2j), boundary edges (contour edges in contour order
  !> with the old edge's set, then the axis edges from the last pole to the first, set 'axis';
  !> the solid on the left of each), reference = current.
  subroutine assemble_new_mesh(mesh, q, g, nseg_contour, nc, new, ok, why)
    type(solid_mesh), intent(in)    :: mesh          !< the old mesh (edge sets)
    type(quad_mesh), intent(inout)  :: q             !< the quads, contour nodes placed
                                                     !< (x, conn, edge moved into new)
    type(pslg), intent(in)          :: g             !< the PSLG
    integer, intent(in)             :: nseg_contour  !< contour segments (the first in g)
    integer, intent(in)             :: nc            !< new contour nodes
    type(solid_mesh), intent(inout) :: new           !< the mesh
    logical, intent(out)            :: ok            !< every contour edge has an old set
    character(len=*), intent(out)   :: why           !< reason when not
    integer, allocatable :: set_after(:)
    integer :: j, iaxis, ne
    why = ' '
    call contour_edge_sets(mesh, set_after, ok)
    if (.not. ok) then
       why = 'a contour edge of the old mesh has no edge set'
       return
    end if
    if (nc /= size(mesh%contour)) then
       ok = all(set_after == set_after(1))
       if (.not. ok) then
          why = 'the contour node count changes but its edges lie in more than one edge set'
          return
       end if
       set_after = spread(set_after(1), 1, 2 * nseg_contour)
    end if
    new%nnode = q%nnode
    new%nelem = q%nelem
    new%nedge = q%nedge
    new%set_names = mesh%set_names
    allocate (new%contour(nc))
    do j = 1, nseg_contour
       new%contour(2 * j - 1) = g%seg(1, j)
       new%contour(2 * j) = q%edge(2, 2 * j - 1)
    end do
    if (.not. contour_closed(mesh)) new%contour(nc) = g%seg(2, nseg_contour)
    ne = 2 * nseg_contour
    allocate (new%edge_set(new%nedge))
    new%edge_set(1:ne) = set_after(1:ne)
    if (ne < q%nedge) then
       iaxis = edge_set_index(mesh, 'axis')
       new%edge_set(ne + 1:) = iaxis
    end if
    ! The quads' arrays become the new mesh's (held once).
    new%x0 = q%x
    call move_alloc(q%x, new%x_built)
    call move_alloc(q%conn, new%conn)
    call move_alloc(q%edge, new%edge)
  end subroutine assemble_new_mesh

  !> The edge set of the old boundary edge from contour node k to contour node k + 1 (to node 1
  !> for k = ncontour of a closed contour); ok = .false. if one of them is missing.
  subroutine contour_edge_sets(mesh, set_after, ok)
    type(solid_mesh), intent(in)      :: mesh          !< the old mesh
    integer, allocatable, intent(out) :: set_after(:)  !< (number of contour edges) set index
    logical, intent(out)              :: ok            !< all found
    integer :: cindex(mesh%nnode), e, ka, kb, nc, nedge_c
    nc = size(mesh%contour)
    nedge_c = nc - 1
    if (contour_closed(mesh)) nedge_c = nc
    allocate (set_after(nedge_c))
    set_after = 0
    cindex = 0
    cindex(mesh%contour) = [(e, e = 1, nc)]
    do e = 1, mesh%nedge
       ka = cindex(mesh%edge(1, e))
       kb = cindex(mesh%edge(2, e))
       if (ka == 0 .or. kb == 0) cycle
       if (kb == ka + 1 .or. (nedge_c == nc .and. ka == nc .and. kb == 1)) &
            set_after(ka) = mesh%edge_set(e)
    end do
    ok = all(set_after > 0)
  end subroutine contour_edge_sets

  !> Remove file path if it exists.
  subroutine delete_file(path)
    character(len=*), intent(in) :: path  !< the file
    integer :: u, ios
    open (newunit=u, file=path, status='old', iostat=ios)
    if (ios == 0) close (u, status='delete')
  end subroutine delete_file

  ! ================================================================ state transfer

  !> Carry a body's state from its old mesh (current positions x0 + u_old) onto a new mesh of
  !> the same current shape whose reference is that shape (new displacement zero):
  !>  - nodal_new: the old nodal fields (rows 1-2 a velocity) interpolated bilinearly at the new
  !>    nodes (a contour node at the place of the old contour node of its index copied; radial
  !>    velocity 0 on the axis of an axisymmetric body);
  !>  - p_new: per new element the volume-weighted mean of the old element pressures at its
  !>    four Gauss points (the 2x2 quadrature of the L2 projection of the old piecewise-constant
  !>    field: the old value where the new element lies in one old element, an average of the
  !>    Q1-P0 checkerboard otherwise; p is an unknown of the next step, this is Newton's start);
  !>  - vre_new: at each new Gauss point the old b = F_r V0 V0^T F_r^T of the old element
  !>    holding it (F_r from its shape functions, with the hoop stretch r/R; V0 the bilinear
  !>    inter-/extrapolant of its four Gauss-point stretches), for an incompressible body scaled
  !>    to det 1; their volume-weighted mean over the new element's four Gauss points (the L2
  !>    projection on constants, like the pressure) gives V0_new = sqrt(b_mean), the same at all
  !>    four, det V0_new = 1 if incompressible. (Stored point by point, the stretch field's
  !>    incompatible, Gauss-point-to-Gauss-point part grew from remesh to remesh: at 24 um, 70
  !>    cmH2O, det F at element centres up to 44 after 33 remeshes and folded elements every
  !>    step.)
  !> Points outside the old mesh by at most outside_tol of the nearest old element's diameter
  !> (or by at most outside_slack) take that element's nearest boundary point (counted in
  !> stats); farther ones give ok = .false. with the reason in why (outputs then undefined).
  subroutine transfer_solid_state(old, u_old, nodal_old, p_old, vre_old, axisymmetric, &
       incompressible, new, nodal_new, p_new, vre_new, stats, ok, why, outside_slack)
    type(solid_mesh), intent(in)       :: old               !< the old mesh (reference x0)
    real(dp), intent(in)               :: u_old(:,:)        !< (2, old%nnode) displacement [m]
    real(dp), intent(in)               :: nodal_old(:,:)    !< (ncomp >= 2, old%nnode) nodal
                                                            !< fields, rows 1-2 the velocity [m/s]
    real(dp), intent(in)               :: p_old(:)          !< (old%nelem) element pressures [Pa]
    real(dp), intent(in)               :: vre_old(:,:,:,:)  !< (3, 3, 4, old%nelem) V0 [-]
    logical, intent(in)                :: axisymmetric      !< x axial, y radial (hoop term)
    logical, intent(in)                :: incompressible    !< set det V0_new = 1
    type(solid_mesh), intent(in)       :: new               !< the new mesh (reference = current)
    real(dp), allocatable, intent(out) :: nodal_new(:,:)    !< (ncomp, new%nnode) the same
    real(dp), allocatable, intent(out) :: p_new(:)          !< (new%nelem) pressures [Pa]
    real(dp), allocatable, intent(out) :: vre_new(:,:,:,:)  !< (3, 3, 4, new%nelem) V0 [-]
    type(transfer_stats), intent(out)  :: stats             !< what was approximated
    logical, intent(out)               :: ok                !< every point found
    character(len=*), intent(out)      :: why               !< reason when not
    !> distance outside the old mesh that is clamped whatever the element size (a closed
    !> crease's pocket, contour_creases; default 0) [m]
    real(dp), intent(in), optional     :: outside_slack
    type(quad_mesh) :: q
    type(bucket_grid) :: grid
    real(dp) :: slack
    why = ' '
    slack = 0.0_dp
    if (present(outside_slack)) slack = outside_slack
    q%nnode = old%nnode
    q%x = old%x0 + u_old
    q%nelem = old%nelem
    q%conn = old%conn
    call build_bucket_grid(q, grid)
    call transfer_nodal(old, q, grid, nodal_old, axisymmetric, new, slack, nodal_new, stats, ok, &
         why)
    if (.not. ok) return
    call transfer_gauss_points(old, q, grid, p_old, vre_old, axisymmetric, incompressible, new, &
         slack, p_new, vre_new, stats, ok, why)
  end subroutine transfer_solid_state

  !> Nodal fields at the new nodes: contour node k copied from old contour node k where it sits
  !> at that node's place, the others interpolated in the old current mesh q.
  subroutine transfer_nodal(old, q, grid, f_old, axisymmetric, new, slack, f_new, stats, ok, why)
    type(solid_mesh), intent(in)         :: old           !< the old mesh (contour)
    type(quad_mesh), intent(in)          :: q             !< the old mesh in its current positions
    type(bucket_grid), intent(in)        :: grid          !< q's bucket grid
    real(dp), intent(in)                 :: f_old(:,:)    !< (ncomp, old%nnode), rows 1-2 a
                                                          !< velocity [m/s]
    logical, intent(in)                  :: axisymmetric  !< radial velocity 0 on the axis
    type(solid_mesh), intent(in)         :: new           !< the new mesh
    real(dp), intent(in)                 :: slack         !< clamped distance outside [m]
    real(dp), allocatable, intent(out)   :: f_new(:,:)    !< (ncomp, new%nnode)
    type(transfer_stats), intent(inout)  :: stats         !< located points counted
    logical, intent(out)                 :: ok            !< every node found
    character(len=*), intent(out)        :: why           !< reason when not
    logical :: done(new%nnode)
    real(dp) :: xi(2)
    integer :: i, e, k
    allocate (f_new(size(f_old, 1), new%nnode))
    ok = .true.
    why = ' '
    done = .false.
    if (size(new%contour) == size(old%contour)) then
       do k = 1, size(new%contour)
          if (any(new%x0(:, new%contour(k)) /= q%x(:, old%contour(k)))) cycle
          f_new(:, new%contour(k)) = f_old(:, old%contour(k))
          done(new%contour(k)) = .true.
       end do
    end if
    do i = 1, new%nnode
       if (done(i)) cycle
       call locate_clamped(q, grid, new%x0(:, i), 'node', i, slack, stats, e, xi, ok, why)
       if (.not. ok) return
       f_new(:, i) = interpolate_nodal(q, e, xi, f_old)
       if (axisymmetric .and. new%x0(2, i) == 0.0_dp) f_new(2, i) = 0.0_dp
    end do
  end subroutine transfer_nodal

  !> Pressures and stretches at the Gauss points of every new element (docs of
  !> transfer_solid_state).
  subroutine transfer_gauss_points(old, q, grid, p_old, vre_old, axisymmetric, incompressible, &
       new, slack, p_new, vre_new, stats, ok, why)
    type(solid_mesh), intent(in)         :: old               !< the old mesh (reference x0)
    type(quad_mesh), intent(in)          :: q                 !< the old mesh, current positions
    type(bucket_grid), intent(in)        :: grid              !< q's bucket grid
    real(dp), intent(in)                 :: p_old(:)          !< (old%nelem) [Pa]
    real(dp), intent(in)                 :: vre_old(:,:,:,:)  !< (3, 3, 4, old%nelem) [-]
    logical, intent(in)                  :: axisymmetric      !< hoop term, r-weighted volumes
    logical, intent(in)                  :: incompressible    !< det V0_new = 1
    type(solid_mesh), intent(in)         :: new               !< the new mesh
    real(dp), intent(in)                 :: slack             !< clamped distance outside [m]
    real(dp), allocatable, intent(out)   :: p_new(:)          !< (new%nelem) [Pa]
    real(dp), allocatable, intent(out)   :: vre_new(:,:,:,:)  !< (3, 3, 4, new%nelem) [-]
    type(transfer_stats), intent(inout)  :: stats             !< counts and corrections
    logical, intent(out)                 :: ok                !< every point found
    character(len=*), intent(out)        :: why               !< reason when not
    real(dp) :: xgp(2, 4), wgp(4), wsum, xi(2), b(3, 3), b_mean(3, 3), root_det, c
    real(dp) :: strain_e, strain
    integer :: e, igp, eo, iaxi, ierr
    allocate (p_new(new%nelem), vre_new(3, 3, 4, new%nelem))
    ok = .true.
    why = ' '
    iaxi = merge(1, 0, axisymmetric)
    do e = 1, new%nelem
       call sol4gx(new%x0(:, new%conn(:, e)), iaxi, xgp, wgp, ierr)
       ok = ierr == 0
       if (.not. ok) then
          write (why, '(a,i0,a,i0,a)') 'new element ', e, ' degenerate at a Gauss point (SOL4GX ', &
               ierr, ')'
          return
       end if
       p_new(e) = 0.0_dp
       wsum = 0.0_dp
       b_mean = 0.0_dp
       strain_e = 0.0_dp
       do igp = 1, 4
          call locate_clamped(q, grid, xgp(:, igp), 'Gauss point of element', e, slack, stats, &
               eo, xi, ok, why)
          if (.not. ok) return
          call sol4bx(old%x0(:, old%conn(:, eo)), q%x(:, q%conn(:, eo)), vre_old(:, :, :, eo), &
               xi(1), xi(2), iaxi, b, root_det, ierr)
          ok = root_det > 0.0_dp .and. b(3, 3) > 0.0_dp
          if (.not. ok) then
             write (why, '(a,i0,a,i0,a)') 'singular stretch at Gauss point ', igp, &
                  ' of new element ', e, ' (old element inverted or a singular V0 there)'
             return
          end if
          if (incompressible) then
             call solisf(b, root_det, iaxi, c)
             stats%max_det_correction = max(stats%max_det_correction, abs(c - 1.0_dp))
             if (axisymmetric) then
                b = c * b
             else
                b(1:2, 1:2) = c * b(1:2, 1:2)
             end if
          end if
          call solise(b, iaxi, strain)
          strain_e = strain_e + wgp(igp) * strain
          b_mean = b_mean + wgp(igp) * b
          p_new(e) = p_new(e) + wgp(igp) * p_old(eo)
          wsum = wsum + wgp(igp)
       end do
       p_new(e) = p_new(e) / wsum
       call solber(b_mean / wsum, strain_e / wsum, iaxi, b)
       stats%strain_before = stats%strain_before + strain_e
       root_det = sqrt(b(1, 1) * b(2, 2) - b(1, 2) * b(2, 1))
       call solvsq(b, root_det, merge(1, 0, incompressible), iaxi, vre_new(:, :, 1, e), c)
       do igp = 2, 4
          vre_new(:, :, igp, e) = vre_new(:, :, 1, e)
       end do
       call solise(matmul(vre_new(:, :, 1, e), vre_new(:, :, 1, e)), iaxi, strain)
       stats%strain_after = stats%strain_after + wsum * strain
    end do
  end subroutine transfer_gauss_points

  !> Old element and reference coordinates of point x of the new mesh (in q's current
  !> positions): located, or else the nearest boundary point of the nearest element when x lies
  !> within outside_tol of its diameter or within slack (counted in stats); ok = .false. beyond
  !> that.
  subroutine locate_clamped(q, grid, x, what, id, slack, stats, e, xi, ok, why)
    type(quad_mesh), intent(in)         :: q      !< the old mesh, current positions
    type(bucket_grid), intent(in)       :: grid   !< its bucket grid
    real(dp), intent(in)                :: x(2)   !< the point [m]
    character(len=*), intent(in)        :: what   !< 'node' or 'Gauss point of element'
    integer, intent(in)                 :: id     !< node or element of the new mesh
    real(dp), intent(in)                :: slack  !< distance clamped whatever the element [m]
    type(transfer_stats), intent(inout) :: stats  !< n_points, n_outside, max_outside
    integer, intent(out)                :: e      !< old element
    real(dp), intent(out)               :: xi(2)  !< reference coordinates in it [-]
    logical, intent(out)                :: ok     !< found (or close enough)
    character(len=*), intent(out)       :: why    !< reason when not
    real(dp) :: dist
    ok = .true.
    why = ' '
    stats%n_points = stats%n_points + 1
    call locate_point(q, grid, x, e, xi)
    if (e /= 0) return
    call nearest_element(q, x, e, xi, dist)
    stats%n_outside = stats%n_outside + 1
    if (dist <= slack) return
    dist = dist / element_diameter(q, e)
    stats%max_outside = max(stats%max_outside, dist)
    if (dist <= outside_tol) return
    ok = .false.
    write (why, '(a,a,1x,i0,a,es12.5,a,es12.5,a,es10.3,a,es9.2,a)') 'new mesh ', what, id, &
         ' at (', x(1), ', ', x(2), ') m lies outside the old mesh by ', dist, &
         ' of the nearest element''s diameter (more than ', outside_tol, ')'
  end subroutine locate_clamped

  !> The element of q with the boundary point nearest to x, the reference coordinates of that
  !> point and its distance (every element is tried: only for the few points outside the mesh).
  subroutine nearest_element(q, x, e, xi, dist)
    type(quad_mesh), intent(in) :: q      !< the mesh
    real(dp), intent(in)        :: x(2)   !< the point [m]
    integer, intent(out)        :: e      !< the element
    real(dp), intent(out)       :: xi(2)  !< reference coordinates of its nearest point [-]
    real(dp), intent(out)       :: dist   !< the distance [m]
    ! Side k runs from local node k to node k + 1: its reference start and direction.
    real(dp), parameter :: start(2, 4) = reshape([-1.0_dp, -1.0_dp, 1.0_dp, -1.0_dp, 1.0_dp, &
         1.0_dp, -1.0_dp, 1.0_dp], [2, 4])
    real(dp), parameter :: along(2, 4) = reshape([2.0_dp, 0.0_dp, 0.0_dp, 2.0_dp, -2.0_dp, &
         0.0_dp, 0.0_dp, -2.0_dp], [2, 4])
    real(dp) :: a(2), b(2), t, d
    integer :: k, el
    dist = huge(1.0_dp)
    e = 1
    xi = 0.0_dp
    do el = 1, q%nelem
       do k = 1, 4
          a = q%x(:, q%conn(k, el))
          b = q%x(:, q%conn(modulo(k, 4) + 1, el))
          t = max(0.0_dp, min(1.0_dp, dot_product(x - a, b - a) / &
               max(dot_product(b - a, b - a), tiny(1.0_dp))))
          d = norm2(x - a - t * (b - a))
          if (d < dist) then
             dist = d
             e = el
             xi = start(:, k) + t * along(:, k)
          end if
       end do
    end do
  end subroutine nearest_element

  !> Longer diagonal of element e of q [m].
  pure real(dp) function element_diameter(q, e) result(d)
    type(quad_mesh), intent(in) :: q  !< the mesh
    integer, intent(in)         :: e  !< the element
    d = max(norm2(q%x(:, q%conn(3, e)) - q%x(:, q%conn(1, e))), &
         norm2(q%x(:, q%conn(4, e)) - q%x(:, q%conn(2, e))))
  end function element_diameter
end module solid_remesh
