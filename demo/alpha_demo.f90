! make demo: mixing-length alpha from the embedded TtauFeH0.dat of Trampedach et
! al. (2014), interpolated on the triangles of the routine distributed with it.
program alpha_demo
  use trampedach
  implicit none
  integer, parameter :: dp = kind(1d0)
  character(len=24), parameter :: names(5) = [character(len=24) :: &
       'Sun (simulation 30)', 'alpha Cen A', 'alpha Cen B', 'red-clump giant', 'F0 dwarf (outside)']
  real(dp), parameter :: stars(2, 5) = reshape([ &
       5774.0_dp, 4.438_dp, 5790.0_dp, 4.30_dp, 5260.0_dp, 4.54_dp, &
       4750.0_dp, 2.50_dp, 7200.0_dp, 4.30_dp], [2, 5])
  character(len=256) :: msg
  real(dp) :: alpha, sigma, tau_eff, teff, logg
  integer :: ierr, ierr2, i, j
  character(len=7) :: cell(10)

  write (*, '(a)') 'trampedach demo: alpha from the embedded TtauFeH0.dat (Trampedach et al. 2014)'
  write (*, '(a)') ''
  write (*, '(a24, 2a9, 2a7, a9, 2x, a)') 'star', 'Teff', 'log g', 'alpha', 'sigma', 'tau_eff', 'IERR'
  do i = 1, size(stars, 2)
    call alpha_interp(stars(1, i), stars(2, i), alpha, ierr)
    call alpha_sigma(stars(1, i), stars(2, i), sigma, ierr2)
    ! Where T = Teff: tau_eff + q(tau_eff) = 4/3.
    call tau_of_t(stars(1, i), stars(2, i), stars(1, i), tau_eff, ierr2)
    write (*, '(a24, f9.0, f9.3, 2f7.3, f9.4, 2x, i0)') names(i), stars(1, i), stars(2, i), alpha, sigma, tau_eff, ierr
    if (ierr /= ttau_ok) then
      call ttau_errmsg(msg)
      write (*, '(4x, a)') trim(msg)
    end if
  end do

  write (*, '(a)') ''
  write (*, '(a)') 'alpha over the grid (* = outside the grid: value of the nearest boundary point, IERR = 1)'
  write (*, '(a9, 10i7)') 'log g \ T', (nint(4200 + 300.0_dp * j), j = 0, 9)
  do i = 0, 5
    logg = 2.2_dp + 0.5_dp * i
    do j = 0, 9
      teff = 4200 + 300.0_dp * j
      call alpha_interp(teff, logg, alpha, ierr)
      write (cell(j + 1), '(f6.3, a1)') alpha, merge('*', ' ', ierr == ttau_outside)
    end do
    write (*, '(f9.2, 10a7)') logg, cell
  end do
end program alpha_demo
