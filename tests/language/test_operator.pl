/*  Operator English at the template level (issue 13, sections 1 to 5):
    each everyday form gives the templates of a canonical wording that
    already works, or a clean documented template term, or a clear error.
    The demo cell's words are in the dictionary, as in a session.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module('../../prolog/language/parser').
:- use_module('../../prolog/language/scanner').
:- use_module('../../prolog/language/semantics').
:- use_module('../../prolog/language/dictionary').
:- use_module('../../prolog/language/templates_tool').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/repl/parse_service').

:- begin_tests(language_operator).

dict_(D) :-
    cell_load('prolog/cells/demo.pl', Cell),
    cell_dictionary(Cell, D).

ts_(S, Ts) :-
    dict_(D),
    sentence_templates(S, Ts, [dictionary(D)]).

% The templates of each sentence, one after the other (pronouns carry).
seq_ts_(Ss, Ts) :-
    dict_(D),
    foldl(seq_step_(D), Ss, []-[], _-Ts).

seq_step_(D, S, C0-Ts0, C-Ts) :-
    command_templates([dictionary(D)], S, C0, Ts1, C),
    append(Ts0, Ts1, Ts).

same_(S, Canonical) :-
    ts_(S, T1),
    ts_(Canonical, T2),
    assertion(T1 == T2).

err_text_(S, Text) :-
    dict_(D),
    catch(sentence_templates(S, _, [dictionary(D)]), E, true),
    nonvar(E),
    message_text(E, Text).

% ---------------------------------------------------------------- 2 structure

test(then_sequences_like_and) :-
    same_("open the gripper then close the gripper.",
          "open the gripper and close the gripper."),
    same_("open the gripper and then close the gripper.",
          "open the gripper and close the gripper."),
    same_("open the gripper, then close the gripper.",
          "open the gripper and close the gripper."),
    same_("open the gripper; close the gripper",
          "open the gripper and close the gripper."),
    same_("open the gripper; then close the gripper",
          "open the gripper and close the gripper."),
    same_("open the gripper after that close the gripper.",
          "open the gripper and close the gripper.").

test(each_clause_keeps_its_direction_and_distance, Ts == Want) :-
    ts_("move the gripper up 1 inch and then down 1 inch.", Ts),
    seq_ts_(["move the gripper up 1 inch.",
             "move the gripper down 1 inch."], Want).

test(up_and_down_are_two_templates,
     Ts == [com(v(move, [up]), f(gripper, []), f(inch, [adj2(1)]), nil),
            com(v(move, [down]), f(gripper, []), f(inch, [adj2(1)]), nil)]) :-
    ts_("move the gripper up 1 inch and down 1 inch.", Ts).

test(a_measure_without_direction_takes_the_one_before,
     Ts == [com(v(move, [up]), f(disk, []), f(inches, [adj2(5)]), nil),
            com(v(move, [up]), f(disk, []), f(inches, [adj2(3)]), nil)]) :-
    ts_("move the disk up 5 inches and 3 inches.", Ts).

test(phrasal_verbs_either_side_of_the_object) :-
    same_("pick up the nut.", "pick the nut up."),
    same_("put down the nut.", "put the nut down."),
    same_("lift up the nut.", "lift the nut up."),
    ts_("set the nut down.", Ts),
    assertion(Ts == [com(v(set, [down]), nil, f(nut, []), nil)]),
    ts_("pick up the nut.", Ts2),
    assertion(Ts2 == [com(v(pick, [up]), nil, f(nut, []), nil)]).

test(a_particle_belongs_to_its_verb,
     Ts == [com(v(pick, [up]), nil, f(nut, []), nil),
            com(v(move, []), nil, f(nut, []), nil)]) :-
    ts_("pick up and move the nut.", Ts).

test(relative_position_with_a_distance,
     Ts == [com(v(move, []), nil, f(gripper, []),
                tskpln(nil, nil, [gl(rel(above, dist(2, inches)), disk,
                                     [])]))]) :-
    ts_("move the gripper 2 inches above the disk.", Ts).

test(relative_position_without_distance_is_the_clearance,
     Ts == [com(v(move, []), nil, f(gripper, []),
                tskpln(nil, nil, [gl(rel(above, clearance), disk, [])]))]) :-
    ts_("move the gripper above the disk.", Ts).

test(each_relative_direction, Rs == [above, below, left_of, right_of,
                                     in_front_of, behind, left_of,
                                     right_of, above, below]) :-
    maplist([W, R]>>( format(string(S), "move the nut 10 mm ~w the plate.",
                             [W]),
                      ts_(S, [com(_, nil, f(nut, []),
                                  tskpln(nil, nil,
                                         [gl(rel(R, dist(10, mm)), plate,
                                             [])]))]) ),
            ["above", "below", "left of", "right of", "in front of",
             "behind", "to the left of", "to the right of", "over",
             "under"], Rs).

test(fillers_are_dropped) :-
    forall(member(S, ["please open the gripper.",
                      "open the gripper please.",
                      "could you open the gripper?",
                      "would you please open the gripper?",
                      "can you open the gripper?",
                      "kindly open the gripper.",
                      "now open the gripper.",
                      "just open the gripper."]),
           same_(S, "open the gripper.")).

test(a_question_mark_needs_a_polite_request) :-
    err_text_("open the gripper?", Text),
    assertion(sub_string(Text, _, _, _, "Syntax error")).

test(can_you_after_and_starts_a_clause) :-
    same_("open the gripper and could you close it?",
          "open the gripper and close it.").

test(units_and_numbers) :-
    same_("move the disk up 2 in.", "move the disk up 2 inches."),
    same_("move the disk up by 2 inches.", "move the disk up 2 inches."),
    same_("roll the disk 90\u00b0.", "roll the disk 90 degrees."),
    ts_("move the disk up 1/2 inch.", T1),
    assertion(T1 == [com(v(move, [up]), f(disk, []), f(inch, [adj2(0.5)]),
                         nil)]),
    ts_("move the disk up 1e1 mm.", T2),
    assertion(T2 == [com(v(move, [up]), f(disk, []), f(mm, [adj2(10.0)]),
                         nil)]),
    forall(member(U, [m, metre, metres, meter, meters]),
           ( format(string(S), "move the disk up 2 ~w.", [U]),
             same_(S, "move the disk up 2000 mm.") )),
    same_("roll the disk 30 deg.", "roll the disk 30 degrees."),
    same_("roll the disk 1 rad.", "roll the disk 1 radians.").

test(synonyms) :-
    same_("close the hand.", "close the gripper."),
    same_("open the hand 20 units.", "open the gripper 20 units."),
    same_("find the disc.", "find the disk."),
    same_("grab the nut.", "pick up the nut."),
    same_("grab bolt2 and put it into slot4.",
          "pick up bolt2 and put it into slot4.").

test(words_written_apart) :-
    same_("move the gripper to the grasp point of the disk.",
          "move the gripper to the grasp_point of the disk."),
    same_("move the gripper to the t section.",
          "move the gripper to the t_section."),
    same_("move the gripper to the T-section's grasp point.",
          "move the gripper to the grasp_point of the t_section."),
    seq_ts_(["find the disk.", "move the gripper to its grasp point."], T1),
    seq_ts_(["find the disk.",
             "move the gripper to the grasp_point of the disk."], T2),
    assertion(T1 == T2).

test(suggestion_after_joined_words, S == disk) :-
    dict_(D),
    catch(parse_command("find the grasp point on the dsk.", _,
                        [dictionary(D)]),
          error(syntax_error(unknown_word(dsk, _, S)), _), true).

test(in_before_a_noun_phrase_stays_a_locative,
     Ts == [com(v(find, []), nil, f(bolt1, [loc(in, pallet, [])]), nil)]) :-
    ts_("find bolt1 in the pallet.", Ts).

test(bare_number_says_what_is_missing) :-
    err_text_("move the disk up 10.", T1),
    assertion(T1 == "At column 17: 10 what? mm, cm or inches"),
    err_text_("move the disk 10.", T2),
    assertion(T2 == "10 what? mm, cm or inches"),
    err_text_("roll the disk 90.", T3),
    assertion(T3 == "90 what? degrees or radians").

test(bare_number_error_term,
     error(syntax_error(missing_unit(10, 17, distance)), _)) :-
    parse_command("move the disk up 10.", _).

test(a_clause_without_a_verb_continues_the_one_before) :-
    same_("move above the nut then straight down 15 mm.",
          "move above the nut then move straight down 15 mm."),
    same_("move the gripper up 1 inch slowly and then down 1 inch quickly.",
          "move the gripper up 1 inch slowly and then move the gripper \c
           down 1 inch quickly."),
    % a sentence that still does not parse keeps its first error
    err_text_("move above the nut then straight down 15 what.", T),
    assertion(sub_string(T, _, _, _, "Syntax error at column 38: \c
                                      unexpected '15'")).

test(numbered_noun_that_is_not_there) :-
    err_text_("put the nut in slot 6.", T1),
    assertion(T1 == "At column 15: there is no slot6; known: slot1, \c
                     slot2, slot3, slot4, slot5"),
    err_text_("put the nut in slot number 9.", T2),
    assertion(sub_string(T2, _, _, _, "there is no slot9")),
    % a noun after the number: a measure, as before
    ts_("move the gripper 2 inches above slot 4.", _),
    % no numbered nouns of that name: the missing unit, as before
    err_text_("roll the disk 30.", T4),
    assertion(T4 == "30 what? degrees or radians").

test(numbered_noun_error_term,
     error(syntax_error(no_numbered(slot6, 15, [slot1, slot2, slot3, slot4,
                                                slot5])), _)) :-
    dict_(D),
    parse_command("put the nut in slot 6.", _, [dictionary(D)]).

test(long_expectation_says_where_it_stops) :-
    % (by the top is the top of the disk: by_feature below)
    err_text_("grasp the disk by hand.", T1),
    assertion(T1 == "Syntax error at column 15: unexpected 'by': the \c
                     words before column 15 make sense, but 'by' cannot \c
                     go on from them"),
    err_text_("move the gripper slowly ?", T3),
    assertion(sub_string(T3, _, _, _, "make sense, but \"?\" cannot")),
    % a short list of expectations is still named
    err_text_("move the the gripper.", T2),
    assertion(sub_string(T2, _, _, _, "; expected an adjective")).

test(how_question_names_its_forms) :-
    err_text_("how do you the gripper?", T),
    assertion(T == "Syntax error at column 11: unexpected 'the'; a how \c
                    question asks about a verb or task, as in how do you \c
                    insert?, or a command, as in how do you put bolt1 \c
                    into hole1 of the plate?, or a measure, as in how \c
                    tall is the nut?").

test(manner_adverbs_stay_in_the_template,
     Ts == [com(v(move, [slowly, up]), f(disk, []), f(inches, [adj2(2)]),
                nil)]) :-
    ts_("move the disk slowly up 2 inches.", Ts),
    forall(member(A, [slowly, gently, quickly, carefully]),
           manner_adverb(A)).

% ---------------------------------------------------------------- 1 reference

test(numbered_instances) :-
    same_("move the gripper to bolt 2.", "move the gripper to the bolt2."),
    same_("move the gripper to bolt number 2.",
          "move the gripper to the bolt2."),
    same_("grasp the head of bolt 1.", "grasp the head of bolt1.").

test(a_number_before_a_unit_is_a_measure,
     Ts == [com(v(move, [up]), f(bolt, []), f(inches, [adj2(2)]), nil)]) :-
    ts_("move the bolt 2 inches up.", Ts).

test(ordinals, Ts == [com(v(grasp, []), nil,
                          f(hole, [ord(2), loc(of, plate, [])]), nil)]) :-
    ts_("grasp the second hole of the plate.", Ts),
    ts_("grasp the last hole of the plate.", [com(_, _, f(_, [ord(last)|_]),
                                                   _)]),
    ts_("grasp the fifth bolt.", [com(_, _, f(bolt, [ord(5)]), _)]).

test(a_bolt_is_any_bolt_the_bolt_is_not,
     [A, The] == [[com(v(grasp, []), nil, f(bolt, [any]), nil)],
                  [com(v(grasp, []), nil, f(bolt, []), nil)]]) :-
    ts_("grasp a bolt.", A),
    ts_("grasp the bolt.", The).

test(the_other_bolt,
     Ts == [com(v(grasp, []), nil, f(bolt, [other]), nil)]) :-
    ts_("grasp the other bolt.", Ts).

test(plurals_and_quantifiers) :-
    forall(member(S-M, ["find the bolts."-all, "find all the bolts."-all,
                        "find all bolts."-all, "find every bolt."-all,
                        "find each bolt."-all, "find both bolts."-both,
                        "find all of the bolts."-all]),
           ( ts_(S, Ts),
             assertion(Ts == [com(v(find, []), nil, f(bolt, [M]), nil)]) )).

test(quantified_pronoun,
     Ts == [com(v(find, []), nil, f(bolt1, [all]), nil),
            com(v(find, []), nil, f(bolt2, [all]), nil)]) :-
    seq_ts_(["find bolt1 and bolt2.", "find all of them."], Ts0),
    once(append(_, [A, B], Ts0)),
    Ts = [A, B].

test(narrowing_by_place,
     Ts == [com(v(grasp, []), nil, f(head, [loc(of, bolt, [loc(on, slot2,
                                                                [])])]),
                nil)]) :-
    ts_("grasp the head of the bolt on slot2.", Ts).

test(the_table_is_a_noun,
     Ts == [cond(if, [s(disk, is, [loc(on, table, [])])],
                 [com(v(find, []), nil, f(disk, []), nil)])]) :-
    ts_("if the disk is on the table, find the disk.", Ts).

test(that_is_it) :-
    seq_ts_(["find the nut.", "move the gripper to that."], Ts),
    assertion(Ts = [_, com(_, nil, f(gripper, []),
                           tskpln(nil, nil, [gl(to, nut, [])]))]).

test(placement_on_has_a_goal_reading,
     Rs == [[com(v(place, []), nil, f(nut, [loc(on, plate, [])]), nil)],
            [com(v(place, []), nil, f(nut, []),
                 tskpln(nil, nil, [gl(onto, plate, [])]))]]) :-
    dict_(D),
    sentence_readings("place the nut on the plate.", Rs, [dictionary(D)]).

test(placement_verbs_are_data) :-
    findall(V, placement_verb(V), Vs),
    assertion(Vs == [put, place, set, stack, lay, stand, drop]).

test(no_goal_reading_with_a_goal_or_elsewhere) :-
    template_readings([com(v(place, []), nil, f(nut, [loc(on, plate, [])]),
                           tskpln(nil, nil, [gl(to, slot1, [])]))], R1),
    assertion(length(R1, 1)),
    template_readings([com(v(find, []), nil, f(nut, [loc(on, plate, [])]),
                           nil)], R2),
    assertion(length(R2, 1)).

% ---------------------------------------------------------------- 3 questions

test(questions) :-
    forall(member(S-Q,
                  [ "where is the disk?"-where(f(disk, [])),
                    "where's the disk?"-where(f(disk, [])),
                    "where are the bolts?"-where(f(bolt, [all])),
                    "what is on the pallet?"-what_at(on, f(pallet, [])),
                    "what is in slot2?"-what_at(in, f(slot2, [])),
                    "what is at slot3 of the pallet?"-
                        what_at(at, f(slot3, [loc(of, pallet, [])])),
                    "what is the plate on?"-support(f(plate, []), on),
                    "what is the plate sitting on?"-
                        support(f(plate, []), on),
                    "what is bolt1 in?"-support(f(bolt1, []), in),
                    "what parts do you know about?"-list(f(part, [])),
                    "what is the gripper holding?"-holding(f(gripper, [])),
                    "what do you hold?"-holding(f(gripper, [])),
                    "what are you holding?"-holding(f(gripper, [])),
                    "is the nut on the pallet?"-
                        check([s(nut, is, [loc(on, pallet, [])])]),
                    "is the gripper not open?"-
                        check([s(gripper, not, [adj1(open)])]),
                    "how many bolts are there?"-how_many(f(bolt, [all])),
                    "how many bolts?"-how_many(f(bolt, [all])),
                    "what can you do?"-abilities,
                    "how do you insert?"-explain(insert),
                    "what does insert mean?"-explain(insert),
                    "why?"-why,
                    "why did that fail?"-why,
                    "why did it fail?"-why,
                    "what is the nut?"-describe(f(nut, [])),
                    "where is the disk."-where(f(disk, []))
                  ]),
           ( ts_(S, Ts),
             assertion(Ts == [question(Q)]) )).

test(a_question_names_the_referent) :-
    seq_ts_(["where is the nut?", "grasp it."], Ts),
    assertion(Ts == [question(where(f(nut, []))),
                     com(v(grasp, []), nil, f(nut, []), nil)]).

test(question_not_a_command,
     Ts == [question(check([s(disk, is, [loc(on, pallet, [])])]))]) :-
    ts_("is the disk on the pallet.", Ts).

test(unanswerable_question_is_refused) :-
    err_text_("why is the disk?", T),
    assertion(sub_string(T, 0, _, _, "Meaning unclear: I cannot answer")).

test(unanswerable_error_term, error(tskmstr(unsupported(question(how))), _)) :-
    ts_("how is the disk?", _).

% ---------------------------------------------------------------- 4 typos

suggestion_(S, W, Sugg) :-
    dict_(D),
    catch(parse_command(S, _, [dictionary(D)]),
          error(syntax_error(unknown_word(W, _, Sugg)), _), true).

test(misspelt_verb_is_offered_as_the_verb, [W, S] == [mvoe, move]) :-
    suggestion_("mvoe the gripper up 2 inches.", W, S).

test(suggestion_fits_the_position, [W, S] == [gripepr, gripper]) :-
    suggestion_("move the gripepr to the nut.", W, S).

test(suggestion_of_a_class_that_cannot_stand_there_is_not_made,
     [W, S] == [nutt, nut]) :-
    suggestion_("grasp the nutt.", W, S).

test(no_suggestion_that_does_not_fit, [W, S] == [nut, none]) :-
    default_dictionary(D),
    catch(parse_command("grasp the nut.", _, [dictionary(D)]),
          error(syntax_error(unknown_word(W, _, S)), _), true).

test(suggestions_are_relative_to_length) :-
    dictionary_max_edits(3, M3), assertion(M3 == 1),
    dictionary_max_edits(5, M5), assertion(M5 == 1),
    dictionary_max_edits(7, M7), assertion(M7 == 2),
    dictionary_max_edits(2, M2), assertion(M2 == 0),
    default_dictionary(D),
    dictionary_near_words(D, abov, Near),
    assertion(Near = [above|_]),
    assertion(\+ dictionary_nearest_word(D, qz, _)).

test(please_and_above_are_words) :-
    same_("please move the gripper above the nut.",
          "move the gripper above the nut."),
    ts_("move the gripper above the nut.", [com(_, _, _, tskpln(_, _,
        [gl(rel(above, clearance), nut, [])]))]).

test(word_suggestion_predicate, [W, S] == [plase, place]) :-
    dict_(D),
    word_suggestion("plase the nut on the plate.", [dictionary(D)], W, S).

test(word_suggestion_fails_when_all_words_are_known, fail) :-
    word_suggestion("open the gripper.", [], _, _).

% ---------------------------------------------------------------- 5 all parses

test(all_parses_first_is_the_fast_paths) :-
    S = "roll, pitch, and yaw the disk 12 degrees.",
    parse_command(S, T1),
    parse_command_all(S, Ts, []),
    assertion(Ts = [T1, _|_]),
    length(Ts, N),
    sort(Ts, Set),
    assertion(length(Set, N)).

test(all_parses_limit, Ts = [_]) :-
    parse_command_all("roll, pitch, and yaw the disk 12 degrees.", Ts,
                      [max_parses(1)]).

test(all_parses_of_a_bad_sentence_is_the_syntax_error,
     error(syntax_error(unexpected(the, 9, _)), _)) :-
    parse_command_all("move the the gripper.", _, []).

test(readings_first_is_sentence_templates) :-
    S = "Grasp the box and place it on the pallet.",
    sentence_templates(S, Ts),
    sentence_readings(S, [R1|Rs], []),
    assertion(R1 == Ts),
    assertion(Rs \== []).

test(turns) :-
    same_("turn the gripper a quarter turn.", "turn the gripper 90 degrees."),
    same_("turn the gripper 2 turn.", "turn the gripper 720 degrees.").

test(an_ordinal_without_noun_is_one_of_the_last_kind,
     Ts == [com(v(move, []), nil, f(gripper, []),
                tskpln(nil, nil, [gl(to, bolt, [ord(1)])]))]) :-
    seq_ts_(["pick up a bolt.", "move the gripper to the first."], Ts0),
    last(Ts0, T),
    Ts = [T].

test(more_questions) :-
    forall(member(S-Q,
                  [ "is there anything on the plate?"-
                        what_at(on, f(plate, [])),
                    "what units do you use?"-units,
                    "which one did you take?"-holding(f(gripper, [])),
                    "is the disk in the world model?"-
                        check([s(disk, is, [loc(in, world_model, [])])]),
                    "how many parts are in the cell?"-
                        how_many(f(part, [all, loc(in, cell, [])]))
                  ]),
           ( seq_ts_(["pick up a bolt.", S], [_, T]),
             assertion(T == question(Q)) )).

test(more_everyday_forms) :-
    same_("can you pick up the nut, please?", "pick up the nut."),
    same_("first open the gripper, then close it.",
          "open the gripper and close it."),
    same_("ok, open the gripper.", "open the gripper."),
    same_("open the gripper then.", "open the gripper."),
    same_("then open the gripper.", "open the gripper."),
    same_("open the gripper, thank you.", "open the gripper."),
    same_("stop!", "stop."),
    same_("move the gripper up 1 more inch.", "move the gripper up 1 inch."),
    same_("move the gripper half an inch up.",
          "move the gripper 0.5 inch up."),
    same_("move the gripper next to bolt2.",
          "move the gripper beside bolt2."),
    same_("put the nut inside bolt1.", "put the nut in bolt1."),
    same_("move the gripper to 10 mm above the nut.",
          "move the gripper 10 mm above the nut."),
    same_("move the gripper 1/2 inch to the right.",
          "move the gripper right 0.5 inch."),
    seq_ts_(["find the nut.", "let go of it."], [_, T]),
    assertion(T == com(v(release, []), nil, f(nut, []), nil)).

test(placement_in_reads_into,
     Rs == [[com(v(put, []), nil, f(nut, [loc(in, slot4, [])]), nil)],
            [com(v(put, []), nil, f(nut, []),
                 tskpln(nil, nil, [gl(into, slot4, [])]))]]) :-
    dict_(D),
    sentence_readings("put the nut in slot4.", Rs, [dictionary(D)]).

test(placement_locative_over_several_objects,
     Ts == [com(v(put, [back]), nil, f(bolt1, [loc(on, pallet, [])]), nil),
            com(v(put, [back]), nil, f(bolt2, [loc(on, pallet, [])]), nil)]) :-
    ts_("put bolt1 and bolt2 back on the pallet.", Ts).

test(a_little_is_not_a_measure) :-
    err_text_("lift the gripper a little.", T),
    assertion(T == "At column 17: 'a little' is not a measure: say how \c
                    much, in mm, cm or inches").

test(repeating_is_refused_clearly,
     error(syntax_error(no_repeat(0)), _)) :-
    parse_command("do it again.", _).

test(no_verb_says_so) :-
    err_text_("again.", T),
    assertion(sub_string(T, 0, _, _, "Syntax error at column 0: no verb")),
    catch(parse_command("the box.", _), E, true),
    assertion(E = error(syntax_error(no_verb(the, 0)), _)).

test(a_quantifier_with_another_locative_is_refused,
     error(tskmstr(unsupported(quantifier_locative(all, on))), _)) :-
    ts_("find all on the pallet.", _).

test(one_needs_something_before, error(tskmstr(unresolved_pronoun(one)), _)) :-
    ts_("grasp the other one.", _).

test(the_gripper_is_a_referent_only_when_nothing_else_is) :-
    ts_("open the gripper and close it.", [_, T1]),
    assertion(T1 == com(v(close, []), nil, f(gripper, []), nil)),
    seq_ts_(["find the nut.", "close the gripper.", "lift it 1 inch."],
            [_, _, T2]),
    assertion(T2 == com(v(lift, []), f(nut, []), f(inch, [adj2(1)]), nil)),
    seq_ts_(["move the gripper to the top of the disk.", "grasp it."],
            [_, T3]),
    assertion(T3 == com(v(grasp, []), nil, f(disk, []), nil)).

% The normalisation's fast path (no rewrite can start: tokens kept) gives
% what the full pass gives, on seeded random word sequences.
test(fast_path_equals_the_full_pass, Bad == []) :-
    dict_(D),
    dictionary_words(D, Ws),
    Pool =.. [p|Ws],
    functor(Pool, _, PN),
    set_random(seed(13)),
    findall(S, ( between(1, 3000, _),
                 random_between(2, 8, N),
                 length(L, N),
                 maplist([X]>>( random_between(1, PN, I), arg(I, Pool, X) ),
                         L),
                 atomic_list_concat(L, ' ', S) ),
            Ss),
    findall(S, ( member(S, Ss),
                 catch(tokenize_lenient(S, D, T0), _, fail),
                 parser:phrase_pass_(T0, T1),
                 parser:norm_(T1, D, sentence, false, X),
                 normalise_tokens(T0, D, Y),
                 X \== Y ),
            Bad).

% The phrase passes' dispatch (phrase_pass/2: the tokens looked at once,
% only the passes triggered run) gives what every pass run in the
% table's order gives, on the corpora's lines and on sentences made to
% trigger each pass (and two or more at once).
test(phrase_pass_dispatch_equals_every_pass, Bad == []) :-
    dict_(D),
    findall(L, ( member(F, ['tests/dialogues/operator_corpus.txt',
                            'tests/dialogues/operator_corpus2.txt',
                            'tests/dialogues/operator_corpus3.txt']),
                 read_file_to_string(F, Text, []),
                 split_string(Text, "\n", " ", Ls),
                 member(L, Ls),
                 L \== "" ),
            Corpus),
    Made = ["move to x 100 y 200 z 50 mm.", "move to 100, 200, 50 mm.",
            "open the gripper 30 and close it by 5.",
            "put the nut on top of bolt2 with the gripper.",
            "pick up the hole in the middle of the plate using the hand.",
            "move the gripper near the nut.",
            "pick up the bolt nearest to the nut.",
            "move the disk between slot1 and slot2.",
            "close the gripper 10 and move to position 1 2 3 inches."],
    append(Corpus, Made, Ss),
    findall(S-X-Y, ( member(S, Ss),
                     catch(tokenize_lenient(S, D, T0), _, fail),
                     catch(parser:phrase_pass_(T0, X), E1, X = E1),
                     parser:pass_mask_(T0, 0, M),
                     catch(parser:run_passes_(M, T0, Y), E2, Y = E2),
                     X \=@= Y ),
            Bad).

test(phrase_pass_triggers) :-
    dict_(D),
    Mask = [S, M]>>( tokenize_lenient(S, D, T), parser:pass_mask_(T, 0, M) ),
    call(Mask, "open the gripper.", M0),
    assertion(M0 =:= 64),                   % open alone: no pass runs
    parser:phrase_pass_at_(1, gripper_units_, Need),
    assertion(Need =:= 64),
    call(Mask, "move the disk up 10 inches.", M1),
    assertion(M1 =:= 3),                    % coordinates_, gripper_units_
    call(Mask, "pick up the nut with the gripper.", M2),
    assertion(M2 =:= 8),                    % instrument_
    assertion(parser:pass_trigger_(real(_), 3)),
    assertion(\+ parser:pass_trigger_(noun(gripper), _)).

:- end_tests(language_operator).

:- begin_tests(language_operator_scanner).

test(new_tokens, Ts == [t(wh(where), 0), t(apostrophe_s, 5),
                        t(plural(bolt), 8), t(real(0.5), 14),
                        t(noun(degrees), 17), t(semicolon, 18),
                        t(real(10.0), 20), t(question, 24)]) :-
    tokenize("where's bolts 1/2\u00b0; 1e1 ?", Ts).

test(plural_of_an_unknown_noun_is_unknown,
     error(syntax_error(unknown_word(wibbles, 5, _)), _)) :-
    tokenize("find wibbles", _).

test(plurals_with_es_and_ies, Ts == [t(plural(box), 0), t(plural(part), 6)]) :-
    tokenize("boxes parts", Ts).

:- end_tests(language_operator_scanner).
