# trampedach: build, test, demo, data, install. See README.md.
#
#   make            release library (target/release/libtrampedach.{so,a}),
#                   checks include/trampedach.h is what cbindgen generates
#   make test       cargo test, then the Fortran 77, Fortran 90 and C harnesses
#   make demo       alpha for a few stars and over the grid (embedded data)
#   make data       fetch TtauFeH0.dat from the CDS archive into data/
#   make tool       the ttau command-line tool (target/release/ttau)
#   make header     regenerate include/trampedach.h after changing src/ffi.rs
#   make bench      ns per call through the .so, cold start, and SciPy for comparison
#   make test-valgrind  the Fortran and C harnesses under valgrind
#   make fuzz       cargo fuzz on the parser and on the routines, FUZZ_SECONDS each
#   make install PREFIX=/usr/local

CARGO  ?= cargo
CC     ?= cc
# make's built-in default FC is f77; prefer gfortran unless FC is given.
ifeq ($(origin FC),default)
FC := gfortran
endif
PREFIX ?= /usr/local

FFLAGS ?= -O2 -Wall
CFLAGS ?= -O2 -std=c99 -Wall -Wextra -Werror

LIBDIR  := $(CURDIR)/target/release
LIB     := $(LIBDIR)/libtrampedach.so
BUILD   := target/harness
LDLIBS  := -L$(LIBDIR) -ltrampedach -Wl,-rpath,$(LIBDIR)
# The header cbindgen wrote during the last release build.
FRESH_HEADER = $(shell ls -t target/release/build/trampedach-*/out/trampedach.h 2>/dev/null | head -n 1)

# Every name a Fortran or C caller may link against.
SYMBOLS := alpha_interp_ alpha_interp_d_ alpha_interp_d__ t_of_tau_d_ t_of_tau_d__ \
           ttau_set_relation_ ttau_set_relation__ ttau_set_relation_c \
           hopf_q_ hopf_q_vec_ hopf_q_vec__ tau_of_t_ tau_of_T_ t_of_tau_ alpha_sigma_ \
           ttau_init_ ttau_errmsg_ ttau_init_c ttau_errmsg_c ttau_load_count_ \
           alpha_interp__ hopf_q__ tau_of_t__ t_of_tau__ alpha_sigma__ \
           ttau_init__ ttau_errmsg__

CDS_DIR := http://cdsarc.u-strasbg.fr/ftp/J/MNRAS/442/805

.PHONY: tool all lib check-header header test cargo-test harness symbols demo data install clean test-valgrind fuzz bench

all: lib check-header

lib:
	$(CARGO) build --release --lib

tool:
	$(CARGO) build --release --features tool --bin ttau

check-header: lib
	@cmp -s "$(FRESH_HEADER)" include/trampedach.h || \
	  { echo "include/trampedach.h is stale: run 'make header' and commit it"; exit 1; }

header: lib
	cp "$(FRESH_HEADER)" include/trampedach.h

test: cargo-test all symbols harness

# --features tool: the ttau tool and its tests (the library never needs it).
cargo-test:
	$(CARGO) test --features tool

symbols: lib
	@missing=0; for s in $(SYMBOLS); do \
	  nm -D --defined-only $(LIB) | awk '{print $$3}' | grep -qx "$$s" || { echo "missing symbol: $$s"; missing=1; }; \
	done; test $$missing = 0 && echo "nm -D: all $(words $(SYMBOLS)) symbols exported"

$(BUILD):
	mkdir -p $(BUILD)

$(BUILD)/synthetic_%.dat: tests/common/synthetic.rs examples/synthetic_grid.rs | $(BUILD)
	$(CARGO) run --quiet --release --example synthetic_grid -- $* > $@

# The pass/fail bookkeeping every Fortran test program links.
CHECK := tests/fortran/check.f

$(BUILD)/embedded_f77: tests/fortran/embedded_f77.f $(CHECK) lib | $(BUILD)
	$(FC) $(FFLAGS) -std=legacy -o $@ $< $(CHECK) $(LDLIBS)

$(BUILD)/embedded_f77_us2: tests/fortran/embedded_f77.f $(CHECK) lib | $(BUILD)
	$(FC) $(FFLAGS) -std=legacy -fsecond-underscore -o $@ $< $(CHECK) $(LDLIBS)

# The same program against the static library, as codes without rpath link it.
$(BUILD)/embedded_f77_static: tests/fortran/embedded_f77.f $(CHECK) lib | $(BUILD)
	$(FC) $(FFLAGS) -std=legacy -o $@ $< $(CHECK) $(LIBDIR)/libtrampedach.a -lgcc_s -lutil -lrt -lpthread -lm -ldl

$(BUILD)/relation_f77: tests/fortran/relation_f77.f $(CHECK) lib | $(BUILD)
	$(FC) $(FFLAGS) -std=legacy -o $@ $< $(CHECK) $(LDLIBS)

