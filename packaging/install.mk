# packaging/install.mk: the commands a user installs (issue 16, section 4).
#
#   make states                      build/state/tskmstr, build/state/visys
#   make install PREFIX=/usr/local   the two commands and their tree
#   make uninstall PREFIX=/usr/local removes exactly what install put there
#   make bench-startup               start-up: saved state beside source
#
# tskmstr and visys are SWI-Prolog saved states (swipl -o STATE -c FILE,
# that is qsave_program/2 with the file's initialization(main, main) as
# the entry point).  They hold the compiled program, the generated parser
# included; they need swipl itself at run time (the state's first line
# starts it).  What they read at run time goes to $(PKGDIR), laid out as
# the checkout is, so that prolog/paths.pl finds it from the state's own
# place (PREFIX/bin/NAME -> PREFIX/lib/tskmstr):
#
#   $(PKGDIR)/lib/       kinematics4pl.so serial4pl.so vision4pl.so journal4pl.so
#   $(PKGDIR)/gen/       the generated parsers
#   $(PKGDIR)/prolog/    robot descriptions, cells, and the sources of the
#                        programs the launcher starts as processes of
#                        their own (the simulated cell, prolog/sim/sim.pl)
#   $(PKGDIR)/vision/    the shape library (shapes/) and the station the
#                        simulator starts (visys.pl and its modules)
#
# DESTDIR (staged installs, packaging) is honoured as usual.  The states
# are not part of `make` (ALL): saving one takes a few seconds; install,
# bench-startup and tests/packaging/test_install.pl build them.

PREFIX  ?= /usr/local
DESTDIR ?=
BINDIR   = $(PREFIX)/bin
PKGDIR   = $(PREFIX)/lib/tskmstr
MANDIR   = $(PREFIX)/share/man/man1

STATE_DIR  := $(BUILD)/state
STATES     := $(STATE_DIR)/tskmstr $(STATE_DIR)/visys
# Every Prolog source a state may hold.
STATE_SRCS := $(shell find prolog vision -name '*.pl' 2>/dev/null) \
              prolog/paths.pl
# What a state needs built before it is saved, named through the
# fragments that build it rather than taken from ALL (which is complete
# only once every fragment is read): the parsers are compiled into it,
# the libraries are loaded while saving.
include c_ext/kinematics.mk
include c_ext/serial.mk
include vision/vision.mk
include prolog/tasks/journal.mk
include grammar/grammar.mk
STATE_BUILT := $(KIN_LIB) $(SERIAL_LIB) $(VISION_LIB) $(JOURNAL_LIB) \
               $(LANG_PARSERS)
INSTALL_LIBS := $(notdir $(KIN_LIB) $(SERIAL_LIB) $(VISION_LIB) \
                         $(JOURNAL_LIB))
MAN_PAGES  := packaging/tskmstr.1 packaging/visys.1

CLEAN += $(STATE_DIR)
BENCH += bench-startup

.PHONY: states install uninstall bench-startup

states: $(STATES)

$(STATE_DIR):
	@mkdir -p $@

# By default qsave_program/2 loads every library predicate it can see and
# saves the state with autoloading off, so that one reached only through
# call/N (or the message system) would be an existence error in the state
# where the sources autoload it.  --autoload=false leaves the flag alone;
# packaging/preload.pl, loaded last, loads those libraries itself (so the
# state need not load them from source when it runs) and keeps
# autoloading on.
STATE_SAVE := $(SWIPL) --autoload=false -q
STATE_DEPS := $(STATE_SRCS) $(STATE_BUILT) packaging/preload.pl \
              packaging/install.mk

$(STATE_DIR)/tskmstr: $(STATE_DEPS) | deps $(STATE_DIR)
	$(STATE_SAVE) -o $@ -c prolog/tskmstr.pl packaging/preload.pl

$(STATE_DIR)/visys: $(STATE_DEPS) | deps $(STATE_DIR)
	$(STATE_SAVE) -o $@ -c vision/visys.pl packaging/preload.pl

install: $(STATES) $(STATE_BUILT)
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(PKGDIR)/lib \
	    $(DESTDIR)$(PKGDIR)/gen $(DESTDIR)$(MANDIR)
	install -m 755 $(STATES) $(DESTDIR)$(BINDIR)/
	install -m 644 $(addprefix $(LIBDIR)/,$(INSTALL_LIBS)) \
	    $(DESTDIR)$(PKGDIR)/lib/
	install -m 644 $(GENDIR)/*.pl $(DESTDIR)$(PKGDIR)/gen/
	find prolog vision -type f \( -name '*.pl' -o -path 'vision/shapes/*' \) \
	    -exec install -D -m 644 {} $(DESTDIR)$(PKGDIR)/{} \;
	install -m 644 $(MAN_PAGES) $(DESTDIR)$(MANDIR)/

uninstall:
	rm -f $(DESTDIR)$(BINDIR)/tskmstr $(DESTDIR)$(BINDIR)/visys
	rm -f $(addprefix $(DESTDIR)$(MANDIR)/,$(notdir $(MAN_PAGES)))
	rm -rf $(DESTDIR)$(PKGDIR)

bench-startup: $(STATES)
	@$(SWIPL) tests/bench/bench_startup.pl
