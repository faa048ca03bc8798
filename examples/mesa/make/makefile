# The work directory's makefile: MESA's own build (star/work_standard_makefile)
# with the trampedach module compiled first, the drop-in trampedach_mesa/ on
# the include path, and the library linked.
#
# TRAMPEDACH_PREFIX: where `make install` put the library (lib/, and the
# module source in share/trampedach/fortran/). Default: pkg-config's, else
# /usr/local. TRAMPEDACH_MESA_DIR: the folder that holds trampedach_mesa/
# (default: this work directory).

ifeq ($(MESA_DIR),)
  $(error MESA_DIR environment variable is not set)
endif

TRAMPEDACH_PREFIX ?= $(shell pkg-config --variable=prefix trampedach 2>/dev/null || echo /usr/local)
TRAMPEDACH_LIBDIR ?= $(TRAMPEDACH_PREFIX)/lib
TRAMPEDACH_MODULE ?= $(TRAMPEDACH_PREFIX)/share/trampedach/fortran/trampedach.F90
TRAMPEDACH_MESA_DIR ?= ..

# Both are read by star/work_standard_makefile (before it is included: its
# object list is expanded when its rules are read).
RUN_STAR_EXTRA_OBJS = trampedach.o
LOAD_EXTRAS = -L$(TRAMPEDACH_LIBDIR) -ltrampedach -Wl,-rpath,$(TRAMPEDACH_LIBDIR)

STAR = star

include $(MESA_DIR)/star/work_standard_makefile

# gfortran looks for include files beside the source (src/) and in -I folders.
WORK_COMPILE += -I$(TRAMPEDACH_MESA_DIR)

trampedach.o: $(TRAMPEDACH_MODULE)
	$(WORK_COMPILE) $<

run_star_extras.o: trampedach.o
