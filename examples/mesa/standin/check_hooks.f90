! Runs the three MESA hooks of examples/mesa/run_star_extras.f90 on a
! stand-in star (stand-in EOS and opacity, examples/mesa/standin), with the
! SYNTHETIC curved grid named by TRAMPEDACH_DATA: alpha_mlt is ALPHA_INTERP's
! at the star's Teff and log g, the boundary's partials in L, ln R, ln M and
! ln kappa equal centred differences of the hook itself (so the chain rule
! is right), and gradr_factor is 1 + dq/dtau zone by zone.
program check_hooks
  use const_def
  use star_def
  use star_lib, only: standin_kap_factor
  use run_star_extras, only: extras_controls
  use trampedach, only: alpha_interp, hopf_q, ttau_int
  implicit none
  type(star_info), pointer :: s
  integer :: ierr, k
  integer(ttau_int) :: e
  real(dp) :: teff, logg, g, alpha, q, dq, h
  real(dp) :: b(10), up(10), down(10)
  real(dp), parameter :: msun = 1.98847d33

  ! A star at Teff = 5600 K, log g = 4.4, with five zones.
  s => standin_star
  s% nz = 5
  s% species = 2
  allocate (s% L(5), s% r(5), s% m(5), s% cgrav(5), s% tau(5), s% alpha_mlt(5), s% gradr_factor(5), s% xa(2, 5), s% zbar(5))
  teff = 5600
  logg = 4.4_dp
  g = 10**logg
  s% cgrav = standard_cgrav
  s% m = msun
  s% r = sqrt(standard_cgrav * msun / g)
  s% L = 4 * pi * s% r(1)**2 * boltz_sigma * teff**4
  s% tau = [2 / 3d0, 1d0, 3d0, 30d0, 1d5]
  s% xa = 0.5_dp
  s% zbar = 1.1_dp
  s% alpha_mlt = 0
  s% gradr_factor = 0

  call extras_controls(s% id, ierr)
  call check(ierr == 0 .and. associated(s% other_alpha_mlt) .and. associated(s% other_surface_PT) &
       .and. associated(s% other_gradr_factor), 'extras_controls sets the three hooks')

  ! other_alpha_mlt
  call s% other_alpha_mlt(s% id, ierr)
  call alpha_interp(teff, logg, alpha, e)
  call check(ierr == 0 .and. e == 0 .and. all(abs(s% alpha_mlt - alpha) < 1d-12), 'alpha_mlt = ALPHA_INTERP(Teff, log g)')

  ! other_surface_PT: values, and partials against centred differences.
  call boundary(b)
  call check(ierr == 0 .and. exp(b(6)) > 1d4 .and. exp(b(6)) < 1d6, 'P_surf of a photosphere')
  call check(abs(exp(b(1)) / teff - 1) < 0.1_dp, 'T_surf near Teff at tau = 2/3')
  h = 1d-3
  ! L
  s% L = s% L * (1 + h); call boundary(up)
  s% L = s% L / (1 + h) * (1 - h); call boundary(down)
  s% L = s% L / (1 - h)
  call partial(b(2), up(1), down(1), 2 * h * s% L(1), 'dlnT_dL')
  call partial(b(7), up(6), down(6), 2 * h * s% L(1), 'dlnP_dL')
  ! ln R
  s% r = s% r * exp(h); call boundary(up)
  s% r = s% r * exp(-2 * h); call boundary(down)
  s% r = s% r * exp(h)
  call partial(b(3), up(1), down(1), 2 * h, 'dlnT_dlnR')
  call partial(b(8), up(6), down(6), 2 * h, 'dlnP_dlnR')
  ! ln M
  s% m = s% m * exp(h); call boundary(up)
  s% m = s% m * exp(-2 * h); call boundary(down)
  s% m = s% m * exp(h)
  call partial(b(4), up(1), down(1), 2 * h, 'dlnT_dlnM')
  call partial(b(9), up(6), down(6), 2 * h, 'dlnP_dlnM')
  ! ln kappa
  standin_kap_factor = exp(h); call boundary(up)
  standin_kap_factor = exp(-h); call boundary(down)
  standin_kap_factor = 1
  call check(b(5) == 0, 'dlnT_dlnkap = 0')
  call partial(b(10), up(6), down(6), 2 * h, 'dlnP_dlnkap')
  call check(b(10) < -0.3_dp .and. b(10) > -1, 'dlnP_dlnkap between -1 and -1/(1+a)')

  ! other_gradr_factor: 1 + dq/dtau at each zone, 1 deep down.
  call s% other_gradr_factor(s% id, ierr)
  call check(ierr == 0, 'other_gradr_factor: ierr = 0')
  do k = 1, s% nz
    call hopf_q(teff, logg, s% tau(k), q, dq, e)
    call check(e == 0 .and. s% gradr_factor(k) == 1 + dq, 'gradr_factor = 1 + dq/dtau')
  end do
  call check(s% gradr_factor(5) == 1, 'gradr_factor = 1 below the table')
  call check(abs(s% gradr_factor(1) - 1) > 1d-3, 'gradr_factor differs from 1 in the photosphere')

  call summary(20)

contains

  ! b = lnT_surf and its partials in L, ln R, ln M, ln kappa; then ln P's.
  subroutine boundary(b)
    real(dp), intent(out) :: b(10)
    call s% other_surface_PT(s% id, .false., b(1), b(2), b(3), b(4), b(5), b(6), b(7), b(8), b(9), b(10), ierr)
    call check(ierr == 0, 'other_surface_PT: ierr = 0')
  end subroutine boundary

  subroutine partial(exact, up, down, step, name)
    real(dp), intent(in) :: exact, up, down, step
    character(len=*), intent(in) :: name
    real(dp) :: fd
    fd = (up - down) / step
    call check(abs(exact - fd) <= 2d-3 * max(abs(fd), 1d-3 * abs(exact) + 1d-30), name//' against a centred difference')
    if (abs(exact - fd) > 2d-3 * max(abs(fd), 1d-3 * abs(exact) + 1d-30)) write (*, '(a, 2es16.8)') '   ', exact, fd
  end subroutine partial
end program check_hooks
