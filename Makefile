# trampedach: build, test, demo, install. See README.md.
#
#   make            the libraries: target/release/libtrampedach.{so,a} and the
#                   ILP64 twin libtrampedach_ilp64.{so,a} (8-byte INTEGERs)
#   make help       this list
#   make demo       alpha for a few stars and over the grid (Fortran, or C
#                   when gfortran is missing)
#   make test       prerequisites first, then every check below but the
#                   benchmarks, fuzzing, valgrind and the real MESA build
#   make install PREFIX=/usr/local    (after make; builds nothing)
#   make uninstall PREFIX=/usr/local
#   make tool       the ttau command-line tool (target/release/ttau)
#   make wheel      the Python package's abi3 wheel (mk/python.mk, docs/python.md)
#   make header     regenerate include/trampedach.h with cbindgen
#
# Parts of make test, each runnable alone:
#   make cargo-test clippy docs   Rust tests, lints, rustdoc
#   make harness    the C and Fortran harnesses (F77, F2003, ILP64, static,
#                   OpenMP, bad arguments, a failed load retried)
#   make fpe-test   every routine under -ffpe-trap=invalid,zero,overflow
#   make install-test   make install, pkg-config, CMake, make uninstall
#   make check-header symbols check-readme check-data doc-examples
#   make mesa-example astec-example yrec-example cesam-example python-test
#                   the drop-ins against stand-ins of their hosts; Python
#
# Not in make test:
#   make bench      ns per call through the .so, the atmosphere, cold start, SciPy
#   make bench-instructions   instructions per call (valgrind), BENCH_BASELINE_DIR to compare
#   make bench-atmosphere bench-atmosphere-mesa   the atmosphere's cost and accuracy
#   make astec-ttau target/astec/ttau.o, the ASTEC T(tau) routine (examples/astec)
#   make mesa-real MESA_DIR=...   the MESA work directories against a real 26.4.1 build
#   make test-valgrind  the Fortran and C harnesses under valgrind
#   make fuzz       cargo fuzz on the parser and on the routines, FUZZ_SECONDS each

CARGO  ?= cargo
CC     ?= cc
# make's built-in default FC is f77; prefer gfortran unless FC is given.
ifeq ($(origin FC),default)
FC := gfortran
endif
PREFIX ?= /usr/local
CBINDGEN_VERSION := 0.29.4
VERSION := $(shell sed -n 's/^version = "\(.*\)"/\1/p' Cargo.toml | head -n 1)
MAJOR   := $(firstword $(subst ., ,$(VERSION)))

FFLAGS ?= -O2 -Wall
# The project's own Fortran test sources compile without a warning.
FWERROR := -Werror
CFLAGS ?= -O2 -std=c99 -Wall -Wextra -Werror

LIBDIR  := $(CURDIR)/target/release
LIB     := $(LIBDIR)/libtrampedach.so
LIB64   := $(LIBDIR)/libtrampedach_ilp64.so
BUILD   := target/harness
LDLIBS  := -L$(LIBDIR) -ltrampedach -Wl,-rpath,$(LIBDIR)
LDLIBS64 := -L$(LIBDIR) -ltrampedach_ilp64 -Wl,-rpath,$(LIBDIR)
# The native libraries a static link needs, as rustc reports them for a
# static library of this toolchain (the crate's dependencies add none).
NATIVE_LIBS = $(shell cat target/native-static-libs.txt)


.PHONY: help all lib tool header check-header test test-summary fpe-test check-readme doc-examples prereqs cargo-test clippy docs harness symbols demo check-data \
        install uninstall install-test clean test-valgrind fuzz bench mesa-example mesa-real astec-example astec-ttau yrec-example cesam-example python-test wheel

all: lib

# The list at the top of this file.
help:
	@sed -n '3,/^[^#]/{/^#/s/^# \{0,1\}//p}' Makefile

# The library, then its ILP64 twin (same symbols, 8-byte integers) built in
# a target directory of its own and copied beside it. The .so.MAJOR links
# let programs linked here find the SONAME at run time.
lib:
	$(CARGO) build --release --lib
	$(CARGO) build --release --lib --features ilp64 --target-dir target/ilp64
	cp target/ilp64/release/libtrampedach.so $(LIB64)
	cp target/ilp64/release/libtrampedach.a $(LIBDIR)/libtrampedach_ilp64.a
	ln -sf libtrampedach.so $(LIBDIR)/libtrampedach.so.$(MAJOR)
	ln -sf libtrampedach_ilp64.so $(LIBDIR)/libtrampedach_ilp64.so.$(MAJOR)
	@mkdir -p target
	@echo 'fn main() {}' > target/empty.rs
	@rustc --crate-type staticlib --print native-static-libs -o target/empty.a target/empty.rs 2>&1 \
	  | sed -n 's/.*native-static-libs: //p' > target/native-static-libs.txt

