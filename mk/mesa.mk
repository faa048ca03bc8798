# MESA (docs/mesa.md): the drop-in examples/mesa/trampedach_mesa/ in the work
# directory examples/mesa, against stand-ins of the MESA modules they use.
#
#   make mesa-example   (in make test) the hooks of modes 0 and 1 on stand-in
#                       stars against hydro_Ttau's numbers; mode 2 against
#                       hydro_Ttau's own code to 1e-12, its walk and q nodes
#                       bit for bit; the astero example's
#                       set_param and constraints; the work directory as
#                       shipped: its make/makefile, ./mk and ./rn on a stand-in
#                       MESA_DIR
#   make mesa-real MESA_DIR=<a build of MESA 26.4.1's modules>
#                       (not in make test: needs MESA) examples/mesa,
#                       examples/mesa/astero and MESA's own star/work with
#                       docs/mesa.md's diff, built with MESA's own flags

MESA := examples/mesa
MESA_STANDIN := $(BUILD)/mesa-dir
MESA_WORK := $(BUILD)/mesa-work
MESA_BARE := $(BUILD)/mesa-bare
MESA_IN_REPO := $(BUILD)/mesa-in-repo
# No TRAMPEDACH_* and no pkg-config file of trampedach to be found.
MESA_NOTHING_SET = env -u TRAMPEDACH_PREFIX -u TRAMPEDACH_LIBDIR -u TRAMPEDACH_MODULE -u PKG_CONFIG_PATH \
  PKG_CONFIG_LIBDIR=/nonexistent MESA_DIR=$(CURDIR)/$(MESA_STANDIN)
MESA_HOOKS = $(FC) $(FFLAGS) -Wno-unused-dummy-argument -J $(BUILD)/mesa -I $(MESA) \
  $(MODULE) $(MESA)/standin/mesa_standin.f90 $(MESA)/src/run_star_extras.f90

