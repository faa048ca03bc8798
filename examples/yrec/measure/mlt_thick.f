c  examples/yrec/measure/mlt_thick.f: what the optical-thickness term of
c  YREC's MLT changes (docs/yrec.md, Measurements). Built by
c  build_measure.sh TREE into TREE/src/yrec_mlt_thick, with a copy of
c  YREC's TPGRAD (made there, from the tree's own tpgrad.f) whose factor
c  PHIPHI = 1/(1 + omega**2/3) becomes its optically thick limit
c  3/omega**2 when COMMON/TRYTHK/ITHICK = 1, and which keeps the largest
c  superadiabatic excess del - del_ad of the envelope in DSMAX.
c
c  ENVINT here replaces trampedach_yrec.f's (made weak by
c  build_measure.sh). At YREC's first envelope it integrates, with the
c  drop-in's surface (SURFP: the process's T(tau) relation, P at
c  tau_eff) and alpha = f x ALPHA_INTERP, the envelopes of five stars
c  (mass, Teff, log g: the Sun; the grid's coolest dwarf, 4185 K and
c  4.74; three of its giants) from the surface down to the mass
c  1 - QMASS (TRAMPEDACH_YREC_QMASS, default 1e-2) of the star, five
c  times each: YREC's TPGRAD with f = 1, its thick limit with f = 1,
c  f = 1.01, f = 0.99, and f = 1 again (the same numbers: the check that
c  nothing carries over). Each envelope's points (log P, log T, log r,
c  log m, del_r, del, del_ad, v) go to unit 80 (fort.80), one line each;
c  then it stops. mlt_thick.py reads them.
c
c  With TRAMPEDACH_YREC_THICK=1 it is instead the drop-in's ENVINT with
c  the thick limit throughout: a whole YREC run without the term.
      SUBROUTINE ENVINT(B,FPL,FTL,GL,HSTOT,IE,LPRT,LSBC,PLIM,RL,TEFFL,
     *                  X,Z,ESTORE,ISTORE,KATM,KENV,KSAHA,PS,RS,TS,
     *                  LPULPT)
      IMPLICIT REAL*8(A-H,O-Z)
      IMPLICIT LOGICAL*4(L)
      DIMENSION ESTORE(4),PS(3),RS(3),TS(3)
      COMMON/TRYRC1/TXZ(3),TFPL,TFALF,TTOL
      COMMON/TRYTHK/DSMAX,DSPMAX,ITHICK
      CHARACTER*20 ARG
      DATA MODE/-1/
      SAVE MODE
      CALL TRYINI
      IF(MODE.LT.0) THEN
         CALL GET_ENVIRONMENT_VARIABLE('TRAMPEDACH_YREC_THICK',ARG)
         MODE = 0
         IF(ARG.EQ.'1') MODE = 1
      ENDIF
      IF(MODE.EQ.0) CALL THKENV(X,Z)
      ITHICK = 1
      TXZ(1) = X
      TXZ(2) = Z
      TFPL = FPL
      CALL SETKT(3,KSAVE)
      CALL YREC_ENVINT(B,FPL,FTL,GL,HSTOT,IE,LPRT,LSBC,PLIM,RL,TEFFL,
     *                 X,Z,ESTORE,ISTORE,KATM,KENV,KSAHA,PS,RS,TS,
     *                 LPULPT)
      CALL SETKT(KSAVE,KDUM)
      END
