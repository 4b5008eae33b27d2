!> Purpose: generic reader of keyword-card decks. A deck is a text file of cards
!> "*KEYWORD, PARAM=VALUE, ..." each followed by data lines up to the next card; lines starting
!> with "**" are comments, blank lines are ignored. This module knows no keyword: it stores the
!> cards with their line numbers and offers typed getters whose errors quote file, line and card
!> ("<file>:<line>: *CARD: <message>", reported through fatal_error with exit_bad_input).
!> The one card it knows is *PARAMETER (data lines "NAME = value"): read_deck collects every
!> parameter first, applies the caller's NAME=VALUE overrides (--set), then replaces each
!> "{NAME}" or "{expression}" (+ - * / and parentheses over numbers and parameter names) in every
!> other non-comment line before it is parsed; *PARAMETER cards are not in the card list.
module deck_reader
  use pakfsi_kinds, only: dp
  use error_handling, only: fatal_error, exit_bad_input
  use, intrinsic :: ieee_arithmetic, only: ieee_is_finite
  implicit none
  private
  public :: read_deck, check_params, has_param, get_real, get_integer, get_text, get_choice, &
       get_yes_no, get_name, card_check, card_error, data_error, deck_file_error, deck_line_error, &
       location_error, data_reals, require_no_data, upper_case, lower_case, int_text, &
       real_text, is_valid_name, parse_real, evaluate_expression, number_text, parameter_pairs

  integer, parameter, public :: line_len = 1024   !< longest accepted deck line [characters]
  integer, parameter, public :: key_len = 32      !< longest keyword or parameter name
  integer, parameter, public :: value_len = 256   !< longest parameter value
  integer, parameter, public :: file_len = 512    !< longest file path
  integer, parameter :: routine_len = 64          !< longest reporting-routine name
  integer, parameter :: initial_capacity = 16     !< first size of the growing card/line arrays
  character(len=*), parameter :: parameter_keyword = 'PARAMETER'  !< the card read here
  character(len=*), parameter :: name_first_chars = &
       'abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ'     !< a parameter name starts so
  character(len=*), parameter :: digit_chars = '0123456789'
  character(len=*), parameter :: name_chars = name_first_chars//digit_chars//'_'  !< then these
  character(len=*), parameter :: exponent_chars = 'eEdD'         !< exponent letters of a number
  real(dp), parameter :: largest_integer_text = 1.0e15_dp        !< integral results below it
                                                                 !< are written as integers
  character(len=*), parameter :: result_format = '(es25.16e3)'   !< 17 significant digits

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

  !> One deck parameter in force (a data line of a *PARAMETER card, perhaps overridden).
  type, public :: deck_parameter
     character(len=key_len) :: name = ' '         !< name as written in the deck
     character(len=value_len) :: value = ' '      !< value text in force
     integer :: line = 0                          !< deck line that defines it
     logical :: overridden = .false.              !< value given by an override (--set)
  end type deck_parameter

  !> A whole deck: its file name, the routine that reports its errors, its cards and parameters.
  type, public :: deck
     character(len=file_len) :: file = ' '        !< path as given by the caller
     character(len=routine_len) :: routine = ' '  !< routine named in "*ERROR in <routine>"
     integer :: ncards = 0
     type(deck_card), allocatable :: cards(:)     !< (ncards) cards in deck order, no *PARAMETER
     integer :: nparameters = 0
     type(deck_parameter), allocatable :: parameters(:)  !< (nparameters) in definition order
  end type deck

  !> Reading position in one brace expression, and the first error met.
  type :: expression_cursor
     character(len=:), allocatable :: text     !< the expression (inside the braces), trimmed
     integer :: pos = 1                        !< next character to read
     logical :: ok = .true.                    !< no error yet
     character(len=:), allocatable :: message  !< the first error
  end type expression_cursor

