!> Purpose: the one mesh pipeline of the fluid and of the solid remesh: a PSLG written to a
!> file, meshgen (triangles) and tri2quad (quads) run on it as subprocesses (mesh_tools), the
!> quads read back (formats in docs/mesh_formats.md).
module mesh_pipeline
  use pakfsi_kinds, only: dp
  use mesh_types, only: pslg, quad_mesh
  use mesh_io, only: write_pslg, read_quad_mesh
  use mesh_tools, only: try_tool
  use shell_commands, only: shell_quoted
  use run_timers, only: phase_times, wall_time
  implicit none
  private
  public :: quads_of_pslg

contains

  !> The quad mesh of the PSLG g: files <base>.pslg, <base>.tri and <base>.quad, the tools'
  !> output appended to log. ok = .false. (q then unset) with the reason in why and the tool's
  !> exit code in estat (-1: it could not be started) when meshgen or tri2quad fails; a
  !> malformed tri2quad file is fatal (read_quad_mesh, exit 1).
  subroutine quads_of_pslg(g, base, log, context, q, ok, why, estat, times, nen)
    type(pslg), intent(in)                     :: g        !< the graph to mesh
    character(len=*), intent(in)               :: base     !< path of the work files, no suffix
    character(len=*), intent(in)               :: log      !< file for the tools' output
    character(len=*), intent(in)               :: context  !< e.g. 'step 3', for messages
    type(quad_mesh), intent(out)               :: q        !< the mesh
    logical, intent(out)                       :: ok       !< both tools ran and exited 0
    character(len=*), intent(out)              :: why      !< reason when not
    integer, intent(out)                       :: estat    !< the failing tool's exit code
    type(phase_times), intent(inout), optional :: times    !< pslg (writing), meshgen,
                                                           !< tri2quad, numbering (reading) [s]
    integer, intent(in), optional              :: nen      !< nodes per quad: 4 (default) or 9
    character(len=:), allocatable :: nodes_option
    real(dp) :: t0
    nodes_option = ''
    if (present(nen)) then
       if (nen == 9) nodes_option = ' --nodes 9'
    end if
    t0 = wall_time()
    call write_pslg(base//'.pslg', g)
    if (present(times)) times%pslg = times%pslg + wall_time() - t0
    t0 = wall_time()
    call try_tool('meshgen', shell_quoted(base//'.pslg')//' '//shell_quoted(base//'.tri'), &
         log, context, ok, why, estat)
    if (present(times)) times%meshgen = times%meshgen + wall_time() - t0
    if (.not. ok) return
    t0 = wall_time()
    call try_tool('tri2quad', shell_quoted(base//'.tri')//' '//shell_quoted(base//'.quad')//nodes_option, &
         log, context, ok, why, estat)
    if (present(times)) times%tri2quad = times%tri2quad + wall_time() - t0
    if (.not. ok) return
    t0 = wall_time()
    call read_quad_mesh(base//'.quad', q)
    if (present(times)) times%numbering = times%numbering + wall_time() - t0
  end subroutine quads_of_pslg
end module mesh_pipeline
