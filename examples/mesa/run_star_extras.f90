! trampedach in MESA: the calibrated mixing length, the outer boundary
! condition from the simulations' T(tau) relation with MESA's own EOS and
! opacity, and the same T(tau) carried through the envelope by the
! radiative-gradient factor. Copy this file to your work directory's
! src/run_star_extras.f90 (or merge its extras_controls and the three
! trampedach_* routines into yours), and see README.md here for the inlist
! and the link line.
!
! Written for MESA's public source as of commit 0725f630 of MESAHub/mesa
! (the hooks of star/other/other_alpha_mlt.f90, other_surface_pt.f90 and
! other_gradr_factor.f90). Not run inside MESA here: `make test` compiles it
! against stand-ins of the MESA modules (examples/mesa/standin) and checks
! the hooks on a stand-in star.
module run_star_extras
  use, intrinsic :: iso_c_binding, only: c_double, c_ptr, c_loc, c_f_pointer
  use const_def, only: dp, pi, ln10, boltz_sigma, crad
  use star_def
  use trampedach, only: alpha_interp, ttau_atmosphere, ttau_gradr_factor, t_of_tau_d, ttau_int, ttau_ok, ttau_outside
  implicit none

  ! What the opacity routine needs that TTAU_ATMOSPHERE does not know: the
  ! star, and the radiation pressure at tau -> 0 (see trampedach_surface_PT).
  type :: kap_data
    integer :: id
    real(dp) :: prad0
  end type kap_data

