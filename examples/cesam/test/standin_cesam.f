c  Stand-ins, written for this test, for what trampedach_cesam.f uses of
c  CESAM2k: the modules mod_kind (dp), mod_donnees (alpha, the solar
c  constants of ctes_94, tau_max, X0, Z0), mod_variables (age in Myr,
c  model_num) and mod_atm, whose module variables rad and tau_min the
c  laws set and whose arrays tau, m_atm, r_atm cesam.f's listing reads.
c  The law is INCLUDEd into this mod_atm as build.sh INCLUDEs it into
c  CESAM's; rad, tau_min and the law are public here for the test
c  (CESAM's mod_atm keeps them private and calls the law from tdetau).
      MODULE mod_kind
      INTEGER, PARAMETER, PUBLIC :: dp=KIND(1.d0), sp=KIND(1.)
      END MODULE mod_kind
c
      MODULE mod_donnees
      USE mod_kind
      IMPLICIT NONE
      REAL (kind=dp), SAVE, PUBLIC :: alpha=1.8d0,
     1 gmsol=1.32712438d26, rsol=6.9599d10, tau_max=20.d0,
     2 x0=0.7d0, z0=0.02d0
      END MODULE mod_donnees
c
      MODULE mod_variables
      USE mod_kind
      IMPLICIT NONE
      REAL (kind=dp), SAVE, PUBLIC :: age=0.d0
      INTEGER, SAVE, PUBLIC :: model_num=-1
      END MODULE mod_variables
c
      MODULE mod_atm
      USE mod_kind
      IMPLICIT NONE
      REAL (kind=dp), SAVE, PUBLIC, ALLOCATABLE, DIMENSION(:) :: m_atm,
     1 r_atm, tau
      REAL (kind=dp), SAVE, PUBLIC :: tau_min=-1.d0
      LOGICAL, SAVE, PUBLIC :: rad=.FALSE.
      PUBLIC :: trampedach
      CONTAINS
      INCLUDE 'trampedach_cesam.f'
      END MODULE mod_atm
