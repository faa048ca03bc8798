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

# make bench runs it too (as a prerequisite: before its own tables).
bench: bench-atmosphere

.PHONY: bench-atmosphere
