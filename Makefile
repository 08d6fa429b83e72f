# TSKMSTR build, run and test.  See README.md.
#
# Each component adds itself through a NAME.mk in its own folder
# (c_ext/kinematics.mk, prolog/world/world.mk, vision/vision.mk, ...), one or
# two levels down.  It may
# append to:
#   DEB_PACKAGES   Debian packages it needs (installed by `make deps`)
#   ALL            files `make` must produce (libraries, generated code)
#   BENCH          phony targets that `make bench` runs
#   FUZZ           phony targets that `make fuzz` runs
#   CLEAN          extra files or folders `make clean` removes
# It should build into $(LIBDIR) (foreign libraries) or $(GENDIR)
# (generated Prolog), with `| deps` as an order-only prerequisite.
#
# ALL holds what the programs and the tests load (foreign libraries,
# generated code) and nothing else: a program that only a bench or a fuzz
# target runs (build/obj/kinematics_bench, build/bin/vision_bench, ...) is
# a prerequisite of that target, built when it runs.
#
# A fragment builds only its own component.  What it needs from another
# it names explicitly: the variables a fragment offers (KIN_LIB in
# c_ext/kinematics.mk, SERIAL_LIB in c_ext/serial.mk, VISION_LIB in
# vision/vision.mk, JOURNAL_LIB in prolog/tasks/journal.mk, LANG_PARSERS
# in grammar/grammar.mk, NATIVE_GUARD in c_ext/native.mk) are its
# contract, and a fragment that uses one includes the fragment that
# defines it (`include c_ext/kinematics.mk`), never relying on the order
# of the wildcard include below.  Each such fragment is guarded
# (`ifndef KINEMATICS_MK`), so that being included twice is a no-op.
# A target that runs the whole program (the REPL, the view) depends on
# `all`.

SHELL    := /bin/bash
BUILD    := build
LIBDIR   := $(BUILD)/lib
GENDIR   := $(BUILD)/gen
OBJDIR   := $(BUILD)/obj
SWIPL    := swipl

# Evaluated lazily: swipl may only exist once `deps` has run.
SWI_BASE  = $(shell $(SWIPL) --dump-runtime-variables | \
                sed -n 's/^PLBASE="\(.*\)";/\1/p')
SWI_CXXFLAGS = -I$(SWI_BASE)/include
CXX      ?= g++
CXXFLAGS ?= -std=c++17 -O2 -Wall -Wextra -fPIC
LDSHARED := -shared

DEB_PACKAGES := swi-prolog-nox g++ make pkg-config
ALL   :=
BENCH :=
FUZZ  :=
CLEAN :=

.PHONY: all deps test run bench fuzz clean
all:

include $(sort $(wildcard */*.mk */*/*.mk))

all: $(ALL)

# Install whatever Debian packages are missing; do nothing when all are there.
deps:
	@missing=""; \
	for p in $(sort $(DEB_PACKAGES)); do \
	    dpkg-query -W -f='$${Status}' $$p 2>/dev/null | \
	        grep -q 'install ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	    echo "Installing:$$missing"; \
	    if [ "$$(id -u)" -ne 0 ]; then \
	        echo "Run as root (or install these packages) first." >&2; \
	        exit 1; \
	    fi; \
	    export DEBIAN_FRONTEND=noninteractive; \
	    apt-get update -q && \
	    apt-get install -y -q --no-install-recommends $$missing; \
	fi

$(LIBDIR) $(GENDIR) $(OBJDIR):
	@mkdir -p $@

test: deps all
	@tests/run_all

run: deps all
	@$(SWIPL) prolog/tskmstr.pl $(ARGS)

bench: deps all $(BENCH)

fuzz: deps all $(FUZZ)

clean:
	rm -rf $(BUILD) tests/tmp $(CLEAN)
