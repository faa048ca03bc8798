! trampedach: mixing-length alpha, T(tau) relations and the outer boundary
! condition calibrated on 3D convection simulations (Trampedach et al. 2014,
! MNRAS 442, 805; 445, 4366).
!
! Explicit interfaces and constants for Fortran 2003 and later codes:
!
!     use trampedach
!     call alpha_interp(teff, logg, alpha, ierr)
!
! Declarations only; the code is in libtrampedach (link -ltrampedach).
! Fortran 77 codes need none of this: CALL ALPHA_INTERP(...) links directly.
!
! Integers: every INTEGER argument is integer(ttau_int), a C int. Codes
! compiled with -fdefault-integer-8 compile this file with -DTRAMPEDACH_ILP64
! (ttau_int is then 8 bytes) and link -ltrampedach_ilp64 instead.
! The .F90 suffix makes compilers run the preprocessor on it.
!
! Units: Teff and T in K, logg = log10 g in cgs, tau the Rosseland optical
! depth (linear), P in dyn cm^-2, kappa in cm^2 g^-1; the atmosphere's
! logarithms are natural. On ierr < 0 every real output is NaN. Thread-safe.
! The ttau_* constants equal the IERR codes of include/trampedach.h.
module trampedach
  use, intrinsic :: iso_c_binding, only: c_double, c_int, c_int64_t, c_char, c_size_t, c_ptr
  implicit none
  private

#if defined(TRAMPEDACH_ILP64)
  integer, parameter, public :: ttau_int = c_int64_t   ! libtrampedach_ilp64
#else
  integer, parameter, public :: ttau_int = c_int       ! libtrampedach
