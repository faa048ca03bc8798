C     Fortran 77 harness for trampedach on the embedded default (Table 1
C     of Trampedach et al. 2014, alpha only): fixed form, implicit typing,
C     no module, plain CALLs, exactly as a legacy stellar code links it.
C     Run from the repository root (reads data/trampedach2014_table1.dat).
C     Built twice by the Makefile: as is (symbols alpha_interp_ ...) and
C     with -fsecond-underscore (symbols alpha_interp__ ...).
      PROGRAM EMBF77
      IMPLICIT DOUBLE PRECISION (A-H,O-Z)
      CHARACTER*256 MSG
      CHARACTER*10 SHORT
      CHARACTER*120 LINE
      CHARACTER*8 WORD, CTYPE
      WORD = 'NaN'
      READ (WORD, *) XNAN
      WORD = 'Inf'
      READ (WORD, *) XINF
C
C     No error yet: the message is blank.
      MSG = 'not touched'
      CALL TTAU_ERRMSG(MSG)
      CALL CHECK(MSG .EQ. ' ', 'errmsg blank before any error')
C
C     The 37 nodes of Table 1: alpha and sigma exactly as published.
      OPEN (UNIT=11, FILE='data/trampedach2014_table1.dat',
     &      STATUS='OLD', IOSTAT=IOS)
      CALL CHECK(IOS .EQ. 0, 'open Table 1')
      NNODE = 0
      NBAD = 0
   10 READ (11, '(A)', END=20) LINE
      IF (LINE(1:1) .EQ. '#') GOTO 10
      READ (LINE, *) ISIM, CTYPE, TEFF, STEFF, GLOG, XMASS,
     &     ATAB, STAB
      NNODE = NNODE + 1
      CALL ALPHA_INTERP(TEFF, GLOG, ALPHA, IERR)
      IF (IERR .NE. 0 .OR. ALPHA .NE. ATAB) NBAD = NBAD + 1
      CALL ALPHA_SIGMA(TEFF, GLOG, SIGMA, IERR)
      IF (IERR .NE. 0 .OR. SIGMA .NE. STAB) NBAD = NBAD + 1
      GOTO 10
   20 CLOSE (11)
      CALL CHECK(NNODE .EQ. 37, '37 simulations in Table 1')
      CALL CHECK(NBAD .EQ. 0, 'alpha and sigma exact at the 37 nodes')
C
C     The Sun, simulation 30.
      CALL ALPHA_INTERP(5774D0, 4.438D0, ALPHA, IERR)
      CALL CHECK(IERR .EQ. 0 .AND. ALPHA .EQ. 1.764D0, 'Sun alpha')
      CALL ALPHA_SIGMA(5774D0, 4.438D0, SIGMA, IERR)
      CALL CHECK(IERR .EQ. 0 .AND. SIGMA .EQ. 0.030D0, 'Sun sigma')
C     Between nodes: inside, between the published extremes.
      CALL ALPHA_INTERP(5500D0, 4.0D0, ALPHA, IERR)
      CALL CHECK(IERR .EQ. 0 .AND. ALPHA .GT. 1.559D0
     &     .AND. ALPHA .LT. 2.05D0, 'alpha between nodes')
C
C     Outside the hull: IERR = 1, a valid value, and a message.
      CALL ALPHA_INTERP(8000D0, 4.4D0, ALPHA, IERR)
      CALL CHECK(IERR .EQ. 1, 'outside gives IERR = 1')
      CALL CHECK(ALPHA .GT. 1.5D0 .AND. ALPHA .LT. 2.1D0,
     &     'outside value is a number')
      CALL TTAU_ERRMSG(MSG)
      CALL CHECK(INDEX(MSG, 'outside the grid') .GT. 0,
     &     'errmsg says outside')
C     Blank-padded to the length of MSG, and cut to a short one.
      L = LEN_TRIM(MSG)
      CALL CHECK(L .GT. 20 .AND. L .LT. 256, 'errmsg length')
      CALL TTAU_ERRMSG(SHORT)
      CALL CHECK(SHORT .EQ. MSG(1:10), 'errmsg cut to CHARACTER*10')
C
C     Invalid arguments: IERR = -1 and NaN outputs.
      ALPHA = 0D0
      CALL ALPHA_INTERP(XNAN, 4.4D0, ALPHA, IERR)
      CALL CHECK(IERR .EQ. -1 .AND. ALPHA .NE. ALPHA, 'NaN Teff')
      ALPHA = 0D0
      CALL ALPHA_INTERP(-5000D0, 4.4D0, ALPHA, IERR)
      CALL CHECK(IERR .EQ. -1 .AND. ALPHA .NE. ALPHA, 'negative Teff')
      SIGMA = 0D0
      CALL ALPHA_SIGMA(5000D0, XINF, SIGMA, IERR)
      CALL CHECK(IERR .EQ. -1 .AND. SIGMA .NE. SIGMA, 'Inf log g')
      CALL TTAU_ERRMSG(MSG)
      CALL CHECK(INDEX(MSG, 'invalid argument: log_g') .GT. 0,
     &     'errmsg names the argument')
      Q = 0D0
      CALL HOPF_Q(5774D0, 4.438D0, 0D0, Q, DQ, IERR)
      CALL CHECK(IERR .EQ. -1 .AND. Q .NE. Q .AND. DQ .NE. DQ,
     &     'tau = 0')
C
C     Q without a Hopf table (the embedded default has alpha only).
      Q = 0D0
      DQ = 0D0
      CALL HOPF_Q(5774D0, 4.438D0, 1D0, Q, DQ, IERR)
      CALL CHECK(IERR .EQ. -2, 'HOPF_Q without table gives -2')
      CALL CHECK(Q .NE. Q .AND. DQ .NE. DQ, 'HOPF_Q outputs are NaN')
      CALL TTAU_ERRMSG(MSG)
      CALL CHECK(INDEX(MSG, 'TtauFeH0.dat') .GT. 0,
     &     'errmsg says how to get TtauFeH0.dat')
      T = 0D0
      CALL T_OF_TAU(5774D0, 4.438D0, 1D0, T, DT, IERR)
      CALL CHECK(IERR .EQ. -2 .AND. T .NE. T .AND. DT .NE. DT,
     &     'T_OF_TAU without table')
      TAU = 0D0
      CALL TAU_OF_T(5774D0, 4.438D0, 6000D0, TAU, IERR)
      CALL CHECK(IERR .EQ. -2 .AND. TAU .NE. TAU,
     &     'TAU_OF_T without table')
C
C     A success leaves the last error's message in place.
      CALL ALPHA_INTERP(5774D0, 4.438D0, ALPHA, IERR)
      CALL TTAU_ERRMSG(MSG)
      CALL CHECK(IERR .EQ. 0 .AND. INDEX(MSG, 'no q(tau)') .GT. 0,
     &     'errmsg keeps the last non-zero IERR')
C
C     Too late to choose a file: the embedded grid is loaded.
      CALL TTAU_INIT('data/TtauFeH0.dat    ', IERR)
      CALL CHECK(IERR .EQ. -4, 'TTAU_INIT after first use gives -4')
      CALL TTAU_ERRMSG(MSG)
      CALL CHECK(INDEX(MSG, 'load data/TtauFeH0.dat:') .GT. 0,
     &     'TTAU_INIT path without trailing blanks')
C
      CALL SUMMARY(1)
      END
