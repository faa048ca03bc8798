! Stand-in of MESA's run_star, for `make test` only (compiled in the work
! directory, as MESA's star/job/run_star.f90 is, so that it sees the work
! directory's run_star_extras): reads the controls the example relies on
! from the work directory's inlist_project as text (a real namelist read
! needs every MESA control), makes the stand-in Sun, calls extras_controls
! and extras_startup as MESA does, then three steps of the hooks (each after
! extras_start_step), and checks
! that the shipped inlist and hooks work together.
module run_star
  use const_def
  use star_def
  use run_star_extras, only: extras_controls
  use trampedach, only: alpha_interp, tau_of_t, ttau_int
  implicit none
contains
  subroutine do_run_star(inlist)
    character(len=*), intent(in) :: inlist
    type(star_info), pointer :: s
    character(len=80) :: cols(10), project, text
    real(dp) :: vals(10), b(10), alpha, tau, teff, logg, g
    real(dp), parameter :: msun = 1.98847d33, teffs(3) = [5772d0, 5765d0, 5758d0]
    integer(ttau_int) :: e
    integer :: ierr, step, n
    project = setting(inlist, 'extra_controls_inlist_name(1)')
    call check(project == 'inlist_project', 'inlist reads inlist_project')
    call check(setting(project, 'MLT_option') == 'ML1', 'MLT_option = ''ML1''')
    call star_ptr(1, s, ierr)
    text = setting(project, 'x_ctrl(1)')
    read (text, *) s% x_ctrl(1)
    text = setting(project, 'x_integer_ctrl(1)')
    read (text, *) s% x_integer_ctrl(1)
    text = setting(project, 'relax_to_this_tau_factor')
    read (text, *) s% tau_factor
    call check(s% tau_factor == 3.2d-4 .and. s% x_ctrl(1) == 1.0355772536d0 .and. s% x_integer_ctrl(1) == 0, &
         'x_ctrl(1), x_integer_ctrl(1), relax_to_this_tau_factor as hydro_Ttau''s example')
    s% nz = 5
    s% species = 2
    allocate (s% L(5), s% r(5), s% m(5), s% cgrav(5), s% tau(5), s% alpha_mlt(5), s% gradr_factor(5), &
         s% opacity(5), s% xa(2, 5), s% zbar(5))
    s% xa = 0.5_dp; s% zbar = 1.1_dp; s% opacity = 1d-3; s% cgrav = standard_cgrav; s% m = msun
    s% tau = [1d0, 2d0, 10d0, 1d2, 1d4] * s% tau_factor
    call extras_controls(1, ierr)
    call check(s% use_other_alpha_mlt .and. s% use_other_surface_PT .and. s% use_other_gradr_factor &
         .and. associated(s% other_alpha_mlt) .and. associated(s% other_surface_PT) &
         .and. associated(s% other_gradr_factor), 'extras_controls switches on the three hooks')
    call check(ierr == 0 .and. associated(s% extras_startup) .and. associated(s% extras_check_model) &
         .and. associated(s% extras_start_step) &
         .and. associated(s% extras_finish_step) .and. associated(s% extras_after_evolve) &
         .and. associated(s% how_many_extra_history_columns) .and. associated(s% data_for_extra_history_columns) &
         .and. associated(s% how_many_extra_profile_columns) .and. associated(s% data_for_extra_profile_columns), &
         'no null extras routine (warn_run_star_extras would stop the run)')
    do step = 1, 3
      teff = teffs(step)
      logg = 4.438_dp - 0.001_dp * (step - 1)
      g = 10**logg
      s% r = sqrt(standard_cgrav * msun / g)
      s% L = 4 * pi * s% r(1)**2 * boltz_sigma * teff**4
      s% Teff = teff
      s% photosphere_logg = logg
      if (step == 1) then
        call s% extras_startup(1, .false., ierr)
      else
        ierr = merge(0, -1, s% extras_check_model(1) == keep_going)
      end if
      if (ierr == 0) ierr = merge(0, -1, s% extras_start_step(1) == keep_going)
      call check(ierr == 0, 'startup or check_model, then start_step')
      call s% other_alpha_mlt(1, ierr)
      call s% other_gradr_factor(1, ierr)
      call s% other_surface_PT(1, .false., b(1), b(2), b(3), b(4), b(5), b(6), b(7), b(8), b(9), b(10), ierr)
      call check(ierr == 0, 'the hooks at step')
      call alpha_interp(teff, logg, alpha, e)
      call tau_of_t(teff, logg, teff, tau, e)
      call check(abs(s% alpha_mlt(1) - 1.0355772536d0 * alpha) < 1d-14 .and. s% tau_base == tau, &
           'alpha_mlt and tau_base follow the star')
      n = s% how_many_extra_history_columns(1)
      call s% data_for_extra_history_columns(1, n, cols, vals, ierr)
      call check(n == 5 .and. vals(1) == s% alpha_mlt(1) .and. vals(2) == tau .and. vals(3) == 0 &
           .and. vals(4) == teff .and. vals(5) == logg, 'history columns')
      write (*, '(a,i2,3(1x,a,1x,f10.6))') 'step', step, trim(cols(1)), vals(1), trim(cols(2)), vals(2), 'lnP', b(6)
    end do
    call summary(17)
  end subroutine do_run_star

  ! The value of `key = value` in an inlist file, quotes and comments taken off.
  function setting(file, key) result(value)
    character(len=*), intent(in) :: file, key
    character(len=80) :: value
    character(len=200) :: line
    integer :: u, ios, eq, bang
    value = ''
    open (newunit=u, file=file, status='old', action='read', iostat=ios)
    if (ios /= 0) return
    do
      read (u, '(a)', iostat=ios) line
      if (ios /= 0) exit
      bang = index(line, '!')
      if (bang > 0) line = line(:bang - 1)
      eq = index(line, '=')
      if (eq == 0) cycle
      if (trim(adjustl(line(:eq - 1))) /= key) cycle
      value = adjustl(line(eq + 1:))
      value = value(verify(value, '''"'):)
      if (scan(value, '''"') > 0) value = value(:scan(value, '''"') - 1)
    end do
    close (u)
  end function setting
end module run_star
