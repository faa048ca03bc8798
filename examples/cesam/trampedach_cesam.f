c  trampedach_cesam.f: the T(tau) law 'trampedach' for CESAM2k, answered
c  by the trampedach library (Trampedach et al. 2014, MNRAS 442, 805 and
c  445, 4366). A file of this project, not of CESAM: build.sh INCLUDEs it
c  into a copy of CESAM's module mod_atm beside CESAM's own laws (hopf.f,
c  edding.f, roger.f, ...), and adds the CASE that calls it to a copy of
c  tdetau.f; NOM_TDETAU = 'trampedach' in NL_ATM selects it.
c
c  SUBROUTINE trampedach has the interface of CESAM's laws (roger.f):
c  at (tau, teff, grav) it returns T, dT/dtau, dT/dTeff, dT/dg (g in
c  cgs, not log g), the external density ro_ext and its partials, and
c  f_tau = tau + q(tau), df_tau = 1 + dq/dtau, d2f_tau = d2q/dtau2, with
c  q, q', q'' from HOPF_Q2 and T and its partials from T_OF_TAU_D at
c  (Teff, log10 g): exact, q depending on Teff and g for the grid. It
c  sets mod_atm's rad = .TRUE. (CESAM then multiplies the radiative
c  gradient of the atmosphere by df_tau, in convective layers too) and
c  tau_min = 1e-4 (the top of the atmosphere; the q(tau) table spans
c  log10 tau = -4.5 to 2). ro_ext = 3.55e-9 g/cm3 with zero partials,
c  as CESAM's hopf and edding. CESAM's lim_atm puts R and Teff at the
c  law's own tau* where T(tau*) = Teff, i.e. at the relation's tau_eff
c  (TAU_OF_T at T = Teff, 2/3 for eddington), with nothing to change.
c
c  Environment (read at the first call):
c  TRAMPEDACH_TTAU          the library's relation (default grid);
c                           eddington gives CESAM's edding law.
c  TRAMPEDACH_CESAM_ALPHA=f mod_donnees' alpha = f x ALPHA_INTERP(Teff,
c                           log g) at every call of the law in the
c                           solution of an atmosphere (so the model's
c                           alpha follows its Teff and g through CESAM's
c                           iterations); unset: the namelist's ALPHA.
c                           Not a positive number: the run stops.
c  TRAMPEDACH_CESAM_LOG=path  one line per model: model number, age
c                           (Myr), Teff, log g, alpha of the last call
c                           before CESAM accepted the model, tau_eff =
c                           TAU_OF_T there, and the largest IERR of the
c                           model's calls; written at the first call
c                           after CESAM numbers the model.
c  Calls that are not part of an atmosphere's solution set no alpha and
c  no log: CESAM's dummy call tdetau(1, 6000, 5e4) at a restart, and the
c  calls cesam.f makes after listing a model, at every atmosphere point
c  with that point's own gravity (recognised by tau = tau(k) and grav =
c  G M m_atm(k)/r_atm(k)**2 of mod_atm's arrays; the dummy argument is
c  tau1 so that the array tau stays visible). A tau that is not a
c  positive number is answered at tau_min, said once: eq_atm.f calls
c  the law at its outer limit (lim_ro) with its local tau undefined and
c  uses only ro_ext there.
c
c  IERR = 1 (outside the grid of simulations: q and alpha of the nearest
c  boundary point) is said once per run on the screen and CESAM's .lis
c  (unit 2); IERR < 0 stops the run (STOP 2) with the library's message
c  (TTAU_ERRMSG) on units 0, 6 and 2. Once per run, a note when the
c  model's [M/H] = log10((Z0/X0)/(Z/X)grid) differs from the grid's
c  (Paper I's mixture: [Fe/H] = 0, Z = 0.0180, X = 0.7370) by more than
c  0.3 dex; Z0 and X0 are mod_donnees' initial ones, the surface's
c  without diffusion.
c
      SUBROUTINE trampedach(tau1,teff,grav,t,dtsdtau,dtsdteff,dtsdg,
     1 ro_ext,dro_grav,dro_teff,f_tau,df_tau,d2f_tau)
c
      USE mod_donnees, ONLY : alpha, gmsol, rsol, tau_max, x0, z0
      USE mod_kind
      USE mod_variables, ONLY : age, model_num
c
      IMPLICIT NONE
c
      REAL (kind=dp), INTENT(in) :: tau1, teff, grav
      REAL (kind=dp), INTENT(out) :: t, dtsdtau, dtsdteff, dtsdg,
     1 ro_ext, dro_grav, dro_teff, f_tau, df_tau, d2f_tau
c
      REAL (kind=dp), PARAMETER :: ro_ext0=3.55d-9, tau_top=1.d-4,
     1 zsx_grid=0.0180d0/0.7370d0, mh_lim=0.3d0
      REAL (kind=dp), SAVE :: falpha=0.d0, teff_a=-1.d0, grav_a=-1.d0,
     1 alpha_a=0.d0, rec_teff=0.d0, rec_logg=0.d0, rec_alpha=0.d0
      REAL (kind=dp) :: logg, q, dq, d2q, dtdlogg, gk, taul
      INTEGER, SAVE :: iulog=0, model_rec=-HUGE(1), ierr_a=0,
     1 ierr_rec=0, kout=0
      INTEGER :: ierr, ierr2, k
      LOGICAL, SAVE :: init=.TRUE., said_out=.FALSE., said_tau=.FALSE.,
     1 have_rec=.FALSE.
      CHARACTER (len=64), SAVE :: rel='grid'
      CHARACTER (len=80) :: line
c
      IF(init)CALL init_law
c
      IF(.NOT.(grav > 0.d0 .AND. grav <= HUGE(grav)))THEN
       WRITE(line,'(a,es10.3,a)')'trampedach (CESAM law): grav =',grav,
     1  ' is not a positive gravity'
       CALL say_all(TRIM(line),.TRUE.)
       STOP 2
      ENDIF
      logg=LOG10(grav)
c CESAM's eq_atm calls the law at its outer limit (lim_ro) with its
c local tau undefined, and uses only ro_ext and its partials there.
      taul=tau1
      IF(.NOT.(tau1 > 0.d0 .AND. tau1 <= HUGE(tau1)))THEN
       taul=tau_min
       IF(.NOT.said_tau)THEN
        said_tau=.TRUE.
        WRITE(line,'(a,es10.3,a)')'trampedach: called with tau =',tau1,
     1   ': answered at tau_min (said once)'
        CALL say_all(TRIM(line),.FALSE.)
       ENDIF
      ENDIF
      CALL HOPF_Q2(teff,logg,taul,q,dq,d2q,ierr)
      IF(ierr < 0)CALL stop_law('HOPF_Q2',ierr)
      CALL T_OF_TAU_D(teff,logg,taul,t,dtsdtau,dtsdteff,dtdlogg,ierr2)
      IF(ierr2 < 0)CALL stop_law('T_OF_TAU_D',ierr2)
      ierr=MAX(ierr,ierr2)
      f_tau=taul+q ; df_tau=1.d0+dq ; d2f_tau=d2q
      dtsdg=dtdlogg/(grav*LOG(10.d0))
      ro_ext=ro_ext0 ; dro_grav=0.d0 ; dro_teff=0.d0
c
c CESAM's dummy call at a restart (lim_atm), and cesam.f's listing of
c an atmosphere, point by point with each point's gravity: no alpha.
      IF(tau1 == 1.d0 .AND. teff == 6.d3 .AND. grav == 5.d4)RETURN
      IF(ALLOCATED(m_atm) .AND. ALLOCATED(r_atm) .AND.
     1 ALLOCATED(tau))THEN
       k=kout+1
       IF(k > SIZE(tau))k=1
       IF(tau1 /= tau(k))k=1
       IF(tau1 == tau(k) .AND. r_atm(k) > 0.d0)THEN
        gk=gmsol/rsol**2*m_atm(k)/r_atm(k)**2
        IF(ABS(grav-gk) <= 1.d-12*grav)THEN
         kout=k ; RETURN
        ENDIF
       ENDIF
       kout=0
      ENDIF
c
      IF(ierr == 1)CALL say_outside(teff,logg)
c
c A model accepted since the last call: its line in the log.
      IF(model_num /= model_rec)THEN
       IF(have_rec .AND. iulog /= 0)CALL write_log
       model_rec=model_num ; ierr_rec=0
      ENDIF
c
      IF(falpha > 0.d0)THEN
       IF(teff /= teff_a .OR. grav /= grav_a)THEN
        CALL ALPHA_INTERP(teff,logg,alpha_a,ierr_a)
        IF(ierr_a < 0)CALL stop_law('ALPHA_INTERP',ierr_a)
        IF(ierr_a == 1)CALL say_outside(teff,logg)
        teff_a=teff ; grav_a=grav
       ENDIF
       alpha=falpha*alpha_a ; ierr=MAX(ierr,ierr_a)
      ENDIF
      rec_teff=teff ; rec_logg=logg ; rec_alpha=alpha
      ierr_rec=MAX(ierr_rec,ierr) ; have_rec=.TRUE.
c
      RETURN
c
      CONTAINS
c
c Once per run: the switches, rad and tau_min, the notes, the log.
      SUBROUTINE init_law
      CHARACTER (len=256) :: env
      CHARACTER (len=80) :: amsg
      REAL (kind=dp) :: mh
      INTEGER :: n, ios
      init=.FALSE.
      rad=.TRUE. ; tau_min=tau_top
      CALL GET_ENVIRONMENT_VARIABLE('TRAMPEDACH_TTAU',env,n)
      IF(n > 0)rel=env(1:MIN(n,64))
      CALL GET_ENVIRONMENT_VARIABLE('TRAMPEDACH_CESAM_ALPHA',env,n)
      IF(n > 0)THEN
       READ(env(1:n),*,IOSTAT=ios)falpha
       IF(ios /= 0 .OR. .NOT.(falpha > 0.d0) .OR.
     1  falpha > HUGE(falpha))THEN
        CALL say_all('trampedach: TRAMPEDACH_CESAM_ALPHA must be a '
     1   //'positive number, not '//env(1:n),.TRUE.)
        STOP 2
       ENDIF
       WRITE(amsg,'(a,f11.8,a)')'alpha =',falpha,
     1  ' x ALPHA_INTERP(Teff, log g) per atmosphere'
      ELSE
       falpha=0.d0
       WRITE(amsg,'(a,f8.5)')'alpha: the namelist''s ALPHA =',alpha
      ENDIF
      CALL GET_ENVIRONMENT_VARIABLE('TRAMPEDACH_CESAM_LOG',env,n)
      IF(n > 0)THEN
       OPEN(NEWUNIT=iulog,FILE=env(1:n),STATUS='REPLACE',
     1  ACTION='WRITE',IOSTAT=ios)
       IF(ios /= 0)THEN
        CALL say_all('trampedach: cannot open TRAMPEDACH_CESAM_LOG = '
     1   //env(1:n),.TRUE.)
        STOP 2
       ENDIF
       WRITE(iulog,'(3a)')'# trampedach in CESAM2k: one line per ',
     1  'model; T(tau) relation ',TRIM(rel)
       WRITE(iulog,'(2a)')'# ',TRIM(amsg)
       WRITE(iulog,'(2a)')'#  model        age_Myr        Teff_K',
     1  '       log_g        alpha      tau_eff IERR'
      ENDIF
      WRITE(env,'(3a,es10.3,a,es10.3)')'trampedach: T(tau,teff,grav) ',
     1 TRIM(rel),' of the library, purely radiative, tau_min=',tau_min,
     2 ', ro_ext=',ro_ext0
      CALL say_all(TRIM(env),.FALSE.)
      CALL say_all('trampedach: '//TRIM(amsg),.FALSE.)
      IF(tau_max < 0.8d0)THEN
       WRITE(env,'(a,es10.3,a)')'trampedach: tau_max=',tau_max,
     1  ' < 0.8 raised to 0.8, as CESAM''s edding does'
       CALL say_all(TRIM(env),.FALSE.)
       tau_max=0.8d0
      ENDIF
      IF(x0 > 0.d0 .AND. z0 > 0.d0)THEN
       mh=LOG10(z0/x0/zsx_grid)
       IF(ABS(mh) > mh_lim)THEN
        WRITE(env,'(a,f6.3,a,es10.3,a,es10.3,a)')'trampedach: [M/H] =',
     1   mh,' (Z0 =',z0,', X0 =',x0,') is more than 0.3 dex from'
        CALL say_all(TRIM(env),.FALSE.)
        CALL say_all('  the grid''s ([Fe/H] = 0, Z = 0.0180, X = 0.7370'
     1   //'): q(tau) and alpha are of solar-metallicity simulations',
     2   .FALSE.)
       ENDIF
      ELSE IF(x0 > 0.d0 .AND. z0 <= 0.d0)THEN
       CALL say_all('trampedach: Z0 = 0: more than 0.3 dex from the gri'
     1  //'d''s [Fe/H] = 0; q(tau) and alpha are of solar-metallicity'
     2  //' simulations',.FALSE.)
      ENDIF
      END SUBROUTINE init_law
c
c The line of the model just accepted: model, age, Teff, log g, alpha
c and IERR of the last call of its solution, tau_eff there.
      SUBROUTINE write_log
      REAL (kind=dp) :: taueff
      INTEGER :: ie
      CALL TAU_OF_T(rec_teff,rec_logg,rec_teff,taueff,ie)
      IF(ie < 0)CALL stop_law('TAU_OF_T',ie)
      WRITE(iulog,10)model_num,age,rec_teff,rec_logg,rec_alpha,taueff,
     1 MAX(ierr_rec,ie)
10    FORMAT(i8,es17.9,f14.6,f12.8,f13.9,f13.9,i4)
      FLUSH(iulog)
      END SUBROUTINE write_log
c
      SUBROUTINE say_outside(te,lg)
      REAL (kind=dp), INTENT(in) :: te, lg
      CHARACTER (len=200) :: line
      IF(said_out)RETURN
      said_out=.TRUE.
      WRITE(line,'(a,f9.1,a,f7.3,2a)')'trampedach: Teff =',te,
     1 ' K, log g =',lg,' is outside the grid of simulations: q(tau) ',
     2 'and alpha are its nearest boundary point''s (said once)'
      CALL say_all(TRIM(line),.FALSE.)
      END SUBROUTINE say_outside
c
      SUBROUTINE stop_law(what,ie)
      CHARACTER (len=*), INTENT(in) :: what
      INTEGER, INTENT(in) :: ie
      CHARACTER (len=300) :: msg
      CHARACTER (len=400) :: line
      CALL TTAU_ERRMSG(msg)
      WRITE(line,'(3a,i3,2a)')'trampedach (CESAM law): ',what,
     1 ' IERR =',ie,': ',TRIM(msg)
      CALL say_all(TRIM(line),.TRUE.)
      IF(iulog /= 0)FLUSH(iulog)
      STOP 2
      END SUBROUTINE stop_law
c
c A line on the screen, on CESAM's listing (unit 2) if it is open, and
c with err on unit 0.
      SUBROUTINE say_all(line,err)
      CHARACTER (len=*), INTENT(in) :: line
      LOGICAL, INTENT(in) :: err
      LOGICAL :: lis
      WRITE(*,'(a)')line
      INQUIRE(UNIT=2,OPENED=lis)
      IF(lis)WRITE(2,'(a)')line
      IF(err)WRITE(0,'(a)')line
      END SUBROUTINE say_all
c
      END SUBROUTINE trampedach
