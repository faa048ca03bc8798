! trampedach_mesa_proc.inc: the procedures of the trampedach drop-in for
! MESA (release 26.4.1), included after `contains` in your run_star_extras
! module (trampedach_mesa_def.inc before it). See docs/mesa.md.
!
! Public entry points (everything else is its helpers):
!   trampedach_mesa_setup(id, ierr)        in extras_controls: sets the three
!       use_other_* flags and their procedure pointers (alpha_mlt,
!       surface_PT, gradr_factor); checks the mode
!   trampedach_mesa_update(id, ierr)       in extras_start_step and
!       extras_check_model: the step's (Teff, g), alpha and tau_base
!   trampedach_mesa_how_many_history(id)   number of history columns (3)
!   trampedach_mesa_history(id, names, vals, ierr)  fills names(1:3), vals(1:3)
!
! What is frozen for a step: the star's (Teff, g) is read by each update,
! and alpha, tau_base (where T = Teff) and the q(tau) of the gradient
! factor and of the photosphere come from that point. Inside the Newton
! iterations of a step they do not move, so no partial is missing from
! MESA's Jacobian (as in hydro_Ttau).

  subroutine trampedach_mesa_setup(id, ierr)
    integer, intent(in) :: id
    integer, intent(out) :: ierr
    type(star_info), pointer :: s
    type(trampedach_mesa_point) :: p
    call star_ptr(id, s, ierr)
    if (ierr /= 0) return
    call trampedach_mesa_check_mode(s, ierr)
    if (ierr /= 0) return
    s% use_other_alpha_mlt = .true.
    s% use_other_surface_PT = .true.
    s% use_other_gradr_factor = .true.
    s% other_alpha_mlt => trampedach_mesa_alpha_mlt
    s% other_surface_PT => trampedach_mesa_surface_PT
    s% other_gradr_factor => trampedach_mesa_gradr_factor
    trampedach_mesa_state(id) = p
    ! hydro_Ttau's setup: the Sun's point (5772 K, g = 27437 cm/s^2) until the
    ! first update, its root from the guess log10 tau = -0.3.
    if (trampedach_mesa_mode(s) == trampedach_mesa_hydro_ttau) &
         call trampedach_mesa_set_point(s, 5772d0, log10(27437d0), ierr)
  end subroutine trampedach_mesa_setup

  ! The step's point: MESA's Teff and photosphere log g (as hydro_Ttau reads
  ! them; MESA sets both together, Teff < 0 until it has), else the
  ! outermost cell's.
  subroutine trampedach_mesa_update(id, ierr)
    integer, intent(in) :: id
    integer, intent(out) :: ierr
    type(star_info), pointer :: s
    real(dp) :: teff, logg
    call star_ptr(id, s, ierr)
    if (ierr /= 0) return
    call trampedach_mesa_check_mode(s, ierr)
    if (ierr /= 0) return
    if (s% Teff > 0) then
      teff = s% Teff
      logg = s% photosphere_logg
    else
      call trampedach_mesa_surface(s, teff, logg)
    end if
    call trampedach_mesa_set_point(s, teff, logg, ierr)
  end subroutine trampedach_mesa_update

  integer function trampedach_mesa_how_many_history(id)
    integer, intent(in) :: id
    trampedach_mesa_how_many_history = 3
  end function trampedach_mesa_how_many_history

  subroutine trampedach_mesa_history(id, names, vals, ierr)
    integer, intent(in) :: id
    character(len=*), intent(inout) :: names(:)
    real(dp), intent(inout) :: vals(:)
    integer, intent(out) :: ierr
    ierr = 0
    if (size(names) < 3 .or. size(vals) < 3 .or. id < 1 .or. id > max_star_handles) then
      ierr = -1
      return
    end if
    names(1) = 'alpha'         ! the alpha in use: calibrated, times the factor
    vals(1) = trampedach_mesa_state(id)% alpha
    names(2) = 'tau_base'      ! the photosphere's optical depth, T = Teff there
    vals(2) = trampedach_mesa_state(id)% tau_base
    names(3) = 'outside_grid'  ! 1 when (Teff, g) is outside the simulations' grid
    vals(3) = trampedach_mesa_state(id)% outside
  end subroutine trampedach_mesa_history

  integer function trampedach_mesa_mode(s)
    type(star_info), pointer :: s
    trampedach_mesa_mode = s% x_integer_ctrl(trampedach_mesa_mode_slot)
  end function trampedach_mesa_mode

  subroutine trampedach_mesa_check_mode(s, ierr)
    type(star_info), pointer :: s
    integer, intent(out) :: ierr
    integer :: m
    ierr = 0
    m = trampedach_mesa_mode(s)
    if (m == trampedach_mesa_photosphere .or. m == trampedach_mesa_atmosphere &
         .or. m == trampedach_mesa_hydro_ttau) return
    write (*, '(a,i0,a,i0,a)') 'trampedach: x_integer_ctrl(', trampedach_mesa_mode_slot, ') = ', m, &
         ' is no mode: 0 the photosphere, 1 the integrated atmosphere, 2 hydro_Ttau''s boundary'
    ierr = -1
  end subroutine trampedach_mesa_check_mode

  ! Alpha and tau_base at (teff, logg), for MESA and for the step's hooks.
  subroutine trampedach_mesa_set_point(s, teff, logg, ierr)
    use trampedach, only: alpha_interp, tau_of_t, ttau_int
    type(star_info), pointer :: s
    real(dp), intent(in) :: teff, logg
    integer, intent(out) :: ierr
    type(trampedach_mesa_point) :: p
    real(dp) :: alpha, factor
    integer(ttau_int) :: e
    ierr = 0
    p = trampedach_mesa_state(s% id)
    p% teff = teff
    p% logg = logg
    call alpha_interp(teff, logg, alpha, e)
    if (e >= 0) then
      p% outside = merge(1, 0, e > 0)
      if (trampedach_mesa_mode(s) == trampedach_mesa_hydro_ttau) then
        call trampedach_mesa_hydro_root(p, e)
      else
        call tau_of_t(teff, logg, teff, p% tau_base, e)
      end if
    end if
    if (e < 0) then
      call trampedach_mesa_failed(s, ierr)
      return
    end if
    factor = s% x_ctrl(trampedach_mesa_alpha_slot)
    if (factor <= 0) factor = 1
    p% alpha = alpha * factor
    p% set = .true.
    trampedach_mesa_state(s% id) = p
    s% mixing_length_alpha = p% alpha
    s% tau_base = p% tau_base
  end subroutine trampedach_mesa_set_point

  ! The step's point; made from the star on the first call if a hook comes
  ! before any update.
  subroutine trampedach_mesa_get_point(s, p, ierr)
    type(star_info), pointer :: s
    type(trampedach_mesa_point), intent(out) :: p
    integer, intent(out) :: ierr
    ierr = 0
    if (.not. trampedach_mesa_state(s% id)% set) call trampedach_mesa_update(s% id, ierr)
    p = trampedach_mesa_state(s% id)
  end subroutine trampedach_mesa_get_point

  ! A negative IERR of the library: MESA retries the step.
  subroutine trampedach_mesa_failed(s, ierr)
    use trampedach, only: ttau_errmsg
    type(star_info), pointer :: s
    integer, intent(out) :: ierr
    character(len=256) :: msg
    ierr = -1
    if (s% report_ierr) then
      call ttau_errmsg(msg)
      write (*, '(a)') 'trampedach: '//trim(msg)
    end if
  end subroutine trampedach_mesa_failed

  ! Teff (K) and log10 g (cgs) of the outermost cell: L and r of the
  ! current iterate.
  subroutine trampedach_mesa_surface(s, teff, logg)
    use const_def, only: pi, boltz_sigma
    type(star_info), pointer :: s
    real(dp), intent(out) :: teff, logg
    teff = (s% L(1) / (4 * pi * boltz_sigma * s% r(1)**2))**0.25_dp
    logg = log10(s% cgrav(1) * s% m(1) / s% r(1)**2)
  end subroutine trampedach_mesa_surface

  ! other_alpha_mlt: the step's alpha in every zone.
  subroutine trampedach_mesa_alpha_mlt(id, ierr)
    integer, intent(in) :: id
    integer, intent(out) :: ierr
    type(star_info), pointer :: s
    type(trampedach_mesa_point) :: p
    call star_ptr(id, s, ierr)
    if (ierr /= 0) return
    call trampedach_mesa_get_point(s, p, ierr)
    if (ierr /= 0) return
    s% alpha_mlt(1:s% nz) = p% alpha
  end subroutine trampedach_mesa_alpha_mlt

  ! other_gradr_factor: 1 + dq/dtau at each zone's optical depth, with the
  ! step's q(tau), so that the envelope follows the boundary's T(tau).
  subroutine trampedach_mesa_gradr_factor(id, ierr)
    use trampedach, only: ttau_gradr_factor, ttau_int
    integer, intent(in) :: id
    integer, intent(out) :: ierr
    type(star_info), pointer :: s
    type(trampedach_mesa_point) :: p
    real(dp) :: f
    integer(ttau_int) :: e
    integer :: k
    call star_ptr(id, s, ierr)
    if (ierr /= 0) return
    call trampedach_mesa_get_point(s, p, ierr)
    if (ierr /= 0) return
    do k = 1, s% nz
      if (trampedach_mesa_mode(s) == trampedach_mesa_hydro_ttau) then
        call trampedach_mesa_hydro_gradr(p, s% tau(k), f, e)
      else
        call ttau_gradr_factor(p% teff, p% logg, s% tau(k), f, e)
      end if
      if (e < 0) then
        call trampedach_mesa_failed(s, ierr)
        return
      end if
      s% gradr_factor(k) = f
    end do
  end subroutine trampedach_mesa_gradr_factor

  ! other_surface_PT: ln T and ln P (gas plus radiation) at tau_surf =
  ! tau_factor tau_base, and their partials in L, ln R, ln M and ln kappa,
  ! kappa being cell 1's opacity.
  !
  ! The chain rule, with Teff = (L / (4 pi sigma R^2))^(1/4), g = G M / R^2:
  !   dX/dL = (dX/d ln Teff) / (4 L),  dX/d ln R = -(dX/d ln Teff)/2 - 2 dX/d ln g,
  !   dX/d ln M = dX/d ln g.
  subroutine trampedach_mesa_surface_PT(id, skip_partials, &
       lnT_surf, dlnT_dL, dlnT_dlnR, dlnT_dlnM, dlnT_dlnkap, &
       lnP_surf, dlnP_dL, dlnP_dlnR, dlnP_dlnM, dlnP_dlnkap, ierr)
    integer, intent(in) :: id
    logical, intent(in) :: skip_partials
    real(dp), intent(out) :: lnT_surf, dlnT_dL, dlnT_dlnR, dlnT_dlnM, dlnT_dlnkap, &
         lnP_surf, dlnP_dL, dlnP_dlnR, dlnP_dlnM, dlnP_dlnkap
    integer, intent(out) :: ierr
    type(star_info), pointer :: s
    type(trampedach_mesa_point) :: p
    real(dp) :: teff, logg, tau_surf, d(5)
    lnT_surf = 0; lnP_surf = 0
    dlnT_dL = 0; dlnT_dlnR = 0; dlnT_dlnM = 0; dlnT_dlnkap = 0
    dlnP_dL = 0; dlnP_dlnR = 0; dlnP_dlnM = 0; dlnP_dlnkap = 0
    call star_ptr(id, s, ierr)
    if (ierr /= 0) return
    call trampedach_mesa_get_point(s, p, ierr)
    if (ierr /= 0) return
    tau_surf = s% tau_factor * s% tau_base
    if (trampedach_mesa_mode(s) == trampedach_mesa_hydro_ttau) then
      call trampedach_mesa_hydro_pt(s, p, tau_surf, skip_partials, &
           lnT_surf, dlnT_dL, dlnT_dlnR, dlnP_dlnM, lnP_surf, dlnP_dL, dlnP_dlnR, dlnP_dlnkap, ierr)
      return
    end if
    call trampedach_mesa_surface(s, teff, logg)
    ! d: d ln T/d ln Teff, d ln T/d ln g, d ln P/d ln Teff, d ln P/d ln g,
    ! d ln P/d ln kappa.
    if (trampedach_mesa_mode(s) == trampedach_mesa_atmosphere) then
      call trampedach_mesa_integrated_pt(s, teff, logg, tau_surf, lnT_surf, lnP_surf, d, ierr)
    else
      call trampedach_mesa_photosphere_pt(s, p, teff, logg, tau_surf, lnT_surf, lnP_surf, d, ierr)
    end if
    if (ierr /= 0 .or. skip_partials) return
    dlnT_dL = d(1) / (4 * s% L(1))
    dlnT_dlnR = -d(1) / 2 - 2 * d(2)
    dlnT_dlnM = d(2)
    dlnP_dL = d(3) / (4 * s% L(1))
    dlnP_dlnR = -d(3) / 2 - 2 * d(4)
    dlnP_dlnM = d(4)
    dlnP_dlnkap = d(5)
  end subroutine trampedach_mesa_surface_PT

  ! The photosphere (mode 0): P = tau g / kappa + a T(0)^4 / 3 with cell 1's
  ! kappa, T from the relation, q from the step's point. TTAU_PHOTOSPHERE at
  ! that point gives P and T, and P_hyd / P as -dlnP/dln kappa; the
  ! radiation term is a T(0)^4 / 3 itself (1 - P_hyd / P would lose its
  ! digits where it is 1e-8 of P). The iterate's g scales P_hyd, its Teff^4
  ! the radiation term, its Teff T.
  subroutine trampedach_mesa_photosphere_pt(s, p, teff, logg, tau, lnT, lnP, d, ierr)
    use const_def, only: crad
    use trampedach, only: ttau_photosphere, t_of_tau, ttau_int
    type(star_info), pointer :: s
    type(trampedach_mesa_point), intent(in) :: p
    real(dp), intent(in) :: teff, logg, tau
    real(dp), intent(out) :: lnT, lnP, d(5)
    integer, intent(out) :: ierr
    real(dp) :: lnp0, lnt0, dp0(5), t0, dt0, p_hyd, p_rad
    real(dp), parameter :: tau_top = 1d-30
    integer(ttau_int) :: e
    ierr = 0
    lnT = 0; lnP = 0; d = 0
    call ttau_photosphere(p% teff, p% logg, tau, s% opacity(1), lnp0, lnt0, dp0(1), dp0(2), dp0(3), dp0(4), dp0(5), e)
    if (e >= 0) call t_of_tau(p% teff, p% logg, tau_top, t0, dt0, e)
    if (e < 0) then
      call trampedach_mesa_failed(s, ierr)
      return
    end if
    p_hyd = -dp0(3) * exp(lnp0) * 10**(logg - p% logg)
    p_rad = crad * t0**4 / 3 * (teff / p% teff)**4
    lnP = log(p_hyd + p_rad)
    lnT = lnt0 + log(teff / p% teff)
    d(1) = 1
    d(2) = 0
    d(3) = 4 * p_rad / (p_hyd + p_rad)
    d(4) = p_hyd / (p_hyd + p_rad)
    d(5) = -d(4)
  end subroutine trampedach_mesa_photosphere_pt

  ! The atmosphere integrated from tau -> 0 with MESA's EOS and opacity
  ! (mode 1, TTAU_ATMOSPHERE), at the iterate's (Teff, g): its partials
  ! include q's dependence on them, so nothing needs to be frozen. MESA's P
  ! includes radiation, and so does the library's: its integration starts
  ! at P(0) = a T(0)^4 / 3, the radiation pressure at tau -> 0 (the library's
  ! default, TTAU_SET_ATMOSPHERE's PRAD_TOP = 1), with the exact partials of
  ! P(0)'s dependence on Teff and g, along the column too; the EOS gets
  ! P - a T^4 / 3. d ln P/d ln kappa = 0: MESA multiplies it by cell 1's
  ! kappa partials, and the integrated pressure does not depend on cell 1's
  ! opacity, as MESA's own atm_T_tau_varying returns 0 there.
  subroutine trampedach_mesa_integrated_pt(s, teff, logg, tau, lnT, lnP, d, ierr)
    use, intrinsic :: iso_c_binding, only: c_loc
    use trampedach, only: ttau_atmosphere, ttau_int
    type(star_info), pointer :: s
    real(dp), intent(in) :: teff, logg, tau
    real(dp), intent(out) :: lnT, lnP, d(5)
    integer, intent(out) :: ierr
    type(trampedach_mesa_kap_data), target :: kd
    real(dp) :: dlnp_dlnkap
    integer(ttau_int) :: e
    ierr = 0
    lnT = 0; lnP = 0; d = 0
    kd% id = s% id
    call ttau_atmosphere(teff, logg, tau, trampedach_mesa_kap, c_loc(kd), lnP, lnT, &
         d(3), d(4), dlnp_dlnkap, d(1), d(2), e)
    if (e < 0) then
      call trampedach_mesa_failed(s, ierr)
      return
    end if
    d(5) = 0
  end subroutine trampedach_mesa_integrated_pt

  ! The opacity routine of the integrated boundary: MESA's EOS and opacity
  ! for the surface composition at (ln P, ln T), P the total pressure, kappa's
  ! partials converted from (rho, T) to (P, T) with the EOS's chiRho and chiT.
  subroutine trampedach_mesa_kap(lnp, lnt, kdata, kappa, dlnkap_dlnp, dlnkap_dlnt, ierr) bind(C)
    use, intrinsic :: iso_c_binding, only: c_double, c_ptr, c_f_pointer
    use const_def, only: crad, ln10
    use eos_def, only: num_eos_basic_results, num_eos_d_dxa_results, i_lnfree_e, i_eta, i_chiRho, i_chiT
    use kap_def, only: num_kap_fracs
    use star_lib, only: star_solve_eos_given_PgasT_auto, star_get_kap
    use trampedach, only: ttau_int
    real(c_double), intent(in) :: lnp, lnt
    type(c_ptr), value :: kdata
    real(c_double), intent(out) :: kappa, dlnkap_dlnp, dlnkap_dlnt
    integer(ttau_int), intent(out) :: ierr
    type(trampedach_mesa_kap_data), pointer :: kd
    type(star_info), pointer :: s
    real(dp), pointer :: xa(:)
    real(dp) :: p, pgas, logt, logrho, kap, dlnkap_dlnrho, dlnkap_dlnt_rho, kap_fracs(num_kap_fracs)
    real(dp), dimension(num_eos_basic_results) :: res, dres_dlnrho, dres_dlnt
    real(dp), allocatable :: dres_dxa(:, :)
    integer :: mesa_ierr
    kappa = 0; dlnkap_dlnp = 0; dlnkap_dlnt = 0
    call c_f_pointer(kdata, kd)
    call star_ptr(kd% id, s, mesa_ierr)
    ierr = mesa_ierr
    if (mesa_ierr /= 0) return
    p = exp(lnp)
    pgas = p - crad * exp(4 * lnt) / 3
    if (pgas <= 0) then
      ierr = 1
      return
    end if
    logt = lnt / ln10
    xa => s% xa(:, 1)
    allocate (dres_dxa(num_eos_d_dxa_results, s% species))
    call star_solve_eos_given_PgasT_auto(kd% id, 0, xa, logt, log10(pgas), 1d-12, 1d-12, &
         logrho, res, dres_dlnrho, dres_dlnt, dres_dxa, mesa_ierr)
    if (mesa_ierr /= 0) then
      ierr = 2
      return
    end if
    call star_get_kap(kd% id, 0, s% zbar(1), xa, logrho, logt, &
         res(i_lnfree_e), dres_dlnrho(i_lnfree_e), dres_dlnt(i_lnfree_e), &
         res(i_eta), dres_dlnrho(i_eta), dres_dlnt(i_eta), &
         kap_fracs, kap, dlnkap_dlnrho, dlnkap_dlnt_rho, mesa_ierr)
    if (mesa_ierr /= 0) then
      ierr = 3
      return
    end if
    kappa = kap
    ! At constant T: d ln rho = d ln P / chiRho.
    dlnkap_dlnp = dlnkap_dlnrho / res(i_chiRho)
    ! At constant P: d ln rho / d ln T = -chiT / chiRho.
    dlnkap_dlnt = dlnkap_dlnt_rho - dlnkap_dlnrho * res(i_chiT) / res(i_chiRho)
  end subroutine trampedach_mesa_kap

  ! ---- Mode 2: hydro_Ttau's boundary as hydro_Ttau computes it. ----
  ! Written from hydro_Ttau's recipe (MESA-contrib hooks/hydro_Ttau, its
  ! README and docs/mesa.md's table); no hydro_Ttau code is in here.

  ! tau_base as hydro_Ttau finds it: the root of q(x) + 10^x - 4/3 in x =
  ! log10 tau by Newton steps from the previous root (the first from -0.3),
  ! stopping as soon as |f| < max(1e-9, 1e-9 |df/dx|) without the last step,
  ! as MESA's safe_root_with_guess with hydro_Ttau's epsx = epsy = 1e-9.
  ! Where that would not converge (|f| grows, df/dx = 0, 100 steps) MESA
  ! falls back to bisection-like bracketing; here the exact root is taken.
  subroutine trampedach_mesa_hydro_root(p, e)
    use const_def, only: ln10
    use trampedach, only: hopf_q, tau_of_t, ttau_int
    type(trampedach_mesa_point), intent(inout) :: p
    integer(ttau_int), intent(out) :: e
    real(dp) :: x, tau, q, dqdtau, y, dydx, absy_prev
    integer :: i
    x = p% log_tau_guess
    absy_prev = 0
    do i = 1, 100
      tau = 10**x
      call hopf_q(p% teff, p% logg, tau, q, dqdtau, e)
      if (e < 0) return
      y = q + tau - 4 / 3d0
      dydx = (dqdtau + 1) * tau * ln10
      if (abs(y) < max(1d-9, abs(dydx) * 1d-9)) then
        p% log_tau_guess = x
        p% tau_base = 10**x
        return
      end if
      if (.not. abs(dydx) > 0 .or. (i > 1 .and. abs(y) > absy_prev)) exit  ! (dydx = 0)
      absy_prev = abs(y)
      x = x - y / dydx
    end do
    call tau_of_t(p% teff, p% logg, p% teff, p% tau_base, e)
    p% log_tau_guess = log10(p% tau_base)
  end subroutine trampedach_mesa_hydro_root

  ! 1 + dq/dtau as hydro_Ttau has it: the library's inside the table; below
  ! its top (log10 tau < -4.5 in TtauFeH0.dat) q is the top's, and dq/dtau
  ! the top's slope in log10 tau over ln(10) tau (MESA's interpolant clips x
  ! to the table, and hydro_Ttau divides its slope by the zone's tau).
  subroutine trampedach_mesa_hydro_gradr(p, tau, f, e)
    use trampedach, only: hopf_q, ttau_int
    type(trampedach_mesa_point), intent(in) :: p
    real(dp), intent(in) :: tau
    real(dp), intent(out) :: f
    integer(ttau_int), intent(out) :: e
    real(dp), parameter :: log_tau_top = -4.5_dp
    real(dp) :: q, dqdtau, tau_top
    if (log10(tau) >= log_tau_top) then
      call hopf_q(p% teff, p% logg, tau, q, dqdtau, e)
    else
      ! Just inside the top: the library's slope there is the node's.
      tau_top = 10**log_tau_top * (1 + 4 * epsilon(1d0))
      call hopf_q(p% teff, p% logg, tau_top, q, dqdtau, e)
      dqdtau = dqdtau * tau_top / tau
    end if
    f = 1 + dqdtau
  end subroutine trampedach_mesa_hydro_gradr

  ! hydro_Ttau's boundary: T^4 = 3/4 Teff^4 (tau + q(tau)) with MESA's
  ! s% Teff (the photosphere's, which MESA sets from the iterate just before
  ! this hook), and P = tau g / kappa + q(tau) L / (4 pi c R^2), the
  ! radiation term with q at tau_surf; q from the step's point. Partials as
  ! hydro_Ttau's: T as Teff = (L / (4 pi sigma R^2))^(1/4) would move.
  subroutine trampedach_mesa_hydro_pt(s, p, tau, skip_partials, &
       lnT, dlnT_dL, dlnT_dlnR, dlnP_dlnM, lnP, dlnP_dL, dlnP_dlnR, dlnP_dlnkap, ierr)
    use const_def, only: pi, clight
    use trampedach, only: hopf_q, ttau_int
    type(star_info), pointer :: s
    type(trampedach_mesa_point), intent(in) :: p
    real(dp), intent(in) :: tau
    logical, intent(in) :: skip_partials
    real(dp), intent(out) :: lnT, dlnT_dL, dlnT_dlnR, dlnP_dlnM, lnP, dlnP_dL, dlnP_dlnR, dlnP_dlnkap
    integer, intent(out) :: ierr
    real(dp) :: teff, logg, q, dqdtau, grav, p_hyd, p_rad, f_rad
    integer(ttau_int) :: e
    ierr = 0
    if (s% Teff > 0) then
      teff = s% Teff
    else
      call trampedach_mesa_surface(s, teff, logg)
    end if
    call hopf_q(p% teff, p% logg, tau, q, dqdtau, e)
    if (e < 0) then
      call trampedach_mesa_failed(s, ierr)
      return
    end if
    grav = s% cgrav(1) * s% m(1) / s% r(1)**2
    p_hyd = tau * grav / s% opacity(1)
    p_rad = q * s% L(1) / (4 * pi * clight * s% r(1)**2)
    lnP = log(p_hyd + p_rad)
    lnT = log(0.75_dp * teff**4 * (tau + q)) / 4
    if (skip_partials) return
    f_rad = p_rad / (p_hyd + p_rad)
    dlnT_dL = 1 / (4 * s% L(1))
    dlnT_dlnR = -0.5_dp
    dlnP_dL = f_rad / s% L(1)
    dlnP_dlnR = -2
    dlnP_dlnM = p_hyd / (p_hyd + p_rad)
    dlnP_dlnkap = -dlnP_dlnM
  end subroutine trampedach_mesa_hydro_pt
