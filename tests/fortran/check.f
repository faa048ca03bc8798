C     The pass/fail bookkeeping shared by the Fortran test programs:
C     CALL CHECK(OK, NAME) counts one check and names a failure;
C     CALL SUMMARY(NMIN) prints 'N passed, M failed' and stops with
C     status 1 on any failure or on fewer than NMIN checks.
      SUBROUTINE CHECK(OK, NAME)
      LOGICAL OK
      CHARACTER*(*) NAME
      COMMON /COUNT/ NPASS, NFAIL
      IF (OK) THEN
         NPASS = NPASS + 1
      ELSE
         NFAIL = NFAIL + 1
         WRITE (*, '(2A)') 'FAIL: ', NAME
      END IF
      END
C
      SUBROUTINE SUMMARY(NMIN)
      INTEGER NMIN
      COMMON /COUNT/ NPASS, NFAIL
      WRITE (*, '(I0, A, I0, A)') NPASS, ' passed, ', NFAIL, ' failed'
      IF (NFAIL .NE. 0 .OR. NPASS .LT. NMIN) STOP 1
      END
C
      BLOCK DATA COUNT0
      COMMON /COUNT/ NPASS, NFAIL
      DATA NPASS, NFAIL /0, 0/
      END
