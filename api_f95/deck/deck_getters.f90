!> Purpose: the typed getters of the deck reader: the parameters of a card (text, real, integer,
!> one of a list, YES|NO, a name) and the numbers of its data lines, each checked, with errors
!> that quote file, line and card (exit 2). A getter with a default takes it when the parameter
!> is absent; without one, the parameter is required.
module deck_getters
  use pakfsi_kinds, only: dp
  use deck_strings, only: value_len, upper_case, lower_case, int_text, is_valid_name, joined, &
       parse_real
  use deck_cards, only: deck, line_len, find_param, card_error, data_error
  implicit none
  private
  public :: check_params, has_param, get_text, get_real, get_integer, get_choice, get_yes_no, &
       get_name, data_reals, require_no_data

contains

  !> Fail on any parameter of card ic that is not in `allowed` (upper-case names).
  subroutine check_params(d, ic, allowed)
    type(deck), intent(in)       :: d           !< the deck
    integer, intent(in)          :: ic          !< card index
    character(len=*), intent(in) :: allowed(:)  !< the parameters the card accepts
    character(len=:), allocatable :: known
    integer :: k
    known = '(the card takes no parameters)'
    if (size(allowed) > 0) known = '(known: '//joined(allowed)//')'
    do k = 1, d%cards(ic)%nparams
       if (.not. any(allowed == d%cards(ic)%params(k)%name)) call card_error(d, ic, &
            'unknown parameter '//trim(d%cards(ic)%params(k)%name)//' '//known)
    end do
  end subroutine check_params

  !> True if card ic has parameter `name`.
  logical function has_param(d, ic, name)
    type(deck), intent(in)       :: d     !< the deck
    integer, intent(in)          :: ic    !< card index
    character(len=*), intent(in) :: name  !< parameter name, upper case
    has_param = find_param(d%cards(ic), name) > 0
  end function has_param

  !> Index of parameter `name` in card ic; 0 if it is absent and may be (the getter has a
  !> default); fatal if it is absent and required.
  integer function given_param(d, ic, name, optional_param, accepted) result(k)
    type(deck), intent(in)                 :: d               !< the deck
    integer, intent(in)                    :: ic              !< card index
    character(len=*), intent(in)           :: name            !< parameter name, upper case
    logical, intent(in)                    :: optional_param  !< .true.: absence is allowed
    character(len=*), intent(in), optional :: accepted        !< what the message lists as the
                                                              !< accepted values
    k = find_param(d%cards(ic), name)
    if (k > 0 .or. optional_param) return
    if (present(accepted)) then
       call card_error(d, ic, 'parameter '//name//' is required ('//accepted//')')
    else
       call card_error(d, ic, 'parameter '//name//' is required')
    end if
  end function given_param

  !> Value of parameter `name` of card ic as written; `default` if absent, an error if absent
  !> and no default is given.
  subroutine get_text(d, ic, name, value, default)
    type(deck), intent(in)                 :: d        !< the deck
    integer, intent(in)                    :: ic       !< card index
    character(len=*), intent(in)           :: name     !< parameter name, upper case
    character(len=*), intent(out)          :: value    !< the value
    character(len=*), intent(in), optional :: default  !< value when absent
    integer :: k
    k = given_param(d, ic, name, present(default))
    if (k == 0) then
       value = default
    else
       value = d%cards(ic)%params(k)%value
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
    character(len=value_len) :: text
    logical :: ok
    integer :: k
    k = given_param(d, ic, name, present(default))
    if (k == 0) then
       value = default
    else
       text = d%cards(ic)%params(k)%value
       call parse_real(text, value, ok)
       if (.not. ok) call card_error(d, ic, name//'='//trim(text)//' is not a number')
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
    k = given_param(d, ic, name, present(default))
    if (k == 0) then
       value = default
       return
    end if
    text = d%cards(ic)%params(k)%value
    ios = 1
    if (verify(trim(text), '+-0123456789') == 0) read (text, *, iostat=ios) value
    if (ios /= 0) call card_error(d, ic, name//'='//trim(text)//' is not an integer')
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
    k = given_param(d, ic, name, present(default_index), joined(choices))
    if (k == 0) then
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
    integer :: k
    call get_choice(d, ic, name, [character(len=3) :: 'YES', 'NO'], k, &
         merge(choice_yes, choice_no, default))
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
    if (d%cards(ic)%ndata > 0) call data_error(d, ic, 1, 'the card takes no data lines, '// &
         'found '''//trim(d%cards(ic)%data(1)%text)//'''')
  end subroutine require_no_data
end module deck_getters
