# The atmosphere against MESA's atm module (docs/performance.md, "Atmosphere"):
# bench/atm_mesa.c through the shared library, one process per relation (the
# relation is fixed once per process), and its reference, SciPy's DOP853 at
# 1e-13 (bench/atm_reference.py) in the bench venv of `make bench`.
ATM_BENCH := $(BUILD)/atm-bench

bench-atmosphere: lib | $(BUILD)
	@mkdir -p $(ATM_BENCH)
	$(CC) -O2 -std=c99 -Wall -Wextra -Iinclude -o $(ATM_BENCH)/atm_mesa bench/atm_mesa.c $(LDLIBS) -lm
	@$(QUIET) $(ATM_BENCH)/atm_mesa eddington > $(ATM_BENCH)/eddington.txt
	@$(QUIET) $(ATM_BENCH)/atm_mesa val_c > $(ATM_BENCH)/val_c.txt
	@if [ ! -x $(BENCH_VENV)/bin/python ] || ! $(BENCH_VENV)/bin/python -c "import scipy" 2>/dev/null; then \
	  python3 -m venv $(BENCH_VENV) && $(BENCH_VENV)/bin/pip install --quiet numpy scipy >/dev/null; fi; \
	if $(BENCH_VENV)/bin/python -c "import scipy" 2>/dev/null; then \
	  $(BENCH_VENV)/bin/python bench/atm_reference.py $(ATM_BENCH)/eddington.txt $(ATM_BENCH)/val_c.txt; \
	else echo "(SciPy not available: the atmosphere's errors are not measured; calls and times:)"; \
	  cat $(ATM_BENCH)/eddington.txt $(ATM_BENCH)/val_c.txt; \
	  echo "bench-atmosphere: SciPy not installable (no reference for the errors)" >> $(BUILD)/skipped.txt; fi

# MESA's own atm_eval_T_tau_varying side by side (bench/mesa_atm.f90, our
# driver of its public interface): needs MESA_DIR, a built MESA 26.4.1 (its
# lib/ and include/); without it, a message and nothing else.
MESA_ATM_LIBS := -latm -leos -lchem -lnum -linterp_2d -linterp_1d -lmtx -lauto_diff -lmath -lutils -lconst -llapack -lblas
bench-atmosphere-mesa: bench-atmosphere
	@if [ -z "$(MESA_DIR)" ] || [ ! -f "$(MESA_DIR)/lib/libatm.a" ]; then \
	  echo "(MESA_DIR unset or without lib/libatm.a: MESA's own atmosphere is not measured; set MESA_DIR to a built MESA 26.4.1)"; \
	else $(FC) -O2 -fopenmp -Wno-unused-dummy-argument -I$(MESA_DIR)/include -J $(ATM_BENCH) -o $(ATM_BENCH)/mesa_atm \
	    bench/mesa_atm.f90 -L$(MESA_DIR)/lib $(MESA_ATM_LIBS) \
	  && OMP_NUM_THREADS=1 $(ATM_BENCH)/mesa_atm > $(ATM_BENCH)/mesa.txt \
	  && echo && $(BENCH_VENV)/bin/python bench/atm_reference.py --mesa $(ATM_BENCH)/mesa.txt; fi

# The cost-accuracy table of docs/performance.md ("Cost and accuracy of the
# atmosphere"): bench/atm_table.c at TOL 1e-4 ... 1e-12 with and without
# partials (TTAU_ATMOSPHERE, TTAU_ATMOSPHERE_P), the grid, Eddington and VAL C
# relations, the Sun, a K dwarf, a giant; with MESA_DIR, MESA's
# atm_eval_T_tau_varying at errtol 1e-4, 1e-7 (its default), 1e-10 beside
# them (bench/mesa_atm.f90 table); the errors against bench/atm_reference.py's
# DOP853 at 1e-13. The table is also written to $(ATM_BENCH)/table.md.
bench-atm-table: lib | $(BUILD)
	@mkdir -p $(ATM_BENCH)
	$(CC) -O2 -std=c99 -Wall -Wextra -Iinclude -o $(ATM_BENCH)/atm_table bench/atm_table.c $(LDLIBS) -lm
	@for rel in grid eddington val_c; do $(QUIET) $(ATM_BENCH)/atm_table $$rel > $(ATM_BENCH)/table_$$rel.txt || exit 1; done
	@rm -f $(ATM_BENCH)/table_mesa.txt; \
	if [ -n "$(MESA_DIR)" ] && [ -f "$(MESA_DIR)/lib/libatm.a" ]; then \
	  $(FC) -O2 -fopenmp -Wno-unused-dummy-argument -I$(MESA_DIR)/include -J $(ATM_BENCH) -o $(ATM_BENCH)/mesa_atm \
	    bench/mesa_atm.f90 -L$(MESA_DIR)/lib $(MESA_ATM_LIBS) \
	  && OMP_NUM_THREADS=1 $(ATM_BENCH)/mesa_atm table > $(ATM_BENCH)/table_mesa.txt || exit 1; \
	else echo "(MESA_DIR unset or without lib/libatm.a: the table has no MESA rows; set MESA_DIR to a built MESA 26.4.1)"; fi
	@if [ ! -x $(BENCH_VENV)/bin/python ] || ! $(BENCH_VENV)/bin/python -c "import scipy" 2>/dev/null; then \
	  python3 -m venv $(BENCH_VENV) && $(BENCH_VENV)/bin/pip install --quiet numpy scipy >/dev/null; fi
	@TRAMPEDACH_LIB=$(LIB) $(BENCH_VENV)/bin/python bench/atm_reference.py --table $(ATM_BENCH)/table_grid.txt \
	  $(ATM_BENCH)/table_eddington.txt $(ATM_BENCH)/table_val_c.txt $$(ls $(ATM_BENCH)/table_mesa.txt 2>/dev/null) | tee $(ATM_BENCH)/table.md

# make bench runs them (as prerequisites: before its own tables).
bench: bench-atmosphere bench-atmosphere-mesa bench-atm-table

.PHONY: bench-atmosphere bench-atmosphere-mesa bench-atm-table
