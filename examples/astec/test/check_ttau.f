C     examples/astec/ttau.f against stand-in common blocks (ASTEC's
C     constants in cgs, values of ASTEC's era) for the relation named on
C     the command line, the same one TRAMPEDACH_TTAU names:
C       val_c, eddington: T, q, dq/dtau, d2q/dtau2, dtrs, dtls, dttau
C         against closed forms (VAL-C with MESA's and ASTEC's coefficients);
C       grid: dtrs and dtls against centred differences in ln R and ln L
C         (the embedded TtauFeH0.dat), and the ars <= 0 path;
C       alpha (with TRAMPEDACH_ASTEC_ALPHA = 1.0355): alfa in common/mxlcn/
C         is that factor times ALPHA_INTERP at each star's Teff and log g,
C         untouched by ars <= 0; in the other modes alfa is never touched.
C       metal: the surface [M/H] note (unit 6, checked by the Makefile:
C         one line pair, after the marker line, none for Z = 0.02 or
C         [M/H] = +0.22); T and q do not depend on x and z.
      PROGRAM CHKTTA
      IMPLICIT DOUBLE PRECISION (A-H,O-Z)
      COMMON/CQHOPF/ D2QHPF
      COMMON /FCONST/ PI, EBASE, AMU, AME, CLIGHT, PLANCK, BOLTZM,
     *  CGRAV, AMSUN, ECHAR, ERGEV, SYEAR
      COMMON/CONSTS/ AV,AH,AHE,AZ,AVDA,AVD1,CK1,CK2,EXH,EXHE,EXHEP,
     .  CT,CRHO,CPE,CHE,CA03,CAA,CKH,CAR,ERGEV1,EXHM
      COMMON/MXLCN/ C1,C2,ETAC,PHC,ALFA,TPRFCT,ICONCS,IMXLNG,ITURPR
      CHARACTER*16 REL
      DIMENSION TAUS(6)
      DATA TAUS /1D-4, 0.01D0, 0.3D0, 0.6667D0, 2D0, 20D0/
      PI = 4*ATAN(1D0)
      CLIGHT = 2.997925D10
      CGRAV = 6.67232D-8
      AMSUN = 1.989D33
      CAR = 7.56591D-15
      ALFA = 1.8D0
      CALL GET_COMMAND_ARGUMENT(1, REL)
      IF (REL .EQ. 'alpha') GO TO 50
      IF (REL .EQ. 'metal') GO TO 70
C
C     Before any call with ars > 0, ars = 0 gives q at the Sun's point.
      CALL TTAU(0.3D0, 0D0, 0D0, 0D0, 0.7D0, 0.02D0, T, Q0, DQ0,
     *  DTRS, DTLS, DTTAU)
      CALL HOPF_Q(5774.501D0, 4.438D0, 0.3D0, Q, DQ, IERR)
      CALL CHECK(Q0 .EQ. Q .AND. DQ0 .EQ. DQ,
     *  'ars = 0 before any star: the solar point')
C
C     A star: 1 Msun, log g = 4.3, Teff = 5600 K in ASTEC's constants.
      AMS = AMSUN
      ARS = SQRT(CGRAV*AMS/10D0**4.3D0)
      CTEFF = 0.75/(PI*CLIGHT*CAR)
      ALS = 0.75D0*5600D0**4*ARS**2/CTEFF
      NBAD = 0
      DTRS3 = -0.5D0
      DO 10 K = 1, 6
        TAU = TAUS(K)
        CALL TTAU(TAU, AMS, ARS, ALS, 0.7D0, 0.02D0, T, QH, DQH,
     *    DTRS, DTLS, DTTAU)
        D2Q = D2QHPF
        IF (REL .EQ. 'val_c' .OR. REL .EQ. 'eddington') THEN
          IF (REL .EQ. 'val_c') THEN
            E1 = -.3134D0*EXP(-2.44799995D0*TAU)
            E2 = -.29589999D0*EXP(-30D0*TAU)
            QX = 1.0361D0 + E1 + E2
            DQX = -2.44799995D0*E1 - 30D0*E2
            D2QX = 2.44799995D0**2*E1 + 30D0**2*E2
          ELSE
            QX = 2D0/3D0
            DQX = 0
            D2QX = 0
          END IF
C         ASTEC's own formulas for T and its logarithmic derivatives.
          TX = (CTEFF*ALS*(TAU + QX)/ARS**2)**0.25D0
          DTTX = TAU*(1 + DQX)/(4*(TAU + QX))
          IF (ABS(QH - QX) .GT. 1D-15 .OR. ABS(DQH - DQX) .GT. 1D-14
     *      .OR. ABS(D2Q - D2QX) .GT. 1D-13) NBAD = NBAD + 1
          IF (ABS(T/TX - 1) .GT. 1D-14) NBAD = NBAD + 1
          IF (DTRS .NE. -0.5D0 .OR. DTLS .NE. 0.25D0) NBAD = NBAD + 1
          IF (ABS(DTTAU - DTTX) .GT. 1D-14) NBAD = NBAD + 1
        ELSE
C         Centred differences in ln R and ln L at fixed tau and M.
          H = 1D-5
          CALL TTAU(TAU, AMS, ARS*EXP(H), ALS, 0.7D0, 0.02D0, TU,
     *      QU, DQU, X1, X2, X3)
          CALL TTAU(TAU, AMS, ARS*EXP(-H), ALS, 0.7D0, 0.02D0, TD,
     *      QD, DQD, X1, X2, X3)
          FDR = (LOG(TU) - LOG(TD))/(2*H)
          CALL TTAU(TAU, AMS, ARS, ALS*EXP(H), 0.7D0, 0.02D0, TU,
     *      QU, DQU, X1, X2, X3)
          CALL TTAU(TAU, AMS, ARS, ALS*EXP(-H), 0.7D0, 0.02D0, TD,
     *      QD, DQD, X1, X2, X3)
          FDL = (LOG(TU) - LOG(TD))/(2*H)
          IF (ABS(DTRS - FDR) .GT. 1D-7 .OR. ABS(DTLS - FDL) .GT. 1D-7)
     *      THEN
            NBAD = NBAD + 1
            WRITE (*, *) 'tau', TAU, DTRS, FDR, DTLS, FDL
          END IF
C         q depends on the star here: dtrs is not -1/2 at every depth.
          IF (K .EQ. 3) DTRS3 = DTRS
        END IF
   10 CONTINUE
      CALL CHECK(NBAD .EQ. 0, 'T, q, derivatives at six depths')
      IF (REL .EQ. 'grid') CALL CHECK(ABS(DTRS3 + 0.5D0) .GT. 1D-4,
     *  'grid: q moves with R, so dtrs differs from -1/2')
C
C     ars = 0 after the star: q at the star's (Teff, log g).
      CALL TTAU(0.3D0, AMS, ARS, ALS, 0.7D0, 0.02D0, T, QS, DQS,
     *  DTRS, DTLS, DTTAU)
      D2QS = D2QHPF
      CALL TTAU(0.3D0, 0D0, 0D0, 0D0, 0.7D0, 0.02D0, T, Q0, DQ0,
     *  DTRS, DTLS, DTTAU)
      CALL CHECK(Q0 .EQ. QS .AND. DQ0 .EQ. DQS .AND. D2QHPF .EQ. D2QS,
     *  'ars = 0: q of the latest star')
C     tau < 0 is tau = 0, as in ASTEC.
      CALL TTAU(-1D0, AMS, ARS, ALS, 0.7D0, 0.02D0, T, QN, DQN,
     *  DTRS, DTLS, DTTAU)
      TX = (CTEFF*ALS*QN/ARS**2)**0.25D0
      CALL CHECK(DTTAU .EQ. 0 .AND. ABS(T/TX - 1) .LT. 1D-14,
     *  'tau < 0 taken as 0')
      CALL CHECK(ALFA .EQ. 1.8D0,
     *  'without TRAMPEDACH_ASTEC_ALPHA the input alfa stands')
      CALL SUMMARY(5)
      STOP
C
C     alfa per model: the factor times ALPHA_INTERP at (Teff, log g).
   50 CALL TTAU(0.3D0, 0D0, 0D0, 0D0, 0.7D0, 0.02D0, T, Q0, DQ0,
     *  DTRS, DTLS, DTTAU)
      CALL CHECK(ALFA .EQ. 1.8D0, 'ars = 0 leaves alfa')
      CTEFF = 0.75/(PI*CLIGHT*CAR)
      DO 60 K = 1, 3
C       the Sun, a K dwarf, and a star outside the grid (IERR = 1)
        IF (K .EQ. 1) THEN
          TEFF = 5772D0
          GLOG = 4.438D0
        ELSE IF (K .EQ. 2) THEN
          TEFF = 4500D0
          GLOG = 4.6D0
        ELSE
          TEFF = 3700D0
          GLOG = 4.8D0
        END IF
        AMS = AMSUN
        ARS = SQRT(CGRAV*AMS/10D0**GLOG)
        ALS = 0.75D0*TEFF**4*ARS**2/CTEFF
        CALL TTAU(0.5D0, AMS, ARS, ALS, 0.7D0, 0.02D0, T, QH, DQH,
     *    DTRS, DTLS, DTTAU)
        CALL ALPHA_INTERP(TEFF, GLOG, ALPHA, IERR)
        CALL CHECK(ABS(ALFA/(1.0355D0*ALPHA) - 1) .LT. 1D-12 .AND.
     *    IERR .EQ. MERGE(1, 0, K .EQ. 3),
     *    'alfa = 1.0355 ALPHA_INTERP(Teff, log g)')
C       The interior's calls (ars = 0) leave it.
        A1 = ALFA
        CALL TTAU(0.3D0, 0D0, 0D0, 0D0, 0.7D0, 0.02D0, T, Q0, DQ0,
     *    DTRS, DTLS, DTTAU)
        CALL CHECK(ALFA .EQ. A1, 'ars = 0 leaves alfa')
   60 CONTINUE
      CALL SUMMARY(7)
      STOP
C
C     The metallicity note: the Sun's star at X = 0.70 with Z = 0.02
C     ([M/H] = +0.07), 0.0285 (+0.22) and, after the marker, 0.004
C     (-0.63, the note), 0.001 and 0.1 (reported once: no more notes).
   70 AMS = AMSUN
      ARS = SQRT(CGRAV*AMS/10D0**4.438D0)
      CTEFF = 0.75/(PI*CLIGHT*CAR)
      ALS = 0.75D0*5772D0**4*ARS**2/CTEFF
      CALL TTAU(0.5D0, AMS, ARS, ALS, 0.7D0, 0.02D0, T0, Q0, DQ0,
     *  DTRS, DTLS, DTTAU)
      CALL TTAU(0.5D0, AMS, ARS, ALS, 0.7D0, 0.0285D0, T, Q, DQ,
     *  DTRS, DTLS, DTTAU)
      CALL CHECK(T .EQ. T0 .AND. Q .EQ. Q0 .AND. DQ .EQ. DQ0,
     *  'Z = 0.0285: T and q as at Z = 0.02')
      WRITE (*, '(A)') ' -- a metal-poor star'
      NBAD = 0
      DO 80 K = 1, 3
        Z = MERGE(0.004D0, MERGE(0.001D0, 0.1D0, K .EQ. 2), K .EQ. 1)
        CALL TTAU(0.5D0, AMS, ARS, ALS, 0.7D0, Z, T, Q, DQ,
     *    DTRS, DTLS, DTTAU)
        IF (T .NE. T0 .OR. Q .NE. Q0 .OR. DQ .NE. DQ0) NBAD = NBAD + 1
C       The interior's calls (ars = 0) pass the local Z: no note.
        CALL TTAU(0.3D0, 0D0, 0D0, 0D0, 0.7D0, Z, T, Q, DQ,
     *    DTRS, DTLS, DTTAU)
   80 CONTINUE
      CALL CHECK(NBAD .EQ. 0,
     *  'Z = 0.004, 0.001, 0.1: T and q as at Z = 0.02')
      CALL SUMMARY(2)
      END
