!> Purpose: elastic-support constructor of the solid-solid interaction (SSI) module. Turns the
!> candidate pairs of ssi_search into support records (node, segment nodes, fixed or moving
!> segment, force law) and evaluates all supports at given positions with the kernel SUP2SG,
!> returning per-record forces and tangents for an assembler (docs/theory.md section 4).
!> Sign: FE is the EXTERNAL force on the nodes (as EDG2PR): the assembler subtracts FE from the
!> residual R = F_int - F_ext and SKE = dFE/dx from the tangent.
module ssi_supports
  use pakfsi_kinds, only: dp
  use ssi_search, only: ssi_segments, ssi_candidates, ssi_err_input
  use pak_kernels, only: sup2sg
  implicit none
  private
  public :: ssi_build_supports, ssi_evaluate_supports

  integer, parameter, public :: ssi_law_linear = 1       !< f = k (d - g)
  integer, parameter, public :: ssi_law_barrier = 2      !< f = k d^2 (1/g - 1/d)
  integer, parameter, public :: ssi_normal_oriented = 1  !< n out of the segment's body (left)
  integer, parameter, public :: ssi_normal_side = 2      !< n towards the side where the node is
  integer, parameter, public :: ssi_ends_radial = 0      !< beyond a segment end: n from the end to P
  integer, parameter, public :: ssi_ends_segment = 1     !< beyond a segment end: the segment's normal
  integer, parameter, public :: ssi_nopt = 4             !< length of the kernel's IOPT
  integer, parameter, public :: ssi_nprm = 4             !< length of the kernel's PRM
  !> Kernel IERR values (SUP2SG header).
  integer, parameter, public :: ssi_kerr_segment = 1, ssi_kerr_option = 2, ssi_kerr_param = 3, &
       ssi_kerr_gap = 4

  !> Force law of a family of supports (deck parameters).
  type, public :: ssi_law
     integer :: law = ssi_law_linear           !< ssi_law_linear or ssi_law_barrier
     integer :: normal = ssi_normal_oriented   !< ssi_normal_oriented or ssi_normal_side
     integer :: ends = ssi_ends_radial         !< ssi_ends_radial or ssi_ends_segment (SUP2SG)
     real(dp) :: d = 0.75e-6_dp                !< interaction distance [m]
     real(dp) :: k = 0.0_dp                    !< stiffness per support [N/m per m of gap]
  end type ssi_law

  !> One elastic support: node P of a body against segment (na, nb) of another body or wall.
  type, public :: ssi_support
     integer :: node = 0                !< node id of P
     integer :: na = 0, nb = 0          !< node ids of the segment ends
     integer :: body = 0                !< body id of P
     integer :: other = 0               !< part id of the segment: body > 0, wall < 0
     logical :: fixed_segment = .false. !< the segment is a wall: its nodes do not move
     integer :: iopt(ssi_nopt) = 0      !< kernel options (law, normal, ends, spare)
     real(dp) :: prm(ssi_nprm) = 0.0_dp !< kernel parameters (d [m], k [N/m/m], spare)
  end type ssi_support

  !> The supports of one search.
  type, public :: ssi_support_set
     integer :: n = 0                              !< number of supports
     type(ssi_support), allocatable :: rec(:)      !< (n) the records
  end type ssi_support_set


