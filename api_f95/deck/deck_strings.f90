!> Purpose: the text helpers of the deck reader: letter case, names, numbers read from and
!> written to text. Pure functions and one parser, no state; other layers (the program's command
!> line, the output writers) use them too.
module deck_strings
  use pakfsi_kinds, only: dp
  use, intrinsic :: ieee_arithmetic, only: ieee_is_finite
  implicit none
  private
  public :: upper_case, lower_case, int_text, real_text, is_valid_name, is_parameter_name, &
       joined, parse_real

  integer, parameter, public :: key_len = 32      !< longest keyword or parameter name
  integer, parameter, public :: value_len = 256   !< longest parameter value
  character(len=*), parameter, public :: letter_chars = &
       'abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ'    !< a parameter name starts so
  character(len=*), parameter, public :: digit_chars = '0123456789'
  character(len=*), parameter, public :: name_chars = letter_chars//digit_chars//'_'  !< names
  character(len=*), parameter :: number_chars = '+-.'//digit_chars//'eEdD'  !< of a real's text

contains

  !> True if text (trimmed) is made of letters, digits and _ only and is not blank.
  pure logical function is_valid_name(text)
    character(len=*), intent(in) :: text  !< candidate name
    is_valid_name = len_trim(text) > 0 .and. verify(trim(text), name_chars) == 0
  end function is_valid_name

  !> True if text (trimmed) is a parameter name: a letter, then letters, digits and _, at most
  !> key_len characters.
  pure logical function is_parameter_name(text)
    character(len=*), intent(in) :: text  !< candidate name
    is_parameter_name = is_valid_name(text) .and. len_trim(text) <= key_len
    if (is_parameter_name) is_parameter_name = verify(text(1:1), letter_chars) == 0
  end function is_parameter_name

  !> Parse a real number: Fortran-readable (1e-3, 1.5D0, 2), finite; ok = .false. otherwise.
  subroutine parse_real(text, value, ok)
    character(len=*), intent(in) :: text   !< the token
    real(dp), intent(out)        :: value  !< its value
    logical, intent(out)         :: ok     !< .true. if it parsed
    integer :: ios
    value = 0.0_dp
    ok = len_trim(text) > 0 .and. verify(trim(text), number_chars) == 0 .and. &
         scan(trim(text), digit_chars) > 0
    if (.not. ok) return
    read (text, *, iostat=ios) value
    ok = ios == 0
    if (ok) ok = ieee_is_finite(value)
  end subroutine parse_real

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
    up = case_shifted(text, 'a', iachar('A') - iachar('a'))
  end function upper_case

  !> Lower-case copy of an ASCII text.
  pure function lower_case(text) result(low)
    character(len=*), intent(in) :: text  !< the text
    character(len=len(text)) :: low       !< its lower-case copy
    low = case_shifted(text, 'A', iachar('a') - iachar('A'))
  end function lower_case

  !> Copy of an ASCII text with the 26 letters from `first` on moved by `shift` code points.
  pure function case_shifted(text, first, shift) result(out)
    character(len=*), intent(in) :: text   !< the text
    character, intent(in)        :: first  !< 'a' or 'A': the letters that change
    integer, intent(in)          :: shift  !< code-point distance to the other case
    character(len=len(text)) :: out        !< the changed copy
    integer, parameter :: letters = 26
    integer :: i, offset
    out = text
    do i = 1, len(text)
       offset = iachar(text(i:i)) - iachar(first)
       if (offset >= 0 .and. offset < letters) out(i:i) = achar(iachar(text(i:i)) + shift)
    end do
  end function case_shifted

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
end module deck_strings