$(BUILD)/synthetic_f90: fortran/trampedach.f90 tests/fortran/synthetic_f90.f90 $(CHECK) lib | $(BUILD)
	$(FC) $(FFLAGS) -J $(BUILD) -o $@ fortran/trampedach.f90 tests/fortran/synthetic_f90.f90 $(CHECK) $(LDLIBS)

$(BUILD)/bad_args_f90: fortran/trampedach.f90 tests/fortran/bad_args_f90.f90 $(CHECK) lib | $(BUILD)
	$(FC) $(FFLAGS) -J $(BUILD) -o $@ fortran/trampedach.f90 tests/fortran/bad_args_f90.f90 $(CHECK) $(LDLIBS)

$(BUILD)/threads_omp: fortran/trampedach.f90 tests/fortran/threads_omp.f90 $(CHECK) lib | $(BUILD)
	$(FC) $(FFLAGS) -fopenmp -J $(BUILD) -o $@ fortran/trampedach.f90 tests/fortran/threads_omp.f90 $(CHECK) $(LDLIBS)

$(BUILD)/%: tests/c/%.c include/trampedach.h lib | $(BUILD)
	$(CC) $(CFLAGS) -Iinclude -o $@ $< $(LDLIBS) -lm

# Each harness prints "N passed, M failed" and must print nothing else on
# stderr: the library is silent unless TRAMPEDACH_VERBOSE=1.
define run_quiet
	@echo "== $(1)"
	@$(2) 2> $(BUILD)/stderr.txt; rc=$$?; \
	  if [ -s $(BUILD)/stderr.txt ]; then echo "unexpected stderr:"; cat $(BUILD)/stderr.txt; exit 1; fi; \
	  exit $$rc
endef

HARNESS := $(addprefix $(BUILD)/,embedded_f77 embedded_f77_us2 embedded_f77_static relation_f77 synthetic_f90 test_abi \
             bad_args bad_args_f90 threads_omp synthetic_linear.dat synthetic_curved.dat)
QUIET   := env -u TRAMPEDACH_DATA -u TRAMPEDACH_VERBOSE -u TRAMPEDACH_TTAU
LINEAR  := $(BUILD)/synthetic_linear.dat

harness: $(HARNESS)
	$(call run_quiet,Fortran 77 on the embedded default,$(QUIET) $(BUILD)/embedded_f77)
	$(call run_quiet,Fortran 77 with -fsecond-underscore,$(QUIET) $(BUILD)/embedded_f77_us2)
	$(call run_quiet,Fortran 77 linked statically,$(QUIET) $(BUILD)/embedded_f77_static)
	$(call run_quiet,Fortran 77: TTAU_SET_RELATION and the derivative routines,$(QUIET) $(BUILD)/relation_f77 set)
	$(call run_quiet,Fortran 77: TRAMPEDACH_TTAU=krishna_swamy,$(QUIET) TRAMPEDACH_TTAU=krishna_swamy $(BUILD)/relation_f77 env)
	$(call run_quiet,Fortran 77: TRAMPEDACH_TTAU=milne (unknown),$(QUIET) TRAMPEDACH_TTAU=milne $(BUILD)/relation_f77 badenv)
	$(call run_quiet,Fortran 90 module on the synthetic grid via TTAU_INIT,$(QUIET) $(BUILD)/synthetic_f90 $(LINEAR))
	$(call run_quiet,C on the synthetic grid via TRAMPEDACH_DATA,$(QUIET) TRAMPEDACH_DATA=$(LINEAR) $(BUILD)/test_abi)
	$(call run_quiet,C bad arguments (tests/bad_args.txt),$(QUIET) TRAMPEDACH_DATA=$(LINEAR) $(BUILD)/bad_args tests/bad_args.txt)
	$(call run_quiet,Fortran bad arguments (tests/bad_args.txt),$(QUIET) $(BUILD)/bad_args_f90 tests/bad_args.txt $(LINEAR))
	$(call run_quiet,OpenMP: first call from 8 threads; 1e6 calls parallel vs serial; per-thread messages,$(QUIET) TRAMPEDACH_DATA=$(BUILD)/synthetic_curved.dat $(BUILD)/threads_omp)
	@echo "== TRAMPEDACH_VERBOSE=1 sends messages to stderr, and only then"
	@$(QUIET) TRAMPEDACH_VERBOSE=1 TRAMPEDACH_DATA=$(LINEAR) $(BUILD)/bad_args tests/bad_args.txt 2> $(BUILD)/verbose.txt > /dev/null
	@grep -q "^trampedach: IERR = -1: invalid argument: teff = NaN" $(BUILD)/verbose.txt \
	  && echo "1 passed, 0 failed" || { echo "no message on stderr with TRAMPEDACH_VERBOSE=1"; echo "0 passed, 1 failed"; exit 1; }

# valgrind: no invalid reads or writes, no leaks but the grid and the
# thread-local state that live as long as the process.
VALGRIND := valgrind --quiet --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite,indirect

