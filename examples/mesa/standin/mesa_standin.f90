! Stand-ins for the MESA modules examples/mesa/src/run_star_extras.f90 and the
! drop-in trampedach_mesa/ use, so that `make test` can compile and run them
! without MESA. They declare exactly
! the names, types and interfaces the example uses, as MESA's public source
! has them in MESA release 26.4.1 (MESAHub/mesa on GitHub, tag 26.4.1:
! const/public/const_def.f90, star_data/public/star_data_def.f90 and .inc,
! star_data/private/star_controls.inc, star/public/star_lib.f90,
! eos/public/eos_def.f90, kap/public/kap_def.f90, math/public/math_lib_intrinsic.f90,
! interp_1d/public/interp_1d_lib.f90, num/public/num_lib.f90). The values behind them are
! NOT MESA's: an ideal gas with radiation, and the toy opacity of
! tests/README.md, on a stand-in star. Nothing here is MESA code.
module const_def
  implicit none
  integer, parameter :: dp = kind(1d0)
  real(dp), parameter :: pi = 3.1415926535897932384626433832795_dp
  real(dp), parameter :: ln10 = 2.3025850929940456840179914546844_dp
  real(dp), parameter :: clight = 2.99792458d10
  ! sigma and a formed as MESA forms them (5.670374419184e-5: 3e-11 above
  ! CODATA's rounded 5.670374419e-5, which the library's a is made of).
  real(dp), parameter :: boltzm = 1.380649d-16, planck_h = 6.62607015d-27, hbar = planck_h / (2 * pi)
  real(dp), parameter :: boltz_sigma = (pi * pi * boltzm * boltzm * boltzm * boltzm) &
       / (60 * hbar * hbar * hbar * clight * clight)   ! erg cm^-2 s^-1 K^-4
  real(dp), parameter :: crad = boltz_sigma * 4 / clight  ! radiation constant a
  real(dp), parameter :: standard_cgrav = 6.67430d-8
  integer, parameter :: strlen = 256
end module const_def

module eos_def
  implicit none
  integer, parameter :: i_lnPgas = 1, i_chiRho = 8, i_chiT = 9, i_lnfree_e = 5, i_eta = 6
  integer, parameter :: num_eos_basic_results = 17, num_eos_d_dxa_results = 1
end module eos_def

module kap_def
  implicit none
  integer, parameter :: num_kap_fracs = 4
end module kap_def

! math_lib: exp10 (MESA's, with its intrinsic backend, is its own
! algorithm; here 10**x).
module math_lib
  use const_def, only: dp
  implicit none
contains
  subroutine math_init()
  end subroutine math_init

  elemental real(dp) function exp10(x)
    real(dp), intent(in) :: x
    exp10 = 10.0_dp**x
  end function exp10
end module math_lib

! interp_1d_lib: the piecewise monotonic cubic that mode 2 builds q(tau)
! with (Steffen 1990, A&A 239, 443: the slope at a node the parabola's
! through it and its neighbours, limited to keep each interval monotonic;
! at the ends the parabola's through the first or last three nodes, 0 if
! its sign is not the interval's, at most twice the interval's slope), in
! interp_1d_lib's layout (f1 = (4, nx): value, slope, then the quadratic
! and cubic coefficients of each interval); values and slopes at x held
! to the end nodes outside.
module interp_1d_lib
  use const_def, only: dp
  implicit none
