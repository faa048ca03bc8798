! trampedach in MESA: the calibrated mixing length and the simulations'
! T(tau) relation at the outer boundary and through the envelope, as
! MESA-contrib's hydro_Ttau uses them, with a second, integrated boundary.
!
! Written for MESA release 26.4.1 (its star/other hooks, its star_data
! fields, star/job/standard_run_star_extras.inc's procedure list). Not run
! inside MESA here: `make test` compiles it against stand-ins of the MESA
! modules (examples/mesa/standin) and checks every hook on stand-in stars.
!
! Controls it reads (inlist_project):
!   x_ctrl(1)          factor on the calibrated alpha (0, MESA's default, means 1)
!   x_integer_ctrl(1)  outer boundary: 0 the photosphere (hydro_Ttau's), 1 the
!                      atmosphere integrated with MESA's EOS and opacity
!
! What is frozen for a step: the star's (Teff, g) is read once per step (at
! startup and after each converged step, extras_check_model, as hydro_Ttau
! does), and alpha, tau_base (where T = Teff), the q(tau) of the gradient
! factor and the q(tau) of the photosphere come from that point. Inside
! the Newton iterations of a step they do not move, so no partial is
! missing from MESA's Jacobian.
module run_star_extras
  use, intrinsic :: iso_c_binding, only: c_double, c_ptr, c_loc, c_f_pointer
  use const_def, only: dp, pi, ln10, boltz_sigma, crad
  use star_def
  use trampedach, only: alpha_interp, tau_of_t, t_of_tau, t_of_tau_d, ttau_photosphere, ttau_atmosphere, &
       ttau_gradr_factor, ttau_errmsg, ttau_int, ttau_set_atmosphere
  implicit none
  private
  public :: extras_controls

  ! The choices of x_integer_ctrl(1).
  integer, parameter, public :: boundary_photosphere = 0, boundary_atmosphere = 1

  ! What one step uses, per star.
  type :: step_point
    logical :: set = .false.
    real(dp) :: teff = 0, logg = 0  ! K, log10(g / cm s^-2)
    real(dp) :: alpha = 0           ! calibrated alpha times x_ctrl(1)
    real(dp) :: tau_base = 0        ! Rosseland optical depth where T = Teff
    integer :: outside = 0          ! 1: the point is outside the simulations' grid
  end type step_point
  type(step_point), save :: frozen(max_star_handles)

  ! What the opacity routine of the integrated boundary needs: the star and
  ! the radiation pressure at tau -> 0.
  type :: kap_data
    integer :: id
    real(dp) :: prad0
  end type kap_data

contains

  subroutine extras_controls(id, ierr)
    integer, intent(in) :: id
    integer, intent(out) :: ierr
    type(star_info), pointer :: s
    integer(ttau_int) :: e
    call star_ptr(id, s, ierr)
    if (ierr /= 0) return
    ! integrated() adds P(0) = a T(0)^4/3 itself (kap_data's prad0): the
    ! library's own P(0) off, the default tolerance.
    call ttau_set_atmosphere(0.0_dp, 0_ttau_int, e)
    ierr = int(e)
    if (ierr /= 0) return
    s% extras_startup => extras_startup
    s% extras_check_model => extras_check_model
    s% extras_finish_step => extras_finish_step
    s% extras_after_evolve => extras_after_evolve
    s% how_many_extra_history_columns => how_many_extra_history_columns
    s% data_for_extra_history_columns => data_for_extra_history_columns
    s% how_many_extra_profile_columns => how_many_extra_profile_columns
    s% data_for_extra_profile_columns => data_for_extra_profile_columns
    s% other_alpha_mlt => trampedach_alpha_mlt
    s% other_surface_PT => trampedach_surface_PT
    s% other_gradr_factor => trampedach_gradr_factor
  end subroutine extras_controls

  subroutine extras_startup(id, restart, ierr)
    integer, intent(in) :: id
    logical, intent(in) :: restart
    integer, intent(out) :: ierr
    type(star_info), pointer :: s
    call star_ptr(id, s, ierr)
    if (ierr /= 0) return
    if (.not. (s% use_other_alpha_mlt .and. s% use_other_surface_PT .and. s% use_other_gradr_factor)) &
         write (*, '(a)') 'trampedach: use_other_alpha_mlt, use_other_surface_PT and use_other_gradr_factor &
         &should all be .true. (inlist_project)'
    if (s% x_integer_ctrl(1) /= boundary_photosphere .and. s% x_integer_ctrl(1) /= boundary_atmosphere) then
      write (*, '(a,i0,a)') 'trampedach: x_integer_ctrl(1) = ', s% x_integer_ctrl(1), &
           ' is no boundary: 0 the photosphere, 1 the integrated atmosphere'
      ierr = -1
      return
    end if
    call freeze(s, ierr)
  end subroutine extras_startup

  ! After each converged step: the point of the next one.
  integer function extras_check_model(id)
    integer, intent(in) :: id
    integer :: ierr
    type(star_info), pointer :: s
    extras_check_model = terminate
    call star_ptr(id, s, ierr)
    if (ierr /= 0) return
    call freeze(s, ierr)
    if (ierr /= 0) then
      s% termination_code = t_extras_check_model
      return
    end if
    extras_check_model = keep_going
  end function extras_check_model

  integer function extras_finish_step(id)
    integer, intent(in) :: id
    extras_finish_step = keep_going
  end function extras_finish_step

  subroutine extras_after_evolve(id, ierr)
    integer, intent(in) :: id
    integer, intent(out) :: ierr
    ierr = 0
  end subroutine extras_after_evolve

  integer function how_many_extra_history_columns(id)
    integer, intent(in) :: id
    how_many_extra_history_columns = 3
  end function how_many_extra_history_columns

  subroutine data_for_extra_history_columns(id, n, names, vals, ierr)
    integer, intent(in) :: id, n
    character(len=maxlen_history_column_name) :: names(n)
    real(dp) :: vals(n)
    integer, intent(out) :: ierr
    ierr = 0
    names(1) = 'alpha'         ! the alpha in use: calibrated, times x_ctrl(1)
    vals(1) = frozen(id)% alpha
    names(2) = 'tau_base'      ! the photosphere's optical depth, T = Teff there
    vals(2) = frozen(id)% tau_base
    names(3) = 'outside_grid'  ! 1 when (Teff, g) is outside the simulations' grid
    vals(3) = frozen(id)% outside
  end subroutine data_for_extra_history_columns

  integer function how_many_extra_profile_columns(id)
    integer, intent(in) :: id
    how_many_extra_profile_columns = 0
  end function how_many_extra_profile_columns

  subroutine data_for_extra_profile_columns(id, n, nz, names, vals, ierr)
    integer, intent(in) :: id, n, nz
    character(len=maxlen_profile_column_name) :: names(n)
    real(dp) :: vals(nz, n)
    integer, intent(out) :: ierr
    ierr = 0
  end subroutine data_for_extra_profile_columns

  ! The step's point: MESA's Teff and photosphere log g (as hydro_Ttau reads
  ! them; MESA sets both together, Teff < 0 until it has), else the
  ! outermost cell's. Sets alpha and tau_base for MESA.
  subroutine freeze(s, ierr)
    type(star_info), pointer :: s
    integer, intent(out) :: ierr
    type(step_point) :: p
    real(dp) :: alpha, factor
    integer(ttau_int) :: e
    ierr = 0
    if (s% Teff > 0) then
      p% teff = s% Teff
      p% logg = s% photosphere_logg
    else
      call surface(s, p% teff, p% logg)
    end if
    call alpha_interp(p% teff, p% logg, alpha, e)
    if (e >= 0) call tau_of_t(p% teff, p% logg, p% teff, p% tau_base, e)
    if (e < 0) then
      call failed(s, ierr)
      return
    end if
    p% outside = merge(1, 0, e > 0)
    factor = s% x_ctrl(1)
    if (factor <= 0) factor = 1
    p% alpha = alpha * factor
    p% set = .true.
    frozen(s% id) = p
    s% mixing_length_alpha = p% alpha
    s% tau_base = p% tau_base
  end subroutine freeze

  ! The step's point, made on the first call if a hook comes first.
  subroutine point(s, p, ierr)
    type(star_info), pointer :: s
    type(step_point), intent(out) :: p
    integer, intent(out) :: ierr
    ierr = 0
    if (.not. frozen(s% id)% set) call freeze(s, ierr)
    p = frozen(s% id)
  end subroutine point

  ! A negative IERR of the library: MESA retries the step.
  subroutine failed(s, ierr)
    type(star_info), pointer :: s
    integer, intent(out) :: ierr
    character(len=256) :: msg
    ierr = -1
    if (s% report_ierr) then
      call ttau_errmsg(msg)
      write (*, '(a)') 'trampedach: '//trim(msg)
    end if
  end subroutine failed

  ! Teff (K) and log10 g (cgs) of the outermost cell: L and r of the
  ! current iterate.
  subroutine surface(s, teff, logg)
    type(star_info), pointer :: s
    real(dp), intent(out) :: teff, logg
    teff = (s% L(1) / (4 * pi * boltz_sigma * s% r(1)**2))**0.25_dp
    logg = log10(s% cgrav(1) * s% m(1) / s% r(1)**2)
  end subroutine surface

  ! other_alpha_mlt: the step's alpha in every zone.
  subroutine trampedach_alpha_mlt(id, ierr)
    integer, intent(in) :: id
    integer, intent(out) :: ierr
    type(star_info), pointer :: s
    type(step_point) :: p
    call star_ptr(id, s, ierr)
    if (ierr /= 0) return
    call point(s, p, ierr)
    if (ierr /= 0) return
    s% alpha_mlt(1:s% nz) = p% alpha
  end subroutine trampedach_alpha_mlt

  ! other_gradr_factor: 1 + dq/dtau at each zone's optical depth, with the
  ! step's q(tau), so that the envelope follows the boundary's T(tau).
  subroutine trampedach_gradr_factor(id, ierr)
    integer, intent(in) :: id
    integer, intent(out) :: ierr
    type(star_info), pointer :: s
    type(step_point) :: p
    real(dp) :: f
    integer(ttau_int) :: e
    integer :: k
    call star_ptr(id, s, ierr)
    if (ierr /= 0) return
    call point(s, p, ierr)
    if (ierr /= 0) return
    do k = 1, s% nz
      call ttau_gradr_factor(p% teff, p% logg, s% tau(k), f, e)
      if (e < 0) then
        call failed(s, ierr)
        return
      end if
      s% gradr_factor(k) = f
    end do
  end subroutine trampedach_gradr_factor

  ! other_surface_PT: ln T and ln P (gas plus radiation) at tau_surf =
  ! tau_factor tau_base, and their partials in L, ln R, ln M and ln kappa,
  ! kappa being cell 1's opacity.
  !
  ! The chain rule, with Teff = (L / (4 pi sigma R^2))^(1/4), g = G M / R^2:
  !   dX/dL = (dX/d ln Teff) / (4 L),  dX/d ln R = -(dX/d ln Teff)/2 - 2 dX/d ln g,
  !   dX/d ln M = dX/d ln g.
  subroutine trampedach_surface_PT(id, skip_partials, &
       lnT_surf, dlnT_dL, dlnT_dlnR, dlnT_dlnM, dlnT_dlnkap, &
       lnP_surf, dlnP_dL, dlnP_dlnR, dlnP_dlnM, dlnP_dlnkap, ierr)
    integer, intent(in) :: id
    logical, intent(in) :: skip_partials
    real(dp), intent(out) :: lnT_surf, dlnT_dL, dlnT_dlnR, dlnT_dlnM, dlnT_dlnkap, &
         lnP_surf, dlnP_dL, dlnP_dlnR, dlnP_dlnM, dlnP_dlnkap
    integer, intent(out) :: ierr
    type(star_info), pointer :: s
    type(step_point) :: p
    real(dp) :: teff, logg, tau_surf, dlnt_dlnteff, dlnt_dlng, dlnp_dlnteff, dlnp_dlng
    lnT_surf = 0; lnP_surf = 0
    dlnT_dL = 0; dlnT_dlnR = 0; dlnT_dlnM = 0; dlnT_dlnkap = 0
    dlnP_dL = 0; dlnP_dlnR = 0; dlnP_dlnM = 0; dlnP_dlnkap = 0
    call star_ptr(id, s, ierr)
    if (ierr /= 0) return
    call point(s, p, ierr)
    if (ierr /= 0) return
    call surface(s, teff, logg)
    tau_surf = s% tau_factor * s% tau_base
    if (s% x_integer_ctrl(1) == boundary_atmosphere) then
      call integrated(s, teff, logg, tau_surf, lnT_surf, lnP_surf, dlnt_dlnteff, dlnt_dlng, &
           dlnp_dlnteff, dlnp_dlng, ierr)
      ! The integrated pressure does not depend on cell 1's opacity (MESA
      ! multiplies this by cell 1's kappa partials), as atm_T_tau_varying.
      dlnP_dlnkap = 0
    else
      call photosphere(s, p, teff, logg, tau_surf, lnT_surf, lnP_surf, dlnt_dlnteff, dlnt_dlng, &
           dlnp_dlnteff, dlnp_dlng, dlnP_dlnkap, ierr)
    end if
    if (ierr /= 0 .or. skip_partials) then
      dlnP_dlnkap = 0
      return
    end if
    dlnT_dL = dlnt_dlnteff / (4 * s% L(1))
    dlnT_dlnR = -dlnt_dlnteff / 2 - 2 * dlnt_dlng
    dlnT_dlnM = dlnt_dlng
    dlnT_dlnkap = 0
    dlnP_dL = dlnp_dlnteff / (4 * s% L(1))
    dlnP_dlnR = -dlnp_dlnteff / 2 - 2 * dlnp_dlng
    dlnP_dlnM = dlnp_dlng
  end subroutine trampedach_surface_PT

  ! The photosphere, hydro_Ttau's boundary: P = tau g / kappa + a T(0)^4 / 3
  ! with cell 1's kappa, T from the relation, q from the step's point.
  ! TTAU_PHOTOSPHERE at that point gives P and T, and P_hyd / P as
  ! -dlnP/dln kappa; the radiation term is a T(0)^4 / 3 itself (1 - P_hyd / P
  ! would lose its digits where it is 1e-8 of P). The iterate's g scales
  ! P_hyd, its Teff^4 the radiation term, its Teff T.
  subroutine photosphere(s, p, teff, logg, tau, lnT, lnP, dlnt_dlnteff, dlnt_dlng, &
       dlnp_dlnteff, dlnp_dlng, dlnp_dlnkap, ierr)
    type(star_info), pointer :: s
    type(step_point), intent(in) :: p
    real(dp), intent(in) :: teff, logg, tau
    real(dp), intent(out) :: lnT, lnP, dlnt_dlnteff, dlnt_dlng, dlnp_dlnteff, dlnp_dlng, dlnp_dlnkap
    integer, intent(out) :: ierr
    real(dp) :: lnp0, lnt0, d(5), t0, dt0, p_hyd, p_rad, f_rad
    real(dp), parameter :: tau_top = 1d-30
    integer(ttau_int) :: e
    ierr = 0
    lnT = 0; lnP = 0; dlnt_dlnteff = 0; dlnt_dlng = 0; dlnp_dlnteff = 0; dlnp_dlng = 0; dlnp_dlnkap = 0
    call ttau_photosphere(p% teff, p% logg, tau, s% opacity(1), lnp0, lnt0, d(1), d(2), d(3), d(4), d(5), e)
    if (e >= 0) call t_of_tau(p% teff, p% logg, tau_top, t0, dt0, e)
    if (e < 0) then
      call failed(s, ierr)
      return
    end if
    p_hyd = -d(3) * exp(lnp0) * 10**(logg - p% logg)
    p_rad = crad * t0**4 / 3 * (teff / p% teff)**4
    lnP = log(p_hyd + p_rad)
    lnT = lnt0 + log(teff / p% teff)
    f_rad = p_rad / (p_hyd + p_rad)
    dlnt_dlnteff = 1
    dlnt_dlng = 0
    dlnp_dlnteff = 4 * f_rad
    dlnp_dlng = p_hyd / (p_hyd + p_rad)
    dlnp_dlnkap = -dlnp_dlng
  end subroutine photosphere

  ! The atmosphere integrated from tau -> 0 with MESA's EOS and opacity
  ! (TTAU_ATMOSPHERE), at the iterate's (Teff, g): its partials include q's
  ! dependence on them, so nothing needs to be frozen. MESA's P includes
  ! radiation: P = P_hyd + Prad0, Prad0 = a T(0)^4 / 3 the radiation
  ! pressure at tau -> 0, and the EOS gets P - a T^4 / 3.
  subroutine integrated(s, teff, logg, tau, lnT, lnP, dlnt_dlnteff, dlnt_dlng, dlnp_dlnteff, dlnp_dlng, ierr)
    type(star_info), pointer :: s
    real(dp), intent(in) :: teff, logg, tau
    real(dp), intent(out) :: lnT, lnP, dlnt_dlnteff, dlnt_dlng, dlnp_dlnteff, dlnp_dlng
    integer, intent(out) :: ierr
    type(kap_data), target :: kd
    real(dp) :: t0, dt0_dtau, dt0_dteff, dt0_dlogg, lnp_hyd, dph_dlnteff, dph_dlng, dph_dlnkap, f_hyd
    real(dp), parameter :: tau_top = 1d-30
    integer(ttau_int) :: e
    ierr = 0
    lnT = 0; lnP = 0; dlnt_dlnteff = 0; dlnt_dlng = 0; dlnp_dlnteff = 0; dlnp_dlng = 0
    call t_of_tau_d(teff, logg, tau_top, t0, dt0_dtau, dt0_dteff, dt0_dlogg, e)
    if (e < 0) then
      call failed(s, ierr)
      return
    end if
    kd = kap_data(s% id, crad * t0**4 / 3)
    call ttau_atmosphere(teff, logg, tau, mesa_kap, c_loc(kd), lnp_hyd, lnT, &
         dph_dlnteff, dph_dlng, dph_dlnkap, dlnt_dlnteff, dlnt_dlng, e)
    if (e < 0) then
      call failed(s, ierr)
      return
    end if
    lnP = log(exp(lnp_hyd) + kd% prad0)
    ! d ln P = f_hyd d ln P_hyd + (1 - f_hyd) 4 d ln T0, f_hyd = P_hyd / P.
    f_hyd = exp(lnp_hyd - lnP)
    dlnp_dlnteff = f_hyd * dph_dlnteff + (1 - f_hyd) * 4 * dt0_dteff * teff / t0
    dlnp_dlng = f_hyd * dph_dlng + (1 - f_hyd) * 4 * dt0_dlogg / (t0 * ln10)
  end subroutine integrated

  ! The opacity routine of the integrated boundary: MESA's EOS and opacity
  ! for the surface composition at (ln P_hyd, ln T), kappa's partials
  ! converted from (rho, T) to (P_hyd, T) with the EOS's chiRho and chiT.
  subroutine mesa_kap(lnp, lnt, kdata, kappa, dlnkap_dlnp, dlnkap_dlnt, ierr) bind(C)
    use eos_def, only: num_eos_basic_results, num_eos_d_dxa_results, i_lnfree_e, i_eta, i_chiRho, i_chiT
    use kap_def, only: num_kap_fracs
    use star_lib, only: star_solve_eos_given_PgasT_auto, star_get_kap
    real(c_double), intent(in) :: lnp, lnt
    type(c_ptr), value :: kdata
    real(c_double), intent(out) :: kappa, dlnkap_dlnp, dlnkap_dlnt
    integer(ttau_int), intent(out) :: ierr
    type(kap_data), pointer :: kd
    type(star_info), pointer :: s
    real(dp), pointer :: xa(:)
    real(dp) :: p, pgas, logt, logrho, kap, dlnkap_dlnrho, dlnkap_dlnt_rho, kap_fracs(num_kap_fracs)
    real(dp), dimension(num_eos_basic_results) :: res, dres_dlnrho, dres_dlnt
    real(dp), allocatable :: dres_dxa(:, :)
    integer :: mesa_ierr
    call c_f_pointer(kdata, kd)
    call star_ptr(kd% id, s, mesa_ierr)
    ierr = mesa_ierr
    if (mesa_ierr /= 0) return
    p = exp(lnp) + kd% prad0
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
    ! At constant T: d ln rho = d ln P / chiRho, and d ln P = (P_hyd / P) d ln P_hyd.
    dlnkap_dlnp = dlnkap_dlnrho / res(i_chiRho) * exp(lnp) / p
    ! At constant P: d ln rho / d ln T = -chiT / chiRho.
    dlnkap_dlnt = dlnkap_dlnt_rho - dlnkap_dlnrho * res(i_chiT) / res(i_chiRho)
  end subroutine mesa_kap

end module run_star_extras