test-valgrind: $(HARNESS)
	@command -v valgrind >/dev/null || { echo "make test-valgrind needs valgrind (apt-get install valgrind)"; exit 1; }
	$(QUIET) $(VALGRIND) $(BUILD)/embedded_f77
	$(QUIET) $(VALGRIND) $(BUILD)/synthetic_f90 $(LINEAR)
	$(QUIET) TRAMPEDACH_DATA=$(LINEAR) $(VALGRIND) $(BUILD)/test_abi
	$(QUIET) TRAMPEDACH_DATA=$(LINEAR) $(VALGRIND) $(BUILD)/bad_args tests/bad_args.txt
	$(QUIET) $(VALGRIND) $(BUILD)/bad_args_f90 tests/bad_args.txt $(LINEAR)

# Benchmark: C through the shared library, as Fortran calls it; SciPy in a
# venv of its own (benchmark-only, skipped with a message when pip cannot
# reach PyPI).
BENCH_VENV := target/bench-venv
bench: lib $(BUILD)/synthetic_curved.dat
	$(CC) -O2 -shared -fPIC -o $(BUILD)/libnoop.so bench/noop.c
	$(CC) -O2 -std=c99 -Iinclude -o $(BUILD)/cold_start bench/cold_start.c $(LDLIBS)
	$(CC) -O2 -std=c99 -Iinclude -o $(BUILD)/bench_abi bench/bench_abi.c $(LDLIBS) \
	  -L$(BUILD) -lnoop -Wl,-rpath,$(CURDIR)/$(BUILD) -lm
	@$(QUIET) $(BUILD)/bench_abi $(BUILD)/synthetic_curved.dat $(BUILD)/cold_start
	@echo
	@if [ ! -x $(BENCH_VENV)/bin/python ] || ! $(BENCH_VENV)/bin/python -c "import scipy" 2>/dev/null; then \
	  python3 -m venv $(BENCH_VENV) && $(BENCH_VENV)/bin/pip install --quiet numpy scipy >/dev/null; fi; \
	if $(BENCH_VENV)/bin/python -c "import scipy" 2>/dev/null; then $(BENCH_VENV)/bin/python bench/scipy_alpha.py; \
	else echo "(SciPy not available: pip could not install it; the comparison row is skipped)"; fi

# cargo fuzz needs nightly-only compiler flags; RUSTC_BOOTSTRAP=1 lets the
# stable toolchain accept them (no nightly toolchain is needed).
FUZZ_SECONDS ?= 60
fuzz:
	@command -v cargo-fuzz >/dev/null || $(CARGO) install cargo-fuzz --locked
	cd fuzz && RUSTC_BOOTSTRAP=1 $(CARGO) fuzz run -O parse corpus/parse -- -max_total_time=$(FUZZ_SECONDS)
	cd fuzz && RUSTC_BOOTSTRAP=1 $(CARGO) fuzz run -O evaluate -- -max_total_time=$(FUZZ_SECONDS)

demo: lib | $(BUILD)
	$(FC) $(FFLAGS) -J $(BUILD) -o $(BUILD)/alpha_demo fortran/trampedach.f90 demo/alpha_demo.f90 $(LDLIBS)
	@env -u TRAMPEDACH_DATA $(BUILD)/alpha_demo

data: data/TtauFeH0.dat

data/TtauFeH0.dat:
	@command -v curl >/dev/null || { echo "make data needs curl"; exit 1; }
	@curl -fsSL --max-time 60 -o $@.part $(CDS_DIR)/TtauFeH0.dat \
	  || { curl -fsSL --max-time 60 -o $@.part.gz $(CDS_DIR)/TtauFeH0.dat.gz && gunzip -c $@.part.gz > $@.part; } \
	  || { rm -f $@.part $@.part.gz; \
	       echo "make data: could not download TtauFeH0.dat from $(CDS_DIR) (offline?)."; \
	       echo "Fetch it by hand from the CDS catalogue J/MNRAS/442/805 into data/TtauFeH0.dat."; exit 1; }
	@rm -f $@.part.gz; mv $@.part $@; echo "data/TtauFeH0.dat: use it with TRAMPEDACH_DATA=$(CURDIR)/$@"

install: lib
	install -d $(DESTDIR)$(PREFIX)/lib $(DESTDIR)$(PREFIX)/include $(DESTDIR)$(PREFIX)/share/trampedach/fortran $(DESTDIR)$(PREFIX)/share/trampedach/data
	install -m 0755 target/release/libtrampedach.so $(DESTDIR)$(PREFIX)/lib/
	install -m 0644 target/release/libtrampedach.a $(DESTDIR)$(PREFIX)/lib/
	install -m 0644 include/trampedach.h $(DESTDIR)$(PREFIX)/include/
	install -m 0644 fortran/trampedach.f90 $(DESTDIR)$(PREFIX)/share/trampedach/fortran/
	install -m 0644 data/trampedach2014_table1.dat $(DESTDIR)$(PREFIX)/share/trampedach/data/
	@if [ -f data/TtauFeH0.dat ]; then install -m 0644 data/TtauFeH0.dat $(DESTDIR)$(PREFIX)/share/trampedach/data/; fi

clean:
	$(CARGO) clean
