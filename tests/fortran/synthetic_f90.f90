! Fortran 90 harness: `use trampedach`, load a SYNTHETIC grid (written by
! examples/synthetic_grid.rs, form "linear") through TTAU_INIT, and check
! q, dq/dtau, T(tau) and TAU_OF_T against the closed form. The closed form
! q_linear below repeats tests/common/synthetic.rs; these are not the paper's
! numbers. Usage: synthetic_f90 PATH-TO-SYNTHETIC-LINEAR-GRID
program synthetic_f90
  use trampedach
  implicit none
  integer, parameter :: dp = kind(1d0)
  real(dp), parameter :: ln10 = log(10.0_dp)
  integer :: ierr, i, k
  character(len=512) :: path
  character(len=256) :: msg
  real(dp) :: teff, logg, tau, q, dq, t, dt, back, x, worst
  real(dp) :: qc, dqc, fd
  real(dp) :: taus(91), qv(91), dqv(91)
  integer :: same
  real(dp), parameter :: points(2, 6) = reshape([ &
       5774.0_dp, 4.438_dp, 5000.0_dp, 4.0_dp, 4800.0_dp, 3.0_dp, &
       6000.0_dp, 4.2_dp, 5500.0_dp, 3.5_dp, 4600.0_dp, 4.6_dp], [2, 6])

  call get_command_argument(1, path)
  call check(len_trim(path) > 0, 'path argument given')
  call ttau_init(path, ierr)
  call ttau_errmsg(msg)
  call check(ierr == ttau_ok, 'TTAU_INIT loads the synthetic grid: '//trim(msg))
  ! Again with the same path (and trailing blanks): fine. Another: too late.
  call ttau_init(trim(path)//'   ', ierr)
  call check(ierr == ttau_ok, 'TTAU_INIT twice with the same path')
  call ttau_init('/some/other/TtauFeH0.dat', ierr)
  call check(ierr == ttau_already_loaded, 'TTAU_INIT with another path gives -4')

  do k = 1, size(points, 2)
    teff = points(1, k)
    logg = points(2, k)
    ! At the tabulated depths q is the closed form (linear in the grid).
    worst = 0
    do i = -50, 30
      x = i / 10.0_dp
      tau = 10.0_dp**x
      call hopf_q(teff, logg, tau, q, dq, ierr)
      if (ierr /= ttau_ok) worst = huge(1.0_dp)
      call closed_form(log10(teff), logg, x, qc, dqc)
      worst = max(worst, abs(q - qc))
      ! T(tau) from the same q.
      call t_of_tau(teff, logg, tau, t, dt, ierr)
      if (ierr /= ttau_ok) worst = huge(1.0_dp)
      worst = max(worst, abs(t - teff * (0.75_dp * (tau + qc))**0.25_dp) / t)
    end do
    call check(worst < 1e-12_dp, 'q and T at tabulated depths equal the closed form')

    ! dq/dtau: against a centred difference of HOPF_Q (exact for the cubic
    ! in log10 tau) and, loosely, against the closed form's derivative.
    worst = 0
    do i = -49, 29
      x = i / 10.0_dp + 0.05_dp
      tau = 10.0_dp**x
      call hopf_q(teff, logg, tau, q, dq, ierr)
      fd = centred(teff, logg, x)
      worst = max(worst, abs(dq - fd) / abs(dq))
      call closed_form(log10(teff), logg, x, qc, dqc)
      if (abs(dq * tau * ln10 - dqc) > 2e-2_dp * 0.53_dp) worst = huge(1.0_dp)
    end do
    call check(worst < 1e-6_dp, 'dq/dtau matches the centred difference')

    ! Round trips TAU_OF_T(T_OF_TAU(tau)) from 1e-5 to 1e4, and T(tau_eff) = Teff.
    worst = 0
    do i = 0, 90
      tau = 10.0_dp**(-5.0_dp + 0.1_dp * i + 0.0123_dp)
      call t_of_tau(teff, logg, tau, t, dt, ierr)
      call tau_of_t(teff, logg, t, back, ierr)
      if (ierr /= ttau_ok) worst = huge(1.0_dp)
      worst = max(worst, abs(back - tau) / tau)
    end do
    call check(worst < 1e-10_dp, 'TAU_OF_T inverts T_OF_TAU')
    call tau_of_t(teff, logg, teff, tau, ierr)
    call t_of_tau(teff, logg, tau, t, dt, ierr)
    call check(ierr == ttau_ok .and. abs(t - teff) < 1e-12_dp * teff, 'T(tau_eff) = Teff')
  end do

  ! HOPF_Q_VEC: a whole atmosphere in one call equals HOPF_Q depth by depth.
  taus = [(10.0_dp**(-5.5_dp + 0.1_dp * i), i = 0, 90)]
  call hopf_q_vec(5400.0_dp, 4.1_dp, size(taus), taus, qv, dqv, ierr)
  call check(ierr == ttau_ok, 'HOPF_Q_VEC succeeds')
  same = 0
  do i = 1, size(taus)
    call hopf_q(5400.0_dp, 4.1_dp, taus(i), q, dq, k)
    if (q == qv(i) .and. dq == dqv(i)) same = same + 1
  end do
  call check(same == size(taus), 'HOPF_Q_VEC equals HOPF_Q at every depth')
  call hopf_q_vec(9000.0_dp, 4.1_dp, size(taus), taus, qv, dqv, ierr)
  call check(ierr == ttau_outside .and. all(qv == qv), 'HOPF_Q_VEC outside gives 1')
  taus(50) = -1
  call hopf_q_vec(5400.0_dp, 4.1_dp, size(taus), taus, qv, dqv, ierr)
  call check(ierr == ttau_invalid .and. all(qv /= qv) .and. all(dqv /= dqv), 'HOPF_Q_VEC bad depth: -1, all NaN')
  call hopf_q_vec(5400.0_dp, 4.1_dp, -3, taus, qv, dqv, ierr)
  call check(ierr == ttau_invalid, 'HOPF_Q_VEC with N < 0 gives -1')
  call hopf_q_vec(5400.0_dp, 4.1_dp, 0, taus, qv, dqv, ierr)
  call check(ierr == ttau_ok, 'HOPF_Q_VEC with N = 0 does nothing')

  ! Below T(tau -> 0): no solution, NaN.
  call tau_of_t(5774.0_dp, 4.438_dp, 3000.0_dp, tau, ierr)
  call check(ierr == ttau_no_solution .and. tau /= tau, 'TAU_OF_T below T(0) gives -3')
  ! Beyond the table: q held, dq/dtau = 0.
  call hopf_q(5774.0_dp, 4.438_dp, 1e6_dp, q, dq, ierr)
  call closed_form(log10(5774.0_dp), 4.438_dp, 3.0_dp, qc, dqc)
  call check(ierr == ttau_ok .and. abs(q - qc) < 1e-12_dp .and. dq == 0, 'q held beyond the table')
  ! Outside the grid.
  call hopf_q(7500.0_dp, 4.4_dp, 1.0_dp, q, dq, ierr)
  call check(ierr == ttau_outside .and. q == q, 'HOPF_Q outside gives 1')
  call ttau_errmsg(msg)
  call check(index(msg, 'outside the grid') > 0, 'errmsg outside')
  ! Alpha comes from the file (here the real Table 1 values it carries).
  call alpha_interp(5774.0_dp, 4.438_dp, q, ierr)
  call check(ierr == ttau_ok .and. q == 1.764_dp, 'alpha of the Sun from the file')
  call alpha_sigma(5774.0_dp, 4.438_dp, q, ierr)
  call check(ierr == ttau_ok .and. q == 0.030_dp, 'sigma of the Sun from the file')

  call summary(1)

contains

  subroutine closed_form(u, v, x, q, dqdx)
    real(dp), intent(in) :: u, v, x
    real(dp), intent(out) :: q, dqdx
    real(dp) :: du, dv, s, c
    du = u - log10(5774.0_dp)
    dv = v - 4.438_dp
    s = 0.5_dp * (1 + tanh((x + 0.3_dp) / 0.5_dp))
    c = cosh((x + 0.3_dp) / 0.5_dp)
    q = 0.42_dp + 0.53_dp * s + du * (0.6_dp + 0.4_dp * s) + dv * (-0.02_dp + 0.03_dp * s)
    dqdx = (0.53_dp + 0.4_dp * du + 0.03_dp * dv) / (c * c)
  end subroutine closed_form

  ! dq/dtau by the four-point centred difference in log10 tau, step 0.01 dex.
  real(dp) function centred(teff, logg, x)
    real(dp), intent(in) :: teff, logg, x
    real(dp) :: f(-2:2), d, dq
    integer :: j, ierr
    d = 0.01_dp
    do j = -2, 2
      call hopf_q(teff, logg, 10.0_dp**(x + j * d), f(j), dq, ierr)
    end do
    centred = (8 * (f(1) - f(-1)) - (f(2) - f(-2))) / (12 * d) / (10.0_dp**x * ln10)
  end function centred

end program synthetic_f90
