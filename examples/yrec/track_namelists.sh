#!/bin/sh
# examples/yrec/track_namelists.sh TREE MASS: the namelist pair of a track
# of MASS (0800 for 0.8 Msun, 1200 for 1.2 Msun: the name of one of the tree's
# deuterium-birthline models input/models/dbl/mMASSgs98z018804_Dbl.first),
# made from YREC's own solar test case (testsuite/solar/Test_solar_yaleeos),
# changed only in the starting model, the output names, and the end of the
# run: 10 Gyr or central X = 1e-3, whichever comes first. Written to
# TREE/testsuite/tracks/Track_mMASS.nml1 and .nml2; run there as
#   cd TREE/testsuite/tracks && ../../src/yrec_trampedach Track_mMASS.nml1 Track_mMASS.nml2
set -e
if [ $# -ne 2 ] || [ ! -f "$1/testsuite/solar/Test_solar_yaleeos.nml1" ]; then
  echo "usage: $0 TREE MASS    (MASS as in TREE/input/models/dbl/mMASSgs98z018804_Dbl.first)" >&2
  exit 1
fi
TREE=$1 M=$2
[ -f "$TREE/input/models/dbl/m${M}gs98z018804_Dbl.first" ] || { echo "no $TREE/input/models/dbl/m${M}gs98z018804_Dbl.first" >&2; exit 1; }
OUT=$TREE/testsuite/tracks
mkdir -p "$OUT/output"
sed -e "s#^ *FFIRST *=.*# FFIRST = \"../../input/models/dbl/m${M}gs98z018804_Dbl.first\"#" \
    -e "s#output/Test_solar_yaleeos#output/Track_m${M}#g" \
    -e "s#^ *ENDAGE(2) *=.*# ENDAGE(2) = 10.0D9#" \
    -e "s#^ *! *END_XCEN(2) *= *0\.0001 *# END_XCEN(2) = 1.0D-3 #" \
    "$TREE/testsuite/solar/Test_solar_yaleeos.nml1" > "$OUT/Track_m$M.nml1"
cp "$TREE/testsuite/solar/Test_solar_yaleeos.nml2" "$OUT/Track_m$M.nml2"
grep -n "FFIRST\|ENDAGE(2)\|END_XCEN(2)\|FTRACK" "$OUT/Track_m$M.nml1" | grep -v "^[0-9]*: *!"
