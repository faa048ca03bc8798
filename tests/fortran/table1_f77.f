C     Fortran 77 harness for the compiled-in Table 1 of Paper II (alpha
C     and sigma only) and for the Delaunay triangles. Usage:
C       table1_f77 init      TTAU_INIT('table1') before first use
C       table1_f77 env       with TRAMPEDACH_DATA=table1
C       table1_f77 delaunay  TTAU_SET_TRIANGULATION('delaunay'), no file
C       table1_f77 denv      with TRAMPEDACH_TRIANGULATION=delaunay
C     Run from the repository root (reads data/trampedach2014_table1.dat).
      PROGRAM TABF77
      IMPLICIT DOUBLE PRECISION (A-H,O-Z)
      CHARACTER*256 MSG
      CHARACTER*120 LINE
      CHARACTER*8 MODE, CTYPE
      CALL GETARG(1, MODE)
      IF (MODE .EQ. 'init') THEN
         CALL TTAU_INIT('table1', IERR)
         CALL CHECK(IERR .EQ. 0, 'TTAU_INIT table1')
      ELSE IF (MODE .EQ. 'delaunay') THEN
         CALL TTAU_SET_TRIANGULATION('delaunay', IERR)
         CALL CHECK(IERR .EQ. 0, 'TTAU_SET_TRIANGULATION delaunay')
         CALL TTAU_SET_TRIANGULATION('DELAUNAY', IERR)
         CALL CHECK(IERR .EQ. 0, 'the same again: 0')
         CALL TTAU_SET_TRIANGULATION('routine', IERR)
         CALL CHECK(IERR .EQ. -4, 'another one: -4')
      END IF
C
      IF (MODE .EQ. 'delaunay' .OR. MODE .EQ. 'denv') THEN
C     On the Delaunay triangles of (log10 Teff, log g) alpha at 5000 K,
C     log g 3.97 is 1.84 (a sliver through simulations 8, 16, 12 brings
C     the coolest dwarf's alpha there); on the routine's 1.76.
         CALL ALPHA_INTERP(5000D0, 3.97D0, ALPHA, IERR)
         CALL CHECK(IERR .EQ. 0 .AND. ALPHA .GT. 1.83D0
     &        .AND. ALPHA .LT. 1.86D0, 'Delaunay alpha at 5000 K, 3.97')
         CALL HOPF_Q(5774.501D0, 4.438D0, 1D0, Q, DQ, IERR)
         CALL CHECK(IERR .EQ. 0, 'q from the embedded file')
         CALL TTAU_SET_TRIANGULATION('routine', IERR)
         CALL CHECK(IERR .EQ. -4, 'after the load, another one: -4')
         CALL SUMMARY(3)
         GOTO 99
      END IF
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
      CALL ALPHA_INTERP(5774D0, 4.438D0, ALPHA, IERR)
      CALL CHECK(IERR .EQ. 0 .AND. ALPHA .EQ. 1.764D0, 'Sun alpha')
C
C     No q(tau) in Table 1: -2, NaN, and a message that says so.
      Q = 0D0
      DQ = 0D0
      CALL HOPF_Q(5774D0, 4.438D0, 1D0, Q, DQ, IERR)
      CALL CHECK(IERR .EQ. -2, 'HOPF_Q without table gives -2')
      CALL CHECK(Q .NE. Q .AND. DQ .NE. DQ, 'HOPF_Q outputs are NaN')
      CALL TTAU_ERRMSG(MSG)
      CALL CHECK(INDEX(MSG, 'Table 1 has alpha only') .GT. 0
     &     .AND. INDEX(MSG, 'CALL TTAU_INIT with one') .GT. 0
     &     .AND. INDEX(MSG, 'unset') .EQ. 0
     &     .AND. INDEX(MSG, 'Grid::') .EQ. 0,
     &     'errmsg says why and what to do, and only true things')
      TAU = 0D0
      CALL TAU_OF_T(5774D0, 4.438D0, 6000D0, TAU, IERR)
      CALL CHECK(IERR .EQ. -2 .AND. TAU .NE. TAU,
     &     'TAU_OF_T without table')
      CALL TTAU_INIT('table1', IERR)
      CALL CHECK(IERR .EQ. 0, 'TTAU_INIT of the source in use: 0')
      CALL TTAU_INIT('data/TtauFeH0.dat', IERR)
      CALL CHECK(IERR .EQ. -4, 'TTAU_INIT of another source: -4')
      CALL SUMMARY(9)
   99 CONTINUE
      END
