! trampedach in MESA's astero module: the solar calibration of the factor
! on the calibrated alpha (x_ctrl(1)), as MESA-contrib hydro_Ttau's
! astero_example does it, through the drop-in ../trampedach_mesa/. Written
! for MESA release 26.4.1's astero interface (set_param by name,
! set_constraint_value, star_astero_procs). The lines marked "trampedach"
! are the drop-in's; the rest is this search's own.
!
! Search parameters (inlist_astero_search_controls): 'initial_Y',
! 'initial_FeH' and 'alpha_factor', the last the drop-in's factor on alpha.
! Constraints: 'log_L', 'log_R' (history columns) and 'M_H'.
module run_star_extras
  use star_lib
  use star_def
  use const_def
  implicit none

  include 'trampedach_mesa/trampedach_mesa_def.inc'   ! trampedach

contains

  include 'trampedach_mesa/trampedach_mesa_proc.inc'  ! trampedach

  subroutine extras_controls(id, ierr)
    integer, intent(in) :: id
    integer, intent(out) :: ierr
    type(star_info), pointer :: s
    call star_ptr(id, s, ierr)
    if (ierr /= 0) return
    s% extras_startup => extras_startup
    s% extras_start_step => extras_start_step
    s% extras_check_model => extras_check_model
    s% extras_finish_step => extras_finish_step
    s% extras_after_evolve => extras_after_evolve
    s% how_many_extra_history_columns => how_many_extra_history_columns
    s% data_for_extra_history_columns => data_for_extra_history_columns
    s% how_many_extra_profile_columns => how_many_extra_profile_columns
    s% data_for_extra_profile_columns => data_for_extra_profile_columns
    call trampedach_mesa_setup(id, ierr)                 ! trampedach
    if (ierr /= 0) return
    call set_astero_procs()
  end subroutine extras_controls

  ! astero calls these routines of ours from its own (it does not replace
  ! extras_start_step, so the drop-in's update there stays).
  subroutine set_astero_procs()
    use astero_def, only: star_astero_procs
    star_astero_procs% set_constraint_value => set_constraint_value
    star_astero_procs% set_param => set_param
    star_astero_procs% extras_startup => extras_startup
    star_astero_procs% extras_controls => extras_controls
    star_astero_procs% extras_check_model => extras_check_model
    star_astero_procs% extras_finish_step => extras_finish_step
    star_astero_procs% extras_after_evolve => extras_after_evolve
    star_astero_procs% how_many_extra_history_columns => how_many_extra_history_columns
    star_astero_procs% data_for_extra_history_columns => data_for_extra_history_columns
    star_astero_procs% how_many_extra_profile_columns => how_many_extra_profile_columns
    star_astero_procs% data_for_extra_profile_columns => data_for_extra_profile_columns
  end subroutine set_astero_procs

  ! A search parameter's new value, before the run that tries it.
  subroutine set_param(id, name, val, ierr)
    use astero_def, only: Y_frac_he3, Z_div_X_solar
    integer, intent(in) :: id
    character(len=strlen), intent(in) :: name
    real(dp), intent(in) :: val
    integer, intent(out) :: ierr
    type(star_info), pointer :: s
    real(dp) :: y, z_div_x
    call star_ptr(id, s, ierr)
    if (ierr /= 0) return
    select case (name)
    case ('alpha_factor')
      s% x_ctrl(trampedach_mesa_alpha_slot) = val       ! trampedach
    case ('initial_Y')
      s% job% initial_he3 = Y_frac_he3 * val
      s% job% initial_he4 = val - s% job% initial_he3
      s% job% set_uniform_initial_composition = .true.
    case ('initial_FeH')
      ! X from Y (set first: param_name(1)) and Z/X = (Z/X)_sun 10^[Fe/H].
      y = s% job% initial_he3 + s% job% initial_he4
      z_div_x = Z_div_X_solar * 10**val
      s% job% initial_h1 = (1 - y) / (1 + z_div_x)
      s% job% initial_h2 = 0
      s% job% set_uniform_initial_composition = .true.
    case default
      ierr = -1
      write (*, '(a)') 'set_param: no parameter '//trim(name)
    end select
  end subroutine set_param

  ! A constraint's value in the current model.
  subroutine set_constraint_value(id, name, val, ierr)
    use astero_def, only: Z_div_X_solar
    integer, intent(in) :: id
    character(len=strlen), intent(in) :: name
    real(dp), intent(out) :: val
    integer, intent(out) :: ierr
    type(star_info), pointer :: s
    real(dp) :: x, z
    call star_ptr(id, s, ierr)
    if (ierr /= 0) return
    select case (name)
    case ('M_H')
      x = max(s% surface_h1, 1d-10)
      z = max(1d-99, 1 - x - s% surface_he3 - s% surface_he4)
      val = log10(z / x / Z_div_X_solar)
    case default
      val = star_get_history_output(s, name, ierr)
    end select
  end subroutine set_constraint_value

  subroutine extras_startup(id, restart, ierr)
    integer, intent(in) :: id
    logical, intent(in) :: restart
    integer, intent(out) :: ierr
    ierr = 0
  end subroutine extras_startup

  integer function extras_start_step(id)
    integer, intent(in) :: id
    integer :: ierr
    extras_start_step = keep_going
    call trampedach_mesa_update(id, ierr)                ! trampedach
    if (ierr /= 0) extras_start_step = terminate         ! trampedach
  end function extras_start_step

  integer function extras_check_model(id)
    integer, intent(in) :: id
    integer :: ierr
    type(star_info), pointer :: s
    extras_check_model = keep_going
    call trampedach_mesa_update(id, ierr)                ! trampedach
    if (ierr /= 0) extras_check_model = terminate        ! trampedach
    if (extras_check_model == terminate) then
      call star_ptr(id, s, ierr)
      if (ierr == 0) s% termination_code = t_extras_check_model
    end if
  end function extras_check_model

  integer function extras_finish_step(id)
    integer, intent(in) :: id
    extras_finish_step = keep_going
  end function extras_finish_step

  subroutine extras_after_evolve(id, ierr)
    integer, intent(in) :: id
    integer, intent(out) :: ierr
    ierr = 0
  end subroutine extras_after_evolve

  integer function how_many_extra_history_columns(id)
    integer, intent(in) :: id
    how_many_extra_history_columns = trampedach_mesa_how_many_history(id)  ! trampedach
  end function how_many_extra_history_columns

  subroutine data_for_extra_history_columns(id, n, names, vals, ierr)
    integer, intent(in) :: id, n
    character(len=maxlen_history_column_name) :: names(n)
    real(dp) :: vals(n)
    integer, intent(out) :: ierr
    call trampedach_mesa_history(id, names, vals, ierr)  ! trampedach
  end subroutine data_for_extra_history_columns

  integer function how_many_extra_profile_columns(id)
    integer, intent(in) :: id
    how_many_extra_profile_columns = 0
  end function how_many_extra_profile_columns

  subroutine data_for_extra_profile_columns(id, n, nz, names, vals, ierr)
    integer, intent(in) :: id, n, nz
    character(len=maxlen_profile_column_name) :: names(n)
    real(dp) :: vals(nz, n)
    integer, intent(out) :: ierr
    ierr = 0
  end subroutine data_for_extra_profile_columns

end module run_star_extras
