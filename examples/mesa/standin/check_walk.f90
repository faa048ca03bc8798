! Mode 2 of the drop-in (x_integer_ctrl(1) = 2) computes hydro_Ttau's alpha
! and q(tau) nodes as hydro_Ttau's interpolation routine does, bit for bit:
! in a MESA run any difference in the last bit grows through MESA's Newton
! iterations and remeshing into different models (docs/mesa.md). Checked:
! - the mesh: the drop-in's adjacency lists make exactly the routine's 60
!   triangles and 12 boundary nodes of tests/data/routine_mesh.txt;
! - the walk: over the 150 points of hydro_ttau_walk.txt, one call after the
!   other as a run makes them (the walk of each starts where the last one
!   ended), the node the walk ends at, alpha, three q nodes and a hash of
!   the bits of all 82 are hydro_Ttau's exactly; its root (log10 tau_base,
!   from MESA's interp_pm and safe_root_with_guess, which are stand-ins
!   here) to 1e-12;
! - an update that reads what the last one read (extras_start_step after
!   extras_check_model) keeps the walk and the root where they are, as
!   hydro_Ttau's example, which updates in extras_startup and
!   extras_check_model only; a new point moves them.
program check_walk
  use const_def
  use star_def
  use run_star_extras, only: extras_controls, trampedach_mesa_hydro_ttau, trampedach_mesa_routine_point, &
       trampedach_mesa_walk, trampedach_mesa_nsim, trampedach_mesa_ntau, trampedach_mesa_column, &
       trampedach_mesa_adj, trampedach_mesa_adj_end
  implicit none
  integer, parameter :: nref = 150
  real(dp) :: teff(nref), grv(nref), alpha(nref), root(nref), qn(3, nref)
  integer :: ist(nref)
  integer(8) :: hsh(nref)
  type(star_info), pointer :: s
  real(dp) :: a, tb, guess
  integer :: ierr, i, outside, n_exact, ist0
  integer :: tri(3, 200), nt

  call read_walk()
  call check_mesh()

  call star_ptr(1, s, ierr)
  s% id = 1
  s% x_integer_ctrl(1) = trampedach_mesa_hydro_ttau
  s% x_ctrl(1) = 1
  call extras_controls(1, ierr)
  call check(ierr == 0, 'extras_controls, mode 2 (TtauFeH0.dat found)')
  ! The setup's call is the sequence's first (the Sun, from node 1, root from -0.3).
  n_exact = 0
  call same_point(1, trampedach_mesa_walk(1)% ist, s% mixing_length_alpha)
  do i = 2, nref
    call trampedach_mesa_routine_point(s, teff(i), grv(i), a, tb, outside, ierr)
    call check(ierr == 0, 'mode 2 point: ierr = 0')
    call same_point(i, trampedach_mesa_walk(1)% ist, a)
  end do
  call check(n_exact == 7 * nref, 'every point''s walk, alpha and q nodes bit for bit')

  ! Updates: a point read twice is kept, a new one moves the walk.
  s% nz = 1
  allocate (s% L(1), s% r(1), s% m(1), s% cgrav(1), s% tau(1), s% alpha_mlt(1), s% gradr_factor(1), s% opacity(1))
  s% Teff = 4500
  s% photosphere_logg = 4.6_dp
  call check(s% extras_check_model(1) == keep_going, 'extras_check_model')
  ist0 = trampedach_mesa_walk(1)% ist
  guess = trampedach_mesa_walk(1)% log_tau_guess
  a = s% mixing_length_alpha
  call check(s% extras_start_step(1) == keep_going, 'extras_start_step')
  call check(trampedach_mesa_walk(1)% ist == ist0 .and. trampedach_mesa_walk(1)% log_tau_guess == guess &
       .and. s% mixing_length_alpha == a, 'extras_start_step at the point just read: walk, root, alpha kept')
  s% Teff = 4300
  call check(s% extras_start_step(1) == keep_going, 'extras_start_step, a new point')
  call check(trampedach_mesa_walk(1)% log_tau_guess /= guess .and. s% mixing_length_alpha /= a, &
       'a new point: a new root and alpha')
  call summary(nref + 10)

