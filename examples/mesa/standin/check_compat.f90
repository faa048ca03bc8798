! Mode 2 of the drop-in (x_integer_ctrl(1) = 2, hydro_Ttau's boundary as
! hydro_Ttau computes it) against hydro_Ttau's own code: its numbers in
! hydro_ttau_compat.txt, made by running MESA-contrib's hooks/hydro_Ttau
! outside this repository (the commands are in that file's header). On each
! of its four stars, as hydro_Ttau is used: trampedach_mesa_setup (the
! Sun's point, the root from -0.3), an update at the star, the gradient
! factor at seven depths (above and below the table), the boundary's ln T,
! ln P and eight partials at tau_factor 1 and 3.2e-4, the same with the
! iterate moved but s% Teff kept, skip_partials, then two more updates (the root from the
! previous one). Everything to 1e-12 relative (exactly where hydro_Ttau's
! is 0). With the argument `table` it prints the largest difference.
program check_compat
  use const_def
  use star_def
  use run_star_extras, only: extras_controls, trampedach_mesa_hydro_ttau
  implicit none
  integer, parameter :: nstar = 4, nz = 7
  character(len=8), parameter :: names(nstar) = [character(len=8) :: 'sun', 'kdwarf', 'giant', 'outside']
  real(dp), parameter :: taus(nz) = [1d-5, 1d-4, 1d-2, 0.3d0, 3d0, 50d0, 1d3], facs(2) = [1d0, 3.2d-4]
  real(dp), parameter :: grav_const = 6.67430d-8, calib = 1.0355772536d0
  real(dp) :: setup(2, nstar), star(6, nstar), upd(2, 3, nstar), gradr(nz, nstar), pt(10, 3, nstar)
  type(star_info), pointer :: s
  real(dp) :: b(10), b2(10), worst = 0, worst_star(nstar) = 0
  integer :: ierr, i, j, k
  character(len=8) :: arg

  call get_command_argument(1, arg)
  call read_reference()
  call star_ptr(1, s, ierr)
  s% id = 1
  s% nz = nz
  s% species = 2
  allocate (s% L(nz), s% r(nz), s% m(nz), s% cgrav(nz), s% tau(nz), s% alpha_mlt(nz), s% gradr_factor(nz), &
       s% opacity(nz), s% xa(2, nz), s% zbar(nz))
  s% xa = 0.5_dp
  s% zbar = 1.1_dp
  do i = 1, nstar
    worst = 0
    s% x_integer_ctrl(1) = trampedach_mesa_hydro_ttau
    s% x_ctrl(1) = 1
    s% Teff = -1
    s% tau_factor = 1
    call extras_controls(1, ierr)
    call check(ierr == 0, 'extras_controls, mode 2')
    call same(s% mixing_length_alpha, setup(1, i), 'setup: alpha at the Sun''s point, '//names(i))
    call same(s% tau_base, setup(2, i), 'setup: tau_base from the guess -0.3, '//names(i))
    s% Teff = star(1, i)
    s% photosphere_logg = star(2, i)
    s% L = star(3, i); s% r = star(4, i); s% m = star(5, i); s% opacity = star(6, i)
    s% cgrav = grav_const
    s% tau = taus
    call check(s% extras_start_step(1) == keep_going, 'extras_start_step')
    call same(s% mixing_length_alpha, upd(1, 1, i), 'update: alpha, '//names(i))
    call same(s% tau_base, upd(2, 1, i), 'update: tau_base (hydro_Ttau''s root), '//names(i))
    call s% other_alpha_mlt(1, ierr)
    call check(ierr == 0 .and. all(s% alpha_mlt == s% mixing_length_alpha), 'alpha_mlt, '//names(i))
    call s% other_gradr_factor(1, ierr)
    call check(ierr == 0, 'other_gradr_factor: ierr = 0')
    do k = 1, nz
      call same(s% gradr_factor(k), gradr(k, i), 'gradr_factor, '//names(i))
    end do
    do j = 1, 2
      s% tau_factor = facs(j)
      call boundary(b)
      do k = 1, 10
        call same(b(k), pt(k, j, i), 'lnT, lnP or a partial, '//names(i))
      end do
    end do
    ! skip_partials: the same values, every partial 0, as hydro_Ttau's.
    call s% other_surface_PT(1, .true., b2(1), b2(2), b2(3), b2(4), b2(5), b2(6), b2(7), b2(8), b2(9), b2(10), ierr)
    call check(ierr == 0 .and. b2(1) == b(1) .and. b2(6) == b(6) .and. all(b2([2, 3, 4, 5, 7, 8, 9, 10]) == 0), &
         'skip_partials: the values, partials 0, '//names(i))
    ! The iterate moves, s% Teff (MESA's photosphere's) stays.
    s% L = s% L * 1.01_dp; s% r = s% r * 1.002_dp
    call boundary(b)
    do k = 1, 10
      call same(b(k), pt(k, 3, i), 'moved iterate: lnT, lnP or a partial, '//names(i))
    end do
    s% x_ctrl(1) = calib
    s% Teff = star(1, i) - 7
    s% photosphere_logg = star(2, i) - 1d-3
    do j = 2, 3
      call check(s% extras_check_model(1) == keep_going, 'extras_check_model')
      call same(s% mixing_length_alpha, upd(1, j, i), 'next update: alpha, '//names(i))
      call same(s% tau_base, upd(2, j, i), 'next update: tau_base from the last root, '//names(i))
    end do
    worst_star(i) = worst
  end do
  if (arg == 'table') then
    do i = 1, nstar
      write (*, '(a,a8,a,es9.2)') 'mode 2, ', names(i), ': largest relative difference from hydro_Ttau''s code: ', &
           worst_star(i)
    end do
  end if
  call summary(220)

contains

  subroutine boundary(b)
    real(dp), intent(out) :: b(10)
    call s% other_surface_PT(1, .false., b(1), b(2), b(3), b(4), b(5), b(6), b(7), b(8), b(9), b(10), ierr)
    call check(ierr == 0, 'other_surface_PT: ierr = 0')
  end subroutine boundary

  ! Relative 1e-12, exact where hydro_Ttau's is 0.
  subroutine same(x, ref, what)
    real(dp), intent(in) :: x, ref
    character(len=*), intent(in) :: what
    logical :: ok
    ok = abs(x - ref) <= 1d-12 * abs(ref)
    if (ref /= 0) worst = max(worst, abs(x / ref - 1))
    call check(ok, what//' as hydro_Ttau''s code')
    if (.not. ok) write (*, '(3x,2es25.16)') x, ref
  end subroutine same

  subroutine read_reference()
    character(len=400) :: line
    character(len=8) :: key, who
    real(dp) :: x
    integer :: u, ios, w
    open (newunit=u, file='examples/mesa/standin/hydro_ttau_compat.txt', status='old', action='read')
    do
      read (u, '(a)', iostat=ios) line
      if (ios /= 0) exit
      if (line(1:1) == '#') cycle
      read (line, *) key, who
      w = findloc(names, who, 1)
      select case (key)
      case ('setup')
        read (line, *) key, who, setup(:, w)
      case ('star')
        read (line, *) key, who, star(:, w)
      case ('update')
        read (line, *) key, who, upd(:, 1, w)
      case ('update2')
        read (line, *) key, who, upd(:, 2, w)
      case ('update3')
        read (line, *) key, who, upd(:, 3, w)
      case ('gradr')
        read (line, *) key, who, gradr(:, w)
      case ('pt')
        read (line, *) key, who, x
        read (line, *) key, who, x, pt(:, merge(1, 2, x == 1), w)
      case ('pt_moved')
        read (line, *) key, who, x, pt(:, 3, w)
      end select
    end do
    close (u)
  end subroutine read_reference
end program check_compat
