!> Purpose: what a solid run reports: tracked-point displacements, body volumes, clamp
!> reactions (history.csv, summary.json) and displacement, velocity, Cauchy stress and det F
!> per output step (results.h5, one mesh per body named solid_<name>, and solid_<name>_mKKK for
!> its KKK-th new mesh after a remesh, *SOLID REZONE_MODE=REMESH).
module solid_output
  use pakfsi_kinds, only: dp
  use model_types, only: model, geom_axisymmetric
  use mesh_types, only: solid_mesh
  use solid_problem, only: solid_state, solid_body, solid_kernel_options, solid_replace_body
  use pak_kernels, only: sol4vl, sol4sr
  use results_hdf5, only: results_add_mesh, results_has_mesh, results_node_field, results_cell_field
  use run_output, only: run_files, col_len
  use error_handling, only: fatal_error, exit_internal, exit_numerical
  use json_writer, only: json_doc, json_add
  use checkpoint_io, only: checkpoint, ckpt_put_real, ckpt_get_real, ckpt_put_int, ckpt_get_int, &
       ckpt_has
  implicit none
  private
  public :: track_nodes, body_volume, solid_history_columns, solid_history_row, write_solid_fields
  public :: body_centroid, add_track_keys, put_solid_state, get_solid_state, tracked_displacement, &
       built_displacement, solid_mesh_name

  real(dp), parameter :: two_pi = 6.283185307179586476925286766559_dp

