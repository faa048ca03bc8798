# The work directory's makefile: MESA's own build (star/work_standard_makefile)
# with the trampedach module compiled first and the library linked.
#
# TRAMPEDACH_PREFIX: where `make install` put the library (lib/, and the
# module source in share/trampedach/fortran/). Default: pkg-config's, else
# /usr/local.

ifeq ($(MESA_DIR),)
  $(error MESA_DIR environment variable is not set)
endif

TRAMPEDACH_PREFIX ?= $(shell pkg-config --variable=prefix trampedach 2>/dev/null || echo /usr/local)
TRAMPEDACH_LIBDIR ?= $(TRAMPEDACH_PREFIX)/lib
TRAMPEDACH_MODULE ?= $(TRAMPEDACH_PREFIX)/share/trampedach/fortran/trampedach.F90

# Both are read by star/work_standard_makefile (before it is included: its
# object list is expanded when its rules are read).
RUN_STAR_EXTRA_OBJS = trampedach.o
LOAD_EXTRAS = -L$(TRAMPEDACH_LIBDIR) -ltrampedach -Wl,-rpath,$(TRAMPEDACH_LIBDIR)

STAR = star

include $(MESA_DIR)/star/work_standard_makefile

trampedach.o: $(TRAMPEDACH_MODULE)
	$(WORK_COMPILE) $<

run_star_extras.o: trampedach.o
