!> Purpose: run a fluid-solid interaction model, the paper's method (section 2): at every step
!> the fluid mesh is rebuilt around the current solid contours (PSLG -> meshgen -> tri2quad),
!> the old fluid fields are carried to it, fluid and solids are numbered into one system whose
!> interface dofs are shared, Newton solves it, and the solids move (u = u_t + dt v).
!> With *REMESH, STRATEGY=ON_DEMAND the mesh is instead moved with the solids between remeshes
!> (mesh_motion; the mesh velocity enters the fluid equations, ALE) until the criterion trips.
module fsi_run
  use pakfsi_kinds, only: dp, ik
  use model_types, only: model, scheme_trapezoidal, coupling_partitioned, bc_noslip
  use model_types, only: remesh_on_demand, geom_axisymmetric
  use mesh_motion, only: motion_reference, start_motion_reference, move_mesh, worst_quality, &
       interface_motion_ratio, mesh_velocity
  use mesh_types, only: pslg, quad_mesh
  use fluid_mesh_builder, only: mesh_pslg
  use shell_commands, only: make_directory
  use fsi_interface, only: interface_map, add_interface_parts, build_fsi_pslg, match_interface
  use fsi_problem, only: fsi_state, fsi_combine_pattern
  use interface_pressure, only: bind_interface_edges, interface_pressure_force
  use solid_rezone, only: contour_stretch, worst_corner_now, rezone_body
  use solid_remesh, only: transfer_stats
  use solid_remesh_step, only: remesh_body, spacing_ratio, pole_segment_length, &
       contour_creased, crease_cuts
  use fluid_problem, only: fluid_setup
  use fluid_dofs, only: apply_dirichlet
  use fluid_postprocess, only: part_forces, part_fluxes, circumference_factor
  use solid_problem, only: solid_setup, solid_prepare_step, solid_finish_step, solid_restore_step, &
       solid_share_equations, body_ids, mode_euler, mode_trapezoidal, solid_body, solid_state
  use solid_output, only: track_nodes, body_volume, body_centroid, write_solid_fields, &
       add_track_keys, put_solid_state, get_solid_state, tracked_displacement, &
       built_displacement
  use field_transfer, only: transfer_report, transfer_fields, fill_from_nearest
  use point_location, only: bucket_grid, build_bucket_grid, locate_point, interpolate_nodal
  use linear_solver, only: sparse_solver, solver_open, solver_set_pattern, solver_stats, solver_close
  use newton_solver, only: newton_report, newton_solve
  use run_output, only: run_files, append_history, close_outputs, col_len, begin_output_step, &
       end_output_step, write_fluid_fields, add_timing_block, add_solver_counts, begin_run_summary, &
       start_run_outputs
  use json_writer, only: json_doc, json_open, json_close, json_begin_object, json_end_object, json_add
  use run_timers, only: phase_times, wall_time
  use run_control, only: run_options
  use checkpoint_io, only: checkpoint, ckpt_put_real, ckpt_put_int, ckpt_write, ckpt_read, &
       ckpt_get_real, ckpt_get_int
  use c_bridge, only: pk_solver_stats_t
  use passage_watch, only: watch_state, watch_step, watch_all_decided, deformation_index, &
       contact_measures, watch_pack, watch_unpack
  use error_handling, only: info_message, warning_message, fatal_error, exit_internal, exit_bad_input, &
       exit_numerical
  implicit none
  private
  public :: run_fsi_model

  !> Node positions of a solid when the previous fluid mesh was made [m].
  type :: solid_position
     real(dp), allocatable :: x(:,:)
  end type solid_position

  !> What one step reports per solid.
  type :: body_report
     real(dp) :: xc(2) = 0.0_dp, vc(2) = 0.0_dp  !< centroid [m], mean velocity [m/s]
     real(dp) :: force(2) = 0.0_dp               !< fluid force on the body [N/m or N]
     real(dp) :: volume_ratio = 1.0_dp
     real(dp) :: deformation = 0.0_dp            !< (L - W) / (L + W) [-]
     real(dp) :: gap = 0.0_dp                    !< smallest support gap [m] (*CONTACT)
     real(dp) :: contact_force(2) = 0.0_dp       !< force of the supports on the body [N/m or N]
  end type body_report

  !> *SOLID REZONE: a mesh is also rezoned when an element corner's sine falls below this
  !> (a surface layer sheared flat along the capillary wall) [-].
  real(dp), parameter :: rezone_min_corner = 0.15_dp
  !> REZONE_MODE=REMESH: a cell is also remeshed when its mean contour segment has grown beyond
  !> this many times the spacing of its mesh as built (the remesh restores that spacing) [-].
  real(dp), parameter :: remesh_spacing_limit = 1.25_dp

