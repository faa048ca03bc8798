! make bench: the MESA example's hooks on the stand-in Sun (5772 K, log g
! 4.438, cell 1's kappa 1e-3, tau_factor 3.2e-4, 1000 zones from tau =
! 10^-3.5 to 10^2), minimum of 5 runs, ns per call. Stand-in EOS and opacity:
! the integrated boundary's time includes them.
program time_hooks
  use const_def
  use star_def
  use run_star_extras, only: extras_controls, trampedach_mesa_photosphere, trampedach_mesa_atmosphere
  implicit none
  type(star_info), pointer :: s
  integer :: ierr, k, rep, n, i
  integer(8) :: c0, c1, rate
  real(dp) :: b(10), best(4), t, g, l0
  real(dp), parameter :: msun = 1.98847d33
  character(len=40), parameter :: what(4) = [character(len=40) :: &
       'extras_check_model (the step''s point)', 'other_surface_PT, photosphere', &
       'other_surface_PT, integrated atmosphere', 'other_gradr_factor, 1000 zones']
  call star_ptr(1, s, ierr)
  s% nz = 1000
  s% species = 2
  allocate (s% L(1000), s% r(1000), s% m(1000), s% cgrav(1000), s% tau(1000), s% alpha_mlt(1000), &
       s% gradr_factor(1000), s% opacity(1000), s% xa(2, 1000), s% zbar(1000))
  g = 10**4.438_dp
  s% cgrav = standard_cgrav; s% m = msun; s% r = sqrt(standard_cgrav * msun / g)
  l0 = 4 * pi * s% r(1)**2 * boltz_sigma * 5772d0**4
  s% L = l0; s% opacity = 1d-3; s% xa = 0.5_dp; s% zbar = 1.1_dp
  s% Teff = 5772; s% photosphere_logg = 4.438_dp; s% tau_factor = 3.2d-4
  do k = 1, 1000
    s% tau(k) = 10**(-3.5d0 + 5.5d0 * (k - 1) / 999d0)
  end do
  call extras_controls(1, ierr)
  ierr = s% extras_start_step(1)
  best = huge(1d0)
  call system_clock(count_rate=rate)
  do rep = 1, 5
    do i = 1, 4
      n = merge(200, 20000, i == 3)
      if (i == 4) n = 200
      s% x_integer_ctrl(1) = merge(trampedach_mesa_atmosphere, trampedach_mesa_photosphere, i == 3)
      call system_clock(c0)
      do k = 1, n
        select case (i)
        case (1)
          s% Teff = 5772 + 1d-3 * mod(k, 7)
          ierr = s% extras_check_model(1)
        case (2, 3)
          s% L = l0 * (1 + 1d-9 * mod(k, 7))
          call s% other_surface_PT(1, .false., b(1), b(2), b(3), b(4), b(5), b(6), b(7), b(8), b(9), b(10), ierr)
        case (4)
          call s% other_gradr_factor(1, ierr)
        end select
      end do
      call system_clock(c1)
      t = 1d9 * real(c1 - c0, dp) / real(rate, dp) / n
      best(i) = min(best(i), t)
    end do
  end do
  write (*, '(a)') '| MESA example hook (stand-in Sun) | ns per call |'
  write (*, '(a)') '| --- | ---: |'
  do i = 1, 4
    write (*, '(a,a,a,f12.0,a)') '| ', trim(what(i)), ' |', best(i), ' |'
  end do
end program time_hooks
