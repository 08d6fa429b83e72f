# The command grammar (issues 3 and 4): the parser generated from
# grammar/tskmstr.bnf, factored and plain, into $(GENDIR); the language
# benches and the fuzz target.

# Offers LANG_PARSERS; guarded (see Makefile).
ifndef GRAMMAR_MK
GRAMMAR_MK := 1

LANG_PARSERS := $(GENDIR)/tskmstr_parser.pl $(GENDIR)/tskmstr_parser_plain.pl \
                $(GENDIR)/tskmstr_parser_tabled.pl
LANG_GEN_DEPS := grammar/tskmstr.bnf grammar/bnf2dcg.pl \
                 prolog/language/dictionary.pl

ALL   += $(LANG_PARSERS)
BENCH += bench-language
FUZZ  += fuzz-language

$(GENDIR)/tskmstr_parser.pl: $(LANG_GEN_DEPS) | deps $(GENDIR)
	$(SWIPL) grammar/bnf2dcg.pl --module=tskmstr_parser grammar/tskmstr.bnf $@

$(GENDIR)/tskmstr_parser_plain.pl: $(LANG_GEN_DEPS) | deps $(GENDIR)
	$(SWIPL) grammar/bnf2dcg.pl --plain --module=tskmstr_parser_plain \
	    grammar/tskmstr.bnf $@

$(GENDIR)/tskmstr_parser_tabled.pl: $(LANG_GEN_DEPS) | deps $(GENDIR)
	$(SWIPL) grammar/bnf2dcg.pl --tabled --module=tskmstr_parser_tabled \
	    grammar/tskmstr.bnf $@

.PHONY: bench-language fuzz-language
bench-language: $(LANG_PARSERS)
	@$(SWIPL) tests/bench/bench_language.pl

fuzz-language: $(LANG_PARSERS)
	@$(SWIPL) tests/bench/fuzz_language.pl

# The operator corpora (issue 13): at the template level, then end to end
# on the simulated cell (the four counts of each corpus).
.PHONY: corpus
corpus: $(LANG_PARSERS) all
	@$(SWIPL) tests/bench/corpus_language.pl
	@$(SWIPL) tests/bench/corpus_outcomes.pl

endif
