! Stand-in star_def for running hydro_Ttau's own code outside this repository (hydro_ref.f90).
module star_def
  use const_def, only: dp
  implicit none
  type star_info
    integer :: id = 1, nz = 0
    real(dp), pointer :: L(:) => null(), r(:) => null(), m(:) => null(), cgrav(:) => null()
    real(dp), pointer :: tau(:) => null(), gradr_factor(:) => null(), opacity(:) => null()
    real(dp) :: Teff = -1, photosphere_logg = 0, tau_base = 2/3d0, tau_factor = 1, mixing_length_alpha = 2
    real(dp) :: x_ctrl(100) = 0
  end type star_info
  type(star_info), target, save :: handle
contains
  subroutine star_ptr(id, s, ierr)
    integer, intent(in) :: id
    type(star_info), pointer :: s
    integer, intent(out) :: ierr
    s => handle
    ierr = 0
  end subroutine star_ptr
end module star_def
