C     TTAU_ATMOSPHERE and TTAU_ATMOSPHERE_PROFILE from Fortran 77: fixed
C     form, implicit typing, EXTERNAL opacity routines, KDATA an array.
C     The SYNTHETIC curved grid is named by TRAMPEDACH_DATA. Closed forms:
C     constant kappa gives P = g tau/kappa + P(0), P(0) = a T(0)**4/3
C     by default (TTAU_PHOTOSPHERE's P), 0 after TTAU_SET_ATMOSPHERE(0, 0);
C     kappa = k0 P**a with P(0) = 0 gives P**(1+a) = (1+a) g tau/k0.
      PROGRAM ATMF77
      IMPLICIT DOUBLE PRECISION (A-H,O-Z)
      EXTERNAL POWKAP, FAILKP
      DIMENSION RDATA(3), TAU(5), PL(5), TL(5)
      CHARACTER*300 MSG
      TEFF = 5400D0
      GLOG = 4.1D0
      G = 10D0**GLOG
C
C     Constant kappa = 0.37: RDATA = (k0, a, calls).
      RDATA(1) = 0.37D0
      RDATA(2) = 0D0
      RDATA(3) = 0D0
      TAUB = 2D0/3D0
C     By default P(0) = a T(0)**4/3: TTAU_PHOTOSPHERE's closed form.
      CALL TTAU_ATMOSPHERE(TEFF, GLOG, TAUB, POWKAP, RDATA, PLN, TLN,
     &     DPT, DPG, DPK, DTT, DTG, IERR)
      CALL TTAU_PHOTOSPHERE(TEFF, GLOG, TAUB, 0.37D0, QLN, QTLN,
     &     DQT, DQG, DQK, DQTT, DQTG, IERR2)
      CALL CHECK(IERR .EQ. 0 .AND. IERR2 .EQ. 0 .AND.
     &     ABS(PLN - QLN) .LT. 1D-10 .AND. ABS(DPT - DQT) .LT. 1D-10
     &     .AND. ABS(DPG - DQG) .LT. 1D-10 .AND. DPT .GT. 1D-7,
     &     'P(0) by default: the photosphere''s P and partials')
C     TTAU_SET_ATMOSPHERE: bad arguments give -1 and a message.
      CALL TTAU_SET_ATMOSPHERE(-1D0, 0, IERR)
      CALL TTAU_ERRMSG(MSG)
      CALL CHECK(IERR .EQ. -1 .AND. INDEX(MSG, 'TOL = ') .GT. 0,
     &     'TTAU_SET_ATMOSPHERE: TOL < 0 gives -1')
      CALL TTAU_SET_ATMOSPHERE(0D0, 3, IERR)
      CALL TTAU_ERRMSG(MSG)
      CALL CHECK(IERR .EQ. -1 .AND. INDEX(MSG, 'PRAD_TOP = ') .GT. 0,
     &     'TTAU_SET_ATMOSPHERE: PRAD_TOP = 3 gives -1')
C     Without P(0): P = g tau/kappa.
      CALL TTAU_SET_ATMOSPHERE(0D0, 0, IERR)
      CALL CHECK(IERR .EQ. 0, 'TTAU_SET_ATMOSPHERE(0, 0): IERR 0')
      CALL TTAU_ATMOSPHERE(TEFF, GLOG, TAUB, POWKAP, RDATA, PLN, TLN,
     &     DPT, DPG, DPK, DTT, DTG, IERR)
      CALL CHECK(IERR .EQ. 0, 'constant kappa: IERR 0')
      CALL CHECK(ABS(EXP(PLN)/(G*TAUB/0.37D0) - 1D0) .LT. 1D-10,
     &     'constant kappa: P = g tau / kappa')
      CALL CHECK(ABS(DPT) .LT. 1D-9 .AND. ABS(DPG - 1D0) .LT. 1D-9
     &     .AND. ABS(DPK + 1D0) .LT. 1D-9, 'constant kappa partials')
      CALL T_OF_TAU(TEFF, GLOG, TAUB, T, DTDTAU, IERR)
      CALL CHECK(ABS(TLN - LOG(T)) .LT. 1D-14, 'ln T is T_OF_TAU''s')
      CALL CHECK(RDATA(3) .GT. 10D0, 'KAP called with KDATA')
C
C     kappa = 1e-3 P**0.5.
      RDATA(1) = 1D-3
      RDATA(2) = 0.5D0
      CALL TTAU_ATMOSPHERE(TEFF, GLOG, 10D0, POWKAP, RDATA, PLN, TLN,
     &     DPT, DPG, DPK, DTT, DTG, IERR)
      EXACT = LOG(1.5D0*G*10D0/1D-3)/1.5D0
      CALL CHECK(IERR .EQ. 0 .AND. ABS(PLN - EXACT) .LT. 1D-9,
     &     'kappa ~ P**0.5 closed form')
      CALL CHECK(ABS(DPG - 1D0/1.5D0) .LT. 1D-9, 'dlnP/dlng = 1/(1+a)')
C
C     The opacity routine fails: -6, NaN, and the message.
      CALL TTAU_ATMOSPHERE(TEFF, GLOG, TAUB, FAILKP, RDATA, PLN, TLN,
     &     DPT, DPG, DPK, DTT, DTG, IERR)
      CALL CHECK(IERR .EQ. -6, 'failing KAP: IERR -6')
      CALL CHECK(PLN .NE. PLN .AND. DTG .NE. DTG, 'failing KAP: NaN')
      CALL TTAU_ERRMSG(MSG)
      CALL CHECK(INDEX(MSG, 'ierr = 3') .GT. 0, 'message names ierr')
C     Bad TAUB: -1.
      CALL TTAU_ATMOSPHERE(TEFF, GLOG, -1D0, POWKAP, RDATA, PLN, TLN,
     &     DPT, DPG, DPK, DTT, DTG, IERR)
      CALL CHECK(IERR .EQ. -1 .AND. PLN .NE. PLN, 'TAUB < 0: -1, NaN')
C
C     The profile on 5 ascending depths, from one integration.
      DO 10 K = 1, 5
         TAU(K) = 10D0**(K - 3)
   10 CONTINUE
      N = 5
      CALL TTAU_ATMOSPHERE_PROFILE(TEFF, GLOG, N, TAU, POWKAP, RDATA,
     &     PL, TL, IERR)
      CALL CHECK(IERR .EQ. 0, 'profile: IERR 0')
      NBAD = 0
      DO 20 K = 1, 5
         EXACT = LOG(1.5D0*G*TAU(K)/1D-3)/1.5D0
         IF (ABS(PL(K) - EXACT) .GT. 1D-7) NBAD = NBAD + 1
   20 CONTINUE
      CALL CHECK(NBAD .EQ. 0, 'profile: closed form at every depth')
C     Not ascending: -1.
      TAU(2) = TAU(4)
      CALL TTAU_ATMOSPHERE_PROFILE(TEFF, GLOG, N, TAU, POWKAP, RDATA,
     &     PL, TL, IERR)
      CALL CHECK(IERR .EQ. -1 .AND. PL(1) .NE. PL(1),
     &     'profile: not ascending gives -1 and NaN')
C
C     The radiative-gradient factor and HOPF_Q2 from F77.
      CALL HOPF_Q2(TEFF, GLOG, 0.5D0, Q, DQ, D2Q, IERR)
      CALL TTAU_GRADR_FACTOR(TEFF, GLOG, 0.5D0, F, IERR2)
      CALL CHECK(IERR .EQ. 0 .AND. IERR2 .EQ. 0 .AND. F .EQ. 1D0 + DQ,
     &     'TTAU_GRADR_FACTOR = 1 + dq/dtau of HOPF_Q2')
      CALL SUMMARY(19)
      END
C
C     kappa = RDATA(1) * P**RDATA(2); counts its calls in RDATA(3).
      SUBROUTINE POWKAP(PLN, TLN, RDATA, XKAP, DKP, DKT, IERR)
      IMPLICIT DOUBLE PRECISION (A-H,O-Z)
      DIMENSION RDATA(3)
      XKAP = RDATA(1)*EXP(RDATA(2)*PLN)
      DKP = RDATA(2)
      DKT = 0D0*TLN
      RDATA(3) = RDATA(3) + 1D0
      IERR = 0
      END
C
C     Fails with IERR = 3 once P is above 1e3.
      SUBROUTINE FAILKP(PLN, TLN, RDATA, XKAP, DKP, DKT, IERR)
      IMPLICIT DOUBLE PRECISION (A-H,O-Z)
      DIMENSION RDATA(3)
      CALL POWKAP(PLN, TLN, RDATA, XKAP, DKP, DKT, IERR)
      IF (PLN .GT. LOG(1D3)) IERR = 3
      END
