! The module compiled with -fdefault-integer-8 -DTRAMPEDACH_ILP64: ttau_int
! is 8 bytes, default integers pass without conversion, and the calls reach
! libtrampedach_ilp64 (embedded default).
program ilp64_f90
  use trampedach
  implicit none
  integer, parameter :: dp = kind(1d0)
  integer :: ierr, n, major, minor, patch
  real(dp) :: alpha, tau(2), q(2), dq(2)
  call check(ttau_int == 8 .and. kind(ierr) == ttau_int, 'ttau_int is the 8-byte default integer')
  ierr = -1
  call alpha_interp(5774.501_dp, 4.438_dp, alpha, ierr)
  call check(ierr == ttau_ok .and. alpha == 1.76738799_dp, 'alpha_interp: 0 over -1')
  tau = [0.1_dp, 1.0_dp]
  n = 2
  ierr = -1
  call hopf_q_vec(5774.0_dp, 4.438_dp, n, tau, q, dq, ierr)
  call check(ierr == ttau_ok .and. q(2) > q(1) .and. q(1) > 0.5_dp, 'hopf_q_vec: the embedded q(tau), 0 over -1')
  n = 2 - 4294967296_8
  call hopf_q_vec(5774.0_dp, 4.438_dp, n, tau, q, dq, ierr)
  call check(ierr == ttau_invalid, 'n read as 8 bytes')
  call ttau_version(major, minor, patch)
  call check(major == 0 .and. minor >= 1, 'ttau_version')
  call summary(5)
end program ilp64_f90
