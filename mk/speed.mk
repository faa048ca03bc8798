# make bench-instructions: instructions and mispredicted branches per call
# of ALPHA_INTERP, HOPF_Q, T_OF_TAU, TAU_OF_T and ALPHA_INTERP_VEC, counted
# by callgrind (bench/count_abi.sh): independent of the machine's load, so
# that a change can be judged on a busy machine. BENCH_BASELINE_DIR=dir (a
# directory holding an older build's libtrampedach.so and .so.0) adds its rows.
# See docs/performance.md.
.PHONY: bench-instructions
bench-instructions: lib | $(BUILD)
	$(CC) $(CFLAGS) -Iinclude -o $(BUILD)/count_abi bench/count_abi.c -L$(LIBDIR) -ltrampedach -lm
	@if command -v valgrind >/dev/null 2>&1; then sh bench/count_abi.sh $(BUILD)/count_abi $(LIBDIR) $(BENCH_BASELINE_DIR); \
	else echo "(valgrind not installed: no instruction counts)"; fi

# The previous release, built beside this tree for make bench's
# before/after table (a row more than 15 % slower than it is a bug): a git
# worktree of BENCH_PREVIOUS in target/bench-previous, built once. make bench
# uses it unless BENCH_BASELINE names another build.
BENCH_PREVIOUS ?= c79474a
BENCH_PREVIOUS_DIR := $(CURDIR)/target/bench-previous
.PHONY: bench-previous
bench-previous:
	@if [ ! -f $(BENCH_PREVIOUS_DIR)/target/release/libtrampedach.so ]; then \
	  rm -rf $(BENCH_PREVIOUS_DIR); git worktree prune; \
	  git worktree add --detach $(BENCH_PREVIOUS_DIR) $(BENCH_PREVIOUS) > /dev/null 2>&1 \
	    || { echo "bench-previous: no git worktree of $(BENCH_PREVIOUS) (set BENCH_BASELINE to an older build instead)"; exit 1; }; \
	  (cd $(BENCH_PREVIOUS_DIR) && $(CARGO) build --quiet --release --lib) || exit 1; \
	fi; ln -sf libtrampedach.so $(BENCH_PREVIOUS_DIR)/target/release/libtrampedach.so.0
