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
    real(dp) :: from(3) = 0         ! what the last update read: s% Teff, s% photosphere_logg, the factor
    logical :: metal_said = .false. ! the note on the surface [M/H] was printed (once per run)
  end type trampedach_mesa_point
  type(trampedach_mesa_point), save :: trampedach_mesa_state(max_star_handles)

  ! Mode 2: hydro_Ttau's numbers bit for bit. They are not the library's
  ! (its interpolation rounds otherwise, and hydro_Ttau's depends on where
  ! its previous call left it), so this mode computes them as hydro_Ttau
  ! does, from the same table: TtauFeH0.dat as installed with the library
  ! (TRAMPEDACH_MESA_DATA, set by the work directory's makefile) or the file
  ! TRAMPEDACH_DATA names. Its nodes sorted by Teff, as hydro_Ttau sorts them:
  ! u = log10 Teff, v = log10 g, alpha, and q at each tabulated log10 tau.
  integer, parameter :: trampedach_mesa_nsim = 37, trampedach_mesa_ntau = 82
  type :: trampedach_mesa_table
    logical :: loaded = .false.
    real(dp) :: u(trampedach_mesa_nsim) = 0, v(trampedach_mesa_nsim) = 0, alpha(trampedach_mesa_nsim) = 0
    real(dp) :: logtau(trampedach_mesa_ntau) = 0, q(trampedach_mesa_nsim, trampedach_mesa_ntau) = 0
  end type trampedach_mesa_table
  type(trampedach_mesa_table), save :: trampedach_mesa_tab

  ! The triangles hydro_Ttau interpolates on (TRMESH of Renka's ACM 624 in
  ! the plane (8 (log10 Teff - 3), log g) with its 11 node shifts, as its
  ! init builds them from TtauFeH0.dat), as the adjacency lists its walk
  ! reads: the neighbours of node i, counter-clockwise in that plane, are
  ! trampedach_mesa_adj(trampedach_mesa_adj_end(i-1)+1 : trampedach_mesa_adj_end(i)),
  ! a 0 last for a node of the boundary. Node i is the file's column
  ! trampedach_mesa_column(i) (the nodes sorted by Teff). Read off hydro_Ttau's
  ! own lists (docs/mesa.md); the triangles are tests/data/routine_mesh.txt's.
  integer, parameter :: trampedach_mesa_column(trampedach_mesa_nsim) = [ &
       28, 32, 11, 6, 33, 36, 27, 37, 18, 15, 29, 13, 3, 17, 34, 31, 23, 21, 35, &
       19, 12, 30, 24, 10, 9, 7, 2, 22, 8, 14, 4, 16, 26, 20, 1, 25, 5]
  integer, parameter :: trampedach_mesa_adj_end(0:trampedach_mesa_nsim) = [0, &
       5, 10, 15, 20, 27, 32, 39, 44, 50, 55, 60, 66, 71, 77, 84, 90, 96, 102, 107, &
       113, 117, 121, 128, 134, 139, 147, 151, 157, 164, 169, 175, 180, 186, 190, 195, 200, 204]
  integer, parameter :: trampedach_mesa_adj(204) = [ &
       2, 5, 6, 7, 0,   4, 3, 5, 1, 0,   2, 4, 9, 12, 5,   11, 9, 3, 2, 0, &
       6, 1, 2, 3, 12, 10, 8,   1, 5, 8, 13, 7,   1, 6, 13, 18, 24, 28, 0, &
       6, 5, 10, 17, 13,   3, 4, 11, 16, 20, 12,   17, 8, 5, 12, 15, &
       14, 16, 9, 4, 0,   10, 5, 3, 9, 20, 15,   7, 6, 8, 17, 18, &
       35, 30, 25, 16, 11, 0,   10, 12, 20, 26, 23, 19, 17,   20, 9, 11, 14, 25, 22, &
       13, 8, 10, 15, 19, 18,   24, 7, 13, 17, 19, 21,   18, 17, 15, 23, 21, &
       12, 9, 16, 22, 26, 15,   18, 19, 23, 24,   20, 16, 25, 26, &
       21, 19, 15, 26, 29, 27, 24,   7, 18, 21, 23, 27, 28,   26, 22, 16, 14, 30, &
       23, 15, 20, 22, 25, 30, 31, 29,   24, 23, 29, 28,   7, 24, 27, 29, 32, 0, &
       31, 33, 32, 28, 27, 23, 26,   31, 26, 25, 14, 35,   29, 26, 30, 35, 36, 33, &
       28, 29, 33, 34, 0,   32, 29, 31, 36, 37, 34,   32, 33, 37, 0, &
       36, 31, 30, 14, 0,   37, 33, 31, 35, 0,   34, 33, 36, 0]

  ! Mode 2, per star: the node its walk starts from (the last call's), the
  ! last root (the next one's guess), and q(tau) as MESA's interp_pm makes
  ! it from the 82 tabulated depths (interp_1d_lib's layout, 4 per depth).
  type :: trampedach_mesa_routine
    integer :: ist = 1
    real(dp) :: log_tau_guess = -0.3_dp
    real(dp) :: f1(4 * trampedach_mesa_ntau) = 0
  end type trampedach_mesa_routine
  type(trampedach_mesa_routine), target, save :: trampedach_mesa_walk(max_star_handles)

  ! The photo hooks in place before trampedach_mesa_setup (MESA's defaults,
  ! or a work directory's own, set before it), per star: the drop-in's own
  ! call them first, then write or read its record.
  type :: trampedach_mesa_photo_chain
    procedure(other_photo_write_interface), pointer, nopass :: write => null()
    procedure(other_photo_read_interface), pointer, nopass :: read => null()
  end type trampedach_mesa_photo_chain
  type(trampedach_mesa_photo_chain), save :: trampedach_mesa_photo(max_star_handles)
  character(len=16), parameter :: trampedach_mesa_photo_tag = 'trampedach_mesa1'

  ! The library's radiation density constant a = 4 sigma / c (trampedach.h's
  ! RADIATION_A), in which its integrated atmosphere's P(0) = a T(0)^4 / 3 is.
  real(dp), parameter :: trampedach_mesa_arad = 4 * 5.670374419d-5 / 2.99792458d10

  ! What the opacity routine of the integrated boundary needs: the star.
  type :: trampedach_mesa_kap_data
    integer :: id
  end type trampedach_mesa_kap_data
