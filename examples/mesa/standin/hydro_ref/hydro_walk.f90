! Runs MESA-contrib hydro_Ttau's own get_qhpf (its interpolation walk, q
! nodes, root) over a sequence of points in and around the grid, one call
! after the other as a run makes them; prints what ../hydro_ttau_walk.txt
! holds (the commands are in its header). Built outside this repository
! against MESA 26.4.1's const, math, num and interp_1d; make test never
! compiles it (check_walk.f90 reads its numbers).
program hydro_walk
  use const_def, only: dp
  use hydro_mod
  use math_lib, only: math_init
  implicit none
  integer, parameter :: npt = 150
  real(dp) :: teff(npt), grv(npt), alpha, r1, r2
  integer :: ierr, i
  integer(8) :: seed
  call math_init()
  call init_hydro_Ttau_data(ierr)
  ! The points: the Sun first, then in turn the whole box and a margin, the
  ! fold (simulations 3, 4 and 12 of Table 1), small steps along a track,
  ! far outside, the same point again, the pre-main-sequence band.
  seed = 12345
  do i = 1, npt
    r1 = uniform(); r2 = uniform()
    select case (mod(i, 6))
    case (0)
      teff(i) = 3800 + 3500 * r1; grv(i) = 10**(1.8d0 + 3.3d0 * r2)
    case (1)
      teff(i) = 4150 + 200 * r1; grv(i) = 10**(2.3d0 + 1.8d0 * r2)
    case (2)
      if (i > 6) then
        teff(i) = teff(i - 6) * (1 + 0.004d0 * (r1 - 0.5d0)); grv(i) = grv(i - 6) * (1 + 0.01d0 * (r2 - 0.5d0))
      else
        teff(i) = 4300; grv(i) = 10**2.5d0
      end if
    case (3)
      teff(i) = 2500 + 8000 * r1; grv(i) = 10**(0.5d0 + 5.5d0 * r2)
    case (4)
      teff(i) = teff(i - 1); grv(i) = grv(i - 1)
    case (5)
      teff(i) = 4200 + 1700 * r1; grv(i) = 10**(2.4d0 + 2.1d0 * r2)
    end select
  end do
  teff(1) = 5772; grv(1) = 27437
  do i = 1, npt
    call get_qhpf(teff(i), grv(i), alpha, ierr)
    write (*, '(a,i4,2es25.17,i3,2es25.17,i11,3es25.17)') 'walk', i, teff(i), grv(i), ist, alpha, &
         logtau_base_hydro_Ttau, hash(qhpf), qhpf(1), qhpf(41), qhpf(82)
  end do

contains

  real(dp) function uniform()
    seed = mod(seed * 6364136223846793005_8 + 1442695040888963407_8, huge(seed))
    uniform = abs(mod(real(seed, dp) / 9.2233720368547758d18, 1d0))
  end function uniform

  ! The bits of all 82 nodes, folded into one number below 2**31 - 1.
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
end program hydro_walk
