! examples/cesam/trampedach_cesam.f, the T(tau) law 'trampedach' for
! CESAM2k, against stand-ins of CESAM's modules (standin_cesam.f) and
! the law's interface (roger.f's: tau, teff, grav -> t, dt/dtau, dt/dteff,
! dt/dg, ro_ext, its partials, f = tau + q, f', f''). CESAM is not needed.
! The mode is the first argument:
!   eddington (TRAMPEDACH_TTAU=eddington): the closed forms of CESAM's
!     edding law (f = tau + 2/3, T = Teff (3/4 f)**(1/4), dT/dTeff = T/Teff,
!     dT/dg = 0, ro_ext = 3.55e-9); rad and tau_min after the first call;
!     TAU_MAX = 0.5 raised to 0.8; the namelist's alpha untouched.
!   grid: every partial against centred differences (tau, Teff, g),
!     f, f', f'' against T and each other, T = Teff at TAU_OF_T's tau_eff
!     and CESAM's taueff Newton iteration converging there; a tau that is
!     not a positive number answered at tau_min.
!   alpha (TRAMPEDACH_CESAM_ALPHA=1.0355, TRAMPEDACH_CESAM_LOG=file): alpha =
!     1.0355 ALPHA_INTERP(Teff, log g) at every call but CESAM's dummy call
!     and the listing's calls at each atmosphere point's gravity; the log
!     read back (one line per model, written when model_num moves on).
!   run, badteff, badg: one call (the Sun; Teff < 0; g = 0) for the make
!     rules' bad values; metal: one call with Z0 = 0.06 (note expected).
program check_cesam
  use mod_kind
  use mod_donnees, only: alpha, tau_max, x0, z0
  use mod_variables, only: age, model_num
  use mod_atm, only: trampedach, rad, tau_min, tau, m_atm, r_atm
  implicit none
  character(len=16) :: mode
  real(dp) :: t, dtdtau, dtdteff, dtdg, ro, drg, drt, f, df, d2f
  real(dp), parameter :: gsun = 1.32712438d26/6.9599d10**2
  call get_command_argument(1, mode)
  select case (mode)
  case ('eddington')
    call eddington
  case ('grid')
    call grid
  case ('alpha')
    call alpha_mode
  case ('run')
    call trampedach(0.5d0, 5777d0, 10**4.438d0, t, dtdtau, dtdteff, dtdg, ro, drg, drt, f, df, d2f)
    stop
  case ('badteff')
    call trampedach(0.5d0, -5777d0, 10**4.438d0, t, dtdtau, dtdteff, dtdg, ro, drg, drt, f, df, d2f)
    stop
  case ('badg')
    call trampedach(0.5d0, 5777d0, 0d0, t, dtdtau, dtdteff, dtdg, ro, drg, drt, f, df, d2f)
    stop
  case ('metal')
    z0 = 0.06d0
    x0 = 0.68d0
    call trampedach(0.5d0, 5777d0, 10**4.438d0, t, dtdtau, dtdteff, dtdg, ro, drg, drt, f, df, d2f)
    stop
  case default
    print '(2a)', 'check_cesam: unknown mode ', trim(mode)
    stop 2
  end select
  call summary(10)