c
c  The five stars, five envelopes each, then STOP.
      SUBROUTINE THKENV(X,Z)
      IMPLICIT REAL*8(A-H,O-Z)
      IMPLICIT LOGICAL*4(L)
      PARAMETER(JSON=5000)
      COMMON/COMP/XENV,ZENV,ZENVM,AMUENV,FXENV(12),XNEW,ZNEW,STOTAL,
     *     SENV
      COMMON/CONST/CLSUN,CLSUNL,CLNSUN,CMSUN,CMSUNL,CRSUN,CRSUNL,CMBOL
      COMMON/CONST1/CLN,CLNI,C4PI,C4PIL,C4PI3L,CC13,CC23,CPI
      COMMON/CONST2/CGAS,CA3,CA3L,CSIG,CSIGL,CGL,CMKH,CMKHN
      COMMON/TRYRC1/TXZ(3),TFPL,TFALF,TTOL
      COMMON/TRYTHK/DSMAX,DSPMAX,ITHICK
      COMMON/OVRTRN/LNEWTCZ,LCALCENV,TAUCZ,TAUCZ0,PPHOT,PPHOT0,FRACSTEP
      COMMON/ENVSTRUCT/ENVP(JSON),ENVT(JSON),ENVS(JSON),ENVD(JSON),
     *     ENVR(JSON),ENVX(JSON),ENVZ(JSON),LCENV(JSON),
     *     EDELS(3,JSON),EVELS(JSON),EBETAS(JSON),
     *     EGAM1(JSON),EQCP(JSON),EFXIONS(3,JSON),
     *     ENVO(JSON), ENVL(JSON),EQDT(JSON),NUMENV
      DIMENSION STE(5),SGL(5),SM(5),FV(5),IV(5)
      DIMENSION PSX(3),RSX(3),TSX(3),ESX(4)
      CHARACTER*8 SNAME(5)
      CHARACTER*20 ARG
      DATA STE/5772D0,4185.499D0,4681.899D0,4301.201D0,4962.801D0/
      DATA SGL/4.438D0,4.74D0,2.2D0,2.42D0,2.2D0/
      DATA SM/1D0,0.65D0,1D0,1D0,1.5D0/
      DATA SNAME/'Sun','dwarf','giant1','giant2','giant3'/
      DATA FV/1D0,1D0,1.01D0,0.99D0,1D0/, IV/0,1,0,0,0/
      LCALCENV = .TRUE.
      QMASS = 1D-2
      CALL GET_ENVIRONMENT_VARIABLE('TRAMPEDACH_YREC_QMASS',ARG)
      IF(ARG.NE.' ') READ(ARG,*) QMASS
      DO 20 IS = 1, 5
         DO 10 K = 1, 5
C  ENVINT overwrites some of its arguments: every one is set anew.
            STOTAL = CMSUNL + LOG10(SM(IS))
            SENV = LOG10(1D0 - QMASS)
            XGL = SGL(IS)
            XRL = 0.5D0*(CGL + STOTAL - XGL)
            XTL = LOG10(STE(IS))
            XB = 10D0**(2D0*XRL + C4PIL + CSIGL + 4D0*XTL - CLSUNL)
            XFPL = 1D0
            XFTL = 1D0
            XHS = STOTAL
            XPLIM = 30D0
            XX = X
            XZ = Z
            IXE = 1
            IXS = 0
            KXA = 0
            KXE = 0
            KXS = 0
            LXP = .FALSE.
            LXS = .TRUE.
            LXU = .FALSE.
            ITHICK = IV(K)
            TFALF = FV(K)
            DSMAX = 0D0
            DSPMAX = 0D0
            TXZ(1) = X
            TXZ(2) = Z
            TFPL = 1D0
            CALL SETKT(3,KSAVE)
            CALL YREC_ENVINT(XB,XFPL,XFTL,XGL,XHS,IXE,LXP,LXS,
     *        XPLIM,XRL,XTL,XX,XZ,ESX,IXS,KXA,KXE,KXS,PSX,RSX,TSX,
     *        LXU)
            CALL SETKT(KSAVE,KDUM)
            DO 5 I = 1, NUMENV
               WRITE(80,30) SNAME(IS),SM(IS),STE(IS),SGL(IS),IV(K),
     *           FV(K),I,ENVP(I),ENVT(I),ENVR(I),ENVS(I),EDELS(1,I),
     *           EDELS(2,I),EDELS(3,I),EVELS(I)
    5       CONTINUE
   10    CONTINUE
   20 CONTINUE
   30 FORMAT(A8,F6.2,F10.3,F7.3,I3,F6.3,I6,1P,8E24.15)
      STOP 'mlt_thick: envelopes on fort.80'
      END
c
      SUBROUTINE SETKT(KNEW,KOLD)
      IMPLICIT REAL*8(A-H,O-Z)
      IMPLICIT LOGICAL*4(L)
      COMMON/ATMOS/HRAS,KTTAU,KTTAU0,LTTAU
      KOLD = KTTAU
      KTTAU = KNEW
      END
