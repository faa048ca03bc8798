! OpenMP: 8 threads make the very first call together (one load), 1e6 calls
! in parallel equal the same calls made serially bit for bit, whatever the
! order, TTAU_ERRMSG is per thread, and atmospheres with two different
! opacity routines integrate at once. Runs on the SYNTHETIC curved grid
! named by TRAMPEDACH_DATA (set by the Makefile).
module omp_opacities
  use, intrinsic :: iso_c_binding, only: c_double, c_ptr, c_associated, c_f_pointer
  use trampedach, only: ttau_int
  implicit none
contains
  ! kappa = k(1) P^k(2), k = KDATA: every thread passes its own.
  subroutine power_kap(lnp, lnt, kdata, kappa, dlnkap_dlnp, dlnkap_dlnt, ierr) bind(C)
    real(c_double), intent(in) :: lnp, lnt
    type(c_ptr), value :: kdata
    real(c_double), intent(out) :: kappa, dlnkap_dlnp, dlnkap_dlnt
    integer(ttau_int), intent(out) :: ierr
    real(c_double), pointer :: k(:)
    call c_f_pointer(kdata, k, [2])
    kappa = k(1) * exp(k(2) * lnp)
    dlnkap_dlnp = k(2)
    dlnkap_dlnt = 0 * lnt
    ierr = 0
  end subroutine power_kap
  ! kappa = 1e-3 (T/5000)^3: another routine, with no KDATA.
  subroutine t_kap(lnp, lnt, kdata, kappa, dlnkap_dlnp, dlnkap_dlnt, ierr) bind(C)
    real(c_double), intent(in) :: lnp, lnt
    type(c_ptr), value :: kdata
    real(c_double), intent(out) :: kappa, dlnkap_dlnp, dlnkap_dlnt
    integer(ttau_int), intent(out) :: ierr
    kappa = 1e-3_c_double * exp(3 * (lnt - log(5000.0_c_double))) + 0 * lnp
    dlnkap_dlnp = 0
    dlnkap_dlnt = 3
    ! It takes no KDATA: one given is a mistake of the caller.
    ierr = 0
    if (c_associated(kdata)) ierr = 1
  end subroutine t_kap
end module omp_opacities

