!> Purpose: look-ups the card readers of deck_model share: cards by keyword and rank, the model's
!> parts, solids, probes and force sets by name (an error listing the names when a card names
!> none of them), and the uniqueness of NAME= among cards of one keyword.
module deck_lookup
  use model_types, only: model, name_len
  use deck_reader, only: card_error, check_params, deck, get_choice, get_name, get_text, &
       int_text, key_len, lower_case, require_no_data, value_len
  implicit none
  private
  public :: card_rank, check_params_no_data, check_unique_name, count_cards, count_char, &
       existing_solid, get_coded_choice, get_unique_name, joined_names, keyword_at_line, kw, &
       name_index, named_entry, part_index, part_names

  integer, parameter :: kw = key_len  !< length of keyword literals

contains

  !> Number of cards with a keyword.
  integer function count_cards(d, keyword) result(n)
    type(deck), intent(in)       :: d        !< the deck
    character(len=*), intent(in) :: keyword  !< upper-case keyword
    integer :: ic
    n = 0
    do ic = 1, d%ncards
       if (d%cards(ic)%keyword == keyword) n = n + 1
    end do
  end function count_cards

  !> 1 + the number of cards before ic with the same keyword as ic.
  integer function card_rank(d, ic) result(rank)
    type(deck), intent(in) :: d   !< the deck
    integer, intent(in)    :: ic  !< card index
    integer :: jc
    rank = 1
    do jc = 1, ic - 1
       if (d%cards(jc)%keyword == d%cards(ic)%keyword) rank = rank + 1
    end do
  end function card_rank

  !> Keyword of the card at a deck line ('?' if none).
  function keyword_at_line(d, line) result(keyword)
    type(deck), intent(in) :: d         !< the deck
    integer, intent(in)    :: line      !< deck line
    character(len=key_len) :: keyword   !< the card's keyword
    integer :: ic
    keyword = '?'
    do ic = 1, d%ncards
       if (d%cards(ic)%line == line) keyword = d%cards(ic)%keyword
    end do
  end function keyword_at_line

  !> Card ic takes only the parameters `params` and no data lines (an error otherwise).
  subroutine check_params_no_data(d, ic, params)
    type(deck), intent(in)       :: d          !< the deck
    integer, intent(in)          :: ic         !< card index
    character(len=*), intent(in) :: params(:)  !< the accepted parameter names, upper case
    call check_params(d, ic, params)
    call require_no_data(d, ic)
  end subroutine check_params_no_data

  !> The code of a keyword parameter: codes(k) for the k-th of `choices` (get_choice).
  subroutine get_coded_choice(d, ic, name, choices, codes, code, default_index)
    type(deck), intent(in)        :: d              !< the deck
    integer, intent(in)           :: ic             !< card index
    character(len=*), intent(in)  :: name           !< parameter name, upper case
    character(len=*), intent(in)  :: choices(:)     !< accepted values, upper case
    integer, intent(in)           :: codes(:)       !< the code of each value (model_types)
    integer, intent(out)          :: code           !< the code of the value given
    integer, intent(in), optional :: default_index  !< index into choices when absent
    integer :: k
    call get_choice(d, ic, name, choices, k, default_index)
    code = codes(k)
  end subroutine get_coded_choice

  !> NAME= of card ic (get_name, lower case unless keep_case), which no earlier card of the
  !> same keyword may use (check_unique_name).
  subroutine get_unique_name(d, ic, name, keep_case)
    type(deck), intent(in)        :: d          !< the deck
    integer, intent(in)           :: ic         !< card index
    character(len=*), intent(out) :: name       !< the name
    logical, intent(in), optional :: keep_case  !< keep the deck's letter case (output labels)
    call get_name(d, ic, 'NAME', name, name_len, keep_case)
    call check_unique_name(d, ic, name)
  end subroutine get_unique_name

  !> Fail if another card of the same keyword before ic has the same NAME=.
  subroutine check_unique_name(d, ic, name)
    type(deck), intent(in)       :: d     !< the deck
    integer, intent(in)          :: ic    !< card index
    character(len=*), intent(in) :: name  !< its name, lower case
    character(len=value_len) :: other
    integer :: jc
    do jc = 1, ic - 1
       if (d%cards(jc)%keyword /= d%cards(ic)%keyword) cycle
       call get_text(d, jc, 'NAME', other)
       if (lower_case(other) == name) call card_error(d, ic, 'NAME='//trim(name)// &
            ' is already used by the card at line '//int_text(d%cards(jc)%line))
    end do
  end subroutine check_unique_name

  !> Number of occurrences of a character in a text.
  pure integer function count_char(text, c) result(n)
    character(len=*), intent(in) :: text  !< the text
    character, intent(in)        :: c     !< the character
    integer :: i
    n = 0
    do i = 1, len_trim(text)
       if (text(i:i) == c) n = n + 1
    end do
  end function count_char

  !> Index of `name` (case-insensitive) in a list of lower-case names, 0 if it is not there.
  pure integer function name_index(names, name) result(k)
    character(len=*), intent(in) :: names(:)  !< the names, lower case
    character(len=*), intent(in) :: name      !< the name sought
    do k = 1, size(names)
       if (names(k) == lower_case(name)) return
    end do
    k = 0
  end function name_index

  !> Index of the part called `name` (case-insensitive) in m%parts, 0 if there is none.
  integer function part_index(m, name) result(k)
    type(model), intent(in)      :: m     !< the model
    character(len=*), intent(in) :: name  !< part name
    k = name_index(m%parts%name, name)
  end function part_index

  !> "a, b, c": the non-blank names of a list.
  function joined_names(names) result(list)
    character(len=*), intent(in) :: names(:)  !< the names
    character(len=:), allocatable :: list
    integer :: k
    list = ''
    do k = 1, size(names)
       if (len_trim(names(k)) == 0) cycle
       if (len(list) > 0) list = list//', '
       list = list//trim(names(k))
    end do
  end function joined_names

  !> "a, b, c": the names of the parts.
  function part_names(m) result(list)
    type(model), intent(in) :: m            !< the model
    character(len=:), allocatable :: list
    list = joined_names(m%parts%name)
  end function part_names

  !> Index in `names` of the name that parameter `param` of card ic gives; an error "PARAM=x is
  !> not <what> (<listed_as>: a, b)" listing the names if there is none.
  integer function named_entry(d, ic, param, names, what, listed_as) result(k)
    type(deck), intent(in)       :: d          !< the deck
    integer, intent(in)          :: ic         !< card index
    character(len=*), intent(in) :: param      !< parameter name, upper case (e.g. 'PART')
    character(len=*), intent(in) :: names(:)   !< the names it may give, lower case
    character(len=*), intent(in) :: what       !< what a name stands for (e.g. 'a part')
    character(len=*), intent(in) :: listed_as  !< the heading of the list (e.g. 'parts')
    character(len=name_len) :: name
    call get_name(d, ic, param, name, name_len)
    k = name_index(names, name)
    if (k == 0) call card_error(d, ic, param//'='//trim(name)//' is not '//what//' ('// &
         listed_as//': '//joined_names(names)//')')
  end function named_entry

  !> Index of the existing solid named by SOLID= of card ic; an error listing the solids if none.
  integer function existing_solid(d, ic, m) result(k)
    type(deck), intent(in)  :: d   !< the deck
    integer, intent(in)     :: ic  !< card index
    type(model), intent(in) :: m   !< the model (solids read)
    k = named_entry(d, ic, 'SOLID', m%solids%name, 'a solid', '*SOLID cards')
  end function existing_solid
end module deck_lookup
