c  examples/yrec/measure/atm_accuracy.f: YREC's own atmosphere against
c  the library's, with YREC's equation of state and opacity, envelope by
c  envelope of a YREC run (built by build_measure.sh TREE into
c  TREE/src/yrec_atm_accuracy; docs/yrec.md, Measurements).
c
c  ENVINT here replaces trampedach_yrec.f's (whose ENVINT is made weak
c  by build_measure.sh): YREC's own ENVINT runs as the namelist says
c  (its gray atmosphere for KTTAU = 0, to tau = 2/3 from rho = ATMD0,
c  Bulirsch-Stoer to ATMERR), so the run is stock YREC's; then, at the
c  tau where YREC's atmosphere ended, ln P from TTAU_ATMOSPHERE_P at nine
c  tolerances and from TTAU_ATMOSPHERE at two (its opacity derivatives
c  by differences), with trampedach_yrec.f's TRYKAP (YREC's EOS and
c  opacity), run with TRAMPEDACH_TTAU=eddington, YREC's gray T(tau).
c  One line per envelope on the file TRAMPEDACH_YREC_ATMACC (default
c  atm_accuracy.txt): Teff, log g, log10 tau, YREC's ln P, the nine
c  ln P (TOL 1e-5, 1e-6, 1e-7, 3e-8, 1e-8, 5e-9, 1e-9, 1e-10, 1e-13),
c  their opacity calls, the two ln P with partials (TOL 1e-8, 5e-9)
c  and their evaluations. atm_accuracy.py summarises it.
      SUBROUTINE ENVINT(B,FPL,FTL,GL,HSTOT,IE,LPRT,LSBC,PLIM,RL,TEFFL,
     *                  X,Z,ESTORE,ISTORE,KATM,KENV,KSAHA,PS,RS,TS,
     *                  LPULPT)
      IMPLICIT REAL*8(A-H,O-Z)
      IMPLICIT LOGICAL*4(L)
      DIMENSION ESTORE(4),PS(3),RS(3),TS(3)
      COMMON/ATMPRT/TAU,AP,AT,AD,AO,AFXION(3)
      COMMON/TRYRC1/TXZ(3),TFPL,TFALF,TTOL
      COMMON/TRYACC/NCALLS,IUACC
      EXTERNAL ACCKAP,ACCKPF
      DIMENSION TOLS(9),ALP(9),NC(9),AFL(2),NF(2)
      CHARACTER*256 FNAME
      DATA TOLS/1D-5,1D-6,1D-7,3D-8,1D-8,5D-9,1D-9,1D-10,1D-13/
      DATA IUACC/0/
      CALL TRYINI
      IF(IUACC.EQ.0) THEN
         CALL GET_ENVIRONMENT_VARIABLE('TRAMPEDACH_YREC_ATMACC',FNAME)
         IF(FNAME.EQ.' ') FNAME = 'atm_accuracy.txt'
         OPEN(NEWUNIT=IUACC,FILE=FNAME,STATUS='REPLACE')
      ENDIF
      TXZ(1) = X
      TXZ(2) = Z
      TXZ(3) = 0.0D0
      TFPL = FPL
      CALL YREC_ENVINT(B,FPL,FTL,GL,HSTOT,IE,LPRT,LSBC,PLIM,RL,TEFFL,
     *                 X,Z,ESTORE,ISTORE,KATM,KENV,KSAHA,PS,RS,TS,
     *                 LPULPT)
      APY = AP*LOG(10.0D0)
      TAUY = TAU
      TEFF = 10.0D0**TEFFL
      GLA = GL + LOG10(FPL)
      DO 10 K = 1, 9
         CALL TTAU_SET_ATMOSPHERE(TOLS(K),1,IERR)
         NCALLS = 0
         CALL TTAU_ATMOSPHERE_P(TEFF,GLA,10.0D0**TAUY,ACCKAP,TXZ,
     *     ALP(K),ALNT,IERR)
         IF(IERR.LT.0) ALP(K) = 0.0D0
         NC(K) = NCALLS
   10 CONTINUE
      DO 20 K = 1, 2
         CALL TTAU_SET_ATMOSPHERE(TOLS(4+K),1,IERR)
         NCALLS = 0
         CALL TTAU_ATMOSPHERE(TEFF,GLA,10.0D0**TAUY,ACCKPF,TXZ,AFL(K),
     *     ALNT,D1,D2,D3,D4,D5,IERR)
         IF(IERR.LT.0) AFL(K) = 0.0D0
         NF(K) = NCALLS
   20 CONTINUE
      CALL TTAU_SET_ATMOSPHERE(TTOL,1,IERR)
      WRITE(IUACC,'(1P,4E24.16,9E24.16,9I6,2E24.16,2I6)') TEFF,GLA,
     *  TAUY,APY,ALP,NC,AFL,NF
      FLUSH(IUACC)
      END
c
c  trampedach_yrec.f's TRYKAP, counted.
      SUBROUTINE ACCKAP(ALNP,ALNT,XZ,AKAP,DKDLP,DKDLT,IERR)
      IMPLICIT REAL*8(A-H,O-Z)
      INTEGER IERR
      DIMENSION XZ(3)
      COMMON/TRYACC/NCALLS,IUACC
      NCALLS = NCALLS + 1
      CALL TRYKAP(ALNP,ALNT,XZ,AKAP,DKDLP,DKDLT,IERR)
      END
c
c  For TTAU_ATMOSPHERE: kappa and its derivatives by centred differences
c  (+-0.02 in ln P, +-0.002 in ln T), five calls of TRYKAP; NCALLS
c  counts the library's evaluations.
      SUBROUTINE ACCKPF(ALNP,ALNT,XZ,AKAP,DKDLP,DKDLT,IERR)
      IMPLICIT REAL*8(A-H,O-Z)
      INTEGER IERR
      DIMENSION XZ(3)
      COMMON/TRYACC/NCALLS,IUACC
      PARAMETER(H=0.02D0,HT=0.002D0)
      NCALLS = NCALLS + 1
      CALL TRYKAP(ALNP,ALNT,XZ,AKAP,D1,D2,IOK)
      CALL TRYKAP(ALNP+H,ALNT,XZ,AKP,D1,D2,IOK1)
      CALL TRYKAP(ALNP-H,ALNT,XZ,AKM,D1,D2,IOK2)
      CALL TRYKAP(ALNP,ALNT+HT,XZ,AKTP,D1,D2,IOK3)
      CALL TRYKAP(ALNP,ALNT-HT,XZ,AKTM,D1,D2,IOK4)
      IERR = MAX(IOK,IOK1,IOK2,IOK3,IOK4)
      DKDLP = 0.0D0
      DKDLT = 0.0D0
      IF(IERR.EQ.0) THEN
         DKDLP = LOG(AKP/AKM)/(2.0D0*H)
         DKDLT = LOG(AKTP/AKTM)/(2.0D0*HT)
      ENDIF
      END
