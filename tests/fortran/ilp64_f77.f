C     A legacy code compiled with -fdefault-integer-8 (8-byte INTEGER),
C     linked to libtrampedach_ilp64, on the embedded default.
C     Each check would fail against the LP64 library: it writes 4 bytes of
C     an 8-byte IERR and reads 4 bytes of an 8-byte N.
      PROGRAM ILPF77
      IMPLICIT DOUBLE PRECISION (A-H,O-Z)
      EXTERNAL BIGKAP
      DIMENSION TAU(3), Q(3), DQ(3), TV(3), GV(3), AV(3), IV(3)
      CHARACTER*300 MSG
      CALL CHECK(KIND(IERR) .EQ. 8, 'compiled with 8-byte INTEGER')
C     Success writes all 8 bytes of IERR: 0 over a preset -1.
      IERR = -1
      CALL ALPHA_INTERP(5774.501D0, 4.438D0, ALPHA, IERR)
      CALL CHECK(IERR .EQ. 0 .AND. ALPHA .EQ. 1.76738799D0,
     &     'success writes 0 over a preset -1')
C     An analytic relation, chosen first, for closed-form values.
      CALL TTAU_SET_RELATION('eddington', IERR)
      CALL CHECK(IERR .EQ. 0, 'TTAU_SET_RELATION')
C     An error reads negative.
      IERR = 0
      CALL ALPHA_INTERP(-1D0, 4.438D0, ALPHA, IERR)
      CALL CHECK(IERR .EQ. -1, 'an error code reads negative (-1)')
      CALL TTAU_ERRMSG_LEN(LEN)
      CALL TTAU_ERRMSG(MSG)
      CALL CHECK(LEN .GT. 20 .AND. INDEX(MSG, 'TEFF = -1') .GT. 0,
     &     'TTAU_ERRMSG_LEN and TTAU_ERRMSG')
C     N read as 8 bytes: 3 - 2**32 is negative (its low 4 bytes are 3).
      TAU(1) = 0.1D0
      TAU(2) = 1D0
      TAU(3) = 10D0
      N = 3
      CALL HOPF_Q_VEC(5774D0, 4.438D0, N, TAU, Q, DQ, IERR)
      CALL CHECK(IERR .EQ. 0 .AND. Q(3) .EQ. 2D0/3D0,
     &     'HOPF_Q_VEC with N = 3')
      N = 3 - 4294967296
      CALL HOPF_Q_VEC(5774D0, 4.438D0, N, TAU, Q, DQ, IERR)
      CALL CHECK(IERR .EQ. -1, 'HOPF_Q_VEC reads N as 8 bytes: -1')
C     Per-point IERR at an 8-byte stride.
      TV(1) = 5774D0
      TV(2) = 9000D0
      TV(3) = -1D0
      DO 10 K = 1, 3
         GV(K) = 4.438D0
         IV(K) = 99
   10 CONTINUE
      N = 3
      CALL ALPHA_INTERP_VEC(N, TV, GV, AV, IV)
      CALL CHECK(IV(1) .EQ. 0 .AND. IV(2) .EQ. 1 .AND. IV(3) .EQ. -1,
     &     'ALPHA_INTERP_VEC: one 8-byte IERR per point')
C     The opacity routine's 8-byte IERR: 2**32 has zero low bytes.
      CALL TTAU_ATMOSPHERE(5774D0, 4.438D0, 1D0, BIGKAP, XX, PLN, TLN,
     &     DPT, DPG, DPK, DTT, DTG, IERR)
      CALL CHECK(IERR .EQ. -6, 'KAP''s IERR = 2**32 is read: -6')
      CALL TTAU_VERSION(MAJ, MIN, IPAT)
      CALL CHECK(MAJ .EQ. 0 .AND. MIN .GE. 1 .AND. IPAT .GE. 0,
     &     'TTAU_VERSION in 8-byte integers')
      CALL SUMMARY(10)
      END
C
      SUBROUTINE BIGKAP(PLN, TLN, XX, XKAP, DKP, DKT, IERR)
      IMPLICIT DOUBLE PRECISION (A-H,O-Z)
      XKAP = 0.3D0 + 0*(PLN + TLN + XX)
      DKP = 0D0
      DKT = 0D0
      IERR = 4294967296
      END
