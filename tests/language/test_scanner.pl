/*  Scanner and dictionary (issue 3, items 5 to 8).
*/
:- use_module(library(plunit)).
:- use_module('../../prolog/language/scanner').
:- use_module('../../prolog/language/dictionary').
:- use_module('../../prolog/language/parser').   % its messages

:- begin_tests(language_scanner).

test(thesis_example_tokens,
     Ts == [ t(adverb(completely),0), t(verb(affix),11), t(article(the),17),
             t(noun(peg),21), t(goal(to),25), t(article(the),28),
             t(noun(hole),32), t(period,36) ]) :-
    tokenize("Completely affix the peg to the hole.", Ts).

test(words_with_digits_and_underscores,
     Ts == [t(noun(grasp_point),0), t(noun(bolt1),12), t(noun(hole1),18)]) :-
    tokenize("grasp_point bolt1 hole1", Ts).

test(case_is_folded, Ts == [t(verb(move),0), t(noun(robot),5)]) :-
    tokenize("MOVE Robot", Ts).

test(signed_integers_and_reals,
     Ns == [5, -20, -1.5, 0.5, -0.5, 17.25, 3]) :-
    tokenize("5 -20 -1.5 .5 -.5 17.25 +3", Ts),
    findall(N, member(t(real(N), _), Ts), Ns).

test(number_then_period, Ts == [t(real(5),0), t(period,1)]) :-
    tokenize("5.", Ts).

test(commas_and_vector_brackets,
     Ks == [coord(xyzrpyg), '<', real(17), comma, real(0), '>', '(', ')',
            '{', '}', period]) :-
    tokenize("xyzrpyg<17,0>(){}.", Ts),
    findall(K, member(t(K, _), Ts), Ks).

test(dual_word_keeps_its_classes, Ts == [t(dual(open, [adjective, verb]), 0)]) :-
    tokenize("open", Ts).

test(units_directions_and_rotations) :-
    forall(member(W-C, [inches-noun, cm-noun, mm-noun, degrees-noun,
                        radians-noun, units-noun, up-adverb, down-adverb,
                        left-adverb, right-adverb, forward-adverb,
                        backward-adverb, clockwise-adverb,
                        anticlockwise-adverb, counterclockwise-adverb,
                        position-coord, xyzrpyg-coord, from-source,
                        via-path, through-path, into-goal, onto-goal,
                        at-locative, of-locative, if-subconj,
                        until-subconj, and-coordconj, it-pronoun]),
           ( tokenize(W, [t(K, 0)]),
             (   K = dual(_, Cs)
             ->  memberchk(C, Cs)
             ;   K =.. [C, W]
             ) )).

% Not dual: the parser would read 'left 5 inches' as an adjective.
test(directions_are_adverbs_only,
     Ts == [t(adverb(up), 0), t(adverb(down), 3), t(adverb(left), 8),
            t(adverb(right), 13), t(adverb(forward), 19),
            t(adverb(backward), 27)]) :-
    tokenize("up down left right forward backward", Ts).

test(unknown_word_with_suggestion,
     error(syntax_error(unknown_word(gripepr, 9, gripper)), _)) :-
    tokenize("move the gripepr.", _).

test(unknown_word_without_suggestion,
     error(syntax_error(unknown_word(zzyzx, 5, none)), _)) :-
    tokenize("move zzyzx", _).

test(illegal_character, error(syntax_error(illegal_character('$', 5)), _)) :-
    tokenize("move $5", _).

test(illegal_character_message,
     Msg == "Illegal character '-' at column 5") :-
    catch(tokenize("move - 5", _), E, true),
    message_to_codes_(E, Msg).

test(text_as_codes_or_chars, T1-T2 == T-T) :-
    tokenize("move it", T),
    tokenize(`move it`, T1),
    tokenize([m, o, v, e, ' ', i, t], T2).

test(not_text, error(type_error(text, 42), _)) :-
    tokenize(42, _).

test(unknown_word_message,
     Msg == "Unknown word 'gripepr' at column 9; did you mean 'gripper'?") :-
    catch(tokenize("move the gripepr.", _), E, true),
    message_to_codes_(E, Msg).

message_to_codes_(E, Msg) :-
    once(phrase(prolog:message(E), Lines)),
    with_output_to(string(Msg0),
                   print_message_lines(current_output, '', Lines)),
    split_string(Msg0, "", "\n", [Msg]).

:- end_tests(language_scanner).

:- begin_tests(language_dictionary).

test(added_nouns_are_scanned, Ts == [t(noun(bracket), 0), t(noun(slot2), 8)]) :-
    default_dictionary(D0),
    dictionary_add_words(noun, [bracket, "Slot2"], D0, D),
    tokenize("bracket slot2", D, Ts).

test(adding_leaves_the_default_alone,
     error(syntax_error(unknown_word(bracket, 0, _)), _)) :-
    default_dictionary(D0),
    dictionary_add_words(noun, [bracket], D0, _),
    tokenize("bracket", _).

test(second_class_makes_a_dual_word, Cs == [noun, verb]) :-
    default_dictionary(D0),
    dictionary_add_words(noun, [grasp], D0, D),
    dictionary_word_classes(D, grasp, Cs).

test(bad_class, error(domain_error(tskmstr_word_class, colour), _)) :-
    default_dictionary(D0),
    dictionary_add_words(colour, [mauve], D0, _).

test(bad_word, error(domain_error(tskmstr_word, '2nd'), _)) :-
    default_dictionary(D0),
    dictionary_add_words(noun, ['2nd'], D0, _).

test(user_word_file, Ts == [t(verb(weld), 0), t(adjective(mauve), 5),
                             t(noun(seam), 11)]) :-
    tmp_file_stream(text, File, S),
    format(S, "% my words~nword(verb, weld).~nwords(adjective, [mauve, teal]).~nwords(noun, [seam]).~n", []),
    close(S),
    default_dictionary(D0),
    dictionary_load_file(File, [], D0, D),
    delete_file(File),
    tokenize("weld mauve seam", D, Ts).

test(user_word_file_bad_term,
     error(domain_error(tskmstr_word_file_term, noun(x)), _)) :-
    tmp_file_stream(text, File, S),
    format(S, "noun(x).~n", []),
    close(S),
    default_dictionary(D0),
    call_cleanup(dictionary_load_file(File, [], D0, _), delete_file(File)).

test(dictionary_must_be_a_dictionary, error(type_error(dict, []), _)) :-
    dictionary_word_classes([], open, _).

test(nearest_word_by_swap, W == gripper) :-
    default_dictionary(D),
    dictionary_nearest_word(D, gripepr, W).

test(no_nearest_word_when_far, fail) :-
    default_dictionary(D),
    dictionary_nearest_word(D, qqqqqqq, _).

:- end_tests(language_dictionary).