#endif

  integer(ttau_int), parameter, public :: ttau_ok = 0              ! success
  integer(ttau_int), parameter, public :: ttau_outside = 1         ! outside the grid: value of the nearest boundary point
  integer(ttau_int), parameter, public :: ttau_invalid = -1        ! NaN, Inf, Teff <= 0, tau <= 0, T <= 0, null KAP ...
  integer(ttau_int), parameter, public :: ttau_no_data = -2        ! no q(tau) table, or data file unreadable
  integer(ttau_int), parameter, public :: ttau_no_solution = -3    ! TAU_OF_T below T(tau -> 0); atmosphere not integrated to TAUB
  integer(ttau_int), parameter, public :: ttau_already_loaded = -4 ! TTAU_INIT / TTAU_SET_TRIANGULATION / TTAU_SET_RELATION too late
  integer(ttau_int), parameter, public :: ttau_internal = -5       ! a bug in trampedach, caught
  integer(ttau_int), parameter, public :: ttau_opacity = -6        ! the opacity routine failed or gave a bad kappa
  ! The physical window: a Teff (K), log g or tau outside it is IERR -1 (no
  ! star has it; it is what a wrong argument looks like).
  real(c_double), parameter, public :: ttau_teff_min = 100, ttau_teff_max = 1d6
  real(c_double), parameter, public :: ttau_log_g_min = -3, ttau_log_g_max = 10
  real(c_double), parameter, public :: ttau_tau_min = 1d-100, ttau_tau_max = 1d100
  ! Longest TTAU_ERRMSG message, not counting the file names it repeats.
  integer(ttau_int), parameter, public :: ttau_errmsg_max = 240

  public :: alpha_interp, alpha_interp_d, alpha_interp_vec, alpha_sigma
  public :: hopf_q, hopf_q2, hopf_q_vec, t_of_tau, t_of_tau_d, tau_of_t, ttau_gradr_factor
  public :: ttau_atmosphere, ttau_atmosphere_profile, ttau_photosphere, ttau_kap_fn, ttau_set_atmosphere
  public :: ttau_atmosphere_p
  public :: ttau_init, ttau_set_triangulation, ttau_set_relation, ttau_errmsg, ttau_errmsg_len, ttau_ierr_string
  public :: ttau_load_count, ttau_version

  abstract interface
    ! The opacity routine TTAU_ATMOSPHERE calls: kappa (cm^2/g) at
    ! (lnp, lnt), with d ln kappa / d ln P at constant T and d ln kappa /
    ! d ln T at constant P. kdata is the address of the caller's KDATA
    ! (c_f_pointer gives it back); ierr /= 0 refuses the state (the start
    ! moves up, a step is tried shorter; IERR -6 where neither gets past).
    ! TTAU_ATMOSPHERE_P calls the same interface for kappa and ierr only:
    ! it never reads dlnkap_dlnp, dlnkap_dlnt (they may be left unset).
    subroutine ttau_kap_fn(lnp, lnt, kdata, kappa, dlnkap_dlnp, dlnkap_dlnt, ierr) bind(C)
      import :: c_double, c_ptr, ttau_int
      real(c_double), intent(in) :: lnp, lnt
      type(c_ptr), value :: kdata
      real(c_double), intent(out) :: kappa, dlnkap_dlnp, dlnkap_dlnt
      integer(ttau_int), intent(out) :: ierr
    end subroutine ttau_kap_fn
  end interface

  interface
    ! Mixing-length parameter alpha at (teff, logg).
    subroutine alpha_interp(teff, logg, alpha, ierr) bind(C, name='alpha_interp_')
      import :: c_double, ttau_int
      real(c_double), intent(in) :: teff, logg
      real(c_double), intent(out) :: alpha
      integer(ttau_int), intent(out) :: ierr
    end subroutine alpha_interp

    ! alpha and d alpha / d ln Teff, d alpha / d log g.
    subroutine alpha_interp_d(teff, logg, alpha, dadlnteff, dadlogg, ierr) bind(C, name='alpha_interp_d_')
      import :: c_double, ttau_int
      real(c_double), intent(in) :: teff, logg
      real(c_double), intent(out) :: alpha, dadlnteff, dadlogg
      integer(ttau_int), intent(out) :: ierr
    end subroutine alpha_interp_d

    ! alpha at n points, with one ierr per point.
    subroutine alpha_interp_vec(n, teff, logg, alpha, ierr) bind(C, name='alpha_interp_vec_')
      import :: c_double, ttau_int
      integer(ttau_int), intent(in) :: n
      real(c_double), intent(in) :: teff(n), logg(n)
      real(c_double), intent(out) :: alpha(n)
      integer(ttau_int), intent(out) :: ierr(n)
    end subroutine alpha_interp_vec

    ! Standard deviation of alpha at (teff, logg).
    subroutine alpha_sigma(teff, logg, sigma, ierr) bind(C, name='alpha_sigma_')
      import :: c_double, ttau_int
      real(c_double), intent(in) :: teff, logg
      real(c_double), intent(out) :: sigma
      integer(ttau_int), intent(out) :: ierr
    end subroutine alpha_sigma

    ! Hopf function q(tau) and dq/dtau at (teff, logg).
    subroutine hopf_q(teff, logg, tau, q, dqdtau, ierr) bind(C, name='hopf_q_')
      import :: c_double, ttau_int
      real(c_double), intent(in) :: teff, logg, tau
      real(c_double), intent(out) :: q, dqdtau
      integer(ttau_int), intent(out) :: ierr
    end subroutine hopf_q

    ! q, dq/dtau and d2q/dtau2 at (teff, logg).
    subroutine hopf_q2(teff, logg, tau, q, dqdtau, d2qdtau2, ierr) bind(C, name='hopf_q2_')
      import :: c_double, ttau_int
      real(c_double), intent(in) :: teff, logg, tau
      real(c_double), intent(out) :: q, dqdtau, d2qdtau2
      integer(ttau_int), intent(out) :: ierr
    end subroutine hopf_q2

    ! q and dq/dtau at n depths for one (teff, logg), located once.
    subroutine hopf_q_vec(teff, logg, n, tau, q, dqdtau, ierr) bind(C, name='hopf_q_vec_')
      import :: c_double, ttau_int
      real(c_double), intent(in) :: teff, logg
      integer(ttau_int), intent(in) :: n
      real(c_double), intent(in) :: tau(n)
      real(c_double), intent(out) :: q(n), dqdtau(n)
      integer(ttau_int), intent(out) :: ierr
    end subroutine hopf_q_vec

    ! T and dT/dtau from T^4 = 3/4 Teff^4 (tau + q(tau)).
    subroutine t_of_tau(teff, logg, tau, t, dtdtau, ierr) bind(C, name='t_of_tau_')
      import :: c_double, ttau_int
      real(c_double), intent(in) :: teff, logg, tau
      real(c_double), intent(out) :: t, dtdtau
      integer(ttau_int), intent(out) :: ierr
    end subroutine t_of_tau

    ! T and dT/dtau, dT/dTeff, dT/dlog g.
    subroutine t_of_tau_d(teff, logg, tau, t, dtdtau, dtdteff, dtdlogg, ierr) bind(C, name='t_of_tau_d_')
      import :: c_double, ttau_int
      real(c_double), intent(in) :: teff, logg, tau
      real(c_double), intent(out) :: t, dtdtau, dtdteff, dtdlogg
      integer(ttau_int), intent(out) :: ierr
    end subroutine t_of_tau_d

    ! tau at which the T(tau) relation gives t.
    subroutine tau_of_t(teff, logg, t, tau, ierr) bind(C, name='tau_of_t_')
      import :: c_double, ttau_int
      real(c_double), intent(in) :: teff, logg, t
      real(c_double), intent(out) :: tau
      integer(ttau_int), intent(out) :: ierr
    end subroutine tau_of_t

    ! The radiative-gradient factor f = 1 + dq/dtau at tau.
    subroutine ttau_gradr_factor(teff, logg, tau, f, ierr) bind(C, name='ttau_gradr_factor_')
      import :: c_double, ttau_int
      real(c_double), intent(in) :: teff, logg, tau
      real(c_double), intent(out) :: f
      integer(ttau_int), intent(out) :: ierr
    end subroutine ttau_gradr_factor

    ! ln P and ln T at tau_base from the atmosphere integrated with the
    ! T(tau) relation and the opacity routine kap, and their partials; from
    ! P(0) = a T(0)^4/3 at the top unless ttau_set_atmosphere turns it off.
    ! kdata: c_loc of anything, handed to kap untouched.
    subroutine ttau_atmosphere(teff, logg, tau_base, kap, kdata, lnp, lnt, &
         dlnp_dlnteff, dlnp_dlng, dlnp_dlnkap, dlnt_dlnteff, dlnt_dlng, ierr) bind(C, name='ttau_atmosphere_')
      import :: c_double, c_ptr, ttau_int, ttau_kap_fn
      real(c_double), intent(in) :: teff, logg, tau_base
      procedure(ttau_kap_fn) :: kap
      type(c_ptr), value :: kdata
      real(c_double), intent(out) :: lnp, lnt, dlnp_dlnteff, dlnp_dlng, dlnp_dlnkap, dlnt_dlnteff, dlnt_dlng
      integer(ttau_int), intent(out) :: ierr
    end subroutine ttau_atmosphere

    ! ln P and ln T at tau_base as ttau_atmosphere, without partials: ln P
    ! integrated alone (its steps follow ln P only: fewer opacity calls
    ! with the grid relations), kap asked for kappa only (its derivative
    ! outputs are never read). ln P is ttau_atmosphere's within the tolerance.
    subroutine ttau_atmosphere_p(teff, logg, tau_base, kap, kdata, lnp, lnt, ierr) bind(C, name='ttau_atmosphere_p_')
      import :: c_double, c_ptr, ttau_int, ttau_kap_fn
      real(c_double), intent(in) :: teff, logg, tau_base
      procedure(ttau_kap_fn) :: kap
      type(c_ptr), value :: kdata
      real(c_double), intent(out) :: lnp, lnt
      integer(ttau_int), intent(out) :: ierr
    end subroutine ttau_atmosphere_p

    ! The settings of ttau_atmosphere, ttau_atmosphere_p and
    ! ttau_atmosphere_profile for the process: tol the error allowed per step (0: the default 5e-9, else
    ! 1e-14 to 1e-2), prad_top 1 for P(0) = a T(0)^4/3 at the top (the
    ! default), 0 for P(0) = 0. ierr -1 for a bad argument.
    subroutine ttau_set_atmosphere(tol, prad_top, ierr) bind(C, name='ttau_set_atmosphere_')
      import :: c_double, ttau_int
      real(c_double), intent(in) :: tol
      integer(ttau_int), intent(in) :: prad_top
      integer(ttau_int), intent(out) :: ierr
    end subroutine ttau_set_atmosphere

    ! The simple photosphere: ln P and ln T at tau with a constant kappa,
    ! P = tau g/kappa + a T(0)^4/3, and their partials at fixed tau, kappa.
    subroutine ttau_photosphere(teff, logg, tau, kappa, lnp, lnt, &
         dlnp_dlnteff, dlnp_dlng, dlnp_dlnkap, dlnt_dlnteff, dlnt_dlng, ierr) bind(C, name='ttau_photosphere_')
      import :: c_double, ttau_int
      real(c_double), intent(in) :: teff, logg, tau, kappa
      real(c_double), intent(out) :: lnp, lnt, dlnp_dlnteff, dlnp_dlng, dlnp_dlnkap, dlnt_dlnteff, dlnt_dlng
      integer(ttau_int), intent(out) :: ierr
    end subroutine ttau_photosphere

    ! ln P and ln T at n ascending depths, from one integration.
    subroutine ttau_atmosphere_profile(teff, logg, n, tau, kap, kdata, lnp, lnt, ierr) &
         bind(C, name='ttau_atmosphere_profile_')
      import :: c_double, c_ptr, ttau_int, ttau_kap_fn
      real(c_double), intent(in) :: teff, logg
      integer(ttau_int), intent(in) :: n
      real(c_double), intent(in) :: tau(n)
      procedure(ttau_kap_fn) :: kap
      type(c_ptr), value :: kdata
      real(c_double), intent(out) :: lnp(n), lnt(n)
      integer(ttau_int), intent(out) :: ierr
    end subroutine ttau_atmosphere_profile

    ! Number of grid loads in this process so far (0 or 1; for tests).
    subroutine ttau_load_count(n) bind(C, name='ttau_load_count_')
      import :: ttau_int
      integer(ttau_int), intent(out) :: n
    end subroutine ttau_load_count

    ! The library's version at run time.
    subroutine ttau_version(major, minor, patch) bind(C, name='ttau_version_')
      import :: ttau_int
      integer(ttau_int), intent(out) :: major, minor, patch
    end subroutine ttau_version

    ! Length of this thread's last message (0 if none).
    subroutine ttau_errmsg_len(n) bind(C, name='ttau_errmsg_len_')
      import :: ttau_int
      integer(ttau_int), intent(out) :: n
    end subroutine ttau_errmsg_len

    subroutine ttau_init_c(path, path_len, ierr) bind(C, name='ttau_init_c')
      import :: c_char, c_size_t, ttau_int
      character(kind=c_char), intent(in) :: path(*)
      integer(c_size_t), value :: path_len
      integer(ttau_int), intent(out) :: ierr
    end subroutine ttau_init_c

    subroutine ttau_set_triangulation_c(name, name_len, ierr) bind(C, name='ttau_set_triangulation_c')
      import :: c_char, c_size_t, ttau_int
      character(kind=c_char), intent(in) :: name(*)
      integer(c_size_t), value :: name_len
      integer(ttau_int), intent(out) :: ierr
    end subroutine ttau_set_triangulation_c

    subroutine ttau_set_relation_c(name, name_len, ierr) bind(C, name='ttau_set_relation_c')
      import :: c_char, c_size_t, ttau_int
      character(kind=c_char), intent(in) :: name(*)
      integer(c_size_t), value :: name_len
      integer(ttau_int), intent(out) :: ierr
    end subroutine ttau_set_relation_c

    subroutine ttau_errmsg_c(msg, msg_len) bind(C, name='ttau_errmsg_c')
      import :: c_char, c_size_t
      character(kind=c_char), intent(out) :: msg(*)
      integer(c_size_t), value :: msg_len
    end subroutine ttau_errmsg_c

    subroutine ttau_ierr_string_c(code, msg, msg_len) bind(C, name='ttau_ierr_string_')
      import :: c_char, c_size_t, ttau_int
      integer(ttau_int), intent(in) :: code
      character(kind=c_char), intent(out) :: msg(*)
      integer(c_size_t), value :: msg_len
    end subroutine ttau_ierr_string_c
  end interface

