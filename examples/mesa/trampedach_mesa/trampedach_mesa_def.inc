! trampedach_mesa_def.inc: the declarations of the trampedach drop-in for
! MESA (release 26.4.1), in the form of MESA-contrib's hydro_Ttau. In your
! run_star_extras.f90 module, after its `use` lines and `implicit none`:
!
!      include 'trampedach_mesa/trampedach_mesa_def.inc'
!    contains
!      include 'trampedach_mesa/trampedach_mesa_proc.inc'
!
! and: call trampedach_mesa_setup(id, ierr) in extras_controls,
! call trampedach_mesa_update(id, ierr) in extras_start_step and
! extras_check_model, and the two history calls (docs/mesa.md).
! The module must `use star_def` and `use const_def` (MESA's template does).
! Every name declared here begins with trampedach_mesa_.

  ! ---- The controls it reads: THE ONE PLACE where their slots are set. ----
  ! Change a slot here, or assign these variables in extras_controls before
  ! calling trampedach_mesa_setup, if your work directory already uses it.
  !   x_ctrl(trampedach_mesa_alpha_slot): the factor on the calibrated alpha,
  !     hydro_Ttau's x_ctrl(1) (0, MESA's default, means 1).
  !   x_integer_ctrl(trampedach_mesa_mode_slot): the mode, one of the three
  !     below (0, MESA's default, is the photosphere).
  integer, save :: trampedach_mesa_alpha_slot = 1
  integer, save :: trampedach_mesa_mode_slot = 1

  ! The modes of x_integer_ctrl(trampedach_mesa_mode_slot).
  integer, parameter :: trampedach_mesa_photosphere = 0  ! P = tau g/kappa + a T(0)^4/3, cell 1's kappa
  integer, parameter :: trampedach_mesa_atmosphere = 1   ! integrated with MESA's EOS and opacity
  integer, parameter :: trampedach_mesa_hydro_ttau = 2   ! hydro_Ttau's boundary, as hydro_Ttau computes it

  ! What one step uses, per star: read once per step by trampedach_mesa_update.
  type :: trampedach_mesa_point
    logical :: set = .false.
    real(dp) :: teff = 0, logg = 0  ! K, log10(g / cm s^-2)
    real(dp) :: alpha = 0           ! calibrated alpha times the factor
    real(dp) :: tau_base = 0        ! Rosseland optical depth where T = Teff
    integer :: outside = 0          ! 1: the point is outside the simulations' grid
    real(dp) :: log_tau_guess = -0.3_dp  ! mode 2: the last root, the next one's guess
  end type trampedach_mesa_point
  type(trampedach_mesa_point), save :: trampedach_mesa_state(max_star_handles)

  ! What the opacity routine of the integrated boundary needs: the star.
  type :: trampedach_mesa_kap_data
    integer :: id
  end type trampedach_mesa_kap_data