program threads_omp
  use, intrinsic :: iso_fortran_env, only: int64
  use, intrinsic :: iso_c_binding, only: c_loc, c_null_ptr
  use omp_lib
  use trampedach
  use omp_opacities
  implicit none
  integer, parameter :: dp = kind(1d0), nthreads = 8, n = 1000000
  integer :: loads, i, k, ierr
  real(dp) :: first(4, 0:nthreads - 1)
  integer :: first_ierr(0:nthreads - 1)
  real(dp), allocatable :: pts(:, :), serial(:, :), parallel(:, :)
  integer, allocatable :: ierr_s(:, :), ierr_p(:, :)
  character(len=256) :: msgs(0:nthreads - 1)
  logical :: own(0:nthreads - 1)

  call omp_set_num_threads(nthreads)
  call ttau_load_count(loads)
  call check(loads == 0, 'nothing loaded before the first call')

  ! 1. The very first call, from 8 threads at the same moment.
  !$omp parallel private(k, ierr)
  k = omp_get_thread_num()
  !$omp barrier
  call hopf_q(5400.0_dp, 4.1_dp, 0.3_dp, first(1, k), first(2, k), first_ierr(k))
  call alpha_interp(5400.0_dp, 4.1_dp, first(3, k), ierr)
  call tau_of_t(5400.0_dp, 4.1_dp, 6000.0_dp, first(4, k), ierr)
  !$omp end parallel
  call ttau_load_count(loads)
  call check(loads == 1, 'exactly one load for 8 simultaneous first calls')
  call check(all(first_ierr == 0), 'first calls succeed')
  do k = 1, nthreads - 1
    call check(all(transfer(first(:, k), 0_int64, 4) == transfer(first(:, 0), 0_int64, 4)), &
         'first results bit-identical across threads')
  end do

  ! 2. 1e6 calls: serial, then parallel in reverse order with dynamic scheduling.
  allocate (pts(3, n), serial(6, n), parallel(6, n), ierr_s(4, n), ierr_p(4, n))
  call make_points(pts)
  do i = 1, n
    call evaluate(pts(:, i), serial(:, i), ierr_s(:, i))
  end do
  !$omp parallel do schedule(dynamic, 97)
  do i = n, 1, -1
    call evaluate(pts(:, i), parallel(:, i), ierr_p(:, i))
  end do
  !$omp end parallel do
  call check(all(ierr_s == ierr_p), '1e6 calls: same IERR serial and parallel')
  call check(all(transfer(serial, 0_int64, 6 * n) == transfer(parallel, 0_int64, 6 * n)), &
       '1e6 calls: bit-identical values serial and parallel')
  call check(count(ierr_s(1, :) == ttau_outside) > n / 20 .and. count(ierr_s(1, :) == 0) > n / 2, &
       'the points cover inside and outside')
  ! And again, interleaved: each thread takes every 8th point.
  !$omp parallel do schedule(static, 1)
  do i = 1, n
    call evaluate(pts(:, i), parallel(:, i), ierr_p(:, i))
  end do
  !$omp end parallel do
  call check(all(transfer(serial, 0_int64, 6 * n) == transfer(parallel, 0_int64, 6 * n)), &
       '1e6 calls interleaved: bit-identical')

  ! 3. Per-thread messages: each thread makes its own error, all wait, then read.
  !$omp parallel private(k, ierr)
  k = omp_get_thread_num()
  call own_error(k)
  !$omp barrier
  call ttau_errmsg(msgs(k))
  own(k) = is_own(k, msgs(k))
  !$omp end parallel
  call check(all(own), 'each thread reads its own last error message')

  ! 4. Atmospheres: half the threads with one opacity routine (and each its
  ! own KDATA), half with another, all at once; each equals its serial value.
  call atmospheres()

  call summary(1)