contains
  subroutine interp_pm(x, nx, f1, nwork, work1, str, ierr)
    integer, intent(in) :: nx, nwork
    real(dp), intent(in) :: x(:)
    real(dp), intent(inout), pointer :: f1(:)
    real(dp), intent(inout), pointer :: work1(:)
    character(len=*) :: str
    integer, intent(out) :: ierr
    real(dp) :: h(nx), sl(nx), p
    integer :: i
    ierr = 0
    if (nx < 5 .or. nwork < 3 .or. size(work1) < 3 * nx .or. size(f1) < 4 * nx) then
      ierr = -1
      return
    end if
    do i = 1, nx - 1
      h(i) = x(i + 1) - x(i)
      if (h(i) == 0) then
        ierr = -1
        return
      end if
      sl(i) = (f1(4 * i + 1) - f1(4 * i - 3)) / h(i)
    end do
    do i = 2, nx - 1
      p = (sl(i - 1) * h(i) + sl(i) * h(i - 1)) / (h(i - 1) + h(i))
      f1(4 * i - 2) = (sign(1d0, sl(i - 1)) + sign(1d0, sl(i))) * min(abs(sl(i - 1)), abs(sl(i)), 0.5d0 * abs(p))
    end do
    f1(2) = end_slope(sl(1), sl(2), h(1), h(2))
    f1(4 * nx - 2) = end_slope(sl(nx - 1), sl(nx - 2), h(nx - 1), h(nx - 2))
    do i = 1, nx - 1
      f1(4 * i - 1) = (3 * sl(i) - 2 * f1(4 * i - 2) - f1(4 * i + 2)) / h(i)
      f1(4 * i) = (f1(4 * i - 2) + f1(4 * i + 2) - 2 * sl(i)) / (h(i) * h(i))
    end do
    f1(4 * nx - 1:4 * nx) = 0
  contains
    real(dp) function end_slope(s0, s1, h0, h1)
      real(dp), intent(in) :: s0, s1, h0, h1
      end_slope = s0 * (1 + h0 / (h0 + h1)) - s1 * h0 / (h0 + h1)
      if (end_slope * s0 <= 0) then
        end_slope = 0
      else if (abs(end_slope) > 2 * abs(s0)) then
        end_slope = 2 * s0
      end if
    end function end_slope
  end subroutine interp_pm

  subroutine interp_value_and_slope(init_x, nx, f1, xval, val, slope, ierr)
    real(dp), intent(in) :: init_x(:)
    integer, intent(in) :: nx
    real(dp), intent(in), pointer :: f1(:)
    real(dp), intent(in) :: xval
    real(dp), intent(out) :: val, slope
    integer, intent(out) :: ierr
    real(dp) :: x, d
    integer :: k
    ierr = 0
    x = min(max(xval, init_x(1)), init_x(nx))
    k = 1
    do while (k < nx - 1 .and. x > init_x(k + 1))
      k = k + 1
    end do
    d = x - init_x(k)
    val = f1(4 * k - 3) + d * (f1(4 * k - 2) + d * (f1(4 * k - 1) + d * f1(4 * k)))
    slope = f1(4 * k - 2) + 2 * d * (f1(4 * k - 1) + 1.5d0 * d * f1(4 * k))
  end subroutine interp_value_and_slope
end module interp_1d_lib

! num_lib: safe_root_with_guess, as mode 2 calls it: Newton from the guess
! while |f| falls, converged when |f| < max(epsy, epsx |df/dx|) (returning
! that x, not the next); else bisection between the brackets x1, x3.
module num_lib
  use const_def, only: dp
  implicit none
contains
  real(dp) function safe_root_with_guess(f, x_guess, dx, x1, x3, y1, y3, newt_imax, imax, epsx, epsy, &
       lrpar, rpar, lipar, ipar, ierr)
    interface
      real(dp) function f(x, dfdx, lrpar, rpar, lipar, ipar, ierr)
        import :: dp
        integer, intent(in) :: lrpar, lipar
        real(dp), intent(in) :: x
        real(dp), intent(out) :: dfdx
        integer, intent(inout), pointer :: ipar(:)
        real(dp), intent(inout), pointer :: rpar(:)
        integer, intent(out) :: ierr
      end function f
    end interface
    real(dp), intent(in) :: x_guess, dx, x1, x3, y1, y3, epsx, epsy
    integer, intent(in) :: newt_imax, imax, lrpar, lipar
    integer, intent(inout), pointer :: ipar(:)
    real(dp), intent(inout), pointer :: rpar(:)
    integer, intent(out) :: ierr
    real(dp) :: x, y, dydx, absy_prev, a, b, ya, ym, m
    integer :: i
    ierr = 0
    x = x_guess
    absy_prev = 0
    do i = 1, newt_imax
      y = f(x, dydx, lrpar, rpar, lipar, ipar, ierr)
      if (ierr /= 0) exit
      if (abs(y) < max(epsy, abs(dydx) * epsx)) then
        safe_root_with_guess = x
        return
      end if
      if (dydx == 0 .or. (i > 1 .and. abs(y) > absy_prev)) exit
      absy_prev = abs(y)
      x = x - y / dydx
    end do
    ! Bisection between x1 and x3 (dx, y1 and y3 are not needed here).
    a = x1; b = x3
    ya = f(a, dydx, lrpar, rpar, lipar, ipar, ierr)
    do i = 1, max(imax, 200)
      if (ierr /= 0) exit
      m = (a + b) / 2
      ym = f(m, dydx, lrpar, rpar, lipar, ipar, ierr)
      if (abs(b - a) < epsx .or. abs(ym) < epsy) exit
      if ((ym < 0) .eqv. (ya < 0)) then
        a = m; ya = ym
      else
        b = m
      end if
    end do
    safe_root_with_guess = (a + b) / 2
  end function safe_root_with_guess
end module num_lib

