# The CESAM2k example (examples/cesam): the T(tau) law trampedach_cesam.f
# against stand-ins of CESAM's modules and of the law's interface
# (examples/cesam/test/), and build.sh's checks on a stand-in tree.
# CESAM itself is not needed.
CESAM := examples/cesam
CESAM_QUIET := $(QUIET) -u TRAMPEDACH_CESAM_ALPHA -u TRAMPEDACH_CESAM_LOG
CESAM_X := $(BUILD)/cesam/check_cesam

cesam-example: lib | $(BUILD)
	@mkdir -p $(BUILD)/cesam
	@$(FC) $(FFLAGS) $(FWERROR) -J$(BUILD)/cesam -I$(CESAM) -o $(CESAM_X) \
	  $(CESAM)/test/standin_cesam.f $(CESAM)/test/check_cesam.f90 $(CHECK) $(LDLIBS)
	$(call run_quiet,CESAM law trampedach with eddington: CESAM's edding in closed form; rad; tau_min; TAU_MAX raised to 0.8,$(CESAM_QUIET) TRAMPEDACH_TTAU=eddington $(CESAM_X) eddington > $(BUILD)/cesam/edd.txt; rc=$$?; \
	  grep -v '^trampedach: ' $(BUILD)/cesam/edd.txt; grep -c 'tau_max= 5.000E-01 < 0.8 raised to 0.8' $(BUILD)/cesam/edd.txt | grep -qx 1 && grep -c 'eddington of the library. purely radiative. tau_min= 1.000E-04' $(BUILD)/cesam/edd.txt | grep -qx 1 && exit $$rc)
	$(call run_quiet,CESAM law trampedach with the grid: partials against differences; T = Teff at tau_eff; a bad tau at tau_min,$(CESAM_QUIET) $(CESAM_X) grid > $(BUILD)/cesam/grid.txt; rc=$$?; \
	  grep -v '^trampedach: ' $(BUILD)/cesam/grid.txt; grep -c 'called with tau = 0.000E+00: answered at tau_min (said once)' $(BUILD)/cesam/grid.txt | grep -qx 1 && exit $$rc)
	$(call run_quiet,CESAM law trampedach: alpha per atmosphere with TRAMPEDACH_CESAM_ALPHA; the log; outside the grid said once,$(CESAM_QUIET) TRAMPEDACH_CESAM_ALPHA=1.0355 TRAMPEDACH_CESAM_LOG=$(BUILD)/cesam/log.txt $(CESAM_X) alpha > $(BUILD)/cesam/alpha.txt; rc=$$?; \
	  grep -v '^trampedach: ' $(BUILD)/cesam/alpha.txt; grep -c 'is outside the grid of simulations' $(BUILD)/cesam/alpha.txt | grep -qx 1 \
	  && grep -q 'Teff =   3250.0 K. log g =  1.204 is outside' $(BUILD)/cesam/alpha.txt && grep -c '1.03550000 x ALPHA_INTERP' $(BUILD)/cesam/alpha.txt | grep -qx 1 && exit $$rc)
	@echo "== CESAM law trampedach: [M/H] more than 0.3 dex from the grid's is said once; 0.068 dex is not"
	@$(CESAM_QUIET) $(CESAM_X) metal > $(BUILD)/cesam/metal.txt 2>&1 && grep -c 'more than 0.3 dex from' $(BUILD)/cesam/metal.txt | grep -qx 1 \
	  && grep -q '\[M/H] = 0.558 (Z0 = 6.000E-02, X0 = 6.800E-01)' $(BUILD)/cesam/metal.txt || { cat $(BUILD)/cesam/metal.txt; exit 1; }
	@$(CESAM_QUIET) $(CESAM_X) run > $(BUILD)/cesam/run.txt 2>&1 && ! grep -q 'dex' $(BUILD)/cesam/run.txt || { cat $(BUILD)/cesam/run.txt; exit 1; }; echo "2 passed, 0 failed"
	@echo "== CESAM law trampedach: a bad TRAMPEDACH_CESAM_ALPHA, a library error (unknown relation, Teff < 0), g = 0 stop the run with a message"
	@for bad in abc -1 0; do if $(CESAM_QUIET) TRAMPEDACH_CESAM_ALPHA=$$bad $(CESAM_X) run > /dev/null 2> $(BUILD)/cesam/bad.txt; then \
	  echo "TRAMPEDACH_CESAM_ALPHA=$$bad: not stopped"; exit 1; fi; \
	  grep -q 'TRAMPEDACH_CESAM_ALPHA must be a positive number, not' $(BUILD)/cesam/bad.txt || { cat $(BUILD)/cesam/bad.txt; exit 1; }; done
	@if $(CESAM_QUIET) TRAMPEDACH_TTAU=milne $(CESAM_X) run > /dev/null 2> $(BUILD)/cesam/bad.txt; then echo "TRAMPEDACH_TTAU=milne: not stopped"; exit 1; fi; \
	  grep -q 'trampedach (CESAM law): HOPF_Q2 IERR = -1: .*milne' $(BUILD)/cesam/bad.txt || { cat $(BUILD)/cesam/bad.txt; exit 1; }
	@if $(CESAM_QUIET) $(CESAM_X) badteff > /dev/null 2> $(BUILD)/cesam/bad.txt; then echo "Teff < 0: not stopped"; exit 1; fi; \
	  grep -q 'trampedach (CESAM law): HOPF_Q2 IERR = -1: .*TEFF = -5777' $(BUILD)/cesam/bad.txt || { cat $(BUILD)/cesam/bad.txt; exit 1; }
	@if $(CESAM_QUIET) $(CESAM_X) badg > /dev/null 2> $(BUILD)/cesam/bad.txt; then echo "g = 0: not stopped"; exit 1; fi; \
	  grep -q 'trampedach (CESAM law): grav = 0.000E+00 is not a positive gravity' $(BUILD)/cesam/bad.txt || { cat $(BUILD)/cesam/bad.txt; exit 1; }
	@echo "6 passed, 0 failed"
	$(call run_quiet,CESAM build.sh: a stand-in tree's interfaces accepted; a changed law interface and a missing rad refused,sh $(CESAM)/test/check_build.sh $(CESAM)/build.sh $(BUILD)/cesam/tree)
