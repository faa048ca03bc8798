C     examples/yrec/trampedach_yrec.f against stand-ins of what it uses
C     of YREC: its common blocks (values set here), YREC_ENVINT (YREC's
C     ENVINT renamed, here: notes KTTAU and calls SURFP as YREC's ENVINT
C     does at KTTAU = 3), YREC_WRTOUT, and an equation of state (ideal
C     gas and radiation) and opacity (kappa = K rho**A T**B) in place of
C     EQSTAT, MEQOS and GETOPAC. The mode is the first argument:
C       eddington (TRAMPEDACH_TTAU=eddington): KTTAU is 3 inside ENVINT
C         and the namelist's after; ATMPRT against closed forms (tau_eff
C         = 2/3, T = Teff there, P = g tau/kappa + a T(0)**4/3 for a
C         constant kappa, with FPL's effective gravity), and against an
C         integration of dP/dtau = g/kappa written here (RK4) for a
C         kappa(rho, T) (to 3 TOL, TOL the drop-in's, or the
C         TRAMPEDACH_YREC_TOL given); TRYKAP is kappa of the EOS's rho,
C         one EOS and one opacity call per evaluation of the library (and
C         one more for AD, AO); CMIXL untouched.
C       grid: T(10**TAU) = Teff and AT = log Teff, the closed-form P.
C       alpha (TRAMPEDACH_YREC_ALPHA=1.0355, TRAMPEDACH_YREC_LOG=file):
C         CMIXL = 1.0355 ALPHA_INTERP(Teff, log g) per envelope; WRTOUT
C         passes its 43 arguments on; the log's lines read back.
C       run: one envelope (for the make rules' bad values); badkap: the
C         same with a negative opacity.
      PROGRAM CHKYRC
      IMPLICIT REAL*8(A-H,O-Z)
      IMPLICIT LOGICAL*4(L)
      COMMON/ATMPRT/TAU,AP,AT,AD,AO,AFXION(3)
      COMMON/ATMOS/HRAS,KTTAU,KTTAU0,LTTAU
      COMMON/CONST1/CLN,CLNI,C4PI,C4PIL,C4PI3L,CC13,CC23,CPI
      COMMON/CONST2/CGAS,CA3,CA3L,CSIG,CSIGL,CGL,CMKH,CMKHN
      COMMON/CONST3/CDELRL,CMIXL,CMIXL2,CMIXL3,CLNDP,CSECYR
      COMMON/LUOUT/ILAST,IDEBUG,ITRACK,ISHORT,IMILNE,IMODPT,ISTOR,IOWR
      COMMON/THEAGE/DAGE
      COMMON/INTATM/ATMERR,ATMD0,ATMBEG,ATMMIN,ATMMAX
      COMMON/MHD/LMHD,IOMHD1,IOMHD2,IOMHD3,IOMHD4,IOMHD5,IOMHD6,
     1           IOMHD7,IOMHD8
      COMMON/STANDK/AKAP0,AEXP,BEXP,AMU
      COMMON/STANDE/KTIN,NENV
      COMMON/STANDC/NEOS,NOPAC,NKAP
      COMMON/STANDZ/ZENV
      CHARACTER*16 MODE
      CHARACTER*200 LINE
      DIMENSION TE(4),GG(4),XZ(3)
      EXTERNAL CNTKAP
      DATA TE/5777D0,4800D0,6300D0,3000D0/
      DATA GG/4.438D0,4.6D0,4.2D0,4.5D0/
      CLN = LOG(10D0)
      CSIG = 5.67051D-5
      CA3 = 4D0*CSIG/(3D0*2.99792458D10)
      CGAS = 8.314510D7
      CMIXL = 1.9D0
      ATMD0 = 1D-10
      IOWR = 6
      ISHORT = 6
      ISTOR = 6
      LMHD = .FALSE.
      AMU = 1.3D0
      AKAP0 = 0.02D0
      AEXP = 0
      BEXP = 0
      DAGE = 1.25D0
      ZENV = 0.02D0
      CALL GET_COMMAND_ARGUMENT(1, MODE)
      IF (MODE .EQ. 'badkap') AKAP0 = -1
C     A metal-poor envelope ([M/H] = -0.65): the note, once, for two.
      IF (MODE .EQ. 'metal') THEN
        ZENV = 0.004D0
        CALL ENV1(LOG10(5777D0), 4.438D0, 1D0)
        CALL ENV1(LOG10(5700D0), 4.4D0, 1D0)
        STOP
      END IF
      IF (MODE .EQ. 'run' .OR. MODE .EQ. 'badkap') THEN
        KTTAU = 0
        CALL ENV1(LOG10(5777D0), 4.438D0, 1D0)
        STOP
      END IF
C
C     The namelist's KTTAU: 3 inside ENVINT, itself after.
      DO 5 K = 0, 4, 4
        KTTAU = K
        CALL ENV1(LOG10(5777D0), 4.438D0, 1D0)
        CALL CHECK(KTIN .EQ. 3, 'KTTAU = 3 inside ENVINT')
        CALL CHECK(KTTAU .EQ. K, 'KTTAU restored after ENVINT')
    5 CONTINUE
      IF (MODE .EQ. 'alpha') GO TO 50
C
C     Constant kappa: P(tau) = g tau/kappa + a T(0)**4/3 exactly.
      DO 10 K = 1, 3
        FPL = 1D0
        IF (K .EQ. 3) FPL = 0.93D0
        TEFF = TE(K)
        GL = GG(K)
        CALL ENV1(LOG10(TEFF), GL, FPL)
        G = 10D0**GL*FPL
        TAUEFF = 10D0**TAU
        IF (MODE .EQ. 'eddington') THEN
          CALL CHECK(ABS(TAUEFF - 2D0/3D0) .LT. 1D-12,
     *      'eddington: tau_eff = 2/3')
          T04 = TEFF**4/2
        ELSE
          GLA = LOG10(G)
          CALL T_OF_TAU(TEFF, GLA, TAUEFF, T, DTDT, IERR)
          CALL CHECK(ABS(T/TEFF - 1) .LT. 1D-9 .AND. IERR .EQ. 0,
     *      'grid: T(tau_eff) = Teff')
          CALL CHECK(ABS(TAUEFF - 2D0/3D0) .GT. 1D-3,
     *      'grid: tau_eff is not 2/3')
          CALL T_OF_TAU(TEFF, GLA, 1D-20, T0, DTDT, IERR)
          T04 = T0**4
        END IF
        CALL CHECK(ABS(AT - LOG10(TEFF)) .LT. 1D-9, 'AT = log Teff')
        PX = G*TAUEFF/AKAP0 + CA3*T04
        CALL CHECK(ABS(AP - LOG10(PX)) .LT. 1D-9,
     *    'AP = log(g tau_eff/kappa + a T(0)**4/3)')
        PG = 10D0**AP - CA3*TEFF**4
        CALL CHECK(ABS(AD - LOG10(AMU*PG/(CGAS*TEFF))) .LT. 1D-9,
     *    'AD = log rho of the EOS at (AP, AT)')
        CALL CHECK(AO .EQ. AKAP0 .AND. AFXION(1) .EQ. 0.25D0 .AND.
     *    AFXION(2) .EQ. 0.5D0 .AND. AFXION(3) .EQ. 0.125D0,
     *    'AO, AFXION from GETOPAC and the EOS')
        CALL CHECK(CMIXL .EQ. 1.9D0, 'CMIXL untouched')
   10 CONTINUE
      IF (MODE .NE. 'eddington') GO TO 90
C
C     kappa = K rho**0.6 T**3: the callback is kappa at the EOS's rho,
C     one EOS and one opacity call per evaluation; P at 2/3 against an
C     RK4 integration here, to the drop-in's tolerance.
      AEXP = 0.6D0
      BEXP = 3D0
      AKAP0 = 1D-8
      XZ(1) = 0.7D0
      XZ(2) = 0.02D0
      XZ(3) = 0D0
      ALP = LOG(3D4)
      ALT = LOG(5000D0)
      DKP = 7D0
      DKT = 7D0
      CALL TRYKAP(ALP, ALT, XZ, AK, DKP, DKT, IERR)
      RHO = AMU*(3D4 - CA3*5000D0**4)/(CGAS*5000D0)
      CALL CHECK(ABS(AK/(AKAP0*RHO**0.6D0*5000D0**3) - 1) .LT. 1D-12
     *  .AND. IERR .EQ. 0, 'TRYKAP: kappa of the EOS''s rho')
      CALL CHECK(DKP .EQ. 7D0 .AND. DKT .EQ. 7D0,
     *  'TRYKAP: the derivative outputs are not written')
      TEFF = 5777D0
      GL = 4.438D0
      NEOS = 0
      NOPAC = 0
      CALL ENV1(LOG10(TEFF), GL, 1D0)
      NE = NEOS
      NO = NOPAC
      NKAP = 0
      CALL TTAU_ATMOSPHERE_P(TEFF, GL, 2D0/3D0, CNTKAP, XZ, ALP, ALT,
     *  IERR)
      CALL CHECK(NKAP .GT. 10 .AND. NE .EQ. NKAP + 1 .AND.
     *  NO .EQ. NKAP + 1, 'SURFP: one EOS and one opacity call per '//
     *  'evaluation, one more for AD and AO')
C     The drop-in holds kappa below YREC's starting density ATMD0
C     (1e-10 g/cm3, 40 dyn/cm2 of gas here), which moves this P by 9e-7
C     in ln P (the layer above, 1e-6 of tau_eff, with the held kappa);
C     the RK4 integration has no such floor: ATMD0 = 1e-20 for the check.
      ATMD0 = 1D-20
      CALL ENV1(LOG10(TEFF), GL, 1D0)
      ATMD0 = 1D-10
      PREF = RK4P(TEFF, 10D0**GL)
      TOL = 1D-8
      CALL GET_ENVIRONMENT_VARIABLE('TRAMPEDACH_YREC_TOL', LINE)
      IF (LINE .NE. ' ') READ(LINE, *) TOL
      CALL CHECK(ABS(AP - LOG10(PREF)) .LT. 3*TOL/LOG(10D0) + 1D-9,
     *  'AP against an RK4 integration to 3 TOL, kappa(rho, T)')
      PRINT '(A, 1P, E8.1, A, E8.1)', ' TOL', TOL,
     *  ': |AP - log10 P(RK4)| =', ABS(AP - LOG10(PREF))
      GO TO 90
C
C     alpha per envelope, the log, WRTOUT.
   50 NENV0 = NENV
      DO 60 K = 1, 4
        DAGE = 0.5D0*K
        CALL ENV1(LOG10(TE(K)), GG(K), 1D0)
        CALL ALPHA_INTERP(TE(K), GG(K), ALPHA, IERR)
        CALL CHECK(ABS(CMIXL - 1.0355D0*ALPHA) .LT. 1D-14,
     *    'CMIXL = 1.0355 ALPHA_INTERP(Teff, log g)')
   60 CONTINUE
      CALL WRTCHK
      CALL ENV1(LOG10(TE(1)), GG(1), 1D0)
      CALL GET_ENVIRONMENT_VARIABLE('TRAMPEDACH_YREC_LOG', LINE)
      OPEN(11, FILE=LINE, STATUS='OLD')
      NL = 0
      NC = 0
   70 READ(11, '(A)', END=80) LINE
      IF (LINE(1:1) .EQ. '#') THEN
        NC = NC + 1
        GO TO 70
      END IF
      NL = NL + 1
      READ(LINE, *) MODL, AGE, TEFF, GL, ALF, TAUEFF, IERR
      IF (NL .GT. NENV0) THEN
        K = NL - NENV0
        IF (K .EQ. 5) K = 1
        CALL ALPHA_INTERP(TE(K), GG(K), ALPHA, IERR2)
        CALL CHECK(ABS(TEFF - TE(K)) .LT. 1D-6 .AND.
     *    ABS(GL - GG(K)) .LT. 1D-8, 'log: Teff, log g')
        CALL CHECK(ABS(ALF - 1.0355D0*ALPHA) .LT. 1D-9,
     *    'log: alpha')
        CALL CHECK(IERR .EQ. IERR2, 'log: IERR')
        CALL T_OF_TAU(TEFF, GL, TAUEFF, T, DTDT, IERR2)
        CALL CHECK(ABS(T/TEFF - 1) .LT. 1D-6, 'log: tau_eff')
        IF (NL - NENV0 .LE. 4) THEN
          CALL CHECK(MODL .EQ. 0 .AND. ABS(AGE - 0.5D0*K) .LT. 1D-9,
     *      'log: model 0 (none written yet), age')
        ELSE
          CALL CHECK(MODL .EQ. 42, 'log: model after WRTOUT of 41')
        END IF
      END IF
      GO TO 70
   80 CALL CHECK(NL .EQ. NENV .AND. NC .EQ. 3,
     *  'log: one line per envelope, three comment lines')
   90 CALL SUMMARY(10)
      END
C
C     One envelope as YREC's SURFBC asks for it.
      SUBROUTINE ENV1(TEFFL, GL, FPL)
      IMPLICIT REAL*8(A-H,O-Z)
      IMPLICIT LOGICAL*4(L)
      COMMON/STANDZ/ZENV
      DIMENSION ESTORE(4),PS(3),RS(3),TS(3)
      CALL ENVINT(33.5D0,FPL,1D0,GL,0D0,1,.FALSE.,.TRUE.,5D0,10.8D0,
     *  TEFFL,0.7D0,ZENV,ESTORE,0,0,0,0,PS,RS,TS,.FALSE.)
      END
C
C     YREC's ENVINT at KTTAU = 3 calls SURFP first (then integrates the
C     envelope from ATMPRT, which is not the stand-in's business).
      SUBROUTINE YREC_ENVINT(B,FPL,FTL,GL,HSTOT,IE,LPRT,LSBC,PLIM,RL,
     *  TEFFL,X,Z,ESTORE,ISTORE,KATM,KENV,KSAHA,PS,RS,TS,LPULPT)
      IMPLICIT REAL*8(A-H,O-Z)
      IMPLICIT LOGICAL*4(L)
      COMMON/ATMOS/HRAS,KTTAU,KTTAU0,LTTAU
      COMMON/STANDE/KTIN,NENV
      KTIN = KTTAU
      NENV = NENV + 1
      IF (KTTAU .EQ. 3) CALL SURFP(TEFFL, GL, LPRT)
      IF (.FALSE.) PRINT *, B,FTL,HSTOT,IE,LSBC,PLIM,RL,X,Z,ESTORE,
     *  ISTORE,KATM,KENV,KSAHA,PS,RS,TS,LPULPT,FPL
      END
C
C     WRTOUT hands its 43 arguments on unchanged.
      SUBROUTINE WRTCHK
      IMPLICIT REAL*8(A-H,O-Z)
      DIMENSION A(43)
      COMMON/STANDW/W(43)
      DO 10 I = 1, 43
        A(I) = I + 0.5D0
   10 CONTINUE
      MODEL = 41
      CALL WRTOUT(A(1),A(2),A(3),A(4),A(5),A(6),A(7),A(8),A(9),A(10),
     *  MODEL,A(12),A(13),A(14),A(15),A(16),A(17),A(18),A(19),A(20),
     *  A(21),A(22),A(23),A(24),A(25),A(26),A(27),A(28),A(29),A(30),
     *  A(31),A(32),A(33),A(34),A(35),A(36),A(37),A(38),A(39),A(40),
     *  A(41),A(42),A(43))
      NOK = 0
      DO 20 I = 1, 43
        IF (I .NE. 11 .AND. W(I) .EQ. I + 0.5D0) NOK = NOK + 1
   20 CONTINUE
      CALL CHECK(NOK .EQ. 42 .AND. W(11) .EQ. 41D0,
     *  'WRTOUT passes its 43 arguments on')
      END
C
      SUBROUTINE YREC_WRTOUT(A1,A2,A3,A4,A5,A6,A7,A8,A9,A10,MODEL,A12,
     *  A13,A14,A15,A16,A17,A18,A19,A20,A21,A22,A23,A24,A25,A26,A27,
     *  A28,A29,A30,A31,A32,A33,A34,A35,A36,A37,A38,A39,A40,A41,A42,A43)
      IMPLICIT REAL*8(A-H,O-Z)
      COMMON/STANDW/W(43)
      W(1) = A1
      W(2) = A2
      W(3) = A3
      W(4) = A4
      W(5) = A5
      W(6) = A6
      W(7) = A7
      W(8) = A8
      W(9) = A9
      W(10) = A10
      W(11) = MODEL
      W(12) = A12
      W(13) = A13
      W(14) = A14
      W(15) = A15
      W(16) = A16
      W(17) = A17
      W(18) = A18
      W(19) = A19
      W(20) = A20
      W(21) = A21
      W(22) = A22
      W(23) = A23
      W(24) = A24
      W(25) = A25
      W(26) = A26
      W(27) = A27
      W(28) = A28
      W(29) = A29
      W(30) = A30
      W(31) = A31
      W(32) = A32
      W(33) = A33
      W(34) = A34
      W(35) = A35
      W(36) = A36
      W(37) = A37
      W(38) = A38
      W(39) = A39
      W(40) = A40
      W(41) = A41
      W(42) = A42
      W(43) = A43
      END
C
C     Ideal gas and radiation, mean molecular weight AMU; P total. As
C     YREC's Saha solver, no derivatives (here NaN) with LATMO = .TRUE.
      SUBROUTINE EQSTAT(TL,T,PL,P,DL,D,X,Z,BETA,BETAI,BETA14,FXION,RMU,
     *  AMU,EMU,ETA,QDT,QDP,QCP,DELA,QDTT,QDTP,QAT,QAP,QCPT,QCPP,LDERIV,
     *  LATMO,KSAHA)
      IMPLICIT REAL*8(A-H,O-Z)
      IMPLICIT LOGICAL*4(L)
      DIMENSION FXION(3)
      COMMON/CONST2/CGAS,CA3,CA3L,CSIG,CSIGL,CGL,CMKH,CMKHN
      COMMON/STANDK/AKAP0,AEXP,BEXP,AMUS
      COMMON/STANDC/NEOS,NOPAC,NKAP
      NEOS = NEOS + 1
      T = 10D0**TL
      P = 10D0**PL
      PG = P - CA3*T**4
      D = AMUS*PG/(CGAS*T)
      DL = LOG10(D)
      QDP = P/PG
      QDT = -1D0 - 4D0*CA3*T**4/PG
      IF (LATMO .OR. .NOT.LDERIV) THEN
        QDP = 0
        QDP = QDP/QDP
        QDT = QDP
      END IF
      FXION(1) = 0.25D0
      FXION(2) = 0.5D0
      FXION(3) = 0.125D0
      IF (.FALSE.) PRINT *, X,Z,BETA,BETAI,BETA14,RMU,AMU,EMU,ETA,QCP,
     *  DELA,QDTT,QDTP,QAT,QAP,QCPT,QCPP,KSAHA
      END
C
      SUBROUTINE MEQOS(TL,T,PL,P,DL,D,X,Z,BETA,BETAI,BETA14,FXION,RMU,
     *  AMU,EMU,ETA,QDT,QDP,QCP,DELA,QDTT,QDTP,QAT,QAP,QCPT,QCPP)
      IMPLICIT REAL*8(A-H,O-Z)
      DIMENSION FXION(3)
      STOP 'MEQOS called without LMHD'
      END
C
      SUBROUTINE GETOPAC(DL,TL,X,Z,O,OL,QOD,QOT,FXION)
      IMPLICIT REAL*8(A-H,O-Z)
      DIMENSION FXION(3)
      COMMON/STANDK/AKAP0,AEXP,BEXP,AMUS
      COMMON/STANDC/NEOS,NOPAC,NKAP
      NOPAC = NOPAC + 1
      O = AKAP0*10D0**(AEXP*DL + BEXP*TL)
      OL = LOG10(ABS(O))
      QOD = AEXP
      QOT = BEXP
      IF (.FALSE.) PRINT *, X,Z,FXION
      END
C
C     TRYKAP, counted (NKAP): the calls the library makes in one SURFP.
      SUBROUTINE CNTKAP(ALNP, ALNT, XZ, AKAP, DKDLP, DKDLT, IERR)
      IMPLICIT REAL*8(A-H,O-Z)
      DIMENSION XZ(3)
      COMMON/STANDC/NEOS,NOPAC,NKAP
      NKAP = NKAP + 1
      CALL TRYKAP(ALNP, ALNT, XZ, AKAP, DKDLP, DKDLT, IERR)
      END
C
C     P at tau = 2/3, Eddington T(tau), kappa = K rho**A T**B, by RK4 in
C     ln tau from 1e-10 (where kappa ~ C P**A, P**(A+1) = (A+1) g tau/C).
      DOUBLE PRECISION FUNCTION RK4P(TEFF, G)
      IMPLICIT REAL*8(A-H,O-Z)
      COMMON/CONST2/CGAS,CA3,CA3L,CSIG,CSIGL,CGL,CMKH,CMKHN
      COMMON/STANDK/AKAP0,AEXP,BEXP,AMUS
      T0 = TEFF*0.5D0**0.25D0
      C = AKAP0*(AMUS/(CGAS*T0))**AEXP*T0**BEXP
      S = LOG(1D-10)
      P = ((AEXP + 1)*G*EXP(S)/C)**(1/(AEXP + 1))
      N = 20000
      H = (LOG(2D0/3D0) - S)/N
      DO 10 I = 1, N
        D1 = H*DPDS(S, P)
        D2 = H*DPDS(S + H/2, P + D1/2)
        D3 = H*DPDS(S + H/2, P + D2/2)
        D4 = H*DPDS(S + H, P + D3)
        P = P + (D1 + 2*D2 + 2*D3 + D4)/6
        S = S + H
   10 CONTINUE
      RK4P = P + CA3*T0**4
      CONTAINS
        DOUBLE PRECISION FUNCTION DPDS(SS, PP)
        DOUBLE PRECISION SS, PP, TAUX, TT, PGX, RHO, AKX
        TAUX = EXP(SS)
        TT = TEFF*(0.75D0*(TAUX + 2D0/3D0))**0.25D0
        PGX = PP + CA3*(T0**4 - TT**4)
        RHO = AMUS*PGX/(CGAS*TT)
        AKX = AKAP0*RHO**AEXP*TT**BEXP
        DPDS = TAUX*G/AKX
        END FUNCTION
      END