contains

  !> Node of each tracked point's body whose material point sat nearest to it in the mesh as
  !> built (x_mat: after a remesh, the new node nearest to the tracked material point).
  subroutine track_nodes(m, s, nodes)
    type(model), intent(in)       :: m         !< the model
    type(solid_state), intent(in) :: s         !< the solids
    integer, allocatable, intent(inout) :: nodes(:)  !< (ntracks) node ids
    integer :: k
    if (allocated(nodes)) deallocate (nodes)
    allocate (nodes(size(m%tracks)))
    do k = 1, size(m%tracks)
       associate (body => s%bodies(m%tracks(k)%solid))
         nodes(k) = minloc(sum((body%x_mat - spread(m%tracks(k)%x, 2, body%mesh%nnode))**2, &
              dim=1), dim=1)
       end associate
    end do
  end subroutine track_nodes

  !> Displacement of a body's nodes from where their material points sat in the mesh as built
  !> [m]: u, or after a remesh (reference = the shape at the remesh) x0 + u - x_mat.
  function built_displacement(body) result(d)
    type(solid_body), intent(in) :: body  !< the body
    real(dp) :: d(2, body%mesh%nnode)     !< (2, nnode)
    integer :: node
    do node = 1, body%mesh%nnode
       d(:, node) = tracked_displacement(body, node)
    end do
  end function built_displacement

  !> built_displacement of one node [m].
  function tracked_displacement(body, node) result(d)
    type(solid_body), intent(in) :: body  !< the body
    integer, intent(in)          :: node  !< the tracked node
    real(dp) :: d(2)
    if (body%generation == 0) then
       d = body%u(:, node)
    else
       d = body%mesh%x0(:, node) + body%u(:, node) - body%x_mat(:, node)
    end if
  end function tracked_displacement

  !> Current volume of a body: area (planar, per unit depth) or 2 pi int r dA (axisymmetric).
  real(dp) function body_volume(m, body) result(vol)
    type(model), intent(in)      :: m     !< the model
    type(solid_body), intent(in) :: body  !< the body
    real(dp) :: v0, v
    integer :: e, iaxi, ierr
    iaxi = merge(1, 0, m%fluid%geometry == geom_axisymmetric)
    vol = 0.0_dp
    do e = 1, body%mesh%nelem
       call sol4vl(body%mesh%x0(:, body%mesh%conn(:, e)), body%u(:, body%mesh%conn(:, e)), iaxi, &
            v0, v, ierr)
       vol = vol + v
    end do
    if (iaxi == 1) vol = vol * two_pi
  end function body_volume

  !> Volume-weighted centroid [m] and mean velocity [m/s] of a body in its current shape
  !> (element centres weighted by the element volumes).
  subroutine body_centroid(m, body, xc, vc)
    type(model), intent(in)      :: m       !< the model
    type(solid_body), intent(in) :: body    !< the body
    real(dp), intent(out)        :: xc(2), vc(2)  !< centroid, mean velocity
    real(dp) :: v0, v, vtot
    integer :: e, iaxi, ierr
    iaxi = merge(1, 0, m%fluid%geometry == geom_axisymmetric)
    xc = 0.0_dp
    vc = 0.0_dp
    vtot = 0.0_dp
    do e = 1, body%mesh%nelem
       associate (nodes => body%mesh%conn(:, e))
         call sol4vl(body%mesh%x0(:, nodes), body%u(:, nodes), iaxi, v0, v, ierr)
         xc = xc + v * sum(body%mesh%x0(:, nodes) + body%u(:, nodes), dim=2) / 4.0_dp
         vc = vc + v * sum(body%v(:, nodes), dim=2) / 4.0_dp
         vtot = vtot + v
       end associate
    end do
    xc = xc / vtot
    vc = vc / vtot
  end subroutine body_centroid

  !> summary.json keys ux_<track>, uy_<track> [m] of every tracked point.
  subroutine add_track_keys(doc, m, s, tracks)
    type(json_doc), intent(inout) :: doc        !< the open summary
    type(model), intent(in)       :: m          !< the model
    type(solid_state), intent(in) :: s          !< the solids
    integer, intent(in)           :: tracks(:)  !< tracked nodes
    integer :: k, stat
    character(len=256) :: msg
    do k = 1, size(m%tracks)
       associate (body => s%bodies(m%tracks(k)%solid))
         call json_add(doc, 'ux_'//trim(m%tracks(k)%name), body%u(1, tracks(k)), stat, msg)
         if (stat == 0) call json_add(doc, 'uy_'//trim(m%tracks(k)%name), body%u(2, tracks(k)), &
              stat, msg)
       end associate
       if (stat /= 0) call fatal_error('add_track_keys', trim(msg), exit_internal)
    end do
  end subroutine add_track_keys

  !> Store every body's state (u, v, element pressures, F_t) in a checkpoint.
  subroutine put_solid_state(ck, s)
    type(checkpoint), intent(inout) :: ck  !< the checkpoint being built
    type(solid_state), intent(in)   :: s   !< the solids
    integer :: b
    character(len=16) :: tag
    do b = 1, size(s%bodies)
       write (tag, '(a,i0,a)') 'solid', b, '_'
       if (s%bodies(b)%generation > 0) call put_replaced_mesh(ck, trim(tag), s%bodies(b))
       call ckpt_put_real(ck, trim(tag)//'u', s%bodies(b)%u)
       call ckpt_put_real(ck, trim(tag)//'x0', s%bodies(b)%mesh%x0)
       call ckpt_put_real(ck, trim(tag)//'v', s%bodies(b)%v)
       call ckpt_put_real(ck, trim(tag)//'p', reshape(s%bodies(b)%p, [1, size(s%bodies(b)%p)]))
       call ckpt_put_real(ck, trim(tag)//'f_t', s%bodies(b)%f_t)
    end do
  end subroutine put_solid_state

  !> A remeshed body's mesh, reference stretches, built positions and mesh count.
  subroutine put_replaced_mesh(ck, tag, body)
    type(checkpoint), intent(inout) :: ck    !< the checkpoint being built
    character(len=*), intent(in)    :: tag   !< 'solid<b>_'
    type(solid_body), intent(in)    :: body  !< the body (generation > 0)
    call ckpt_put_int(ck, tag//'generation', reshape([body%generation], [1, 1]))
    call ckpt_put_real(ck, tag//'x_built', body%mesh%x_built)
    call ckpt_put_int(ck, tag//'conn', body%mesh%conn)
    call ckpt_put_int(ck, tag//'edge', body%mesh%edge)
    call ckpt_put_int(ck, tag//'edge_set', reshape(body%mesh%edge_set, [1, body%mesh%nedge]))
    call ckpt_put_int(ck, tag//'contour', reshape(body%mesh%contour, [1, size(body%mesh%contour)]))
    call ckpt_put_real(ck, tag//'vre', reshape(body%vre, [36, body%mesh%nelem]))
    call ckpt_put_real(ck, tag//'x_mat', body%x_mat)
  end subroutine put_replaced_mesh

  !> Restore what put_solid_state stored (the bodies set up from the deck).
  subroutine get_solid_state(ck, s)
    type(checkpoint), intent(in)     :: ck  !< the checkpoint read
    type(solid_state), intent(inout) :: s   !< the solids
    real(dp), allocatable :: ra(:,:)
    integer :: b
    character(len=16) :: tag
    do b = 1, size(s%bodies)
       write (tag, '(a,i0,a)') 'solid', b, '_'
       if (ckpt_has(ck, trim(tag)//'generation')) call get_replaced_mesh(ck, trim(tag), s, b)
       call ckpt_get_real(ck, trim(tag)//'u', s%bodies(b)%u)
       ! Checkpoints written before rezoning existed have no x0: the mesh as built.
       if (ckpt_has(ck, trim(tag)//'x0')) call ckpt_get_real(ck, trim(tag)//'x0', &
            s%bodies(b)%mesh%x0)
       call ckpt_get_real(ck, trim(tag)//'v', s%bodies(b)%v)
       call ckpt_get_real(ck, trim(tag)//'p', ra)
       s%bodies(b)%p = ra(1, :)
       call ckpt_get_real(ck, trim(tag)//'f_t', s%bodies(b)%f_t)
    end do
  end subroutine get_solid_state

  !> Put back a remeshed body's mesh (solid_replace_body; its state is read after this).
  subroutine get_replaced_mesh(ck, tag, s, b)
    type(checkpoint), intent(in)     :: ck   !< the checkpoint read
    character(len=*), intent(in)     :: tag  !< 'solid<b>_'
    type(solid_state), intent(inout) :: s    !< the solids
    integer, intent(in)              :: b    !< the body
    type(solid_mesh) :: mesh
    integer, allocatable :: ia(:,:)
    real(dp), allocatable :: ra(:,:), x_mat(:,:), v_zero(:,:), p_zero(:)
    mesh%set_names = s%bodies(b)%mesh%set_names
    call ckpt_get_real(ck, tag//'x_built', mesh%x_built)
    mesh%x0 = mesh%x_built
    mesh%nnode = size(mesh%x0, 2)
    call ckpt_get_int(ck, tag//'conn', mesh%conn)
    mesh%nelem = size(mesh%conn, 2)
    call ckpt_get_int(ck, tag//'edge', mesh%edge)
    mesh%nedge = size(mesh%edge, 2)
    call ckpt_get_int(ck, tag//'edge_set', ia)
    mesh%edge_set = ia(1, :)
    call ckpt_get_int(ck, tag//'contour', ia)
    mesh%contour = ia(1, :)
    call ckpt_get_real(ck, tag//'vre', ra)
    call ckpt_get_real(ck, tag//'x_mat', x_mat)
    allocate (v_zero(2, mesh%nnode), p_zero(mesh%nelem))
    v_zero = 0.0_dp
    p_zero = 0.0_dp
    call solid_replace_body(s, b, mesh, v_zero, p_zero, reshape(ra, [3, 3, 4, mesh%nelem]), x_mat)
    call ckpt_get_int(ck, tag//'generation', ia)
    s%bodies(b)%generation = ia(1, 1)
  end subroutine get_replaced_mesh

  !> History columns of a solid run.
  subroutine solid_history_columns(m, cols)
    type(model), intent(in) :: m  !< the model
    character(len=col_len), allocatable, intent(out) :: cols(:)
    integer :: k
    cols = [character(len=col_len) :: 'step', 'time', 'load_factor', 'newton_iterations', 'residual']
    do k = 1, size(m%tracks)
       cols = [character(len=col_len) :: cols, 'ux_'//trim(m%tracks(k)%name), &
            'uy_'//trim(m%tracks(k)%name), 'vx_'//trim(m%tracks(k)%name), 'vy_'//trim(m%tracks(k)%name)]
    end do
    do k = 1, size(m%solids)
       cols = [character(len=col_len) :: cols, 'volume_ratio_'//trim(m%solids(k)%name), &
            'reaction_'//trim(m%solids(k)%name)//'_x', 'reaction_'//trim(m%solids(k)%name)//'_y']
    end do
  end subroutine solid_history_columns

  !> The history row of one step.
  function solid_history_row(m, s, tracks, vol0, step, t, iters, resid) result(row)
    type(model), intent(in)       :: m          !< the model
    type(solid_state), intent(in) :: s          !< the solids
    integer, intent(in)           :: tracks(:)  !< tracked nodes
    real(dp), intent(in)          :: vol0(:)    !< initial volume per body
    integer, intent(in)           :: step, iters  !< step, Newton iterations
    real(dp), intent(in)          :: t, resid   !< time [s], final residual norm
    real(dp), allocatable :: row(:)
    integer :: k
    row = [real(step, dp), t, s%load_factor, real(iters, dp), resid]
    do k = 1, size(m%tracks)
       associate (body => s%bodies(m%tracks(k)%solid))
         row = [row, tracked_displacement(body, tracks(k)), body%v(:, tracks(k))]
       end associate
    end do
    do k = 1, size(s%bodies)
       row = [row, body_volume(m, s%bodies(k)) / vol0(k), clamp_reaction(m, s%bodies(k))]
    end do
  end function solid_history_row

  !> Sum of the residual over the prescribed nodes: the support reaction on the body [N/m or N].
  function clamp_reaction(m, body) result(f)
    type(model), intent(in)      :: m     !< the model
    type(solid_body), intent(in) :: body  !< the body
    real(dp) :: f(2)
    integer :: node
    f = 0.0_dp
    do node = 1, body%mesh%nnode
       if (body%id(1, node) == 0) f(1) = f(1) - body%resid(1, node)
       if (body%id(2, node) == 0) f(2) = f(2) - body%resid(2, node)
    end do
    if (m%fluid%geometry == geom_axisymmetric) f = f * two_pi
  end function clamp_reaction

  !> Write displacement, velocity (nodes) and Cauchy stress, det F (elements) of every body
  !> into the open output step.
  subroutine write_solid_fields(rf, m, s)
    type(run_files), intent(inout) :: rf        !< the run's files
    type(model), intent(in)        :: m         !< the model
    type(solid_state), intent(in)  :: s         !< the solids
    real(dp), allocatable :: sig(:,:), detf(:,:)
    real(dp) :: prm(8), sg(4)
    integer :: iopt(8), b, e, stat, ierr
    character(len=256) :: msg
    character(len=:), allocatable :: name, mesh_name
    do b = 1, size(s%bodies)
       mesh_name = solid_mesh_name(m, s%bodies(b))
       if (results_has_mesh(rf%results, mesh_name)) cycle
       call results_add_mesh(rf%results, mesh_name, s%bodies(b)%mesh%x_built, &
            s%bodies(b)%mesh%conn, stat, msg)
       call check()
    end do
    do b = 1, size(s%bodies)
       associate (body => s%bodies(b), mesh => s%bodies(b)%mesh)
         name = 'solid_'//trim(m%solids(b)%name)
         mesh_name = solid_mesh_name(m, body)
         call solid_kernel_options(m, m%solids(b), prm, iopt)
         allocate (sig(4, mesh%nelem), detf(1, mesh%nelem))
         do e = 1, mesh%nelem
            call sol4sr(mesh%x0(:, mesh%conn(:, e)), body%u(:, mesh%conn(:, e)), &
                 body%v(:, mesh%conn(:, e)), body%p(e), prm, iopt, body%vre(:, :, :, e), sg, &
                 detf(1, e), ierr)
            if (ierr /= 0) call fatal_error('write_solid_fields', 'stress recovery failed in '// &
                 'element of '//name, exit_numerical)
            sig(:, e) = sg
         end do
         ! Displacement from the output mesh (= u unless the solid was rezoned).
         call results_node_field(rf%results, name, mesh_name, 'displacement', &
              mesh%x0 + body%u - mesh%x_built, stat, msg)
         call check()
         call results_node_field(rf%results, name, mesh_name, 'velocity', body%v, stat, msg)
         call check()
         call results_cell_field(rf%results, name, mesh_name, 'stress', sig(1:3, :), stat, msg)
         call check()
         call results_cell_field(rf%results, name, mesh_name, 'stress_zz', sig(4:4, :), stat, msg)
         call check()
         call results_cell_field(rf%results, name, mesh_name, 'J', detf, stat, msg)
         call check()
         deallocate (sig, detf)
       end associate
    end do
  contains
    !> Fatal on a writer error.
    subroutine check()
      if (stat /= 0) call fatal_error('write_solid_fields', trim(msg), exit_internal)
    end subroutine check
  end subroutine write_solid_fields

  !> Name of a body's current mesh in results.h5: solid_<name>, after its k-th remesh
  !> solid_<name>_m<kkk> (k with at least 3 digits).
  function solid_mesh_name(m, body) result(name)
    type(model), intent(in)       :: m     !< the model
    type(solid_body), intent(in)  :: body  !< the body
    character(len=:), allocatable :: name
    character(len=16) :: suffix
    name = 'solid_'//trim(m%solids(body%spec)%name)
    if (body%generation == 0) return
    ! At least 3 digits, more when needed (a 28 um cell near its critical pressure is rezoned
    ! more than 999 times).
    write (suffix, '(a,i0.3)') '_m', body%generation
    name = name//trim(suffix)
  end function solid_mesh_name
end module solid_output
