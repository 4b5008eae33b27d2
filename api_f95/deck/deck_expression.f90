!> Purpose: the *PARAMETER expression evaluator of the deck reader. An expression (the text
!> between the braces of "{...}") is + - * / (left-associative, * and / before + and -), unary
!> + and -, parentheses, numbers (Fortran-readable reals) and parameter names (case-insensitive;
!> their values must be numbers); it is evaluated in double precision, and division by zero or
!> a non-finite intermediate result is an error. Errors come back as ok = .false. + message
!> (the caller names file and line). No state: the parameters are passed in.
module deck_expression
  use pakfsi_kinds, only: dp
  use deck_strings, only: key_len, value_len, upper_case, parse_real, digit_chars, letter_chars, &
       name_chars
  use, intrinsic :: ieee_arithmetic, only: ieee_is_finite
  implicit none
  private
  public :: evaluate_expression, number_text, parameter_position

  character(len=*), parameter :: exponent_chars = 'eEdD'        !< exponent letters of a number
  real(dp), parameter :: largest_integer_text = 1.0e15_dp       !< integral results below it
                                                                !< are written as integers
  character(len=*), parameter :: result_format = '(es25.16e3)'  !< 17 significant digits
  integer, parameter :: level_sum = 1, level_product = 2        !< the two binary levels
  character(len=2), parameter :: level_operators(2) = ['+-', '*/']  !< their operators

  !> One deck parameter in force (a data line of a *PARAMETER card, perhaps overridden).
  type, public :: deck_parameter
     character(len=key_len) :: name = ' '         !< name as written in the deck
     character(len=value_len) :: value = ' '      !< value text in force
     integer :: line = 0                          !< deck line that defines it
     logical :: overridden = .false.              !< value given by an override (--set)
  end type deck_parameter

  !> Reading position in one brace expression, and the first error met.
  type :: expression_cursor
     character(len=:), allocatable :: text     !< the expression (inside the braces), trimmed
     integer :: pos = 1                        !< next character to read
     logical :: ok = .true.                    !< no error yet
     character(len=:), allocatable :: message  !< the first error
  end type expression_cursor

contains

  !> Value of an arithmetic expression over numbers and the parameters `params`.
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
    if (cur%ok) call parse_level(cur, params, level_sum, value)
    if (cur%ok) then
       call skip_chars(cur, ' ')
       if (cur%pos <= len(cur%text)) call set_expression_error(cur, 'unexpected "'// &
            cur%text(cur%pos:)//'"')
    end if
    ok = cur%ok
    message = cur%message
    if (.not. ok) value = 0.0_dp
  end subroutine evaluate_expression

  !> Index of parameter `name` (case-insensitive) in params, 0 if it is not there.
  pure integer function parameter_position(params, name) result(k)
    type(deck_parameter), intent(in) :: params(:)  !< the parameters
    character(len=*), intent(in)     :: name       !< parameter name
    do k = 1, size(params)
       if (upper_case(trim(params(k)%name)) == upper_case(trim(name))) return
    end do
    k = 0
  end function parameter_position

  !> One binary level: sum := product { ('+' | '-') product },
  !> product := unary { ('*' | '/') unary }.
  recursive subroutine parse_level(cur, params, level, value)
    type(expression_cursor), intent(inout) :: cur        !< reading position
    type(deck_parameter), intent(in)       :: params(:)  !< the parameters
    integer, intent(in)                    :: level      !< level_sum or level_product
    real(dp), intent(out)                  :: value      !< value of the level's terms
    real(dp) :: rhs
    character :: op
    call parse_operand(cur, params, level, value)
    do while (cur%ok)
       call skip_chars(cur, ' ')
       if (cur%pos > len(cur%text)) exit
       op = cur%text(cur%pos:cur%pos)
       if (index(level_operators(level), op) == 0) exit
       cur%pos = cur%pos + 1
       call parse_operand(cur, params, level, rhs)
       if (.not. cur%ok) exit
       call apply_operator(cur, op, rhs, value)
    end do
  end subroutine parse_level

  !> An operand of a binary level: a product in a sum, a unary term in a product.
  recursive subroutine parse_operand(cur, params, level, value)
    type(expression_cursor), intent(inout) :: cur        !< reading position
    type(deck_parameter), intent(in)       :: params(:)  !< the parameters
    integer, intent(in)                    :: level      !< level_sum or level_product
    real(dp), intent(out)                  :: value      !< value of the operand
    if (level == level_sum) then
       call parse_level(cur, params, level_product, value)
    else
       call parse_unary(cur, params, value)
    end if
  end subroutine parse_operand

  !> value := value op rhs for op one of + - * /; division by zero and a non-finite result are
  !> errors.
  subroutine apply_operator(cur, op, rhs, value)
    type(expression_cursor), intent(inout) :: cur    !< reading position (for the error)
    character, intent(in)                  :: op     !< the operator
    real(dp), intent(in)                   :: rhs    !< right operand
    real(dp), intent(inout)                :: value  !< left operand, then the result
    select case (op)
    case ('+')
       value = value + rhs
    case ('-')
       value = value - rhs
    case ('*')
       value = value * rhs
    case default
       if (rhs == 0.0_dp) then
          call set_expression_error(cur, 'division by zero')
       else
          value = value / rhs
       end if
    end select
    if (cur%ok .and. .not. ieee_is_finite(value)) call set_expression_error(cur, &
         'the result is not a finite number')
  end subroutine apply_operator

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
       call parse_level(cur, params, level_sum, value)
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
    else if (index(letter_chars, c) > 0) then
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
    k = parameter_position(params, name)
    if (k == 0) then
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
end module deck_expression
