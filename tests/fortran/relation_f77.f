C     Fortran 77 harness for the T(tau) relations and the derivative
C     routines, on the embedded default (the real TtauFeH0.dat). Usage:
C       relation_f77 set     TTAU_SET_RELATION('Eddington') before first use
C       relation_f77 env     with TRAMPEDACH_TTAU=krishna_swamy in the environment
C       relation_f77 badenv  with TRAMPEDACH_TTAU=milne in the environment
      PROGRAM RELF77
      IMPLICIT DOUBLE PRECISION (A-H,O-Z)
      CHARACTER*256 MSG
      CHARACTER*8 MODE
      CALL GETARG(1, MODE)
      TEFF = 5774D0
      GLOG = 4.438D0
C
      IF (MODE .EQ. 'set') THEN
         CALL TTAU_SET_RELATION('Eddington   ', IERR)
         CALL CHECK(IERR .EQ. 0, 'TTAU_SET_RELATION eddington')
         CALL HOPF_Q(TEFF, GLOG, 0.5D0, Q, DQ, IERR)
         CALL CHECK(IERR .EQ. 0 .AND. Q .EQ. 2D0/3D0 .AND. DQ .EQ. 0D0,
     &        'Eddington q = 2/3 with no data file')
         CALL TAU_OF_T(TEFF, GLOG, TEFF, TAU, IERR)
         CALL CHECK(IERR .EQ. 0 .AND. ABS(TAU - 2D0/3D0) .LT. 1D-15,
     &        'Eddington tau_eff = 2/3')
         CALL TTAU_SET_RELATION('EDDINGTON', IERR)
         CALL CHECK(IERR .EQ. 0, 'same relation again: 0')
         CALL TTAU_SET_RELATION('val_c', IERR)
         CALL CHECK(IERR .EQ. -4, 'another relation after use: -4')
         CALL TTAU_ERRMSG(MSG)
         CALL CHECK(INDEX(MSG, 'too late') .GT. 0, 'message: too late')
         CALL TTAU_SET_RELATION('milne', IERR)
         CALL CHECK(IERR .EQ. -1, 'unknown relation: -1')
         CALL TTAU_ERRMSG(MSG)
         CALL CHECK(INDEX(MSG, 'grid, grid_solar, trampedach_solar, '
     &        //'eddington, krishna_swamy, val_c') .GT. 0,
     &        'message lists the valid names')
C        T_OF_TAU_D for a relation that does not depend on (Teff, log g).
         CALL T_OF_TAU_D(TEFF, GLOG, 2D0, T, DTDTAU, DTDTEFF, DTDG,
     &        IERR)
         CALL T_OF_TAU(TEFF, GLOG, 2D0, T2, DT2, IERR2)
         CALL CHECK(IERR .EQ. 0 .AND. T .EQ. T2 .AND. DTDTAU .EQ. DT2,
     &        'T_OF_TAU_D gives T_OF_TAU')
         CALL CHECK(ABS(DTDTEFF - T / TEFF) .LT. 1D-14 .AND.
     &        DTDG .EQ. 0D0, 'dT/dTeff = T/Teff, dT/dlog g = 0')
      ELSE IF (MODE .EQ. 'env') THEN
         TAU = 0.3D0
         CALL HOPF_Q(TEFF, GLOG, TAU, Q, DQ, IERR)
         QKS = 1.39D0 - 0.815D0*EXP(-2.54D0*TAU)
     &        - 0.025D0*EXP(-30D0*TAU)
         CALL CHECK(IERR .EQ. 0 .AND. ABS(Q - QKS) .LT. 1D-15,
     &        'TRAMPEDACH_TTAU=krishna_swamy')
         CALL TTAU_SET_RELATION('eddington', IERR)
         CALL CHECK(IERR .EQ. -4, 'TTAU_SET_RELATION after use: -4')
         CALL TTAU_SET_RELATION('krishna_swamy', IERR)
         CALL CHECK(IERR .EQ. 0, 'the relation in use: 0')
      ELSE IF (MODE .EQ. 'badenv') THEN
         CALL HOPF_Q(TEFF, GLOG, 0.3D0, Q, DQ, IERR)
         CALL CHECK(IERR .EQ. -1 .AND. Q .NE. Q, 'bad TRAMPEDACH_TTAU')
         CALL TTAU_ERRMSG(MSG)
         CALL CHECK(INDEX(MSG, '''milne''') .GT. 0 .AND.
     &        INDEX(MSG, 'val_c') .GT. 0, 'message names it and lists')
         CALL ALPHA_INTERP(5774.501D0, GLOG, ALPHA, IERR)
         CALL CHECK(IERR .EQ. 0 .AND. ALPHA .EQ. 1.76738799D0,
     &        'alpha does not use the relation')
C     An invalid name in the environment fixed nothing: one may be chosen.
         CALL TTAU_SET_RELATION('eddington', IERR)
         CALL CHECK(IERR .EQ. 0, 'TTAU_SET_RELATION after a bad env: 0')
         CALL HOPF_Q(TEFF, GLOG, 0.3D0, Q, DQ, IERR)
         CALL CHECK(IERR .EQ. 0 .AND. Q .EQ. 2D0/3D0, 'then q = 2/3')
      ELSE
         CALL CHECK(.FALSE., 'mode set, env or badenv')
      END IF
C
C     ALPHA_INTERP_D: inside a triangle the partials are the gradient.
      CALL ALPHA_INTERP_D(5300D0, 4.0D0, A, DADT, DADG, IERR)
      CALL ALPHA_INTERP(5300D0, 4.0D0, A2, IERR2)
      CALL CHECK(IERR .EQ. 0 .AND. A .EQ. A2, 'ALPHA_INTERP_D alpha')
      H = 1D-6
      CALL ALPHA_INTERP(5300D0*EXP(H), 4.0D0, AP, IERR)
      CALL ALPHA_INTERP(5300D0*EXP(-H), 4.0D0, AM, IERR)
      CALL CHECK(ABS((AP - AM) / (2*H) - DADT) .LT. 1D-6,
     &     'd alpha / d ln Teff')
      CALL ALPHA_INTERP(5300D0, 4.0D0 + H, AP, IERR)
      CALL ALPHA_INTERP(5300D0, 4.0D0 - H, AM, IERR)
      CALL CHECK(ABS((AP - AM) / (2*H) - DADG) .LT. 1D-6,
     &     'd alpha / d log g')
      CALL ALPHA_INTERP_D(-1D0, 4.0D0, A, DADT, DADG, IERR)
      CALL CHECK(IERR .EQ. -1 .AND. A .NE. A .AND. DADT .NE. DADT
     &     .AND. DADG .NE. DADG, 'ALPHA_INTERP_D bad Teff: NaN')
C
      CALL SUMMARY(1)
      END
