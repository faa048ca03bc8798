C     Fortran 77 harness for trampedach on the embedded default: the real
C     TtauFeH0.dat of Trampedach et al. (2014), compiled in, with no file
C     and no environment variable; fixed form, implicit typing, no module,
C     plain CALLs, exactly as a legacy stellar code links it. Run from the
C     repository root (reads data/TtauFeH0.dat with the formats of the
C     routine distributed with the paper, as the reference). Built three
C     times by the Makefile: as is (symbols alpha_interp_ ...), with
C     -fsecond-underscore (alpha_interp__ ...) and statically.
      PROGRAM EMBF77
      IMPLICIT DOUBLE PRECISION (A-H,O-Z)
      PARAMETER (NS = 37, NT = 82)
      DIMENSION TEFFS(NS), GLOGS(NS), FEH(NS), ALPH(NS), SALPH(NS)
      DIMENSION ROW(NS + 1)
      CHARACTER*256 MSG
      CHARACTER*10 SHORT
      CHARACTER*8 WORD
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
C     The file's header, read as the routine reads it.
      OPEN (UNIT=11, FILE='data/TtauFeH0.dat', STATUS='OLD', IOSTAT=IOS)
      CALL CHECK(IOS .EQ. 0, 'open data/TtauFeH0.dat')
      READ (11, '(12X,2I12)') MT, MS
      CALL CHECK(MT .EQ. NT .AND. MS .EQ. NS, 'counts 82 37 on line 1')
      READ (11, '(12X,37F12.3)') TEFFS
      READ (11, '(12X,37F12.3)') GLOGS
      READ (11, '(12X,37F12.3)') FEH
      READ (11, '(12X,37F12.3)') ALPH
      READ (11, '(12X,37F12.3)') SALPH
C     The 37 nodes: alpha and sigma exactly the file's, IERR 0.
      NBAD = 0
      DO 10 K = 1, NS
         CALL ALPHA_INTERP(TEFFS(K), GLOGS(K), ALPHA, IERR)
         IF (IERR .NE. 0 .OR. ALPHA .NE. ALPH(K)) NBAD = NBAD + 1
         CALL ALPHA_SIGMA(TEFFS(K), GLOGS(K), SIGMA, IERR)
         IF (IERR .NE. 0 .OR. SIGMA .NE. SALPH(K)) NBAD = NBAD + 1
   10 CONTINUE
      CALL CHECK(NBAD .EQ. 0, 'alpha and sigma exact at the 37 nodes')
C     q at every tabulated depth of the Sun (column 2): the file's row,
C     to the rounding of 10**x.
      NBAD = 0
      DO 20 I = 1, NT
         READ (11, '(38F12.8)') ROW
         TAU = 10D0**ROW(1)
         CALL HOPF_Q(TEFFS(2), GLOGS(2), TAU, Q, DQ, IERR)
         IF (IERR .NE. 0 .OR. ABS(Q - ROW(3)) .GT. 1D-14) NBAD = NBAD+1
   20 CONTINUE
      CLOSE (11)
      CALL CHECK(NBAD .EQ. 0, 'q of the Sun at its 82 depths')
C
C     The Sun, simulation 30: the file's alpha, and T = Teff at tau_eff.
      CALL ALPHA_INTERP(5774.501D0, 4.438D0, ALPHA, IERR)
      CALL CHECK(IERR .EQ. 0 .AND. ALPHA .EQ. 1.76738799D0, 'Sun alpha')
      CALL TAU_OF_T(5774.501D0, 4.438D0, 5774.501D0, TAU, IERR)
      CALL T_OF_TAU(5774.501D0, 4.438D0, TAU, T, DT, IERR2)
      CALL CHECK(IERR .EQ. 0 .AND. ABS(TAU - 0.5189D0) .LT. 1D-4
     &     .AND. ABS(T - 5774.501D0) .LT. 1D-9, 'Sun tau_eff')
C     Between nodes: inside, between the file's extremes.
      CALL ALPHA_INTERP(5500D0, 4.0D0, ALPHA, IERR)
      CALL CHECK(IERR .EQ. 0 .AND. ALPHA .GT. 1.55D0
     &     .AND. ALPHA .LT. 2.06D0, 'alpha between nodes')
C
C     Outside the grid: IERR = 1, a valid value, and a message.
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
      CALL CHECK(INDEX(MSG, 'invalid argument: LOGG') .GT. 0,
     &     'errmsg names the argument')
      Q = 0D0
      CALL HOPF_Q(5774D0, 4.438D0, 0D0, Q, DQ, IERR)
      CALL CHECK(IERR .EQ. -1 .AND. Q .NE. Q .AND. DQ .NE. DQ,
     &     'tau = 0')
C
C     A success leaves the last error's message in place.
      CALL ALPHA_INTERP(5774D0, 4.438D0, ALPHA, IERR)
      CALL TTAU_ERRMSG(MSG)
      CALL CHECK(IERR .EQ. 0 .AND. INDEX(MSG, 'TAU = 0') .GT. 0,
     &     'errmsg keeps the last non-zero IERR')
C
C     Too late to choose a file or triangles: the embedded grid is loaded.
      CALL TTAU_INIT('data/TtauFeH0.dat    ', IERR)
      CALL CHECK(IERR .EQ. -4, 'TTAU_INIT after first use gives -4')
      CALL TTAU_ERRMSG(MSG)
      CALL CHECK(INDEX(MSG, 'load data/TtauFeH0.dat:') .GT. 0,
     &     'TTAU_INIT path without trailing blanks')
      CALL TTAU_SET_TRIANGULATION('routine', IERR)
      CALL CHECK(IERR .EQ. 0, 'the triangulation in use: 0')
      CALL TTAU_SET_TRIANGULATION('Delaunay  ', IERR)
      CALL CHECK(IERR .EQ. -4, 'another triangulation after use: -4')
      CALL TTAU_SET_TRIANGULATION('voronoi', IERR)
      CALL CHECK(IERR .EQ. -1, 'unknown triangulation: -1')
      CALL TTAU_ERRMSG(MSG)
      CALL CHECK(INDEX(MSG, 'routine, delaunay') .GT. 0,
     &     'the message lists the triangulations')
C
      CALL SUMMARY(1)
      END
