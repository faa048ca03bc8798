! ttau_atmosphere through the module: a bind(C) opacity routine (the
! compiler checks it against the abstract interface ttau_kap_fn) and its data
! by c_loc. The SYNTHETIC curved grid is loaded by TTAU_INIT.
module f90_opacity
  use, intrinsic :: iso_c_binding, only: c_double, c_ptr, c_f_pointer
  use trampedach, only: ttau_int
  implicit none
  type :: power_law
    real(c_double) :: k0, a
    integer :: calls = 0
  end type power_law
contains
  subroutine kap(lnp, lnt, kdata, kappa, dlnkap_dlnp, dlnkap_dlnt, ierr) bind(C)
    real(c_double), intent(in) :: lnp, lnt
    type(c_ptr), value :: kdata
    real(c_double), intent(out) :: kappa, dlnkap_dlnp, dlnkap_dlnt
    integer(ttau_int), intent(out) :: ierr
    type(power_law), pointer :: p
    call c_f_pointer(kdata, p)
    p%calls = p%calls + 1
    kappa = p%k0 * exp(p%a * lnp)
    dlnkap_dlnp = p%a
    dlnkap_dlnt = 0 * lnt
    ierr = 0
  end subroutine kap
end module f90_opacity

program atmosphere_f90
  use, intrinsic :: iso_c_binding, only: c_loc
  use trampedach
  use f90_opacity
  implicit none
  integer, parameter :: dp = kind(1d0)
  character(len=512) :: path
  character(len=ttau_errmsg_max) :: msg
  type(power_law), target :: law
  real(dp) :: lnp, lnt, d(5), g, tau(4), plnp(4), plnt(4)
  integer(ttau_int) :: ierr, n
  integer :: k

  call get_command_argument(1, path)
  call ttau_init(path, ierr)
  call check(ierr == ttau_ok, 'TTAU_INIT loads the synthetic grid')
  g = 10.0_dp**4.1_dp
  law = power_law(2e-3_dp, 1.0_dp)
  ! The closed forms below are those of P(0) = 0.
  call ttau_set_atmosphere(1e-15_dp, 0_ttau_int, ierr)
  call ttau_errmsg(msg)
  call check(ierr == ttau_invalid .and. index(msg, 'TOL = ') > 0, 'ttau_set_atmosphere: tol < 1e-14 gives ttau_invalid')
  call ttau_set_atmosphere(0.0_dp, -1_ttau_int, ierr)
  call ttau_errmsg(msg)
  call check(ierr == ttau_invalid .and. index(msg, 'PRAD_TOP = ') > 0, 'ttau_set_atmosphere: prad_top = -1 gives ttau_invalid')
  call ttau_set_atmosphere(1e-10_dp, 0_ttau_int, ierr)
  call check(ierr == ttau_ok, 'ttau_set_atmosphere(1e-10, 0): ttau_ok')
  call ttau_atmosphere(5400.0_dp, 4.1_dp, 3.0_dp, kap, c_loc(law), lnp, lnt, d(1), d(2), d(3), d(4), d(5), ierr)
  call check(ierr == ttau_ok, 'ttau_atmosphere: IERR 0')
  call check(abs(lnp - log(2 * g * 3 / 2e-3_dp) / 2) < 1e-9_dp, 'kappa ~ P: P^2 = 2 g tau / k0')
  call check(abs(d(2) - 0.5_dp) < 1e-9_dp .and. abs(d(3) + 0.5_dp) < 1e-9_dp, 'partials 1/(1+a), -1/(1+a)')
  call check(law%calls > 10, 'kap called with the module data')
  tau = [0.01_dp, 0.1_dp, 1.0_dp, 10.0_dp]
  n = 4
  call ttau_atmosphere_profile(5400.0_dp, 4.1_dp, n, tau, kap, c_loc(law), plnp, plnt, ierr)
  call check(ierr == ttau_ok, 'profile: IERR 0')
  do k = 1, 4
    call check(abs(plnp(k) - log(2 * g * tau(k) / 2e-3_dp) / 2) < 1e-7_dp, 'profile: closed form')
  end do
  call ttau_atmosphere(9000.0_dp, 4.1_dp, 1.0_dp, kap, c_loc(law), lnp, lnt, d(1), d(2), d(3), d(4), d(5), ierr)
  call check(ierr == ttau_outside .and. lnp == lnp, 'outside the grid: ttau_outside, a value')
  call ttau_atmosphere(5400.0_dp, 4.1_dp, 0.0_dp, kap, c_loc(law), lnp, lnt, d(1), d(2), d(3), d(4), d(5), ierr)
  call check(ierr == ttau_invalid .and. lnp /= lnp, 'tau_base = 0: ttau_invalid, NaN')
  call summary(15)
end program atmosphere_f90
