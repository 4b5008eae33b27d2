!> Purpose: the fluid domain of a quasi-static state follows the solid contour inside the Newton
!> solve (docs/theory.md, "Quasi-static passage", 5.2): the fluid mesh's contour nodes sit at
!> the solids' current contour positions x0 + u, and the tangent gets the shape derivative of
!> the fluid residual, dR_f / dx_a for every contour node a (the unknown of a contour node's
!> shared id is the solid displacement u_a, and x_a = x0_a + u_a). Only the elements touching
!> the contour change shape; the derivative is the central difference of their element
!> residual (FLU4Q) in each coordinate of each contour node, with a step of 1e-6 of the
!> element's extent (truncation ~1e-12, round-off ~1e-10 relative: Newton stays quadratic).
!> Without it Newton on a fixed fluid mesh does not see how the fluid's load on the contour
!> changes with the contour's position, and the geometric fixed point (mesh, solve, mesh
!> again) diverges where that load is stiffer than the cell (a 10 um cell in the taper).
module quasi_static_shape
  use pakfsi_kinds, only: dp, ik
  use fluid_problem, only: fluid_state
  use fluid_assembly, only: kernel_options
  use fluid_dofs, only: ndof_node
  use pak_kernels, only: flu4q
  use solid_problem, only: solid_state
  use fsi_interface, only: interface_map
  implicit none
  private
  public :: contour_links, link_contour, follow_contour, add_shape_derivative

  integer, parameter :: nen = 4                 !< nodes per fluid element
  integer, parameter :: nee = nen * ndof_node   !< dofs per fluid element
  real(dp), parameter :: step_fraction = 1.0e-6_dp  !< difference step / element extent [-]

  !> Which fluid nodes lie on which solid contour node, and the elements touching them.
  type, public :: contour_links
     integer, allocatable :: fluid_node(:)  !< (n) fluid node
     integer, allocatable :: body(:)        !< (n) its solid body
     integer, allocatable :: solid_node(:)  !< (n) its solid node
     integer, allocatable :: elements(:)    !< fluid elements with a contour node
     logical, allocatable :: on_contour(:)  !< (fluid nnode) node is a contour node
  end type contour_links

contains

  !> The contour links of a new fluid mesh from its interface map.
  subroutine link_contour(map, s, f, links)
    type(interface_map), intent(in)  :: map    !< the interface of the mesh
    type(solid_state), intent(in)    :: s      !< the solids
    type(fluid_state), intent(in)    :: f      !< the fluid on the mesh
    type(contour_links), intent(out) :: links  !< set
    integer :: b, k, e
    allocate (links%fluid_node(0), links%body(0), links%solid_node(0))
    do b = 1, size(s%bodies)
       do k = 1, map%ncontour(b)
          if (map%fluid_node(k, b) <= 0) cycle
          links%fluid_node = [links%fluid_node, map%fluid_node(k, b)]
          links%body = [links%body, b]
          links%solid_node = [links%solid_node, s%bodies(b)%mesh%contour(k)]
       end do
    end do
    allocate (links%on_contour(f%q%nnode))
    links%on_contour = .false.
    links%on_contour(links%fluid_node) = .true.
    links%elements = pack([(e, e = 1, f%q%nelem)], &
         [(any(links%on_contour(f%q%conn(:, e))), e = 1, f%q%nelem)])
  end subroutine link_contour

  !> Put the fluid mesh's contour nodes at the solids' current contour positions x0 + u.
  subroutine follow_contour(links, s, f)
    type(contour_links), intent(in)  :: links  !< contour nodes
    type(solid_state), intent(in)    :: s      !< the solids
    type(fluid_state), intent(inout) :: f      !< the fluid; mesh coordinates updated [m]
    integer :: k
    do k = 1, size(links%fluid_node)
       associate (body => s%bodies(links%body(k)), a => links%solid_node(k))
         f%q%x(:, links%fluid_node(k)) = body%mesh%x0(:, a) + body%u(:, a)
       end associate
    end do
  end subroutine follow_contour

  !> Add dR_f/dx_a of every element touching the contour to the fluid tangent's entries in the
  !> contour nodes' velocity columns (which carry the solid displacements; the fluid velocity
  !> there is 0, so the velocity part of those columns is already removed).
  subroutine add_shape_derivative(links, f, vals)
    type(contour_links), intent(in) :: links    !< contour nodes and their elements
    type(fluid_state), intent(in)   :: f        !< the fluid at the current iterate
    real(dp), intent(inout)         :: vals(:)  !< (fluid nnz) fluid tangent values
    real(dp) :: prm(8), xe(2, nen), ue(ndof_node, nen), zero(2, nen), bf(2, nen)
    real(dp) :: dre(nee)
    integer :: iopt(8), k, e, a, c, i, j
    integer(ik) :: slot
    call kernel_options(f%m, f%dt, prm, iopt)
    zero = 0.0_dp
    do a = 1, nen
       bf(:, a) = f%m%fluid%body_force
    end do
    do k = 1, size(links%elements)
       e = links%elements(k)
       xe = f%q%x(:, f%q%conn(:, e))
       ue = f%u(:, f%q%conn(:, e))
       do a = 1, nen
          if (.not. links%on_contour(f%q%conn(a, e))) cycle
          do c = 1, 2
             call residual_derivative(xe, ue, zero, bf, prm, iopt, a, c, dre)
             j = (a - 1) * ndof_node + c
             do i = 1, nee
                slot = f%sys%slot(i + (j - 1) * nee, e)
                if (slot > 0) vals(slot) = vals(slot) + dre(i)
             end do
          end do
       end do
    end do
  end subroutine add_shape_derivative

  !> Central difference of the element residual in coordinate c of node a.
  subroutine residual_derivative(xe, ue, zero, bf, prm, iopt, a, c, dre)
    real(dp), intent(in)  :: xe(2, nen)         !< element node positions [m]
    real(dp), intent(in)  :: ue(ndof_node, nen) !< element state (vx, vy [m/s], p [Pa])
    real(dp), intent(in)  :: zero(2, nen)       !< old velocity and mesh velocity (steady: 0)
    real(dp), intent(in)  :: bf(2, nen)         !< body force [N/m^3]
    real(dp), intent(in)  :: prm(8)             !< FLU4Q parameters
    integer, intent(in)   :: iopt(8)            !< FLU4Q switches
    integer, intent(in)   :: a, c               !< node, coordinate
    real(dp), intent(out) :: dre(nee)           !< d re / d xe(c, a) [N/m^2 or m/s per rad]
    real(dp) :: xp(2, nen), ske(nee, nee), rp(nee), rm(nee), h
    integer :: ierr_p, ierr_m
    h = step_fraction * maxval(maxval(xe, dim=2) - minval(xe, dim=2))
    xp = xe
    xp(c, a) = xe(c, a) + h
    call flu4q(xp, ue, zero, zero, bf, prm, iopt, ske, rp, ierr_p)
    xp(c, a) = xe(c, a) - h
    call flu4q(xp, ue, zero, zero, bf, prm, iopt, ske, rm, ierr_m)
    dre = 0.0_dp
    ! An element inverted by the step is reported by the assembly itself (ierr there).
    if (ierr_p == 0 .and. ierr_m == 0) dre = (rp - rm) / (2.0_dp * h)
  end subroutine residual_derivative
end module quasi_static_shape