tool:
	$(CARGO) build --release --features tool --bin ttau

# cbindgen reads src/ffi.rs with its macros expanded (RUSTC_BOOTSTRAP lets
# the stable compiler print the expansion); its C++ guards get C89 comments.
CBINDGEN = RUSTC_BOOTSTRAP=1 cbindgen --quiet --config cbindgen.toml --crate trampedach \
           | sed -E 's@^((\#endif|\}) +)// (.*)$$@\1/* \3 */@'

header:
	@cbindgen --version | grep -q "$(CBINDGEN_VERSION)" || { echo "make header needs cbindgen $(CBINDGEN_VERSION) (cargo install --locked cbindgen --version $(CBINDGEN_VERSION))"; exit 1; }
	$(CBINDGEN) > include/trampedach.h

check-header:
	@if cbindgen --version 2>/dev/null | grep -q "$(CBINDGEN_VERSION)"; then \
	  $(CBINDGEN) > target/trampedach.h.fresh && cmp -s target/trampedach.h.fresh include/trampedach.h \
	    && echo "include/trampedach.h is what cbindgen $(CBINDGEN_VERSION) generates" \
	    || { echo "include/trampedach.h is stale: run 'make header' and commit it"; diff target/trampedach.h.fresh include/trampedach.h | head -20; exit 1; }; \
	else $(call skip,the header check,cbindgen $(CBINDGEN_VERSION) not installed (cargo install --locked cbindgen --version $(CBINDGEN_VERSION))); fi

# Every step that cannot run adds one line "what: why" to $(SKIPS), and the
# summary, last, prints them: a skip is never silent.
SKIPS := $(BUILD)/skipped.txt
define skip
echo "($(1) skipped: $(2))"; mkdir -p $(BUILD); echo "$(1): $(2)" >> $(SKIPS)
endef

prereqs:
	@mkdir -p $(BUILD) && rm -f $(SKIPS)
	@sh scripts/prereqs.sh $(CBINDGEN_VERSION)

test: prereqs check-data cargo-test clippy docs lib check-header symbols harness fpe-test install-test \
      check-readme mesa-example astec-example yrec-example cesam-example python-test doc-examples test-summary

test-summary:
	@n=$$(cat $(SKIPS) 2>/dev/null | wc -l); \
	  echo "== make test: every step passed; $$n skipped"; \
	  if [ $$n -gt 0 ]; then sed 's/^/   skipped: /' $(SKIPS); fi

# --features tool: the ttau tool and its tests (the library never needs it).
cargo-test:
	$(CARGO) test --features tool

clippy:
	@if $(CARGO) clippy --version >/dev/null 2>&1; then \
	  $(CARGO) clippy --quiet --all-targets --all-features -- -D warnings && echo "cargo clippy: clean" \
	  && (cd python && $(CARGO) clippy --quiet --all-targets -- -D warnings) && echo "cargo clippy (python/): clean"; \
	else $(call skip,cargo clippy,not installed (rustup component add clippy)); fi

docs:
	@RUSTDOCFLAGS="-D warnings" $(CARGO) doc --quiet --no-deps && echo "cargo doc: no warnings"

# Every function of the header is exported, and nothing else (but Rust's own).
symbols: lib | $(BUILD)
	@sed -n -E 's/^(void|size_t|const char \*) ?\**([a-z_A-Z0-9]+)\(.*/\2/p' include/trampedach.h | sort > $(BUILD)/symbols-header.txt
	@for l in $(LIB) $(LIB64); do \
	  nm -D --defined-only $$l | awk '$$2 == "T" {print $$3}' | sort > $(BUILD)/symbols-lib.txt; \
	  cmp -s $(BUILD)/symbols-header.txt $(BUILD)/symbols-lib.txt || { echo "$$l: exports differ from the header:"; diff $(BUILD)/symbols-header.txt $(BUILD)/symbols-lib.txt; exit 1; }; \
	  readelf -d $$l | grep -q "SONAME.*$$(basename $$l).$(MAJOR)]" || { echo "$$l: no SONAME $$(basename $$l).$(MAJOR)"; exit 1; }; \
	done; echo "nm -D: the $$(wc -l < $(BUILD)/symbols-header.txt) functions of the header are what both libraries export; SONAMEs .so.$(MAJOR)"

$(BUILD):
	mkdir -p $(BUILD)

