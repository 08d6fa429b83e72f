# prolog/tasks/journal.mk: the task journal's durable writer (issue 17),
# its fuzzers and the bench of large task files (bench-task-file).
# FUZZ: fuzz-journal (kill -9 at random moments, a
# full disk at random points), fuzz-input (random hostile input lines).
# SEED=N replays a run; without it each run draws a new seed and prints
# it.

# Offers JOURNAL_LIB; guarded (see Makefile).
ifndef JOURNAL_MK
JOURNAL_MK := 1

include grammar/grammar.mk

JOURNAL_LIB := $(LIBDIR)/journal4pl.so
ALL  += $(JOURNAL_LIB)
FUZZ += fuzz-journal fuzz-input
BENCH += bench-task-file

.PHONY: fuzz-journal fuzz-input bench-task-file

$(JOURNAL_LIB): prolog/tasks/journal4pl.c | deps $(LIBDIR)
	$(CC) -std=c99 -O2 -Wall -Wextra -fPIC $(SWI_CXXFLAGS) $(LDSHARED) \
	    -o $@ $<

# fuzz-journal kills whole sessions (the launcher): the whole program.
fuzz-journal: deps all
	@$(SWIPL) tests/fuzz/fuzz_journal.pl $(SEED)

# fuzz-input parses through the session's parse service.
fuzz-input: $(LANG_PARSERS)
	@$(SWIPL) tests/fuzz/fuzz_input.pl $(SEED)

# Task files are pure Prolog.
bench-task-file: deps
	@$(SWIPL) tests/bench/bench_task_file.pl

endif
