!> Test: statics of the elastic-support kernel SUP2SG at random configurations (both laws, both
!> normals, inside and beyond the ends). References: the three forces sum to zero and their
!> moment about any point is zero (exactly, as xp - xc = g n); the force on P has magnitude
!> f(g) with g the distance from P to the segment computed independently (linear k (d - g),
!> barrier k d^2 (1/g - 1/d)) and points away from the segment; the weights of a and b are
!> (1 - s, s); SKE annihilates rigid translations and its rows sum to zero per direction; a node
!> farther than d gives exactly zero. Tolerance 1e-12 relative (round-off).
program test_ssi_kernel_equilibrium
  use pakfsi_kinds, only: dp
  use pak_kernels, only: sup2sg
  use ssi_supports, only: ssi_law_linear, ssi_law_barrier, ssi_normal_oriented, &
       ssi_normal_side
  use ssi_search, only: ssi_point_segment
  use ssi_test_kit, only: check_le, finish, seed_random, uniform, segment_normal
  implicit none
  integer, parameter :: ntrial = 200
  real(dp), parameter :: dist = 0.3_dp, stiff = 2.0e3_dp, tol = 1.0e-12_dp
  real(dp) :: xe(2,3), prm(4), fe(6), ske(6,6), gs(2), th(2), an(2), len, ang, s, g, gref, sref
  real(dp) :: fref, e_sum, e_mom, e_law, e_dir, e_wt, e_rig, e_row, e_off, xo(2), mom, fp(2)
  integer :: iopt(4), law, nrm, it, ierr, nfail, nact
  character(len=100) :: label

  nfail = 0
  call seed_random(4242)
  prm = [dist, stiff, 0.0_dp, 0.0_dp]
  do law = ssi_law_linear, ssi_law_barrier
     do nrm = ssi_normal_oriented, ssi_normal_side
        iopt = [law, nrm, 0, 0]
        e_sum = 0; e_mom = 0; e_law = 0; e_dir = 0; e_wt = 0; e_rig = 0; e_row = 0; e_off = 0
        nact = 0
        do it = 1, ntrial
           ang = uniform(0.0_dp, 6.283_dp)
           len = uniform(0.5_dp, 1.5_dp)
           xe(:, 2) = [uniform(-1.0_dp, 1.0_dp), uniform(-1.0_dp, 1.0_dp)]
           xe(:, 3) = xe(:, 2) + len * [cos(ang), sin(ang)]
           call segment_normal(xe(:, 2), xe(:, 3), th, an)
           s = uniform(-0.2_dp, 1.2_dp)
           g = uniform(0.05_dp, 1.3_dp) * dist
           xe(:, 1) = xe(:, 2) + s * len * th + g * an
           call ssi_point_segment(xe(:, 1), xe(:, 2), xe(:, 3), gref, sref)
           call sup2sg(xe, prm, iopt, fe, ske, gs, ierr)
           if (ierr /= 0) then
              e_law = huge(1.0_dp)
              cycle
           end if
           if (gref >= dist) then
              e_off = max(e_off, maxval(abs(fe)) + maxval(abs(ske)))
              cycle
           end if
           nact = nact + 1
           if (law == ssi_law_linear) then
              fref = stiff * (dist - gref)
           else
              fref = stiff * dist**2 * (1.0_dp / gref - 1.0_dp / dist)
           end if
           fp = fe(1:2)
           e_law = max(e_law, abs(norm2(fp) - fref) / fref, abs(gs(1) - gref) / dist, &
                abs(gs(2) - sref))
           e_sum = max(e_sum, norm2(fe(1:2) + fe(3:4) + fe(5:6)) / fref)
           xo = [uniform(-5.0_dp, 5.0_dp), uniform(-5.0_dp, 5.0_dp)]
           mom = cross(xe(:, 1) - xo, fe(1:2)) + cross(xe(:, 2) - xo, fe(3:4)) + &
                cross(xe(:, 3) - xo, fe(5:6))
           e_mom = max(e_mom, abs(mom) / (fref * 10.0_dp))
           ! direction: along P - closest point, away from the segment
           e_dir = max(e_dir, abs(1.0_dp - dot_product(fp, xe(:, 1) - (xe(:, 2) + sref * &
                (xe(:, 3) - xe(:, 2)))) / (norm2(fp) * gref)))
           e_wt = max(e_wt, norm2(fe(3:4) + (1.0_dp - sref) * fp) / fref, &
                norm2(fe(5:6) + sref * fp) / fref)
           e_rig = max(e_rig, maxval(abs(ske(:, 1) + ske(:, 3) + ske(:, 5))) / maxval(abs(ske)), &
                maxval(abs(ske(:, 2) + ske(:, 4) + ske(:, 6))) / maxval(abs(ske)))
           e_row = max(e_row, maxval(abs(ske(1, :) + ske(3, :) + ske(5, :))) / maxval(abs(ske)), &
                maxval(abs(ske(2, :) + ske(4, :) + ske(6, :))) / maxval(abs(ske)))
        end do
        write (label, '(a,i0,a,i0,a,i0,a)') 'law ', law, ' normal ', nrm, ' (', nact, ' active)'
        call check_le(trim(label)//': |f_P| vs f(g), g and s vs independent distance', e_law, &
             tol, nfail)
        call check_le(trim(label)//': |sum F| / f', e_sum, tol, nfail)
        call check_le(trim(label)//': |moment about random point| / (f 10 m)', e_mom, tol, nfail)
        call check_le(trim(label)//': F_P along P - x_c (outward)', e_dir, tol, nfail)
        call check_le(trim(label)//': F_a = -(1-s) F_P, F_b = -s F_P', e_wt, tol, nfail)
        call check_le(trim(label)//': SKE * rigid translation = 0', e_rig, tol, nfail)
        call check_le(trim(label)//': rows of SKE sum to 0', e_row, tol, nfail)
        call check_le(trim(label)//': inactive (distance >= d) gives exact 0', e_off, 0.0_dp, nfail)
        if (nact < ntrial / 2) then
           write (*, '(a)') 'FAIL too few active configurations'
           nfail = nfail + 1
        end if
     end do
  end do
  call finish('test_ssi_kernel_equilibrium', nfail)

contains

  !> z-component of the cross product of two plane vectors.
  pure real(dp) function cross(u, v)
    real(dp), intent(in) :: u(2), v(2)  !< the vectors
    cross = u(1) * v(2) - u(2) * v(1)
  end function cross
end program test_ssi_kernel_equilibrium
