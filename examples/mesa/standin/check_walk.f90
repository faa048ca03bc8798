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
!   extras_check_model only; a new point moves them;
! - a restart from a photo (other_photo_write/read) takes up the walk, the
!   root's guess and the point where the photo's run left them.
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
  call restart_from_photo()
  call summary(nref + 14)

contains

  ! A restart from a photo: the (Teff, log g) of the first 12 models of a MESA
  ! run in mode 2 (examples/mesa's 1 Msun track), one update after each. With
  ! a photo written after the third and read after a new setup, the rest give
  ! the uninterrupted run's alpha, tau_base and walk bit for bit; with none,
  ! the walk starts afresh and model 4's alpha is another (the routine's walk
  ! from the last node sees model 4 outside the triangles, from the setup's
  ! the point is inside).
  subroutine restart_from_photo()
    integer, parameter :: n = 12, k = 3
    real(dp), parameter :: t(n) = [4.2700880938820637d+003, 4.2813249987587587d+003, 4.2890902537416559d+003, &
         4.2929683375272334d+003, 4.2947187178611503d+003, 4.2966833392821545d+003, 4.2947471712047200d+003, &
         4.2930086160768697d+003, 4.2906995844587464d+003, 4.2904933374714137d+003, 4.2892172583743795d+003, &
         4.2874175518434595d+003]
    real(dp), parameter :: g(n) = [2.5448669034893934d+000, 2.5448489682429773d+000, 2.5448421341950858d+000, &
         2.5448403688720651d+000, 2.5448420667521043d+000, 2.5448544225891228d+000, 2.5448641820708895d+000, &
         2.5448739001215395d+000, 2.5448753754231426d+000, 2.5448848987173265d+000, 2.5448974914242375d+000, &
         2.5449124513966219d+000]
    real(dp) :: run(3, n), again(3, n)
    integer :: u, j, same, fresh, ios, part
    s% x_ctrl(1) = 1.0355772536d0
    call extras_controls(1, ierr)
    open (newunit=u, status='scratch', form='unformatted')
    do j = 1, n
      call step(t(j), g(j), run(:, j))
      if (j == k) then
        call s% other_photo_write(1, u)
        write (u) 4321   ! MESA's part number after other_photo_write
      end if
    end do
    call extras_controls(1, ierr)
    rewind (u)
    call s% other_photo_read(1, u, ierr)
    call check(ierr == 0, 'photo read: ierr = 0')
    read (u, iostat=ios) part
    call check(ios == 0 .and. part == 4321, 'photo read: MESA''s next record (its part number) read after it')
    same = 0
    do j = k + 1, n
      call step(t(j), g(j), again(:, j))
      if (all(again(:, j) == run(:, j))) same = same + 1
    end do
    call check(same == n - k, 'restart from a photo: alpha, tau_base and the walk as uninterrupted, bit for bit')
    ! A photo with no record of the drop-in (a run without it): read, nothing taken.
    rewind (u)
    write (u) 1
    rewind (u)
    call extras_controls(1, ierr)
    call s% other_photo_read(1, u, ierr)
    call check(ierr == 0, 'a photo without the record: ierr = 0')
    ! MESA reads its part number next: the record must still be there.
    read (u, iostat=ios) part
    call check(ios == 0 .and. part == 1, 'a photo without the record: MESA''s part number still read after it')
    close (u)
    call extras_controls(1, ierr)
    fresh = 0
    do j = k + 1, n
      call step(t(j), g(j), again(:, j))
      if (any(again(:, j) /= run(:, j))) fresh = fresh + 1
    end do
    call check(again(1, k + 1) /= run(1, k + 1) .and. fresh > 0, 'no photo: the walk afresh, model 4''s alpha another')
  end subroutine restart_from_photo

  ! One model's update (extras_check_model): alpha, tau_base, the walk's node.
  subroutine step(tj, gj, v)
    real(dp), intent(in) :: tj, gj
    real(dp), intent(out) :: v(3)
    s% Teff = tj
    s% photosphere_logg = gj
    if (s% extras_check_model(1) /= keep_going) call check(.false., 'extras_check_model')
    v = [s% mixing_length_alpha, s% tau_base, real(trampedach_mesa_walk(1)% ist, dp)]
  end subroutine step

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
