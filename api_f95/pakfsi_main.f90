!> Purpose: the pakfsi program: bin/pakfsi DECK --out DIR [--np N] [--set NAME=VALUE ...]
!> [--quiet] [--help].
!> Rank 0 reads the deck and runs the model; ranks > 0 serve the MUMPS calls. With --np N > 1
!> and no MPI launcher around it, the program starts itself again under mpirun with N ranks.
!> Exit codes: 0 done, 1 internal/environment failure, 2 bad input, 3 numerical failure.
program pakfsi_main
  use, intrinsic :: iso_c_binding, only: c_int32_t
  use pakfsi_kinds, only: dp
  use model_types, only: model
  use deck_model, only: read_model
  use fluid_run, only: run_fluid_model
  use solid_run, only: run_solid_model
  use run_control, only: run_options, setting_len
  use deck_reader, only: is_valid_name, int_text
  use fsi_run, only: run_fsi_model
  use quasi_static_run, only: run_quasi_static
  use run_timers, only: phase_times, wall_time
  use c_bridge, only: pk_parallel_init, pk_parallel_finalize, pk_worker_loop, pk_abort
  use error_handling, only: fatal_error, exit_bad_input, exit_ok
  use shell_commands, only: shell_quoted
  implicit none

  character(len=*), parameter :: version = '0.1'
  character(len=4096) :: deck, outdir
  integer :: nprocs_wanted, rc
  integer(c_int32_t) :: rank, nranks
  type(run_options) :: opts
  type(model) :: m
  type(phase_times) :: times
  real(dp) :: t0

  t0 = wall_time()
  call parse_command_line(deck, outdir, nprocs_wanted, opts)
  if (nprocs_wanted > 1 .and. .not. under_mpi_launcher()) then
     ! Check the deck here first, so a bad deck fails before any MPI start-up.
     call read_model(trim(deck), m, opts%settings)
     call relaunch_under_mpirun(nprocs_wanted, rc)
     call pk_abort(int(rc, c_int32_t))
  end if
  rc = pk_parallel_init(rank, nranks)
  if (rank > 0) then
     rc = pk_worker_loop()
     call pk_parallel_finalize()
     call pk_abort(int(exit_ok, c_int32_t))
  end if
  times%startup = wall_time() - t0
  t0 = wall_time()
  call read_model(trim(deck), m, opts%settings)
  times%deck = wall_time() - t0
  call run_model(m, trim(outdir), opts, times)
  call pk_parallel_finalize()
  call pk_abort(int(exit_ok, c_int32_t))

