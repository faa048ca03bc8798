! Wraps MESA-contrib's hooks/hydro_Ttau in a module, as a user's
! run_star_extras does, for hydro_ref.f90. Needs hydro_Ttau/ (not in this
! repository) on the include path: see hydro_ttau_compat.txt's header.
module hydro_mod
  use const_def
  use math_lib
  use star_def
  implicit none
  include 'hydro_Ttau/hydro_Ttau_def.inc'
contains
  include 'hydro_Ttau/624.dek'
  include 'hydro_Ttau/hydro_Ttau_proc.inc'
end module hydro_mod
