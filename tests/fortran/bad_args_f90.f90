! Bad and extreme arguments through the Fortran interfaces, from the table
! tests/bad_args.txt (expected IERR per case), on the SYNTHETIC linear grid
! loaded by TTAU_INIT. Usage: bad_args_f90 TABLE GRID
module bad_args_kap
  use, intrinsic :: iso_c_binding, only: c_double, c_ptr, c_associated
  use trampedach, only: ttau_int
  implicit none
contains
  ! kappa = 0.3 cm^2/g for TTAU_ATMOSPHERE.
  subroutine constant_kap(lnp, lnt, kdata, kappa, dlnkap_dlnp, dlnkap_dlnt, ierr) bind(C)
    real(c_double), intent(in) :: lnp, lnt
    type(c_ptr), value :: kdata
    real(c_double), intent(out) :: kappa, dlnkap_dlnp, dlnkap_dlnt
    integer(ttau_int), intent(out) :: ierr
    kappa = 0.3_c_double + 0 * (lnp + lnt)
    dlnkap_dlnp = 0
    dlnkap_dlnt = 0
    ! It takes no KDATA: one given is a mistake of the caller.
    ierr = 0
    if (c_associated(kdata)) ierr = 1
  end subroutine constant_kap
end module bad_args_kap

program bad_args_f90
  use, intrinsic :: ieee_arithmetic, only: ieee_is_nan, ieee_is_finite
  use, intrinsic :: iso_c_binding, only: c_null_ptr
  use trampedach
  use bad_args_kap
  implicit none
  integer, parameter :: dp = kind(1d0)
  character(len=512) :: table, grid
  character(len=256) :: line
  character(len=32) :: routine, arg, token
  real(dp) :: in(4), out(7), value
  integer :: expected, ierr, ios, k, nout, lineno = 0
  logical :: ok

  call get_command_argument(1, table)
  call get_command_argument(2, grid)
  call ttau_init(grid, ierr)
  if (ierr /= ttau_ok) then
    call check(.false., 'load '//trim(grid))
    call summary(1)
  end if
  open (10, file=table, status='old', action='read')
  do
    read (10, '(a)', iostat=ios) line
    if (ios /= 0) exit
    lineno = lineno + 1
    if (line(1:1) == '#' .or. len_trim(line) == 0) cycle
    read (line, *) routine, arg, token, expected
    read (token, *) value
    in = [5774.0_dp, 4.438_dp, 0.5_dp, 0.3_dp]
    if (routine == 'TAU_OF_T') in(3) = 6000.0_dp
    select case (arg)
    case ('TEFF'); k = 1
    case ('LOGG'); k = 2
    case ('KAPPA'); k = 4
    case default; k = 3
    end select
    in(k) = value
    out = 12345.0_dp
    nout = 1
    ierr = 99
    select case (routine)
    case ('ALPHA_INTERP'); call alpha_interp(in(1), in(2), out(1), ierr)
    case ('ALPHA_SIGMA'); call alpha_sigma(in(1), in(2), out(1), ierr)
    case ('HOPF_Q'); call hopf_q(in(1), in(2), in(3), out(1), out(2), ierr); nout = 2
    case ('T_OF_TAU'); call t_of_tau(in(1), in(2), in(3), out(1), out(2), ierr); nout = 2
    case ('TAU_OF_T'); call tau_of_t(in(1), in(2), in(3), out(1), ierr)
    case ('ALPHA_INTERP_D'); call alpha_interp_d(in(1), in(2), out(1), out(2), out(3), ierr); nout = 3
    case ('T_OF_TAU_D'); call t_of_tau_d(in(1), in(2), in(3), out(1), out(2), out(3), out(4), ierr); nout = 4
    case ('HOPF_Q2'); call hopf_q2(in(1), in(2), in(3), out(1), out(2), out(3), ierr); nout = 3
    case ('TTAU_GRADR_FACTOR'); call ttau_gradr_factor(in(1), in(2), in(3), out(1), ierr)
    case ('TTAU_ATMOSPHERE')
      call ttau_atmosphere(in(1), in(2), in(3), constant_kap, c_null_ptr, out(1), out(2), out(3), out(4), out(5), out(6), &
           out(7), ierr)
      nout = 7
    case ('TTAU_ATMOSPHERE_P')
      call ttau_atmosphere_p(in(1), in(2), in(3), constant_kap, c_null_ptr, out(1), out(2), ierr)
      nout = 2
    case ('TTAU_PHOTOSPHERE')
      call ttau_photosphere(in(1), in(2), in(3), in(4), out(1), out(2), out(3), out(4), out(5), out(6), out(7), ierr)
      nout = 7
    case default; ierr = 12345
    end select
    ok = ierr == expected
    if (expected < 0) then
      ok = ok .and. all(ieee_is_nan(out(1:nout)))
    else
      ok = ok .and. all(ieee_is_finite(out(1:nout)))
    end if
    ! The table's subnormal really is one here.
    if (token(1:6) == '4.9406') ok = ok .and. value > 0 .and. value < 1e-300_dp
    if (.not. ok) write (*, '(a, i0, 5a, i0, a, i0, a, 7es12.4)') 'line ', lineno, ': ', trim(routine), ' ', &
         trim(arg), ' = '//trim(token)//': IERR ', ierr, ' (expected ', expected, '), outputs ', out(1:nout)
    call check(ok, 'tests/bad_args.txt')
  end do
  close (10)
  call summary(280)
end program bad_args_f90
