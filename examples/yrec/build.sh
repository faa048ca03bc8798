#!/bin/sh
# examples/yrec/build.sh TREE: build YREC's own TREE/src/yrec as YREC's
# Makefile does, and beside it TREE/src/yrec_trampedach, the same program
# with its surface from trampedach (trampedach_yrec.f here, linked ahead of
# YREC's objects). See docs/yrec.md.
#
#   FC        the Fortran compiler (default gfortran), as YREC's Makefile
#   TARGET    YREC's Makefile target (default release)
#   TRAMPEDACH_LIBDIR  where libtrampedach.so is (default: this
#             repository's target/release, built with 'make lib' if absent)
#
# Changes to the user's tree, each said on stdout: the LROT fix in
# src/main.f (YREC's check "LROT set to TRUE, but OMEGA(1) = 0" forgets to
# test LROT, so every non-rotating run stops), and the build's own files
# (src/*.o from YREC's Makefile; src/trampedach/ holding libyrec.a and
# trampedach_yrec.o; src/yrec_trampedach).
set -e
if [ $# -ne 1 ] || [ ! -f "$1/src/main.f" ]; then
  echo "usage: $0 TREE    (TREE: a YREC tree, with TREE/src/main.f)" >&2
  exit 1
fi
TREE=$(cd "$1" && pwd)
SRC=$TREE/src
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
FC=${FC:-gfortran}
TARGET=${TARGET:-release}
LIBDIR=${TRAMPEDACH_LIBDIR:-$ROOT/target/release}
for tool in "$FC" make objcopy ar; do
  command -v "$tool" > /dev/null || { echo "build.sh: $tool not found" >&2; exit 1; }
done

# 1. The interfaces trampedach_yrec.f was written for: the argument lists
#    of YREC's routines it replaces or calls, and the common blocks it
#    shares. A tree where one differs is refused rather than miscompiled.
stmt() {  # the statement starting with $2 in file $1, blanks and case removed
  awk -v key="$2" '
    /^[Cc*!]/ { next }
    on && /^     [^ ]/ { s = s substr($0, 7); next }
    on { exit }
    index(toupper($0), toupper(key)) == 7 { on = 1; s = substr($0, 7) }
    END { gsub(/!.*$/, "", s); gsub(/[ \t]/, "", s); print toupper(s) }' "$1"
}
check() {
  got=$(stmt "$SRC/$1" "$2")
  [ "$got" = "$3" ] || { echo "build.sh: $1: '$2' is not what trampedach_yrec.f expects:" >&2;
    echo "  expected $3" >&2; echo "  found    $got" >&2; exit 1; }
}
check envint.f 'SUBROUTINE ENVINT' 'SUBROUTINEENVINT(B,FPL,FTL,GL,HSTOT,IE,LPRT,LSBC,PLIM,RL,TEFFL,X,Z,ESTORE,ISTORE,KATM,KENV,KSAHA,PS,RS,TS,LPULPT)'
check surfp.f 'SUBROUTINE SURFP' 'SUBROUTINESURFP(TEFFL,GL,LPRT)'
check wrtout.f 'SUBROUTINE WRTOUT' 'SUBROUTINEWRTOUT(HCOMP,HD,HL,HP,HR,HS,HS1,HT,LC,M,MODEL,DAGE,DDAGE,SMASS,TEFFL,BL,GL,LSHELL,JXBEG,JXMID,JXEND,JCORE,JENV,TLUMX,TRIT,TRIL,PS,TS,RS,CFENV,FTRI,HSTOT,OMEGA,LPUNCH,FP,FT,ETA2,R0,HJM,HI,SJTOT,SKEROT,HS2)'
check eqstat.f 'SUBROUTINE EQSTAT' 'SUBROUTINEEQSTAT(TL,T,PL,P,DL,D,X,Z,BETA,BETAI,BETA14,FXION,RMU,AMU,EMU,ETA,QDT,QDP,QCP,DELA,QDTT,QDTP,QAT,QAP,QCPT,QCPP,LDERIV,LATMO,KSAHA)'
check meqos.f 'SUBROUTINE MEQOS' 'SUBROUTINEMEQOS(T10,T,P10,P,D10,D,XC,Z,BETA,BETAI,BETA14,FXION,RMU,AMU,EMU,ETA,QDT,QDP,QCP,DELA,QDTT,QDPT,QAT,QAP,QCPT,QCPP)'
check getopac.f 'SUBROUTINE GETOPAC' 'SUBROUTINEGETOPAC(DL,TL,X,Z,O,OL,QOD,QOT,FXION)'
check surfp.f 'COMMON/ATMPRT/' 'COMMON/ATMPRT/TAU,AP,AT,AD,AO,AFXION(3)'
check envint.f 'COMMON/ATMOS/' 'COMMON/ATMOS/HRAS,KTTAU,KTTAU0,LTTAU'
check tpgrad.f 'COMMON/CONST3/' 'COMMON/CONST3/CDELRL,CMIXL,CMIXL2,CMIXL3,CLNDP,CSECYR'
check tpgrad.f 'COMMON/CONST2/' 'COMMON/CONST2/CGAS,CA3,CA3L,CSIG,CSIGL,CGL,CMKH,CMKHN'
check tpgrad.f 'COMMON/LUOUT/' 'COMMON/LUOUT/ILAST,IDEBUG,ITRACK,ISHORT,IMILNE,IMODPT,ISTOR,IOWR'
check envint.f 'COMMON/MHD/' 'COMMON/MHD/LMHD,IOMHD1,IOMHD2,IOMHD3,IOMHD4,IOMHD5,IOMHD6,IOMHD7,IOMHD8'
check main.f 'COMMON/THEAGE/' 'COMMON/THEAGE/DAGE'
check envint.f 'COMMON/INTATM/' 'COMMON/INTATM/ATMERR,ATMD0,ATMBEG,ATMMIN,ATMMAX'

# 2. YREC's own bug, fixed in the user's tree (and said so).
if grep -q 'IF(OMEGA(1) \.EQ\. 0) THEN' "$SRC/main.f"; then
  sed -i.orig 's/IF(OMEGA(1) \.EQ\. 0) THEN/IF(LROT .AND. OMEGA(1) .EQ. 0) THEN/' "$SRC/main.f"
  echo "build.sh: applied the LROT fix to $SRC/main.f (IF(OMEGA(1) .EQ. 0) ->" \
       "IF(LROT .AND. OMEGA(1) .EQ. 0), lines $(grep -n 'LROT .AND. OMEGA(1)' "$SRC/main.f" | cut -d: -f1 | tr '\n' ' ')); the original is main.f.orig"
fi

# 3. YREC's own program, as its Makefile builds it.
echo "build.sh: make -C $SRC $TARGET (YREC's Makefile: $SRC/yrec)"
make -C "$SRC" FC="$FC" -j2 "$TARGET" > "$SRC/build_yrec.log" 2>&1 \
  || { tail -20 "$SRC/build_yrec.log"; echo "build.sh: YREC's make failed (log: $SRC/build_yrec.log)" >&2; exit 1; }

# 4. The library.
if [ ! -f "$LIBDIR/libtrampedach.so" ]; then
  echo "build.sh: no $LIBDIR/libtrampedach.so: make lib in $ROOT"
  make -C "$ROOT" lib
fi

# 5. YREC's objects but main.o in libyrec.a, with YREC's ENVINT and WRTOUT
#    renamed YREC_ENVINT and YREC_WRTOUT (their definitions only), so that
#    trampedach_yrec.f's ENVINT and WRTOUT, which call them, take their
#    place; its SURFP, given before the archive, is linked instead of
#    YREC's surfp.o.
OUT=$SRC/trampedach
rm -rf "$OUT" && mkdir -p "$OUT"
for o in "$SRC"/*.o; do
  case $(basename "$o") in
    main.o) ;;
    envint.o) objcopy --redefine-sym envint_=yrec_envint_ "$o" "$OUT/envint.o" ;;
    wrtout.o) objcopy --redefine-sym wrtout_=yrec_wrtout_ "$o" "$OUT/wrtout.o" ;;
    *) cp "$o" "$OUT/" ;;
  esac
done
(cd "$OUT" && ar rcs libyrec.a $(ls *.o) && rm -f $(ls *.o))
$FC -O2 -std=legacy -c -o "$OUT/trampedach_yrec.o" "$HERE/trampedach_yrec.f"
$FC -o "$SRC/yrec_trampedach" "$SRC/main.o" "$OUT/trampedach_yrec.o" "$OUT/libyrec.a" \
  -L"$LIBDIR" -ltrampedach -Wl,-rpath,"$LIBDIR"
echo "build.sh: $SRC/yrec (YREC's own) and $SRC/yrec_trampedach (its surface from trampedach)"
echo "  run either as YREC runs: cd $TREE/testsuite/solar && ../../src/yrec_trampedach Test_solar_yaleeos.nml1 Test_solar_yaleeos.nml2"