contains

  logical function near(a, b, tol)
    real(dp), intent(in) :: a, b, tol
    near = abs(a - b) <= tol*max(abs(a), abs(b), tiny(a))
  end function near

  subroutine law(tu, te, g)
    real(dp), intent(in) :: tu, te, g
    call trampedach(tu, te, g, t, dtdtau, dtdteff, dtdg, ro, drg, drt, f, df, d2f)
  end subroutine law

  subroutine eddington
    real(dp) :: taus(5), te(3), lg(3), tt
    integer :: i, j
    logical :: good
    taus = [1d-4, 3d-3, 0.4d0, 2d0/3d0, 15d0]
    te = [5777d0, 4300d0, 6700d0]
    lg = [4.438d0, 2.5d0, 4.3d0]
    tau_max = 0.5d0
    call check(.not. rad .and. tau_min < 0, 'rad and tau_min not set before the first call')
    do i = 1, 3
      do j = 1, 5
        call law(taus(j), te(i), 10**lg(i))
        tt = te(i)*(0.75d0*(taus(j) + 2d0/3d0))**0.25d0
        good = near(f, taus(j) + 2d0/3d0, 1d-15) .and. df == 1 .and. d2f == 0
        call check(good, 'eddington: f = tau + 2/3, f'' = 1, f'''' = 0')
        call check(near(t, tt, 1d-14), 'eddington: T = Teff (3/4 (tau + 2/3))**(1/4)')
        call check(near(dtdtau, tt/(4*(taus(j) + 2d0/3d0)), 1d-14), 'eddington: dT/dtau = T/(4 f)')
        call check(near(dtdteff, tt/te(i), 1d-14), 'eddington: dT/dTeff = T/Teff')
        call check(dtdg == 0, 'eddington: dT/dg = 0')
        call check(ro == 3.55d-9 .and. drg == 0 .and. drt == 0, 'eddington: ro_ext = 3.55e-9, no partials')
      end do
    end do
    call check(rad, 'rad = .TRUE. (purely radiative: the gradient times df_tau in the atmosphere)')
    call check(tau_min == 1d-4, 'tau_min = 1e-4')
    call check(tau_max == 0.8d0, 'TAU_MAX = 0.5 raised to 0.8, as edding does')
    call check(alpha == 1.8d0, 'alpha untouched without TRAMPEDACH_CESAM_ALPHA')
  end subroutine eddington

  subroutine grid
    real(dp) :: taus(6), te(4), lg(4), h, tp, tm, dp1, g, taueff, tn, ta, t0, f0, df0, d2f0
    real(dp) :: fp, fm, dfp, dfm, tq, nan
    integer :: i, j, ierr, it
    logical :: good
    taus = [2.3d-4, 7.7d-3, 0.137d0, 0.61d0, 1.93d0, 13.1d0]
    te = [5777d0, 4820d0, 6310d0, 5110d0]
    lg = [4.438d0, 4.61d0, 4.21d0, 3.47d0]
    do i = 1, 4
      g = 10**lg(i)
      do j = 1, 6
        call law(taus(j), te(i), g)
        tq = te(i)*(0.75d0*f)**0.25d0
        call check(near(t, tq, 1d-13), 'grid: T**4 = 3/4 Teff**4 f_tau')
        dp1 = dtdtau
        t0 = t; f0 = f; df0 = df; d2f0 = d2f
        ! in tau
        h = 1d-6*taus(j)
        call law(taus(j) + h, te(i), g); tp = t; fp = f; dfp = df
        call law(taus(j) - h, te(i), g); tm = t; fm = f; dfm = df
        call check(near(dp1, (tp - tm)/(2*h), 1d-6), 'grid: dT/dtau against a centred difference')
        call check(near(df0, (fp - fm)/(2*h), 1d-6), 'grid: df_tau against a centred difference of f_tau')
        call check(abs(d2f0 - (dfp - dfm)/(2*h)) <= 1d-5*max(abs(d2f0), 1d-3/taus(j)), &
          'grid: d2f_tau against a centred difference of df_tau')
        call check(near(dp1, t0/(4*f0)*df0, 1d-12), 'grid: dT/dtau = T f''/(4 f)')
        ! in Teff
        call law(taus(j), te(i), g)
        dp1 = dtdteff
        h = 1d-5*te(i)
        call law(taus(j), te(i) + h, g); tp = t
        call law(taus(j), te(i) - h, g); tm = t
        call check(near(dp1, (tp - tm)/(2*h), 1d-6), 'grid: dT/dTeff against a centred difference')
        ! in g (cgs, not log g)
        call law(taus(j), te(i), g)
        dp1 = dtdg
        h = 1d-6*g
        call law(taus(j), te(i), g + h); tp = t
        call law(taus(j), te(i), g - h); tm = t
        call check(abs(dp1 - (tp - tm)/(2*h))*g <= 1d-7*t0, 'grid: dT/dg against a centred difference')
      end do
      ! The photosphere: T = Teff at TAU_OF_T's tau_eff, and CESAM's taueff
      ! (Newton from 2/3 on the law, to 1e-4) finds it.
      call tau_of_t(te(i), lg(i), te(i), taueff, ierr)
      call law(taueff, te(i), g)
      call check(ierr == 0 .and. near(t, te(i), 1d-12), 'grid: T(tau_eff) = Teff')
      call check(abs(taueff - 2d0/3d0) > 0.05d0, 'grid: tau_eff is not 2/3')
      tn = 2d0/3d0
      do it = 1, 30
        call law(tn, te(i), g)
        ta = (t - te(i))/dtdtau
        tn = tn - ta
        if (abs(ta) < 1d-4) exit
      end do
      call check(abs(tn - taueff) < 1d-6, 'grid: CESAM''s taueff iteration converges to tau_eff')
    end do
    ! A tau that is not a positive number (CESAM's outer limit passes its
    ! undefined local tau, and uses only ro_ext): answered at tau_min.
    call law(tau_min, 5777d0, 10**4.438d0)
    t0 = t; f0 = f
    nan = -1
    nan = sqrt(nan)
    call law(0d0, 5777d0, 10**4.438d0)
    good = t == t0 .and. f == f0 .and. ro == 3.55d-9
    call law(nan, 5777d0, 10**4.438d0)
    good = good .and. t == t0 .and. f == f0
    call law(-3d0, 5777d0, 10**4.438d0)
    call check(good .and. t == t0 .and. ro == 3.55d-9, 'grid: tau = 0, NaN, -3 answered at tau_min')
    call check(rad .and. tau_min == 1d-4 .and. tau_max == 20, 'grid: rad, tau_min = 1e-4, TAU_MAX kept')
    call check(alpha == 1.8d0, 'grid: alpha untouched without TRAMPEDACH_CESAM_ALPHA')
  end subroutine grid

  subroutine alpha_mode
    real(dp) :: a, g, te(5), lg(5), rs, al(5), ta(5)
    real(dp) :: agel(5), tel(5), lgl(5), alp(5), tal(5)
    integer :: i, ierr, ier, ios, u, n, nc, k, ie(5), mdl(5), iel(5)
    character(len=256) :: logf, line
    te = [5777d0, 4820d0, 6310d0, 3300d0, 5600d0]
    lg = [4.438d0, 4.61d0, 4.21d0, 1.2d0, 4.3d0]
    ! Model k is computed while model_num = k - 1 (CESAM numbers a model
    ! once it is accepted): two calls per model here, the second one's
    ! Teff, g and alpha are the model's.
    do i = 1, 5
      g = 10**lg(i)
      model_num = i - 2
      age = 10d0*max(i - 2, 0)
      call law(0.3d0, te(i) - 50, g*1.01d0)
      call law(1.2d0, te(i), g)
      call alpha_interp(te(i), lg(i), a, ierr)
      call check(near(alpha, 1.0355d0*a, 1d-15), 'alpha = 1.0355 ALPHA_INTERP(Teff, log g) at the call''s Teff, g')
      al(i) = alpha
      call tau_of_t(te(i), lg(i), te(i), ta(i), ier)
      ie(i) = max(ierr, ier)
      ! CESAM's dummy call at a restart sets nothing.
      call law(1d0, 6d3, 5d4)
      call check(alpha == al(i), 'CESAM''s dummy call tdetau(1, 6000, 5e4) sets no alpha')
      ! The listing after a model: the law at each atmosphere point with its
      ! own gravity G M m/r**2 (cesam.f), in order; no alpha from them.
      allocate(tau(3), m_atm(3), r_atm(3))
      tau = [20d0, 0.6d0, 1d-4]
      m_atm = 1
      rs = sqrt(gsun/g)
      r_atm = [rs*0.999d0, rs, rs*1.003d0]
      do k = 1, 3
        call law(tau(k), te(i), gsun*m_atm(k)/r_atm(k)**2)
      end do
      call check(alpha == al(i), 'the listing''s calls at each point''s gravity set no alpha')
      deallocate(tau, m_atm, r_atm)
    end do
    ! The next model number: the last model's line is written.
    model_num = 4
    age = 40
    call law(0.5d0, 5600d0, 10**4.3d0)
    call get_environment_variable('TRAMPEDACH_CESAM_LOG', logf)
    open(newunit=u, file=trim(logf), status='old', action='read')
    n = 0
    nc = 0
    do
      read(u, '(a)', iostat=ios) line
      if (ios /= 0) exit
      if (line(1:1) == '#') then
        nc = nc + 1
      else if (n < 5) then
        n = n + 1
        read(line, *) mdl(n), agel(n), tel(n), lgl(n), alp(n), tal(n), iel(n)
      else
        n = n + 1
      end if
    end do
    close(u)
    call check(nc == 3 .and. n == 5, 'the log: 3 comment lines, then one line per model (5)')
    do i = 1, min(n, 5)
      call check(mdl(i) == i - 1 .and. agel(i) == 10*(i - 1), 'the log: the model''s number and age')
      call check(abs(tel(i) - te(i)) < 1d-6 .and. abs(lgl(i) - lg(i)) < 1d-8, 'the log: the last call''s Teff, log g')
      call check(abs(alp(i) - al(i)) < 1d-9, 'the log: alpha')
      call check(abs(tal(i) - ta(i)) < 1d-9, 'the log: tau_eff = TAU_OF_T(Teff, log g, Teff)')
      call check(iel(i) == ie(i), 'the log: IERR (1 outside the grid)')
    end do
    call check(ie(4) == 1 .and. ie(1) == 0, 'the fourth model is outside the grid, the first inside')
    call check(rad .and. tau_min == 1d-4, 'alpha: rad, tau_min')
  end subroutine alpha_mode

end program check_cesam
