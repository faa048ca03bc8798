# The YREC example (examples/yrec): trampedach_yrec.f against stand-ins of
# YREC's common blocks, ENVINT, WRTOUT, equation of state and opacity
# (examples/yrec/test/check_yrec.f). YREC itself is not needed.
YREC := examples/yrec
YREC_QUIET := $(QUIET) -u TRAMPEDACH_YREC_ALPHA -u TRAMPEDACH_YREC_LOG -u TRAMPEDACH_YREC_TOL

yrec-example: lib | $(BUILD)
	@mkdir -p $(BUILD)/yrec
	@$(FC) $(FFLAGS) -std=legacy -Wno-unused-dummy-argument -o $(BUILD)/yrec/check_yrec \
	  $(YREC)/test/check_yrec.f $(YREC)/trampedach_yrec.f $(CHECK) $(LDLIBS)
	$(call run_expecting,YREC SURFP/ENVINT with eddington: ATMPRT against closed forms and an RK4 integration (the drop-in's line said once),$(YREC_QUIET) TRAMPEDACH_TTAU=eddington $(BUILD)/yrec/check_yrec eddington,^ trampedach: the surface comes from the library .T.tau. eddington. P at tau_eff where T = Teff. TOL 1.0E-08.,1)
	$(call run_expecting,YREC SURFP with TRAMPEDACH_YREC_TOL=1e-10: AP against the RK4 integration to 3 TOL,$(YREC_QUIET) TRAMPEDACH_TTAU=eddington TRAMPEDACH_YREC_TOL=1e-10 $(BUILD)/yrec/check_yrec eddington,^ trampedach: the surface comes from the library .T.tau. eddington. P at tau_eff where T = Teff. TOL 1.0E-10.,1)
	$(call run_expecting,YREC SURFP/ENVINT with the grid: tau_eff is where T = Teff,$(YREC_QUIET) $(BUILD)/yrec/check_yrec grid,^ trampedach: the surface comes from the library .T.tau. grid.,1)
	$(call run_expecting,YREC: CMIXL per envelope with TRAMPEDACH_YREC_ALPHA; the log; WRTOUT (outside the grid said once),$(YREC_QUIET) TRAMPEDACH_YREC_ALPHA=1.0355 TRAMPEDACH_YREC_LOG=$(BUILD)/yrec/log.txt $(BUILD)/yrec/check_yrec alpha,^ trampedach: (the surface comes from the library .* alpha = 1.03550 x ALPHA_INTERP|Teff =   3000.0 K. log g =  4.500 is outside the grid of simulations),2)
	@echo "== YREC: the note when the surface [M/H] is more than 0.3 dex from the grid's, once; none at Z = 0.02"
	@$(YREC_QUIET) $(BUILD)/yrec/check_yrec metal > $(BUILD)/yrec/metal.txt 2>&1 \
	  && test "$$(grep -c 'surface \[M/H\] = -0.63 (X = 0.7000, Z = 0.0040) differs by more than 0.3 dex' $(BUILD)/yrec/metal.txt)" = 1 \
	  && test "$$(grep -c 'M/H' $(BUILD)/yrec/metal.txt)" = 1 \
	  && $(YREC_QUIET) $(BUILD)/yrec/check_yrec run > $(BUILD)/yrec/run.txt 2>&1 && ! grep -q 'M/H' $(BUILD)/yrec/run.txt \
	  && echo "2 passed, 0 failed" || { cat $(BUILD)/yrec/metal.txt $(BUILD)/yrec/run.txt; exit 1; }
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
