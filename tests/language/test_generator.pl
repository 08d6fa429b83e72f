/*  The parser generator grammar/bnf2dcg.pl: its checks and the two forms
    of parser it writes (issue 3, items 1 to 4).
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module('../../grammar/bnf2dcg').

:- begin_tests(language_generator).

fault_line_(File, Fmt-Line, Text) :-
    format(string(Text), Fmt, [File, Line]).

problems_(Text, Ps) :-
    bnf_parse(Text, G),
    bnf_problems(G, [], Ps).

test(the_tskmstr_grammar_has_no_problems, Ps == []) :-
    bnf_read_file('grammar/tskmstr.bnf', G),
    bnf_problems(G, [], Ps).

test(undefined_nonterminal_with_its_line, Ps == [problem(3, undefined('C'))]) :-
    problems_("S ::= A \".\"\nA ::= verb\n  | verb C\n", Ps).

test(unused_nonterminal_with_its_line, Ps == [problem(3, unused('B'))]) :-
    problems_("S ::= A \".\"\nA ::= verb\nB ::= noun\n", Ps).

test(left_recursion_with_its_line, Ps == [problem(2, left_recursive('A'))]) :-
    problems_("S ::= A \".\"\nA ::= A noun | verb\n", Ps).

test(indirect_left_recursion,
     Ps == [problem(2, left_recursive('A')), problem(3, left_recursive('B'))]) :-
    problems_("S ::= A \".\"\nA ::= B noun | verb\nB ::= A verb\n", Ps).

test(rule_that_never_matches,
     Ps == [problem(1, never_matches('S')), problem(2, never_matches('A'))]) :-
    problems_("S ::= A \".\"\nA ::= noun A\n", Ps).

test(unknown_terminal_class, Ps == [problem(2, unknown_class(colour))]) :-
    problems_("S ::= A \".\"\nA ::= colour\n", Ps).

test(duplicate_rule, Ps == [problem(3, duplicate_rule('A'))]) :-
    problems_("S ::= A \".\"\nA ::= verb\nA ::= noun\n", Ps).

test(bnf_syntax_error_has_its_line,
     error(syntax_error(bnf(2, unknown_literal('!'))), _)) :-
    bnf_parse("S ::= A \".\"\nA ::= \"!\"\n", _).

% 5.3.4: COM-VERB-PHR -> COM-VERB-EXP CONN COM-VERB-PHR | COM-VERB-EXP
% parses COM-VERB-EXP once, then a sub-rule chooses.
test(factoring_parses_a_shared_prefix_once,
     Cs =@= [ (s_p(A) --> s_e(B), s_p__1(B, A)),
              (s_p__1(C, p1(C, D, E)) --> s_c(D), s_p(E)),
              (s_p__1(F, p2(F)) --> []) ]) :-
    bnf_parse("P ::= E C P | E\n", G),
    bnf_clauses(G, [factored(true)], Cs).

test(plain_form_has_one_clause_per_alternative,
     Cs =@= [ (s_p(p1(A, B, C)) --> s_e(A), s_c(B), s_p(C)),
              (s_p(p2(D)) --> s_e(D)) ]) :-
    bnf_parse("P ::= E C P | E\n", G),
    bnf_clauses(G, [factored(false)], Cs).

% A run of terminals is one unification (the thesis's `expect` look-ahead).
test(terminal_run_is_matched_at_once,
     Cs =@= [ (s_v(v1(real(A), comma, real(B))) -->
                  [t(real(A), _), t(comma, _), t(real(B), _)]) ]) :-
    bnf_parse("V ::= real \",\" real\n", G),
    bnf_clauses(G, [], Cs).

test(dual_terminal_checks_the_class,
     Cs =@= [ (s_v(v1(verb(A))) --> [t(dual(A, B), _)], {memberchk(verb, B)}) ]) :-
    bnf_parse("V ::= dual:verb\n", G),
    bnf_clauses(G, [], Cs).

% Labels name the constructors: a reordered alternative keeps its name.
test(labels_name_the_constructors,
     Cs =@= [ (s_p(A) --> s_e(B), s_p__1(B, A)),
              (s_p__1(C, one(C)) --> []),
              (s_p__1(D, more(D, E, F)) --> s_c(E), s_p(F)) ]) :-
    bnf_parse("P ::= E @one | E C P @more\n", G),
    bnf_clauses(G, [factored(true)], Cs).

test(alternatives_of_one_rule_may_share_a_label,
     Cs =@= [ (s_v(word(verb(A))) --> [t(verb(A), _)]),
              (s_v(word(verb(B))) --> [t(dual(B, C), _)],
                                      {memberchk(verb, C)}) ]) :-
    bnf_parse("V ::= verb @word | dual:verb @word\n", G),
    bnf_clauses(G, [], Cs).

test(every_alternative_needs_a_label_once_one_has,
     Ps == [problem(2, missing_label('A'))]) :-
    problems_("S ::= A \".\" @s\nA ::= verb\n  | noun @a\n", Ps).

test(a_label_belongs_to_one_rule, Ps == [problem(2, shared_label(x))]) :-
    problems_("S ::= A \".\" @x\nA ::= verb @x\n", Ps).

test(a_label_is_a_lower_case_word,
     error(syntax_error(bnf(1, bad_label)), _)) :-
    bnf_parse("S ::= verb @Big\n", _).

test(command_line_reports_file_and_line, Status-Found-Written == 1-true-false) :-
    tmp_file_stream(text, File, S),
    format(S, "S ::= A \".\"~nA ::= B~n", []),
    close(S),
    tmp_file(parser, OutFile),
    process_create(path(swipl), ['grammar/bnf2dcg.pl', File, OutFile],
                   [stderr(pipe(Err)), stdout(null), process(Pid)]),
    read_string(Err, _, Text),
    close(Err),
    process_wait(Pid, exit(Status)),
    delete_file(File),
    format(string(Want), "~w:2: undefined nonterminal B", [File]),
    (   sub_string(Text, _, _, _, Want)
    ->  Found = true
    ;   Found = false
    ),
    (   exists_file(OutFile)
    ->  Written = true
    ;   Written = false
    ).

% Every kind of fault, each printed with the file and the line of its
% rule or symbol, and no parser written.
test(each_fault_is_reported_with_its_line,
     [Lines, Written] == [Want, false]) :-
    tmp_file_stream(text, File, S),
    format(S, "S ::= A D E \".\"~nA ::= verb | B~nC ::= noun~n\c
               D ::= D noun | verb~nE ::= noun E~n", []),
    close(S),
    tmp_file(parser, Out),
    catch(bnf_write_parser(File, Out, []), Err, true),
    delete_file(File),
    once(phrase(prolog:message(Err), Msg)),
    with_output_to(string(Text),
                   print_message_lines(current_output, '', Msg)),
    split_string(Text, "\n", "", Lines0),
    exclude(==(""), Lines0, Lines),
    maplist(fault_line_(File),
            [ "~w:~w: rule S can never match (no finite derivation)"-1,
              "~w:~w: undefined nonterminal B"-2,
              "~w:~w: unused nonterminal C (not reachable from the \c
               start rule)"-3,
              "~w:~w: left recursion in D"-4,
              "~w:~w: rule E can never match (no finite derivation)"-5 ],
            Want),
    (   exists_file(Out)
    ->  Written = true
    ;   Written = false
    ).

test(factored_option_must_be_boolean, error(type_error(boolean, maybe), _)) :-
    bnf_parse("P ::= verb\n", G),
    bnf_clauses(G, [factored(maybe)], _).

test(tabled_form_calls_its_terminals,
     Cs =@= [ (s_v(v1(real(A), comma, verb(B))) -->
                  tok_(real, t(real(A), _)), tok_(comma, t(comma, _)),
                  dual_tok_(verb, B)) ]) :-
    bnf_parse("V ::= real \",\" dual:verb\n", G),
    bnf_clauses(G, [tabled(true)], Cs).

:- end_tests(language_generator).
