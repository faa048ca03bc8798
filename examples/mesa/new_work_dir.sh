#!/bin/sh
# new_work_dir.sh DEST: a new MESA work directory DEST made from
# $MESA_DIR/star/work with the trampedach drop-in in it, by docs/mesa.md's
# short diff: standard_run_star_extras.inc written out in
# src/run_star_extras.f90 (as MESA's comments suggest for editing it), the
# drop-in's include lines and calls added, the makefile's trampedach lines,
# and MLT_option, x_ctrl(1), x_integer_ctrl(1) in inlist_project.
set -e
: "${MESA_DIR:?set MESA_DIR}"
dest=${1:?usage: new_work_dir.sh DEST}
here=$(cd "$(dirname "$0")" && pwd)
[ ! -e "$dest" ] || { echo "$dest exists"; exit 1; }
cp -R "$MESA_DIR/star/work" "$dest"
cp -R "$here/trampedach_mesa" "$dest/"
rse=$dest/src/run_star_extras.f90
inc="include 'standard_run_star_extras.inc'"
sed -i -e "/$inc/r $MESA_DIR/star/job/standard_run_star_extras.inc" -e "/$inc/d" "$rse"
sed -i \
  -e "/^ *implicit none *\$/a\\
\\
   include 'trampedach_mesa/trampedach_mesa_def.inc'" \
  -e "/^ *contains *\$/a\\
\\
   include 'trampedach_mesa/trampedach_mesa_proc.inc'" \
  -e "/end subroutine extras_controls/i\\
         call trampedach_mesa_setup(id, ierr)" \
  -e "/extras_start_step = 0/a\\
         call trampedach_mesa_update(id, ierr)\\
         if (ierr /= 0) extras_start_step = terminate" \
  -e "/extras_check_model = keep_going/a\\
         call trampedach_mesa_update(id, ierr)\\
         if (ierr /= 0) extras_check_model = terminate" \
  -e "s/how_many_extra_history_columns = 0/how_many_extra_history_columns = trampedach_mesa_how_many_history(id)/" \
  -e "/end subroutine data_for_extra_history_columns/i\\
         call trampedach_mesa_history(id, names, vals, ierr)" \
  "$rse"
for line in trampedach_mesa_def.inc trampedach_mesa_proc.inc trampedach_mesa_setup \
    'ierr /= 0) extras_start_step = terminate' 'ierr /= 0) extras_check_model = terminate' \
    trampedach_mesa_how_many_history 'trampedach_mesa_history('; do
  [ "$(grep -c "$line" "$rse")" = 1 ] || { echo "new_work_dir.sh: $rse: '$line' not added once"; exit 1; }
done
mk=$dest/make/makefile
sed -i -e '/^include $(MESA_DIR)\/star\/work_standard_makefile/{
i\
TRAMPEDACH_PREFIX ?= $(shell pkg-config --variable=prefix trampedach 2>/dev/null)\
TRAMPEDACH_LIBDIR ?= $(TRAMPEDACH_PREFIX)/lib\
TRAMPEDACH_MODULE ?= $(TRAMPEDACH_PREFIX)/share/trampedach/fortran/trampedach.F90\
$(if $(wildcard $(TRAMPEDACH_MODULE)),,$(error trampedach not found: set TRAMPEDACH_PREFIX to the PREFIX you gave its make install, or put PREFIX/lib/pkgconfig on PKG_CONFIG_PATH))\
RUN_STAR_EXTRA_OBJS = trampedach.o\
LOAD_EXTRAS = -L$(TRAMPEDACH_LIBDIR) -ltrampedach -Wl,-rpath,$(TRAMPEDACH_LIBDIR)\

a\
\
WORK_COMPILE += -I..\
trampedach.o: $(TRAMPEDACH_MODULE)\
	$(WORK_COMPILE) $<\
run_star_extras.o: trampedach.o $(wildcard ../trampedach_mesa/*.inc)
}' "$mk"
grep -q '^RUN_STAR_EXTRA_OBJS = trampedach.o' "$mk" || { echo "new_work_dir.sh: $mk: no include line of MESA's"; exit 1; }
sed -i -e '/^ *&controls/a\
\
   ! trampedach (docs/mesa.md)\
   MLT_option = '"'ML1'"'\
   x_ctrl(1) = 1.0355772536d0   ! the factor on alpha (hydro_Ttau'"'"'s solar calibration)\
   x_integer_ctrl(1) = 0         ! 0 photosphere, 1 integrated atmosphere, 2 hydro_Ttau'"'"'s boundary' "$dest/inlist_project"
echo "$dest: MESA's star/work with trampedach; build with ./mk (TRAMPEDACH_PREFIX or pkg-config)"