contains

  subroutine extras_controls(id, ierr)
    integer, intent(in) :: id
    integer, intent(out) :: ierr
    type(star_info), pointer :: s
    call star_ptr(id, s, ierr)
    if (ierr /= 0) return
    s% other_alpha_mlt => trampedach_alpha_mlt
    s% other_surface_PT => trampedach_surface_PT
    s% other_gradr_factor => trampedach_gradr_factor
  end subroutine extras_controls

  ! Teff (K) and log10 g (cgs) of the star's surface.
  subroutine surface(s, teff, logg)
    type(star_info), pointer :: s
    real(dp), intent(out) :: teff, logg
    teff = (s% L(1) / (4 * pi * boltz_sigma * s% r(1)**2))**0.25_dp
    logg = log10(s% cgrav(1) * s% m(1) / s% r(1)**2)
  end subroutine surface

  ! other_alpha_mlt: the calibrated alpha at the star's Teff and surface
  ! gravity, for every zone. Outside the grid of simulations (ierr =
  ! ttau_outside) it is the value at the nearest point of the grid's hull.
  subroutine trampedach_alpha_mlt(id, ierr)
    integer, intent(in) :: id
    integer, intent(out) :: ierr
    type(star_info), pointer :: s
    real(dp) :: teff, logg, alpha
    integer(ttau_int) :: ttau_ierr
    call star_ptr(id, s, ierr)
    if (ierr /= 0) return
    call surface(s, teff, logg)
    call alpha_interp(teff, logg, alpha, ttau_ierr)
    if (ttau_ierr < 0) then
      ierr = -1
      return
    end if
    s% alpha_mlt(1:s% nz) = alpha
  end subroutine trampedach_alpha_mlt

  ! other_surface_PT: ln T and ln P at the outer boundary, tau_surf =
  ! tau_factor tau_base, from TTAU_ATMOSPHERE, with their partials in L, ln R,
  ! ln M and ln kappa.
  !
  ! The chain rule, with Teff = (L / (4 pi sigma R^2))^(1/4), g = G M / R^2:
  !   d ln Teff / d L = 1 / (4 L),  d ln Teff / d ln R = -1/2,  d ln Teff / d ln M = 0,
  !   d ln g / d L = 0,             d ln g / d ln R = -2,       d ln g / d ln M = 1,
  ! so for X = ln T or ln P:
  !   dX/dL    = (dX/d ln Teff) / (4 L)
  !   dX/d ln R = -(dX/d ln Teff) / 2 - 2 (dX/d ln g)
  !   dX/d ln M = dX/d ln g
  ! and dX/d ln kappa is TTAU_ATMOSPHERE's (0 for ln T: T(tau) does not see kappa).
  !
  ! Radiation pressure: TTAU_ATMOSPHERE integrates dP/dtau = g / kappa from
  ! P = 0 at tau = 0. MESA's pressure includes radiation, whose pressure at
  ! tau -> 0 is Prad0 = a T0^4 / 3, T0 = T(tau -> 0): the total pressure is
  ! P = P_hyd + Prad0 (as MESA's own atmospheres start from Prad there), and
  ! the gas pressure Pgas = P - a T^4 / 3 is what the opacity routine gives
  ! the EOS.
  subroutine trampedach_surface_PT(id, skip_partials, &
       lnT_surf, dlnT_dL, dlnT_dlnR, dlnT_dlnM, dlnT_dlnkap, &
       lnP_surf, dlnP_dL, dlnP_dlnR, dlnP_dlnM, dlnP_dlnkap, ierr)
    integer, intent(in) :: id
    logical, intent(in) :: skip_partials
    real(dp), intent(out) :: lnT_surf, dlnT_dL, dlnT_dlnR, dlnT_dlnM, dlnT_dlnkap, &
         lnP_surf, dlnP_dL, dlnP_dlnR, dlnP_dlnM, dlnP_dlnkap
    integer, intent(out) :: ierr
    type(star_info), pointer :: s
    type(kap_data), target :: kd
    real(dp) :: teff, logg, tau_surf, lnp_hyd, dp_dlnteff, dp_dlng, dp_dlnkap, dt_dlnteff, dt_dlng
    real(dp) :: t0, dt0_dtau, dt0_dteff, dt0_dlogg, p, f_hyd, dlnp_dlnteff, dlnp_dlng
    real(dp), parameter :: tau_top = 1d-30
    integer(ttau_int) :: ttau_ierr
    call star_ptr(id, s, ierr)
    if (ierr /= 0) return
    call surface(s, teff, logg)
    tau_surf = s% tau_factor * s% tau_base
    ! T(tau -> 0) and its partials, for Prad0 = a T0^4 / 3.
    call t_of_tau_d(teff, logg, tau_top, t0, dt0_dtau, dt0_dteff, dt0_dlogg, ttau_ierr)
    if (ttau_ierr < 0) then
      ierr = -1
      return
    end if
    kd = kap_data(id, crad * t0**4 / 3)
    call ttau_atmosphere(teff, logg, tau_surf, mesa_kap, c_loc(kd), lnp_hyd, lnT_surf, &
         dp_dlnteff, dp_dlng, dp_dlnkap, dt_dlnteff, dt_dlng, ttau_ierr)
    if (ttau_ierr < 0) then
      ierr = -1
      return
    end if
    p = exp(lnp_hyd) + kd% prad0
    lnP_surf = log(p)
    ! d ln P = f_hyd d ln P_hyd + (1 - f_hyd) 4 d ln T0, f_hyd = P_hyd / P.
    f_hyd = exp(lnp_hyd) / p
    dlnp_dlnteff = f_hyd * dp_dlnteff + (1 - f_hyd) * 4 * dt0_dteff * teff / t0
    dlnp_dlng = f_hyd * dp_dlng + (1 - f_hyd) * 4 * dt0_dlogg / (t0 * ln10)
    ierr = 0
    if (skip_partials) then
      dlnT_dL = 0; dlnT_dlnR = 0; dlnT_dlnM = 0; dlnT_dlnkap = 0
      dlnP_dL = 0; dlnP_dlnR = 0; dlnP_dlnM = 0; dlnP_dlnkap = 0
      return
    end if
    dlnT_dL = dt_dlnteff / (4 * s% L(1))
    dlnT_dlnR = -dt_dlnteff / 2 - 2 * dt_dlng
    dlnT_dlnM = dt_dlng
    dlnT_dlnkap = 0
    dlnP_dL = dlnp_dlnteff / (4 * s% L(1))
    dlnP_dlnR = -dlnp_dlnteff / 2 - 2 * dlnp_dlng
    dlnP_dlnM = dlnp_dlng
    dlnP_dlnkap = f_hyd * dp_dlnkap
  end subroutine trampedach_surface_PT

  ! The opacity routine for TTAU_ATMOSPHERE: MESA's EOS and opacity for the
  ! star's surface composition at (ln P_hyd, ln T), with kappa's partials
  ! converted from (rho, T) to (P_hyd, T) by the EOS's chiRho, chiT.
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

  ! other_gradr_factor: 1 + dq/dtau at every zone's optical depth, so that
  ! the envelope follows the same T(tau) relation as the boundary (with the
  ! grid relation: the simulations' q(tau) at this star's Teff and log g).
  subroutine trampedach_gradr_factor(id, ierr)
    integer, intent(in) :: id
    integer, intent(out) :: ierr
    type(star_info), pointer :: s
    real(dp) :: teff, logg, f
    integer(ttau_int) :: ttau_ierr
    integer :: k
    call star_ptr(id, s, ierr)
    if (ierr /= 0) return
    call surface(s, teff, logg)
    do k = 1, s% nz
      call ttau_gradr_factor(teff, logg, s% tau(k), f, ttau_ierr)
      if (ttau_ierr < 0) then
        ierr = -1
        return
      end if
      s% gradr_factor(k) = f
    end do
  end subroutine trampedach_gradr_factor

end module run_star_extras