contains

  !> Read and tokenise the deck file `path` into `d`, parameters substituted; every syntax error
  !> is fatal (exit 2).
  subroutine read_deck(path, routine, d, overrides)
    character(len=*), intent(in) :: path     !< deck file path
    character(len=*), intent(in) :: routine  !< routine named in error messages (e.g. read_model)
    type(deck), intent(out)      :: d        !< the cards of the deck
    character(len=*), intent(in), optional :: overrides(:)  !< "NAME=VALUE" texts (--set) that
                                                            !< replace values the deck defines
    type(deck_data_line), allocatable :: lines(:)
    logical, allocatable :: parameter_line(:)
    integer :: k, nlines
    d%file = path
    d%routine = routine
    allocate (d%cards(initial_capacity), d%parameters(initial_capacity))
    call read_raw_lines(d, lines, nlines)
    call collect_parameters(d, lines(1:nlines), parameter_line)
    if (present(overrides)) then
       do k = 1, size(overrides)
          call apply_override(d, overrides(k))
       end do
    end if
    do k = 1, nlines
       if (.not. parameter_line(k)) call add_line(d, substituted_line(d, lines(k)), lines(k)%line)
    end do
  end subroutine read_deck

  !> Read every line of the deck file, tabs and carriage returns blanked, left-adjusted.
  subroutine read_raw_lines(d, lines, nlines)
    type(deck), intent(in)                         :: d         !< the deck (file, routine)
    type(deck_data_line), allocatable, intent(out) :: lines(:)  !< (>= nlines) the lines
    integer, intent(out)                           :: nlines    !< lines read
    type(deck_data_line), allocatable :: grown(:)
    character(len=line_len + 1) :: buffer
    character(len=256) :: message
    integer :: unit, ios
    if (len_trim(d%file) == 0) call fatal_error(d%routine, 'no deck file given', exit_bad_input)
    open (newunit=unit, file=trim(d%file), status='old', action='read', iostat=ios, iomsg=message)
    if (ios /= 0) call fatal_error(d%routine, trim(d%file)//': cannot open the deck file ('// &
         trim(message)//')', exit_bad_input)
    allocate (lines(initial_capacity))
    nlines = 0
    do
       read (unit, '(a)', iostat=ios) buffer
       if (ios /= 0) exit
       call clean_line(buffer)
       if (len_trim(buffer) > line_len) call fatal_error(d%routine, trim(d%file)//':'// &
            int_text(nlines + 1)//': line longer than '//int_text(line_len)//' characters', &
            exit_bad_input)
       if (nlines == size(lines)) then
          allocate (grown(2 * size(lines)))
          grown(1:nlines) = lines(1:nlines)
          call move_alloc(grown, lines)
       end if
       nlines = nlines + 1
       lines(nlines)%text = adjustl(buffer(1:line_len))
       lines(nlines)%line = nlines
    end do
    if (.not. is_iostat_end(ios)) call fatal_error(d%routine, trim(d%file)//':'// &
         int_text(nlines + 1)//': cannot read the line', exit_bad_input)
    close (unit)
  end subroutine read_raw_lines

  !> True if a left-adjusted line is a comment ("**") or blank.
  pure logical function is_comment_or_blank(text)
    character(len=*), intent(in) :: text  !< the line, left-adjusted
    is_comment_or_blank = len_trim(text) == 0
    if (.not. is_comment_or_blank .and. len(text) >= 2) is_comment_or_blank = text(1:2) == '**'
  end function is_comment_or_blank

  !> True if the keyword of a left-adjusted card line (between '*' and the first comma) is
  !> PARAMETER (case-insensitive).
  pure logical function is_parameter_card(text)
    character(len=*), intent(in) :: text  !< the line, left-adjusted, not a comment
    integer :: comma
    is_parameter_card = text(1:1) == '*'
    if (.not. is_parameter_card) return
    comma = index(text, ',')
    if (comma == 0) comma = len(text) + 1
    is_parameter_card = upper_case(trim(adjustl(text(2:comma - 1)))) == parameter_keyword
  end function is_parameter_card

  !> First pass: store the data lines of every *PARAMETER card as parameters of d and mark the
  !> card lines and their data lines (they are not parsed as cards afterwards).
  subroutine collect_parameters(d, lines, parameter_line)
    type(deck), intent(inout)         :: d                  !< the deck; parameters added
    type(deck_data_line), intent(in)  :: lines(:)           !< every line of the deck
    logical, allocatable, intent(out) :: parameter_line(:)  !< (size(lines)) a line of a
                                                            !< *PARAMETER card or its data
    logical :: inside
    integer :: k, comma
    allocate (parameter_line(size(lines)))
    parameter_line = .false.
    inside = .false.
    do k = 1, size(lines)
       if (is_comment_or_blank(lines(k)%text)) cycle
       if (lines(k)%text(1:1) == '*') then
          inside = is_parameter_card(lines(k)%text)
          parameter_line(k) = inside
          comma = index(lines(k)%text, ',')
          if (inside .and. comma > 0) then
             if (len_trim(lines(k)%text(comma + 1:)) > 0) call parameter_error(d, lines(k)%line, &
                  'the card takes no parameters (data lines NAME = value follow it)')
          end if
       else if (inside) then
          call add_parameter_definition(d, lines(k))
          parameter_line(k) = .true.
       end if
    end do
  end subroutine collect_parameters

  !> Parse one "NAME = value" data line of a *PARAMETER card into a new parameter of d.
  subroutine add_parameter_definition(d, line)
    type(deck), intent(inout)        :: d     !< the deck; one parameter added
    type(deck_data_line), intent(in) :: line  !< the data line
    type(deck_parameter), allocatable :: grown(:)
    character(len=line_len) :: name, value
    integer :: eq, k
    eq = index(line%text, '=')
    if (eq == 0) call parameter_error(d, line%line, 'expected NAME = value, found "'// &
         trim(line%text)//'"')
    name = adjustl(line%text(1:eq - 1))
    value = adjustl(line%text(eq + 1:))
    call check_parameter_name(d, line%line, name)
    if (len_trim(value) == 0) call parameter_error(d, line%line, 'parameter '//trim(name)// &
         ' has no value')
    call check_parameter_value(d, line%line, name, value)
    k = parameter_index(d, name)
    if (k > 0) call parameter_error(d, line%line, 'parameter '//trim(name)// &
         ' is defined twice (first at line '//int_text(d%parameters(k)%line)//')')
    if (d%nparameters == size(d%parameters)) then
       allocate (grown(2 * size(d%parameters)))
       grown(1:d%nparameters) = d%parameters(1:d%nparameters)
       call move_alloc(grown, d%parameters)
    end if
    d%nparameters = d%nparameters + 1
    d%parameters(d%nparameters)%name = name(1:key_len)
    d%parameters(d%nparameters)%value = value(1:value_len)
    d%parameters(d%nparameters)%line = line%line
  end subroutine add_parameter_definition

  !> Fail unless `name` is a parameter name: a letter, then letters, digits and _, at most
  !> key_len characters.
  subroutine check_parameter_name(d, line, name)
    type(deck), intent(in)       :: d     !< the deck (for the message)
    integer, intent(in)          :: line  !< deck line of the definition
    character(len=*), intent(in) :: name  !< candidate name, left-adjusted
    if (.not. is_parameter_name(name)) call parameter_error(d, line, 'bad parameter name "'// &
         trim(name)//'" (a letter, then letters, digits and _, at most '//int_text(key_len)// &
         ' characters)')
  end subroutine check_parameter_name

  !> Fail unless `value` is a parameter value: at most value_len characters, no blank inside,
  !> no brace (values are literal text).
  subroutine check_parameter_value(d, line, name, value)
    type(deck), intent(in)       :: d      !< the deck (for the message)
    integer, intent(in)          :: line   !< deck line of the definition (0: an override)
    character(len=*), intent(in) :: name   !< the parameter
    character(len=*), intent(in) :: value  !< its value, left-adjusted, not blank
    character(len=:), allocatable :: problem
    problem = ''
    if (len_trim(value) > value_len) problem = 'is longer than '//int_text(value_len)//' characters'
    if (index(trim(value), ' ') > 0) problem = 'holds a blank'
    if (scan(value, '{}') > 0) problem = 'holds a brace (values are literal text)'
    if (len(problem) == 0) return
    if (line > 0) then
       call parameter_error(d, line, 'the value of '//trim(name)//' '//problem)
    else
       call fatal_error(d%routine, trim(d%file)//': --set '//trim(name)//'='//trim(value)// &
            ': the value '//problem, exit_bad_input)
    end if
  end subroutine check_parameter_value

  !> Fail with "<file>:<line>: *PARAMETER: message".
  subroutine parameter_error(d, line, message)
    type(deck), intent(in)       :: d        !< the deck
    integer, intent(in)          :: line     !< deck line
    character(len=*), intent(in) :: message  !< what is wrong
    call location_error(d%routine, d%file, line, parameter_keyword, message)
  end subroutine parameter_error

  !> True if text (trimmed) is a parameter name: a letter, then letters, digits and _, at most
  !> key_len characters.
  pure logical function is_parameter_name(text)
    character(len=*), intent(in) :: text  !< candidate name
    is_parameter_name = len_trim(text) > 0 .and. len_trim(text) <= key_len
    if (is_parameter_name) is_parameter_name = verify(text(1:1), name_first_chars) == 0 .and. &
         verify(trim(text), name_chars) == 0
  end function is_parameter_name

  !> Index of parameter `name` (case-insensitive) among the parameters of d, 0 if undefined.
  pure integer function parameter_index(d, name) result(k)
    type(deck), intent(in)       :: d     !< the deck
    character(len=*), intent(in) :: name  !< parameter name
    do k = 1, d%nparameters
       if (upper_case(trim(d%parameters(k)%name)) == upper_case(trim(name))) return
    end do
    k = 0
  end function parameter_index

  !> Replace the value of a parameter the deck defines by the override "NAME=VALUE"; an
  !> undefined name, a malformed override or a second override of one name is fatal (exit 2).
  subroutine apply_override(d, setting)
    type(deck), intent(inout)    :: d        !< the deck; one parameter value replaced
    character(len=*), intent(in) :: setting  !< "NAME=VALUE"
    character(len=len(setting)) :: name, value
    integer :: eq, k
    eq = index(setting, '=')
    name = ' '
    value = ' '
    if (eq > 1) then
       name = adjustl(setting(1:eq - 1))
       value = adjustl(setting(eq + 1:))
    end if
    if (.not. is_parameter_name(name) .or. len_trim(value) == 0) call fatal_error(d%routine, &
         trim(d%file)//': --set '//trim(setting)//': expected NAME=VALUE', exit_bad_input)
    k = parameter_index(d, name)
    if (k == 0) call fatal_error(d%routine, trim(d%file)//': --set '//trim(name)//'='// &
         trim(value)//': the deck defines no parameter '//trim(name)//' ('// &
         defined_names(d)//')', exit_bad_input)
    if (d%parameters(k)%overridden) call fatal_error(d%routine, trim(d%file)//': --set '// &
         trim(name)//' is given twice', exit_bad_input)
    call check_parameter_value(d, 0, name, value)
    d%parameters(k)%value = value
    d%parameters(k)%overridden = .true.
  end subroutine apply_override

  !> "defined: A, B" listing the parameters of d, or "the deck defines none".
  function defined_names(d) result(text)
    type(deck), intent(in) :: d            !< the deck
    character(len=:), allocatable :: text  !< the list
    integer :: k
    if (d%nparameters == 0) then
       text = 'the deck defines none'
       return
    end if
    text = 'defined: '
    do k = 1, d%nparameters
       if (k > 1) text = text//', '
       text = text//trim(d%parameters(k)%name)
    end do
  end function defined_names

  !> The line with every "{...}" replaced by the parameter's value or the expression's value;
  !> comments and blank lines come back unchanged. Errors are fatal, naming file and line.
  function substituted_line(d, line) result(text)
    type(deck), intent(in)           :: d     !< the deck with its parameters
    type(deck_data_line), intent(in) :: line  !< the raw line, left-adjusted
    character(len=line_len) :: text           !< the line, substituted
    character(len=:), allocatable :: built, replacement, message
    integer :: i, n, open_at, close_at, next_open
    logical :: ok
    text = line%text
    if (is_comment_or_blank(line%text)) return
    n = len_trim(line%text)
    built = ''
    i = 1
    do while (i <= n)
       open_at = index(line%text(i:n), '{')
       close_at = index(line%text(i:n), '}')
       if (close_at > 0 .and. (open_at == 0 .or. close_at < open_at)) call deck_line_error(d, &
            line%line, 'unbalanced brace: "}" at column '//int_text(i + close_at - 1)// &
            ' has no "{"')
       if (open_at == 0) then
          built = built//line%text(i:n)
          exit
       end if
       open_at = i + open_at - 1
       close_at = open_at + index(line%text(open_at + 1:n), '}')
       next_open = index(line%text(open_at + 1:n), '{')
       if (close_at == open_at .or. (next_open > 0 .and. open_at + next_open < close_at)) &
            call deck_line_error(d, line%line, 'unbalanced brace: "{" at column '// &
            int_text(open_at)//' has no "}"')
       call brace_value(d, line%text(open_at + 1:close_at - 1), replacement, ok, message)
       if (.not. ok) call deck_line_error(d, line%line, line%text(open_at:close_at)//': '// &
            message)
       built = built//line%text(i:open_at - 1)//replacement
       i = close_at + 1
    end do
    if (len(built) > line_len) call deck_line_error(d, line%line, 'line longer than '// &
         int_text(line_len)//' characters after substituting the parameters')
    text = built
  end function substituted_line

  !> The text that replaces "{inside}": a parameter's value text, or an expression's value.
  subroutine brace_value(d, inside, text, ok, message)
    type(deck), intent(in)                     :: d        !< the deck with its parameters
    character(len=*), intent(in)               :: inside   !< the text between the braces
    character(len=:), allocatable, intent(out) :: text     !< what replaces the braces
    logical, intent(out)                       :: ok       !< .false. on an error
    character(len=:), allocatable, intent(out) :: message  !< the error
    real(dp) :: value
    integer :: k
    message = ''
    text = ''
    if (is_parameter_name(adjustl(inside))) then
       k = parameter_index(d, adjustl(inside))
       ok = k > 0
       if (ok) then
          text = trim(d%parameters(k)%value)
       else
          message = 'undefined parameter '//trim(adjustl(inside))//' ('//defined_names(d)//')'
       end if
       return
    end if
    call evaluate_expression(inside, d%parameters(1:d%nparameters), value, ok, message)
    if (ok) text = number_text(value)
  end subroutine brace_value

  !> Value of an arithmetic expression: + - * / (left-associative, * and / before + and -),
  !> unary + and -, parentheses, numbers (Fortran-readable reals) and parameter names (their
  !> values must be numbers). Evaluated in double precision; division by zero and non-finite
  !> intermediate results are errors.
  subroutine evaluate_expression(text, params, value, ok, message)
    character(len=*), intent(in)               :: text       !< the expression
    type(deck_parameter), intent(in)           :: params(:)  !< the parameters it may name
    real(dp), intent(out)                      :: value      !< its value (0 on an error)
    logical, intent(out)                       :: ok         !< .false. on an error
    character(len=:), allocatable, intent(out) :: message    !< the error ('' if none)
    type(expression_cursor) :: cur
    cur%text = trim(text)
    cur%message = ''
    value = 0.0_dp
    if (len_trim(text) == 0) call set_expression_error(cur, 'empty braces')
    if (cur%ok) call parse_sum(cur, params, value)
    if (cur%ok) then
       call skip_chars(cur, ' ')
       if (cur%pos <= len(cur%text)) call set_expression_error(cur, 'unexpected "'// &
            cur%text(cur%pos:)//'"')
    end if
    ok = cur%ok
    message = cur%message
    if (.not. ok) value = 0.0_dp
  end subroutine evaluate_expression

  !> sum := product { ('+' | '-') product }
  recursive subroutine parse_sum(cur, params, value)
    type(expression_cursor), intent(inout) :: cur        !< reading position
    type(deck_parameter), intent(in)       :: params(:)  !< the parameters
    real(dp), intent(out)                  :: value      !< value of the sum
    real(dp) :: rhs
    character :: op
    call parse_product(cur, params, value)
    do while (cur%ok)
       call skip_chars(cur, ' ')
       if (cur%pos > len(cur%text)) exit
       op = cur%text(cur%pos:cur%pos)
       if (op /= '+' .and. op /= '-') exit
       cur%pos = cur%pos + 1
       call parse_product(cur, params, rhs)
       if (.not. cur%ok) exit
       if (op == '+') then
          value = value + rhs
       else
          value = value - rhs
       end if
       call check_finite(cur, value)
    end do
  end subroutine parse_sum

  !> product := unary { ('*' | '/') unary }
  recursive subroutine parse_product(cur, params, value)
    type(expression_cursor), intent(inout) :: cur        !< reading position
    type(deck_parameter), intent(in)       :: params(:)  !< the parameters
    real(dp), intent(out)                  :: value      !< value of the product
    real(dp) :: rhs
    character :: op
    call parse_unary(cur, params, value)
    do while (cur%ok)
       call skip_chars(cur, ' ')
       if (cur%pos > len(cur%text)) exit
       op = cur%text(cur%pos:cur%pos)
       if (op /= '*' .and. op /= '/') exit
       cur%pos = cur%pos + 1
       call parse_unary(cur, params, rhs)
       if (.not. cur%ok) exit
       if (op == '*') then
          value = value * rhs
       else if (rhs == 0.0_dp) then
          call set_expression_error(cur, 'division by zero')
       else
          value = value / rhs
       end if
       call check_finite(cur, value)
    end do
  end subroutine parse_product

  !> unary := ('+' | '-') unary | primary
  recursive subroutine parse_unary(cur, params, value)
    type(expression_cursor), intent(inout) :: cur        !< reading position
    type(deck_parameter), intent(in)       :: params(:)  !< the parameters
    real(dp), intent(out)                  :: value      !< value of the term
    value = 0.0_dp
    call skip_chars(cur, ' ')
    if (cur%pos > len(cur%text)) then
       call set_expression_error(cur, 'a value is missing at the end')
       return
    end if
    select case (cur%text(cur%pos:cur%pos))
    case ('-')
       cur%pos = cur%pos + 1
       call parse_unary(cur, params, value)
       value = -value
    case ('+')
       cur%pos = cur%pos + 1
       call parse_unary(cur, params, value)
    case default
       call parse_primary(cur, params, value)
    end select
  end subroutine parse_unary

  !> primary := '(' sum ')' | number | name
  recursive subroutine parse_primary(cur, params, value)
    type(expression_cursor), intent(inout) :: cur        !< reading position, not at the end
    type(deck_parameter), intent(in)       :: params(:)  !< the parameters
    real(dp), intent(out)                  :: value      !< value of the primary
    character :: c
    value = 0.0_dp
    c = cur%text(cur%pos:cur%pos)
    if (c == '(') then
       cur%pos = cur%pos + 1
       call parse_sum(cur, params, value)
       if (.not. cur%ok) return
       call skip_chars(cur, ' ')
       if (cur%pos > len(cur%text)) then
          call set_expression_error(cur, 'missing ")"')
       else if (cur%text(cur%pos:cur%pos) /= ')') then
          call set_expression_error(cur, 'expected ")", found "'//cur%text(cur%pos:)//'"')
       else
          cur%pos = cur%pos + 1
       end if
    else if (index(digit_chars//'.', c) > 0) then
       call parse_number(cur, value)
    else if (index(name_first_chars, c) > 0) then
       call parse_name(cur, params, value)
    else
       call set_expression_error(cur, 'unexpected "'//cur%text(cur%pos:)//'"')
    end if
  end subroutine parse_primary

  !> A number: digits and '.', then optionally an exponent letter, a sign and digits.
  subroutine parse_number(cur, value)
    type(expression_cursor), intent(inout) :: cur    !< reading position, at the number
    real(dp), intent(out)                  :: value  !< the number
    integer :: first
    logical :: ok
    first = cur%pos
    call skip_chars(cur, digit_chars//'.')
    if (cur%pos <= len(cur%text)) then
       if (index(exponent_chars, cur%text(cur%pos:cur%pos)) > 0) then
          cur%pos = cur%pos + 1
          if (cur%pos <= len(cur%text)) then
             if (index('+-', cur%text(cur%pos:cur%pos)) > 0) cur%pos = cur%pos + 1
          end if
          call skip_chars(cur, digit_chars)
       end if
    end if
    call parse_real(cur%text(first:cur%pos - 1), value, ok)
    if (.not. ok) call set_expression_error(cur, '"'//cur%text(first:cur%pos - 1)// &
         '" is not a number')
  end subroutine parse_number

  !> A parameter name; its value text must be a number.
  subroutine parse_name(cur, params, value)
    type(expression_cursor), intent(inout) :: cur        !< reading position, at the name
    type(deck_parameter), intent(in)       :: params(:)  !< the parameters
    real(dp), intent(out)                  :: value      !< the parameter's value
    character(len=:), allocatable :: name
    integer :: first, k
    logical :: ok
    first = cur%pos
    call skip_chars(cur, name_chars)
    name = cur%text(first:cur%pos - 1)
    value = 0.0_dp
    do k = 1, size(params)
       if (upper_case(trim(params(k)%name)) == upper_case(name)) exit
    end do
    if (k > size(params)) then
       call set_expression_error(cur, 'undefined parameter '//name)
       return
    end if
    call parse_real(params(k)%value, value, ok)
    if (.not. ok) call set_expression_error(cur, 'parameter '//name//' = '// &
         trim(params(k)%value)//' is not a number')
  end subroutine parse_name

  !> Advance the cursor over any characters of `set`.
  subroutine skip_chars(cur, set)
    type(expression_cursor), intent(inout) :: cur  !< reading position
    character(len=*), intent(in)           :: set  !< the characters skipped
    do while (cur%pos <= len(cur%text))
       if (index(set, cur%text(cur%pos:cur%pos)) == 0) exit
       cur%pos = cur%pos + 1
    end do
  end subroutine skip_chars

  !> Record an error if an intermediate result is not finite (overflow).
  subroutine check_finite(cur, value)
    type(expression_cursor), intent(inout) :: cur    !< reading position
    real(dp), intent(in)                   :: value  !< the intermediate result
    if (cur%ok .and. .not. ieee_is_finite(value)) call set_expression_error(cur, &
         'the result is not a finite number')
  end subroutine check_finite

  !> Record the first error of an expression (later ones are its consequences).
  subroutine set_expression_error(cur, message)
    type(expression_cursor), intent(inout) :: cur      !< reading position
    character(len=*), intent(in)           :: message  !< what is wrong
    if (.not. cur%ok) return
    cur%ok = .false.
    cur%message = message
  end subroutine set_expression_error

  !> Deck text of an expression's value: an integer if it is integral and below 1e15 in
  !> magnitude (so that integer parameters such as CONTOUR take it), otherwise 17 significant
  !> digits.
  function number_text(x) result(text)
    real(dp), intent(in) :: x              !< the value
    character(len=:), allocatable :: text  !< its text
    integer, parameter :: i8 = selected_int_kind(18)
    character(len=32) :: buffer
    if (abs(x) < largest_integer_text .and. x == aint(x)) then
       write (buffer, '(i0)') nint(x, kind=i8)
    else
       write (buffer, result_format) x
    end if
    text = trim(adjustl(buffer))
  end function number_text

  !> The parameters of d in force as (2, n) text pairs: name as written, value text.
  subroutine parameter_pairs(d, pairs)
    type(deck), intent(in)                     :: d           !< the deck
    character(len=*), allocatable, intent(out) :: pairs(:,:)  !< (2, nparameters) pairs
    integer :: k
    allocate (pairs(2, d%nparameters))
    do k = 1, d%nparameters
       pairs(1, k) = d%parameters(k)%name
       pairs(2, k) = d%parameters(k)%value
    end do
  end subroutine parameter_pairs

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
    if (is_comment_or_blank(text)) return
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