$(BUILD)/synthetic_nonuniform.dat: tests/common/synthetic.rs examples/synthetic_grid.rs | $(BUILD)
	$(CARGO) run --quiet --release --example synthetic_grid -- curved nonuniform > $@
$(BUILD)/synthetic_%.dat: tests/common/synthetic.rs examples/synthetic_grid.rs | $(BUILD)
	$(CARGO) run --quiet --release --example synthetic_grid -- $* > $@

# The pass/fail bookkeeping every Fortran test program links.
CHECK := tests/fortran/check.f
MODULE := fortran/trampedach.F90

$(BUILD)/embedded_f77: tests/fortran/embedded_f77.f $(CHECK) lib | $(BUILD)
	$(FC) $(FFLAGS) $(FWERROR) -std=legacy -o $@ $< $(CHECK) $(LDLIBS)

$(BUILD)/embedded_f77_us2: tests/fortran/embedded_f77.f $(CHECK) lib | $(BUILD)
	$(FC) $(FFLAGS) $(FWERROR) -std=legacy -fsecond-underscore -o $@ $< $(CHECK) $(LDLIBS)

# The same program against the static library, as codes without rpath link it.
$(BUILD)/embedded_f77_static: tests/fortran/embedded_f77.f $(CHECK) lib | $(BUILD)
	$(FC) $(FFLAGS) $(FWERROR) -std=legacy -o $@ $< $(CHECK) $(LIBDIR)/libtrampedach.a $(NATIVE_LIBS)

$(BUILD)/table1_f77: tests/fortran/table1_f77.f $(CHECK) lib | $(BUILD)
	$(FC) $(FFLAGS) $(FWERROR) -std=legacy -o $@ $< $(CHECK) $(LDLIBS)

$(BUILD)/relation_f77: tests/fortran/relation_f77.f $(CHECK) lib | $(BUILD)
	$(FC) $(FFLAGS) $(FWERROR) -std=legacy -o $@ $< $(CHECK) $(LDLIBS)

$(BUILD)/atmosphere_f77: tests/fortran/atmosphere_f77.f $(CHECK) lib | $(BUILD)
	$(FC) $(FFLAGS) $(FWERROR) -std=legacy -o $@ $< $(CHECK) $(LDLIBS)

# A legacy code compiled with -fdefault-integer-8, linked to the ILP64 twin.
$(BUILD)/ilp64_f77: tests/fortran/ilp64_f77.f $(CHECK) lib | $(BUILD)
	$(FC) $(FFLAGS) $(FWERROR) -std=legacy -fdefault-integer-8 -o $@ $< $(CHECK) $(LDLIBS64)

$(BUILD)/ilp64_f90: $(MODULE) tests/fortran/ilp64_f90.f90 $(CHECK) lib | $(BUILD)
	mkdir -p $(BUILD)/ilp64
	$(FC) $(FFLAGS) $(FWERROR) -fdefault-integer-8 -DTRAMPEDACH_ILP64 -J $(BUILD)/ilp64 -o $@ $(MODULE) tests/fortran/ilp64_f90.f90 $(CHECK) $(LDLIBS64)

$(BUILD)/%_f90: $(MODULE) tests/fortran/%_f90.f90 $(CHECK) lib | $(BUILD)
	$(FC) $(FFLAGS) $(FWERROR) -J $(BUILD) -o $@ $(MODULE) tests/fortran/$*_f90.f90 $(CHECK) $(LDLIBS)

$(BUILD)/threads_omp: $(MODULE) tests/fortran/threads_omp.f90 $(CHECK) lib | $(BUILD)
	$(FC) $(FFLAGS) $(FWERROR) -fopenmp -J $(BUILD) -o $@ $(MODULE) tests/fortran/threads_omp.f90 $(CHECK) $(LDLIBS)

$(BUILD)/retry_omp: $(MODULE) tests/fortran/retry_omp.f90 $(CHECK) lib | $(BUILD)
	mkdir -p $(BUILD)/retry
	$(FC) $(FFLAGS) $(FWERROR) -fopenmp -J $(BUILD)/retry -o $@ $(MODULE) tests/fortran/retry_omp.f90 $(CHECK) $(LDLIBS)

$(BUILD)/retry_threads: tests/c/retry_threads.c include/trampedach.h lib | $(BUILD)
	$(CC) $(CFLAGS) -D_POSIX_C_SOURCE=200809L -pthread -Iinclude -o $@ $< $(LDLIBS) -lm

$(BUILD)/%: tests/c/%.c include/trampedach.h lib | $(BUILD)
	$(CC) $(CFLAGS) -Iinclude -o $@ $< $(LDLIBS) -lm