contains

  ! Point i's walk end, alpha, q nodes (and their hash) exactly, its root to 1e-12.
  subroutine same_point(i, ist_now, a)
    integer, intent(in) :: i, ist_now
    real(dp), intent(in) :: a
    real(dp), pointer :: f1(:)
    real(dp) :: q(trampedach_mesa_ntau)
    logical :: ok(7)
    f1 => trampedach_mesa_walk(1)% f1
    q = f1(1::4)
    ok = [ist_now == ist(i), a == alpha(i), hash(q) == hsh(i), q(1) == qn(1, i), q(41) == qn(2, i), &
         q(82) == qn(3, i), abs(trampedach_mesa_walk(1)% log_tau_guess - root(i)) <= 1d-12 * abs(root(i))]
    n_exact = n_exact + count(ok)
    if (.not. all(ok)) write (*, '(a,i4,a,7l2)') 'FAIL: point ', i, ': walk alpha hash q1 q41 q82 root:', ok
  end subroutine same_point

  integer(8) function hash(q)
    real(dp), intent(in) :: q(:)
    integer(8) :: bits
    integer :: j
    hash = 0
    do j = 1, size(q)
      bits = transfer(q(j), bits)
      hash = mod(hash * 33 + iand(bits, 4294967295_8), 2147483647_8)
      hash = mod(hash * 33 + ishft(bits, -32), 2147483647_8)
    end do
  end function hash

  ! The adjacency lists against the routine's triangles (file columns).
  subroutine check_mesh()
    integer :: ref(3, 200), bnd(40), refb(40), nr, nb, nrb, i, k, first, last, u, ios, t(3)
    character(len=200) :: line
    nt = 0; nb = 0
    do i = 1, trampedach_mesa_nsim
      first = trampedach_mesa_adj_end(i - 1) + 1
      last = trampedach_mesa_adj_end(i)
      if (trampedach_mesa_adj(last) == 0) then
        nb = nb + 1
        bnd(nb) = trampedach_mesa_column(i)
        last = last - 1
      else
        call add(i, trampedach_mesa_adj(last), trampedach_mesa_adj(first))
      end if
      do k = first, last - 1
        call add(i, trampedach_mesa_adj(k), trampedach_mesa_adj(k + 1))
      end do
    end do
    nr = 0; nrb = 0
    open (newunit=u, file='tests/data/routine_mesh.txt', status='old', action='read')
    do
      read (u, '(a)', iostat=ios) line
      if (ios /= 0) exit
      if (line(1:1) == 'T') then
        read (line(2:), *) t
        nr = nr + 1
        ref(:, nr) = sorted(t)
      else if (line(1:1) == 'B') then
        nrb = nrb + 1
        read (line(2:), *) refb(nrb)
      end if
    end do
    close (u)
    call check(nt == 60 .and. nr == 60 .and. nb == 12 .and. nrb == 12, 'mesh: 60 triangles, 12 boundary nodes')
    call check(all([(any(all(tri(:, 1:nt) == spread(ref(:, k), 2, nt), 1)), k = 1, nr)]), &
         'mesh: the routine''s triangles (tests/data/routine_mesh.txt)')
    call check(all([(any(bnd(1:nb) == refb(k)), k = 1, nrb)]), 'mesh: the routine''s boundary nodes')
  end subroutine check_mesh

  ! Triangle (i, a, b) in file columns, once.
  subroutine add(i, a, b)
    integer, intent(in) :: i, a, b
    integer :: t(3), k
    t = sorted([trampedach_mesa_column(i), trampedach_mesa_column(a), trampedach_mesa_column(b)])
    do k = 1, nt
      if (all(tri(:, k) == t)) return
    end do
    nt = nt + 1
    tri(:, nt) = t
  end subroutine add

  function sorted(t) result(r)
    integer, intent(in) :: t(3)
    integer :: r(3)
    r = [minval(t), sum(t) - minval(t) - maxval(t), maxval(t)]
  end function sorted

  subroutine read_walk()
    character(len=400) :: line
    character(len=8) :: key
    integer :: u, ios, n, k
    n = 0
    open (newunit=u, file='examples/mesa/standin/hydro_ttau_walk.txt', status='old', action='read')
    do
      read (u, '(a)', iostat=ios) line
      if (ios /= 0) exit
      if (line(1:1) == '#') cycle
      read (line, *) key, k
      n = n + 1
      read (line, *) key, k, teff(n), grv(n), ist(n), alpha(n), root(n), hsh(n), qn(:, n)
    end do
    close (u)
    call check(n == nref, 'hydro_ttau_walk.txt: 150 points')
  end subroutine read_walk
end program check_walk
