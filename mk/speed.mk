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
