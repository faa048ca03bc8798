! Stand-ins for the MESA modules examples/mesa/src/run_star_extras.f90 and the
! drop-in trampedach_mesa/ use, so that `make test` can compile and run them
! without MESA. They declare exactly
! the names, types and interfaces the example uses, as MESA's public source
! has them in MESA release 26.4.1 (MESAHub/mesa on GitHub, tag 26.4.1:
! const/public/const_def.f90, star_data/public/star_data_def.f90 and .inc,
! star_data/private/star_controls.inc, star/public/star_lib.f90,
! eos/public/eos_def.f90, kap/public/kap_def.f90). The values behind them are
! NOT MESA's: an ideal gas with radiation, and the toy opacity of
! tests/README.md, on a stand-in star. Nothing here is MESA code.
module const_def
  implicit none
  integer, parameter :: dp = kind(1d0)
  real(dp), parameter :: pi = 3.1415926535897932384626433832795_dp
  real(dp), parameter :: ln10 = 2.3025850929940456840179914546844_dp
  real(dp), parameter :: boltz_sigma = 5.670374419d-5   ! erg cm^-2 s^-1 K^-4
  real(dp), parameter :: clight = 2.99792458d10
  real(dp), parameter :: crad = 4 * boltz_sigma / clight  ! radiation constant a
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
    real(dp) :: Teff = -1, photosphere_logg = 0, tau_base = 2 / 3d0, tau_factor = 1, mixing_length_alpha = 2
    real(dp) :: x_ctrl(num_x_ctrls) = 0
    integer :: x_integer_ctrl(num_x_ctrls) = 0
    logical :: report_ierr = .false.
    logical :: use_other_alpha_mlt = .false., use_other_surface_PT = .false., use_other_gradr_factor = .false.
    procedure(other_id_ierr), pointer, nopass :: other_alpha_mlt => null(), other_gradr_factor => null()
    procedure(other_surface_pt_iface), pointer, nopass :: other_surface_PT => null()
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