contains

  !> One support record per candidate pair, with body_law against bodies, wall_law against walls.
  subroutine ssi_build_supports(segs, cand, body_law, wall_law, set, ierr, errmsg)
    type(ssi_segments), intent(in)     :: segs      !< segments the candidates refer to
    type(ssi_candidates), intent(in)   :: cand      !< candidate pairs from ssi_find_candidates
    type(ssi_law), intent(in)          :: body_law  !< law of body-body supports
    type(ssi_law), intent(in)          :: wall_law  !< law of body-wall supports
    type(ssi_support_set), intent(out) :: set       !< the supports
    integer, intent(out)               :: ierr      !< 0 ok, ssi_err_input on a bad law or pair
    character(len=*), intent(out)      :: errmsg    !< what is wrong (empty when ierr = 0)
    integer :: i
    ierr = 0
    errmsg = ''
    call check_law('body', body_law, ierr, errmsg)
    if (ierr /= 0) return
    call check_law('wall', wall_law, ierr, errmsg)
    if (ierr /= 0) return
    set%n = cand%n
    allocate (set%rec(cand%n))
    do i = 1, cand%n
       if (cand%seg(i) < 1 .or. cand%seg(i) > segs%nseg) then
          write (errmsg, '(a,i0,a,i0)') 'candidate ', i, ' names segment ', cand%seg(i)
          ierr = ssi_err_input
          return
       end if
       associate (r => set%rec(i))
         r%node = cand%node(i)
         r%na = segs%a(cand%seg(i))
         r%nb = segs%b(cand%seg(i))
         r%body = cand%body(i)
         r%other = cand%other(i)
         r%fixed_segment = cand%other(i) < 0
         if (r%fixed_segment) then
            call law_to_kernel(wall_law, r%iopt, r%prm)
         else
            call law_to_kernel(body_law, r%iopt, r%prm)
         end if
       end associate
    end do
  end subroutine ssi_build_supports

  !> Check a law's switches and parameters.
  subroutine check_law(which, law, ierr, errmsg)
    character(len=*), intent(in)  :: which   !< 'body' or 'wall', for the message
    type(ssi_law), intent(in)     :: law     !< the law
    integer, intent(out)          :: ierr    !< 0 ok, ssi_err_input
    character(len=*), intent(out) :: errmsg  !< what is wrong
    ierr = 0
    errmsg = ''
    if (law%law /= ssi_law_linear .and. law%law /= ssi_law_barrier) then
       write (errmsg, '(2a,i0)') which, ' law: unknown force law ', law%law
    else if (law%normal /= ssi_normal_oriented .and. law%normal /= ssi_normal_side) then
       write (errmsg, '(2a,i0)') which, ' law: unknown normal choice ', law%normal
    else if (law%ends /= ssi_ends_radial .and. law%ends /= ssi_ends_segment) then
       write (errmsg, '(2a,i0)') which, ' law: unknown direction beyond segment ends ', law%ends
    else if (.not. (law%d > 0.0_dp)) then
       write (errmsg, '(2a,es12.4)') which, ' law: interaction distance must be > 0, got ', law%d
    else if (.not. (law%k >= 0.0_dp)) then
       write (errmsg, '(2a,es12.4)') which, ' law: stiffness must be >= 0, got ', law%k
    else
       return
    end if
    ierr = ssi_err_input
  end subroutine check_law

  !> Kernel option and parameter arrays of a law.
  pure subroutine law_to_kernel(law, iopt, prm)
    type(ssi_law), intent(in) :: law             !< the law
    integer, intent(out)      :: iopt(ssi_nopt)  !< kernel options
    real(dp), intent(out)     :: prm(ssi_nprm)   !< kernel parameters
    iopt = 0
    iopt(1) = law%law
    iopt(2) = law%normal
    iopt(3) = law%ends
    prm = 0.0_dp
    prm(1) = law%d
    prm(2) = law%k
  end subroutine law_to_kernel

  !> Evaluate every support at positions x: per-record forces (P x,y, a x,y, b x,y; external,
  !> see the module header), tangents dFE/dx (columns in the same order) and (gap, s). An
  !> inactive support (gap >= d) gives zeros. On a kernel error the evaluation stops; ierr is the
  !> kernel's code (ssi_kerr_*; ssi_kerr_gap means a closed gap with the barrier law, which a
  !> time loop may treat as a failed step) and errmsg names the record and its nodes.
  subroutine ssi_evaluate_supports(set, x, fe, ske, gs, ierr, errmsg)
    type(ssi_support_set), intent(in) :: set          !< the supports
    real(dp), intent(in)              :: x(:,:)       !< (2, nnode) current coordinates [m]
    real(dp), intent(out)             :: fe(:,:)      !< (6, n) forces [N/m]
    real(dp), intent(out)             :: ske(:,:,:)   !< (6, 6, n) dFE/dx [N/m/m]
    real(dp), intent(out)             :: gs(:,:)      !< (2, n) gap [m] and parameter s [-]
    integer, intent(out)              :: ierr         !< 0 ok, else kernel code or ssi_err_input
    character(len=*), intent(out)     :: errmsg       !< what is wrong (empty when ierr = 0)
    real(dp) :: xe(2, 3)
    integer :: i
    ierr = 0
    errmsg = ''
    fe = 0.0_dp
    ske = 0.0_dp
    gs = 0.0_dp
    if (size(fe, 1) /= 6 .or. size(fe, 2) < set%n .or. size(ske, 1) /= 6 .or. &
        size(ske, 2) /= 6 .or. size(ske, 3) < set%n .or. size(gs, 1) /= 2 .or. &
        size(gs, 2) < set%n .or. size(x, 1) /= 2) then
       errmsg = 'output or coordinate arrays have the wrong shape'
       ierr = ssi_err_input
       return
    end if
    do i = 1, set%n
       associate (r => set%rec(i))
         if (min(r%node, r%na, r%nb) < 1 .or. max(r%node, r%na, r%nb) > size(x, 2)) then
            write (errmsg, '(a,i0,a,i0)') 'support ', i, ': node id beyond ', size(x, 2)
            ierr = ssi_err_input
            return
         end if
         xe(:, 1) = x(:, r%node)
         xe(:, 2) = x(:, r%na)
         xe(:, 3) = x(:, r%nb)
         call sup2sg(xe, r%prm, r%iopt, fe(:, i), ske(:, :, i), gs(:, i), ierr)
         if (ierr /= 0) then
            write (errmsg, '(a,i0,a,i0,a,i0,a,i0,a,i0,a,es12.4)') 'support ', i, ' (node ', &
                 r%node, ', segment ', r%na, '-', r%nb, '): SUP2SG error ', ierr, ', gap ', gs(1, i)
            return
         end if
       end associate
    end do
  end subroutine ssi_evaluate_supports
end module ssi_supports
