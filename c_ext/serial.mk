# c_ext/serial.mk: the links (issue 6): the termios / pty foreign helper,
# the simulated cell's command-line driver, the link bench and fuzz.
# make fuzz-links [SEED=N]: 1,000 commands under every fault kind; a new
# seed each run unless SEED is given (it is printed).
# socat and ser2net: the link tests use both (a socat pty pair, and
# ser2net serving the simulator's pty over TCP).

include c_ext/native.mk

DEB_PACKAGES += socat ser2net
SERIAL_LIB := $(LIBDIR)/serial4pl.so
ALL += $(SERIAL_LIB)
BENCH += bench-links
FUZZ += fuzz-links

.PHONY: sim bench-links fuzz-links

$(SERIAL_LIB): c_ext/serial4pl.c c_ext/native_error.h c_ext/serial.mk \
               | deps $(LIBDIR)
	$(CC) -std=c99 -O2 -Wall -Wextra -fPIC $(SWI_CXXFLAGS) $(LDSHARED) \
	    -o $@ $< -lutil

# The simulated cell alone, with a prompt for raw controller lines
# (protocol work without the REPL): make sim ARGS=--wire-speed
sim: deps all
	@$(SWIPL) prolog/sim/sim_driver.pl -- $(ARGS)

bench-links: deps all
	@$(SWIPL) tests/bench/bench_links.pl

fuzz-links: deps all
	@$(SWIPL) tests/fuzz/fuzz_links.pl $(SEED)
