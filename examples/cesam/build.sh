#!/bin/sh
# examples/cesam/build.sh TREE: build CESAM2k's own TREE/build/cesam2k and,
# beside it, TREE/build/cesam2k_trampedach: the same program with one more
# T(tau) law, 'trampedach' (trampedach_cesam.f here), answered by
# libtrampedach. A namelist file runs with either; NOM_TDETAU = 'trampedach'
# in NL_ATM selects the law. See docs/cesam.md.
#
#   TREE      a CESAM2k tree: TREE/src holds CESAM2k's sources (src/cesam of
#             ester-project/ester, branch evo)
#   FC        the Fortran compiler (default gfortran)
#   FFLAGS    default -O2 -ffixed-line-length-132 -fallow-argument-mismatch -w
#   TRAMPEDACH_LIBDIR  where libtrampedach.so is (default: this
#             repository's target/release, built with 'make lib' if absent)
#
# TREE/src is read, never written. What is written, each said on stdout:
#   TREE/build/            CESAM's modules, libcesam2k.a and cesam2k, compiled
#                          as CESAM's modules are, one by one in dependency
#                          order (kept when newer than every TREE/src/*.f)
#   TREE/build/trampedach/ copies of two CESAM files changed by this script
#                          (tdetau.f with a CASE ('tramp') calling the law,
#                          mod_atm.f with INCLUDE 'trampedach_cesam.f' after
#                          INCLUDE 'tdetau.f'), a copy of trampedach_cesam.f,
#                          their mod_atm.o, and libcesam2k_trampedach.a:
#                          libcesam2k.a with that mod_atm.o in place of
#                          CESAM's (the module's public interface is CESAM's)
#   TREE/build/cesam2k_trampedach   linked with -ltrampedach
#
# build.sh --check TREE only checks TREE/src (step 1) and writes nothing.
set -e
CHECK_ONLY=
if [ "$1" = --check ]; then CHECK_ONLY=1; shift; fi
if [ $# -ne 1 ] || [ ! -f "$1/src/tdetau.f" ] || [ ! -f "$1/src/mod_atm.f" ]; then
  echo "usage: $0 [--check] TREE    (TREE: a CESAM2k tree, with TREE/src/tdetau.f and TREE/src/mod_atm.f)" >&2
  exit 1
fi
TREE=$(cd "$1" && pwd)
SRC=$TREE/src
B=$TREE/build
OUT=$B/trampedach
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
FC=${FC:-gfortran}
FFLAGS=${FFLAGS:--O2 -ffixed-line-length-132 -fallow-argument-mismatch -w}
LIBDIR=${TRAMPEDACH_LIBDIR:-$ROOT/target/release}
for tool in awk sed tr grep; do
  command -v "$tool" > /dev/null || { echo "build.sh: $tool not found" >&2; exit 1; }
done

# 1. What trampedach_cesam.f relies on, checked in CESAM's sources before
#    anything is written: a tree where one differs is refused.
#    flat FILE: its statements one per line, continuation lines joined,
#    comments, blanks and tabs removed, lower case (CESAM's files mix tab
#    and column-6 continuation lines).
flat() {
  LC_ALL=C tr -d '\r' < "$1" | LC_ALL=C tr '\200-\377' '?' | awk '
    /^[cC*!]/ { next }
    /^\t[1-9]/ || /^     [^ 0]/ { s = s substr($0, (substr($0, 1, 1) == "\t") ? 3 : 7); next }
    { if (s != "") print s; s = $0 }
    END { if (s != "") print s }' | sed 's/!.*$//' | tr -d ' \t' | tr 'A-Z' 'a-z'
}
need() {  # need FILE TEXT WHAT: FILE has a statement containing TEXT
  flat "$SRC/$1" | grep -qF -- "$2" || {
    echo "build.sh: $SRC/$1 is not what trampedach_cesam.f was written for:" >&2
    echo "  no statement with '$2' ($3)" >&2; exit 1; }
}
LAWARGS='(tau,teff,grav,t,dtsdtau,dtsdteff,dtsdg,ro_ext,dro_grav,dro_teff,f_tau,df_tau,d2f_tau)'
need tdetau.f "subroutinetdetau$LAWARGS" "the law interface"
need tdetau.f "callroger$LAWARGS" "the call of a law taking g"
need tdetau.f 'nom_reduit=nom_tdetau(1:5)' "the dispatch on the name's first 5 letters"
need tdetau.f 'selectcase(nom_reduit)' "the dispatch"
flat "$SRC/tdetau.f" | grep -v '^$' | grep -A1 "^callroger(" | tail -n 1 | grep -qx 'casedefault' || {
  echo "build.sh: $SRC/tdetau.f: the dispatch's CASE DEFAULT does not follow CASE ('roger')" >&2; exit 1; }
if flat "$SRC/tdetau.f" | grep -q "^case('tramp')"; then
  echo "build.sh: $SRC/tdetau.f already has a CASE ('tramp'): use CESAM's sources as distributed" >&2; exit 1
fi
need roger.f "subroutineroger$LAWARGS" "the law interface with g"
member() {  # member FILE DECL NAME WHAT: NAME is in a declaration starting DECL
  flat "$SRC/$1" | grep -F -- "$2" | grep -q -- "\(::\|,\)$3\([,=]\|\$\)" || {
    echo "build.sh: $SRC/$1 is not what trampedach_cesam.f was written for:" >&2
    echo "  no $3 in '$2' ($4)" >&2; exit 1; }
}
member mod_atm.f 'logical,save,private::' rad "rad, set by every law"
member mod_atm.f 'real(dp),save,private::' tau_min "tau_min, set by every law"
for v in m_atm r_atm tau; do
  member mod_atm.f 'real(dp),save,public,allocatable,dimension(:)::' $v "the atmosphere's public arrays"
done
need mod_atm.f "include'tdetau.f'" "the laws INCLUDEd into mod_atm"
need mod_donnees.f 'real(kind=dp),save,public::' "mod_donnees' public reals"
need mod_donnees.f 'character(len=20),save,public::nom_atm' "names of 20 characters"
member mod_variables.f 'real(kind=dp),save,public::' age "the age"
member mod_variables.f 'integer,save,public::' model_num "the model's number"
need eq_atm.f 'calltdetau(tau,teff,grav,tb,dtsdtau,dtsdteff,dtsdg,ro_ext,dro_grav,dro_teff,f_tau,df_tau,d2f_tau)' "the law in the atmosphere's equations"
need thermo_atm.f 'gradrad0=gradrad*df_tau*(r/rstar)**2' "the gradient factor df_tau"
need cesam.f 'grav=cte1*m_atm(i)/r_atm(i)**2' "the listing's calls at each point's gravity"
need cesam.f 'cte1=gmsol/rsol**2' "the listing's gravity constant"
for v in alpha gmsol rsol tau_max x0 z0; do
  member mod_donnees.f 'real(kind=dp),save,public::' $v "a public REAL of mod_donnees"
done
if flat "$SRC/mod_donnees.f" | grep -q 'protected'; then
  echo "build.sh: $SRC/mod_donnees.f: PROTECTED variables (the law sets alpha)" >&2; exit 1
fi
echo "build.sh: $SRC: the law interface, mod_atm's rad and tau_min, mod_donnees' alpha and mod_variables' model_num and age are what trampedach_cesam.f expects"
[ -z "$CHECK_ONLY" ] || exit 0

for tool in "$FC" ar; do
  command -v "$tool" > /dev/null || { echo "build.sh: $tool not found" >&2; exit 1; }
done

# 2. CESAM's own program, its modules compiled in dependency order.
MODULES="mod_kind mod_numerique mod_donnees mod_variables mod_opa mod_etat mod_nuc mod_conv mod_bp_for_alecian mod_atm mod_evol mod_static mod_cesam_nopgplot"
mkdir -p "$B"
if [ -x "$B/cesam2k" ] && [ -f "$B/libcesam2k.a" ] && [ -z "$(find "$SRC" -name '*.f' -newer "$B/cesam2k" | head -n 1)" ]; then
  echo "build.sh: kept $B/cesam2k (newer than every $SRC/*.f)"
else
  echo "build.sh: compiling CESAM2k in $B ($FC $FFLAGS; a minute or two)"
  (cd "$B" && for m in $MODULES; do
     $FC $FFLAGS -I"$SRC" -c "$SRC/$m.f" -o $m.o || exit 1
   done && rm -f libcesam2k.a && ar rcs libcesam2k.a $(for m in $MODULES; do echo $m.o; done) \
   && $FC $FFLAGS -I. -o cesam2k "$SRC/cesam2k.f" libcesam2k.a) > "$B/build_cesam.log" 2>&1 \
    || { tail -20 "$B/build_cesam.log"; echo "build.sh: CESAM's build failed (log: $B/build_cesam.log)" >&2; exit 1; }
  echo "build.sh: $B/cesam2k (CESAM2k as distributed)"
fi

# 3. The library.
if [ ! -f "$LIBDIR/libtrampedach.so" ]; then
  echo "build.sh: no $LIBDIR/libtrampedach.so: make lib in $ROOT"
  make -C "$ROOT" lib
fi

# 4. mod_atm with the law: copies of tdetau.f and mod_atm.f, changed, in
#    $OUT (gfortran looks for an INCLUDEd file in the including file's
#    folder first, then in -I$SRC for CESAM's other files).
rm -rf "$OUT" && mkdir -p "$OUT"
cp "$HERE/trampedach_cesam.f" "$OUT/"
awk 'BEGIN { roger = 0; done = 0 }
  toupper($0) ~ /^[ \t]+CASE[ \t]*\([ \t]*\x27ROGER\x27/ { roger = 1 }
  roger && !done && toupper($0) ~ /^[ \t]+CASE[ \t]+DEFAULT[ \t]*$/ {
    print "\tCASE (\x27tramp\x27)\t!trampedach: added by examples/cesam/build.sh of trampedach"
    print "\t CALL trampedach(tau,teff,grav,t,dtsdtau,dtsdteff,dtsdg,"
    print "\t1 ro_ext,dro_grav,dro_teff,f_tau,df_tau,d2f_tau)"
    print ""
    done = 1 }
  { print }' "$SRC/tdetau.f" > "$OUT/tdetau.f"
awk '{ print }
  toupper($0) ~ /^[ \t]+INCLUDE[ \t]+\x27TDETAU\.F\x27/ {
    print "      INCLUDE \x27trampedach_cesam.f\x27  ! added by examples/cesam/build.sh of trampedach" }' \
  "$SRC/mod_atm.f" > "$OUT/mod_atm.f"
grep -aq "CALL trampedach(" "$OUT/tdetau.f" && grep -aq "INCLUDE 'trampedach_cesam.f'" "$OUT/mod_atm.f" \
  || { echo "build.sh: could not add the law to the copies in $OUT" >&2; exit 1; }
echo "build.sh: $OUT/tdetau.f: CESAM's, with CASE ('tramp') calling trampedach before CASE DEFAULT"
echo "build.sh: $OUT/mod_atm.f: CESAM's, with INCLUDE 'trampedach_cesam.f' after INCLUDE 'tdetau.f'"
(cd "$OUT" && $FC $FFLAGS -I"$B" -I"$SRC" -J"$OUT" -c "$OUT/mod_atm.f" -o "$OUT/mod_atm.o") \
  > "$OUT/build.log" 2>&1 || { cat "$OUT/build.log"; echo "build.sh: mod_atm with the law did not compile" >&2; exit 1; }
cp "$B/libcesam2k.a" "$OUT/libcesam2k_trampedach.a"
(cd "$OUT" && ar rs libcesam2k_trampedach.a mod_atm.o)
$FC $FFLAGS -I"$B" -o "$B/cesam2k_trampedach" "$SRC/cesam2k.f" "$OUT/libcesam2k_trampedach.a" \
  -L"$LIBDIR" -ltrampedach -Wl,-rpath,"$LIBDIR"
echo "build.sh: $B/cesam2k (CESAM's own) and $B/cesam2k_trampedach (with the law 'trampedach')"
echo "  run either as CESAM runs, with NOM_TDETAU = 'trampedach' in NL_ATM for the library's T(tau)"
