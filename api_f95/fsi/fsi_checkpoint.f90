!> Purpose: the checkpoint of an FSI run (DIR/checkpoint.bin, checkpoint_io): after a step, the
!> clock, that step's fluid mesh and state, the solids' states and their positions on that mesh,
!> the remesh count, the *PASSAGE watches, the step's change (for the predictor) and
!> (ON_DEMAND) the mesh of the last remesh and the interface map; and reading it back for
!> --restart.
module fsi_checkpoint
  use pakfsi_kinds, only: dp
  use model_types, only: model, remesh_on_demand
  use mesh_types, only: quad_mesh
  use mesh_motion, only: start_motion_reference
  use fsi_problem, only: fsi_state
  use fsi_step_types, only: fsi_step_state
  use fsi_step_control, only: resume_clock
  use solid_output, only: put_solid_state, get_solid_state
  use passage_watch, only: watch_pack, watch_unpack
  use checkpoint_io, only: checkpoint, ckpt_put_real, ckpt_put_int, ckpt_write, ckpt_read, &
       ckpt_get_real, ckpt_get_int, ckpt_has
  implicit none
  private
  public :: write_fsi_checkpoint, read_fsi_checkpoint

contains

  !> Write the state needed to continue after the step st%clock%step: the mesh st%q_old and
  !> fields st%u_old, st%x_prev kept for the next step (atomic: a killed run keeps the last one).
  subroutine write_fsi_checkpoint(path, m, c, st)
    character(len=*), intent(in)     :: path  !< DIR/checkpoint.bin
    type(model), intent(in)          :: m     !< the model
    type(fsi_state), intent(in)      :: c     !< the coupled system
    type(fsi_step_state), intent(in) :: st    !< the run's state after the step
    type(checkpoint) :: ck
    integer :: b
    character(len=16) :: tag
    call ckpt_put_int(ck, 'step', reshape([st%clock%step], [1, 1]))
    call ckpt_put_real(ck, 'time', reshape([st%clock%t, st%clock%dt], [2, 1]))
    call ckpt_put_real(ck, 'fluid_x', st%q_old%x)
    call ckpt_put_int(ck, 'fluid_marker', reshape(st%q_old%node_marker, [1, st%q_old%nnode]))
    call ckpt_put_int(ck, 'fluid_conn', st%q_old%conn)
    call ckpt_put_int(ck, 'fluid_edge', st%q_old%edge)
    call ckpt_put_int(ck, 'fluid_edge_marker', reshape(st%q_old%edge_marker, [1, st%q_old%nedge]))
    call ckpt_put_real(ck, 'fluid_u', st%u_old)
    call ckpt_put_int(ck, 'remesh_count', reshape([st%motion%remesh_count], [1, 1]))
    if (m%remesh%strategy == remesh_on_demand) then
       call ckpt_put_real(ck, 'fluid_x_ref', st%motion%x_ref)
       call ckpt_put_int(ck, 'interface_ncontour', reshape(st%map%ncontour, &
            [1, size(st%map%ncontour)]))
       call ckpt_put_int(ck, 'interface_fluid_node', st%map%fluid_node)
    end if
    call put_solid_state(ck, c%s)
    call ckpt_put_real(ck, 'passage_watch', watch_pack(st%watch))
    do b = 1, size(c%s%bodies)
       write (tag, '(a,i0,a)') 'solid', b, '_'
       call ckpt_put_real(ck, trim(tag)//'x_prev', st%x_prev(b)%x)
    end do
    call put_step_change(ck, st)
    call ckpt_write(ck, path)
  end subroutine write_fsi_checkpoint

  !> Read what write_fsi_checkpoint wrote into the run's state (the solids already set up from
  !> the deck, st%x_prev and st%watch allocated); the clock resumes after the checkpoint's step.
  subroutine read_fsi_checkpoint(path, m, c, st)
    character(len=*), intent(in)        :: path  !< DIR/checkpoint.bin
    type(model), intent(in)             :: m     !< the model
    type(fsi_state), intent(inout)      :: c     !< the coupled system (solid states set)
    type(fsi_step_state), intent(inout) :: st    !< clock, q_old, u_old, x_prev, motion, watch
                                                 !< and (ON_DEMAND) map set
    type(checkpoint) :: ck
    type(quad_mesh) :: q_ref
    integer, allocatable :: ia(:,:)
    real(dp), allocatable :: ra(:,:), time(:,:)
    integer :: b
    character(len=16) :: tag
    call ckpt_read(ck, path)
    call ckpt_get_int(ck, 'step', ia)
    call ckpt_get_real(ck, 'time', time)
    call resume_clock(st%clock, ia(1, 1), time(1, 1), time(2, 1))
    call read_fluid_mesh(ck, st%q_old)
    call ckpt_get_real(ck, 'fluid_u', st%u_old)
    if (m%remesh%strategy == remesh_on_demand) then
       q_ref = st%q_old
       call ckpt_get_real(ck, 'fluid_x_ref', q_ref%x)
       call start_motion_reference(q_ref, .false., st%motion)
       call ckpt_get_int(ck, 'interface_ncontour', ia)
       st%map%ncontour = ia(1, :)
       call ckpt_get_int(ck, 'interface_fluid_node', st%map%fluid_node)
    end if
    call ckpt_get_int(ck, 'remesh_count', ia)
    st%motion%remesh_count = ia(1, 1)
    call get_solid_state(ck, c%s)
    call ckpt_get_real(ck, 'passage_watch', ra)
    call watch_unpack(ra, st%watch)
    do b = 1, size(c%s%bodies)
       write (tag, '(a,i0,a)') 'solid', b, '_'
       call ckpt_get_real(ck, trim(tag)//'x_prev', st%x_prev(b)%x)
    end do
    call get_step_change(ck, st)
  end subroutine read_fsi_checkpoint

  !> The last step's change (fsi_predictor): its step size, the fluid change on q_old and
  !> each solid's velocity change.
  subroutine put_step_change(ck, st)
    type(checkpoint), intent(inout)  :: ck  !< the checkpoint being filled
    type(fsi_step_state), intent(in) :: st  !< the run's state after the step
    integer :: b
    character(len=16) :: tag
    if (st%change%dt <= 0.0_dp) return
    call ckpt_put_real(ck, 'change_dt', reshape([st%change%dt], [1, 1]))
    call ckpt_put_real(ck, 'fluid_du', st%change%du)
    do b = 1, size(st%change%solid)
       write (tag, '(a,i0,a)') 'solid', b, '_'
       call ckpt_put_real(ck, trim(tag)//'dv', st%change%solid(b)%dv)
    end do
  end subroutine put_step_change

  !> Read what put_step_change wrote; a checkpoint without it (written before the predictor
  !> existed) leaves no change: the first step after the restart starts from the old state.
  subroutine get_step_change(ck, st)
    type(checkpoint), intent(in)        :: ck  !< the checkpoint read
    type(fsi_step_state), intent(inout) :: st  !< change set
    real(dp), allocatable :: ra(:,:)
    integer :: b, nsolid
    character(len=16) :: tag
    if (.not. ckpt_has(ck, 'change_dt')) return
    call ckpt_get_real(ck, 'change_dt', ra)
    st%change%dt = ra(1, 1)
    call ckpt_get_real(ck, 'fluid_du', st%change%du)
    nsolid = size(st%x_prev)
    allocate (st%change%solid(nsolid))
    do b = 1, nsolid
       write (tag, '(a,i0,a)') 'solid', b, '_'
       call ckpt_get_real(ck, trim(tag)//'dv', st%change%solid(b)%dv)
    end do
  end subroutine get_step_change

  !> The fluid mesh of a checkpoint (nodes, markers, elements, edges).
  subroutine read_fluid_mesh(ck, q)
    type(checkpoint), intent(in)   :: ck  !< the checkpoint read
    type(quad_mesh), intent(out)   :: q   !< its fluid mesh
    integer, allocatable :: ia(:,:)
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
  end subroutine read_fluid_mesh
end module fsi_checkpoint