contains

  !> Run FSI model m_in into folder dir.
  subroutine run_fsi_model(m_in, dir, opts, times)
    type(model), intent(in)          :: m_in   !< the model
    character(len=*), intent(in)     :: dir    !< output folder
    type(run_options), intent(in)    :: opts   !< quiet, restart, steps
    type(phase_times), intent(inout) :: times  !< phase timers
    type(model) :: m, m_walls
    type(fsi_state) :: c
    type(interface_map) :: map
    type(quad_mesh) :: q, q_old
    type(sparse_solver) :: solver, solver_s
    type(run_files) :: rf
    type(newton_report) :: rep
    type(body_report), allocatable :: rep_b(:)
    type(watch_state), allocatable :: watch(:)
    real(dp), allocatable :: u_old(:,:), vol0(:), fforce(:,:), flux(:)
    type(solid_position), allocatable :: x_prev(:)
    integer, allocatable :: tracks(:)
    character(len=col_len), allocatable :: cols(:)
    real(dp) :: t, dt, t_start, t0, t_begin, t_loop
    integer :: step, b, total_iter, mode, step0
    logical :: complete, last, decided
    real(dp) :: dt_try
    type(motion_reference) :: motion
    logical :: remeshed
    character(len=200) :: failure
    character(len=200) :: line
    character(len=32) :: mesh_name
    t_start = wall_time()
    m = m_in
    call add_interface_parts(m, map)
    call make_directory(trim(dir)//'/mesh')
    mode = merge(mode_trapezoidal, mode_euler, m%time%scheme == scheme_trapezoidal)
    call solid_setup(c%s, m, mode)
    do b = 1, size(c%s%bodies)
       c%s%bodies(b)%v = spread(m%initial_velocity, 2, c%s%bodies(b)%mesh%nnode)
    end do
    call track_nodes(m, c%s, tracks)
    allocate (vol0(size(c%s%bodies)), rep_b(size(c%s%bodies)), x_prev(size(c%s%bodies)), &
         fforce(2, size(m%forces)), flux(size(m%parts)), watch(size(m%passages)))
    if (m%time%scheme == scheme_trapezoidal .and. any(m%solids%rezone > 0.0_dp)) call &
         fatal_error('run_fsi_model', trim(m%deck_file)//': *SOLID REZONE needs the backward-'// &
         'Euler solid (the trapezoidal rule keeps forces of the step''s start)', exit_bad_input)
    if (any(m%solids%rezone > 0.0_dp .and. m%solids%rezone_remesh) .and. &
         m%time%coupling == coupling_partitioned) call fatal_error('run_fsi_model', &
         trim(m%deck_file)//': *SOLID REZONE_MODE=REMESH needs *COUPLING, TYPE=MONOLITHIC', &
         exit_bad_input)
    if (m%contact%active .and. m%time%coupling == coupling_partitioned) call fatal_error( &
         'run_fsi_model', trim(m%deck_file)//': *CONTACT needs *COUPLING, TYPE=MONOLITHIC', &
         exit_bad_input)
    do b = 1, size(c%s%bodies)
       vol0(b) = body_volume(m, c%s%bodies(b))
    end do
    call fsi_history_columns(m, cols)
    step0 = 0
    t = 0.0_dp
    dt_try = m%time%dt
    if (opts%restart) call read_fsi_checkpoint(trim(dir)//'/checkpoint.bin', m, c, q_old, u_old, &
         x_prev, motion, map, step0, t, dt_try, watch)
    if (opts%restart) call track_nodes(m, c%s, tracks)
    t_begin = t
    call start_run_outputs(rf, dir, cols, opts%restart, step0)
    call solver_open(solver, m%solver%kind)
    if (m%time%coupling == coupling_partitioned) then
       m_walls = m
       m_walls%parts(map%part)%bc = bc_noslip
       call solver_open(solver_s, m%solver%kind)
       call solver_set_pattern(solver_s, c%s%pat)
    end if
    dt = m%time%dt
    total_iter = 0
    step = step0
    t_loop = wall_time()
    ! The loop runs on time: a failed step is retried with half the step (down to DT_MIN), after
    ! which the step grows back towards DT.
    do while (t < m%time%end_time - 1.0e-9_dp * dt)
       step = step + 1
       dt_try = min(dt_try, m%time%end_time - t)
       write (line, '(a,i0,a,es12.5,a)') 'step ', step, ' (t = ', t + dt_try, ' s)'
       call solid_prepare_step(c%s, t + dt_try, dt_try, 1.0_dp)
       call remesh_fluid(m, c, map, trim(dir)//'/mesh', trim(line), allocated(u_old), q_old, &
            motion, q, remeshed, times)
       do
          if (m%time%coupling == coupling_partitioned) then
             call partitioned_step(m, m_walls, c, map, q, q_old, u_old, x_prev, remeshed, solver, &
                  solver_s, t + dt_try, dt_try, trim(line), times, rep)
             exit
          end if
          t0 = wall_time()
          call fluid_setup(c%f, m, q)
          call initial_fluid_state(m, c, map, q, q_old, u_old, x_prev, .not. allocated(u_old), &
               remeshed, dt_try, times)
          call start_fluid_step(m, c, q, t + dt_try, dt_try)
          call share_interface(c, map)
          call bind_interface_edges(c%s, c%f%d, map, q, m%time%follower_pressure, &
               m%fluid%geometry == geom_axisymmetric, c%edges)
          call fsi_combine_pattern(c)
          times%numbering = times%numbering + wall_time() - t0
          call solver_set_pattern(solver, c%pat)
          call newton_solve(c, solver, m%newton, trim(line), times, rep, failure)
          if (len_trim(failure) == 0) failure = excess_solid_motion(m, c)
          if (len_trim(failure) == 0) exit
          call retry_smaller_fsi_step(m, c, trim(line), failure, dt_try)
          write (line, '(a,i0,a,es12.5,a)') 'step ', step, ' (t = ', t + dt_try, ' s)'
       end do
       t = t + dt_try
       call solid_finish_step(c%s)
       call rezone_solids(m, c%s, trim(dir)//'/mesh', trim(line), tracks)
       total_iter = total_iter + rep%iterations
       t0 = wall_time()
       call report_bodies(m, c, map, vol0, rep_b)
       call watch_passages(m, c, rep_b, t, watch)
       decided = m%stop_when_decided .and. watch_all_decided(watch)
       if (size(m%forces) > 0) call part_forces(m, q, c%f%sys%resid, fforce)
       call part_fluxes(m, q, c%f%sys%normal, c%f%u, flux)
       call append_history(rf, fsi_history_row(m, c, tracks, rep_b, fforce, flux, step, t, rep, &
            remeshed))
       call keep_for_transfer(c, q, q_old, u_old, x_prev)
       ! The next step's size before the checkpoint, so that a restart continues with it.
       dt_try = next_step_size(m, c, dt_try)
       last = t >= m%time%end_time - 1.0e-9_dp * dt .or. decided
       if (modulo(step, m%time%output_every) == 0 .or. last .or. step == step0 + opts%max_steps) then
          write (mesh_name, '(a,i6.6)') 'fluid_', step
          call begin_output_step(rf, step, t)
          call write_fluid_fields(rf, mesh_at_step_end(c, map, q), trim(mesh_name), .true., c%f%u)
          call write_solid_fields(rf, m, c%s)
          call end_output_step(rf)
          call write_fsi_checkpoint(trim(dir)//'/checkpoint.bin', m, c, q_old, u_old, x_prev, &
               motion, map, step, t, dt_try, watch)
       end if
       times%output = times%output + wall_time() - t0
       if (.not. opts%quiet) call fsi_progress(step, t, t_begin, m%time%end_time, rep, c%neq, &
            wall_time() - t_start, wall_time() - t_loop)
       if (step == step0 + opts%max_steps .or. decided) exit
    end do
    decided = watch_all_decided(watch)
    complete = t >= m%time%end_time - 1.0e-9_dp * dt .or. (decided .and. m%stop_when_decided)
    if (decided .and. t < m%time%end_time - 1.0e-9_dp * dt) then
       write (line, '(a,es12.5,a)') 'pakfsi: every *PASSAGE solid passed or arrested at t = ', t, &
            ' s: run ended'
       call info_message(trim(line))
    end if
    call close_outputs(rf)
    times%total = times%startup + times%deck + wall_time() - t_start
    call write_fsi_summary(m, c, dir, tracks, rep_b, watch, fforce, step, t, total_iter, &
         complete, solver_stats(solver), motion%remesh_count, times)
    call solver_close(solver)
  end subroutine run_fsi_model

  !> Write the state needed to continue after `step`: the step's fluid mesh and state, the
  !> solids' states and their positions on that mesh, the remesh count, the *PASSAGE watches and
  !> (ON_DEMAND) the mesh of the last remesh and the interface map (atomic: a killed run keeps
  !> the last one).
  subroutine write_fsi_checkpoint(path, m, c, q, u, x_prev, motion, map, step, t, dt_try, watch)
    character(len=*), intent(in)     :: path       !< DIR/checkpoint.bin
    type(model), intent(in)          :: m          !< the model
    type(fsi_state), intent(in)      :: c          !< the coupled system
    type(quad_mesh), intent(in)      :: q          !< the step's fluid mesh
    real(dp), intent(in)             :: u(:,:)     !< (3, nnode) fluid state
    type(solid_position), intent(in) :: x_prev(:)  !< solid node positions on q
    type(motion_reference), intent(in) :: motion   !< the mesh of the last remesh
    type(interface_map), intent(in)  :: map        !< the interface of q
    integer, intent(in)              :: step       !< the step
    real(dp), intent(in)             :: t, dt_try  !< time, step size in use [s]
    type(watch_state), intent(in)    :: watch(:)   !< the *PASSAGE watches
    type(checkpoint) :: ck
    integer :: b
    character(len=16) :: tag
    call ckpt_put_int(ck, 'step', reshape([step], [1, 1]))
    call ckpt_put_real(ck, 'time', reshape([t, dt_try], [2, 1]))
    call ckpt_put_real(ck, 'fluid_x', q%x)
    call ckpt_put_int(ck, 'fluid_marker', reshape(q%node_marker, [1, q%nnode]))
    call ckpt_put_int(ck, 'fluid_conn', q%conn)
    call ckpt_put_int(ck, 'fluid_edge', q%edge)
    call ckpt_put_int(ck, 'fluid_edge_marker', reshape(q%edge_marker, [1, q%nedge]))
    call ckpt_put_real(ck, 'fluid_u', u)
    call ckpt_put_int(ck, 'remesh_count', reshape([motion%remesh_count], [1, 1]))
    if (m%remesh%strategy == remesh_on_demand) then
       call ckpt_put_real(ck, 'fluid_x_ref', motion%x_ref)
       call ckpt_put_int(ck, 'interface_ncontour', reshape(map%ncontour, [1, size(map%ncontour)]))
       call ckpt_put_int(ck, 'interface_fluid_node', map%fluid_node)
    end if
    call put_solid_state(ck, c%s)
    call ckpt_put_real(ck, 'passage_watch', watch_pack(watch))
    do b = 1, size(c%s%bodies)
       write (tag, '(a,i0,a)') 'solid', b, '_'
       call ckpt_put_real(ck, trim(tag)//'x_prev', x_prev(b)%x)
    end do
    call ckpt_write(ck, path)
  end subroutine write_fsi_checkpoint

  !> Read what write_fsi_checkpoint wrote (the solids already set up from the deck).
  subroutine read_fsi_checkpoint(path, m, c, q, u, x_prev, motion, map, step, t, dt_try, watch)
    character(len=*), intent(in)         :: path       !< DIR/checkpoint.bin
    type(model), intent(in)              :: m          !< the model
    type(fsi_state), intent(inout)       :: c          !< the coupled system (solid states set)
    type(quad_mesh), intent(out)         :: q          !< the last fluid mesh
    real(dp), allocatable, intent(out)   :: u(:,:)     !< its fluid state
    type(solid_position), intent(inout)  :: x_prev(:)  !< solid node positions on q
    type(motion_reference), intent(inout) :: motion    !< the mesh of the last remesh
    type(interface_map), intent(inout)   :: map        !< the interface of q (ON_DEMAND)
    integer, intent(out)                 :: step       !< the step the checkpoint ends
    real(dp), intent(out)                :: t, dt_try  !< its time and step size [s]
    type(watch_state), intent(inout)     :: watch(:)   !< the *PASSAGE watches
    type(checkpoint) :: ck
    type(quad_mesh) :: q_ref
    integer, allocatable :: ia(:,:)
    real(dp), allocatable :: ra(:,:)
    integer :: b
    character(len=16) :: tag
    call ckpt_read(ck, path)
    call ckpt_get_int(ck, 'step', ia)
    step = ia(1, 1)
    call ckpt_get_real(ck, 'time', ra)
    t = ra(1, 1)
    dt_try = ra(2, 1)
    call ckpt_get_real(ck, 'fluid_x', q%x)
    q%nnode = size(q%x, 2)
    call ckpt_get_int(ck, 'fluid_marker', ia)
    q%node_marker = ia(1, :)
    call ckpt_get_int(ck, 'fluid_conn', q%conn)
    q%nelem = size(q%conn, 2)
    call ckpt_get_int(ck, 'fluid_edge', q%edge)
    q%nedge = size(q%edge, 2)
    call ckpt_get_int(ck, 'fluid_edge_marker', ia)
    q%edge_marker = ia(1, :)
    call ckpt_get_real(ck, 'fluid_u', u)
    if (m%remesh%strategy == remesh_on_demand) then
       q_ref = q
       call ckpt_get_real(ck, 'fluid_x_ref', q_ref%x)
       call start_motion_reference(q_ref, .false., motion)
       call ckpt_get_int(ck, 'interface_ncontour', ia)
       map%ncontour = ia(1, :)
       call ckpt_get_int(ck, 'interface_fluid_node', map%fluid_node)
    end if
    call ckpt_get_int(ck, 'remesh_count', ia)
    motion%remesh_count = ia(1, 1)
    call get_solid_state(ck, c%s)
    call ckpt_get_real(ck, 'passage_watch', ra)
    call watch_unpack(ra, watch)
    do b = 1, size(c%s%bodies)
       write (tag, '(a,i0,a)') 'solid', b, '_'
       call ckpt_get_real(ck, trim(tag)//'x_prev', x_prev(b)%x)
    end do
  end subroutine read_fsi_checkpoint

  !> After a failed coupled step: restore the solids, halve the step and prepare it again on the
  !> same fluid mesh; below DT_MIN the run stops with exit code 3 (results and the last
  !> checkpoint kept).
  subroutine retry_smaller_fsi_step(m, c, context, failure, dt_try)
    type(model), intent(in)        :: m        !< the model
    type(fsi_state), intent(inout) :: c        !< the coupled system (solids restored)
    character(len=*), intent(in)   :: context  !< the failed step, for messages
    character(len=*), intent(in)   :: failure  !< why it failed
    real(dp), intent(inout)        :: dt_try   !< step tried, halved on return [s]
    character(len=32) :: num
    call solid_restore_step(c%s)
    dt_try = 0.5_dp * dt_try
    if (dt_try < m%time%dt_min) call fatal_error('run_fsi_model', context//': '//trim(failure)// &
         '; no smaller step allowed (DT_MIN), run stopped (last checkpoint kept)', exit_numerical)
    write (num, '(es10.3)') dt_try
    call warning_message('run_fsi_model', context//': '//trim(failure)//'; retrying with dt = '// &
         trim(adjustl(num))//' s')
    call solid_prepare_step(c%s, c%s%t - c%s%dt + dt_try, dt_try, 1.0_dp)
  end subroutine retry_smaller_fsi_step

  !> With MAX_MOVE > 0: why a converged step is not accepted ('' if it is): a solid node moved
  !> more than move_excess x MAX_MOVE x its body's mean contour spacing in the step (the step
  !> size was chosen for MAX_MOVE: a jump far beyond it is a sudden fold, e.g. a cell's tip
  !> shooting along the axis, that a smaller step may avoid).
  function excess_solid_motion(m, c) result(failure)
    type(model), intent(in)     :: m        !< the model
    type(fsi_state), intent(in) :: c        !< the coupled system after Newton
    character(len=200) :: failure
    real(dp), parameter :: move_excess = 4.0_dp
    real(dp) :: jump   ! the largest nodal motion of the step / mean contour spacing [-]
    integer :: b, node
    failure = ''
    if (m%time%max_move <= 0.0_dp) return
    do b = 1, size(c%s%bodies)
       associate (body => c%s%bodies(b))
         node = maxloc(norm2(body%u - body%u_t, dim=1), dim=1)
         jump = norm2(body%u(:, node) - body%u_t(:, node)) / mean_contour_spacing(body)
         if (jump > move_excess * m%time%max_move) then
            write (failure, '(a,i0,3a,f0.2,a,f0.2,a)') 'node ', node, ' of solid ', &
                 trim(m%solids(body%spec)%name), ' moved ', jump, &
                 ' contour spacings in the step (MAX_MOVE ', m%time%max_move, ')'
            return
         end if
       end associate
    end do
  end function excess_solid_motion

  !> Mean distance between consecutive contour nodes of a body in its current position [m].
  real(dp) function mean_contour_spacing(body) result(spacing)
    type(solid_body), intent(in) :: body  !< the body
    integer :: k, n
    associate (ct => body%mesh%contour)
      n = size(ct)
      spacing = sum([(norm2(body%mesh%x0(:, ct(modulo(k, n) + 1)) + body%u(:, ct(modulo(k, n) &
           + 1)) - body%mesh%x0(:, ct(k)) - body%u(:, ct(k))), k = 1, n)]) / n
    end associate
  end function mean_contour_spacing

  !> The step after a converged one of size dt_done: it grows back by at most 2 towards DT (after
  !> a cut step) and, with MAX_MOVE > 0, is the size at which the fastest solid node would move
  !> MAX_MOVE times its body's mean contour spacing, never below DT_MIN.
  real(dp) function next_step_size(m, c, dt_done) result(dt_next)
    type(model), intent(in)     :: m        !< the model
    type(fsi_state), intent(in) :: c        !< the coupled system after the step
    real(dp), intent(in)        :: dt_done  !< the step just done [s]
    real(dp) :: vmax
    integer :: b
    dt_next = min(m%time%dt, 2.0_dp * dt_done)
    if (m%time%max_move <= 0.0_dp) return
    do b = 1, size(c%s%bodies)
       vmax = maxval(norm2(c%s%bodies(b)%v, dim=1))
       if (vmax > 0.0_dp) dt_next = min(dt_next, m%time%max_move * &
            mean_contour_spacing(c%s%bodies(b)) / vmax)
    end do
    dt_next = max(dt_next, m%time%dt_min)
  end function next_step_size

  !> The step's fluid mesh. EVERY_STEP (and the first step): a new mesh around the solids'
  !> current contours, the interface midpoints placed on the solid nodes, the curved walls
  !> snapped. ON_DEMAND: the previous mesh moved with the solids (mesh_motion), unless an
  !> interface node has moved more than MOVE_FRACTION x its local size since the last remesh,
  !> or the worst element quality is below MIN_QUALITY (or <= 0: inverted): then a new mesh.
  subroutine remesh_fluid(m, c, map, workdir, context, have_old, q_old, motion, q, remeshed, &
       times)
    type(model), intent(in)               :: m         !< the model (with interface parts)
    type(fsi_state), intent(in)           :: c         !< the coupled system (solid positions)
    type(interface_map), intent(inout)    :: map       !< interface map, rebuilt on a remesh
    character(len=*), intent(in)          :: workdir   !< mesh folder
    character(len=*), intent(in)          :: context   !< the step, for messages
    logical, intent(in)                   :: have_old  !< q_old holds the previous step's mesh
    type(quad_mesh), intent(in)           :: q_old     !< the previous step's mesh
    type(motion_reference), intent(inout) :: motion    !< the mesh of the last remesh
    type(quad_mesh), intent(out)          :: q         !< the step's fluid mesh
    logical, intent(out)                  :: remeshed  !< a new mesh was made
    type(phase_times), intent(inout)      :: times     !< timers (motion counts as transfer)
    type(pslg) :: g
    integer, allocatable :: nodes(:)
    real(dp), allocatable :: x_target(:,:)
    real(dp) :: t0, ratio, qual
    integer :: worst_elem
    character(len=200) :: why
    if (have_old .and. m%remesh%strategy == remesh_on_demand .and. same_contour_counts(c, map)) then
       t0 = wall_time()
       call interface_targets(c, map, nodes, x_target)
       q = q_old
       call move_mesh(motion, nodes, x_target, q)
       ratio = interface_motion_ratio(motion, nodes, x_target)
       call worst_quality(q, qual, worst_elem)
       times%transfer = times%transfer + wall_time() - t0
       remeshed = .not. (ratio <= m%remesh%move_fraction .and. qual >= m%remesh%min_quality &
            .and. qual > 0.0_dp)
       if (.not. remeshed) return
       write (why, '(a,a,f7.3,a,f7.3,a,i0,a)') context, ': remeshing (interface moved', ratio, &
            ' x local size, worst quality', qual, ' at element ', worst_elem, ')'
       call info_message(trim(why))
    end if
    t0 = wall_time()
    call build_fsi_pslg(m, c%s, map, g)
    times%pslg = times%pslg + wall_time() - t0
    call mesh_pslg(m, g, workdir, context, q, times)
    call match_interface(c%s, map, q, g%nseg, context)
    remeshed = .true.
    call start_motion_reference(q, .true., motion)
  end subroutine remesh_fluid

  !> True when every solid still has the contour node count of the interface map (a remeshed
  !> solid may have another; the fluid must then be remeshed).
  logical function same_contour_counts(c, map) result(same)
    type(fsi_state), intent(in)     :: c    !< the coupled system
    type(interface_map), intent(in) :: map  !< the interface of the previous mesh
    integer :: b
    same = .true.
    do b = 1, size(c%s%bodies)
       same = same .and. size(c%s%bodies(b)%mesh%contour) == map%ncontour(b)
    end do
  end function same_contour_counts

  !> The step's fluid mesh moved with the solids to the end of the step, for the output: the
  !> interface nodes onto the contour at t_n, the interior nodes by the motion of *REMESH
  !> ON_DEMAND, the walls fixed; so fluid and solids in results.h5 are at the same time.
  function mesh_at_step_end(c, map, q) result(q_end)
    type(fsi_state), intent(in)     :: c      !< the coupled system after the step
    type(interface_map), intent(in) :: map    !< the interface of q
    type(quad_mesh), intent(in)     :: q      !< the step's mesh (solids at the step start)
    type(quad_mesh) :: q_end
    type(motion_reference) :: ref
    integer, allocatable :: nodes(:)
    real(dp), allocatable :: x_target(:,:)
    q_end = q
    call start_motion_reference(q, .false., ref)
    call interface_targets(c, map, nodes, x_target)
    call move_mesh(ref, nodes, x_target, q_end)
  end function mesh_at_step_end

  !> The fluid interface nodes and the current positions of their solid contour nodes (the
  !> positions the PSLG of a remesh would use, bit for bit).
  subroutine interface_targets(c, map, nodes, x_target)
    type(fsi_state), intent(in)        :: c              !< the coupled system
    type(interface_map), intent(in)    :: map            !< the interface
    integer, allocatable, intent(out)  :: nodes(:)       !< fluid node ids
    real(dp), allocatable, intent(out) :: x_target(:,:)  !< (2, size(nodes)) positions [m]
    integer :: b, k, n, kc
    allocate (nodes(count(map%fluid_node > 0)), x_target(2, count(map%fluid_node > 0)))
    n = 0
    do b = 1, size(c%s%bodies)
       do k = 1, map%ncontour(b)
          if (map%fluid_node(k, b) == 0) cycle
          n = n + 1
          kc = c%s%bodies(b)%mesh%contour(k)
          nodes(n) = map%fluid_node(k, b)
          x_target(:, n) = c%s%bodies(b)%mesh%x0(:, kc) + c%s%bodies(b)%u(:, kc)
       end do
    end do
  end subroutine interface_targets

  !> The fluid state on the step's mesh: the initial velocity at the first step; on a new mesh
  !> the old fields carried over (nodes the old mesh does not cover, where a solid was, take the
  !> solid's velocity there and the nearest pressure); on a moved mesh (no remesh) the old
  !> nodal values as they are, with the mesh velocity w = (x - x_old)/dt (ALE). Interface
  !> nodes take the solid velocity.
  subroutine initial_fluid_state(m, c, map, q, q_old, u_old, x_prev, first, remeshed, dt, times)
    type(model), intent(in)              :: m          !< the model
    type(fsi_state), intent(inout)       :: c          !< the coupled system (fluid state set)
    type(interface_map), intent(in)      :: map        !< the interface
    type(quad_mesh), intent(in)          :: q          !< the new fluid mesh
    type(quad_mesh), intent(in)          :: q_old      !< the previous fluid mesh
    real(dp), intent(in)                 :: u_old(:,:) !< (3, old nnode) previous fluid state
    type(solid_position), intent(in)     :: x_prev(:)  !< solid node positions of the old mesh
    logical, intent(in)                  :: first      !< first step (no old mesh)
    logical, intent(in)                  :: remeshed   !< q is a new mesh (else q_old moved)
    real(dp), intent(in)                 :: dt         !< the step [s]
    type(phase_times), intent(inout)     :: times      !< transfer time added
    type(transfer_report) :: rep
    logical, allocatable :: found(:)
    real(dp) :: t0
    t0 = wall_time()
    if (first) then
       c%f%u(1, :) = m%initial_velocity(1)
       c%f%u(2, :) = m%initial_velocity(2)
       c%f%u(3, :) = 0.0_dp
    else if (.not. remeshed) then
       c%f%u = u_old
       call mesh_velocity(q_old%x, q%x, dt, c%f%wmesh)
    else
       allocate (found(q%nnode))
       call transfer_fields(q_old, u_old, q, c%f%u, found, rep)
       if (rep%unresolved > 0) then
          call fill_from_nearest(q%x, c%f%u, found)
          call velocity_from_solids(c, q, x_prev)
       end if
    end if
    call set_interface_velocity(c, map)
    times%transfer = times%transfer + wall_time() - t0
  end subroutine initial_fluid_state

  !> The fluid velocity at the interface nodes = the solid velocity at the start of the step.
  subroutine set_interface_velocity(c, map)
    type(fsi_state), intent(inout)  :: c    !< the coupled system
    type(interface_map), intent(in) :: map  !< the interface
    integer :: b, k
    do b = 1, size(c%s%bodies)
       do k = 1, map%ncontour(b)
          if (map%fluid_node(k, b) == 0) cycle
          c%f%u(1:2, map%fluid_node(k, b)) = c%s%bodies(b)%v(:, c%s%bodies(b)%mesh%contour(k))
       end do
    end do
  end subroutine set_interface_velocity

  !> Time data of the fluid step and its prescribed values at t.
  subroutine start_fluid_step(m, c, q, t, dt)
    type(model), intent(in)        :: m      !< the model whose conditions apply
    type(fsi_state), intent(inout) :: c      !< the coupled system
    type(quad_mesh), intent(in)    :: q      !< the fluid mesh
    real(dp), intent(in)           :: t, dt  !< end of the step and step [s]
    c%f%uold = c%f%u
    c%f%dt = dt
    c%f%t = t
    c%f%steady = .false.
    call apply_dirichlet(m, q, c%f%d, t, .false., c%f%u)
  end subroutine start_fluid_step

  !> One loosely coupled step (explicit Dirichlet-Neumann, for the stability study only): the
  !> fluid with the interface velocity prescribed from the solid at t, then the solid under the
  !> fluid forces of that solution. Unstable when the added mass is large (rho_s / rho_f ~ 1).
  subroutine partitioned_step(m, m_walls, c, map, q, q_old, u_old, x_prev, remeshed, solver, &
       solver_s, t, dt, context, times, rep)
    type(model), intent(in)             :: m          !< the model
    type(model), intent(in)             :: m_walls    !< the model with the interfaces as walls
    type(fsi_state), intent(inout)      :: c          !< fluid and solid states
    type(interface_map), intent(in)     :: map        !< the interface
    type(quad_mesh), intent(in)         :: q, q_old   !< new and previous fluid meshes
    real(dp), allocatable, intent(in)   :: u_old(:,:) !< previous fluid state
    type(solid_position), intent(in)    :: x_prev(:)  !< solid positions on q_old
    logical, intent(in)                 :: remeshed   !< q is a new mesh (else q_old moved)
    type(sparse_solver), intent(inout)  :: solver     !< fluid solver
    type(sparse_solver), intent(inout)  :: solver_s   !< solid solver
    real(dp), intent(in)                :: t, dt      !< end of the step, step [s]
    character(len=*), intent(in)        :: context    !< the step, for messages
    type(phase_times), intent(inout)    :: times      !< timers
    type(newton_report), intent(out)    :: rep        !< iterations of both solves
    type(newton_report) :: rep_s
    real(dp) :: t0
    integer :: b, k
    t0 = wall_time()
    call fluid_setup(c%f, m_walls, q)
    call initial_fluid_state(m, c, map, q, q_old, u_old, x_prev, .not. allocated(u_old), &
         remeshed, dt, times)
    call start_fluid_step(m_walls, c, q, t, dt)
    call set_interface_velocity(c, map)
    times%numbering = times%numbering + wall_time() - t0
    call solver_set_pattern(solver, c%f%sys%pat)
    call newton_solve(c%f, solver, m%newton, context//' (fluid)', times, rep)
    do b = 1, size(c%s%bodies)
       c%s%bodies(b)%f_ext = 0.0_dp
       do k = 1, map%ncontour(b)
          if (map%fluid_node(k, b) == 0) cycle
          c%s%bodies(b)%f_ext(:, c%s%bodies(b)%mesh%contour(k)) = &
               -c%f%sys%resid(1:2, map%fluid_node(k, b))
       end do
    end do
    call newton_solve(c%s, solver_s, m%newton, context//' (solid)', times, rep_s)
    rep%iterations = rep%iterations + rep_s%iterations
    c%neq = c%f%d%neq + c%s%neq
  end subroutine partitioned_step

  !> Give fluid nodes that lie inside a solid's previous position that solid's velocity there.
  subroutine velocity_from_solids(c, q, x_prev)
    type(fsi_state), intent(inout)   :: c               !< the coupled system
    type(quad_mesh), intent(in)      :: q               !< the new fluid mesh
    type(solid_position), intent(in) :: x_prev(:)       !< solid node positions of the old mesh
    type(quad_mesh) :: sq
    type(bucket_grid) :: grid
    real(dp) :: xi(2)
    integer :: b, i, e
    do b = 1, size(c%s%bodies)
       sq%nnode = c%s%bodies(b)%mesh%nnode
       sq%nelem = c%s%bodies(b)%mesh%nelem
       sq%x = x_prev(b)%x
       sq%conn = c%s%bodies(b)%mesh%conn
       call build_bucket_grid(sq, grid)
       do i = 1, q%nnode
          call locate_point(sq, grid, q%x(:, i), e, xi)
          if (e > 0) c%f%u(1:2, i) = interpolate_nodal(sq, e, xi, c%s%bodies(b)%v)
       end do
    end do
  end subroutine velocity_from_solids

  !> Give the solid contour nodes the fluid's velocity equation ids and renumber the solids.
  subroutine share_interface(c, map)
    type(fsi_state), intent(inout)  :: c    !< the coupled system
    type(interface_map), intent(in) :: map  !< the interface
    type(body_ids), allocatable :: shared(:)
    integer :: b, k
    allocate (shared(size(c%s%bodies)))
    do b = 1, size(c%s%bodies)
       allocate (shared(b)%id(2, c%s%bodies(b)%mesh%nnode))
       shared(b)%id = 0
       do k = 1, map%ncontour(b)
          if (map%fluid_node(k, b) == 0) cycle
          shared(b)%id(:, c%s%bodies(b)%mesh%contour(k)) = c%f%d%id(1:2, map%fluid_node(k, b))
       end do
    end do
    call solid_share_equations(c%s, c%f%d%neq, shared)
  end subroutine share_interface

  !> Rezone every solid whose contour has stretched beyond its *SOLID REZONE ratio, or whose
  !> mesh has a corner sharper than asin(rezone_min_corner): by smoothing (solid_rezone) or, with
  !> REZONE_MODE=REMESH, by a new mesh (remesh_solid; also when the mean contour segment has
  !> grown beyond remesh_spacing_limit times the built spacing).
  subroutine rezone_solids(m, s, workdir, context, tracks)
    type(model), intent(in)          :: m          !< the model
    type(solid_state), intent(inout) :: s          !< the solids at the end of a converged step
    character(len=*), intent(in)     :: workdir    !< folder for the mesher's work files
    character(len=*), intent(in)     :: context    !< the step, for messages
    integer, allocatable, intent(inout) :: tracks(:)  !< tracked nodes (*TRACK)
    real(dp) :: ratio, corner, spacing
    integer :: b
    logical :: ok
    character(len=400) :: why
    character(len=16) :: method
    character(len=320) :: text
    real(dp) :: pole
    pole = pole_segment_length(m, m%fluid%geometry == geom_axisymmetric)
    do b = 1, size(s%bodies)
       associate (spec => m%solids(s%bodies(b)%spec))
         if (spec%rezone <= 0.0_dp) cycle
         corner = worst_corner_now(s%bodies(b))
         if (spec%rezone_remesh) then
            ratio = contour_stretch(s%bodies(b), pole)
            spacing = spacing_ratio(s%bodies(b))
            if (ratio > spec%rezone .or. corner < rezone_min_corner .or. &
                 spacing > remesh_spacing_limit .or. contour_creased(s%bodies(b))) &
                 call remesh_solid(m, s, b, workdir, context, ratio, corner, spacing, pole, &
                 tracks)
            cycle
         end if
         ratio = contour_stretch(s%bodies(b))
         if (ratio <= spec%rezone .and. corner >= rezone_min_corner) cycle
         call rezone_body(s%bodies(b), ratio > spec%rezone, spec%rezone_best, ok, why, method)
         if (ok) then
            write (text, '(a,f0.2,a,f0.2,a,f0.3,a)') context//': solid '//trim(spec%name)// &
                 ' rezoned by '//trim(method)//' smoothing (longest contour segment ', ratio, &
                 ' times the mean, now ', contour_stretch(s%bodies(b)), &
                 '; worst corner sine now ', worst_corner_now(s%bodies(b)), ')'
            call info_message(trim(text))
         else
            call warning_message('rezone_solids', context//': solid '//trim(spec%name)// &
                 ' not rezoned: '//trim(why))
         end if
       end associate
    end do
  end subroutine rezone_solids

  !> Remesh solid b (REZONE_MODE=REMESH, solid_remesh_step), find the tracked nodes anew and
  !> report it; a failed remesh is a warning (the body goes on with its mesh).
  subroutine remesh_solid(m, s, b, workdir, context, ratio, corner, spacing, pole, tracks)
    type(model), intent(in)          :: m          !< the model
    type(solid_state), intent(inout) :: s          !< the solids at the end of a converged step
    integer, intent(in)              :: b          !< the body
    character(len=*), intent(in)     :: workdir    !< folder for the mesher's work files
    character(len=*), intent(in)     :: context    !< the step, for messages
    real(dp), intent(in)             :: ratio      !< longest over mean contour segment before
                                                   !< (pole segments against their clearance) [-]
    real(dp), intent(in)             :: corner     !< worst corner sine before [-]
    real(dp), intent(in)             :: spacing    !< mean contour segment before over the
                                                   !< built one [-]
    real(dp), intent(in)             :: pole       !< length a pole segment may have
                                                   !< (pole_segment_length) [m]
    integer, allocatable, intent(inout) :: tracks(:)  !< tracked nodes (*TRACK)
    type(transfer_stats) :: stats
    type(crease_cuts) :: cuts
    logical :: ok
    character(len=400) :: why
    character(len=700) :: text
    character(len=120) :: creases
    character(len=:), allocatable :: name
    name = trim(m%solids(s%bodies(b)%spec)%name)
    call remesh_body(s, b, m%fluid%geometry == geom_axisymmetric, workdir, context, stats, cuts, &
         ok, why)
    if (.not. ok) then
       call warning_message('rezone_solids', context//': solid '//name//' not remeshed: '// &
            trim(why))
       return
    end if
    call track_nodes(m, s, tracks)
    associate (body => s%bodies(b))
      write (text, '(a,i0,3(a,f0.3),3(a,i0),3(a,f0.3),a,i0,a,es9.2,a,f0.3,a)') context// &
           ': solid '// &
           name//' remeshed (mesh ', body%generation, '; longest contour segment ', ratio, &
           ' x the mean, mean ', spacing, ' x the built spacing, worst corner sine ', corner, &
           '; now ', body%mesh%nelem, ' elements, ', body%mesh%nnode, ' nodes, ', &
           size(body%mesh%contour), ' on the contour; longest segment ', contour_stretch(body, pole), &
           ' x the mean, mean ', spacing_ratio(body), ' x built, worst corner sine ', &
           worst_corner_now(body), '; ', stats%n_outside, &
           ' points clamped, largest det V0 correction ', stats%max_det_correction, &
           '; shear strain energy kept ', 100.0_dp * stats%strain_after / &
           max(stats%strain_before, tiny(1.0_dp)), ' %'
    end associate
    creases = ''
    if (cuts%n_cut > 0) write (creases, '(a,i0,a,i0,a,es9.2,a,es9.2,a)') '; ', cuts%n_cut, &
         ' contour crease(s) cut, ', cuts%n_dropped, ' points dropped, widest ', cuts%widest, &
         ' m, area ', cuts%area, ' m^2'
    text = trim(text)//trim(creases)//')'
    call info_message(trim(text))
  end subroutine remesh_solid

  !> Centroid, mean velocity, fluid force (minus the fluid residual at the interface nodes)
  !> and volume ratio of every solid.
  subroutine report_bodies(m, c, map, vol0, rep)
    type(model), intent(in)             :: m       !< the model
    type(fsi_state), intent(in)         :: c       !< the coupled system
    type(interface_map), intent(in)     :: map     !< the interface
    real(dp), intent(in)                :: vol0(:) !< initial volumes
    type(body_report), intent(out)      :: rep(:)  !< per solid
    integer :: b, k
    do b = 1, size(c%s%bodies)
       call body_centroid(m, c%s%bodies(b), rep(b)%xc, rep(b)%vc)
       rep(b)%force = 0.0_dp
       do k = 1, map%ncontour(b)
          if (map%fluid_node(k, b) == 0) cycle
          rep(b)%force = rep(b)%force - c%f%sys%resid(1:2, map%fluid_node(k, b))
       end do
       rep(b)%force = (rep(b)%force + interface_pressure_force(c%edges, c%s, c%f%u(3, :), b)) * &
            circumference_factor(m)
       rep(b)%volume_ratio = body_volume(m, c%s%bodies(b)) / vol0(b)
       rep(b)%deformation = deformation_index(m, c%s%bodies(b))
       call contact_measures(c%s, b, rep(b)%gap, rep(b)%contact_force)
       rep(b)%contact_force = rep(b)%contact_force * circumference_factor(m)
    end do
  end subroutine report_bodies

  !> Update the *PASSAGE watches after a converged step ending at t; report what was decided.
  subroutine watch_passages(m, c, rep_b, t, watch)
    type(model), intent(in)            :: m         !< the model
    type(fsi_state), intent(in)        :: c         !< the coupled system
    type(body_report), intent(in)      :: rep_b(:)  !< this step, per solid
    real(dp), intent(in)               :: t         !< time [s]
    type(watch_state), intent(inout)   :: watch(:)  !< the watches
    character(len=200) :: line
    integer :: k, b
    logical :: before
    do k = 1, size(m%passages)
       b = m%passages(k)%solid
       before = watch(k)%passed .or. watch(k)%arrested
       call watch_step(m%passages(k), c%s%bodies(b), rep_b(b)%xc, rep_b(b)%vc, &
            rep_b(b)%deformation, t, watch(k))
       if (before) cycle
       if (watch(k)%passed) then
          write (line, '(3a,es12.5,a)') 'pakfsi: solid ', trim(m%solids(b)%name), ' passed at t = ', t, ' s'
          call info_message(trim(line))
       else if (watch(k)%arrested) then
          write (line, '(3a,es12.5,a,es12.5,a)') 'pakfsi: solid ', trim(m%solids(b)%name), &
               ' arrested at t = ', t, ' s, centroid x = ', rep_b(b)%xc(1), ' m'
          call info_message(trim(line))
       end if
    end do
  end subroutine watch_passages

  !> Columns of history.csv of an FSI run.
  subroutine fsi_history_columns(m, cols)
    type(model), intent(in) :: m  !< the model
    character(len=col_len), allocatable, intent(out) :: cols(:)
    integer :: k
    character(len=:), allocatable :: n
    cols = [character(len=col_len) :: 'step', 'time', 'dofs', 'newton_iterations', 'residual', &
         'remeshed']
    do k = 1, size(m%solids)
       n = trim(m%solids(k)%name)
       cols = [character(len=col_len) :: cols, 'x_'//n, 'y_'//n, 'vx_'//n, 'vy_'//n, 'fx_'//n, &
            'fy_'//n, 'volume_ratio_'//n, 'deformation_'//n]
       if (m%contact%active) cols = [character(len=col_len) :: cols, 'gap_min_'//n, &
            'contact_fx_'//n, 'contact_fy_'//n]
    end do
    do k = 1, size(m%tracks)
       cols = [character(len=col_len) :: cols, 'ux_'//trim(m%tracks(k)%name), 'uy_'//trim(m%tracks(k)%name)]
    end do
    do k = 1, size(m%forces)
       cols = [character(len=col_len) :: cols, 'force_'//trim(m%forces(k)%name)//'_x', &
            'force_'//trim(m%forces(k)%name)//'_y']
    end do
    do k = 1, size(m%parts)
       cols = [character(len=col_len) :: cols, 'flux_'//trim(m%parts(k)%name)]
    end do
  end subroutine fsi_history_columns

  !> The history row of one step.
  function fsi_history_row(m, c, tracks, rep_b, fforce, flux, step, t, rep, remeshed) result(row)
    type(model), intent(in)         :: m          !< the model
    type(fsi_state), intent(in)     :: c          !< the coupled system
    integer, intent(in)             :: tracks(:)  !< tracked nodes
    type(body_report), intent(in)   :: rep_b(:)   !< per solid
    real(dp), intent(in)            :: fforce(:,:) !< (2, nforce) fluid forces on force sets
    real(dp), intent(in)            :: flux(:)    !< (nparts) outward flow rates (interfaces too)
    integer, intent(in)             :: step       !< step
    real(dp), intent(in)            :: t          !< time [s]
    type(newton_report), intent(in) :: rep        !< Newton's report
    logical, intent(in)             :: remeshed   !< the step made a new fluid mesh
    real(dp), allocatable :: row(:)
    integer :: k
    row = [real(step, dp), t, real(c%neq, dp), real(rep%iterations, dp), rep%resid, &
         merge(1.0_dp, 0.0_dp, remeshed)]
    do k = 1, size(rep_b)
       row = [row, rep_b(k)%xc, rep_b(k)%vc, rep_b(k)%force, rep_b(k)%volume_ratio, &
            rep_b(k)%deformation]
       if (m%contact%active) row = [row, rep_b(k)%gap, rep_b(k)%contact_force]
    end do
    do k = 1, size(m%tracks)
       row = [row, tracked_displacement(c%s%bodies(m%tracks(k)%solid), tracks(k))]
    end do
    do k = 1, size(m%forces)
       row = [row, fforce(:, k)]
    end do
    row = [row, flux]
  end function fsi_history_row

  !> Keep the fluid mesh, its state and the solid node positions for the next transfer.
  subroutine keep_for_transfer(c, q, q_old, u_old, x_prev)
    type(fsi_state), intent(in)         :: c          !< the coupled system
    type(quad_mesh), intent(in)         :: q          !< this step's fluid mesh
    type(quad_mesh), intent(inout)      :: q_old      !< becomes q
    real(dp), allocatable, intent(inout) :: u_old(:,:) !< becomes the fluid state
    type(solid_position), intent(inout) :: x_prev(:)  !< solid node positions of this mesh
    integer :: b
    q_old = q
    u_old = c%f%u
    do b = 1, size(c%s%bodies)
       x_prev(b)%x = c%s%bodies(b)%mesh%x0 + c%s%bodies(b)%u_t
    end do
  end subroutine keep_for_transfer

  !> Progress line of an FSI step. The steps are adaptive, so the time left is estimated from
  !> the simulated time this process has advanced (after a restart only that since t_begin) at
  !> the mean rate of its step loop (set-up and checkpoint reading left out); a run that stops
  !> when its solids are decided may end sooner.
  subroutine fsi_progress(step, t, t_begin, t_end, rep, neq, elapsed, stepping)
    integer, intent(in)             :: step          !< step [-]
    real(dp), intent(in)            :: t             !< time at the step's end [s]
    real(dp), intent(in)            :: t_begin       !< time when this process began [s]
    real(dp), intent(in)            :: t_end         !< the deck's end time [s]
    type(newton_report), intent(in) :: rep           !< Newton's report
    integer(ik), intent(in)         :: neq           !< equations
    real(dp), intent(in)            :: elapsed       !< wall time of this process so far [s]
    real(dp), intent(in)            :: stepping      !< wall time of its step loop so far [s]
    character(len=200) :: line
    real(dp) :: left
    left = 0.0_dp
    if (t > t_begin) left = stepping / (t - t_begin) * max(0.0_dp, t_end - t)
    write (line, '(a,i0,a,es11.4,a,es10.3,a,i0,a,i0,a,f9.1,a,f9.1,a)') 'step ', step, &
         '  t = ', t, ' of ', t_end, ' s  dofs ', neq, '  newton ', rep%iterations, &
         '  elapsed ', elapsed, ' s  left ', left, ' s'
    call info_message(trim(line))
  end subroutine fsi_progress

  !> summary.json of an FSI run.
  subroutine write_fsi_summary(m, c, dir, tracks, rep_b, watch, fforce, nsteps, t, total_iter, &
       complete, st, remesh_count, times)
    type(model), intent(in)             :: m           !< the model
    type(fsi_state), intent(in)         :: c           !< the coupled system
    character(len=*), intent(in)        :: dir         !< output folder
    integer, intent(in)                 :: tracks(:)   !< tracked nodes
    type(body_report), intent(in)       :: rep_b(:)    !< last step, per solid
    type(watch_state), intent(in)       :: watch(:)    !< the *PASSAGE watches
    real(dp), intent(in)                :: fforce(:,:) !< last step, force sets
    integer, intent(in)                 :: nsteps, total_iter  !< steps, Newton iterations
    real(dp), intent(in)                :: t           !< time reached [s]
    logical, intent(in)                 :: complete    !< every step of the deck done
    type(pk_solver_stats_t), intent(in) :: st          !< solver statistics
    integer, intent(in)                 :: remesh_count !< fluid meshes made (first one included)
    type(phase_times), intent(in)       :: times       !< timers
    type(json_doc) :: doc
    integer :: stat, k
    character(len=256) :: msg
    call begin_run_summary(doc, dir, m, 'fsi', complete, int(c%neq), nsteps, total_iter)
    call json_add(doc, 'time', t, stat, msg); call check()
    if (size(watch) > 0) call add_outcome_keys()
    call json_add(doc, 'drag', total_body_force(1), stat, msg); call check()
    call json_add(doc, 'lift', total_body_force(2), stat, msg); call check()
    call json_add(doc, 'remesh_count', remesh_count, stat, msg); call check()
    call add_track_keys(doc, m, c%s, tracks)
    call json_begin_object(doc, 'solids', stat, msg); call check()
    do k = 1, size(rep_b)
       call json_begin_object(doc, trim(m%solids(k)%name), stat, msg); call check()
       call json_add(doc, 'centroid', rep_b(k)%xc, stat, msg); call check()
       call json_add(doc, 'velocity', rep_b(k)%vc, stat, msg); call check()
       call json_add(doc, 'fluid_force', rep_b(k)%force, stat, msg); call check()
       call json_add(doc, 'volume_ratio', rep_b(k)%volume_ratio, stat, msg); call check()
       call json_add(doc, 'max_displacement', maxval(norm2(built_displacement(c%s%bodies(k)), &
            dim=1)), stat, msg); call check()
       call json_add(doc, 'remeshes', c%s%bodies(k)%generation, stat, msg); call check()
       call json_add(doc, 'deformation', rep_b(k)%deformation, stat, msg); call check()
       if (m%contact%active) then
          call json_add(doc, 'gap_min', rep_b(k)%gap, stat, msg); call check()
       end if
       call add_passage_keys(k)
       call json_end_object(doc, stat, msg); call check()
    end do
    call json_end_object(doc, stat, msg); call check()
    call json_begin_object(doc, 'forces', stat, msg); call check()
    do k = 1, size(m%forces)
       call json_add(doc, trim(m%forces(k)%name), fforce(:, k), stat, msg); call check()
    end do
    call json_end_object(doc, stat, msg); call check()
    call json_begin_object(doc, 'solver', stat, msg); call check()
    call add_solver_counts(doc, st)
    call json_end_object(doc, stat, msg); call check()
    call add_timing_block(doc, times, st)
    call json_close(doc, stat, msg); call check()
  contains
    !> Fatal on a writer error.
    subroutine check()
      if (stat /= 0) call fatal_error('write_fsi_summary', trim(msg), exit_internal)
    end subroutine check
    !> Top-level outcome of the *PASSAGE solids: passed (all passed; false too when the run
    !> reached END with a solid neither passed nor arrested; absent while a cut run is
    !> undecided), arrested (any arrested), outcome 'passed' | 'arrested' | 'not_passed_by_end'
    !> | 'undecided'.
    subroutine add_outcome_keys()
      if (watch_all_decided(watch) .or. complete) then
         call json_add(doc, 'passed', all(watch%passed), stat, msg); call check()
      end if
      call json_add(doc, 'arrested', any(watch%arrested), stat, msg); call check()
      if (any(watch%arrested)) then
         call json_add(doc, 'outcome', 'arrested', stat, msg); call check()
      else if (watch_all_decided(watch)) then
         call json_add(doc, 'outcome', 'passed', stat, msg); call check()
      else if (complete) then
         call json_add(doc, 'outcome', 'not_passed_by_end', stat, msg); call check()
      else
         call json_add(doc, 'outcome', 'undecided', stat, msg); call check()
      end if
    end subroutine add_outcome_keys
    !> Passage keys of solid k if it has a *PASSAGE card.
    subroutine add_passage_keys(k)
      integer, intent(in) :: k  !< the solid
      integer :: j
      do j = 1, size(m%passages)
         if (m%passages(j)%solid /= k) cycle
         call json_add(doc, 'passed', watch(j)%passed, stat, msg); call check()
         call json_add(doc, 'arrested', watch(j)%arrested, stat, msg); call check()
         if (watch(j)%passed) then
            call json_add(doc, 'passage_time', watch(j)%time_passed, stat, msg); call check()
         end if
         if (watch(j)%arrested) then
            call json_add(doc, 'arrest_time', watch(j)%time_arrested, stat, msg); call check()
            call json_add(doc, 'arrest_position', watch(j)%arrest_x, stat, msg); call check()
         end if
         call json_add(doc, 'max_deformation', watch(j)%max_deformation, stat, msg); call check()
      end do
    end subroutine add_passage_keys
    !> Component i of the fluid force on all *FORCE sets and all solids together (drag, lift).
    real(dp) function total_body_force(i)
      integer, intent(in) :: i
      integer :: j
      total_body_force = sum(fforce(i, :))
      do j = 1, size(rep_b)
         total_body_force = total_body_force + rep_b(j)%force(i)
      end do
    end function total_body_force
  end subroutine write_fsi_summary
end module fsi_run
