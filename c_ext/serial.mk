# c_ext/serial.mk: the links (issue 6): the termios / pty foreign helper,
# the link bench and fuzz.  Offers SERIAL_LIB; guarded, so that a fragment
# using it includes this one explicitly (see Makefile).
# make fuzz-links [SEED=N]: 1,000 commands under every fault kind; a new
# seed each run unless SEED is given (it is printed).
# socat and ser2net: the link tests use both (a socat pty pair, and
# ser2net serving the simulator's pty over TCP).

ifndef SERIAL_MK
SERIAL_MK := 1

include c_ext/native.mk
include c_ext/kinematics.mk

DEB_PACKAGES += socat ser2net
SERIAL_LIB := $(LIBDIR)/serial4pl.so
ALL += $(SERIAL_LIB)
BENCH += bench-links
FUZZ += fuzz-links

.PHONY: bench-links fuzz-links

$(SERIAL_LIB): c_ext/serial4pl.c c_ext/native_error.h c_ext/serial.mk \
               | deps $(LIBDIR)
	$(CC) -std=c99 -O2 -Wall -Wextra -fPIC $(SWI_CXXFLAGS) $(LDSHARED) \
	    -o $@ $< -lutil

# The link bench and fuzz drive the simulated controller, which loads the
# kinematics library.
bench-links: $(SERIAL_LIB) $(KIN_LIB)
	@$(SWIPL) tests/bench/bench_links.pl

fuzz-links: $(SERIAL_LIB) $(KIN_LIB)
	@$(SWIPL) tests/fuzz/fuzz_links.pl $(SEED)

endif
