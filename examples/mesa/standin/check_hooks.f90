! Runs examples/mesa/src/run_star_extras.f90 (the drop-in trampedach_mesa/
! in a work directory's run_star_extras) on stand-in stars (stand-in MESA
! modules, EOS and opacity: examples/mesa/standin) with the embedded
! TtauFeH0.dat, and checks every hook of modes 0 and 1 (mode 2, hydro_Ttau's
! own boundary: check_compat.f90):
! - trampedach_mesa_setup sets the three use_other_* flags and pointers;
! - against MESA-contrib's hydro_Ttau on the same stars (its numbers in
!   hydro_ttau_reference.txt, made by running its code outside this
!   repository): alpha times x_ctrl(1), tau_base, the gradient factor, and
!   ln T, ln P and their eight partials, to 1e-10, ln P with the top's q(0) in
!   the radiation term where hydro_Ttau has q(tau_surf);
! - the step's frozen (Teff, g): the hooks do not move inside a step, and
!   extras_check_model moves them;
! - the partials of both boundaries against centred differences of the hook
!   itself, and dlnP_dlnkap = 0 for the integrated one;
! - the history columns, x_integer_ctrl(1) out of range, skip_partials;
! - the note on a surface [M/H] more than 0.3 dex from the grid's, once.
! With the argument `table` it prints the side-by-side table of the README.
program check_hooks
  use const_def
  use star_def
  use, intrinsic :: iso_c_binding, only: c_loc
  use star_lib, only: standin_kap_factor, standin_chirho_zero
  use run_star_extras, only: extras_controls, trampedach_mesa_photosphere, trampedach_mesa_atmosphere, &
       trampedach_mesa_alpha_slot, trampedach_mesa_mode_slot, trampedach_mesa_kap, trampedach_mesa_kap_data, &
       trampedach_mesa_arad
  use trampedach, only: hopf_q, ttau_int
  implicit none
  integer, parameter :: nstar = 4
  character(len=8), parameter :: names(nstar) = [character(len=8) :: 'sun', 'kdwarf', 'giant', 'outside']
  real(dp), parameter :: msun = 1.98847d33, taus(5) = [1d-4, 1d-2, 0.3d0, 3d0, 50d0], facs(2) = [1d0, 3.2d-4]
  real(dp), parameter :: calib = 1.0355772536d0
  ! teff, logg, M/Msun, kappa(1): the stars of hydro_ttau_reference.txt
  ! and a fifth inside a triangle, away from its edges, for the differences.
  real(dp), parameter :: stars(4, nstar + 1) = reshape([5772d0, 4.438d0, 1.0d0, 1d-3, 4500d0, 4.6d0, 0.7d0, 5d-4, &
       4700d0, 2.5d0, 1.2d0, 2d-3, 3700d0, 4.8d0, 0.5d0, 3d-4, 5600d0, 4.4d0, 0.95d0, 1d-3], [4, nstar + 1])
  real(dp) :: ref_alpha(2, 2, nstar), ref_gradr(5, nstar), ref_pt(10, 2, nstar), ref_q0(7, 2, nstar)
  type(star_info), pointer :: s
  integer :: ierr, i, j, k, n
  real(dp) :: b(10), up(10), down(10), b2(10), f5(5), h, tb, worst, tol
  real(dp) :: vals(5)
  character(len=80) :: cols(5)
  character(len=8) :: arg
  logical :: table
  real(dp) :: worst_rel = 0, worst_root = 0
  real(dp) :: phot = 1   ! MESA's photosphere's Teff over cell 1's (boundary)
  type(trampedach_mesa_kap_data), target :: kd
  real(dp) :: kap_lnp, kap_lnt, kap_k, kap_dp, kap_dt
  integer(ttau_int) :: kap_e

  call get_command_argument(1, arg)
  table = arg == 'table'
  call read_reference()
  call star_ptr(1, s, ierr)
  call make_star(1, 1)

  call extras_controls(1, ierr)
  call check(s% use_other_alpha_mlt .and. s% use_other_surface_PT .and. s% use_other_gradr_factor, &
       'trampedach_mesa_setup sets the three use_other_* flags')
  call check(ierr == 0 .and. associated(s% other_alpha_mlt) .and. associated(s% other_surface_PT) &
       .and. associated(s% other_gradr_factor) .and. associated(s% extras_startup) &
       .and. associated(s% extras_start_step) &
       .and. associated(s% extras_check_model) .and. associated(s% extras_finish_step) &
       .and. associated(s% extras_after_evolve) .and. associated(s% how_many_extra_history_columns) &
       .and. associated(s% data_for_extra_history_columns) .and. associated(s% how_many_extra_profile_columns) &
       .and. associated(s% data_for_extra_profile_columns), 'extras_controls sets every hook')

  ! hydro_Ttau's numbers, star by star.
  worst = 0
  do i = 1, nstar
    call make_star(1, i)
    do j = 1, 2
      s% x_ctrl(1) = merge(0d0, calib, j == 1)  ! MESA's default 0 means 1
      call check(s% extras_start_step(1) == keep_going, 'extras_start_step: keep_going')
      call close_to(s% mixing_length_alpha, ref_alpha(1, j, i), 'alpha times x_ctrl(1), '//names(i))
      ! hydro_Ttau's root stops at |d log10 tau| < 1e-9 from the previous step's
      ! guess; the library's is the root to the last bits.
      call check(abs(log10(s% tau_base / ref_alpha(2, j, i))) < 1d-9, 'tau_base where T = Teff, '//names(i))
      worst_root = max(worst_root, abs(s% tau_base / ref_alpha(2, j, i) - 1))
      call s% other_alpha_mlt(1, ierr)
      call check(ierr == 0 .and. all(s% alpha_mlt == s% mixing_length_alpha), 'alpha_mlt = the step''s alpha')
    end do
    n = s% how_many_extra_history_columns(1)
    call s% data_for_extra_history_columns(1, n, cols, vals, ierr)
    call check(n == 5 .and. cols(1) == 'alpha' .and. cols(2) == 'tau_base' .and. cols(3) == 'outside_grid' &
         .and. cols(4) == 'teff_used' .and. cols(5) == 'logg_used', 'history column names')
    call check(vals(1) == s% mixing_length_alpha .and. vals(2) == s% tau_base &
         .and. vals(3) == merge(1, 0, names(i) == 'outside') .and. vals(4) == s% Teff &
         .and. vals(5) == s% photosphere_logg, 'history values, '//names(i))
    s% tau(1:5) = taus
    call s% other_gradr_factor(1, ierr)
    call check(ierr == 0, 'other_gradr_factor: ierr = 0')
    do k = 1, 5
      call close_to(s% gradr_factor(k), ref_gradr(k, i), 'gradr_factor, '//names(i))
    end do
    ! The boundary at hydro_Ttau's own tau_base, the root aside.
    s% tau_base = ref_alpha(2, 2, i)
    do j = 1, 2
      s% tau_factor = facs(j)
      call boundary(b)
      call close_to(b(1), ref_pt(1, j, i), 'lnT, '//names(i))
      do k = 2, 5
        call close_to(b(k), ref_pt(k, j, i), 'a partial of lnT, '//names(i))
      end do
      do k = 6, 10
        call close_to(b(k), ref_q0(k - 5, j, i), 'lnP or a partial (q(0) in the radiation term), '//names(i))
      end do
      worst = max(worst, abs(b(6) - ref_pt(6, j, i)))
      if (table) write (*, '(a8,f9.6,2es12.4,f12.8,es11.3,es12.4)') names(i), facs(j), exp(b(6)), &
           exp(ref_pt(6, j, i)), b(6) - ref_pt(6, j, i), ref_q0(6, j, i), ref_q0(7, j, i)
    end do
    s% tau_factor = 1
  end do
  ! The radiation term's q(0) for q(tau_surf): small for these stars.
  call check(worst > 0 .and. worst < 2d-3, 'ln P differs from hydro_Ttau''s by its radiation term only')
  if (table) write (*, '(a,es9.2,a,es9.2)') 'largest relative difference from hydro_Ttau: ', worst_rel, &
       '; tau_base: ', worst_root

  ! Frozen for the step: the iterate's L and R move T, P by the chain rule,
  ! not q; extras_check_model moves the step's point.
  call make_star(1, 1)
  s% x_ctrl(1) = 1
  call check(s% extras_start_step(1) == keep_going, 'extras_start_step: keep_going')
  s% tau(1:5) = taus
  call s% other_gradr_factor(1, ierr)
  f5 = s% gradr_factor(1:5)
  tb = s% tau_base
  call boundary(b)
  s% L = s% L * 1.01_dp
  s% r = s% r * 1.002_dp
  call boundary(b2)
  call check(abs(b2(1) - b(1) - (log(1.01_dp) / 4 - log(1.002_dp) / 2)) < 1d-13, &
       'inside a step ln T moves as ln Teff: q is the step''s')
  call s% other_gradr_factor(1, ierr)
  call check(all(s% gradr_factor(1:5) == f5) .and. s% tau_base == tb, 'inside a step gradr_factor and tau_base stay')
  s% Teff = (s% L(1) / (4 * pi * boltz_sigma * s% r(1)**2))**0.25_dp
  s% photosphere_logg = log10(s% cgrav(1) * s% m(1) / s% r(1)**2)
  call check(s% extras_check_model(1) == keep_going, 'extras_check_model: keep_going')
  call s% other_gradr_factor(1, ierr)
  call check(s% tau_base /= tb .and. any(s% gradr_factor(1:5) /= f5), 'extras_check_model moves the step''s point')
  call check(s% extras_finish_step(1) == keep_going, 'extras_finish_step: keep_going')

  ! Which Teff: the photosphere's, s% Teff, not cell 1's. With the photosphere
  ! below cell 1 (tau_factor < 1) MESA's s% Teff is above cell 1's; T(tau)
  ! scales with it at the step's q, the radiation term as its 4th power, and
  ! the integrated atmosphere's T moves with it by its own partial (1e-5:
  ! within one of the grid's triangles).
  do j = trampedach_mesa_photosphere, trampedach_mesa_atmosphere
    call make_star(1, 1)
    s% x_integer_ctrl(1) = j
    s% tau_factor = 3.2d-4
    call check(s% extras_start_step(1) == keep_going, 'extras_start_step: keep_going')
    call boundary(b)
    phot = 1 + 1d-5
    call boundary(b2)
    phot = 1
    h = log(1 + 1d-5) * 4 * s% L(1)   ! d ln Teff times d/d ln Teff = 4 L d/dL
    if (j == trampedach_mesa_photosphere) then
      call check(abs(b2(1) - b(1) - log(1 + 1d-5)) < 1d-14, 'photosphere: T(tau) at MESA''s s% Teff, not cell 1''s')
      call check(abs(b2(6) - b(6) - h * b(7)) < 1d-3 * abs(h * b(7)), 'photosphere: P''s radiation term at s% Teff')
    else
      call check(abs(b2(1) - b(1) - h * b(2)) < 1d-4 * abs(h * b(2)), &
           'integrated: T(tau) at MESA''s s% Teff, not cell 1''s')
    end if
  end do

  ! The partials of both boundaries against centred differences of the hook.
  do j = trampedach_mesa_photosphere, trampedach_mesa_atmosphere
    call make_star(1, nstar + 1)
    s% x_integer_ctrl(1) = j
    ! Where the radiation term is a per cent of P, so that its partials show.
    s% tau_factor = 3.2d-4
    s% xa = 0.5_dp
    s% zbar = 1.1_dp
    call check(s% extras_start_step(1) == keep_going, 'extras_start_step: keep_going')
    call boundary(b)
    if (j == trampedach_mesa_atmosphere) then
      call check(exp(b(6)) > 1d2 .and. exp(b(6)) < 1d5, 'integrated: P at tau_surf of a photosphere')
      call check(abs(exp(b(1)) / stars(1, nstar + 1) - 1) < 0.25_dp, 'integrated: T below Teff at tau_surf')
    end if
    ! The integration's own tolerance limits its differences.
    h = merge(1d-4, 1d-3, j == trampedach_mesa_photosphere)
    tol = merge(1d-6, 2d-3, j == trampedach_mesa_photosphere)
    s% L = s% L * (1 + h); call boundary(up)
    s% L = s% L / (1 + h) * (1 - h); call boundary(down)
    s% L = s% L / (1 - h)
    call partial(b(2), up(1), down(1), 2 * h * s% L(1), 'dlnT_dL')
    call partial(b(7), up(6), down(6), 2 * h * s% L(1), 'dlnP_dL')
    s% r = s% r * exp(h); call boundary(up)
    s% r = s% r * exp(-2 * h); call boundary(down)
    s% r = s% r * exp(h)
    call partial(b(3), up(1), down(1), 2 * h, 'dlnT_dlnR')
    call partial(b(8), up(6), down(6), 2 * h, 'dlnP_dlnR')
    s% m = s% m * exp(h); call boundary(up)
    s% m = s% m * exp(-2 * h); call boundary(down)
    s% m = s% m * exp(h)
    call partial(b(4), up(1), down(1), 2 * h, 'dlnT_dlnM')
    call partial(b(9), up(6), down(6), 2 * h, 'dlnP_dlnM')
    call check(b(5) == 0, 'dlnT_dlnkap = 0')
    if (j == trampedach_mesa_photosphere) then
      s% opacity(1) = s% opacity(1) * exp(h); call boundary(up)
      s% opacity(1) = s% opacity(1) * exp(-2 * h); call boundary(down)
      s% opacity(1) = s% opacity(1) * exp(h)
      call partial(b(10), up(6), down(6), 2 * h, 'photosphere: dlnP_dlnkap')
    else
      ! MESA multiplies it by cell 1's kappa partials; the integration uses its own.
      call check(b(10) == 0, 'integrated: dlnP_dlnkap = 0')
      standin_kap_factor = 2
      call boundary(up)
      standin_kap_factor = 1
      call check(up(6) < b(6) - 0.1_dp, 'integrated: P does depend on the opacity routine')
    end if
    call boundary(b)
    call s% other_surface_PT(1, .true., b2(1), b2(2), b2(3), b2(4), b2(5), b2(6), b2(7), b2(8), b2(9), b2(10), ierr)
    call check(ierr == 0 .and. b2(1) == b(1) .and. b2(6) == b(6) .and. all(b2([2, 3, 4, 5, 7, 8, 9, 10]) == 0), &
         'skip_partials: the values, partials 0')
  end do

  ! A hook before extras_startup freezes on first use; a star without Teff
  ! yet uses its outermost cell.
  call star_ptr(2, s, ierr)
  call make_star(2, 1)
  s% Teff = -1
  s% x_ctrl(1) = 1
  call extras_controls(2, ierr)
  call s% other_alpha_mlt(2, ierr)
  call check(ierr == 0 .and. abs(s% alpha_mlt(1) - ref_alpha(1, 1, 1)) < 1d-12, 'first use freezes; no Teff yet: cell 1''s')
  s% x_integer_ctrl(1) = 5
  call check(s% extras_start_step(2) == terminate, 'x_integer_ctrl(1) = 5: extras_start_step terminates')
  call extras_controls(2, ierr)
  call check(ierr == -1, 'x_integer_ctrl(1) = 5: trampedach_mesa_setup ierr = -1')
  s% x_integer_ctrl(1) = 0
  call star_ptr(1, s, ierr)

  ! The slots moved, as docs/mesa.md says: assigned before the setup.
  call make_star(1, 1)
  trampedach_mesa_alpha_slot = 7
  trampedach_mesa_mode_slot = 9
  s% x_ctrl(1) = 5; s% x_integer_ctrl(1) = 5           ! someone else's
  s% x_ctrl(7) = calib; s% x_integer_ctrl(9) = trampedach_mesa_photosphere
  call extras_controls(1, ierr)
  call check(ierr == 0 .and. s% extras_start_step(1) == keep_going, 'moved slots: x_integer_ctrl(1) = 5 is not read')
  call check(abs(s% mixing_length_alpha - ref_alpha(1, 2, 1)) <= 1d-10 * ref_alpha(1, 2, 1), &
       'moved slots: alpha times x_ctrl(7)')
  trampedach_mesa_alpha_slot = 1
  trampedach_mesa_mode_slot = 1

  ! A negative IERR of the library (here: kappa < 0) is ierr = -1 for MESA.
  call make_star(1, 1)
  call extras_controls(1, ierr)
  s% opacity(1) = -1
  call s% other_surface_PT(1, .false., b(1), b(2), b(3), b(4), b(5), b(6), b(7), b(8), b(9), b(10), ierr)
  call check(ierr == -1, 'kappa < 0: other_surface_PT ierr = -1')
  s% tau(1) = -1
  call s% other_gradr_factor(1, ierr)
  call check(ierr == -1, 'tau < 0: other_gradr_factor ierr = -1')

  ! The surface [M/H]: none at Z = 0.02, X = 0.7 (+0.07); at Z = 0.004 (-0.63)
  ! the note once for the run, whatever the updates (its line is counted by
  ! make mesa-example).
  call make_star(1, 1)
  call extras_controls(1, ierr)
  call check(s% extras_start_step(1) == keep_going, 'Z = 0.02: no note')
  s% Z = 0.004_dp
  s% Teff = 5700
  call check(s% extras_start_step(1) == keep_going, 'Z = 0.004: the note')
  s% Teff = 5650
  call check(s% extras_check_model(1) == keep_going, 'Z = 0.004 again: no second note')

  ! The integrated atmosphere's top (mode 1), where a MESA run stopped: the
  ! start's deepest quadrature node at P_gas ~ 1e-11 P. P_gas is P less the
  ! library's a T^4/3 (MESA's sigma, 3e-11 larger, made it negative: refused,
  ! every retry), and an EOS's chiRho rounded to 0 there gives finite partials.
  call make_star(1, 1)
  kd% id = 1
  kap_lnt = log(3129d0)
  kap_lnp = log(trampedach_mesa_arad * 3129d0**4 / 3 * (1 + 1d-11))
  call trampedach_mesa_kap(kap_lnp, kap_lnt, c_loc(kd), kap_k, kap_dp, kap_dt, kap_e)
  call check(kap_e == 0 .and. kap_k > 0 .and. abs(kap_dp) < huge(1d0) .and. abs(kap_dt) < huge(1d0), &
       'the atmosphere''s top, P_gas = 1e-11 P (MESA''s sigma): kappa and finite partials')
  standin_chirho_zero = .true.
  call trampedach_mesa_kap(kap_lnp, kap_lnt, c_loc(kd), kap_k, kap_dp, kap_dt, kap_e)
  standin_chirho_zero = .false.
  call check(kap_e == 0 .and. abs(kap_dp) < huge(1d0) .and. abs(kap_dt) < huge(1d0) .and. kap_dp == kap_dp, &
       'the atmosphere''s top, the EOS''s chiRho rounded to 0: finite partials')

  call summary(222)

contains

  ! Star i of the table as star id: cgs, five zones.
  subroutine make_star(id, i)
    integer, intent(in) :: id, i
    type(star_info), pointer :: t
    real(dp) :: g
    call star_ptr(id, t, ierr)
    t% id = id
    if (.not. associated(t% L)) then
      t% nz = 5
      t% species = 2
      allocate (t% L(5), t% r(5), t% m(5), t% cgrav(5), t% tau(5), t% alpha_mlt(5), t% gradr_factor(5), &
           t% opacity(5), t% xa(2, 5), t% zbar(5), t% X(5), t% Z(5))
      t% xa = 0.5_dp
      t% zbar = 1.1_dp
    end if
    t% X = 0.7_dp
    t% Z = 0.02_dp
    g = 10**stars(2, i)
    t% cgrav = standard_cgrav
    t% m = stars(3, i) * msun
    t% r = sqrt(standard_cgrav * t% m(1) / g)
    t% L = 4 * pi * t% r(1)**2 * boltz_sigma * stars(1, i)**4
    t% opacity = stars(4, i)
    t% Teff = stars(1, i)
    t% photosphere_logg = stars(2, i)
    t% tau = [2 / 3d0, 1d0, 3d0, 30d0, 1d5]
    t% tau_factor = 1
    t% x_integer_ctrl(1) = trampedach_mesa_photosphere
  end subroutine make_star

  subroutine read_reference()
    character(len=600) :: line
    character(len=8) :: key, who
    real(dp) :: x, v(10)
    integer :: u, ios, w
    open (newunit=u, file='examples/mesa/standin/hydro_ttau_reference.txt', status='old', action='read')
    do
      read (u, '(a)', iostat=ios) line
      if (ios /= 0) exit
      if (line(1:1) == '#') cycle
      read (line, *) key, who
      w = findloc(names, who, 1)
      select case (key)
      case ('alpha')
        read (line, *) key, who, x, v(1:2)
        ref_alpha(:, merge(1, 2, x == 1), w) = v(1:2)
      case ('gradr')
        read (line, *) key, who, ref_gradr(:, w)
      case ('pt')
        read (line, *) key, who, x, v
        ref_pt(:, merge(1, 2, x == 1), w) = v
      case ('pt_q0')
        read (line, *) key, who, x, v(1:7)
        ref_q0(:, merge(1, 2, x == 1), w) = v(1:7)
      end select
    end do
    close (u)
  end subroutine read_reference

  ! b = lnT_surf and its partials in L, ln R, ln M, ln kappa; then ln P's.
  ! As MESA calls the hook: s% Teff set from the iterate just before it (its
  ! set_phot_info), here the photosphere at phot times cell 1's Teff.
  subroutine boundary(b)
    real(dp), intent(out) :: b(10)
    s% Teff = phot * (s% L(1) / (4 * pi * boltz_sigma * s% r(1)**2))**0.25_dp
    call s% other_surface_PT(s% id, .false., b(1), b(2), b(3), b(4), b(5), b(6), b(7), b(8), b(9), b(10), ierr)
    call check(ierr == 0, 'other_surface_PT: ierr = 0')
  end subroutine boundary

  ! Relative 1e-10 (exact where hydro_Ttau's is 0).
  subroutine close_to(x, ref, what)
    real(dp), intent(in) :: x, ref
    character(len=*), intent(in) :: what
    logical :: ok
    ok = abs(x - ref) <= 1d-10 * abs(ref)
    call check(ok, what//' as hydro_Ttau')
    if (ref /= 0) worst_rel = max(worst_rel, abs(x / ref - 1))
    if (ref == 0) worst_rel = max(worst_rel, abs(x))
    if (.not. ok) write (*, '(3x,2es25.16)') x, ref
  end subroutine close_to

  subroutine partial(exact, up, down, step, name)
    real(dp), intent(in) :: exact, up, down, step
    character(len=*), intent(in) :: name
    real(dp) :: fd
    logical :: ok
    fd = (up - down) / step
    ok = abs(exact - fd) <= tol * max(abs(fd), abs(exact))
    if (exact == 0) ok = abs(fd) < 1d-8
    call check(ok, name//' against a centred difference')
    if (.not. ok) write (*, '(a, 2es16.8)') '   ', exact, fd
  end subroutine partial
end program check_hooks
