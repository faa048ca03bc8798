! Stand-in of MESA 26.4.1's astero_def (astero/public/astero_def.f90) for
! the astero example's run_star_extras: the names it uses, with the
! interfaces of 26.4.1's star_astero_procs. Nothing here is MESA code.
module astero_def
  use const_def, only: dp, strlen
  implicit none
  real(dp), save :: Y_frac_he3 = 1d-4, Z_div_X_solar = 0.0245d0

  abstract interface
    subroutine set_constraint_value_interface(id, name, val, ierr)
      import :: dp, strlen
      integer, intent(in) :: id
      character(len=strlen), intent(in) :: name
      real(dp), intent(out) :: val
      integer, intent(out) :: ierr
    end subroutine set_constraint_value_interface
    subroutine set_param_interface(id, name, val, ierr)
      import :: dp, strlen
      integer, intent(in) :: id
      character(len=strlen), intent(in) :: name
      real(dp), intent(in) :: val
      integer, intent(out) :: ierr
    end subroutine set_param_interface
    subroutine id_ierr_interface(id, ierr)
      integer, intent(in) :: id
      integer, intent(out) :: ierr
    end subroutine id_ierr_interface
    subroutine extras_startup_interface(id, restart, ierr)
      integer, intent(in) :: id
      logical, intent(in) :: restart
      integer, intent(out) :: ierr
    end subroutine extras_startup_interface
    integer function id_function_interface(id)
      integer, intent(in) :: id
    end function id_function_interface
    subroutine data_for_extra_history_columns_interface(id, n, names, vals, ierr)
      import :: dp
      integer, intent(in) :: id, n
      character(len=80) :: names(n)
      real(dp) :: vals(n)
      integer, intent(out) :: ierr
    end subroutine data_for_extra_history_columns_interface
    subroutine data_for_extra_profile_columns_interface(id, n, nz, names, vals, ierr)
      import :: dp
      integer, intent(in) :: id, n, nz
      character(len=80) :: names(n)
      real(dp) :: vals(nz, n)
      integer, intent(out) :: ierr
    end subroutine data_for_extra_profile_columns_interface
  end interface

  type astero_procs
    procedure(set_constraint_value_interface), pointer, nopass :: set_constraint_value => null()
    procedure(set_param_interface), pointer, nopass :: set_param => null()
    procedure(extras_startup_interface), pointer, nopass :: extras_startup => null()
    procedure(id_ierr_interface), pointer, nopass :: extras_controls => null()
    procedure(id_function_interface), pointer, nopass :: extras_check_model => null()
    procedure(id_function_interface), pointer, nopass :: extras_finish_step => null()
    procedure(id_ierr_interface), pointer, nopass :: extras_after_evolve => null()
    procedure(id_function_interface), pointer, nopass :: how_many_extra_history_columns => null()
    procedure(data_for_extra_history_columns_interface), pointer, nopass :: data_for_extra_history_columns => null()
    procedure(id_function_interface), pointer, nopass :: how_many_extra_profile_columns => null()
    procedure(data_for_extra_profile_columns_interface), pointer, nopass :: data_for_extra_profile_columns => null()
  end type astero_procs
  type(astero_procs), target, save :: star_astero_procs
end module astero_def
