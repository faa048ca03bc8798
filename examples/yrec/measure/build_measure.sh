#!/bin/sh
# examples/yrec/measure/build_measure.sh TREE: after ../build.sh TREE, the
# two measurement programs of docs/yrec.md (Measurements), beside YREC's:
#   TREE/src/yrec_atm_accuracy  YREC's own atmosphere against the library's
#                               (atm_accuracy.f; atm_accuracy.py reads its file)
#   TREE/src/yrec_mlt_thick     envelopes with YREC's MLT and with its
#                               optical-thickness term in the thick limit
#                               (mlt_thick.f; mlt_thick.py reads fort.80)
# The second needs a copy of YREC's TPGRAD with a switch: made here by sed
# from TREE/src/tpgrad.f into TREE/src/trampedach/tpgrad_thick.f (the user's
# tree, not this repository), three insertions, each checked.
set -e
if [ $# -ne 1 ] || [ ! -f "$1/src/tpgrad.f" ]; then
  echo "usage: $0 TREE    (TREE: a YREC tree built by examples/yrec/build.sh)" >&2
  exit 1
fi
TREE=$(cd "$1" && pwd)
SRC=$TREE/src
OUT=$SRC/trampedach
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../../.." && pwd)
FC=${FC:-gfortran}
LIBDIR=${TRAMPEDACH_LIBDIR:-$ROOT/target/release}
[ -f "$OUT/libyrec.a" ] && [ -f "$OUT/trampedach_yrec.o" ] || { echo "build_measure.sh: run examples/yrec/build.sh $1 first" >&2; exit 1; }
LINK="-L$LIBDIR -ltrampedach -Wl,-rpath,$LIBDIR"
# trampedach_yrec.f's routines, its ENVINT weak: the programs' own ENVINT wins.
objcopy --weaken-symbol=envint_ "$OUT/trampedach_yrec.o" "$OUT/trampedach_yrec_weak.o"
$FC -O2 -std=legacy -c -o "$OUT/atm_accuracy.o" "$HERE/atm_accuracy.f"
$FC -o "$SRC/yrec_atm_accuracy" "$SRC/main.o" "$OUT/atm_accuracy.o" "$OUT/trampedach_yrec_weak.o" "$OUT/libyrec.a" $LINK
# TPGRAD with COMMON/TRYTHK/ITHICK: PHIPHI = 1/(CMIXL2*PHI2) (the thick limit
# of 1/(1 + CMIXL2*PHI2)) and its derivative term 2 when ITHICK = 1; DSMAX
# the largest DDEL = del - del_ad, DSPMAX its log P.
sed -e '/^      DATA VTOL\/1.0D-10\//i\      COMMON/TRYTHK/DSMAX,DSPMAX,ITHICK' \
    -e '/^      PHIPHI = 1.0D0\/(1.0D0 + CMIXL2\*PHI2)/a\      IF(ITHICK.EQ.1) PHIPHI = 1.0D0/(CMIXL2*PHI2)' \
    -e '/^       TEMP1 = 2.0D0\*CMIXL2\*PHI2\*PHIPHI/a\       IF(ITHICK.EQ.1) TEMP1 = 2.0D0' \
    -e '/^      DEL = DELA + DDEL/a\      IF(DDEL.GT.DSMAX) DSPMAX = PL\n      DSMAX = MAX(DSMAX,DDEL)' \
    "$SRC/tpgrad.f" > "$OUT/tpgrad_thick.f"
for line in 'COMMON/TRYTHK/' 'IF(ITHICK.EQ.1) PHIPHI' 'IF(ITHICK.EQ.1) TEMP1' 'DSMAX = MAX'; do
  [ "$(grep -c "$line" "$OUT/tpgrad_thick.f")" = 1 ] || { echo "build_measure.sh: $SRC/tpgrad.f is not the TPGRAD this was written for ($line)" >&2; exit 1; }
done
$FC -O3 -ffixed-line-length-132 -c -o "$OUT/tpgrad_thick.o" "$OUT/tpgrad_thick.f"
$FC -O2 -std=legacy -c -o "$OUT/mlt_thick.o" "$HERE/mlt_thick.f"
$FC -o "$SRC/yrec_mlt_thick" "$SRC/main.o" "$OUT/mlt_thick.o" "$OUT/trampedach_yrec_weak.o" "$OUT/tpgrad_thick.o" "$OUT/libyrec.a" $LINK
echo "build_measure.sh: $SRC/yrec_atm_accuracy and $SRC/yrec_mlt_thick"
