/*  The generated parser on the sentences of chapter 5, and its errors
    (issue 3).
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module('../../prolog/language/parser').
:- use_module('../../prolog/language/scanner').
:- use_module('../../prolog/language/semantics').
:- use_module(chapter5).

:- begin_tests(language_parser).

test(every_chapter5_sentence_parses, Failed == []) :-
    findall(S, ( ch5_sentence(_, S),
                 \+ catch(parse_command(S, _), _, fail) ),
            Failed).

test(plain_parser_parses_them_too, Failed == []) :-
    findall(S, ( ch5_sentence(_, S),
                 \+ catch(parse_command(S, _, [parser(plain)]), _, fail) ),
            Failed).

% Factoring must not change the language nor the trees: both parsers give
% the same set of parse trees for every sentence.
test(factored_and_plain_give_the_same_parses, Differ == []) :-
    findall(S, ( suite_sentence_(S),
                 tokenize(S, Ts),
                 findall(T, tskmstr_parser:tokens_tree(Ts, T), F0),
                 findall(T, tskmstr_parser_plain:tokens_tree(Ts, T), P0),
                 msort(F0, F), msort(P0, P),
                 F \== P ),
            Differ).

test(thesis_parse_of_the_peg,
     T == commands(stream_end(
              command_pre_post(
                  mod_one(group_adv(adv_adverb(adverb_word(
                      adverb(completely))))),
                  imp_do(verbs_one(verb_exp(verb_word(verb(affix)))),
                         do_one(np_art(article(the),
                                       ng(noun_word(noun(peg)))))),
                  mod_one(group_pp(pp_goals(goals_one(onegoal(goal(to),
                      np_art(article(the), ng(noun_word(noun(hole)))))))))),
              period))) :-
    parse_command("Completely affix the peg to the hole.", T).

test(dual_word_parsed_as_verb) :-
    parse_command("open the gripper.", T),
    once(sub_term(verb_word(verb(open)), T)).

test(dual_word_parsed_as_adjective) :-
    parse_command("If the box is open, close it.", T),
    once(sub_term(adj_word(adjective(open)), T)).

test(missing_final_period_is_accepted, T1 == T2) :-
    parse_command("open the gripper", T1),
    parse_command("open the gripper.", T2).

test(conditional_with_not) :-
    parse_command("If the box is not open, open the box.", T),
    once(sub_term(adverb(not), T)),
    once(sub_term(adjective(open), T)).

test(long_compound_sentence_parses) :-
    numlist(1, 20, Ns),
    maplist([_, "move the disk up 5 inches"]>>true, Ns, Parts),
    atomic_list_concat(Parts, ' and ', S),
    parse_command(S, _).

test(syntax_error_column_and_expectation,
     error(syntax_error(unexpected(the, 9, Expected)), _)) :-
    parse_command("move the the gripper.", _),
    memberchk(noun, Expected).

test(syntax_error_names_what_was_expected, Expected == ['<']) :-
    catch(parse_command("move the disk to xyzrpyg.", _), E, true),
    E = error(syntax_error(unexpected(period, 24, Expected0)), _),
    subtract(Expected0, ['(', '{'], Expected).

test(sentence_ending_too_early,
     error(syntax_error(unexpected(end_of_sentence, 8, _)), _)) :-
    parse_command("move the", _).

test(empty_line_is_a_syntax_error,
     error(syntax_error(unexpected(end_of_sentence, 0, Expected)), _)) :-
    parse_command("", _),
    memberchk(verb, Expected).

test(unknown_word_comes_from_the_scanner,
     error(syntax_error(unknown_word(gripepr, 9, gripper)), _)) :-
    parse_command("move the gripepr.", _).

test(syntax_error_message, Msg == Expected) :-
    catch(parse_command("move the the gripper.", _), E, true),
    message_string_(E, Msg),
    Expected = "Syntax error at column 9: unexpected 'the'; expected \c
an adjective, an adverb, a coordinate space (xyzrpyg, position), \c
a noun, a pronoun, a number or a vector such as (1,2,3)".

test(parse_errors_leave_no_state, T1 == T2) :-
    parse_command("close the gripper.", T1),
    catch(parse_command("close the the.", _), _, true),
    parse_command("close the gripper.", T2).

test(unknown_parser_option, error(domain_error(oneof([factored, plain]), lalr), _)) :-
    parse_command("open the gripper.", _, [parser(lalr)]).

% Issue 13: a period inside the line joins like 'then'.
test(a_period_inside_the_line_sequences, T1 == T2) :-
    sentence_templates("open the gripper. close it.", T1),
    sentence_templates("open the gripper then close it.", T2).

test(text_after_the_final_period_must_be_a_command,
     error(syntax_error(unexpected(period, 21, _)), _)) :-
    parse_command("open the gripper. the.", _).

% The tabled parser (polynomial) answers when depth-first search would
% take too long; with a tiny search limit every sentence goes through it.
test(tabled_fallback_gives_one_of_the_parses, Bad == []) :-
    findall(S, ( ch5_sentence(_, S),
                 parse_command(S, T, [search_limit(10)]),
                 tokenize(S, Ts),
                 \+ ( tskmstr_parser:tokens_tree(Ts, T0), T0 == T ) ),
            Bad).

test(tabled_fallback_reports_the_same_error,
     error(syntax_error(unexpected(the, 9, _)), _)) :-
    parse_command("move the the gripper.", _, [search_limit(10)]).

% Twenty prepositional phrases and a mistake: depth-first search would
% try about 2^20 ways to group the phrases before giving up.
test(long_sentence_with_a_mistake_ends_in_a_syntax_error,
     error(syntax_error(unexpected(the, Col, Expected)), _)) :-
    length(L, 20),
    maplist(=(" via the door"), L),
    atomic_list_concat(["move the box"|L], S0),
    string_length(S0, Len),
    Col is Len+1,
    atom_concat(S0, ' the.', S),
    parse_command(S, _),
    memberchk(path, Expected).

test(search_limit_must_be_a_count, error(type_error(positive_integer, lots), _)) :-
    parse_command("open the gripper.", _, [search_limit(lots)]).

test(tokens_must_be_a_list, error(type_error(list, open), _)) :-
    tokens_parse(open, _, []).

test(token_list_without_period,
     error(syntax_error(unexpected(end_of_sentence, 9, _)), _)) :-
    tokenize("open the gripper", Ts),
    tokens_parse(Ts, _, []).

% A sentence of the grammar that an operator-English rewrite spoils
% (grab is pick up, X off Y is from Y, are anything is are there
% anything, rad is radians) parses as the grammar says (found by make
% fuzz); a rewritten sentence with a mistake keeps its error.
test(grammar_sentences_the_rewrites_spoil_parse, Bad == []) :-
    findall(S, ( member(S, [ "be upright then grab large, unfix through \c
                              conveyor, through site straight.",
                             "unscrew down and inspect round and roll off \c
                              a jug then rad, washer each at base, m.",
                             "why are anything.",
                             "how an they of both radians of disc is \c
                              anything." ]),
                 \+ catch(parse_command(S, _), _, fail) ),
            Bad).
test(grammar_sentence_the_grab_rewrite_spoils_keeps_grab) :-
    parse_command("be upright then grab large, unfix.", T),
    sub_term(verb(grab), T),
    \+ sub_term(verb(pick), T).
test(grammar_sentence_parses_in_all_parses_mode, true(Trees \== [])) :-
    parse_command_all("be upright then grab large, unfix.", Trees, []).
test(rewritten_sentence_with_a_mistake_keeps_its_error,
     error(syntax_error(unexpected(end_of_sentence, _, _)), _)) :-
    parse_command("please grab the", _).

% The one list of the documented syntax errors: every kind has a
% message that names its column and its word (or number), and a kind
% added without a sample here fails.
test(every_syntax_error_kind_has_a_sample, Missing == []) :-
    findall(K, ( syntax_error_kind(K, _),
                 \+ ( kind_sample_(S, _), subsumes_term(K, S) ) ),
            Missing).
test(every_syntax_error_message_names_column_and_word, Bad == []) :-
    findall(S-Msg,
            ( kind_sample_(S, Word),
              syntax_error_kind(S, Col),
              (   catch(message_string_(error(syntax_error(S), _), Msg),
                        _, fail)
              ->  \+ ( sub_string(Msg, _, _, _, Col),
                       ( Word == none -> true
                       ; sub_string(Msg, _, _, _, Word) ) )
              ;   Msg = no_message
              ) ),
            Bad).
test(syntax_error_kind_is_only_the_documented, fail) :-
    syntax_error_kind(float_overflow, _).

:- end_tests(language_parser).

% kind_sample_(?Error, ?Word): an instance of each documented syntax
% error, and the word or number its message must name (none: only the
% column).
kind_sample_(unknown_word(blorp, 37, none), blorp).
kind_sample_(illegal_character('#', 37), '#').
kind_sample_(number_too_large('1e999', 37), '1e999').
kind_sample_(unexpected(blorp, 37, [noun]), blorp).
kind_sample_(missing_unit(5, 37, distance), '5').
kind_sample_(vague_measure(37, angle), none).
kind_sample_(no_verb(blorp, 37), blorp).
kind_sample_(no_repeat(37), none).
kind_sample_(coordinate_word(y, 37), ' \'y\' ').
kind_sample_(position_unit([400, 0, 300], 37), '400, 0, 300').
kind_sample_(no_numbered(hole5, 37, [hole1, hole2]), hole5).
kind_sample_(question_word(tall, 37, "how tall is the nut?"), tall).
kind_sample_(how_question(blorp, 37), blorp).

% The chapter 5 sentences and those of the other language tests.
suite_sentence_(S) :-
    ch5_sentence(_, S).
suite_sentence_(S) :-
    member(S, [ "find the box on the floor in the closet.",
                "find the box on the floor and in the closet.",
                "grasp the blue, large bolt on the plate.",
                "lift and move the jug to the kiln and to the drier.",
                "move the box via the door onto the pallet.",
                "move the gripper from xyz(0,0,10) via (5,-5) to {1.5,2,.5}.",
                "grasp the box at xyz(1,2,3).",
                "If the box is not open, open the box.",
                "Until the box is not on the pallet, move the box.",
                "If the box and the jug are closed and the lid is on \c
                 the jug, grasp the box.",
                "Grasp the box and place it on the pallet and open it.",
                "find the jug and the pot and grasp them.",
                "move the box left 5 inches.",
                "find the bottom of the box on the top of the pallet."
              ]).

message_string_(E, Msg) :-
    once(phrase(prolog:message(E), Lines)),
    with_output_to(string(Msg0),
                   print_message_lines(current_output, '', Lines)),
    split_string(Msg0, "", "\n", [Msg]).
