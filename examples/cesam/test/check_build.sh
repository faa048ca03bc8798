#!/bin/sh
# check_build.sh BUILD_SH DIR: examples/cesam/build.sh --check against a
# stand-in tree written here in DIR/src, holding only the statements
# build.sh checks (the interfaces and declarations trampedach_cesam.f relies
# on, in CESAM's fixed form, tab and column-6 continuation lines both); the
# tree is accepted, then refused with one of them changed. Prints
# "N passed, M failed"; exit status 1 on a failure.
BUILD_SH=$1
D=$2
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $1"; }
T=$(printf '\t')
tree() {
  rm -rf "$D" && mkdir -p "$D/src"
  cat > "$D/src/tdetau.f" <<EOF
c stand-in
${T}SUBROUTINE tdetau(tau,teff,grav,t,dtsdtau,dtsdteff,dtsdg,
${T}1 ro_ext,dro_grav,dro_teff,f_tau,df_tau,d2f_tau)
      nom_reduit = nom_tdetau(1:5)
${T}SELECT CASE(nom_reduit)
${T}CASE ('hopf ')
${T} CALL hopf(tau,teff,t,dtsdtau,dtsdteff,dtsdg,
${T}1 ro_ext,dro_grav,dro_teff,f_tau,df_tau,d2f_tau)
${T}CASE ('roger')
${T} CALL roger(tau,teff,grav,t,dtsdtau,dtsdteff,dtsdg,
${T}1 ro_ext,dro_grav,dro_teff,f_tau,df_tau,d2f_tau)

${T}CASE DEFAULT
${T} STOP
${T}END SELECT
${T}END SUBROUTINE tdetau
EOF
  cat > "$D/src/roger.f" <<EOF
      SUBROUTINE roger(tau,teff,grav,t,dtsdtau,dtsdteff,dtsdg,
     1 ro_ext,dro_grav,dro_teff,f_tau,df_tau,d2f_tau)
EOF
  cat > "$D/src/mod_atm.f" <<EOF
      REAL(dp), SAVE, PUBLIC, ALLOCATABLE, DIMENSION(:) :: dlpp_atm,m_atm,
     1 p_atm, pt_atm, r_atm, tau, t_atm, x_atm, x_atm_t, xt_atm, xt_atm_t
      REAL(dp), SAVE, PRIVATE :: delfim, delfip, ltaue, ltauf, tau_min
      LOGICAL, SAVE, PRIVATE :: rad
      INCLUDE 'tdetau.f'
EOF
  cat > "$D/src/mod_donnees.f" <<EOF
${T}REAL (kind=dp), SAVE, PUBLIC :: aal27, abe7,
${T}2 alpha, amg23, gmsol,
${T}9 rsol,
${T}1 tau_max, x0, y0,
${T}2 zsx_sol, zsx0, z0
${T}CHARACTER (len=20), SAVE, PUBLIC :: nom_atm, nom_abon
EOF
  cat > "$D/src/mod_variables.f" <<EOF
${T}REAL (kind=dp), SAVE, PUBLIC :: age, c_iben, mstar, mstar_t
${T}INTEGER, SAVE, PUBLIC :: dim_ch, dim_qs,
${T}2 knot_tds, lim, lim_t, model_num=-1, nb_modeles=-1
EOF
  cat > "$D/src/eq_atm.f" <<EOF
${T} CALL tdetau(tau,teff,grav,tb,dtsdtau,dtsdteff,dtsdg,
${T}1 ro_ext,dro_grav,dro_teff,f_tau,df_tau,d2f_tau)
EOF
  cat > "$D/src/thermo_atm.f" <<EOF
${T}gradrad0=gradrad*df_tau*(r/rstar)**2
EOF
  cat > "$D/src/cesam.f" <<EOF
${T}cte1=gmsol/rsol**2
${T}    grav=cte1*m_atm(i)/r_atm(i)**2
EOF
}
run() {  # run WHAT SHOULD (0 accepted, 1 refused) [GREP]
  sh "$BUILD_SH" --check "$D" > "$D/out.txt" 2>&1
  rc=$?
  if [ "$2" = 0 ]; then
    [ $rc = 0 ] && grep -q 'are what trampedach_cesam.f expects' "$D/out.txt" && ok || { bad "$1"; cat "$D/out.txt"; }
  else
    [ $rc != 0 ] && grep -q -- "$3" "$D/out.txt" && ok || { bad "$1"; cat "$D/out.txt"; }
  fi
}
tree
run "the stand-in tree is accepted" 0
tree
sed -i 's/d2f_tau)$/d2f_tau, extra)/' "$D/src/roger.f"
run "a law interface with one more argument is refused" 1 "roger.f is not what trampedach_cesam.f was written for"
tree
sed -i 's/LOGICAL, SAVE, PRIVATE :: rad/LOGICAL, SAVE, PRIVATE :: radiative/' "$D/src/mod_atm.f"
run "a mod_atm without rad is refused" 1 "rad, set by every law"
tree
sed -i 's/^\(.\)2 alpha, /\12 /' "$D/src/mod_donnees.f"
run "a mod_donnees without a public alpha is refused" 1 "no alpha in .real(kind=dp),save,public::"
tree
printf "${T}CASE ('tramp')\n" >> "$D/src/tdetau.f"
run "a tdetau.f that already has the law is refused" 1 "already has a CASE ('tramp')"
echo "$pass passed, $fail failed"
[ $fail = 0 ]
