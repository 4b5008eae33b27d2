!> Purpose: test that json_writer, csv_writer and results_hdf5 refuse every misuse with the
!> documented status (2 = bad input, 1 = I/O error) and a message, and leave no half-written
!> file behind. Runs in the current folder (PAKFSI_TMP under the test runner).
!> Reference: the stat codes documented in each module; tolerance: exact.
!> Exit 0 when every check passes, 1 otherwise.
program output_errors
  use pakfsi_kinds, only: dp
  use json_writer
  use csv_writer
  use results_hdf5
  use, intrinsic :: ieee_arithmetic, only: ieee_value, ieee_quiet_nan
  implicit none
  integer, parameter :: exit_failed = 1
  character(len=*), parameter :: no_dir = 'no_such_folder/sub'
  integer :: n_failed

  n_failed = 0
  call json_misuse(n_failed)
  call csv_misuse(n_failed)
  call results_misuse(n_failed)
  if (n_failed > 0) then
    write (*, '(i0,a)') n_failed, ' check(s) failed'
    error stop exit_failed
  end if
  write (*, '(a)') 'all checks passed'

contains

  !> Print one check (what, expected and measured stat, message) and count a failure.
  subroutine expect(what, expected, measured, msg, n_failed)
    character(len=*), intent(in) :: what      !< the misuse tried
    integer, intent(in)          :: expected  !< documented stat
    integer, intent(in)          :: measured  !< stat returned
    character(len=*), intent(in) :: msg       !< message returned
    integer, intent(inout)       :: n_failed  !< failures so far
    if (expected == measured .and. (expected == 0 .or. len_trim(msg) > 0)) then
      write (*, '(a,a,a,i0,a,a)') 'ok   ', what, ': stat ', measured, ' | ', trim(msg)
    else
      write (*, '(a,a,a,i0,a,i0,a,a)') 'FAIL ', what, ': expected stat ', expected, &
        ', measured ', measured, ' | ', trim(msg)
      n_failed = n_failed + 1
    end if
  end subroutine expect

  !> Print one yes/no check and count a failure.
  subroutine expect_true(what, condition, n_failed)
    character(len=*), intent(in) :: what       !< what is checked
    logical, intent(in)          :: condition  !< measured truth
    integer, intent(inout)       :: n_failed   !< failures so far
    if (condition) then
      write (*, '(2a)') 'ok   ', what
    else
      write (*, '(2a)') 'FAIL ', what
      n_failed = n_failed + 1
    end if
  end subroutine expect_true

  !> JSON: use before open, bad nesting, unclosed object at close, unwritable folder.
  subroutine json_misuse(n_failed)
    integer, intent(inout) :: n_failed  !< failures so far
    type(json_doc) :: doc, lost
    character(len=256) :: msg
    integer :: stat
    logical :: exists
    msg = ''
    call json_add(lost, 'x', 1.0_dp, stat, msg)
    call expect('json_add before json_open', json_bad_input, stat, msg, n_failed)
    msg = ''
    call json_open(lost, no_dir//'/summary.json', stat, msg)
    call expect('json_open in a missing folder', json_io_error, stat, msg, n_failed)
    msg = ''
    call json_open(doc, 'bad.json', stat, msg)
    call expect('json_open bad.json', 0, stat, msg, n_failed)
    call json_end_object(doc, stat, msg)
    call expect('json_end_object at top level', json_bad_input, stat, msg, n_failed)
    msg = ''
    call json_begin_object(doc, 'open', stat, msg)
    call json_close(doc, stat, msg)
    call expect('json_close with a nested object open', json_bad_input, stat, msg, n_failed)
    inquire (file='bad.json', exist=exists)
    call expect_true('no bad.json after a refused close (only bad.json.tmp)', .not. exists, &
                     n_failed)
  end subroutine json_misuse

  !> CSV: bad column names, wrong row length, header mismatch, missing file; nan counted.
  subroutine csv_misuse(n_failed)
    integer, intent(inout) :: n_failed  !< failures so far
    type(csv_file) :: cf, other
    character(len=256) :: msg, line
    integer :: stat, unit
    real(dp) :: nan
    nan = ieee_value(nan, ieee_quiet_nan)
    msg = ''
    call csv_open(other, 'bad.csv', [character(len=4) :: 'a,b', 'c'], stat, msg)
    call expect('csv_open with a comma in a column name', csv_bad_input, stat, msg, n_failed)
    msg = ''
    call csv_open(other, 'bad.csv', [character(len=4) :: 'a', ''], stat, msg)
    call expect('csv_open with an empty column name', csv_bad_input, stat, msg, n_failed)
    msg = ''
    call csv_append_row(other, [1.0_dp], stat, msg)
    call expect('csv_append_row before csv_open', csv_bad_input, stat, msg, n_failed)
    msg = ''
    call csv_open(other, no_dir//'/h.csv', [character(len=4) :: 'a'], stat, msg)
    call expect('csv_open in a missing folder', csv_io_error, stat, msg, n_failed)
    msg = ''
    call csv_open(cf, 'h.csv', [character(len=4) :: 'a', 'b'], stat, msg)
    call expect('csv_open h.csv', 0, stat, msg, n_failed)
    call csv_append_row(cf, [1.0_dp, 2.0_dp, 3.0_dp], stat, msg)
    call expect('csv_append_row with 3 values for 2 columns', csv_bad_input, stat, msg, n_failed)
    msg = ''
    call csv_append_row(cf, [nan, 2.0_dp], stat, msg)
    call expect('csv_append_row with a NaN', 0, stat, msg, n_failed)
    call expect_true('csv_nonfinite_count = 1 after one NaN', csv_nonfinite_count(cf) == 1, &
                     n_failed)
    call csv_close(cf, stat, msg)
    open (newunit=unit, file='h.csv', status='old', action='read')
    read (unit, '(a)') line
    read (unit, '(a)') line
    close (unit)
    call expect_true('NaN written as "nan,2.0000000000000000E+000" (got "'//trim(line)//'")', &
                     line == 'nan,2.0000000000000000E+000', n_failed)
    call csv_reopen(cf, 'h.csv', [character(len=4) :: 'a', 'c'], stat, msg)
    call expect('csv_reopen with other columns', csv_bad_input, stat, msg, n_failed)
    msg = ''
    call csv_reopen(cf, 'missing.csv', [character(len=4) :: 'a', 'b'], stat, msg)
    call expect('csv_reopen of a missing file', csv_io_error, stat, msg, n_failed)
    msg = ''
    call csv_reopen(cf, 'h.csv', [character(len=4) :: 'a', 'b'], stat, msg, keep_rows=0)
    call expect('csv_reopen keep_rows=0', 0, stat, msg, n_failed)
    call expect_true('row count 0 after keep_rows=0', csv_row_count(cf) == 0, n_failed)
    call csv_close(cf, stat, msg)
  end subroutine csv_misuse

  !> HDF5: order of calls, names, sizes, meshes written twice, steps written twice.
  subroutine results_misuse(n_failed)
    integer, intent(inout) :: n_failed  !< failures so far
    type(results_file) :: rf, other
    character(len=256) :: msg
    integer :: stat
    real(dp) :: xy(2, 4), scalar(1, 4), wrong(1, 3)
    integer :: conn(4, 1)
    xy = reshape([0.0_dp, 0.0_dp, 1.0_dp, 0.0_dp, 1.0_dp, 1.0_dp, 0.0_dp, 1.0_dp], [2, 4])
    conn(:, 1) = [1, 2, 3, 4]
    scalar = 1.0_dp
    wrong = 1.0_dp
    msg = ''
    call results_begin_step(other, 1, 0.0_dp, stat, msg)
    call expect('results_begin_step before results_open', results_bad_input, stat, msg, n_failed)
    msg = ''
    call results_open(other, no_dir, stat, msg)
    call expect('results_open in a missing folder', results_io_error, stat, msg, n_failed)
    msg = ''
    call results_reopen(other, '.', stat, msg)
    call expect('results_reopen without results.h5', results_bad_input, stat, msg, n_failed)
    msg = ''
    call results_open(rf, '.', stat, msg)
    call expect('results_open .', 0, stat, msg, n_failed)
    call results_add_mesh(rf, 'a/b', xy, conn, stat, msg)
    call expect('results_add_mesh named a/b', results_bad_input, stat, msg, n_failed)
    msg = ''
    call results_add_mesh(rf, 'm', xy, conn + 1, stat, msg)
    call expect('results_add_mesh with node 5 of 4', results_bad_input, stat, msg, n_failed)
    msg = ''
    call results_add_mesh(rf, 'm', xy, conn, stat, msg, node_marker=[1, 2])
    call expect('results_add_mesh with 2 markers for 4 nodes', results_bad_input, stat, msg, &
                n_failed)
    msg = ''
    call results_add_mesh(rf, 'm', xy, conn, stat, msg)
    call expect('results_add_mesh m', 0, stat, msg, n_failed)
    call results_add_mesh(rf, 'm', xy, conn, stat, msg)
    call expect('results_add_mesh m a second time', results_bad_input, stat, msg, n_failed)
    msg = ''
    call results_node_field(rf, 'g', 'm', 'p', scalar, stat, msg)
    call expect('results_node_field outside a step', results_bad_input, stat, msg, n_failed)
    msg = ''
    call results_begin_step(rf, 3, 0.25_dp, stat, msg)
    call expect('results_begin_step 3', 0, stat, msg, n_failed)
    call results_node_field(rf, 'g', 'nomesh', 'p', scalar, stat, msg)
    call expect('results_node_field on an unknown mesh', results_bad_input, stat, msg, n_failed)
    msg = ''
    call results_node_field(rf, 'g', 'm', 'p', wrong, stat, msg)
    call expect('results_node_field with 3 values for 4 nodes', results_bad_input, stat, msg, &
                n_failed)
    msg = ''
    call results_cell_field(rf, 'g', 'm', 'p', scalar, stat, msg)
    call expect('results_cell_field with 4 values for 1 cell', results_bad_input, stat, msg, &
                n_failed)
    msg = ''
    call results_node_field(rf, 'g', 'm', 'p', scalar, stat, msg)
    call expect('results_node_field g/p', 0, stat, msg, n_failed)
    call results_node_field(rf, 'g', 'm', 'p', scalar, stat, msg)
    call expect('results_node_field g/p a second time', results_bad_input, stat, msg, n_failed)
    msg = ''
    call results_add_mesh(rf, 'm2', xy, conn, stat, msg)
    call expect('results_add_mesh m2 inside a step', 0, stat, msg, n_failed)
    call results_node_field(rf, 'g', 'm2', 'q', scalar, stat, msg)
    call expect('results_node_field of group g (on m) on mesh m2', results_bad_input, stat, &
                msg, n_failed)
    msg = ''
    call results_close(rf, stat, msg)
    call expect('results_close inside a step', results_bad_input, stat, msg, n_failed)
    msg = ''
    call results_end_step(rf, stat, msg)
    call expect('results_end_step', 0, stat, msg, n_failed)
    call results_begin_step(rf, 3, 0.5_dp, stat, msg)
    call expect('results_begin_step 3 a second time', results_bad_input, stat, msg, n_failed)
    msg = ''
    call results_begin_step(rf, -1, 0.5_dp, stat, msg)
    call expect('results_begin_step -1', results_bad_input, stat, msg, n_failed)
    msg = ''
    call results_close(rf, stat, msg)
    call expect('results_close', 0, stat, msg, n_failed)
  end subroutine results_misuse
end program output_errors
