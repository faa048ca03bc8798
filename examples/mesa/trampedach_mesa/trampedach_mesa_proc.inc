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
!   trampedach_mesa_how_many_history(id)   number of history columns (5)
!   trampedach_mesa_history(id, names, vals, ierr)  fills names(1:5), vals(1:5)
!
! What is frozen for a step: the star's (Teff, g) is read by each update,
! and alpha, tau_base (where T = Teff) and the q(tau) of the gradient
! factor and of the photosphere come from that point. Inside the Newton
! iterations of a step they do not move, so no partial is missing from
! MESA's Jacobian (as in hydro_Ttau). An update that reads what the last
! one read (the same s% Teff, s% photosphere_logg and factor, as in
! extras_start_step after extras_check_model) keeps the last one's point.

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
    ! A restart from a photo takes up the step's point (and mode 2's walk and
    ! root guess) where the run that wrote it left them.
    if (.not. associated(s% other_photo_write, trampedach_mesa_photo_write)) then
      trampedach_mesa_photo(id)% write => s% other_photo_write
      trampedach_mesa_photo(id)% read => s% other_photo_read
    end if
    s% other_photo_write => trampedach_mesa_photo_write
    s% other_photo_read => trampedach_mesa_photo_read
    trampedach_mesa_state(id) = p
    ! hydro_Ttau's setup: the Sun's point (5772 K, g = 27437 cm/s^2) until the
    ! first update, its walk from node 1, its root from the guess log10 tau = -0.3.
    if (trampedach_mesa_mode(s) == trampedach_mesa_hydro_ttau) then
      call trampedach_mesa_routine_load(ierr)
      if (ierr /= 0) return
      trampedach_mesa_walk(id) = trampedach_mesa_routine()
      call trampedach_mesa_set_point(s, 5772d0, log10(27437d0), 27437d0, ierr)
    end if
  end subroutine trampedach_mesa_setup

  ! The step's point: MESA's Teff and photosphere log g (as hydro_Ttau reads
  ! them; MESA sets both together, Teff < 0 until it has), else the
  ! outermost cell's.
  subroutine trampedach_mesa_update(id, ierr)
    use math_lib, only: exp10
    integer, intent(in) :: id
    integer, intent(out) :: ierr
    type(star_info), pointer :: s
    real(dp) :: teff, logg, from(3)
    call star_ptr(id, s, ierr)
    if (ierr /= 0) return
    call trampedach_mesa_check_mode(s, ierr)
    if (ierr /= 0) return
    from = [s% Teff, s% photosphere_logg, trampedach_mesa_factor(s)]
    ! What the last update read: its point stands (in mode 2 a second call
    ! would move hydro_Ttau's walk and root guess, which its example does not).
    if (trampedach_mesa_state(id)% set .and. all(trampedach_mesa_state(id)% from == from)) then
      s% mixing_length_alpha = trampedach_mesa_state(id)% alpha
      s% tau_base = trampedach_mesa_state(id)% tau_base
      return
    end if
    if (s% Teff > 0) then
      teff = s% Teff
      logg = s% photosphere_logg
    else
      call trampedach_mesa_surface(s, teff, logg)
    end if
    ! g = 10**logg as hydro_Ttau has it, MESA's exp10 (mode 2 takes log10 of it).
    call trampedach_mesa_set_point(s, teff, logg, exp10(logg), ierr)
    if (ierr == 0) trampedach_mesa_state(id)% from = from
    if (ierr == 0) call trampedach_mesa_metal_note(s)
  end subroutine trampedach_mesa_update

  ! The grid is of solar metallicity only: said once per run and star if the
  ! surface [M/H] = log10((Z/X)/(0.0180/0.7370)) (cell 1's X and Z) is more
  ! than 0.3 dex from it.
  subroutine trampedach_mesa_metal_note(s)
    type(star_info), pointer :: s
    real(dp) :: x, z, mh
    if (trampedach_mesa_state(s% id)% metal_said) return
    if (.not. (associated(s% X) .and. associated(s% Z))) return
    if (s% nz < 1 .or. size(s% X) < 1 .or. size(s% Z) < 1) return
    x = s% X(1)
    z = s% Z(1)
    if (.not. (x > 0 .and. z > 0)) return
    mh = log10((z / x) / (0.0180_dp / 0.7370_dp))
    if (abs(mh) <= 0.3_dp) return
    trampedach_mesa_state(s% id)% metal_said = .true.
    write (*, '(a,f6.2,a,f7.4,a,f7.4,a)') 'trampedach: surface [M/H] =', mh, ' (X =', x, ', Z =', z, &
         ') differs by more than 0.3 dex from the grid''s [Fe/H] = 0 (X = 0.7370, Z = 0.0180): ' // &
         'q(tau) and alpha are those of solar metallicity (reported once)'
  end subroutine trampedach_mesa_metal_note

  ! other_photo_write: the hook before the setup's, then the step's point and
  ! mode 2's walk, as they are after the step the photo is of.
  subroutine trampedach_mesa_photo_write(id, iounit)
    integer, intent(in) :: id, iounit
    if (associated(trampedach_mesa_photo(id)% write)) call trampedach_mesa_photo(id)% write(id, iounit)
    associate (p => trampedach_mesa_state(id), w => trampedach_mesa_walk(id))
      write (iounit) trampedach_mesa_photo_tag, p% set, p% teff, p% logg, p% alpha, p% tau_base, p% outside, &
           p% from, p% metal_said, w% ist, w% log_tau_guess, w% f1
    end associate
  end subroutine trampedach_mesa_photo_write

  ! other_photo_read: the same, in the same order. A photo without the
  ! drop-in's record (written without it) leaves the point to the first
  ! update, as in a new run.
  subroutine trampedach_mesa_photo_read(id, iounit, ierr)
    integer, intent(in) :: id, iounit
    integer, intent(out) :: ierr
    type(trampedach_mesa_point) :: p
    type(trampedach_mesa_routine) :: w
    character(len=len(trampedach_mesa_photo_tag)) :: tag
    integer :: ios
    ierr = 0
    if (associated(trampedach_mesa_photo(id)% read)) call trampedach_mesa_photo(id)% read(id, iounit, ierr)
    if (ierr /= 0) return
    read (iounit, iostat=ios) tag, p% set, p% teff, p% logg, p% alpha, p% tau_base, p% outside, &
         p% from, p% metal_said, w% ist, w% log_tau_guess, w% f1
    if (ios /= 0 .or. tag /= trampedach_mesa_photo_tag) then
      ! Not the drop-in's record: it is MESA's next one (its part number),
      ! which MESA reads after this hook. Put it back.
      backspace (iounit)
      return
    end if
    trampedach_mesa_state(id) = p
    trampedach_mesa_walk(id) = w
  end subroutine trampedach_mesa_photo_read

  integer function trampedach_mesa_how_many_history(id)
    integer, intent(in) :: id
    trampedach_mesa_how_many_history = 5
  end function trampedach_mesa_how_many_history

  subroutine trampedach_mesa_history(id, names, vals, ierr)
    integer, intent(in) :: id
    character(len=*), intent(inout) :: names(:)
    real(dp), intent(inout) :: vals(:)
    integer, intent(out) :: ierr
    ierr = 0
    if (size(names) < 5 .or. size(vals) < 5 .or. id < 1 .or. id > max_star_handles) then
      ierr = -1
      return
    end if
    names(1) = 'alpha'         ! the alpha in use: calibrated, times the factor
    vals(1) = trampedach_mesa_state(id)% alpha
    names(2) = 'tau_base'      ! the photosphere's optical depth, T = Teff there
    vals(2) = trampedach_mesa_state(id)% tau_base
    names(3) = 'outside_grid'  ! 1 when (Teff, g) is outside the simulations' grid
    vals(3) = trampedach_mesa_state(id)% outside
    names(4) = 'teff_used'     ! the Teff (K) alpha and tau_base were made at
    vals(4) = trampedach_mesa_state(id)% teff
    names(5) = 'logg_used'     ! and the log10 g (cgs)
    vals(5) = trampedach_mesa_state(id)% logg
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

  ! The factor on alpha: x_ctrl(trampedach_mesa_alpha_slot), 0 (unset) meaning 1.
  real(dp) function trampedach_mesa_factor(s)
    type(star_info), pointer :: s
    trampedach_mesa_factor = s% x_ctrl(trampedach_mesa_alpha_slot)
    if (trampedach_mesa_factor <= 0) trampedach_mesa_factor = 1
  end function trampedach_mesa_factor

  ! Alpha and tau_base at (teff, logg), for MESA and for the step's hooks;
  ! grav = 10**logg, which mode 2 takes (as hydro_Ttau takes g).
  subroutine trampedach_mesa_set_point(s, teff, logg, grav, ierr)
    use trampedach, only: alpha_interp, tau_of_t, ttau_int
    type(star_info), pointer :: s
    real(dp), intent(in) :: teff, logg, grav
    integer, intent(out) :: ierr
    type(trampedach_mesa_point) :: p
    real(dp) :: alpha
    integer(ttau_int) :: e
    integer :: outside
    ierr = 0
    p = trampedach_mesa_state(s% id)
    p% teff = teff
    p% logg = logg
    if (trampedach_mesa_mode(s) == trampedach_mesa_hydro_ttau) then
      call trampedach_mesa_routine_point(s, teff, grav, alpha, p% tau_base, outside, ierr)
      if (ierr /= 0) return
      p% outside = outside
    else
      call alpha_interp(teff, logg, alpha, e)
      if (e >= 0) then
        p% outside = merge(1, 0, e > 0)
        call tau_of_t(teff, logg, teff, p% tau_base, e)
      end if
      if (e < 0) then
        call trampedach_mesa_failed(s, ierr)
        return
      end if
    end if
    p% alpha = alpha * trampedach_mesa_factor(s)
    p% set = .true.
    p% from = -1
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
        call trampedach_mesa_routine_gradr(s, s% tau(k), f, e)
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
    if (trampedach_mesa_mode(s) == trampedach_mesa_hydro_ttau) then
      call trampedach_mesa_routine_pt(s, skip_partials, &
           lnT_surf, dlnT_dL, dlnT_dlnR, dlnP_dlnM, lnP_surf, dlnP_dL, dlnP_dlnR, dlnP_dlnkap, ierr)
      return
    end if
    tau_surf = s% tau_factor * s% tau_base
    call trampedach_mesa_surface(s, teff, logg)
    ! T(tau)'s Teff is the photosphere's, s% Teff, which MESA sets from the
    ! iterate just before this hook (set_phot_info), as its own T_tau
    ! atmospheres take it: cell 1's (L, r) is lower by (R_phot/r_1)^(1/2)
    ! when tau_factor < 1. Its partials are cell 1's, as MESA's are: the
    ! photosphere moves with the cells above it. g is cell 1's, whose
    ! hydrostatics P is.
    if (s% Teff > 0) teff = s% Teff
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
    use const_def, only: ln10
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
    real(dp) :: p, pgas, logt, logrho, kap, dlnkap_dlnrho, dlnkap_dlnt_rho, chirho, kap_fracs(num_kap_fracs)
    real(dp), dimension(num_eos_basic_results) :: res, dres_dlnrho, dres_dlnt
    real(dp), allocatable :: dres_dxa(:, :)
    integer :: mesa_ierr
    kappa = 0; dlnkap_dlnp = 0; dlnkap_dlnt = 0
    call c_f_pointer(kdata, kd)
    call star_ptr(kd% id, s, mesa_ierr)
    ierr = mesa_ierr
    if (mesa_ierr /= 0) return
    p = exp(lnp)
    ! The library's P(0) is its a T(0)^4 / 3: P_gas with its a (MESA's crad
    ! is 3e-11 larger, more than P_gas at the start's deepest nodes).
    pgas = p - trampedach_mesa_arad * exp(4 * lnt) / 3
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
    ! chiRho = (P_gas / P) dln P_gas/dln rho: near the top, where P_gas is
    ! 1e-11 of P (the start's deepest quadrature nodes), an EOS may round it
    ! to 0; there the gas is ideal and chiRho = P_gas / P.
    chirho = res(i_chiRho)
    if (.not. (chirho > 0)) chirho = pgas / p
    ! At constant T: d ln rho = d ln P / chiRho.
    dlnkap_dlnp = dlnkap_dlnrho / chirho
    ! At constant P: d ln rho / d ln T = -chiT / chiRho.
    dlnkap_dlnt = dlnkap_dlnt_rho - dlnkap_dlnrho * res(i_chiT) / chirho
  end subroutine trampedach_mesa_kap

  ! ---- Mode 2: hydro_Ttau's numbers, bit for bit. ----
  ! MESA-contrib's hooks/hydro_Ttau computes alpha and q(tau) with the
  ! interpolation routine distributed with the paper: Renka's ACM 624 walk
  ! to the triangle of the point from the node where its previous call
  ! ended, barycentric weights, and outside its triangles the nearest point
  ! of the boundary; then q(tau) with MESA's interp_pm, tau_base with MESA's
  ! safe_root_with_guess from the previous root, and the boundary with
  ! MESA's simple photosphere's formulas. MESA's Newton iterations and
  ! remeshing turn any difference in the last bit into different models
  ! (docs/mesa.md), so mode 2 computes each of these as hydro_Ttau does, in
  ! the same order of operations, written here from the algorithms (no
  ! hydro_Ttau or ACM 624 code is in here): the same table, the same walk,
  ! the same rounding.

  ! The table, read once per process as hydro_Ttau reads TtauFeH0.dat, its
  ! nodes sorted by Teff.
  subroutine trampedach_mesa_routine_load(ierr)
    integer, intent(out) :: ierr
    character(len=1024) :: path, dir
    character(len=4) :: fmt_n
    real(dp) :: teff(trampedach_mesa_nsim), logg(trampedach_mesa_nsim), feh(trampedach_mesa_nsim), &
         alpha(trampedach_mesa_nsim), sigma(trampedach_mesa_nsim), rows(trampedach_mesa_nsim + 1, trampedach_mesa_ntau)
    integer :: u, ntau, nsim, i, k, col, where
    logical :: sorted, there
    ierr = 0
    if (trampedach_mesa_tab% loaded) return
    ! The file: TRAMPEDACH_DATA (the file the library would read instead of
    ! its own copy), else the copy `make install` puts in
    ! $TRAMPEDACH_PREFIX/share/trampedach/data, else hydro_Ttau's in
    ! $MESA_CONTRIB_DIR/hooks/hydro_Ttau, else /usr/local's.
    there = .false.
    do where = 1, 4
      path = ''
      select case (where)
      case (1)
        call get_environment_variable('TRAMPEDACH_DATA', path)
      case (2)
        call get_environment_variable('TRAMPEDACH_PREFIX', dir)
        if (len_trim(dir) > 0) path = trim(dir) // '/share/trampedach/data/TtauFeH0.dat'
      case (3)
        call get_environment_variable('MESA_CONTRIB_DIR', dir)
        if (len_trim(dir) > 0) path = trim(dir) // '/hooks/hydro_Ttau/TtauFeH0.dat'
      case (4)
        path = '/usr/local/share/trampedach/data/TtauFeH0.dat'
      end select
      if (len_trim(path) == 0) cycle
      inquire (file=trim(path), exist=there)
      if (there) exit
    end do
    if (.not. there) then
      write (*, '(a)') 'trampedach: mode 2 reads TtauFeH0.dat: set TRAMPEDACH_DATA to its path, or ' // &
           'TRAMPEDACH_PREFIX to the library''s (make install puts it in share/trampedach/data)'
      ierr = -1
      return
    end if
    open (newunit=u, file=trim(path), status='old', action='read', iostat=ierr)
    if (ierr /= 0) then
      write (*, '(a)') 'trampedach: mode 2 cannot open ' // trim(path)
      ierr = -1
      return
    end if
    write (fmt_n, '(i0)') trampedach_mesa_nsim
    read (u, '(12x,2i12)', iostat=ierr) ntau, nsim
    if (ierr == 0 .and. ntau == trampedach_mesa_ntau .and. nsim == trampedach_mesa_nsim) then
      read (u, '(12x,' // trim(fmt_n) // 'f12.3)', iostat=ierr) teff
      if (ierr == 0) read (u, '(12x,' // trim(fmt_n) // 'f12.3)', iostat=ierr) logg
      if (ierr == 0) read (u, '(12x,' // trim(fmt_n) // 'f12.3)', iostat=ierr) feh
      if (ierr == 0) read (u, '(12x,' // trim(fmt_n) // 'f12.3)', iostat=ierr) alpha
      if (ierr == 0) read (u, '(12x,' // trim(fmt_n) // 'f12.3)', iostat=ierr) sigma
      write (fmt_n, '(i0)') trampedach_mesa_nsim + 1
      if (ierr == 0) read (u, '(' // trim(fmt_n) // 'f12.8)', iostat=ierr) rows
    else
      ierr = -1
    end if
    close (u)
    ! The mesh belongs to the paper's 37 nodes: sorted by Teff they must fall
    ! in its order.
    sorted = ierr == 0
    do i = 2, trampedach_mesa_nsim
      if (.not. sorted) exit
      sorted = teff(trampedach_mesa_column(i)) > teff(trampedach_mesa_column(i - 1))
    end do
    if (.not. sorted .or. abs(sum(teff) - 195627.706_dp) > 1d-3 .or. abs(sum(logg) - 144.732_dp) > 1d-6) then
      write (*, '(a)') 'trampedach: mode 2 needs the paper''s TtauFeH0.dat (37 simulations, 82 depths): ' // trim(path)
      ierr = -1
      return
    end if
    do i = 1, trampedach_mesa_nsim
      col = trampedach_mesa_column(i)
      trampedach_mesa_tab% u(i) = log10(teff(col))
      trampedach_mesa_tab% v(i) = logg(col)
      trampedach_mesa_tab% alpha(i) = alpha(col)
      do k = 1, trampedach_mesa_ntau
        trampedach_mesa_tab% q(i, k) = rows(col + 1, k)
      end do
    end do
    trampedach_mesa_tab% logtau = rows(1, :)
    trampedach_mesa_tab% loaded = .true.
  end subroutine trampedach_mesa_routine_load

  ! Is (px, py) on the left of the line from node a to node b (or on it)?
  ! The routine's test, in (log10 Teff, log g), as it rounds.
  logical function trampedach_mesa_routine_left(a, b, px, py)
    integer, intent(in) :: a, b
    real(dp), intent(in) :: px, py
    associate (x => trampedach_mesa_tab% u, y => trampedach_mesa_tab% v)
      trampedach_mesa_routine_left = (x(b) - x(a)) * (py - y(a)) >= (px - x(a)) * (y(b) - y(a))
    end associate
  end function trampedach_mesa_routine_left

  ! The routine's walk: from node nst to the triangle (i1, i2, i3) that holds
  ! (px, py), counter-clockwise in the mesh's plane; or, for a point outside,
  ! i3 = 0 and (i1, i2) the first and last boundary nodes it sees; all 0 if
  ! the walk fails. Each step as the routine takes it: first the wedge of
  ! neighbours of the start node that holds the point, then across the edge
  ! facing the point, triangle by triangle, until the point is on the inner
  ! side of that edge or the edge is on the boundary.
  subroutine trampedach_mesa_routine_find(nst, px, py, i1, i2, i3)
    integer, intent(in) :: nst
    real(dp), intent(in) :: px, py
    integer, intent(out) :: i1, i2, i3
    integer, parameter :: at_node = 1, wedge_start = 2, wedge_end = 3, wedge_back = 4, &
         wedge_last = 5, cross = 6, found = 7, boundary_first = 8, boundary_last = 9
    integer :: n0, n1, n2, n3, n4, nf, nl, k, step, iter
    i1 = 0; i2 = 0; i3 = 0
    n0 = max(nst, 1); n1 = 0; n2 = 0; n3 = 0; nf = 0; nl = 0; k = 0
    step = at_node
    do iter = 1, 100000
      select case (step)
      case (at_node)
        ! The neighbours of n0 in order: nf first, nl last (0 on the boundary).
        nl = trampedach_mesa_adj(trampedach_mesa_adj_end(n0))
        k = trampedach_mesa_adj_end(n0 - 1) + 1
        nf = trampedach_mesa_adj(k)
        n1 = nf
        if (nl /= 0) then
          step = wedge_start
        else
          nl = trampedach_mesa_adj(trampedach_mesa_adj_end(n0) - 1)
          if (.not. left(n0, nf)) then
            nl = n0
            step = boundary_first
          else if (.not. left(nl, n0)) then
            i1 = n0
            step = boundary_last
          else
            step = wedge_end
          end if
        end if
      case (wedge_start)
        ! The first neighbour with the point on the left of n0 -> n1.
        if (left(n0, n1)) then
          step = wedge_end
        else
          k = k + 1
          n1 = trampedach_mesa_adj(k)
          if (n1 == nl) step = wedge_last
        end if
      case (wedge_end)
        ! The next neighbour n2 with the point not on the left: the wedge (n1, n2).
        k = k + 1
        n2 = trampedach_mesa_adj(k)
        if (.not. left(n0, n2)) then
          n3 = n0
          step = cross
        else
          n1 = n2
          if (n1 == nl) then
            if (.not. left(n0, nf)) then
              step = wedge_last
            else if (px == trampedach_mesa_tab% u(n0) .and. py == trampedach_mesa_tab% v(n0)) then
              n0 = n1
              step = at_node
            else
              step = wedge_back
            end if
          end if
        end if
      case (wedge_back)
        if (.not. left(n1, n0)) then
          n0 = n1
          step = at_node
        else if (n1 == nf) then
          return
        else
          k = k - 1
          n1 = trampedach_mesa_adj(k)
        end if
      case (wedge_last)
        n2 = nf
        n3 = n0
        step = cross
      case (cross)
        ! In the triangle (n1, n2, n3): done if the point is on the left of
        ! n1 -> n2, else into the triangle beyond that edge, whose third node
        ! is n4 (0: the edge is on the boundary).
        if (left(n1, n2)) then
          step = found
        else
          k = trampedach_mesa_adj_end(n2)
          if (trampedach_mesa_adj(k) == n1) then
            n4 = trampedach_mesa_adj(trampedach_mesa_adj_end(n2 - 1) + 1)
          else
            do while (trampedach_mesa_adj(k) /= n1)
              k = k - 1
            end do
            n4 = trampedach_mesa_adj(k + 1)
            if (n4 == 0) then
              nf = n2
              nl = n1
              step = boundary_first
              cycle
            end if
          end if
          if (left(n0, n4)) then
            n3 = n1
            n1 = n4
          else
            n3 = n2
            n2 = n4
          end if
        end if
      case (found)
        k = trampedach_mesa_adj_end(n1)
        if (trampedach_mesa_adj(k) == 0) then
          if (n3 == trampedach_mesa_adj(k - 1)) then
            if (left(n1, n3)) then
              i1 = n1; i2 = n3; i3 = 0
              return
            end if
          end if
          if (n2 == trampedach_mesa_adj(trampedach_mesa_adj_end(n1 - 1) + 1)) then
            if (left(n2, n1)) then
              i1 = n2; i2 = n1; i3 = 0
              return
            end if
          end if
        end if
        i1 = n1; i2 = n2; i3 = n3
        return
      case (boundary_first)
        ! Along the boundary, the first node the point sees ...
        n4 = trampedach_mesa_adj(trampedach_mesa_adj_end(nf - 1) + 1)
        if (left(nf, n4)) then
          i1 = nf
          step = boundary_last
        else
          nf = n4
        end if
      case (boundary_last)
        ! ... and the last.
        n4 = trampedach_mesa_adj(trampedach_mesa_adj_end(nl) - 1)
        if (left(n4, nl)) then
          i2 = nl; i3 = 0
          return
        else
          nl = n4
        end if
      end select
    end do
    i1 = 0; i2 = 0; i3 = 0

  contains

    logical function left(a, b)
      integer, intent(in) :: a, b
      left = trampedach_mesa_routine_left(a, b, px, py)
    end function left
  end subroutine trampedach_mesa_routine_find

  ! The routine's value of the nodes' z at (px, py), walking from node ist
  ! (which becomes the first node found): inside a triangle its barycentric
  ! combination (ier = 0); outside, the value at the nearest point of the
  ! boundary (ier = 1); ier = -2 if the walk fails.
  subroutine trampedach_mesa_routine_value(px, py, z, ist, pz, ier)
    real(dp), intent(in) :: px, py, z(:)
    integer, intent(inout) :: ist
    real(dp), intent(out) :: pz
    integer, intent(out) :: ier
    real(dp) :: du(3), dv(3), area, r(3), x1, y1, x2, y2, d
    integer :: i1, i2, i3, n1, n2
    pz = 0
    ier = -2
    call trampedach_mesa_routine_find(ist, px, py, i1, i2, i3)
    if (i1 == 0) return
    ist = i1
    associate (x => trampedach_mesa_tab% u, y => trampedach_mesa_tab% v)
      if (i3 /= 0) then
        ! Barycentric: each weight the area of the triangle the point makes
        ! with the opposite edge, over the triangle's.
        du = [x(i3) - x(i2), x(i1) - x(i3), x(i2) - x(i1)]
        dv = [y(i3) - y(i2), y(i1) - y(i3), y(i2) - y(i1)]
        area = du(1) * dv(2) - du(2) * dv(1)
        if (area == 0) return
        r(1) = (du(1) * (py - y(i2)) - dv(1) * (px - x(i2))) / area
        r(2) = (du(2) * (py - y(i1)) - dv(2) * (px - x(i1))) / area
        r(3) = (du(3) * (py - y(i1)) - dv(3) * (px - x(i1))) / area
        pz = r(1) * z(i1) + r(2) * z(i2) + r(3) * z(i3)
        ier = 0
        return
      end if
      ! Outside: clockwise along the boundary from i1, to the edge or node
      ! nearest the point.
      n2 = i1
      do
        n1 = trampedach_mesa_adj(trampedach_mesa_adj_end(n2) - 1)
        x1 = x(n1); y1 = y(n1)
        x2 = x(n2); y2 = y(n2)
        d = (x1 - x2) * (px - x2) + (y1 - y2) * (py - y2)
        if (d <= 0) then
          pz = z(n2)
          exit
        end if
        if ((px - x1) * (x2 - x1) + (py - y1) * (y2 - y1) > 0) then
          r(1) = d / ((x2 - x1)**2 + (y2 - y1)**2)
          r(2) = 1 - r(1)
          pz = r(1) * z(n1) + r(2) * z(n2)
          exit
        end if
        n2 = n1
      end do
      ier = 1
    end associate
  end subroutine trampedach_mesa_routine_value

  ! hydro_Ttau's point at (teff, grav): alpha (before the factor) and the 82
  ! nodes of q, each by the routine from where the last call left its walk;
  ! q(tau) by MESA's interp_pm; tau_base = 10**x at the root of
  ! q(x) + 10**x - 4/3 by MESA's safe_root_with_guess from the last root
  ! (brackets -0.6 and 0, and q there, as hydro_Ttau passes them).
  subroutine trampedach_mesa_routine_point(s, teff, grav, alpha, tau_base, outside, ierr)
    use math_lib, only: exp10
    use interp_1d_lib, only: interp_pm, interp_value_and_slope
    use num_lib, only: safe_root_with_guess
    type(star_info), pointer :: s
    real(dp), intent(in) :: teff, grav
    real(dp), intent(out) :: alpha, tau_base
    integer, intent(out) :: outside, ierr
    integer, parameter :: nwork = 6
    real(dp), target :: work(trampedach_mesa_ntau * nwork), rpar_a(1)
    integer, target :: ipar_a(1)
    real(dp), pointer :: f1(:), work1(:), rpar(:)
    integer, pointer :: ipar(:)
    real(dp) :: u, v, qnode, x, y1, y3, ignore
    integer :: j, e, e_alpha
    type(trampedach_mesa_routine), pointer :: w
    alpha = 0; tau_base = 0; outside = 0
    w => trampedach_mesa_walk(s% id)
    u = log10(teff)
    v = log10(grav)
    call trampedach_mesa_routine_value(u, v, trampedach_mesa_tab% alpha, w% ist, alpha, e_alpha)
    e = e_alpha
    do j = 1, trampedach_mesa_ntau
      if (e < 0) exit
      call trampedach_mesa_routine_value(u, v, trampedach_mesa_tab% q(:, j), w% ist, qnode, e)
      w% f1(4 * (j - 1) + 1:4 * j) = [qnode, 0d0, 0d0, 0d0]
    end do
    if (e < 0) then
      call trampedach_mesa_routine_failed(s, 'the walk found no triangle', ierr)
      return
    end if
    outside = merge(1, 0, e_alpha > 0)
    f1 => w% f1
    work = 0
    work1 => work
    call interp_pm(trampedach_mesa_tab% logtau, trampedach_mesa_ntau, f1, nwork, work1, 'trampedach q(tau)', ierr)
    if (ierr == 0) &
         call interp_value_and_slope(trampedach_mesa_tab% logtau, trampedach_mesa_ntau, f1, -0.6d0, y1, ignore, ierr)
    if (ierr == 0) &
         call interp_value_and_slope(trampedach_mesa_tab% logtau, trampedach_mesa_ntau, f1, 0d0, y3, ignore, ierr)
    if (ierr /= 0) then
      call trampedach_mesa_routine_failed(s, 'interp_pm failed on q(tau)', ierr)
      return
    end if
    rpar_a = 0; ipar_a = s% id   ! the star, for trampedach_mesa_routine_root_f
    rpar => rpar_a
    ipar => ipar_a
    x = safe_root_with_guess(trampedach_mesa_routine_root_f, w% log_tau_guess, 0.1d0, -0.6d0, 0d0, y1, y3, &
         100, 100, 1d-9, 1d-9, 1, rpar, 1, ipar, ierr)
    if (ierr /= 0) then
      call trampedach_mesa_routine_failed(s, 'no root q + tau = 4/3 for tau_base', ierr)
      return
    end if
    w% log_tau_guess = x
    tau_base = exp10(x)
  end subroutine trampedach_mesa_routine_point

  ! The function whose root is log10 tau_base, with its derivative, for
  ! safe_root_with_guess: q(x) + 10**x - 4/3 for the star ipar(1).
  real(dp) function trampedach_mesa_routine_root_f(x, dfdx, lrpar, rpar, lipar, ipar, ierr)
    use math_lib, only: exp10
    use interp_1d_lib, only: interp_value_and_slope
    real(dp), intent(in) :: x
    real(dp), intent(out) :: dfdx
    integer, intent(in) :: lrpar, lipar
    integer, intent(inout), pointer :: ipar(:)
    real(dp), intent(inout), pointer :: rpar(:)
    integer, intent(out) :: ierr
    real(dp), pointer :: f1(:)
    real(dp) :: q, dqdx
    f1 => trampedach_mesa_walk(ipar(1))% f1
    call interp_value_and_slope(trampedach_mesa_tab% logtau, trampedach_mesa_ntau, f1, x, q, dqdx, ierr)
    dfdx = dqdx + log(10d0) * exp10(x)
    trampedach_mesa_routine_root_f = q + exp10(x) - 4d0 / 3d0
  end function trampedach_mesa_routine_root_f

  ! A failure of mode 2's own computation: ierr = -1 (MESA retries the
  ! step), the reason printed with report_ierr.
  subroutine trampedach_mesa_routine_failed(s, why, ierr)
    type(star_info), pointer :: s
    character(len=*), intent(in) :: why
    integer, intent(out) :: ierr
    ierr = -1
    if (s% report_ierr) write (*, '(a)') 'trampedach: mode 2: ' // why
  end subroutine trampedach_mesa_routine_failed

  ! q and dq/dtau at tau as hydro_Ttau has them: MESA's interpolant at
  ! x = log10 tau (which holds x at the table's ends), q at the last node and
  ! slope 0 beyond the deepest depth; dq/dtau = (dq/dx) / ln(10) / tau.
  subroutine trampedach_mesa_routine_q(s, tau, q, dqdtau, ierr)
    use interp_1d_lib, only: interp_value_and_slope
    type(star_info), pointer :: s
    real(dp), intent(in) :: tau
    real(dp), intent(out) :: q, dqdtau
    integer, intent(out) :: ierr
    real(dp), pointer :: f1(:)
    real(dp) :: x
    ierr = 0
    f1 => trampedach_mesa_walk(s% id)% f1
    x = log10(tau)
    if (x > trampedach_mesa_tab% logtau(trampedach_mesa_ntau)) then
      q = f1(4 * (trampedach_mesa_ntau - 1) + 1)
      dqdtau = 0
    else
      call interp_value_and_slope(trampedach_mesa_tab% logtau, trampedach_mesa_ntau, f1, x, q, dqdtau, ierr)
    end if
    dqdtau = dqdtau / log(10d0) / tau
  end subroutine trampedach_mesa_routine_q

  ! hydro_Ttau's gradient factor: 1 + dq/dtau.
  subroutine trampedach_mesa_routine_gradr(s, tau, f, e)
    use trampedach, only: ttau_int
    type(star_info), pointer :: s
    real(dp), intent(in) :: tau
    real(dp), intent(out) :: f
    integer(ttau_int), intent(out) :: e
    real(dp) :: q, dqdtau
    integer :: ierr
    call trampedach_mesa_routine_q(s, tau, q, dqdtau, ierr)
    f = 1d0 + dqdtau
    e = merge(0, -1, ierr == 0)
  end subroutine trampedach_mesa_routine_gradr

  ! hydro_Ttau's boundary at tau = tau_base tau_factor: MESA's simple
  ! photosphere with q(tau) in place of 2/3 and a radiation term q(tau)
  ! L / (4 pi c R^2): P = (tau g / kappa) (1 + (kappa / tau) (L / M) q /
  ! (4 pi c G)), T^4 = 3/4 Teff^4 (tau + q) with MESA's s% Teff, and the
  ! partials of those formulas (T's as if Teff were cell 1's), each
  ! quantity formed in the order they are.
  subroutine trampedach_mesa_routine_pt(s, skip_partials, &
       lnT, dlnT_dL, dlnT_dlnR, dlnP_dlnM, lnP, dlnP_dL, dlnP_dlnR, dlnP_dlnkap, ierr)
    use const_def, only: pi, clight
    type(star_info), pointer :: s
    logical, intent(in) :: skip_partials
    real(dp), intent(out) :: lnT, dlnT_dL, dlnT_dlnR, dlnP_dlnM, lnP, dlnP_dL, dlnP_dlnR, dlnP_dlnkap
    integer, intent(out) :: ierr
    real(dp) :: L, R, M, kap, tau, teff, g, q, dqdtau, p0, pextra, pfactor, p, teff4, t4
    lnT = 0; dlnT_dL = 0; dlnT_dlnR = 0; dlnP_dlnM = 0
    lnP = 0; dlnP_dL = 0; dlnP_dlnR = 0; dlnP_dlnkap = 0
    L = s% L(1)
    R = s% r(1)
    M = s% m(1)
    kap = s% opacity(1)
    tau = s% tau_base * s% tau_factor
    teff = s% Teff
    g = s% cgrav(1) * M / (R * R)
    call trampedach_mesa_routine_q(s, tau, q, dqdtau, ierr)
    if (ierr /= 0) then
      call trampedach_mesa_routine_failed(s, 'q(tau) failed', ierr)
      return
    end if
    p0 = tau * g / kap
    pextra = (kap / tau) * (L / M) / (4d0 * pi * clight * s% cgrav(1)) * q
    pfactor = 1 + pextra
    p = p0 * pfactor
    lnP = log(p)
    teff4 = teff * teff * teff * teff
    t4 = 0.75d0 * teff4 * (tau + q)
    lnT = log(t4) * 0.25d0
    if (skip_partials) return
    dlnP_dL = p0 * (pextra / L) / p
    dlnP_dlnR = -2 * p0 * pfactor / p
    dlnP_dlnM = (p0 * pfactor + p0 * (-pextra)) / p
    dlnP_dlnkap = (-p0 * pfactor + p0 * pextra) / p
    dlnT_dL = 1 / (4 * L)
    dlnT_dlnR = -0.5d0
  end subroutine trampedach_mesa_routine_pt
