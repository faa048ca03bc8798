# The astero work directory's makefile: MESA's own astero build
# ($(MESA_DIR)/astero/makefile) with the trampedach module compiled first,
# the drop-in trampedach_mesa/ on the include path, and the library linked.
# TRAMPEDACH_PREFIX as in ../../make/makefile; TRAMPEDACH_MESA_DIR: the
# folder that holds trampedach_mesa/ (default: examples/mesa, two up).

ifeq ($(MESA_DIR),)
  $(error MESA_DIR environment variable is not set)
endif

TRAMPEDACH_PREFIX ?= $(shell pkg-config --variable=prefix trampedach 2>/dev/null || echo /usr/local)
TRAMPEDACH_LIBDIR ?= $(TRAMPEDACH_PREFIX)/lib
TRAMPEDACH_MODULE ?= $(TRAMPEDACH_PREFIX)/share/trampedach/fortran/trampedach.F90
TRAMPEDACH_MESA_DIR ?= ../..

# astero's makefile has no RUN_STAR_EXTRA_OBJS: the module's object goes on
# the link line first (LOAD_EXTRAS1), the library last (LOAD_EXTRAS).
LOAD_EXTRAS1 = trampedach.o
LOAD_EXTRAS = -L$(TRAMPEDACH_LIBDIR) -ltrampedach -Wl,-rpath,$(TRAMPEDACH_LIBDIR)

STAR = star

include $(MESA_DIR)/astero/makefile

WORK_COMPILE += -I$(TRAMPEDACH_MESA_DIR)

trampedach.o: $(TRAMPEDACH_MODULE)
	$(WORK_COMPILE) $<

run_star_extras.o: trampedach.o
$(STAR): trampedach.o