module star_def
  use const_def, only: dp
  implicit none
  integer, parameter :: maxlen_history_column_name = 80, maxlen_profile_column_name = 80
  integer, parameter :: keep_going = 0, terminate = 3, t_extras_check_model = 20
  integer, parameter :: max_star_handles = 10, num_x_ctrls = 100

  abstract interface
    subroutine other_id_ierr(id, ierr)
      integer, intent(in) :: id
      integer, intent(out) :: ierr
    end subroutine other_id_ierr
    subroutine other_photo_write_interface(id, iounit)
      integer, intent(in) :: id, iounit
    end subroutine other_photo_write_interface
    subroutine other_photo_read_interface(id, iounit, ierr)
      integer, intent(in) :: id, iounit
      integer, intent(out) :: ierr
    end subroutine other_photo_read_interface
    subroutine other_surface_pt_iface(id, skip_partials, &
         lnT_surf, dlnT_dL, dlnT_dlnR, dlnT_dlnM, dlnT_dlnkap, &
         lnP_surf, dlnP_dL, dlnP_dlnR, dlnP_dlnM, dlnP_dlnkap, ierr)
      import :: dp
      integer, intent(in) :: id
      logical, intent(in) :: skip_partials
      real(dp), intent(out) :: lnT_surf, dlnT_dL, dlnT_dlnR, dlnT_dlnM, dlnT_dlnkap, &
           lnP_surf, dlnP_dL, dlnP_dlnR, dlnP_dlnM, dlnP_dlnkap
      integer, intent(out) :: ierr
    end subroutine other_surface_pt_iface
    subroutine extras_startup_interface(id, restart, ierr)
      integer, intent(in) :: id
      integer, intent(out) :: ierr
      logical, intent(in) :: restart
    end subroutine extras_startup_interface
    integer function extras_id_function(id)
      integer, intent(in) :: id
    end function extras_id_function
    subroutine data_for_extra_history_columns_interface(id, n, names, vals, ierr)
      import :: dp
      integer, intent(in) :: id, n
      character(len=80) :: names(n)
      real(dp) :: vals(n)
      integer, intent(out) :: ierr
    end subroutine data_for_extra_history_columns_interface
    subroutine data_for_extra_profile_columns_interface(id, n, nz, names, vals, ierr)
      import :: dp
      integer, intent(in) :: id, n, nz
      character(len=80) :: names(n)
      real(dp) :: vals(nz, n)
      integer, intent(out) :: ierr
    end subroutine data_for_extra_profile_columns_interface
  end interface

  ! The fields of star_job the astero example sets.
  type star_job_controls
    real(dp) :: initial_h1 = 0, initial_h2 = 0, initial_he3 = 0, initial_he4 = 0
    logical :: set_uniform_initial_composition = .false.
  end type star_job_controls

  ! The fields of star_info the example reads and writes, with MESA's names.
  type star_info
    type(star_job_controls) :: job
    real(dp) :: surface_h1 = 0.7_dp, surface_he3 = 0, surface_he4 = 0.28_dp
    integer :: id = 1, nz = 0, species = 0, termination_code = 0
    real(dp), pointer :: L(:) => null(), r(:) => null(), m(:) => null(), cgrav(:) => null()
    real(dp), pointer :: tau(:) => null(), alpha_mlt(:) => null(), gradr_factor(:) => null()
    real(dp), pointer :: opacity(:) => null(), xa(:, :) => null(), zbar(:) => null()
    real(dp), pointer :: X(:) => null(), Z(:) => null()
    real(dp) :: Teff = -1, photosphere_logg = 0, tau_base = 2 / 3d0, tau_factor = 1, mixing_length_alpha = 2
    real(dp) :: x_ctrl(num_x_ctrls) = 0
    integer :: x_integer_ctrl(num_x_ctrls) = 0
    logical :: report_ierr = .false.
    logical :: use_other_alpha_mlt = .false., use_other_surface_PT = .false., use_other_gradr_factor = .false.
    procedure(other_id_ierr), pointer, nopass :: other_alpha_mlt => null(), other_gradr_factor => null()
    procedure(other_surface_pt_iface), pointer, nopass :: other_surface_PT => null()
    ! MESA sets these to its defaults (which do nothing) before extras_controls.
    procedure(other_photo_write_interface), pointer, nopass :: other_photo_write => null()
    procedure(other_photo_read_interface), pointer, nopass :: other_photo_read => null()
    procedure(extras_startup_interface), pointer, nopass :: extras_startup => null()
    procedure(extras_id_function), pointer, nopass :: extras_start_step => null()
    procedure(extras_id_function), pointer, nopass :: extras_check_model => null(), extras_finish_step => null()
    procedure(other_id_ierr), pointer, nopass :: extras_after_evolve => null()
    procedure(extras_id_function), pointer, nopass :: how_many_extra_history_columns => null()
    procedure(data_for_extra_history_columns_interface), pointer, nopass :: data_for_extra_history_columns => null()
    procedure(extras_id_function), pointer, nopass :: how_many_extra_profile_columns => null()
    procedure(data_for_extra_profile_columns_interface), pointer, nopass :: data_for_extra_profile_columns => null()
  end type star_info

  type(star_info), target, save :: star_handles(max_star_handles)