# The header compiles as C89, C99 and C++.
$(BUILD)/header_c89.o: include/trampedach.h | $(BUILD)
	$(CC) -std=c89 -pedantic -Wall -Wextra -Werror -fsyntax-only -x c include/trampedach.h
	c++ -Wall -Wextra -Werror -fsyntax-only -x c++ include/trampedach.h
	touch $@

# Each harness prints "N passed, M failed" and must print nothing else on
# stderr: the library is silent unless TRAMPEDACH_VERBOSE=1.
define run_quiet
	@echo "== $(1)"
	@$(2) 2> $(BUILD)/stderr.txt; rc=$$?; \
	  if [ -s $(BUILD)/stderr.txt ]; then echo "unexpected stderr:"; cat $(BUILD)/stderr.txt; exit 1; fi; \
	  exit $$rc
endef

# A harness that provokes messages on purpose: they are captured and
# counted, not shown, so that a passing run prints nothing that looks like a
# failure. $(1) what, $(2) the command, $(3) a grep -E pattern of the
# expected lines (no commas or parentheses: make splits on them), $(4) how
# many lines must match it. The harness's own lines are shown as usual.
define run_expecting
	@echo "== $(1)"
	@$(2) > $(BUILD)/expected.txt 2> $(BUILD)/stderr.txt; rc=$$?; \
	  if [ -s $(BUILD)/stderr.txt ]; then echo "unexpected stderr:"; cat $(BUILD)/stderr.txt; exit 1; fi; \
	  grep -vE '$(3)' $(BUILD)/expected.txt; n=$$(grep -cE '$(3)' $(BUILD)/expected.txt); \
	  if [ "$$n" != "$(4)" ]; then echo "expected $(4) line(s) matching '$(3)', got $$n:"; cat $(BUILD)/expected.txt; exit 1; fi; \
	  exit $$rc
endef

HARNESS := $(addprefix $(BUILD)/,embedded_f77 embedded_f77_us2 embedded_f77_static table1_f77 relation_f77 atmosphere_f77 ilp64_f77 ilp64_f90 \
             synthetic_f90 atmosphere_f90 bad_args_f90 threads_omp retry_omp retry_threads test_abi atmosphere_c bad_args routine_ref header_c89.o \
             synthetic_linear.dat synthetic_curved.dat)
QUIET   := env -u TRAMPEDACH_DATA -u TRAMPEDACH_VERBOSE -u TRAMPEDACH_TTAU -u TRAMPEDACH_TRIANGULATION
LINEAR  := $(BUILD)/synthetic_linear.dat
CURVED  := $(BUILD)/synthetic_curved.dat

