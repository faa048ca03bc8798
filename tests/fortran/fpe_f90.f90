! Floating-point traps: compiled with -ffpe-trap=invalid,zero,overflow, as
! MESA (FCtrapNANs) and the debug builds of legacy codes are, so that an
! invalid operation, a division by zero or an overflow anywhere in the
! process, the library included, kills it with SIGFPE. Every scalar and
! vector routine is called over realistic and extreme finite inputs
! (1e-308..1e308, subnormals, zeros, negatives) and quiet NaNs; the program
! must end normally, and each answer must be consistent: IERR < 0 with NaN
! outputs, or IERR >= 0 with finite outputs; a (Teff, log g) outside the
! physical window (100..1e6 K, -3..10) is IERR -1, and so is the REAL*4
! slip (REAL*4 constants read as REAL*8 give Teff = 1.17e214 K, log g =
! 6.3e27). Usage: fpe_f90
module fpe_kap
  use, intrinsic :: iso_c_binding, only: c_double, c_ptr, c_associated
  use trampedach, only: ttau_int
  implicit none
contains
  ! kappa = 0.3 cm^2/g, with no arithmetic on lnp, lnt (on an extreme
  ! state it would trap here, in the caller's code, not in the library);
  ! it refuses a NaN state, and expects no KDATA.
  subroutine constant_kap(lnp, lnt, kdata, kappa, dlnkap_dlnp, dlnkap_dlnt, ierr) bind(C)
    real(c_double), intent(in) :: lnp, lnt
    type(c_ptr), value :: kdata
    real(c_double), intent(out) :: kappa, dlnkap_dlnp, dlnkap_dlnt
    integer(ttau_int), intent(out) :: ierr
    ierr = 0
    if (lnp /= lnp .or. lnt /= lnt .or. c_associated(kdata)) ierr = 1
    kappa = 0.3_c_double
    dlnkap_dlnp = 0
    dlnkap_dlnt = 0
  end subroutine constant_kap
end module fpe_kap

program fpe_f90
  use, intrinsic :: ieee_arithmetic, only: ieee_value, ieee_quiet_nan, ieee_is_nan, ieee_is_finite
  use, intrinsic :: iso_c_binding, only: c_null_ptr
  use trampedach
  use fpe_kap
  implicit none
  integer, parameter :: dp = kind(1d0), nv = 22, nd = 17
  real(dp) :: v(nv), depth(nd), qnan, out(7), vec_t(nv * nv), vec_g(nv * nv), vec_a(nv * nv)
  real(dp), parameter :: edge_t(3) = [5774.0_dp, 100.0_dp, 1e6_dp], edge_g(3) = [4.438_dp, -3.0_dp, 10.0_dp]
  real(dp) :: tau_prof(3), lnp_prof(3), lnt_prof(3), q_vec(nd), dq_vec(nd)
  integer(ttau_int) :: ierr, ierr_vec(nv * nv), n
  integer :: i, j, k, nchecks
  character(len=40) :: what

  qnan = ieee_value(1.0_dp, ieee_quiet_nan)
  ! Teff and log g: the extremes, the window's edges and just beyond, and stars.
  v = [qnan, 0.0_dp, -0.0_dp, 4.9406564584124654e-324_dp, 1e-308_dp, -1e308_dp, -5774.0_dp, 1.0_dp, &
       99.99_dp, 100.0_dp, 1e6_dp, 1.00001e6_dp, 1e7_dp, 1e100_dp, 1e308_dp, 1.17e214_dp, 6.3e27_dp, &
       -3.0_dp, 10.0_dp, 4.438_dp, 5774.0_dp, 3500.0_dp]
  ! tau and T.
  depth = [qnan, 0.0_dp, -0.0_dp, 4.9406564584124654e-324_dp, 1e-308_dp, 1e-12_dp, 1e-4_dp, 0.5_dp, &
           1.0_dp, 100.0_dp, 6000.0_dp, 1e6_dp, 1e100_dp, 1e200_dp, 1e308_dp, -1.0_dp, -1e308_dp]
  nchecks = 0

  do i = 1, nv
    do j = 1, nv
      call alpha_interp(v(i), v(j), out(1), ierr)
      call expect('ALPHA_INTERP', v(i), v(j), 1, 0.0_dp)
      call alpha_sigma(v(i), v(j), out(1), ierr)
      call expect('ALPHA_SIGMA', v(i), v(j), 1, 0.0_dp)
      call alpha_interp_d(v(i), v(j), out(1), out(2), out(3), ierr)
      call expect('ALPHA_INTERP_D', v(i), v(j), 3, 0.0_dp)
      do k = 1, nd
        call hopf_q(v(i), v(j), depth(k), out(1), out(2), ierr)
        call expect('HOPF_Q', v(i), v(j), 2, depth(k))
        call hopf_q2(v(i), v(j), depth(k), out(1), out(2), out(3), ierr)
        call expect('HOPF_Q2', v(i), v(j), 3, depth(k))
        call t_of_tau(v(i), v(j), depth(k), out(1), out(2), ierr)
        call expect('T_OF_TAU', v(i), v(j), 2, depth(k))
        call t_of_tau_d(v(i), v(j), depth(k), out(1), out(2), out(3), out(4), ierr)
        call expect('T_OF_TAU_D', v(i), v(j), 4, depth(k))
        call tau_of_t(v(i), v(j), depth(k), out(1), ierr)
        call expect('TAU_OF_T', v(i), v(j), 1, depth(k))
        call ttau_gradr_factor(v(i), v(j), depth(k), out(1), ierr)
        call expect('TTAU_GRADR_FACTOR', v(i), v(j), 1, depth(k))
        call ttau_photosphere(v(i), v(j), depth(k), 0.3_dp, out(1), out(2), out(3), out(4), out(5), out(6), out(7), ierr)
        call expect('TTAU_PHOTOSPHERE', v(i), v(j), 7, depth(k))
        call ttau_photosphere(5774.0_dp, 4.438_dp, 0.5_dp, depth(k), out(1), out(2), out(3), out(4), out(5), out(6), out(7), ierr)
        call expect('TTAU_PHOTOSPHERE kappa', 5774.0_dp, 4.438_dp, 7, depth(k))
      end do
      ! The atmosphere: every point, at a few depths (each call integrates).
      do k = 6, nd, 3
        call ttau_atmosphere(v(i), v(j), depth(k), constant_kap, c_null_ptr, out(1), out(2), out(3), out(4), &
             out(5), out(6), out(7), ierr)
        call expect('TTAU_ATMOSPHERE', v(i), v(j), 7, depth(k))
        call ttau_atmosphere_p(v(i), v(j), depth(k), constant_kap, c_null_ptr, out(1), out(2), ierr)
        call expect('TTAU_ATMOSPHERE_P', v(i), v(j), 2, depth(k))
      end do
      vec_t((i - 1) * nv + j) = v(i)
      vec_g((i - 1) * nv + j) = v(j)
    end do
  end do
  ! Every depth for a star and for the extremes of the window.
  do k = 1, nd
    do i = 1, 3
      call ttau_atmosphere(edge_t(i), edge_g(i), depth(k), constant_kap, &
           c_null_ptr, out(1), out(2), out(3), out(4), out(5), out(6), out(7), ierr)
      call expect('TTAU_ATMOSPHERE', edge_t(i), edge_g(i), 7, depth(k))
      call ttau_atmosphere_p(edge_t(i), edge_g(i), depth(k), constant_kap, c_null_ptr, out(1), out(2), ierr)
      call expect('TTAU_ATMOSPHERE_P', edge_t(i), edge_g(i), 2, depth(k))
    end do
  end do

  ! The vector routines, on every pair at once.
  n = nv * nv
  call alpha_interp_vec(n, vec_t, vec_g, vec_a, ierr_vec)
  do k = 1, nv * nv
    out(1) = vec_a(k)
    ierr = ierr_vec(k)
    call expect('ALPHA_INTERP_VEC', vec_t(k), vec_g(k), 1, 0.0_dp)
  end do
  do i = 1, nv
    do j = 1, nv
      n = nd
      call hopf_q_vec(v(i), v(j), n, depth, q_vec, dq_vec, ierr)
      if (ierr >= 0) then
        ! Every depth must then be valid: the vector refuses any bad one.
        call check(all(ieee_is_finite(q_vec)) .and. all(ieee_is_finite(dq_vec)), 'HOPF_Q_VEC finite')
      else
        call check(all(ieee_is_nan(q_vec)) .and. all(ieee_is_nan(dq_vec)), 'HOPF_Q_VEC NaN on IERR < 0')
      end if
      nchecks = nchecks + 1
      tau_prof = [1e-3_dp, 0.1_dp, 2.0_dp / 3]
      n = 3
      call ttau_atmosphere_profile(v(i), v(j), n, tau_prof, constant_kap, c_null_ptr, lnp_prof, lnt_prof, ierr)
      out(1:3) = lnp_prof
      out(4:6) = lnt_prof
      call expect('TTAU_ATMOSPHERE_PROFILE', v(i), v(j), 6, 0.5_dp)
    end do
  end do
  ! The profile at extreme depths (one bad depth refuses the call).
  do k = 1, nd
    tau_prof = [1e-3_dp, 0.1_dp, depth(k)]
    n = 3
    call ttau_atmosphere_profile(5774.0_dp, 4.438_dp, n, tau_prof, constant_kap, c_null_ptr, lnp_prof, lnt_prof, ierr)
    out(1:3) = lnp_prof
    out(4:6) = lnt_prof
    call expect('TTAU_ATMOSPHERE_PROFILE', 5774.0_dp, 4.438_dp, 6, depth(k))
  end do

  ! The REAL*4 slip as a Fortran 77 code made it: CALL ALPHA_INTERP(5772.0,
  ! 4.438, ...) with no interface read Teff and log g from the single
  ! constants and the bytes after them. (What it reads depends on those
  ! bytes: it can also land inside the window, as 960 K does, which only the
  ! module's interfaces catch.)
  call slip(1.17e214_dp, 6.3e27_dp)
  call slip(1e308_dp, 99.0_dp)
  call check(nchecks > 50000, 'enough checks')
  call summary(1)

contains

  ! One answer: consistent, and IERR -1 for a point outside the window.
  subroutine expect(routine, teff, logg, nout, x)
    character(len=*), intent(in) :: routine
    real(dp), intent(in) :: teff, logg, x
    integer, intent(in) :: nout
    logical :: ok, window
    nchecks = nchecks + 1
    if (ierr < 0) then
      ok = all(ieee_is_nan(out(1:nout)))
    else
      ok = all(ieee_is_finite(out(1:nout)))
    end if
    ! (An ordered comparison of a NaN traps: finite values only.)
    if (ieee_is_finite(teff) .and. ieee_is_finite(logg)) then
      window = teff >= 100 .and. teff <= 1e6_dp .and. logg >= -3 .and. logg <= 10
      if (.not. window) ok = ok .and. ierr == ttau_invalid
    end if
    if (.not. ok) then
      write (what, '(a, i0)') ' IERR = ', ierr
      call check(.false., routine//what)
      write (*, '(a, 3es12.4, 7es12.4)') '   at (Teff, log g, x), outputs:', teff, logg, x, out(1:nout)
    else
      call check(.true., routine)
    end if
  end subroutine expect

  ! Every routine refuses a point of the REAL*4 slip with IERR -1 and a
  ! message that says it looks like a wrong argument.
  subroutine slip(teff, logg)
    real(dp), intent(in) :: teff, logg
    character(len=400) :: msg
    integer(ttau_int) :: codes(8)
    call alpha_interp(teff, logg, out(1), codes(1))
    call ttau_errmsg(msg)
    call alpha_sigma(teff, logg, out(1), codes(2))
    call alpha_interp_d(teff, logg, out(1), out(2), out(3), codes(3))
    call hopf_q(teff, logg, 1.0_dp, out(1), out(2), codes(4))
    call t_of_tau(teff, logg, 1.0_dp, out(1), out(2), codes(5))
    call tau_of_t(teff, logg, 6000.0_dp, out(1), codes(6))
    call ttau_photosphere(teff, logg, 0.5_dp, 0.3_dp, out(1), out(2), out(3), out(4), out(5), out(6), out(7), codes(7))
    call ttau_atmosphere(teff, logg, 0.5_dp, constant_kap, c_null_ptr, out(1), out(2), out(3), out(4), &
         out(5), out(6), out(7), codes(8))
    call check(all(codes == ttau_invalid), 'the REAL*4 slip: IERR -1 from every routine')
    call check(index(msg, 'looks like a wrong argument') > 0 .and. index(msg, 'single precision') > 0, &
         'the REAL*4 slip: the message says so: '//trim(msg))
    if (any(codes /= ttau_invalid)) write (*, '(a, 8i4)') '   IERR:', codes
  end subroutine slip

end program fpe_f90