contains

  subroutine star_ptr(id, s, ierr)
    integer, intent(in) :: id
    type(star_info), pointer :: s
    integer, intent(out) :: ierr
    ierr = -1
    if (id < 1 .or. id > max_star_handles) return
    s => star_handles(id)
    ierr = 0
  end subroutine star_ptr
end module star_def

module star_lib
  use const_def
  use eos_def
  use kap_def, only: num_kap_fracs
  use star_def, only: star_ptr, star_info
  implicit none
  ! Multiplies the stand-in opacity, so that a test can vary ln kappa.
  real(dp), save :: standin_kap_factor = 1
  ! The EOS's chiRho rounded to 0, as MESA's run with a Saha EOS returned it
  ! at P_gas = 5e-12 P (the top of the integrated atmosphere).
  logical, save :: standin_chirho_zero = .false.
  real(dp), parameter, private :: mu = 1.3_dp, amu = 1.66053906660d-24, kerg = 1.380649d-16
contains

  ! Stand-in: the two history columns the astero example's constraints read.
  real(dp) function star_get_history_output(s, name, ierr)
    type(star_info), pointer :: s
    character(len=*), intent(in) :: name
    integer, intent(out), optional :: ierr
    integer :: e
    e = 0
    select case (name)
    case ('log_L')
      star_get_history_output = log10(s% L(1) / 3.828d33)
    case ('log_R')
      star_get_history_output = log10(s% r(1) / 6.957d10)
    case default
      star_get_history_output = -huge(1d0)
      e = 1
    end select
    if (present(ierr)) ierr = e
  end function star_get_history_output

  ! Stand-in: an ideal gas of mean molecular weight 1.3 (Pgas = rho k T / (mu m_u)).
  subroutine star_solve_eos_given_PgasT_auto(id, k, xa, logT, logPgas, logRho_tol, logPgas_tol, &
       logRho, res, dres_dlnRho, dres_dlnT, dres_dxa, ierr)
    integer, intent(in) :: id, k
    real(dp), intent(in) :: xa(:), logT, logPgas, logRho_tol, logPgas_tol
    real(dp), intent(out) :: logRho
    real(dp), dimension(num_eos_basic_results), intent(out) :: res, dres_dlnRho, dres_dlnT
    real(dp), dimension(:, :), intent(out) :: dres_dxa
    integer, intent(out) :: ierr
    real(dp) :: pgas, prad, t
    t = 10**logT
    pgas = 10**logPgas
    prad = crad * t**4 / 3
    logRho = log10(pgas * mu * amu / (kerg * t))
    res = 0
    dres_dlnRho = 0
    dres_dlnT = 0
    dres_dxa = 0
    res(i_lnPgas) = log(pgas)
    ! chi of the total pressure Pgas + Prad.
    res(i_chiRho) = pgas / (pgas + prad)
    if (standin_chirho_zero) res(i_chiRho) = 0
    res(i_chiT) = (pgas + 4 * prad) / (pgas + prad)
    ierr = 0
  end subroutine star_solve_eos_given_PgasT_auto

  ! Stand-in: the toy opacity of tests/README.md in (rho, T), with its partials.
  subroutine star_get_kap(id, k, zbar, xa, logRho, logT, lnfree_e, dlnfree_e_dlnRho, dlnfree_e_dlnT, &
       eta, deta_dlnRho, deta_dlnT, kap_fracs, kap, dlnkap_dlnRho, dlnkap_dlnT, ierr)
    integer, intent(in) :: id, k
    real(dp), intent(in) :: zbar, logRho, logT, lnfree_e, dlnfree_e_dlnRho, dlnfree_e_dlnT, eta, deta_dlnRho, deta_dlnT
    real(dp), intent(in), pointer :: xa(:)
    real(dp), intent(out) :: kap_fracs(num_kap_fracs)
    real(dp), intent(out) :: kap, dlnkap_dlnRho, dlnkap_dlnT
    integer, intent(out) :: ierr
    real(dp) :: rho, t, hminus, ion, es
    rho = 10**logRho
    t = 10**logT
    hminus = 2.5d-31 * rho**0.5_dp * t**9
    ion = 1 / (1 + exp((1d4 - t) / 800))
    es = 0.2_dp * (1 + 0.7_dp) * ion
    kap = (hminus + es + 1d-4) * standin_kap_factor
    dlnkap_dlnRho = 0.5_dp * hminus * standin_kap_factor / kap
    dlnkap_dlnT = (9 * hminus + es * (1 - ion) * t / 800) * standin_kap_factor / kap
    kap_fracs = 0
    ierr = 0
  end subroutine star_get_kap
end module star_lib