harness: $(HARNESS)
	$(call run_quiet,C: the routine's numbers on the embedded TtauFeH0.dat (no file, no environment),$(QUIET) $(BUILD)/routine_ref tests/data/routine_reference.txt)
	$(call run_quiet,C: the routine's numbers after TTAU_INIT of data/TtauFeH0.dat,$(QUIET) $(BUILD)/routine_ref tests/data/routine_reference.txt data/TtauFeH0.dat)
	$(call run_quiet,Fortran 77 on the embedded default,$(QUIET) $(BUILD)/embedded_f77)
	$(call run_quiet,Fortran 77 with -fsecond-underscore,$(QUIET) $(BUILD)/embedded_f77_us2)
	$(call run_quiet,Fortran 77 linked statically,$(QUIET) $(BUILD)/embedded_f77_static)
	$(call run_quiet,Fortran 77: TTAU_INIT('table1'),$(QUIET) $(BUILD)/table1_f77 init)
	$(call run_quiet,Fortran 77: TRAMPEDACH_DATA=table1,$(QUIET) TRAMPEDACH_DATA=table1 $(BUILD)/table1_f77 env)
	$(call run_quiet,Fortran 77: TTAU_SET_TRIANGULATION('delaunay'),$(QUIET) $(BUILD)/table1_f77 delaunay)
	$(call run_quiet,Fortran 77: TRAMPEDACH_TRIANGULATION=delaunay,$(QUIET) TRAMPEDACH_TRIANGULATION=delaunay $(BUILD)/table1_f77 denv)
	$(call run_quiet,Fortran 77: TTAU_SET_RELATION and the derivative routines,$(QUIET) $(BUILD)/relation_f77 set)
	$(call run_quiet,Fortran 77: TRAMPEDACH_TTAU=krishna_swamy,$(QUIET) TRAMPEDACH_TTAU=krishna_swamy $(BUILD)/relation_f77 env)
	$(call run_quiet,Fortran 77: TRAMPEDACH_TTAU=milne (unknown),$(QUIET) TRAMPEDACH_TTAU=milne $(BUILD)/relation_f77 badenv)
	$(call run_quiet,Fortran 77: TTAU_ATMOSPHERE with an EXTERNAL opacity routine,$(QUIET) TRAMPEDACH_DATA=$(CURVED) $(BUILD)/atmosphere_f77)
	$(call run_quiet,Fortran 77 with -fdefault-integer-8 against libtrampedach_ilp64,$(QUIET) $(BUILD)/ilp64_f77)
	$(call run_quiet,Fortran 90 module with -fdefault-integer-8 -DTRAMPEDACH_ILP64,$(QUIET) $(BUILD)/ilp64_f90)
	$(call run_quiet,Fortran 90 module on the synthetic grid via TTAU_INIT,$(QUIET) $(BUILD)/synthetic_f90 $(LINEAR))
	$(call run_quiet,Fortran 90: ttau_atmosphere with a bind(C) opacity routine,$(QUIET) $(BUILD)/atmosphere_f90 $(CURVED))
	$(call run_quiet,C on the synthetic grid via TRAMPEDACH_DATA,$(QUIET) TRAMPEDACH_DATA=$(LINEAR) $(BUILD)/test_abi)
	$(call run_quiet,C: the atmosphere through the ABI,$(QUIET) TRAMPEDACH_DATA=$(CURVED) $(BUILD)/atmosphere_c)
	$(call run_quiet,C bad arguments (tests/bad_args.txt),$(QUIET) TRAMPEDACH_DATA=$(LINEAR) $(BUILD)/bad_args tests/bad_args.txt)
	$(call run_quiet,Fortran bad arguments (tests/bad_args.txt),$(QUIET) $(BUILD)/bad_args_f90 tests/bad_args.txt $(LINEAR))
	$(call run_quiet,OpenMP: first call from 8 threads; 1e6 calls parallel vs serial; two opacity routines at once,$(QUIET) TRAMPEDACH_DATA=$(CURVED) $(BUILD)/threads_omp)
	$(call run_quiet,Fortran (OpenMP): a failed TTAU_INIT loads nothing; 8 threads race the retry and load once,$(QUIET) $(BUILD)/retry_omp data/TtauFeH0.dat)
	$(call run_quiet,C (pthreads): a failed TTAU_INIT loads nothing; 8 threads race the retry and load once,$(QUIET) $(BUILD)/retry_threads data/TtauFeH0.dat)
	@echo "== TRAMPEDACH_VERBOSE=1 sends messages to stderr, and only then"
	@$(QUIET) TRAMPEDACH_VERBOSE=1 TRAMPEDACH_DATA=$(LINEAR) $(BUILD)/bad_args tests/bad_args.txt 2> $(BUILD)/verbose.txt > /dev/null
	@grep -q "^trampedach: IERR = -1: invalid argument: TEFF = NaN" $(BUILD)/verbose.txt \
	  && echo "1 passed, 0 failed" || { echo "no message on stderr with TRAMPEDACH_VERBOSE=1"; echo "0 passed, 1 failed"; exit 1; }
	@echo "== the C demo prints the Fortran demo's table"
	@$(MAKE) --no-print-directory demo-c > $(BUILD)/demo_c.txt && $(MAKE) --no-print-directory demo-fortran > $(BUILD)/demo_f.txt \
	  && grep -v '^make' $(BUILD)/demo_c.txt | grep -v "^For the Fortran" > $(BUILD)/demo_c.cmp && grep -v '^make' $(BUILD)/demo_f.txt > $(BUILD)/demo_f.cmp \
	  && cmp -s $(BUILD)/demo_c.cmp $(BUILD)/demo_f.cmp && echo "1 passed, 0 failed" \
	  || { diff $(BUILD)/demo_c.cmp $(BUILD)/demo_f.cmp; echo "0 passed, 1 failed"; exit 1; }

# No floating-point trap on any input: the harness runs with the traps of a
# debug build (MESA's FCtrapNANs) switched on for the whole process.
fpe-test: lib | $(BUILD)
	@mkdir -p $(BUILD)/fpe
	@$(FC) $(FFLAGS) $(FWERROR) -g -ffpe-trap=invalid,zero,overflow -J $(BUILD)/fpe -o $(BUILD)/fpe/fpe_f90 $(MODULE) tests/fortran/fpe_f90.f90 $(CHECK) $(LDLIBS)
	$(call run_quiet,every routine under -ffpe-trap=invalid+zero+overflow: extreme and NaN inputs end normally,$(QUIET) $(BUILD)/fpe/fpe_f90)

# Every complete program of README.md and docs/*.md, compiled and run, and
# what it prints against what the doc shows (the Python ones with the wheel
# python-test installed).
doc-examples: lib
	@echo "== the complete programs of the docs"
	@$(QUIET) python3 scripts/doc_examples.py . $(PY_VENV)/bin/python

# The docs name the version and SONAME Cargo.toml builds.
check-readme:
	@echo "== the docs' version and SONAME"
	@sh scripts/check_docs.sh $(VERSION)

# make install into a scratch prefix, then a C program built against the
# installed copy through pkg-config (shared and static) and through CMake;
# make uninstall must leave the prefix as it was.
INSTALL_TEST := $(CURDIR)/target/install-test
install-test: lib
	@echo "== make install, pkg-config, CMake, make uninstall ($(INSTALL_TEST)/prefix)"
	@rm -rf $(INSTALL_TEST) && mkdir -p $(INSTALL_TEST)/prefix && (cd $(INSTALL_TEST)/prefix && find . | sort) > $(INSTALL_TEST)/before.txt
	@$(MAKE) --no-print-directory install PREFIX=$(INSTALL_TEST)/prefix > $(INSTALL_TEST)/install.log
	@PKG_CONFIG_PATH=$(INSTALL_TEST)/prefix/lib/pkgconfig; export PKG_CONFIG_PATH; \
	  $(CC) $(CFLAGS) -o $(INSTALL_TEST)/installed tests/c/installed.c $$(pkg-config --cflags --libs trampedach) \
	    -Wl,-rpath,$$(pkg-config --variable=libdir trampedach) && $(QUIET) $(INSTALL_TEST)/installed shared \
	  && $(CC) $(CFLAGS) -o $(INSTALL_TEST)/installed_static tests/c/installed.c $$(pkg-config --cflags trampedach) \
	    $$(pkg-config --variable=libdir trampedach)/libtrampedach.a $$(pkg-config --static --libs-only-l trampedach | sed 's/-ltrampedach//') \
	  && $(QUIET) $(INSTALL_TEST)/installed_static static
	@if command -v cmake >/dev/null 2>&1; then \
	  cmake -S tests/cmake -B $(INSTALL_TEST)/cmake -DCMAKE_PREFIX_PATH=$(INSTALL_TEST)/prefix > $(INSTALL_TEST)/cmake.log 2>&1 \
	  && cmake --build $(INSTALL_TEST)/cmake >> $(INSTALL_TEST)/cmake.log 2>&1 \
	  && $(QUIET) $(INSTALL_TEST)/cmake/installed cmake \
	  && ! ldd $(INSTALL_TEST)/cmake/installed_static | grep -q libtrampedach \
	  && $(QUIET) $(INSTALL_TEST)/cmake/installed_static "cmake trampedach::trampedach_static" || { cat $(INSTALL_TEST)/cmake.log; exit 1; }; \
	  $(QUIET) sh tests/cmake/versions.sh $(INSTALL_TEST) $(VERSION); \
	else $(call skip,the CMake checks (find_package and its version rule),cmake not installed); fi
	@$(MAKE) --no-print-directory uninstall PREFIX=$(INSTALL_TEST)/prefix > /dev/null
	@(cd $(INSTALL_TEST)/prefix && find . | sort) > $(INSTALL_TEST)/after.txt
	@cmp -s $(INSTALL_TEST)/before.txt $(INSTALL_TEST)/after.txt && echo "make uninstall left the prefix as it was: 1 passed, 0 failed" \
	  || { echo "make uninstall left:"; diff $(INSTALL_TEST)/before.txt $(INSTALL_TEST)/after.txt; exit 1; }


# The ASTEC T(tau) routine, and its tests against stand-in common blocks.
ASTEC := examples/astec
astec-ttau: lib
	@mkdir -p target/astec
	$(FC) -O2 -std=legacy -c -o target/astec/ttau.o $(ASTEC)/ttau.f
	@echo "target/astec/ttau.o: link it in place of ttau.nnz.d.o with"
	@echo "    -L$(LIBDIR) -ltrampedach -Wl,-rpath,$(LIBDIR)"

astec-example: astec-ttau | $(BUILD)
	@$(FC) $(FFLAGS) -std=legacy -o $(BUILD)/astec_check $(ASTEC)/test/check_ttau.f target/astec/ttau.o $(CHECK) $(LDLIBS)
	$(call run_quiet,ASTEC ttau with val_c (ASTEC's own q),$(QUIET) TRAMPEDACH_TTAU=val_c $(BUILD)/astec_check val_c)
	$(call run_quiet,ASTEC ttau with eddington,$(QUIET) TRAMPEDACH_TTAU=eddington $(BUILD)/astec_check eddington)
	$(call run_quiet,ASTEC ttau with the grid,$(QUIET) TRAMPEDACH_TTAU=grid $(BUILD)/astec_check grid)
	$(call run_expecting,ASTEC ttau: alfa per model with TRAMPEDACH_ASTEC_ALPHA (the outside-grid note said once),$(QUIET) TRAMPEDACH_ASTEC_ALPHA=1.0355 $(BUILD)/astec_check alpha,^ ttau \(trampedach\): Teff =   3700.0 K. log g =  4.800 is outside the grid of simulations,1)
	$(call run_quiet,ASTEC ttau: the note when the surface [M/H] is more than 0.3 dex from the grid's (captured and checked),$(QUIET) $(BUILD)/astec_check metal > $(BUILD)/astec_metal.txt; rc=$$?; grep -v '^ ttau (trampedach): ' $(BUILD)/astec_metal.txt; \
	  test "$$(grep -c 'surface \[M/H\] = -0.63 .X = 0.7000' $(BUILD)/astec_metal.txt)" = 1 \
	  && test "$$(grep -c 'M/H' $(BUILD)/astec_metal.txt)" = 1 \
	  && awk '/a metal-poor star/ {m = 1} m' $(BUILD)/astec_metal.txt | grep -q 'M/H' && exit $$rc)
	$(call run_quiet,ASTEC ttau: no [M/H] note with TRAMPEDACH_DATA (another grid),$(QUIET) TRAMPEDACH_DATA=data/TtauFeH0.dat $(BUILD)/astec_check metal > $(BUILD)/astec_metal2.txt; rc=$$?; grep -v '^ ttau (trampedach): ' $(BUILD)/astec_metal2.txt; \
	  ! grep -q 'M/H' $(BUILD)/astec_metal2.txt && exit $$rc)
	@echo "== ASTEC ttau: a TRAMPEDACH_ASTEC_ALPHA that is not a positive number stops the run"
	@for bad in abc -1 0; do if $(QUIET) TRAMPEDACH_ASTEC_ALPHA=$$bad $(BUILD)/astec_check alpha > /dev/null 2> $(BUILD)/astec_bad.txt; then \
	  echo "TRAMPEDACH_ASTEC_ALPHA=$$bad: not stopped"; exit 1; fi; \
	  grep -q 'TRAMPEDACH_ASTEC_ALPHA must be a positive number' $(BUILD)/astec_bad.txt || { cat $(BUILD)/astec_bad.txt; exit 1; }; done; echo "3 passed, 0 failed"

# valgrind: no invalid reads or writes, no leaks but the grid and the
# thread-local state that live as long as the process.
VALGRIND := valgrind --quiet --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite,indirect

test-valgrind: $(HARNESS)
	@command -v valgrind >/dev/null || { echo "make test-valgrind needs valgrind (apt-get install valgrind)"; exit 1; }
	$(QUIET) $(VALGRIND) $(BUILD)/embedded_f77
	$(QUIET) $(VALGRIND) $(BUILD)/synthetic_f90 $(LINEAR)
	$(QUIET) TRAMPEDACH_DATA=$(LINEAR) $(VALGRIND) $(BUILD)/test_abi
	$(QUIET) TRAMPEDACH_DATA=$(CURVED) $(VALGRIND) $(BUILD)/atmosphere_c
	$(QUIET) TRAMPEDACH_DATA=$(LINEAR) $(VALGRIND) $(BUILD)/bad_args tests/bad_args.txt
	$(QUIET) $(VALGRIND) $(BUILD)/bad_args_f90 tests/bad_args.txt $(LINEAR)

# Benchmark: C through the shared library, as Fortran calls it; SciPy in a
# venv of its own (benchmark-only, skipped with a message when pip cannot
# reach PyPI).
BENCH_VENV := target/bench-venv
BENCH_BASELINE ?= $(BENCH_PREVIOUS_DIR)/target/release/libtrampedach.so
bench: lib wheel $(BUILD)/synthetic_nonuniform.dat bench-previous
	$(CC) -O2 -shared -fPIC -o $(BUILD)/libnoop.so bench/noop.c
	$(CC) -O2 -std=c99 -Iinclude -o $(BUILD)/cold_start bench/cold_start.c $(LDLIBS)
	$(CC) -O2 -std=c99 -Iinclude -Ibench -o $(BUILD)/bench_abi bench/bench_abi.c bench/recipe.c $(LDLIBS) \
	  -L$(BUILD) -lnoop -Wl,-rpath,$(CURDIR)/$(BUILD) -lm -lpthread -ldl
	@$(QUIET) BENCH_BASELINE=$(BENCH_BASELINE) $(BUILD)/bench_abi all data/TtauFeH0.dat tests/data/routine_mesh.txt $(BUILD)/cold_start
	@echo
	@echo "The same q(tau) rows on a NON-UNIFORM depth grid (one load per process, so a second process):"
	@echo
	@$(QUIET) $(BUILD)/bench_abi depths $(BUILD)/synthetic_nonuniform.dat
	@echo
	@mkdir -p $(BUILD)/mesa-bench
	@$(FC) -O2 -Wno-unused-dummy-argument -J $(BUILD)/mesa-bench -I $(MESA) -o $(BUILD)/mesa-bench/time_hooks \
	  $(MODULE) $(MESA)/standin/mesa_standin.f90 $(MESA)/src/run_star_extras.f90 $(MESA)/standin/time_hooks.f90 $(LDLIBS)
	@$(QUIET) $(BUILD)/mesa-bench/time_hooks
	@echo
	@if [ ! -x $(BENCH_VENV)/bin/python ] || ! $(BENCH_VENV)/bin/python -c "import scipy" 2>/dev/null; then \
	  python3 -m venv $(BENCH_VENV) && $(BENCH_VENV)/bin/pip install --quiet numpy scipy >/dev/null; fi; \
	$(BENCH_VENV)/bin/pip install --quiet --force-reinstall --no-deps $(PY_WHEEL) >/dev/null 2>&1 || echo "(pip could not install the wheel $(PY_WHEEL))"; \
	if $(BENCH_VENV)/bin/python -c "import scipy" 2>/dev/null; then $(BENCH_VENV)/bin/python bench/scipy_alpha.py; \
	else echo "(SciPy not available: pip could not install it; the comparison rows are skipped)"; fi

# cargo fuzz needs nightly-only compiler flags; RUSTC_BOOTSTRAP=1 lets the
# stable toolchain accept them (no nightly toolchain is needed).
FUZZ_SECONDS ?= 60
fuzz:
	@command -v cargo-fuzz >/dev/null || $(CARGO) install cargo-fuzz --locked
	cd fuzz && RUSTC_BOOTSTRAP=1 $(CARGO) fuzz run -O parse corpus/parse -- -max_total_time=$(FUZZ_SECONDS)
	cd fuzz && RUSTC_BOOTSTRAP=1 $(CARGO) fuzz run -O evaluate -- -max_total_time=$(FUZZ_SECONDS)

# The demo: the Fortran 90 program when gfortran is there, else the same
# table from C.
demo: lib
	@if command -v $(FC) >/dev/null 2>&1; then $(MAKE) --no-print-directory demo-fortran; \
	else $(MAKE) --no-print-directory demo-c; \
	  echo "For the Fortran demo: apt-get install gfortran (or dnf install gcc-gfortran), then make demo"; fi

demo-fortran: | $(BUILD)
	@$(FC) $(FFLAGS) -J $(BUILD) -o $(BUILD)/alpha_demo $(MODULE) demo/alpha_demo.f90 $(LDLIBS)
	@$(QUIET) $(BUILD)/alpha_demo

demo-c: | $(BUILD)
	@$(CC) $(CFLAGS) -Iinclude -o $(BUILD)/alpha_demo_c demo/alpha_demo.c $(LDLIBS)
	@$(QUIET) $(BUILD)/alpha_demo_c

# The shipped data file is the CDS one, byte for byte (J/MNRAS/442/805).
TTAU_FEH0_MD5 := 61de9b75fc094f601cb811113b6e10f9
check-data:
	@test "$$(wc -c < data/TtauFeH0.dat)" -eq 39796 \
	  || { echo "data/TtauFeH0.dat: not 39796 bytes: not the CDS file"; exit 1; }
	@echo "$(TTAU_FEH0_MD5)  data/TtauFeH0.dat" | md5sum -c --quiet - \
	  || { echo "data/TtauFeH0.dat: md5 is not the CDS file's $(TTAU_FEH0_MD5)"; exit 1; }

include mk/mesa.mk

# Installs what `make` built; builds nothing (sudo's PATH has no cargo).
install:
	@PREFIX="$(PREFIX)" DESTDIR="$(DESTDIR)" VERSION="$(VERSION)" STATIC_LIBS="$$(cat target/native-static-libs.txt 2>/dev/null)" \
	  sh scripts/install.sh install

uninstall:
	@PREFIX="$(PREFIX)" DESTDIR="$(DESTDIR)" VERSION="$(VERSION)" sh scripts/install.sh uninstall

clean:
	$(CARGO) clean

include mk/python.mk
include mk/atmosphere.mk
include mk/yrec.mk
include mk/cesam.mk
include mk/speed.mk