mesa-example: lib | $(BUILD)
	@echo "== examples/mesa: the drop-in in the work directory's run_star_extras.f90, stand-in MESA modules"
	@mkdir -p $(BUILD)/mesa
	@$(MESA_HOOKS) $(MESA)/standin/check_hooks.f90 $(CHECK) -o $(BUILD)/mesa/standin $(LDLIBS)
	$(call run_expecting,MESA hooks (modes 0 and 1) on stand-in stars against hydro_Ttau's numbers (an invalid mode said by the setup and the update; a surface [M/H] of -0.63 said once),$(QUIET) $(BUILD)/mesa/standin,^trampedach: (x_integer_ctrl.1. = 5 is no mode: 0 the photosphere|surface \[M/H\] = -0.63 .X = 0.7000. Z = 0.0040. differs by more than 0.3 dex from the grid.s \[Fe/H\] = 0 .X = 0.7370. Z = 0.0180.: q.tau. and alpha are those of solar metallicity .reported once.$$),3)
	@$(MESA_HOOKS) $(MESA)/standin/check_compat.f90 $(CHECK) -o $(BUILD)/mesa/compat $(LDLIBS)
	$(call run_quiet,MESA mode 2 (hydro_Ttau's numbers) against hydro_Ttau's own code to 1e-12,$(QUIET) TRAMPEDACH_DATA=$(CURDIR)/data/TtauFeH0.dat $(BUILD)/mesa/compat)
	@$(MESA_HOOKS) $(MESA)/standin/check_walk.f90 $(CHECK) -o $(BUILD)/mesa/walk $(LDLIBS)
	$(call run_quiet,MESA mode 2: hydro_Ttau's walk and q nodes bit for bit over 150 points in a row,$(QUIET) TRAMPEDACH_DATA=$(CURDIR)/data/TtauFeH0.dat $(BUILD)/mesa/walk)
	@mkdir -p $(BUILD)/mesa-astero
	@$(FC) $(FFLAGS) -Wno-unused-dummy-argument -J $(BUILD)/mesa-astero -I $(MESA) -o $(BUILD)/mesa-astero/check \
	  $(MODULE) $(MESA)/standin/mesa_standin.f90 $(MESA)/standin/astero_standin.f90 $(MESA)/astero/src/run_star_extras.f90 \
	  $(MESA)/standin/check_astero.f90 $(CHECK) $(LDLIBS)
	$(call run_expecting,MESA astero example: set_param and set_constraint_value through the drop-in (an unknown parameter said),$(QUIET) $(BUILD)/mesa-astero/check,^set_param: no parameter f_ov$$,1)
	@# The work directory as shipped: its make/makefile, ./mk and ./rn on a stand-in MESA_DIR.
	@rm -rf $(MESA_WORK) $(MESA_STANDIN) && mkdir -p $(MESA_STANDIN)/lib $(MESA_STANDIN)/include $(MESA_STANDIN)/obj
	@cp -R $(MESA)/standin/mesa_dir/. $(MESA_STANDIN)/
	@cd $(MESA_STANDIN)/obj && $(FC) -O2 -J ../include -c $(CURDIR)/$(MESA)/standin/mesa_standin.f90 \
	  ../star/job/run_star_support.f90 $(CURDIR)/$(CHECK) && ar rcs ../lib/libstandin_star.a *.o
	@mkdir -p $(MESA_WORK) && cp -R $(MESA)/inlist $(MESA)/inlist_project $(MESA)/mk $(MESA)/rn $(MESA)/re $(MESA)/clean \
	  $(MESA)/make $(MESA)/src $(MESA)/trampedach_mesa $(MESA_WORK)/
	@cd $(MESA_WORK) && MESA_DIR=$(CURDIR)/$(MESA_STANDIN) TRAMPEDACH_LIBDIR=$(LIBDIR) \
	  TRAMPEDACH_MODULE=$(CURDIR)/$(MODULE) ./mk > mk.log 2>&1 || { cat mk.log; exit 1; }
	$(call run_quiet,the MESA work directory as shipped: ./mk and ./rn on a stand-in MESA_DIR,(cd $(MESA_WORK) && $(QUIET) ./rn))
	@echo "== the MESA work directory as shipped: a new copy of the drop-in's include files rebuilds run_star_extras.o"
	@cd $(MESA_WORK)/make && export MESA_DIR=$(CURDIR)/$(MESA_STANDIN) TRAMPEDACH_LIBDIR=$(LIBDIR) TRAMPEDACH_MODULE=$(CURDIR)/$(MODULE) \
	  && ! make -n run_star_extras.o | grep -q run_star_extras.f90 && sleep 1 && touch ../trampedach_mesa/trampedach_mesa_proc.inc \
	  && make -n run_star_extras.o | grep -q run_star_extras.f90 \
	  && echo "2 passed, 0 failed" || { echo "a new trampedach_mesa_proc.inc does not rebuild run_star_extras.o"; exit 1; }
	@echo "== the MESA work directory as shipped: ./re without a photo says so, ./re NAME starts from photos/NAME"
	@cd $(MESA_WORK) && rm -rf photos restart_photo && if ./re x003 > re.log 2>&1; then echo "./re ran without a photo"; exit 1; fi; \
	  grep -q '^re: no photo photos/x003 to restart from' re.log || { cat re.log; exit 1; }; \
	  mkdir -p photos && echo photo > photos/x003 && ./re > re.log 2>&1 && cmp -s photos/x003 restart_photo \
	  && grep -q '^restart from photos/x003' re.log && grep -q '^step 3 ' re.log \
	  && ./rn > rn.log 2>&1 && [ ! -e restart_photo ] && echo "3 passed, 0 failed" || { cat re.log; exit 1; }
	@# Nothing set, outside the repository: the makefile's own error says what to set.
	@rm -rf $(MESA_BARE) && mkdir -p $(MESA_BARE) && cp -R $(MESA)/inlist $(MESA)/inlist_project $(MESA)/mk $(MESA)/rn $(MESA)/clean \
	  $(MESA)/make $(MESA)/src $(MESA)/trampedach_mesa $(MESA_BARE)/
	@echo "== the MESA work directory outside the repository, nothing set: make says what to set"
	@if (cd $(MESA_BARE) && $(MESA_NOTHING_SET) ./mk) > $(MESA_BARE)/mk.log 2>&1; then echo "./mk found a library where none was named"; exit 1; fi; \
	  grep -q 'trampedach not found: set TRAMPEDACH_PREFIX to the PREFIX you gave its make install' $(MESA_BARE)/mk.log \
	    && ! grep -q '/usr/local' $(MESA_BARE)/mk.log && echo "1 passed, 0 failed" || { cat $(MESA_BARE)/mk.log; exit 1; }
	@# Nothing set, as shipped in the repository: the repository's library and module.
	@rm -rf $(MESA_IN_REPO) && mkdir -p $(MESA_IN_REPO)/examples/mesa $(MESA_IN_REPO)/target \
	  && ln -s $(CURDIR)/fortran $(MESA_IN_REPO)/fortran && ln -s $(LIBDIR) $(MESA_IN_REPO)/target/release \
	  && cp -R $(MESA)/inlist $(MESA)/inlist_project $(MESA)/mk $(MESA)/rn $(MESA)/clean $(MESA)/make $(MESA)/src \
	    $(MESA)/trampedach_mesa $(MESA_IN_REPO)/examples/mesa/
	@cd $(MESA_IN_REPO)/examples/mesa && $(MESA_NOTHING_SET) ./mk > mk.log 2>&1 || { cat mk.log; exit 1; }
	$(call run_quiet,the MESA work directory in the repository and nothing set: the library of the repository (./mk and ./rn),(cd $(MESA_IN_REPO)/examples/mesa && $(QUIET) ./rn))

# The real MESA build in the loop (a development check, not in make test:
# it needs MESA_DIR = a build of MESA 26.4.1's modules, e.g. by the recipe of
# docs/mesa.md). Each work directory is built by its own ./mk with MESA's
# work-directory flags; a compiler warning about our files fails it (the one
# linker note about MESA's own atm_support.o is not ours).
MESA_REAL := $(CURDIR)/$(BUILD)/mesa-real
MESA_REAL_ENV = TRAMPEDACH_LIBDIR=$(LIBDIR) TRAMPEDACH_MODULE=$(CURDIR)/$(MODULE)
define mesa_real_mk
	@cd $(1) && $(MESA_REAL_ENV) ./mk > mk.log 2>&1 || { cat mk.log; exit 1; }
	@! grep -i 'warning\|error' $(1)/mk.log | grep -v '^gfortran\|atm_support.o: requires executable stack' \
	  || { echo "$(1): warnings"; exit 1; }
	@test -x $(1)/star && echo "$(2): compiled with MESA's flags, ./star linked"
endef

mesa-real: lib
	@test -f "$(MESA_DIR)/lib/libstar.a" && test -f "$(MESA_DIR)/lib/libastero.a" \
	  || { echo "make mesa-real needs MESA_DIR=<a build of MESA 26.4.1's modules with astero>"; exit 1; }
	@rm -rf $(MESA_REAL) && mkdir -p $(MESA_REAL)/example
	@cp -R $(MESA)/inlist $(MESA)/inlist_project $(MESA)/mk $(MESA)/rn $(MESA)/clean $(MESA)/make $(MESA)/src \
	  $(MESA)/trampedach_mesa $(MESA)/astero $(MESA_REAL)/example/
	$(call mesa_real_mk,$(MESA_REAL)/example,examples/mesa)
	$(call mesa_real_mk,$(MESA_REAL)/example/astero,examples/mesa/astero)
	@sh $(MESA)/new_work_dir.sh $(MESA_REAL)/star_work > /dev/null
	$(call mesa_real_mk,$(MESA_REAL)/star_work,MESA's star/work with docs/mesa.md's diff (new_work_dir.sh))
	@cd $(MESA) && python3 check_inlists.py inlist inlist_project astero/inlist astero/inlist_project \
	  astero/inlist_astero_search_controls
