!> Test: degenerate and bad inputs of the SSI parts give their documented error codes and a
!> message, and never a crash or a silent result. References: SUP2SG IERR 1 (zero-length
!> segment), 2 (bad IOPT), 3 (bad PRM), 4 (barrier law with g <= 0; side normal with P on the
!> segment), with FE = SKE = 0 on error; ssi_build_segments / ssi_find_candidates /
!> ssi_build_supports return ierr = 2 (bad input) with a message for bad chains, node ids, parts,
!> d <= 0, wrong array shapes, bad laws; ssi_evaluate_supports returns the kernel code and names
!> the support. A valid control is run next to every family of cases.
program test_ssi_errors
  use pakfsi_kinds, only: dp
  use ssi_search, only: ssi_chain, ssi_contours, ssi_segments, ssi_candidates, &
       ssi_build_segments, ssi_find_candidates, ssi_msg_len, ssi_err_input
  use pak_kernels, only: sup2sg
  use ssi_supports, only: ssi_law, ssi_support_set, ssi_build_supports, &
       ssi_evaluate_supports, ssi_law_linear, ssi_law_barrier, ssi_normal_oriented, &
       ssi_normal_side, ssi_kerr_segment, ssi_kerr_option, ssi_kerr_param, ssi_kerr_gap
  use ssi_test_kit, only: finish
  implicit none
  real(dp), parameter :: d = 0.3_dp, k = 100.0_dp
  real(dp) :: xe(2,3), xbad(2,3), prm(4), pbad(4)
  integer :: iopt(4), ibad(4), nfail
  type(ssi_contours) :: cont, cbad
  type(ssi_segments) :: segs
  type(ssi_candidates) :: cand
  type(ssi_support_set) :: set
  type(ssi_law) :: law, lbad
  real(dp), allocatable :: x(:,:), xb(:,:), fe(:,:), ske(:,:,:), gs(:,:)
  character(len=ssi_msg_len) :: msg
  integer :: ierr

  nfail = 0
  ! ---- kernel
  xe = reshape([0.4_dp, 0.1_dp, 0.0_dp, 0.0_dp, 1.0_dp, 0.0_dp], [2, 3])
  prm = [d, k, 0.0_dp, 0.0_dp]
  iopt = [ssi_law_linear, ssi_normal_oriented, 0, 0]
  call kernel_case('control: P 0.1 outside the segment (0,0)-(1,0), oriented n = (0,-1)', &
       reshape([0.4_dp, -0.1_dp, 0.0_dp, 0.0_dp, 1.0_dp, 0.0_dp], [2, 3]), prm, iopt, 0)
  xbad = xe
  xbad(:, 3) = xbad(:, 2)
  call kernel_case('zero-length segment', xbad, prm, iopt, ssi_kerr_segment)
  xbad(:, 3) = xbad(:, 2) + [1.0e-14_dp, 0.0_dp]
  call kernel_case('segment of length 1e-14 (< 1e-12 d)', xbad, prm, iopt, ssi_kerr_segment)
  ibad = iopt
  ibad(1) = 3
  call kernel_case('law 3', xe, prm, ibad, ssi_kerr_option)
  ibad = iopt
  ibad(2) = 0
  call kernel_case('normal choice 0', xe, prm, ibad, ssi_kerr_option)
  ibad = iopt
  ibad(4) = 1
  call kernel_case('spare option non-zero', xe, prm, ibad, ssi_kerr_option)
  pbad = prm
  pbad(1) = 0.0_dp
  call kernel_case('d = 0', xe, pbad, iopt, ssi_kerr_param)
  pbad(1) = -1.0_dp
  call kernel_case('d < 0', xe, pbad, iopt, ssi_kerr_param)
  pbad = prm
  pbad(2) = -1.0_dp
  call kernel_case('k < 0', xe, pbad, iopt, ssi_kerr_param)
  pbad = prm
  pbad(3) = 1.0_dp
  call kernel_case('onset width >= d', xe, pbad, iopt, ssi_kerr_param)
  pbad = prm
  pbad(3) = -0.1_dp * prm(1)
  call kernel_case('onset width < 0', xe, pbad, iopt, ssi_kerr_param)
  pbad = prm
  pbad(4) = 1.0_dp
  call kernel_case('spare parameter non-zero', xe, pbad, iopt, ssi_kerr_param)
  ibad = iopt
  ibad(1) = ssi_law_barrier
  ! oriented normal of (0,0)->(1,0) is (0,-1): P at y = +0.1 is inside the body, g = -0.1
  call kernel_case('barrier law, penetrated node (g = -0.1)', xe, prm, ibad, ssi_kerr_gap)
  xbad = xe
  xbad(2, 1) = 0.0_dp
  call kernel_case('barrier law, node on the segment (g = 0)', xbad, prm, ibad, ssi_kerr_gap)
  ibad = iopt
  ibad(2) = ssi_normal_side
  call kernel_case('side normal, node on the segment', xbad, prm, ibad, ssi_kerr_gap)
  call kernel_case('linear law, oriented, node on the segment (control, g = 0)', xbad, prm, &
       iopt, 0)
  call kernel_case('linear law, oriented, penetrated node (control, g = -0.1)', xe, prm, iopt, 0)

  ! ---- search: a valid control scene of two squares and a wall
  call control_scene(cont, x)
  call search_case('control scene', cont, x, d, 0)
  cbad = cont
  cbad%chain(3)%node = [9]
  call search_case('open (wall) chain of 1 node', cbad, x, d, ssi_err_input)
  cbad = cont
  cbad%chain(2)%node = cont%chain(2)%node(1:2)
  call search_case('closed chain of 2 nodes', cbad, x, d, ssi_err_input)
  cbad = cont
  cbad%chain(1)%node(2) = 0
  call search_case('node id 0', cbad, x, d, ssi_err_input)
  cbad%chain(1)%node(2) = cont%nnode + 1
  call search_case('node id > nnode', cbad, x, d, ssi_err_input)
  cbad = cont
  cbad%chain(1)%part = 0
  call search_case('part id 0', cbad, x, d, ssi_err_input)
  cbad = cont
  cbad%chain(1)%node(3) = cbad%chain(1)%node(2)
  call search_case('repeated consecutive node', cbad, x, d, ssi_err_input)
  cbad = cont
  cbad%chain(1)%node = [cont%chain(1)%node, cont%chain(1)%node(1)]
  call search_case('closed chain repeating its first node', cbad, x, d, ssi_err_input)
  cbad = cont
  cbad%chain(2)%node(1) = cont%chain(1)%node(1)
  call search_case('node in two parts', cbad, x, d, ssi_err_input)
  cbad = cont
  deallocate (cbad%chain)
  call search_case('no chains', cbad, x, d, ssi_err_input)
  call search_case('d = 0', cont, x, 0.0_dp, ssi_err_input)
  xb = x(:, 1:cont%nnode - 1)
  call search_case('coordinates with one node too few', cont, xb, d, ssi_err_input)

  ! ---- supports
  call ssi_build_segments(cont, segs, ierr, msg)
  call ssi_find_candidates(segs, x, d, cand, ierr, msg)
  law%law = ssi_law_linear
  law%d = d
  law%k = k
  call supports_case('control law', law, 0)
  lbad = law
  lbad%law = 7
  call supports_case('law 7', lbad, ssi_err_input)
  lbad = law
  lbad%normal = 5
  call supports_case('normal choice 5', lbad, ssi_err_input)
  lbad = law
  lbad%d = 0.0_dp
  call supports_case('law with d = 0', lbad, ssi_err_input)
  lbad = law
  lbad%k = -2.0_dp
  call supports_case('law with k < 0', lbad, ssi_err_input)
  call ssi_build_supports(segs, cand, law, law, set, ierr, msg)
  allocate (fe(6, set%n), ske(6, 6, set%n), gs(2, set%n))
  call ssi_evaluate_supports(set, x, fe, ske, gs, ierr, msg)
  call expect('evaluate, control (' // trim(itoa(set%n)) // ' supports)', ierr, 0, msg)
  xb = x
  xb(:, set%rec(1)%nb) = xb(:, set%rec(1)%na)
  call ssi_evaluate_supports(set, xb, fe, ske, gs, ierr, msg)
  call expect('evaluate, segment collapsed to a point', ierr, ssi_kerr_segment, msg)
  lbad = law
  lbad%law = ssi_law_barrier
  call ssi_build_supports(segs, cand, lbad, lbad, set, ierr, msg)
  xb = x
  xb(2, set%rec(1)%node) = xb(2, set%rec(1)%na)
  xb(1, set%rec(1)%node) = 0.5_dp * (xb(1, set%rec(1)%na) + xb(1, set%rec(1)%nb))
  call ssi_evaluate_supports(set, xb, fe, ske, gs, ierr, msg)
  call expect('evaluate, barrier law, node moved onto its segment', ierr, ssi_kerr_gap, msg)
  call ssi_evaluate_supports(set, x, fe(:, 1:1), ske, gs, ierr, msg)
  call expect('evaluate, force array too small', ierr, ssi_err_input, msg)
  call finish('test_ssi_errors', nfail)

contains

  !> Run the kernel and compare IERR; on error all outputs must be zero.
  subroutine kernel_case(what, xe, prm, iopt, want)
    character(len=*), intent(in) :: what      !< case description
    real(dp), intent(in)         :: xe(2,3)   !< coordinates [m]
    real(dp), intent(in)         :: prm(4)    !< parameters
    integer, intent(in)          :: iopt(4)   !< options
    integer, intent(in)          :: want      !< expected IERR
    real(dp) :: fe(6), ske(6,6), gs(2)
    integer :: ierr
    call sup2sg(xe, prm, iopt, fe, ske, gs, ierr)
    if (ierr /= 0 .and. (any(fe /= 0.0_dp) .or. any(ske /= 0.0_dp))) then
       write (*, '(3a)') 'FAIL SUP2SG ', what, ': outputs not zero on error'
       nfail = nfail + 1
    end if
    if (ierr == 0 .and. want == 0 .and. all(fe == 0.0_dp)) then
       write (*, '(3a)') 'FAIL SUP2SG ', what, ': control support inactive'
       nfail = nfail + 1
    end if
    call expect('SUP2SG ' // what, ierr, want, '')
  end subroutine kernel_case

  !> Build segments and search; compare ierr with the expected value.
  subroutine search_case(what, c, x, dd, want)
    character(len=*), intent(in)   :: what    !< case description
    type(ssi_contours), intent(in) :: c       !< contours
    real(dp), intent(in)           :: x(:,:)  !< coordinates [m]
    real(dp), intent(in)           :: dd      !< interaction distance [m]
    integer, intent(in)            :: want    !< expected ierr
    type(ssi_segments) :: sg
    type(ssi_candidates) :: cd
    integer :: ierr
    character(len=ssi_msg_len) :: msg
    call ssi_build_segments(c, sg, ierr, msg)
    if (ierr == 0) call ssi_find_candidates(sg, x, dd, cd, ierr, msg)
    if (ierr == 0 .and. want == 0 .and. cd%n == 0) then
       write (*, '(3a)') 'FAIL search ', what, ': control found no candidate'
       nfail = nfail + 1
    end if
    call expect('search, ' // what, ierr, want, msg)
  end subroutine search_case

  !> Build supports with one law; compare ierr.
  subroutine supports_case(what, lw, want)
    character(len=*), intent(in) :: what  !< case description
    type(ssi_law), intent(in)    :: lw    !< the law (bodies and walls)
    integer, intent(in)          :: want  !< expected ierr
    type(ssi_support_set) :: st
    integer :: ierr
    character(len=ssi_msg_len) :: msg
    call ssi_build_supports(segs, cand, lw, lw, st, ierr, msg)
    call expect('supports, ' // what, ierr, want, msg)
  end subroutine supports_case

  !> Print PASS/FAIL for an error code, with the message; a non-zero code needs a message
  !> unless it comes from the kernel (which has none).
  subroutine expect(what, got, want, message)
    character(len=*), intent(in) :: what     !< case description
    integer, intent(in)          :: got      !< returned code
    integer, intent(in)          :: want     !< expected code
    character(len=*), intent(in) :: message  !< returned message
    logical :: ok
    ok = got == want
    if (got /= 0 .and. index(what, 'SUP2SG') /= 1 .and. len_trim(message) == 0) ok = .false.
    if (ok) then
       write (*, '(3a,i0,2a)') 'PASS ', what, ': ierr ', got, '  ', trim(message)
    else
       write (*, '(3a,i0,a,i0,2a)') 'FAIL ', what, ': ierr ', got, ' expected ', want, '  ', &
            trim(message)
       nfail = nfail + 1
    end if
  end subroutine expect

  !> Two unit squares 0.2 apart (bodies 1 and 2, closed, counter-clockwise) above a wall.
  subroutine control_scene(c, x)
    type(ssi_contours), intent(out)    :: c       !< contours
    real(dp), allocatable, intent(out) :: x(:,:)  !< coordinates [m]
    integer :: i
    x = reshape([0.0_dp, 0.1_dp, 1.0_dp, 0.1_dp, 1.0_dp, 1.1_dp, 0.0_dp, 1.1_dp, &
         1.2_dp, 0.1_dp, 2.2_dp, 0.1_dp, 2.2_dp, 1.1_dp, 1.2_dp, 1.1_dp, &
         -1.0_dp, 0.0_dp, 3.0_dp, 0.0_dp], [2, 10])
    c%nnode = 10
    allocate (c%chain(3))
    c%chain(1) = ssi_chain(1, .true., [(i, i = 1, 4)])
    c%chain(2) = ssi_chain(2, .true., [(i, i = 5, 8)])
    c%chain(3) = ssi_chain(-1, .false., [9, 10])
  end subroutine control_scene

  !> Integer as text.
  function itoa(i) result(s)
    integer, intent(in) :: i  !< the integer
    character(len=12) :: s
    write (s, '(i0)') i
  end function itoa
end program test_ssi_errors
