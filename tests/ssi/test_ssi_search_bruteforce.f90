!> Test: the bucket-grid node search ssi_find_candidates against a brute-force search over all
!> (node, segment) pairs, on random contours: wavy star-shaped closed bodies (one with a hole,
!> i.e. two chains of one body) crowded together, plus two open wall polylines. Reference: the
!> brute-force list (nearest segment of each other part with distance < d, lowest segment index
!> on ties). Tolerance: identical candidate sets (same node, segment, part; distance and s equal
!> to the last bit). Three random small scenes (several hundred nodes) and one large scene for the
!> speed-up (printed, not checked: timings depend on the machine's load).
program test_ssi_search_bruteforce
  use pakfsi_kinds, only: dp
  use ssi_search, only: ssi_chain, ssi_contours, ssi_segments, ssi_candidates, ssi_build_segments, &
       ssi_find_candidates, ssi_point_segment, ssi_msg_len
  use ssi_test_kit, only: check_le, finish, seed_random, uniform, setup_failure
  implicit none
  !> Interaction distances of the small scenes: 0.6 reaches two neighbours across the central
  !> gap of the 2 x 2 bodies (gap ~0.56), so nodes with candidates on 2 parts appear.
  real(dp), parameter :: scene_d(3) = [0.12_dp, 0.3_dp, 0.6_dp]
  integer, parameter :: min_multi(3) = [0, 0, 1]   !< nodes with 2+ candidates required
  integer :: nfail, trial
  nfail = 0
  do trial = 1, 3
     call run_scene(trial, 2, 2, scene_d(trial), min_multi(trial), nfail)
  end do
  call run_scene(99, 6, 5, 0.05_dp, 0, nfail)
  call finish('test_ssi_search_bruteforce', nfail)

contains

  !> Build a random scene of nbx x nby bodies, search both ways, compare.
  subroutine run_scene(seed, nbx, nby, d, need_multi, nfail)
    integer, intent(in)    :: seed            !< random seed
    integer, intent(in)    :: nbx, nby        !< bodies per row and column
    real(dp), intent(in)   :: d               !< interaction distance [m]
    integer, intent(in)    :: need_multi      !< nodes with 2+ candidates required
    integer, intent(inout) :: nfail           !< failure counter
    type(ssi_contours) :: cont
    type(ssi_segments) :: segs
    type(ssi_candidates) :: cg, cb
    real(dp), allocatable :: x(:,:)
    character(len=ssi_msg_len) :: msg
    character(len=160) :: label
    integer :: ierr, nmis, nwall, nbody, nmulti, i
    integer(8) :: t0, t1, t2, rate
    real(dp) :: tg, tb
    call seed_random(seed)
    call random_scene(nbx, nby, cont, x)
    call ssi_build_segments(cont, segs, ierr, msg)
    if (ierr /= 0) call setup_failure('test_ssi_search_bruteforce', msg)
    call system_clock(t0, rate)
    call ssi_find_candidates(segs, x, d, cg, ierr, msg)
    if (ierr /= 0) call setup_failure('test_ssi_search_bruteforce', msg)
    call system_clock(t1)
    call brute_force(segs, x, d, cb)
    call system_clock(t2)
    tg = real(t1 - t0, dp) / rate
    tb = real(t2 - t1, dp) / rate
    nmis = abs(cg%n - cb%n)
    if (cg%n == cb%n) then
       do i = 1, cg%n
          if (cg%node(i) /= cb%node(i) .or. cg%seg(i) /= cb%seg(i) .or. &
              cg%other(i) /= cb%other(i) .or. cg%body(i) /= cb%body(i) .or. &
              cg%dist(i) /= cb%dist(i) .or. cg%s(i) /= cb%s(i)) nmis = nmis + 1
       end do
    end if
    nwall = count(cg%other(1:cg%n) < 0)
    nbody = count(cg%other(1:cg%n) > 0)
    nmulti = 0
    do i = 2, cg%n
       if (cg%node(i) == cg%node(i - 1)) nmulti = nmulti + 1
    end do
    write (*, '(a,i0,a,i0,a,i0,a,f6.3,a,i0,a,i0,a,i0,a,i0,a)') '  scene ', seed, ': ', &
         cont%nnode, ' nodes, ', segs%nseg, ' segments, d = ', d, ': ', cg%n, ' pairs (', &
         nbody, ' body-body, ', nwall, ' body-wall, ', nmulti, ' nodes with 2+)'
    write (*, '(a,es10.3,a,es10.3,a,f8.1)') '  grid search ', tg, ' s, brute force ', tb, &
         ' s, speed-up ', tb / max(tg, 1.0e-9_dp)
    write (label, '(a,i0,a,i0,a)') 'scene ', seed, ': pairs differing from brute force (of ', &
         cb%n, ')'
    call check_le(trim(label), real(nmis, dp), 0.0_dp, nfail)
    if (nwall < 5 .or. nbody < 20 .or. nmulti < need_multi) then
       write (*, '(a)') 'FAIL scene does not exercise body-body, body-wall and multi-part pairs'
       nfail = nfail + 1
    end if
  end subroutine run_scene

  !> The reference: every node of every body against every segment of another part.
  subroutine brute_force(segs, x, d, cand)
    type(ssi_segments), intent(in)    :: segs    !< segments
    real(dp), intent(in)              :: x(:,:)  !< (2, nnode) coordinates [m]
    real(dp), intent(in)              :: d       !< interaction distance [m]
    type(ssi_candidates), intent(out) :: cand    !< pairs, same order as ssi_find_candidates
    integer, allocatable :: bseg(:)
    real(dp), allocatable :: bdist(:), bs(:)
    integer :: p, j, ip, jp, cap
    real(dp) :: dst, s
    cap = 16
    allocate (cand%node(cap), cand%body(cap), cand%seg(cap), cand%other(cap), cand%dist(cap), &
         cand%s(cap))
    cand%n = 0
    allocate (bseg(segs%npart), bdist(segs%npart), bs(segs%npart))
    do p = 1, segs%nnode
       ip = segs%node_part(p)
       if (ip == 0) cycle
       if (segs%part_id(ip) < 0) cycle
       bseg = 0
       bdist = d
       bs = 0.0_dp
       do j = 1, segs%nseg
          jp = segs%seg_part(j)
          if (jp == ip) cycle
          call ssi_point_segment(x(:, p), x(:, segs%a(j)), x(:, segs%b(j)), dst, s)
          if (dst < bdist(jp)) then
             bdist(jp) = dst
             bseg(jp) = j
             bs(jp) = s
          end if
       end do
       do jp = 1, segs%npart
          if (bseg(jp) == 0) cycle
          if (cand%n == size(cand%node)) call grow(cand)
          cand%n = cand%n + 1
          cand%node(cand%n) = p
          cand%body(cand%n) = segs%part_id(ip)
          cand%seg(cand%n) = bseg(jp)
          cand%other(cand%n) = segs%part_id(jp)
          cand%dist(cand%n) = bdist(jp)
          cand%s(cand%n) = bs(jp)
       end do
    end do
  end subroutine brute_force

  !> Double the capacity of a candidate list.
  subroutine grow(c)
    type(ssi_candidates), intent(inout) :: c  !< the list
    type(ssi_candidates) :: t
    integer :: n2
    n2 = 2 * size(c%node)
    allocate (t%node(n2), t%body(n2), t%seg(n2), t%other(n2), t%dist(n2), t%s(n2))
    t%node(1:c%n) = c%node(1:c%n)
    t%body(1:c%n) = c%body(1:c%n)
    t%seg(1:c%n) = c%seg(1:c%n)
    t%other(1:c%n) = c%other(1:c%n)
    t%dist(1:c%n) = c%dist(1:c%n)
    t%s(1:c%n) = c%s(1:c%n)
    t%n = c%n
    c = t
  end subroutine grow

  !> nbx x nby wavy bodies of radius ~1 on a grid of pitch 2.1 (neighbours nearly touching),
  !> body 1 with a clockwise hole, a wavy floor wall (part -1) under the first row and a ceiling
  !> wall (part -2) over the last row.
  subroutine random_scene(nbx, nby, cont, x)
    integer, intent(in)                :: nbx, nby  !< bodies per row and column
    type(ssi_contours), intent(out)    :: cont      !< chains
    real(dp), allocatable, intent(out) :: x(:,:)    !< (2, nnode) coordinates [m]
    real(dp), parameter :: pitch = 2.1_dp, two_pi = 6.283185307179586_dp
    integer, parameter :: nwall = 90
    real(dp), allocatable :: xs(:,:)
    real(dp) :: c(2), th, r, ph, wlen
    integer :: ib, jb, k, n, nn, nch, ich
    allocate (xs(2, nbx * nby * 200 + 2 * nwall))
    nn = 0
    nch = nbx * nby + 3
    allocate (cont%chain(nch))
    ich = 0
    do jb = 1, nby
       do ib = 1, nbx
          c = [pitch * (ib - 1), pitch * (jb - 1)] + [uniform(-0.05_dp, 0.05_dp), &
               uniform(-0.05_dp, 0.05_dp)]
          n = int(uniform(90.0_dp, 160.0_dp))
          ph = uniform(0.0_dp, two_pi)
          ich = ich + 1
          call new_chain(cont%chain(ich), ib + (jb - 1) * nbx, .true., nn + 1, n)
          do k = 1, n
             th = two_pi * (k - 1) / n
             r = 1.0_dp + 0.06_dp * sin(3.0_dp * th + ph) + uniform(-0.01_dp, 0.01_dp)
             nn = nn + 1
             xs(:, nn) = c + r * [cos(th), sin(th)]
          end do
          if (ib == 1 .and. jb == 1) then
             ich = ich + 1
             n = 24
             call new_chain(cont%chain(ich), 1, .true., nn + 1, n)
             do k = 1, n
                th = -two_pi * (k - 1) / n
                nn = nn + 1
                xs(:, nn) = c + 0.5_dp * [cos(th), sin(th)]
             end do
          end if
       end do
    end do
    wlen = pitch * (nbx - 1) + 3.0_dp
    do k = 1, 2
       ich = ich + 1
       call new_chain(cont%chain(ich), -k, .false., nn + 1, nwall)
       do jb = 1, nwall
          nn = nn + 1
          if (k == 1) then
             xs(:, nn) = [-1.5_dp + wlen * (jb - 1) / (nwall - 1), &
                  -1.08_dp + 0.04_dp * sin(5.0_dp * jb / nwall)]
          else
             xs(:, nn) = [-1.5_dp + wlen * (nwall - jb) / (nwall - 1), &
                  pitch * (nby - 1) + 1.08_dp + 0.04_dp * cos(4.0_dp * jb / nwall)]
          end if
       end do
    end do
    cont%chain = cont%chain(1:ich)
    cont%nnode = nn
    x = xs(:, 1:nn)
  end subroutine random_scene

  !> A chain of consecutive node ids first .. first + n - 1.
  subroutine new_chain(ch, part, closed, first, n)
    type(ssi_chain), intent(out) :: ch      !< the chain
    integer, intent(in)                :: part    !< part id
    logical, intent(in)                :: closed  !< closed loop
    integer, intent(in)                :: first   !< first node id
    integer, intent(in)                :: n       !< number of nodes
    integer :: i
    ch%part = part
    ch%closed = closed
    ch%node = [(first + i - 1, i = 1, n)]
  end subroutine new_chain
end program test_ssi_search_bruteforce
