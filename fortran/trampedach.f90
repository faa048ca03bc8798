! trampedach: mixing-length alpha and T(tau) relations calibrated on 3D
! convection simulations (Trampedach et al. 2014, MNRAS 442, 805; 445, 4366).
!
! Explicit interfaces and constants for Fortran 90 and later codes:
!
!     use trampedach
!     call alpha_interp(teff, logg, alpha, ierr)
!
! Declarations only; the code is in libtrampedach (link -ltrampedach).
! Fortran 77 codes need none of this: CALL ALPHA_INTERP(...) links directly.
!
! Units: Teff and T in K, logg = log10 g in cgs, tau the Rosseland optical
! depth (linear). On ierr < 0 every real output is NaN. Thread-safe.
! The ttau_* constants equal the IERR codes of include/trampedach.h.
module trampedach
  use, intrinsic :: iso_c_binding, only: c_double, c_int, c_char, c_size_t
  implicit none
  private

  integer, parameter, public :: ttau_ok = 0              ! success
  integer, parameter, public :: ttau_outside = 1         ! outside the grid: value of the nearest hull point
  integer, parameter, public :: ttau_invalid = -1        ! NaN, Inf, Teff <= 0, tau <= 0, T <= 0
  integer, parameter, public :: ttau_no_data = -2        ! no Hopf table, or data file unreadable
  integer, parameter, public :: ttau_no_solution = -3    ! TAU_OF_T: T at or below T(tau -> 0)
  integer, parameter, public :: ttau_already_loaded = -4 ! TTAU_INIT / TTAU_SET_RELATION too late
  integer, parameter, public :: ttau_internal = -5       ! a bug in trampedach, caught

  public :: alpha_interp, alpha_interp_d, alpha_sigma, hopf_q, hopf_q_vec, t_of_tau, t_of_tau_d, tau_of_t
  public :: ttau_init, ttau_set_relation, ttau_errmsg, ttau_load_count

  interface
    ! Mixing-length parameter alpha at (teff, logg).
    subroutine alpha_interp(teff, logg, alpha, ierr) bind(C, name='alpha_interp_')
      import :: c_double, c_int
      real(c_double), intent(in) :: teff, logg
      real(c_double), intent(out) :: alpha
      integer(c_int), intent(out) :: ierr
    end subroutine alpha_interp

    ! alpha and d alpha / d ln Teff, d alpha / d log g.
    subroutine alpha_interp_d(teff, logg, alpha, dadlnteff, dadlogg, ierr) bind(C, name='alpha_interp_d_')
      import :: c_double, c_int
      real(c_double), intent(in) :: teff, logg
      real(c_double), intent(out) :: alpha, dadlnteff, dadlogg
      integer(c_int), intent(out) :: ierr
    end subroutine alpha_interp_d

    ! Standard deviation of alpha at (teff, logg).
    subroutine alpha_sigma(teff, logg, sigma, ierr) bind(C, name='alpha_sigma_')
      import :: c_double, c_int
      real(c_double), intent(in) :: teff, logg
      real(c_double), intent(out) :: sigma
      integer(c_int), intent(out) :: ierr
    end subroutine alpha_sigma

    ! Hopf function q(tau) and dq/dtau at (teff, logg).
    subroutine hopf_q(teff, logg, tau, q, dqdtau, ierr) bind(C, name='hopf_q_')
      import :: c_double, c_int
      real(c_double), intent(in) :: teff, logg, tau
      real(c_double), intent(out) :: q, dqdtau
      integer(c_int), intent(out) :: ierr
    end subroutine hopf_q

    ! q and dq/dtau at n depths for one (teff, logg), located once.
    subroutine hopf_q_vec(teff, logg, n, tau, q, dqdtau, ierr) bind(C, name='hopf_q_vec_')
      import :: c_double, c_int
      real(c_double), intent(in) :: teff, logg
      integer(c_int), intent(in) :: n
      real(c_double), intent(in) :: tau(n)
      real(c_double), intent(out) :: q(n), dqdtau(n)
      integer(c_int), intent(out) :: ierr
    end subroutine hopf_q_vec

    ! T and dT/dtau from T^4 = 3/4 Teff^4 (tau + q(tau)).
    subroutine t_of_tau(teff, logg, tau, t, dtdtau, ierr) bind(C, name='t_of_tau_')
      import :: c_double, c_int
      real(c_double), intent(in) :: teff, logg, tau
      real(c_double), intent(out) :: t, dtdtau
      integer(c_int), intent(out) :: ierr
    end subroutine t_of_tau

    ! T and dT/dtau, dT/dTeff, dT/dlog g.
    subroutine t_of_tau_d(teff, logg, tau, t, dtdtau, dtdteff, dtdlogg, ierr) bind(C, name='t_of_tau_d_')
      import :: c_double, c_int
      real(c_double), intent(in) :: teff, logg, tau
      real(c_double), intent(out) :: t, dtdtau, dtdteff, dtdlogg
      integer(c_int), intent(out) :: ierr
    end subroutine t_of_tau_d

    ! tau at which the T(tau) relation gives t.
    subroutine tau_of_t(teff, logg, t, tau, ierr) bind(C, name='tau_of_t_')
      import :: c_double, c_int
      real(c_double), intent(in) :: teff, logg, t
      real(c_double), intent(out) :: tau
      integer(c_int), intent(out) :: ierr
    end subroutine tau_of_t

    ! Number of grid loads in this process so far (0 or 1; for tests).
    subroutine ttau_load_count(n) bind(C, name='ttau_load_count_')
      import :: c_int
      integer(c_int), intent(out) :: n
    end subroutine ttau_load_count

    subroutine ttau_init_c(path, path_len, ierr) bind(C, name='ttau_init_c')
      import :: c_char, c_size_t, c_int
      character(kind=c_char), intent(in) :: path(*)
      integer(c_size_t), value :: path_len
      integer(c_int), intent(out) :: ierr
    end subroutine ttau_init_c

    subroutine ttau_set_relation_c(name, name_len, ierr) bind(C, name='ttau_set_relation_c')
      import :: c_char, c_size_t, c_int
      character(kind=c_char), intent(in) :: name(*)
      integer(c_size_t), value :: name_len
      integer(c_int), intent(out) :: ierr
    end subroutine ttau_set_relation_c

    subroutine ttau_errmsg_c(msg, msg_len) bind(C, name='ttau_errmsg_c')
      import :: c_char, c_size_t
      character(kind=c_char), intent(out) :: msg(*)
      integer(c_size_t), value :: msg_len
    end subroutine ttau_errmsg_c
  end interface

contains

  ! Choose the data file (layout of TtauFeH0.dat) before any other call.
  subroutine ttau_init(path, ierr)
    character(len=*), intent(in) :: path
    integer, intent(out) :: ierr
    integer(c_int) :: cierr
    call ttau_init_c(path, int(len(path), c_size_t), cierr)
    ierr = cierr
  end subroutine ttau_init

  ! Choose the T(tau) relation before first use: grid, grid_solar,
  ! trampedach_solar, eddington, krishna_swamy, val_c.
  subroutine ttau_set_relation(name, ierr)
    character(len=*), intent(in) :: name
    integer, intent(out) :: ierr
    integer(c_int) :: cierr
    call ttau_set_relation_c(name, int(len(name), c_size_t), cierr)
    ierr = cierr
  end subroutine ttau_set_relation

  ! Message of this thread's last non-zero ierr, blank-padded to len(msg).
  subroutine ttau_errmsg(msg)
    character(len=*), intent(out) :: msg
    call ttau_errmsg_c(msg, int(len(msg), c_size_t))
  end subroutine ttau_errmsg

end module trampedach