contains

  ! Points inside and around the grid, a tenth exactly on segments between
  ! nodes, with tau log-uniform over 1e-6..1e5.
  subroutine make_points(p)
    real(dp), intent(out) :: p(:, :)
    real(dp), parameter :: teff(3) = [4185.0_dp, 5774.0_dp, 6901.0_dp], logg(3) = [2.2_dp, 4.438_dp, 4.74_dp]
    real(dp) :: r(4)
    integer :: j, seed_size
    integer, allocatable :: seed(:)
    call random_seed(size=seed_size)
    allocate (seed(seed_size))
    seed = 12345
    call random_seed(put=seed)
    do j = 1, size(p, 2)
      call random_number(r)
      if (mod(j, 10) == 0) then
        ! On the segment between two of three nodes (an edge or across triangles).
        p(1, j) = 10.0_dp**(log10(teff(1 + mod(j, 3))) * r(1) + log10(teff(1 + mod(j / 3, 3))) * (1 - r(1)))
        p(2, j) = logg(1 + mod(j, 3)) * r(1) + logg(1 + mod(j / 3, 3)) * (1 - r(1))
      else
        p(1, j) = 10.0_dp**(3.61_dp + 0.24_dp * r(2))
        p(2, j) = 2.1_dp + 2.75_dp * r(3)
      end if
      p(3, j) = 10.0_dp**(-6.0_dp + 11.0_dp * r(4))
    end do
  end subroutine make_points

  subroutine evaluate(p, v, e)
    real(dp), intent(in) :: p(3)
    real(dp), intent(out) :: v(6)
    integer, intent(out) :: e(4)
    call alpha_interp(p(1), p(2), v(1), e(1))
    call hopf_q(p(1), p(2), p(3), v(2), v(3), e(2))
    call t_of_tau(p(1), p(2), p(3), v(4), v(5), e(3))
    call tau_of_t(p(1), p(2), v(4), v(6), e(4))
  end subroutine evaluate

  subroutine own_error(k)
    integer, intent(in) :: k
    real(dp) :: x, y
    integer :: ierr
    select case (mod(k, 4))
    case (0); call alpha_interp(-1.0_dp - k, 4.0_dp, x, ierr)
    case (1); call alpha_interp(9000.0_dp + k, 4.0_dp, x, ierr)
    case (2); call tau_of_t(5000.0_dp, 4.0_dp, 100.0_dp + k, x, ierr)
    case (3); call hopf_q(5000.0_dp, 4.0_dp, -1.0_dp - k, x, y, ierr)
    end select
  end subroutine own_error

  logical function is_own(k, msg)
    integer, intent(in) :: k
    character(len=*), intent(in) :: msg
    character(len=16) :: num
    is_own = .false.
    select case (mod(k, 4))
    case (0); write (num, '(i0)') -1 - k; is_own = index(msg, 'TEFF = '//trim(num)) > 0
    case (1); write (num, '(i0)') 9000 + k; is_own = index(msg, 'Teff = '//trim(num)//' K') > 0
    case (2); write (num, '(i0)') 100 + k; is_own = index(msg, 'T = '//trim(num)//' K') > 0
    case (3); write (num, '(i0)') -1 - k; is_own = index(msg, 'TAU = '//trim(num)) > 0
    end select
  end function is_own

  subroutine atmospheres()
    integer, parameter :: m = 400
    real(dp), target :: kd(2, 0:nthreads - 1)
    real(dp) :: lnp_s(m), lnp_p(m)
    integer :: j, e_s(m), e_p(m), t
    integer(ttau_int) :: e
    ! The closed form below is that of P(0) = 0 (set before the parallel
    ! region, as the settings should be; the default restored at the end).
    call ttau_set_atmosphere(0.0_dp, 0_ttau_int, e)
    call check(e == 0, 'ttau_set_atmosphere(0, 0) before the parallel region')
    do t = 0, nthreads - 1
      kd(:, t) = [1e-3_dp * (1 + t), 0.1_dp * t]
    end do
    do j = 1, m
      call one_atmosphere(j, kd(:, mod(j, nthreads)), lnp_s(j), e_s(j))
    end do
    !$omp parallel do schedule(dynamic, 3)
    do j = m, 1, -1
      call one_atmosphere(j, kd(:, mod(j, nthreads)), lnp_p(j), e_p(j))
    end do
    !$omp end parallel do
    call check(all(e_s == 0) .and. all(e_p == 0), 'atmospheres in parallel: IERR 0')
    call check(all(transfer(lnp_s, 0_int64, m) == transfer(lnp_p, 0_int64, m)), &
         'atmospheres with two opacity routines at once: bit-identical to serial')
    ! The closed form of the power law, P^(1+a) = (1+a) g tau / k0, checks
    ! that each call had its own KDATA.
    do j = 2, m, 2
      t = mod(j, nthreads)
      if (abs(lnp_p(j) - log((1 + kd(2, t)) * 10.0_dp**4.1_dp * (1 + mod(j, 5)) / kd(1, t)) / (1 + kd(2, t))) > 1e-8_dp) e_p(j) = 99
    end do
    call check(all(e_p == 0), 'power-law atmospheres in parallel, each with its thread''s KDATA: closed form')
    call ttau_set_atmosphere(0.0_dp, 1_ttau_int, e)
  end subroutine atmospheres

  ! Even j: the power law with KDATA kd; odd j: the T law without.
  subroutine one_atmosphere(j, kd, lnp, e)
    integer, intent(in) :: j
    real(dp), intent(in), target :: kd(2)
    real(dp), intent(out) :: lnp
    integer, intent(out) :: e
    real(dp) :: lnt, d(5)
    if (mod(j, 2) == 0) then
      call ttau_atmosphere(5400.0_dp, 4.1_dp, 1.0_dp + mod(j, 5), power_kap, c_loc(kd), lnp, lnt, &
           d(1), d(2), d(3), d(4), d(5), e)
    else
      call ttau_atmosphere(5400.0_dp, 4.1_dp, 1.0_dp + mod(j, 5), t_kap, c_null_ptr, lnp, lnt, &
           d(1), d(2), d(3), d(4), d(5), e)
    end if
  end subroutine one_atmosphere

end program threads_omp
