!> Purpose: the cards of a deck that ask for derived outputs of the fluid: *PROBE (a point),
!> *FORCE (a union of parts), *COEFFICIENTS (drag and lift of a force set) and *PRESSURE_DROP
!> (between two probes).
module deck_outputs
  use pakfsi_kinds, only: dp
  use model_types, only: model
  use deck_reader, only: card_check, card_error, deck, get_real, get_text, value_len
  use deck_unit_conversion, only: deck_units
  use deck_lookup, only: card_rank, check_params_no_data, count_char, get_unique_name, kw, &
       named_entry, part_index, part_names
  implicit none
  private
  public :: read_coefficients, read_force, read_pressure_drop, read_probe

contains

  !> *PROBE: a named point [m] (the next entry of m%probes; checked against the domain later).
  subroutine read_probe(d, ic, units, m)
    type(deck), intent(in)       :: d      !< the deck
    integer, intent(in)          :: ic     !< card index
    type(deck_units), intent(in) :: units  !< conversion factors
    type(model), intent(inout)   :: m      !< the model
    integer :: k
    call check_params_no_data(d, ic, [character(len=kw) :: 'NAME', 'X', 'Y'])
    k = card_rank(d, ic)
    call get_unique_name(d, ic, m%probes(k)%name)
    call get_real(d, ic, 'X', m%probes(k)%x(1), scale=units%length)
    call get_real(d, ic, 'Y', m%probes(k)%x(2), scale=units%length)
  end subroutine read_probe

  !> *FORCE: a named union of parts "a+b+c" (the next entry of m%forces).
  subroutine read_force(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    character(len=value_len) :: list
    integer :: k, n, start, plus, ip
    call check_params_no_data(d, ic, [character(len=kw) :: 'NAME', 'PARTS'])
    k = card_rank(d, ic)
    call get_unique_name(d, ic, m%forces(k)%name)
    call get_text(d, ic, 'PARTS', list)
    allocate (m%forces(k)%parts(count_char(list, '+') + 1))
    n = 0
    start = 1
    do while (start <= len_trim(list) + 1)
       plus = index(list(start:)//'+', '+') + start - 1
       ip = part_index(m, adjustl(list(start:plus - 1)))
       if (ip == 0) call card_error(d, ic, 'PARTS: '''//trim(adjustl(list(start:plus - 1)))// &
            ''' is not a part (parts: '//part_names(m)//')')
       if (any(m%forces(k)%parts(1:n) == ip)) call card_error(d, ic, 'PARTS: part '''// &
            trim(m%parts(ip)%name)//''' is named twice')
       n = n + 1
       m%forces(k)%parts(n) = ip
       start = plus + 1
    end do
  end subroutine read_force

  !> *COEFFICIENTS: drag/lift coefficients of a force set.
  subroutine read_coefficients(d, ic, units, m)
    type(deck), intent(in)       :: d      !< the deck
    integer, intent(in)          :: ic     !< card index
    type(deck_units), intent(in) :: units  !< conversion factors
    type(model), intent(inout)   :: m      !< the model
    call check_params_no_data(d, ic, [character(len=kw) :: 'FORCE', 'UREF', 'LREF'])
    m%coefficients%force = named_entry(d, ic, 'FORCE', m%forces%name, 'a force set', &
         '*FORCE cards')
    call get_real(d, ic, 'UREF', m%coefficients%uref)
    call card_check(d, ic, m%coefficients%uref > 0.0_dp, 'UREF must be > 0')
    call get_real(d, ic, 'LREF', m%coefficients%lref, scale=units%length)
    call card_check(d, ic, m%coefficients%lref > 0.0_dp, 'LREF must be > 0')
    m%coefficients%active = .true.
  end subroutine read_coefficients

  !> *PRESSURE_DROP: p(FROM) - p(TO) between two probes (the next entry of m%pressure_drops).
  subroutine read_pressure_drop(d, ic, m)
    type(deck), intent(in)     :: d   !< the deck
    integer, intent(in)        :: ic  !< card index
    type(model), intent(inout) :: m   !< the model
    integer :: k
    call check_params_no_data(d, ic, [character(len=kw) :: 'NAME', 'FROM', 'TO'])
    k = card_rank(d, ic)
    call get_unique_name(d, ic, m%pressure_drops(k)%name)
    m%pressure_drops(k)%from = named_entry(d, ic, 'FROM', m%probes%name, 'a probe', 'probes')
    m%pressure_drops(k)%to = named_entry(d, ic, 'TO', m%probes%name, 'a probe', 'probes')
  end subroutine read_pressure_drop
end module deck_outputs
