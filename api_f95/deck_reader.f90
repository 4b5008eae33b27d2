!> Purpose: generic reader of keyword-card decks. A deck is a text file of cards
!> "*KEYWORD, PARAM=VALUE, ..." each followed by data lines up to the next card; lines starting
!> with "**" are comments, blank lines are ignored. This module knows no keyword: it stores the
!> cards with their line numbers and offers typed getters whose errors quote file, line and card
!> ("<file>:<line>: *CARD: <message>", reported through fatal_error with exit_bad_input).
module deck_reader
  use pakfsi_kinds, only: dp
  use error_handling, only: fatal_error, exit_bad_input
  use, intrinsic :: ieee_arithmetic, only: ieee_is_finite
  implicit none
  private
  public :: read_deck, check_params, has_param, get_real, get_integer, get_text, get_choice, &
       get_yes_no, get_name, card_check, card_error, data_error, deck_file_error, deck_line_error, &
       location_error, data_reals, require_no_data, upper_case, lower_case, int_text, &
       real_text, is_valid_name

  integer, parameter, public :: line_len = 1024   !< longest accepted deck line [characters]
  integer, parameter, public :: key_len = 32      !< longest keyword or parameter name
  integer, parameter, public :: value_len = 256   !< longest parameter value
  integer, parameter, public :: file_len = 512    !< longest file path
  integer, parameter :: routine_len = 64          !< longest reporting-routine name
  integer, parameter :: initial_capacity = 16     !< first size of the growing card/line arrays

  !> One PARAM=VALUE pair of a card.
  type, public :: deck_param
     character(len=key_len) :: name = ' '         !< parameter name, upper case
     character(len=value_len) :: value = ' '      !< value as written (blanks trimmed)
  end type deck_param

  !> One data line of a card, as written.
  type, public :: deck_data_line
     character(len=line_len) :: text = ' '        !< the line, tabs turned into blanks
     integer :: line = 0                          !< line number in the deck file
  end type deck_data_line

  !> One keyword card with its parameters and data lines.
  type, public :: deck_card
     character(len=key_len) :: keyword = ' '      !< keyword without '*', upper case
     integer :: line = 0                          !< line number of the card
     integer :: nparams = 0
     type(deck_param), allocatable :: params(:)   !< (nparams) parameters in card order
     integer :: ndata = 0
     type(deck_data_line), allocatable :: data(:) !< (ndata) data lines in deck order
  end type deck_card

  !> A whole deck: its file name, the routine that reports its errors, and its cards.
  type, public :: deck
     character(len=file_len) :: file = ' '        !< path as given by the caller
     character(len=routine_len) :: routine = ' '  !< routine named in "*ERROR in <routine>"
     integer :: ncards = 0
     type(deck_card), allocatable :: cards(:)     !< (ncards) cards in deck order
  end type deck

