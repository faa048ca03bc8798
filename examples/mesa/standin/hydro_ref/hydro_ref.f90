! Runs MESA-contrib hydro_Ttau's own code (hydro_Ttau_proc.inc, 624.dek) on
! one stand-in star; prints the numbers the trampedach harness compares with.
! Built outside this repository against MESA 26.4.1's const, math, num and interp_1d
! (see ../hydro_ttau_compat.txt for the commands); make test never compiles it.
program hydro_ref
  use const_def, only: dp, pi
  use star_def
  use hydro_mod
  use math_lib, only: math_init
  implicit none
  character(len=8) :: name
  real(dp), parameter :: G = 6.67430d-8, sigma = 5.670374419d-5, msun_ = 1.98847d33
  real(dp), parameter :: taus(7) = [1d-5, 1d-4, 1d-2, 0.3d0, 3d0, 50d0, 1d3], facs(2) = [1d0, 3.2d-4]
  real(dp) :: teff, logg, mass, kap, b(10), grav
  type(star_info), pointer :: s
  integer :: ierr, j
  call get_command_argument(1, name)
  select case (name)
  case ('sun');     teff = 5772; logg = 4.438_dp; mass = 1.0_dp; kap = 1d-3
  case ('kdwarf');  teff = 4500; logg = 4.6_dp;   mass = 0.7_dp; kap = 5d-4
  case ('giant');   teff = 4700; logg = 2.5_dp;   mass = 1.2_dp; kap = 2d-3
  case ('outside'); teff = 3700; logg = 4.8_dp;   mass = 0.5_dp; kap = 3d-4
  case default; stop 'star?'
  end select
  call math_init()
  call star_ptr(1, s, ierr)
  allocate (s% L(7), s% r(7), s% m(7), s% cgrav(7), s% tau(7), s% gradr_factor(7), s% opacity(7))
  s% nz = 7
  s% x_ctrl(1) = 1
  call hydro_Ttau_setup(1, ierr)
  write (*, '(a,1x,a,2es25.16)') 'setup', trim(name), s% mixing_length_alpha, s% tau_base
  grav = 10**logg
  s% cgrav = G; s% m = mass * msun_; s% r = sqrt(G * s% m(1) / grav)
  s% L = 4 * pi * s% r(1)**2 * sigma * teff**4
  s% opacity = kap; s% tau = taus
  s% Teff = teff; s% photosphere_logg = logg
  write (*, '(a,1x,a,6es25.16)') 'star', trim(name), teff, logg, s% L(1), s% r(1), s% m(1), kap
  call hydro_Ttau_update(1, ierr)
  write (*, '(a,1x,a,2es25.16)') 'update', trim(name), s% mixing_length_alpha, s% tau_base
  call hydro_Ttau_gradr_factor(1, ierr)
  write (*, '(a,1x,a,7es25.16)') 'gradr', trim(name), s% gradr_factor
  do j = 1, 2
    s% tau_factor = facs(j)
    call pt(b)
    write (*, '(a,1x,a,es10.3,10es25.16)') 'pt', trim(name), facs(j), b
  end do
  ! The iterate moves (L up 1%, R up 0.2%) while s% Teff stays.
  s% L = s% L * 1.01_dp; s% r = s% r * 1.002_dp
  call pt(b)
  write (*, '(a,1x,a,es10.3,10es25.16)') 'pt_moved', trim(name), s% tau_factor, b
  ! The next step: the root from the previous one, x_ctrl(1) = 1.0355772536.
  s% x_ctrl(1) = 1.0355772536_dp
  s% Teff = teff - 7; s% photosphere_logg = logg - 1d-3
  call hydro_Ttau_update(1, ierr)
  write (*, '(a,1x,a,2es25.16)') 'update2', trim(name), s% mixing_length_alpha, s% tau_base
  call hydro_Ttau_update(1, ierr)
  write (*, '(a,1x,a,2es25.16)') 'update3', trim(name), s% mixing_length_alpha, s% tau_base
contains
  subroutine pt(b)
    real(dp), intent(out) :: b(10)
    call hydro_Ttau_surface_PT(1, .false., b(1), b(2), b(3), b(4), b(5), b(6), b(7), b(8), b(9), b(10), ierr)
    if (ierr /= 0) stop 'pt'
  end subroutine pt
end program hydro_ref
