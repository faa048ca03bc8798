# The YREC example (examples/yrec): trampedach_yrec.f against stand-ins of
# YREC's common blocks, ENVINT, WRTOUT, equation of state and opacity
# (examples/yrec/test/check_yrec.f). YREC itself is not needed.
YREC := examples/yrec
YREC_QUIET := $(QUIET) -u TRAMPEDACH_YREC_ALPHA -u TRAMPEDACH_YREC_LOG -u TRAMPEDACH_YREC_TOL

yrec-example: lib | $(BUILD)
	@mkdir -p $(BUILD)/yrec
	@$(FC) $(FFLAGS) -std=legacy -Wno-unused-dummy-argument -o $(BUILD)/yrec/check_yrec \
	  $(YREC)/test/check_yrec.f $(YREC)/trampedach_yrec.f $(CHECK) $(LDLIBS)
	$(call run_quiet,YREC SURFP/ENVINT with eddington: ATMPRT against closed forms and an RK4 integration,$(YREC_QUIET) TRAMPEDACH_TTAU=eddington $(BUILD)/yrec/check_yrec eddington > $(BUILD)/yrec/edd.txt; rc=$$?; cat $(BUILD)/yrec/edd.txt; grep -c 'the surface comes from the library' $(BUILD)/yrec/edd.txt | grep -qx 1 && exit $$rc)
	$(call run_quiet,YREC SURFP with TRAMPEDACH_YREC_TOL=1e-10: AP against the RK4 integration to 3 TOL,$(YREC_QUIET) TRAMPEDACH_TTAU=eddington TRAMPEDACH_YREC_TOL=1e-10 $(BUILD)/yrec/check_yrec eddington > $(BUILD)/yrec/edd10.txt; rc=$$?; cat $(BUILD)/yrec/edd10.txt; grep -q 'TOL 1.0E-10' $(BUILD)/yrec/edd10.txt && exit $$rc)
	$(call run_quiet,YREC SURFP/ENVINT with the grid: tau_eff is where T = Teff,$(YREC_QUIET) $(BUILD)/yrec/check_yrec grid)
	$(call run_quiet,YREC: CMIXL per envelope with TRAMPEDACH_YREC_ALPHA; the log; WRTOUT,$(YREC_QUIET) TRAMPEDACH_YREC_ALPHA=1.0355 TRAMPEDACH_YREC_LOG=$(BUILD)/yrec/log.txt $(BUILD)/yrec/check_yrec alpha > $(BUILD)/yrec/alpha.txt; rc=$$?; cat $(BUILD)/yrec/alpha.txt; grep -c 'is outside the grid' $(BUILD)/yrec/alpha.txt | grep -qx 1 && exit $$rc)
	@echo "== YREC: a bad TRAMPEDACH_YREC_ALPHA or TRAMPEDACH_YREC_TOL, a library error (unknown relation, a bad opacity) stop the run with a message"
	@for bad in abc -1 0; do if $(YREC_QUIET) TRAMPEDACH_YREC_ALPHA=$$bad $(BUILD)/yrec/check_yrec run > /dev/null 2> $(BUILD)/yrec/bad.txt; then \
	  echo "TRAMPEDACH_YREC_ALPHA=$$bad: not stopped"; exit 1; fi; \
	  grep -q 'TRAMPEDACH_YREC_ALPHA must be a positive number' $(BUILD)/yrec/bad.txt || { cat $(BUILD)/yrec/bad.txt; exit 1; }; done
	@for bad in abc 0.5 1e-20; do if $(YREC_QUIET) TRAMPEDACH_YREC_TOL=$$bad $(BUILD)/yrec/check_yrec run > /dev/null 2> $(BUILD)/yrec/bad.txt; then \
	  echo "TRAMPEDACH_YREC_TOL=$$bad: not stopped"; exit 1; fi; \
	  grep -q 'TRAMPEDACH_YREC_TOL must be a tolerance' $(BUILD)/yrec/bad.txt || { cat $(BUILD)/yrec/bad.txt; exit 1; }; done
	@if $(YREC_QUIET) TRAMPEDACH_TTAU=milne $(BUILD)/yrec/check_yrec run > /dev/null 2> $(BUILD)/yrec/bad.txt; then echo "TRAMPEDACH_TTAU=milne: not stopped"; exit 1; fi; \
	  grep -q 'trampedach (YREC SURFP): TAU_OF_T IERR = *-[0-9]' $(BUILD)/yrec/bad.txt || { cat $(BUILD)/yrec/bad.txt; exit 1; }
	@if $(YREC_QUIET) $(BUILD)/yrec/check_yrec badkap > /dev/null 2> $(BUILD)/yrec/bad.txt; then echo "a negative opacity: not stopped"; exit 1; fi; \
	  grep -q 'trampedach (YREC SURFP): TTAU_ATMOSPHERE_P IERR = *-6' $(BUILD)/yrec/bad.txt || { cat $(BUILD)/yrec/bad.txt; exit 1; }
	@echo "6 passed, 0 failed"
