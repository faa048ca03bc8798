! OpenMP: 8 threads make the very first call together (one load), 1e6 calls
! in parallel equal the same calls made serially bit for bit, whatever the
! order, and TTAU_ERRMSG is per thread. Runs on the SYNTHETIC curved grid
! named by TRAMPEDACH_DATA (set by the Makefile).
program threads_omp
  use, intrinsic :: iso_fortran_env, only: int64
  use omp_lib
  use trampedach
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
    case (0); write (num, '(i0)') -1 - k; is_own = index(msg, 'teff = '//trim(num)) > 0
    case (1); write (num, '(i0)') 9000 + k; is_own = index(msg, 'Teff = '//trim(num)//' K') > 0
    case (2); write (num, '(i0)') 100 + k; is_own = index(msg, 'T = '//trim(num)//' K') > 0
    case (3); write (num, '(i0)') -1 - k; is_own = index(msg, 'tau = '//trim(num)) > 0
    end select
  end function is_own

end program threads_omp
