! The astero example's run_star_extras (examples/mesa/astero/src) against
! stand-in MESA and astero modules: extras_controls hands astero its
! routines and sets up the drop-in; set_param's 'initial_Y', 'initial_FeH'
! (X + Y + Z = 1 with Z/X = (Z/X)_sun 10^[Fe/H]) and 'alpha_factor' (the
! drop-in's x_ctrl slot, so that the next update's alpha is the factor times
! ALPHA_INTERP); set_constraint_value's 'M_H' and a history column; an
! unknown parameter is ierr = -1.
program check_astero
  use const_def
  use star_def
  use astero_def, only: star_astero_procs, Y_frac_he3, Z_div_X_solar
  use run_star_extras, only: extras_controls, trampedach_mesa_alpha_slot
  use trampedach, only: alpha_interp, ttau_int
  implicit none
  type(star_info), pointer :: s
  integer :: ierr
  integer(ttau_int) :: e
  real(dp) :: val, y, x, z, alpha
  character(len=strlen) :: name
  real(dp), parameter :: msun = 1.98847d33, teff = 5772, logg = 4.438_dp

  call star_ptr(1, s, ierr)
  s% nz = 5
  s% species = 2
  allocate (s% L(5), s% r(5), s% m(5), s% cgrav(5), s% tau(5), s% alpha_mlt(5), s% gradr_factor(5), &
       s% opacity(5), s% xa(2, 5), s% zbar(5))
  s% cgrav = standard_cgrav; s% m = msun; s% r = sqrt(standard_cgrav * msun / 10**logg)
  s% L = 4 * pi * s% r(1)**2 * boltz_sigma * teff**4
  s% Teff = teff; s% photosphere_logg = logg; s% opacity = 1d-3
  call extras_controls(1, ierr)
  call check(ierr == 0 .and. s% use_other_alpha_mlt .and. s% use_other_surface_PT .and. s% use_other_gradr_factor &
       .and. associated(s% other_surface_PT) .and. associated(s% extras_start_step), 'extras_controls: the drop-in set up')
  call check(associated(star_astero_procs% set_param) .and. associated(star_astero_procs% set_constraint_value) &
       .and. associated(star_astero_procs% extras_controls) .and. associated(star_astero_procs% extras_startup) &
       .and. associated(star_astero_procs% extras_check_model) .and. associated(star_astero_procs% extras_finish_step) &
       .and. associated(star_astero_procs% extras_after_evolve) &
       .and. associated(star_astero_procs% how_many_extra_history_columns) &
       .and. associated(star_astero_procs% data_for_extra_history_columns) &
       .and. associated(star_astero_procs% how_many_extra_profile_columns) &
       .and. associated(star_astero_procs% data_for_extra_profile_columns), 'astero gets all eleven routines')

  name = 'initial_Y'
  call star_astero_procs% set_param(1, name, 0.2715560186d0, ierr)
  call check(ierr == 0 .and. abs(s% job% initial_he3 - Y_frac_he3 * 0.2715560186d0) < 1d-18 &
       .and. abs(s% job% initial_he3 + s% job% initial_he4 - 0.2715560186d0) < 1d-15, 'initial_Y: he3 + he4 = Y')
  name = 'initial_FeH'
  call star_astero_procs% set_param(1, name, 0.0560167803d0, ierr)
  y = s% job% initial_he3 + s% job% initial_he4
  x = s% job% initial_h1
  z = 1 - x - y
  call check(ierr == 0 .and. abs(log10(z / x / Z_div_X_solar) - 0.0560167803d0) < 1d-12 &
       .and. s% job% set_uniform_initial_composition, 'initial_FeH: log10((Z/X)/(Z/X)_sun) = [Fe/H]')

  name = 'alpha_factor'
  call star_astero_procs% set_param(1, name, 1.02d0, ierr)
  call check(ierr == 0 .and. s% x_ctrl(trampedach_mesa_alpha_slot) == 1.02d0, 'alpha_factor: x_ctrl(1)')
  call check(s% extras_start_step(1) == keep_going, 'extras_start_step')
  call alpha_interp(teff, logg, alpha, e)
  call check(abs(s% mixing_length_alpha - 1.02d0 * alpha) < 1d-14, 'the next update: alpha = 1.02 ALPHA_INTERP')

  name = 'f_ov'
  call star_astero_procs% set_param(1, name, 0.01d0, ierr)
  call check(ierr == -1, 'a parameter it does not know: ierr = -1')

  s% surface_h1 = 0.7_dp; s% surface_he3 = 1d-4; s% surface_he4 = 0.28_dp
  name = 'M_H'
  call star_astero_procs% set_constraint_value(1, name, val, ierr)
  call check(ierr == 0 .and. abs(val - log10((1 - 0.7_dp - 0.2801_dp) / 0.7_dp / Z_div_X_solar)) < 1d-13, &
       'M_H = log10((Z/X)/(Z/X)_sun) at the surface')
  name = 'log_L'
  call star_astero_procs% set_constraint_value(1, name, val, ierr)
  call check(ierr == 0 .and. abs(val - log10(s% L(1) / 3.828d33)) < 1d-15, 'log_L: the history column')
  name = 'nonsense'
  call star_astero_procs% set_constraint_value(1, name, val, ierr)
  call check(ierr /= 0, 'an unknown history column: ierr /= 0')
  call summary(11)
end program check_astero
