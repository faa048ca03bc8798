c  trampedach_yrec.f: YREC's outer boundary condition and mixing
c  length from trampedach, at YREC's own interfaces. Linked ahead of YREC's
c  objects (examples/yrec/build.sh); no YREC routine is edited.
c
c  YREC's table-atmosphere route (KTTAU = 3): ENVINT skips its own T(tau)
c  integration, calls SURFP(TEFFL, GL, LPRT) for P at T = Teff in
c  COMMON/ATMPRT/TAU,AP,AT,AD,AO,AFXION(3) (log10 cgs), and starts the
c  envelope integration there (P = AP, T = AT, R = the envelope's R).
c  The routines here:
c
c  ENVINT  YREC's name, the same 22 arguments. Sets KTTAU = 3 (COMMON/
c          ATMOS) for the duration of the call, whatever KTTAU the
c          namelist names, keeps X, Z and FPL for SURFP, and calls
c          YREC's own ENVINT, renamed YREC_ENVINT by build.sh (objcopy),
c          then puts KTTAU back. Every envelope YREC integrates (SURFBC's
c          three per triangle, STARIN's, the output routines') goes
c          through it.
c  SURFP   YREC's name and interface: the photosphere where T = Teff,
c          tau_eff = TAU_OF_T(Teff, log g, Teff) (2/3 for eddington),
c          P there from TTAU_ATMOSPHERE_P (ln P alone, no partials) with
c          YREC's own equation of state (EQSTAT, or MEQOS when LMHD) and
c          opacity (GETOPAC) behind the callback TRYKAP, one call of each
c          per evaluation; AD, AO, AFXION from them at that point. With
c          TRAMPEDACH_YREC_ALPHA = f, CMIXL (COMMON/CONST3, which TPGRAD
c          reads at every call) = f * ALPHA_INTERP(Teff, log g) of this
c          envelope. One log line per call with TRAMPEDACH_YREC_LOG.
c  WRTOUT  YREC's name, the same 43 arguments: notes the model number
c          and calls YREC's WRTOUT (renamed YREC_WRTOUT), for the log.
c  TRYKAP  the opacity routine TTAU_ATMOSPHERE_P calls: kappa alone
c          (TRYEOS: YREC's equation of state and opacity at one point).
c
c  log g is that of the envelope, GL + log10(FPL) (YREC's QATM uses the
c  same effective gravity; FPL = 1 without rotation). The library's P is
c  the total pressure, as YREC's: its integration starts at the radiation
c  pressure at the top, a T(0)**4/3 (TTAU_SET_ATMOSPHERE's default), as
c  YREC's own atmosphere starts with CA3 T(0)**4.
c
c  The atmosphere's tolerance is TTAU_SET_ATMOSPHERE's TOL = 1e-8 by
c  default: with YREC's equation of state and opacity, ln P to 1.1e-7
c  (median) and 2.1e-6 (worst) over a solar track, within the 2.7e-6 by
c  which YREC's own atmosphere (ATMERR = 1e-9, started at rho = ATMD0)
c  differs from a converged one (docs/yrec.md, Measurements).
c
c  Environment: TRAMPEDACH_TTAU (the relation; default the grid, read by
c  the library), TRAMPEDACH_YREC_ALPHA = f (a positive number; unset:
c  CMIXL untouched), TRAMPEDACH_YREC_TOL = the atmosphere's TOL (1e-14
c  to 1e-2; default 1e-8), TRAMPEDACH_YREC_LOG = path (one line per envelope:
c  model, age/Gyr, Teff, log g, alpha, tau_eff, IERR; '#' comments;
c  model: the number of the last model YREC wrote plus one, 0 before
c  its first).
c  IERR = 1 (outside the grid: the nearest boundary point's q(tau) and
c  alpha) is reported once per run on YREC's output unit IOWR; IERR < 0,
c  or a bad TRAMPEDACH_YREC_ALPHA, stops the run (STOP 2) with the
c  library's message (TTAU_ERRMSG) on unit 0 and on IOWR.
c
      SUBROUTINE ENVINT(B,FPL,FTL,GL,HSTOT,IE,LPRT,LSBC,PLIM,RL,TEFFL,
     *                  X,Z,ESTORE,ISTORE,KATM,KENV,KSAHA,PS,RS,TS,
     *                  LPULPT)
      IMPLICIT REAL*8(A-H,O-Z)
      IMPLICIT LOGICAL*4(L)
      IMPLICIT INTEGER*4(I,J,K,M,N)
      DIMENSION ESTORE(4),PS(3),RS(3),TS(3)
      COMMON/ATMOS/HRAS,KTTAU,KTTAU0,LTTAU
      COMMON/TRYRC1/TXZ(3),TFPL,TFALF,TTOL
      COMMON/TRYRC2/MODELW,IULOG,LTINIT,LTOUT,LTMH
      CALL TRYINI
      TXZ(1) = X
      TXZ(2) = Z
      TFPL = FPL
      KSAVE = KTTAU
      KTTAU = 3
      CALL YREC_ENVINT(B,FPL,FTL,GL,HSTOT,IE,LPRT,LSBC,PLIM,RL,TEFFL,
     *                 X,Z,ESTORE,ISTORE,KATM,KENV,KSAHA,PS,RS,TS,
     *                 LPULPT)
      KTTAU = KSAVE
      END
c
      SUBROUTINE SURFP(TEFFL,GL,LPRT)
      IMPLICIT REAL*8(A-H,O-Z)
      IMPLICIT LOGICAL*4(L)
      COMMON/ATMPRT/TAU,AP,AT,AD,AO,AFXION(3)
      COMMON/CONST1/CLN,CLNI,C4PI,C4PIL,C4PI3L,CC13,CC23,CPI
      COMMON/CONST2/CGAS,CA3,CA3L,CSIG,CSIGL,CGL,CMKH,CMKHN
      COMMON/CONST3/CDELRL,CMIXL,CMIXL2,CMIXL3,CLNDP,CSECYR
      COMMON/LUOUT/ILAST,IDEBUG,ITRACK,ISHORT,IMILNE,IMODPT,ISTOR,IOWR
      COMMON/THEAGE/DAGE
      COMMON/TRYRC1/TXZ(3),TFPL,TFALF,TTOL
      COMMON/TRYRC2/MODELW,IULOG,LTINIT,LTOUT,LTMH
      EXTERNAL TRYKAP
      DIMENSION FXION(3)
      CALL TRYINI
C  The grid is solar metallicity only: said once if this envelope's
C  [M/H] = log10((Z/X)/(0.0180/0.7370)) is more than 0.3 dex from it.
      IF(.NOT.LTMH .AND. TXZ(1).GT.0.0D0 .AND. TXZ(2).GT.0.0D0) THEN
         AMH = LOG10((TXZ(2)/TXZ(1))/(0.0180D0/0.7370D0))
         IF(ABS(AMH).GT.0.3D0) THEN
            LTMH = .TRUE.
            WRITE(IOWR,5) AMH,TXZ(1),TXZ(2)
    5       FORMAT(' trampedach: surface [M/H] =',F6.2,' (X =',F7.4,
     *        ', Z =',F7.4,') differs by more than 0.3 dex from the',
     *        ' grid''s [Fe/H] = 0 (X = 0.7370, Z = 0.0180): q(tau)',
     *        ' and alpha are those of solar metallicity',
     *        ' (reported once)')
         ENDIF
      ENDIF
      TEFF = 10.0D0**TEFFL
      GLA = GL
      IF(TFPL.GT.0.0D0) GLA = GL + LOG10(TFPL)
C  The photosphere: T = Teff.
      CALL TAU_OF_T(TEFF,GLA,TEFF,TAUEFF,IERR)
      IF(IERR.LT.0) CALL TRYERR(IERR,'TAU_OF_T')
      IERRS = IERR
C  The radiation pressure at the top is the library's own P(0).
      TXZ(3) = 0.0D0
      CALL TTAU_ATMOSPHERE_P(TEFF,GLA,TAUEFF,TRYKAP,TXZ,ALNP,ALNT,IERR)
      IF(IERR.LT.0) CALL TRYERR(IERR,'TTAU_ATMOSPHERE_P')
      IERRS = MAX(IERRS,IERR)
      TAU = LOG10(TAUEFF)
      AP = ALNP/LOG(10.0D0)
      AT = ALNT/LOG(10.0D0)
      CALL TRYEOS(AP,AT,TXZ(1),TXZ(2),DL,O,FXION,IOK)
      AD = DL
      AO = O
      AFXION(1) = FXION(1)
      AFXION(2) = FXION(2)
      AFXION(3) = FXION(3)
      IF(TFALF.GT.0.0D0) THEN
         CALL ALPHA_INTERP(TEFF,GLA,ALPHA,IERR)
         IF(IERR.LT.0) CALL TRYERR(IERR,'ALPHA_INTERP')
         IERRS = MAX(IERRS,IERR)
         CMIXL = TFALF*ALPHA
      ENDIF
      IF(IERRS.EQ.1 .AND. .NOT.LTOUT) THEN
         LTOUT = .TRUE.
         WRITE(IOWR,10) TEFF,GLA
   10    FORMAT(' trampedach: Teff =',F9.1,' K, log g =',F7.3,
     *     ' is outside the grid of simulations: q(tau) and alpha',
     *     ' are its nearest boundary point''s (reported once)')
      ENDIF
      IF(IULOG.NE.0) THEN
         WRITE(IULOG,20) MODELW+1,DAGE,TEFF,GLA,CMIXL,TAUEFF,IERRS
         FLUSH(IULOG)
      ENDIF
   20 FORMAT(I8,1P,E17.9,0P,F14.6,F12.8,F12.9,F12.9,I4)
      IF(LPRT) THEN
         WRITE(ISHORT,30)
         WRITE(ISTOR,30)
   30    FORMAT('********PRESSURE AT T=TEFF FROM TRAMPEDACH',
     *          ' (TTAU_ATMOSPHERE_P AT TAU_EFF)********')
         WRITE(ISHORT,40) TEFFL,AP,TAUEFF
         WRITE(ISTOR,40) TEFFL,AP,TAUEFF
   40    FORMAT(' ',20X,'LOG (Teff) =',F10.5,' LOG P =',F10.5,
     *          ' TAU_EFF =',F10.6)
      ENDIF
      END
c
c  The opacity routine for TTAU_ATMOSPHERE_P: kappa at (ln P, ln T), P the
c  total pressure; XZ = (X, Z, a pressure added to P: 0, the library's P
c  having the radiation pressure at the top in it). One call of YREC's
c  equation of state and opacity. TTAU_ATMOSPHERE_P never reads DKDLP and
c  DKDLT (the signature is TTAU_ATMOSPHERE's): they are left unset.
c  YREC's own atmosphere starts at gas pressure CGAS*ATMD0*T (ATMD0 =
c  1e-10 by default, COMMON/INTATM/); YREC's equation of state is not
c  asked below that here either: kappa is held there (only the library's
c  starting quadrature, above its first depth, goes so low).
      SUBROUTINE TRYKAP(ALNP,ALNT,XZ,AKAP,DKDLP,DKDLT,IERR)
      IMPLICIT REAL*8(A-H,O-Z)
      IMPLICIT LOGICAL*4(L)
      INTEGER IERR
      COMMON/CONST2/CGAS,CA3,CA3L,CSIG,CSIGL,CGL,CMKH,CMKHN
      COMMON/INTATM/ATMERR,ATMD0,ATMBEG,ATMMIN,ATMMAX
      DIMENSION XZ(3),FXION(3)
      T = EXP(ALNT)
      P = EXP(ALNP) + XZ(3)
      P = MAX(P,CGAS*ATMD0*T + CA3*T**4)
      PL = LOG10(P)
      TL = ALNT/LOG(10.0D0)
      CALL TRYEOS(PL,TL,XZ(1),XZ(2),DL,O,FXION,IERR)
      AKAP = O
      IF(.FALSE.) PRINT *, DKDLP, DKDLT
      END
c
c  YREC's equation of state and opacity at (log10 P, log10 T): log10 rho,
c  kappa; IOK = 1 unless both are finite, kappa > 0. No derivatives:
c  LDERIV = .FALSE., LATMO = .TRUE., as YREC's own atmosphere calls
c  EQSTAT (its Saha solver then skips them).
      SUBROUTINE TRYEOS(PL,TL,X,Z,DL,O,FXION,IOK)
      IMPLICIT REAL*8(A-H,O-Z)
      IMPLICIT LOGICAL*4(L)
      COMMON/MHD/LMHD,IOMHD1,IOMHD2,IOMHD3,IOMHD4,IOMHD5,IOMHD6,
     1           IOMHD7,IOMHD8
      DIMENSION FXION(3)
      DATA KSAHA/0/
      SAVE KSAHA
      LDERIV = .FALSE.
      LATMO = .TRUE.
      IF(LMHD) THEN
         CALL MEQOS(TL,T,PL,P,DL,D,X,Z,BETA,BETAI,BETA14,FXION,RMU,
     *     AMU,EMU,ETA,QDT,QDP,QCP,DELA,QDTT,QDTP,QAT,QAP,QCPT,QCPP)
      ELSE
         CALL EQSTAT(TL,T,PL,P,DL,D,X,Z,BETA,BETAI,BETA14,FXION,RMU,
     *     AMU,EMU,ETA,QDT,QDP,QCP,DELA,QDTT,QDTP,QAT,QAP,QCPT,
     *     QCPP,LDERIV,LATMO,KSAHA)
      ENDIF
      CALL GETOPAC(DL,TL,X,Z,O,OL,QOD,QOT,FXION)
      IOK = 0
      S = DL + O
      IF(.NOT.(O.GT.0.0D0) .OR. S.NE.S .OR. ABS(S).GT.HUGE(S)) IOK = 1
      END
c
      SUBROUTINE WRTOUT(HCOMP,HD,HL,HP,HR,HS,HS1,HT,LC,M,MODEL,DAGE,
     *DDAGE,SMASS,TEFFL,BL,GL,LSHELL,JXBEG,JXMID,JXEND,JCORE,JENV,
     *TLUMX,TRIT,TRIL,PS,TS,RS,CFENV,FTRI,HSTOT,OMEGA,LPUNCH,
     * FP,FT,ETA2,R0,HJM,HI,SJTOT,SKEROT,HS2)
      IMPLICIT REAL*8(A-H,O-Z)
      IMPLICIT LOGICAL*4(L)
      COMMON/TRYRC2/MODELW,IULOG,LTINIT,LTOUT,LTMH
      CALL YREC_WRTOUT(HCOMP,HD,HL,HP,HR,HS,HS1,HT,LC,M,MODEL,DAGE,
     *DDAGE,SMASS,TEFFL,BL,GL,LSHELL,JXBEG,JXMID,JXEND,JCORE,JENV,
     *TLUMX,TRIT,TRIL,PS,TS,RS,CFENV,FTRI,HSTOT,OMEGA,LPUNCH,
     * FP,FT,ETA2,R0,HJM,HI,SJTOT,SKEROT,HS2)
      MODELW = MODEL
      END
c
c  Once per run: the switches, the log's header, one line on IOWR.
      SUBROUTINE TRYINI
      IMPLICIT REAL*8(A-H,O-Z)
      IMPLICIT LOGICAL*4(L)
      COMMON/LUOUT/ILAST,IDEBUG,ITRACK,ISHORT,IMILNE,IMODPT,ISTOR,IOWR
      COMMON/TRYRC1/TXZ(3),TFPL,TFALF,TTOL
      COMMON/TRYRC2/MODELW,IULOG,LTINIT,LTOUT,LTMH
      CHARACTER*256 ENV,REL
      CHARACTER*80 AMSG
      IF(LTINIT) RETURN
      LTINIT = .TRUE.
      CALL GET_ENVIRONMENT_VARIABLE('TRAMPEDACH_TTAU',REL,NREL)
      IF(NREL.LE.0) REL = 'grid'
      CALL GET_ENVIRONMENT_VARIABLE('TRAMPEDACH_YREC_ALPHA',ENV,NENV)
      IF(NENV.GT.0) THEN
         READ(ENV,*,IOSTAT=IOS) TFALF
         IF(IOS.NE.0 .OR. .NOT.(TFALF.GT.0.0D0) .OR.
     *      TFALF.GT.HUGE(TFALF)) THEN
            WRITE(0,10) ENV(1:NENV)
            WRITE(IOWR,10) ENV(1:NENV)
   10       FORMAT(' trampedach: TRAMPEDACH_YREC_ALPHA must be a ',
     *        'positive number, not ',A)
            STOP 2
         ENDIF
         WRITE(AMSG,'(A,F8.5,A)') 'alpha =',TFALF,
     *     ' x ALPHA_INTERP(Teff, log g) per envelope'
      ELSE
         TFALF = 0.0D0
         AMSG = 'alpha: YREC''s CMIXL'
      ENDIF
C  The atmosphere's tolerance (TRYBD: 1e-8).
      CALL GET_ENVIRONMENT_VARIABLE('TRAMPEDACH_YREC_TOL',ENV,NENV)
      IF(NENV.GT.0) THEN
         READ(ENV,*,IOSTAT=IOS) TTOL
         IF(IOS.NE.0) TTOL = -1.0D0
      ENDIF
      CALL TTAU_SET_ATMOSPHERE(TTOL,1,IERR)
      IF(IERR.NE.0) THEN
         WRITE(0,15) ENV(1:MAX(NENV,1))
         WRITE(IOWR,15) ENV(1:MAX(NENV,1))
   15    FORMAT(' trampedach: TRAMPEDACH_YREC_TOL must be a tolerance',
     *     ' in [1e-14, 1e-2], not ',A)
         STOP 2
      ENDIF
      CALL GET_ENVIRONMENT_VARIABLE('TRAMPEDACH_YREC_LOG',ENV,NENV)
      IF(NENV.GT.0) THEN
         OPEN(NEWUNIT=IULOG,FILE=ENV(1:NENV),STATUS='REPLACE',
     *     IOSTAT=IOS)
         IF(IOS.NE.0) THEN
            WRITE(0,20) ENV(1:NENV)
            WRITE(IOWR,20) ENV(1:NENV)
   20       FORMAT(' trampedach: cannot open TRAMPEDACH_YREC_LOG = ',A)
            STOP 2
         ENDIF
         WRITE(IULOG,'(4A)') '# trampedach in YREC: one line per ',
     *     'envelope; T(tau) relation ',REL(1:LEN_TRIM(REL)),
     *     ', P at tau_eff (T = Teff)'
         WRITE(IULOG,'(2A,1P,E8.1)') '# ',AMSG(1:LEN_TRIM(AMSG))//
     *     '; atmosphere TOL =',TTOL
         WRITE(IULOG,'(2A)') '#  model        age_Gyr        Teff_K',
     *     '       log_g        alpha      tau_eff IERR'
      ENDIF
      WRITE(IOWR,30) REL(1:LEN_TRIM(REL)),TTOL,AMSG(1:LEN_TRIM(AMSG))
   30 FORMAT(' trampedach: the surface comes from the library',
     *  ' (T(tau) ',A,', P at tau_eff where T = Teff, TOL',1P,E8.1,
     *  '), whatever KTTAU the namelist names; ',A)
      END
c
      SUBROUTINE TRYERR(IERR,WHAT)
      IMPLICIT REAL*8(A-H,O-Z)
      COMMON/LUOUT/ILAST,IDEBUG,ITRACK,ISHORT,IMILNE,IMODPT,ISTOR,IOWR
      CHARACTER*(*) WHAT
      CHARACTER*300 MSG
      CALL TTAU_ERRMSG(MSG)
      WRITE(0,10) WHAT,IERR,MSG(1:LEN_TRIM(MSG))
      WRITE(IOWR,10) WHAT,IERR,MSG(1:LEN_TRIM(MSG))
   10 FORMAT(' trampedach (YREC SURFP): ',A,' IERR =',I3,': ',A)
      STOP 2
      END
c
      BLOCK DATA TRYBD
      IMPLICIT REAL*8(A-H,O-Z)
      IMPLICIT LOGICAL*4(L)
      COMMON/TRYRC1/TXZ(3),TFPL,TFALF,TTOL
      COMMON/TRYRC2/MODELW,IULOG,LTINIT,LTOUT,LTMH
      DATA TXZ,TFPL,TFALF,TTOL/0.7D0,0.02D0,0.0D0,1.0D0,0.0D0,1.0D-8/
      DATA MODELW,IULOG,LTINIT,LTOUT,LTMH/-1,0,.FALSE.,.FALSE.,.FALSE./
      END
