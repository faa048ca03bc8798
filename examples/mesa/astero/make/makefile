# The astero work directory's makefile: MESA's own astero build
# ($(MESA_DIR)/astero/makefile) with the trampedach module compiled first,
# the drop-in trampedach_mesa/ on the include path, and the library linked.
# TRAMPEDACH_MESA_DIR: the folder that holds trampedach_mesa/ (default:
# examples/mesa, two up).

ifeq ($(MESA_DIR),)
  $(error MESA_DIR environment variable is not set)
endif

# Where the library is, in this order: TRAMPEDACH_PREFIX (the PREFIX of its
# `make install`); else pkg-config's trampedach; else, for this example as
# shipped, the repository it sits in (its target/release after `make`, and
# fortran/). TRAMPEDACH_LIBDIR and TRAMPEDACH_MODULE may be set instead.
TRAMPEDACH_REPO := $(abspath $(CURDIR)/../../../..)
ifeq ($(origin TRAMPEDACH_PREFIX),undefined)
  TRAMPEDACH_PREFIX := $(shell pkg-config --variable=prefix trampedach 2>/dev/null)
endif
ifneq ($(TRAMPEDACH_PREFIX),)
  TRAMPEDACH_LIBDIR ?= $(TRAMPEDACH_PREFIX)/lib
  TRAMPEDACH_MODULE ?= $(TRAMPEDACH_PREFIX)/share/trampedach/fortran/trampedach.F90
else ifneq ($(wildcard $(TRAMPEDACH_REPO)/fortran/trampedach.F90),)
  TRAMPEDACH_LIBDIR ?= $(TRAMPEDACH_REPO)/target/release
  TRAMPEDACH_MODULE ?= $(TRAMPEDACH_REPO)/fortran/trampedach.F90
endif
# (Checked for every goal but clean, which needs none of it.)
ifneq ($(MAKECMDGOALS),clean)
ifeq ($(TRAMPEDACH_MODULE),)
  $(error trampedach not found: set TRAMPEDACH_PREFIX to the PREFIX you gave its make install (it holds lib/ and share/trampedach/fortran/trampedach.F90), or put PREFIX/lib/pkgconfig on PKG_CONFIG_PATH)
endif
ifeq ($(wildcard $(TRAMPEDACH_MODULE)),)
  $(error trampedach: no $(TRAMPEDACH_MODULE): set TRAMPEDACH_PREFIX to the PREFIX you gave its make install, or TRAMPEDACH_MODULE to its fortran/trampedach.F90)
endif
ifeq ($(wildcard $(TRAMPEDACH_LIBDIR)/libtrampedach.*),)
  $(error trampedach: no libtrampedach in $(TRAMPEDACH_LIBDIR): build it (make in the trampedach repository) and install it, or set TRAMPEDACH_PREFIX or TRAMPEDACH_LIBDIR)
endif
endif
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

# MESA's makefile does not see included files: the drop-in's are named here.
run_star_extras.o: trampedach.o $(wildcard $(TRAMPEDACH_MESA_DIR)/trampedach_mesa/*.inc)
$(STAR): trampedach.o
