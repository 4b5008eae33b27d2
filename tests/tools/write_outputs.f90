!> Purpose: write a known set of outputs (results.h5/xdmf, summary.json, history.csv) with the
!> three output modules, for tests/tools/test_outputs.py to read back and check value by value.
!> Command line:  tools_write_outputs DIR            fresh run: steps 1 and 2, 3 history rows
!>                tools_write_outputs DIR --restart  restart after step 1: results_reopen with
!>                    last_step=1 and csv_reopen with keep_rows=2, then writes step 2 and row 3
!>                    again, so the files must end up holding the same values as a fresh run.
!> Prints "json nonfinite count = N" (the summary holds 3 non-finite values, written as null).
!> Exit 0 ok, 1 when a module returns an error (printed as *ERROR in write_outputs: ...), 2 on a
!> bad command line.
program write_outputs
  use pakfsi_kinds, only: dp
  use json_writer
  use csv_writer
  use results_hdf5
  use, intrinsic :: iso_fortran_env, only: error_unit
  use, intrinsic :: ieee_arithmetic, only: ieee_value, ieee_quiet_nan, ieee_positive_inf, &
                                           ieee_negative_inf
  implicit none
  integer, parameter :: exit_internal = 1, exit_bad_input = 2
  integer, parameter :: grid_nodes = 3            !< nodes per side of the 2x2-quad mesh
  integer, parameter :: n_quad_nodes = grid_nodes**2, n_quad_elems = 4
  integer, parameter :: n_bar_nodes = 6, n_bar_elems = 2
  integer, parameter :: n_history_rows = 3, n_history_cols = 4
  integer, parameter :: checkpoint_step = 1       !< last step kept on --restart
  integer, parameter :: max_arg_len = 4096
  character(len=*), parameter :: quad_mesh = 'quad2x2', bar_mesh = 'bar'
  character(len=max_arg_len) :: dir, mode
  character(len=512) :: msg
  logical :: restart
  integer :: stat, first_step, first_row

  if (command_argument_count() < 1 .or. command_argument_count() > 2) &
    call fail('usage: tools_write_outputs DIR [--restart]', exit_bad_input)
  call get_command_argument(1, dir)
  mode = ''
  if (command_argument_count() == 2) call get_command_argument(2, mode)
  if (mode /= '' .and. mode /= '--restart') call fail('unknown option '//trim(mode), exit_bad_input)
  restart = mode == '--restart'
  msg = ''
  first_step = 1
  first_row = 1
  if (restart) then
    first_step = checkpoint_step + 1
    first_row = 3
  end if
  call write_results(trim(dir), restart, first_step)
  call write_history(trim(dir), restart, first_row)
  call write_summary(trim(dir))

contains

  !> Print "*ERROR in write_outputs: text" and stop with the given exit code.
  subroutine fail(text, code)
    character(len=*), intent(in) :: text  !< message
    integer, intent(in)          :: code  !< exit code
    write (error_unit, '(2a)') '*ERROR in write_outputs: ', trim(text)
    error stop code
  end subroutine fail

  !> Stop with exit_internal when a module call returned an error.
  subroutine check(stat, msg)
    integer, intent(in)          :: stat  !< status of the call
    character(len=*), intent(in) :: msg   !< its message
    if (stat /= 0) call fail(msg, exit_internal)
  end subroutine check

  !> Nodes (3x3 on the unit square [m]) and quads (counter-clockwise) of the 2x2 mesh.
  subroutine quad_mesh_data(coords, conn, marker)
    real(dp), intent(out) :: coords(2, n_quad_nodes)   !< node coordinates [m]
    integer, intent(out)  :: conn(4, n_quad_elems)     !< 1-based node numbers
    integer, intent(out)  :: marker(n_quad_nodes)      !< 1 on the boundary, 0 inside
    integer :: i, j, e
    do j = 0, grid_nodes - 1
      do i = 0, grid_nodes - 1
        coords(:, node_id(i, j)) = [0.5_dp * i, 0.5_dp * j]
        marker(node_id(i, j)) = merge(0, 1, i == 1 .and. j == 1)
      end do
    end do
    e = 0
    do j = 0, grid_nodes - 2
      do i = 0, grid_nodes - 2
        e = e + 1
        conn(:, e) = [node_id(i, j), node_id(i + 1, j), node_id(i + 1, j + 1), node_id(i, j + 1)]
      end do
    end do
  end subroutine quad_mesh_data

  !> Node number (1-based) of grid point (i, j) of the 2x2 mesh.
  integer function node_id(i, j)
    integer, intent(in) :: i, j   !< grid indices, 0..grid_nodes-1 in x and y
    node_id = i + grid_nodes * j + 1
  end function node_id

  !> Nodes (x = 2, 3, 4 at y = 0 and 1 [m]) and the two quads of the second mesh.
  subroutine bar_mesh_data(coords, conn)
    real(dp), intent(out) :: coords(2, n_bar_nodes)  !< node coordinates [m]
    integer, intent(out)  :: conn(4, n_bar_elems)    !< 1-based node numbers
    integer :: i
    do i = 1, 3
      coords(:, i) = [real(i + 1, dp), 0.0_dp]
      coords(:, i + 3) = [real(i + 1, dp), 1.0_dp]
    end do
    conn(:, 1) = [1, 2, 5, 4]
    conn(:, 2) = [2, 3, 6, 5]
  end subroutine bar_mesh_data

  !> Steps 1 (t = 0.5 s, one group) and 2 (t = 1 s, a second mesh and group) of results.h5.
  subroutine write_results(dir, restart, first_step)
    character(len=*), intent(in) :: dir         !< output folder
    logical, intent(in)          :: restart     !< reopen after the checkpoint step
    integer, intent(in)          :: first_step  !< first step this run writes
    type(results_file) :: rf
    real(dp) :: qxy(2, n_quad_nodes), bxy(2, n_bar_nodes)
    integer :: qconn(4, n_quad_elems), qmark(n_quad_nodes), bconn(4, n_bar_elems), step
    call quad_mesh_data(qxy, qconn, qmark)
    call bar_mesh_data(bxy, bconn)
    if (restart) then
      call results_reopen(rf, dir, stat, msg, last_step=checkpoint_step)
    else
      call results_open(rf, dir, stat, msg)
      if (stat == 0) call results_add_mesh(rf, quad_mesh, qxy, qconn, stat, msg, node_marker=qmark)
    end if
    call check(stat, msg)
    do step = first_step, 2
      call results_begin_step(rf, step, 0.5_dp * step, stat, msg)
      call check(stat, msg)
      call write_quad_fields(rf, qxy, real(step, dp))
      if (step == 2) then
        ! Added with the step, as pakfsi adds a remeshed fluid: on --restart the bar mesh, which
        ! only step 2 lived on, must have gone with that step, or adding it again fails.
        call results_add_mesh(rf, bar_mesh, bxy, bconn, stat, msg)
        call check(stat, msg)
        call write_bar_fields(rf, bxy)
      end if
      call results_end_step(rf, stat, msg)
      call check(stat, msg)
    end do
    call results_close(rf, stat, msg)
    call check(stat, msg)
  end subroutine write_results

  !> Group "fluid" on the 2x2 mesh: pressure = s (x + 2 y), velocity = s (y, -x), area = 0.25.
  subroutine write_quad_fields(rf, xy, scale)
    type(results_file), intent(inout) :: rf                 !< file with a step in progress
    real(dp), intent(in)              :: xy(2, n_quad_nodes) !< node coordinates [m]
    real(dp), intent(in)              :: scale              !< factor s of the step
    real(dp) :: pressure(1, n_quad_nodes), velocity(2, n_quad_nodes), area(1, n_quad_elems)
    pressure(1, :) = scale * (xy(1, :) + 2.0_dp * xy(2, :))
    velocity(1, :) = scale * xy(2, :)
    velocity(2, :) = -scale * xy(1, :)
    area = 0.25_dp
    call results_node_field(rf, 'fluid', quad_mesh, 'pressure', pressure, stat, msg)
    call check(stat, msg)
    call results_node_field(rf, 'fluid', quad_mesh, 'velocity', velocity, stat, msg)
    call check(stat, msg)
    call results_cell_field(rf, 'fluid', quad_mesh, 'area', area, stat, msg)
    call check(stat, msg)
  end subroutine write_quad_fields

  !> Group "solid" on the bar: displacement = (0.1 x, 0.01 y), stress = (1, 2, 3), (4, 5, 6).
  subroutine write_bar_fields(rf, xy)
    type(results_file), intent(inout) :: rf                 !< file with a step in progress
    real(dp), intent(in)              :: xy(2, n_bar_nodes) !< node coordinates [m]
    real(dp) :: displacement(2, n_bar_nodes), stress(3, n_bar_elems)
    displacement(1, :) = 0.1_dp * xy(1, :)
    displacement(2, :) = 0.01_dp * xy(2, :)
    stress = reshape([1.0_dp, 2.0_dp, 3.0_dp, 4.0_dp, 5.0_dp, 6.0_dp], [3, n_bar_elems])
    call results_node_field(rf, 'solid', bar_mesh, 'displacement', displacement, stat, msg)
    call check(stat, msg)
    call results_cell_field(rf, 'solid', bar_mesh, 'stress', stress, stat, msg)
    call check(stat, msg)
  end subroutine write_bar_fields

  !> Three rows of history.csv (time [s], dt [s], newton_iterations, drag [N]).
  subroutine write_history(dir, restart, first_row)
    character(len=*), intent(in) :: dir        !< output folder
    logical, intent(in)          :: restart    !< reopen keeping first_row - 1 rows
    integer, intent(in)          :: first_row  !< first row this run writes
    character(len=*), parameter :: columns(n_history_cols) = &
      [character(len=17) :: 'time', 'dt', 'newton_iterations', 'drag']
    real(dp) :: rows(n_history_cols, n_history_rows)
    type(csv_file) :: hist
    integer :: row
    rows(:, 1) = [0.5_dp, 0.5_dp, 3.0_dp, 1.0_dp / 3.0_dp]
    rows(:, 2) = [1.0_dp, 0.5_dp, 4.0_dp, -1.0e-300_dp]
    rows(:, 3) = [1.5_dp, 0.5_dp, 2.0_dp, 12345.678901234567_dp]
    if (restart) then
      call csv_reopen(hist, dir//'/history.csv', columns, stat, msg, keep_rows=first_row - 1)
    else
      call csv_open(hist, dir//'/history.csv', columns, stat, msg)
    end if
    call check(stat, msg)
    do row = first_row, n_history_rows
      call csv_append_row(hist, rows(:, row), stat, msg)
      call check(stat, msg)
    end do
    if (csv_row_count(hist) /= n_history_rows) call fail('history.csv holds '// &
      char(iachar('0') + csv_row_count(hist))//' rows, expected 3', exit_internal)
    call csv_close(hist, stat, msg)
    call check(stat, msg)
  end subroutine write_history

  !> summary.json with strings to escape, nested objects, arrays and 3 non-finite values.
  subroutine write_summary(dir)
    character(len=*), intent(in) :: dir   !< output folder
    type(json_doc) :: doc
    real(dp) :: nan, plus_inf, minus_inf
    nan = ieee_value(nan, ieee_quiet_nan)
    plus_inf = ieee_value(plus_inf, ieee_positive_inf)
    minus_inf = ieee_value(minus_inf, ieee_negative_inf)
    call json_open(doc, dir//'/summary.json', stat, msg)
    call check(stat, msg)
    call json_add(doc, 'case', 'demo "quoted" back\slash', stat, msg); call check(stat, msg)
    call json_add(doc, 'tab'//achar(9)//'key', 1.5_dp, stat, msg); call check(stat, msg)
    call json_add(doc, 'dofs', 27, stat, msg); call check(stat, msg)
    call json_add(doc, 'converged', .true., stat, msg); call check(stat, msg)
    call json_add(doc, 'arrested', .false., stat, msg); call check(stat, msg)
    call json_add(doc, 'drag', 1.0_dp / 3.0_dp, stat, msg); call check(stat, msg)
    call json_begin_object(doc, 'forces', stat, msg); call check(stat, msg)
    call json_add(doc, 'lift', -2.5e-7_dp, stat, msg); call check(stat, msg)
    call json_add(doc, 'history', [1.0_dp, 0.1_dp, 1.0e-20_dp], stat, msg); call check(stat, msg)
    call json_begin_object(doc, 'detail', stat, msg); call check(stat, msg)
    call json_add(doc, 'big', 1.0e300_dp, stat, msg); call check(stat, msg)
    call json_add(doc, 'bad', nan, stat, msg); call check(stat, msg)
    call json_add(doc, 'limits', [plus_inf, 2.0_dp, minus_inf], stat, msg); call check(stat, msg)
    call json_end_object(doc, stat, msg); call check(stat, msg)
    call json_end_object(doc, stat, msg); call check(stat, msg)
    call json_begin_object(doc, 'empty', stat, msg); call check(stat, msg)
    call json_end_object(doc, stat, msg); call check(stat, msg)
    call json_add(doc, 'no_values', [real(dp) ::], stat, msg); call check(stat, msg)
    call json_close(doc, stat, msg)
    call check(stat, msg)
    write (*, '(a,i0)') 'json nonfinite count = ', json_nonfinite_count(doc)
  end subroutine write_summary
end program write_outputs
