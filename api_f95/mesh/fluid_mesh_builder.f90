!> Purpose: make the fluid mesh of a model: PSLG -> meshgen -> tri2quad (subprocesses, files in
!> a work folder) -> quad mesh in memory, with edge midpoints of curved parts moved onto the curve.
module fluid_mesh_builder
  use pakfsi_kinds, only: dp
  use model_types, only: model, size_source
  use mesh_types, only: pslg, quad_mesh
  use mesh_pipeline, only: quads_of_pslg
  use mesh_tools, only: stop_on_tool_failure, tool_failure_text
  use error_handling, only: exit_bad_input
  use pslg_builder, only: build_fluid_pslg
  use boundary_geometry, only: part_is_curved, project_on_curved_part
  use nine_node_geometry, only: snap_curved_midsides
  use run_timers, only: phase_times, wall_time
  implicit none
  private
  public :: make_fluid_mesh, mesh_pslg

contains

  !> Build the fluid mesh of m in folder workdir (files fluid.pslg, fluid.tri, fluid.quad,
  !> mesh.log); context names the step for error messages.
  subroutine make_fluid_mesh(m, workdir, context, q, times, nen)
    type(model), intent(in)          :: m        !< the model
    character(len=*), intent(in)     :: workdir  !< existing folder for the mesh files
    character(len=*), intent(in)     :: context  !< e.g. 'initial mesh', for messages
    type(quad_mesh), intent(out)     :: q        !< the mesh
    type(phase_times), intent(inout) :: times    !< pslg, meshgen, tri2quad times added
    integer, intent(in), optional    :: nen      !< nodes per quad, 4 (default) or 9
    type(pslg) :: g
    type(size_source) :: no_sources(0)
    real(dp) :: t0
    t0 = wall_time()
    call build_fluid_pslg(m, no_sources, g)
    times%pslg = times%pslg + wall_time() - t0
    call mesh_pslg(m, g, workdir, context, q, times, nen)
  end subroutine make_fluid_mesh

  !> Mesh the PSLG g (mesh_pipeline, files fluid.* and mesh.log in workdir) and snap the nodes
  !> of curved parts of m onto their curves (nen = 9: 9-node quads, tri2quad --nodes 9). A failing tool is fatal (stop_on_tool_failure),
  !> except, when `failure` is present, a tool that refused the graph (its exit 2: e.g. a
  !> contour that crossed itself or a wall as the solids moved): then q is unset and the
  !> reason is returned in failure for the caller to end the run as a numerical failure.
  subroutine mesh_pslg(m, g, workdir, context, q, times, nen, failure)
    type(model), intent(in)          :: m        !< the model (curved parts)
    type(pslg), intent(in)           :: g        !< the graph to mesh
    character(len=*), intent(in)     :: workdir  !< existing folder for the mesh files
    character(len=*), intent(in)     :: context  !< e.g. 'step 3', for messages
    type(quad_mesh), intent(out)     :: q        !< the mesh
    type(phase_times), intent(inout) :: times    !< times added
    integer, intent(in), optional    :: nen      !< nodes per quad, 4 (default) or 9
    character(len=*), intent(out), optional :: failure  !< why the graph was refused ('' = meshed)
    character(len=:), allocatable :: log
    character(len=512) :: why
    logical :: ok
    integer :: estat
    real(dp) :: t0
    if (present(failure)) failure = ''
    log = trim(workdir)//'/mesh.log'
    call quads_of_pslg(g, trim(workdir)//'/fluid', log, context, q, ok, why, estat, times, nen)
    if (.not. ok) then
       if (present(failure) .and. estat == exit_bad_input) then
          failure = tool_failure_text(why, log)
          return
       end if
       call stop_on_tool_failure(why, estat, log)
    end if
    t0 = wall_time()
    if (m%mesh%snap_curved) call snap_curved_boundaries(m, q)
    times%numbering = times%numbering + wall_time() - t0
  end subroutine mesh_pslg

  !> Move the nodes of boundary edges on arcs and circles onto the exact curve (the PSLG
  !> nodes are on it already; this places the edge midpoints tri2quad added; 9-node meshes:
  !> then snap_curved_midsides).
  subroutine snap_curved_boundaries(m, q)
    type(model), intent(in)        :: m  !< the model
    type(quad_mesh), intent(inout) :: q  !< the mesh
    logical :: curved(size(m%parts))
    integer :: e, k, ipart
    do ipart = 1, size(m%parts)
       curved(ipart) = part_is_curved(m, ipart)
    end do
    do e = 1, q%nedge
       ipart = q%edge_marker(e)
       if (.not. curved(ipart)) cycle
       do k = 1, 2
          q%x(:, q%edge(k, e)) = project_on_curved_part(m, ipart, q%x(:, q%edge(k, e)))
       end do
    end do
    if (q%nen == 9) call snap_curved_midsides(m, curved, q)
  end subroutine snap_curved_boundaries
end module fluid_mesh_builder