contains

  !> Read and tokenise the deck file `path` into `d`; every syntax error is fatal (exit 2).
  subroutine read_deck(path, routine, d)
    character(len=*), intent(in) :: path     !< deck file path
    character(len=*), intent(in) :: routine  !< routine named in error messages (e.g. read_model)
    type(deck), intent(out)      :: d        !< the cards of the deck
    character(len=line_len + 1) :: buffer
    character(len=256) :: message
    integer :: unit, ios, lineno
    d%file = path
    d%routine = routine
    allocate (d%cards(initial_capacity))
    if (len_trim(path) == 0) call fatal_error(routine, 'no deck file given', exit_bad_input)
    open (newunit=unit, file=path, status='old', action='read', iostat=ios, iomsg=message)
    if (ios /= 0) call fatal_error(routine, trim(path)//': cannot open the deck file ('// &
         trim(message)//')', exit_bad_input)
    lineno = 0
    do
       read (unit, '(a)', iostat=ios) buffer
       if (ios /= 0) exit
       lineno = lineno + 1
       call clean_line(buffer)
       if (len_trim(buffer) > line_len) call fatal_error(routine, trim(path)//':'// &
            int_text(lineno)//': line longer than '//int_text(line_len)//' characters', &
            exit_bad_input)
       call add_line(d, adjustl(buffer(1:line_len)), lineno)
    end do
    if (.not. is_iostat_end(ios)) call fatal_error(routine, trim(path)//':'// &
         int_text(lineno + 1)//': cannot read the line', exit_bad_input)
    close (unit)
  end subroutine read_deck

  !> Turn tabs and carriage returns of a raw line into blanks.
  subroutine clean_line(text)
    character(len=*), intent(inout) :: text  !< the line, changed in place
    integer, parameter :: tab = 9, carriage_return = 13
    integer :: i
    do i = 1, len_trim(text)
       if (iachar(text(i:i)) == tab .or. iachar(text(i:i)) == carriage_return) text(i:i) = ' '
    end do
  end subroutine clean_line

  !> Classify one left-adjusted deck line (blank, comment, card, data) and store it.
  subroutine add_line(d, text, lineno)
    type(deck), intent(inout)    :: d       !< the deck being read
    character(len=*), intent(in) :: text    !< the line, left-adjusted
    integer, intent(in)          :: lineno  !< its line number
    if (len_trim(text) == 0) return
    if (len(text) >= 2) then
       if (text(1:2) == '**') return
    end if
    if (text(1:1) == '*') then
       call add_card(d, text(2:), lineno)
    else
       if (d%ncards == 0) call fatal_error(d%routine, trim(d%file)//':'//int_text(lineno)// &
            ': data line before the first keyword card: '//trim(text), exit_bad_input)
       call add_data_line(d%cards(d%ncards), text, lineno)
    end if
  end subroutine add_line

  !> Parse "KEYWORD, P=V, ..." (the text after '*') into a new card of d.
  subroutine add_card(d, text, lineno)
    type(deck), intent(inout)    :: d       !< the deck being read
    character(len=*), intent(in) :: text    !< the card line without its leading '*'
    integer, intent(in)          :: lineno  !< its line number
    type(deck_card), allocatable :: grown(:)
    character(len=len(text)) :: field
    integer :: start, comma
    if (d%ncards == size(d%cards)) then
       allocate (grown(2 * size(d%cards)))
       grown(1:d%ncards) = d%cards(1:d%ncards)
       call move_alloc(grown, d%cards)
    end if
    d%ncards = d%ncards + 1
    associate (c => d%cards(d%ncards))
      c%line = lineno
      allocate (c%params(initial_capacity), c%data(initial_capacity))
      start = 1
      comma = index(text, ',')
      if (comma == 0) comma = len(text) + 1
      field = adjustl(text(1:comma - 1))
      if (len_trim(field) == 0 .or. len_trim(field) > key_len .or. &
           .not. is_valid_name(field)) call fatal_error(d%routine, trim(d%file)//':'// &
           int_text(lineno)//': bad keyword card *'//trim(text)// &
           ' (expected *KEYWORD, PARAM=VALUE, ...)', exit_bad_input)
      c%keyword = upper_case(field)
      start = comma + 1
      do while (start <= len(text))
         comma = index(text(start:), ',')
         if (comma == 0) then
            comma = len(text) + 1
         else
            comma = start + comma - 1
         end if
         field = adjustl(text(start:comma - 1))
         if (len_trim(field) > 0) call add_param(d%file, d%routine, c, field)
         start = comma + 1
      end do
    end associate
  end subroutine add_card

  !> Parse one "PARAM = VALUE" field and append it to card c.
  subroutine add_param(file, routine, c, field)
    character(len=*), intent(in)   :: file     !< deck file (for messages)
    character(len=*), intent(in)   :: routine  !< reporting routine (for messages)
    type(deck_card), intent(inout) :: c      !< the card being read
    character(len=*), intent(in)   :: field  !< the field, left-adjusted, not blank
    type(deck_param), allocatable :: grown(:)
    character(len=len(field)) :: name, value
    integer :: eq
    eq = index(field, '=')
    if (eq == 0) call card_error_raw(routine, file, c, 'expected PARAM=VALUE, found '''//trim(field)//'''')
    name = adjustl(field(1:eq - 1))
    value = adjustl(field(eq + 1:))
    if (len_trim(name) == 0 .or. len_trim(name) > key_len .or. .not. is_valid_name(name)) &
         call card_error_raw(routine, file, c, 'bad parameter name in '''//trim(field)//'''')
    name = upper_case(name)
    if (len_trim(value) == 0) call card_error_raw(routine, file, c, 'parameter '//trim(name)//' has no value')
    if (len_trim(value) > value_len) call card_error_raw(routine, file, c, 'value of '//trim(name)// &
         ' is longer than '//int_text(value_len)//' characters')
    if (find_param(c, name) > 0) call card_error_raw(routine, file, c, 'parameter '//trim(name)// &
         ' is given twice')
    if (c%nparams == size(c%params)) then
       allocate (grown(2 * size(c%params)))
       grown(1:c%nparams) = c%params(1:c%nparams)
       call move_alloc(grown, c%params)
    end if
    c%nparams = c%nparams + 1
    c%params(c%nparams)%name = name
    c%params(c%nparams)%value = value
  end subroutine add_param

  !> Append a data line to card c.
  subroutine add_data_line(c, text, lineno)
    type(deck_card), intent(inout) :: c       !< the card the line belongs to
    character(len=*), intent(in)   :: text    !< the line
    integer, intent(in)            :: lineno  !< its line number
    type(deck_data_line), allocatable :: grown(:)
    if (c%ndata == size(c%data)) then
       allocate (grown(2 * size(c%data)))
       grown(1:c%ndata) = c%data(1:c%ndata)
       call move_alloc(grown, c%data)
    end if
    c%ndata = c%ndata + 1
    c%data(c%ndata)%text = text
    c%data(c%ndata)%line = lineno
  end subroutine add_data_line

  !> Index of parameter `name` (upper case) in card c, 0 if absent.
  pure integer function find_param(c, name) result(k)
    type(deck_card), intent(in)  :: c     !< the card
    character(len=*), intent(in) :: name  !< parameter name, upper case
    do k = 1, c%nparams
       if (c%params(k)%name == name) return
    end do
    k = 0
  end function find_param

  !> Fail on any parameter of card ic that is not in `allowed` (upper-case names).
  subroutine check_params(d, ic, allowed)
    type(deck), intent(in)       :: d           !< the deck
    integer, intent(in)          :: ic          !< card index
    character(len=*), intent(in) :: allowed(:)  !< the parameters the card accepts
    integer :: k
    do k = 1, d%cards(ic)%nparams
       if (.not. any(allowed == d%cards(ic)%params(k)%name)) then
          if (size(allowed) == 0) then
             call card_error(d, ic, 'unknown parameter '//trim(d%cards(ic)%params(k)%name)// &
                  ' (the card takes no parameters)')
          else
             call card_error(d, ic, 'unknown parameter '//trim(d%cards(ic)%params(k)%name)// &
                  ' (known: '//joined(allowed)//')')
          end if
       end if
    end do
  end subroutine check_params

  !> True if card ic has parameter `name`.
  logical function has_param(d, ic, name)
    type(deck), intent(in)       :: d     !< the deck
    integer, intent(in)          :: ic    !< card index
    character(len=*), intent(in) :: name  !< parameter name, upper case
    has_param = find_param(d%cards(ic), name) > 0
  end function has_param

  !> Value of parameter `name` of card ic as written; `default` if absent, an error if absent
  !> and no default is given.
  subroutine get_text(d, ic, name, value, default)
    type(deck), intent(in)                 :: d        !< the deck
    integer, intent(in)                    :: ic       !< card index
    character(len=*), intent(in)           :: name     !< parameter name, upper case
    character(len=*), intent(out)          :: value    !< the value
    character(len=*), intent(in), optional :: default  !< value when absent
    integer :: k
    k = find_param(d%cards(ic), name)
    if (k > 0) then
       value = d%cards(ic)%params(k)%value
    else if (present(default)) then
       value = default
    else
       call card_error(d, ic, 'parameter '//name//' is required')
    end if
  end subroutine get_text

  !> Real value of parameter `name` of card ic (any Fortran-readable real), times `scale`.
  subroutine get_real(d, ic, name, value, default, scale)
    type(deck), intent(in)         :: d        !< the deck
    integer, intent(in)            :: ic       !< card index
    character(len=*), intent(in)   :: name     !< parameter name, upper case
    real(dp), intent(out)          :: value    !< the value times scale [SI]
    real(dp), intent(in), optional :: default  !< value when absent [deck units]
    real(dp), intent(in), optional :: scale    !< unit conversion factor to SI (default 1)
    logical :: ok
    integer :: k
    k = find_param(d%cards(ic), name)
    if (k > 0) then
       call parse_real(d%cards(ic)%params(k)%value, value, ok)
       if (.not. ok) call card_error(d, ic, name//'='//trim(d%cards(ic)%params(k)%value)// &
            ' is not a number')
    else if (present(default)) then
       value = default
    else
       call card_error(d, ic, 'parameter '//name//' is required')
    end if
    if (present(scale)) value = value * scale
  end subroutine get_real

  !> Integer value of parameter `name` of card ic.
  subroutine get_integer(d, ic, name, value, default)
    type(deck), intent(in)        :: d        !< the deck
    integer, intent(in)           :: ic       !< card index
    character(len=*), intent(in)  :: name     !< parameter name, upper case
    integer, intent(out)          :: value    !< the value
    integer, intent(in), optional :: default  !< value when absent
    character(len=value_len) :: text
    integer :: k, ios
    k = find_param(d%cards(ic), name)
    if (k > 0) then
       text = d%cards(ic)%params(k)%value
       ios = 1
       if (verify(trim(text), '+-0123456789') == 0) read (text, *, iostat=ios) value
       if (ios /= 0) call card_error(d, ic, name//'='//trim(text)//' is not an integer')
    else if (present(default)) then
       value = default
    else
       call card_error(d, ic, 'parameter '//name//' is required')
    end if
  end subroutine get_integer

  !> Index in `choices` of the value of parameter `name` (case-insensitive); default_index
  !> when absent.
  subroutine get_choice(d, ic, name, choices, index_chosen, default_index)
    type(deck), intent(in)        :: d              !< the deck
    integer, intent(in)           :: ic             !< card index
    character(len=*), intent(in)  :: name           !< parameter name, upper case
    character(len=*), intent(in)  :: choices(:)     !< accepted values, upper case
    integer, intent(out)          :: index_chosen   !< index into choices
    integer, intent(in), optional :: default_index  !< index when absent
    integer :: k
    k = find_param(d%cards(ic), name)
    if (k == 0) then
       if (.not. present(default_index)) call card_error(d, ic, 'parameter '//name// &
            ' is required ('//joined(choices)//')')
       index_chosen = default_index
       return
    end if
    do index_chosen = 1, size(choices)
       if (upper_case(d%cards(ic)%params(k)%value) == choices(index_chosen)) return
    end do
    call card_error(d, ic, name//'='//trim(d%cards(ic)%params(k)%value)//' is not one of '// &
         joined(choices))
  end subroutine get_choice

  !> Logical value of a YES|NO parameter.
  subroutine get_yes_no(d, ic, name, value, default)
    type(deck), intent(in)       :: d        !< the deck
    integer, intent(in)          :: ic       !< card index
    character(len=*), intent(in) :: name     !< parameter name, upper case
    logical, intent(out)         :: value    !< .true. for YES
    logical, intent(in)          :: default  !< value when absent
    integer, parameter :: choice_yes = 1, choice_no = 2
    integer :: k, default_index
    default_index = choice_no
    if (default) default_index = choice_yes
    call get_choice(d, ic, name, [character(len=3) :: 'YES', 'NO'], k, default_index)
    value = k == choice_yes
  end subroutine get_yes_no

  !> A required name parameter (letters, digits, _; at most max_len characters), lower case.
  subroutine get_name(d, ic, name, value, max_len, keep_case)
    type(deck), intent(in)        :: d        !< the deck
    integer, intent(in)           :: ic       !< card index
    character(len=*), intent(in)  :: name     !< parameter name, upper case
    character(len=*), intent(out) :: value    !< the name, lower case (as written with keep_case)
    integer, intent(in)           :: max_len  !< longest accepted name
    logical, intent(in), optional :: keep_case  !< keep the deck's letter case (output labels)
    character(len=value_len) :: text
    call get_text(d, ic, name, text)
    if (.not. is_valid_name(text) .or. len_trim(text) > min(max_len, len(value))) &
         call card_error(d, ic, name//'='//trim(text)//' is not a valid name (letters, '// &
         'digits and _ only, at most '//int_text(min(max_len, len(value)))//' characters)')
    value = lower_case(text)
    if (present(keep_case)) then
       if (keep_case) value = text
    end if
  end subroutine get_name

  !> The reals of data line il of card ic (comma- and/or blank-separated), each times scale.
  subroutine data_reals(d, ic, il, values, scale)
    type(deck), intent(in)             :: d          !< the deck
    integer, intent(in)                :: ic         !< card index
    integer, intent(in)                :: il         !< data-line index within the card
    real(dp), allocatable, intent(out) :: values(:)  !< the numbers times scale [SI]
    real(dp), intent(in), optional     :: scale      !< unit conversion factor (default 1)
    character(len=line_len) :: text
    real(dp) :: buffer(line_len)
    integer :: i, n, first
    logical :: ok
    text = d%cards(ic)%data(il)%text
    do i = 1, len_trim(text)
       if (text(i:i) == ',') text(i:i) = ' '
    end do
    n = 0
    i = 1
    do while (i <= len_trim(text))
       if (text(i:i) == ' ') then
          i = i + 1
          cycle
       end if
       first = i
       do while (i < len(text))
          if (text(i + 1:i + 1) == ' ') exit
          i = i + 1
       end do
       n = n + 1
       call parse_real(text(first:i), buffer(n), ok)
       if (.not. ok) call data_error(d, ic, il, ''''//text(first:i)//''' is not a number')
       i = i + 1
    end do
    allocate (values(n))
    values = buffer(1:n)
    if (present(scale)) values = values * scale
  end subroutine data_reals

  !> Fail if card ic has data lines.
  subroutine require_no_data(d, ic)
    type(deck), intent(in) :: d   !< the deck
    integer, intent(in)    :: ic  !< card index
    if (d%cards(ic)%ndata > 0) call data_error(d, ic, 1, 'the card takes no data lines, found '''// &
         trim(d%cards(ic)%data(1)%text)//'''')
  end subroutine require_no_data

  !> Parse a real number: Fortran-readable (1e-3, 1.5D0, 2), finite; ok = .false. otherwise.
  subroutine parse_real(text, value, ok)
    character(len=*), intent(in) :: text   !< the token
    real(dp), intent(out)        :: value  !< its value
    logical, intent(out)         :: ok     !< .true. if it parsed
    integer :: ios
    value = 0.0_dp
    ok = len_trim(text) > 0 .and. verify(trim(text), '+-.0123456789eEdD') == 0 .and. &
         scan(trim(text), '0123456789') > 0
    if (.not. ok) return
    read (text, *, iostat=ios) value
    ok = ios == 0
    if (ok) ok = ieee_is_finite(value)
  end subroutine parse_real

  !> If `condition` is false, fail with "<file>:<line>: *CARD: message" for card ic.
  subroutine card_check(d, ic, condition, message)
    type(deck), intent(in)       :: d          !< the deck
    integer, intent(in)          :: ic         !< card index
    logical, intent(in)          :: condition  !< what must hold
    character(len=*), intent(in) :: message    !< what was expected / found
    if (.not. condition) call card_error(d, ic, message)
  end subroutine card_check

  !> Fail with "<file>:<line>: *CARD: message" for card ic.
  subroutine card_error(d, ic, message)
    type(deck), intent(in)       :: d        !< the deck
    integer, intent(in)          :: ic       !< card index
    character(len=*), intent(in) :: message  !< what was expected / found
    call card_error_raw(d%routine, d%file, d%cards(ic), message)
  end subroutine card_error

  !> Fail with "<file>:<line>: *CARD: message" for card c.
  subroutine card_error_raw(routine, file, c, message)
    character(len=*), intent(in) :: routine  !< reporting routine
    character(len=*), intent(in) :: file     !< deck file
    type(deck_card), intent(in)  :: c        !< the card
    character(len=*), intent(in) :: message  !< what was expected / found
    call location_error(routine, file, c%line, c%keyword, message)
  end subroutine card_error_raw

  !> Fail with "<file>:<line>: *CARD: message" naming data line il of card ic.
  subroutine data_error(d, ic, il, message)
    type(deck), intent(in)       :: d        !< the deck
    integer, intent(in)          :: ic       !< card index
    integer, intent(in)          :: il       !< data-line index within the card
    character(len=*), intent(in) :: message  !< what was expected / found
    call location_error(d%routine, d%file, d%cards(ic)%data(il)%line, d%cards(ic)%keyword, &
         'data line: '//message)
  end subroutine data_error

  !> Fail with "<file>: message" (an error of the deck as a whole).
  subroutine deck_file_error(d, message)
    type(deck), intent(in)       :: d        !< the deck
    character(len=*), intent(in) :: message  !< what is wrong
    call fatal_error(d%routine, trim(d%file)//': '//message, exit_bad_input)
  end subroutine deck_file_error

  !> Fail with "<file>:<line>: message" (an error of a line, not of a known card).
  subroutine deck_line_error(d, line, message)
    type(deck), intent(in)       :: d        !< the deck
    integer, intent(in)          :: line     !< deck line
    character(len=*), intent(in) :: message  !< what is wrong
    call fatal_error(d%routine, trim(d%file)//':'//int_text(line)//': '//message, exit_bad_input)
  end subroutine deck_line_error

  !> Fail (exit 2) with "*ERROR in routine: <file>:<line>: *KEYWORD: message".
  subroutine location_error(routine, file, line, keyword, message)
    character(len=*), intent(in) :: routine  !< reporting routine
    character(len=*), intent(in) :: file     !< deck file
    integer, intent(in)          :: line     !< deck line
    character(len=*), intent(in) :: keyword  !< card keyword without '*'
    character(len=*), intent(in) :: message  !< what was expected / found
    call fatal_error(routine, trim(file)//':'//int_text(line)//': *'//trim(keyword)//': '// &
         message, exit_bad_input)
  end subroutine location_error

  !> True if text (trimmed) is made of letters, digits and _ only and is not blank.
  pure logical function is_valid_name(text)
    character(len=*), intent(in) :: text  !< candidate name
    is_valid_name = len_trim(text) > 0 .and. verify(trim(text), &
         'abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_') == 0
  end function is_valid_name

  !> The words of a list joined with ", ".
  pure function joined(words) result(text)
    character(len=*), intent(in) :: words(:)  !< the words
    character(len=:), allocatable :: text     !< "w1, w2, ..."
    integer :: i
    text = ''
    do i = 1, size(words)
       if (i > 1) text = text//', '
       text = text//trim(words(i))
    end do
  end function joined

  !> Upper-case copy of an ASCII text.
  pure function upper_case(text) result(up)
    character(len=*), intent(in) :: text  !< the text
    character(len=len(text)) :: up        !< its upper-case copy
    integer, parameter :: shift = iachar('A') - iachar('a')
    integer :: i
    up = text
    do i = 1, len(text)
       if (text(i:i) >= 'a' .and. text(i:i) <= 'z') up(i:i) = achar(iachar(text(i:i)) + shift)
    end do
  end function upper_case

  !> Lower-case copy of an ASCII text.
  pure function lower_case(text) result(low)
    character(len=*), intent(in) :: text  !< the text
    character(len=len(text)) :: low       !< its lower-case copy
    integer, parameter :: shift = iachar('a') - iachar('A')
    integer :: i
    low = text
    do i = 1, len(text)
       if (text(i:i) >= 'A' .and. text(i:i) <= 'Z') low(i:i) = achar(iachar(text(i:i)) + shift)
    end do
  end function lower_case

  !> Decimal text of an integer, without blanks.
  pure function int_text(i) result(text)
    integer, intent(in) :: i               !< the integer
    character(len=:), allocatable :: text  !< its decimal text
    character(len=24) :: buffer
    write (buffer, '(i0)') i
    text = trim(buffer)
  end function int_text

  !> Short text of a real (7 significant digits), without blanks.
  pure function real_text(x) result(text)
    real(dp), intent(in) :: x              !< the number
    character(len=:), allocatable :: text  !< its text
    character(len=32) :: buffer
    write (buffer, '(1pg0.7)') x
    text = trim(adjustl(buffer))
  end function real_text
end module deck_reader