contains

  !> Run the analysis the model asks for: fluid only, solid only, or fluid-solid interaction.
  subroutine run_model(m, outdir, opts, times)
    type(model), intent(in)          :: m       !< the model
    character(len=*), intent(in)     :: outdir  !< output folder
    type(run_options), intent(in)    :: opts    !< command-line options
    type(phase_times), intent(inout) :: times   !< phase timers
    logical :: has_fluid, has_solids
    has_fluid = allocated(m%pieces)
    if (has_fluid) has_fluid = size(m%pieces) > 0
    has_solids = allocated(m%solids)
    if (has_solids) has_solids = size(m%solids) > 0
    if (m%quasi_static%active) then
       call run_quasi_static(m, outdir, opts, times)
    else if (has_fluid .and. has_solids) then
       call run_fsi_model(m, outdir, opts, times)
    else
       if (has_solids) then
          call run_solid_model(m, outdir, opts, times)
       else
          if (opts%restart .or. opts%max_steps > 0) call fatal_error('pakfsi', '--restart and '// &
               '--steps are available for solid and fluid-solid runs', exit_bad_input)
          call run_fluid_model(m, outdir, opts%quiet, times)
       end if
    end if
  end subroutine run_model

  !> Read the command line; --help prints the usage and exits 0; errors exit 2.
  subroutine parse_command_line(deck, outdir, np, opts)
    character(len=*), intent(out)  :: deck    !< the deck file
    character(len=*), intent(out)  :: outdir  !< the output folder
    integer, intent(out)           :: np      !< MPI ranks wanted
    type(run_options), intent(out) :: opts    !< the other options
    character(len=4096) :: arg
    integer :: i, ios
    deck = ' '
    outdir = ' '
    np = 1
    allocate (opts%settings(0))
    i = 1
    do while (i <= command_argument_count())
       call get_command_argument(i, arg)
       select case (trim(arg))
       case ('-h', '--help')
          call print_usage()
          call pk_abort(int(exit_ok, c_int32_t))
       case ('--version')
          write (*, '(2a)') 'pakfsi ', version
          call pk_abort(int(exit_ok, c_int32_t))
       case ('--out', '-o')
          i = i + 1
          if (i > command_argument_count()) call usage_error('--out needs a folder')
          call get_command_argument(i, outdir)
       case ('--np')
          i = i + 1
          if (i > command_argument_count()) call usage_error('--np needs a number of ranks')
          call get_command_argument(i, arg)
          read (arg, *, iostat=ios) np
          if (ios /= 0 .or. np < 1) call usage_error('--np needs a positive integer, got '//trim(arg))
       case ('--set')
          i = i + 1
          if (i > command_argument_count()) call usage_error('--set needs NAME=VALUE')
          call get_command_argument(i, arg)
          call add_setting(opts, arg)
       case ('--quiet', '-q')
          opts%quiet = .true.
       case ('--restart')
          opts%restart = .true.
       case ('--steps')
          i = i + 1
          if (i > command_argument_count()) call usage_error('--steps needs a number of steps')
          call get_command_argument(i, arg)
          read (arg, *, iostat=ios) opts%max_steps
          if (ios /= 0 .or. opts%max_steps < 1) call usage_error('--steps needs a positive '// &
               'integer, got '//trim(arg))
       case default
          if (arg(1:1) == '-') call usage_error('unknown option '//trim(arg))
          if (len_trim(deck) > 0) call usage_error('more than one deck given: '//trim(arg))
          deck = arg
       end select
       i = i + 1
    end do
    if (len_trim(deck) == 0) call usage_error('no deck given')
    if (len_trim(outdir) == 0) call usage_error('no output folder given (--out DIR)')
  end subroutine parse_command_line

  !> Append a --set NAME=VALUE text to the options after checking its form (NAME: a deck
  !> parameter name; whether the deck defines it is checked when the deck is read).
  subroutine add_setting(opts, setting)
    type(run_options), intent(inout) :: opts     !< the options; one setting appended
    character(len=*), intent(in)     :: setting  !< the argument after --set
    integer :: eq
    eq = index(setting, '=')
    if (eq <= 1) call usage_error('--set needs NAME=VALUE, got '//trim(setting))
    if (.not. is_valid_name(adjustl(setting(1:eq - 1))) .or. len_trim(setting(eq + 1:)) == 0) &
         call usage_error('--set needs NAME=VALUE, got '//trim(setting))
    if (len_trim(setting) > setting_len) call usage_error('--set '//setting(1:eq - 1)// &
         ': longer than '//int_text(setting_len)//' characters')
    opts%settings = [character(len=setting_len) :: opts%settings, setting]
  end subroutine add_setting

  !> Print the usage text.
  subroutine print_usage()
    write (*, '(a)') 'usage: pakfsi DECK --out DIR [--np N] [--set NAME=VALUE ...] [--quiet]', &
         '              [--restart] [--steps K]', &
         '', &
         'Runs the model of the input deck DECK (format: docs/deck.md) and writes into DIR:', &
         '  summary.json   results of the run, sizes, solver facts, timings', &
         '  history.csv    one row per time step (forces, probes, flow rates, ...)', &
         '  results.h5 + results.xdmf   fields per output step (open the .xdmf in ParaView)', &
         '  mesh/          the mesh files of the last remesh (pslg, tri, quad) and mesh.log', &
         '', &
         'options:', &
         '  --out DIR   output folder (created if missing)', &
         '  --np N      solve with MUMPS on N MPI ranks (relaunches itself under mpirun)', &
         '  --set NAME=VALUE   replace the value of deck parameter NAME (a *PARAMETER card of', &
         '              the deck must define it); repeatable. Parameters are used in the deck', &
         '              as {NAME} or {expression}, e.g. {D_CELL/2} (docs/deck.md)', &
         '  --quiet     no progress lines on stderr', &
         '  --restart   continue a run in DIR from its last checkpoint (DIR/checkpoint.bin,', &
         '              written at every output step; solid and FSI runs)', &
         '  --steps K   run at most K steps, write a checkpoint and stop (for a step loop', &
         '              driven from outside, scripts/run_steps.sh; solid and FSI runs)', &
         '  --version   print the version', &
         '', &
         'exit codes: 0 done, 1 internal or environment failure, 2 bad input (deck, geometry,', &
         '            command line), 3 numerical failure (Newton, inverted element)'
  end subroutine print_usage

  !> Report a command-line error and exit 2.
  subroutine usage_error(what)
    character(len=*), intent(in) :: what  !< the problem
    call fatal_error('pakfsi', trim(what)//' (see pakfsi --help)', exit_bad_input)
  end subroutine usage_error

  !> True when an MPI launcher started this process (Open MPI sets OMPI_COMM_WORLD_SIZE).
  logical function under_mpi_launcher()
    integer :: length, status
    call get_environment_variable('OMPI_COMM_WORLD_SIZE', length=length, status=status)
    under_mpi_launcher = status == 0
  end function under_mpi_launcher

  !> Start this program again with the same arguments under mpirun with np ranks (one BLAS
  !> thread per rank, so ranks x threads stay within the cores); rc is its exit code.
  subroutine relaunch_under_mpirun(np, rc)
    integer, intent(in)  :: np  !< ranks
    integer, intent(out) :: rc  !< exit code of the MPI run
    character(len=:), allocatable :: cmd
    character(len=4096) :: arg
    character(len=16) :: nps
    integer :: i, cstat
    write (nps, '(i0)') np
    call get_command_argument(0, arg)
    ! yield_when_idle: the worker ranks wait for rank 0 without spinning on a core.
    cmd = 'mpirun --allow-run-as-root --oversubscribe --mca mpi_yield_when_idle 1 -np '// &
         trim(nps)//' -x OPENBLAS_NUM_THREADS=1 '//shell_quoted(trim(arg))
    i = 1
    do while (i <= command_argument_count())
       call get_command_argument(i, arg)
       if (trim(arg) == '--np') then
          i = i + 2
          cycle
       end if
       cmd = cmd//' '//shell_quoted(trim(arg))
       i = i + 1
    end do
    call execute_command_line(cmd, exitstat=rc, cmdstat=cstat)
    if (cstat /= 0) call fatal_error('pakfsi', 'cannot run mpirun', 1)
  end subroutine relaunch_under_mpirun

end program pakfsi_main
