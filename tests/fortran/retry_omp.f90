! A failed first load loads nothing, and 8 threads racing the retry load
! once. Usage: retry_omp GOOD_FILE (a grid file that loads). The process
! first asks for a file that does not exist; then, in one parallel region,
! 8 threads call ttau_init with GOOD_FILE at the same moment, while another
! 8 ask for alpha; afterwards every routine answers.
program retry_omp
  use omp_lib
  use trampedach
  implicit none
  integer, parameter :: dp = kind(1d0), nthreads = 8
  character(len=512) :: good
  character(len=ttau_errmsg_max) :: msg
  integer :: ierr, loads, k
  integer :: init_ierr(0:nthreads - 1), alpha_ierr(0:nthreads - 1)
  real(dp) :: alpha(0:nthreads - 1), a, q, dq

  call get_command_argument(1, good)
  call omp_set_num_threads(nthreads)

  ! 1. The wrong path: -2, and the message says what is still possible.
  call ttau_init('/nonexistent/TtauFeH0.dat', ierr)
  call check(ierr == ttau_no_data, 'a missing file: -2')
  call ttau_errmsg(msg)
  call check(index(msg, 'cannot read data file /nonexistent/TtauFeH0.dat') == 1 .and. &
       index(msg, 'nothing was loaded: CALL TTAU_INIT may try again') > 0, 'its message: ' // trim(msg))
  call alpha_interp(5772.0_dp, 4.438_dp, a, ierr)
  call check(ierr == ttau_no_data .and. a /= a, 'alpha before the retry: -2 and NaN')
  ! A triangulation may still be chosen: nothing is loaded.
  call ttau_set_triangulation('routine', ierr)
  call check(ierr == ttau_ok, 'ttau_set_triangulation after the failed load: 0')
  call ttau_set_relation('grid', ierr)
  call check(ierr == ttau_ok, 'ttau_set_relation after the failed load: 0')
  call ttau_load_count(loads)
  call check(loads == 1, 'one load so far (the failed one)')

  ! 2. The retry, raced by 8 threads, with 8 more calling alpha meanwhile
  ! (each gets -2 before the grid is in and 0 after: never anything else).
  !$omp parallel num_threads(nthreads) private(k)
  k = omp_get_thread_num()
  !$omp barrier
  call ttau_init(trim(good), init_ierr(k))
  call alpha_interp(5772.0_dp, 4.438_dp, alpha(k), alpha_ierr(k))
  !$omp end parallel
  call check(all(init_ierr == ttau_ok), '8 racing retries of ttau_init: all 0')
  call check(all(alpha_ierr == ttau_ok), 'alpha after each thread''s own retry: 0')
  call check(all(alpha == alpha(0)) .and. abs(alpha(0) - 1.7673188674477531_dp) < 1e-12_dp, 'the same alpha everywhere')
  call ttau_load_count(loads)
  call check(loads == 2, 'the retry loaded once: 2 loads in all')

  ! 3. Loaded for good now: another source is too late, the same one fine.
  call ttau_init(trim(good), ierr)
  call check(ierr == ttau_ok, 'the loaded file again: 0')
  call ttau_init('/nonexistent/TtauFeH0.dat', ierr)
  call check(ierr == ttau_already_loaded, 'another source after the load: -4')
  call ttau_errmsg(msg)
  call check(index(msg, 'a process loads one grid, at its first use') > 0, 'its message: ' // trim(msg))
  call hopf_q(5772.0_dp, 4.438_dp, 0.5_dp, q, dq, ierr)
  call check(ierr == ttau_ok .and. q > 0.3_dp .and. q < 1.0_dp, 'q answers')
  call summary(14)
end program retry_omp
