! trampedach in MESA: a work directory's run_star_extras.f90 that uses the
! drop-in trampedach_mesa/ as any user's would (docs/mesa.md). The lines
! marked "trampedach" are all that the drop-in asks of a run_star_extras;
! the rest is an ordinary MESA 26.4.1 run_star_extras.
!
! Controls (inlist_project): x_ctrl(1), the factor on the calibrated
! alpha (hydro_Ttau's); x_integer_ctrl(1), the mode: 0 the photosphere,
! 1 the integrated atmosphere, 2 hydro_Ttau's boundary as hydro_Ttau
! computes it. The slots are set in trampedach_mesa_def.inc.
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
  end subroutine extras_controls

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

  ! After each converged step: the point of the next one.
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