contains

  ! Choose the data source before any other call: a file in the layout of
  ! TtauFeH0.dat, or 'table1' (the compiled-in Table 1); else the embedded
  ! TtauFeH0.dat.
  subroutine ttau_init(path, ierr)
    character(len=*), intent(in) :: path
    integer(ttau_int), intent(out) :: ierr
    call ttau_init_c(path, int(len(path), c_size_t), ierr)
  end subroutine ttau_init

  ! Choose the triangles before any other call: 'routine' (the default)
  ! or 'delaunay'.
  subroutine ttau_set_triangulation(name, ierr)
    character(len=*), intent(in) :: name
    integer(ttau_int), intent(out) :: ierr
    call ttau_set_triangulation_c(name, int(len(name), c_size_t), ierr)
  end subroutine ttau_set_triangulation

  ! Choose the T(tau) relation before first use: grid, grid_solar,
  ! trampedach_solar, eddington, krishna_swamy, val_c.
  subroutine ttau_set_relation(name, ierr)
    character(len=*), intent(in) :: name
    integer(ttau_int), intent(out) :: ierr
    call ttau_set_relation_c(name, int(len(name), c_size_t), ierr)
  end subroutine ttau_set_relation

  ! Message of this thread's last non-zero ierr, blank-padded to len(msg).
  subroutine ttau_errmsg(msg)
    character(len=*), intent(out) :: msg
    call ttau_errmsg_c(msg, int(len(msg), c_size_t))
  end subroutine ttau_errmsg

  ! What an ierr code means, blank-padded to len(msg).
  subroutine ttau_ierr_string(code, msg)
    integer(ttau_int), intent(in) :: code
    character(len=*), intent(out) :: msg
    call ttau_ierr_string_c(code, msg, int(len(msg), c_size_t))
  end subroutine ttau_ierr_string

end module trampedach
