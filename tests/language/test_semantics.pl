/*  The semantic processor: parse tree to command templates (issue 4).
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module('../../prolog/language/semantics').
:- use_module('../../prolog/language/parser').
:- use_module('../../prolog/language/dictionary').
:- use_module(chapter5).
:- use_module(chapter5_templates).

:- begin_tests(language_semantics).

test(every_chapter5_sentence_has_its_expected_templates) :-
    forall(ch5_sentence(_, S), ch5_templates(S, _)).

test(chapter5_templates, [forall(ch5_templates(S, Expected)), T == Expected]) :-
    sentence_templates(S, T).

% The plain parser accepts the same sentences with the same set of parse
% trees (tests/language/test_parser.pl), but searches in another order, so
% its FIRST parse may differ: for 'roll, pitch, and yaw the disk 12
% degrees.' it first finds three commands, 'roll', 'pitch' and 'yaw the
% disk 12 degrees'.  The templates are defined on the factored parser's
% first parse.
test(plain_parser_first_parse_can_differ,
     T == [com(v(roll, []), nil, nil, nil), com(v(pitch, []), nil, nil, nil),
           com(v(yaw, []), f(disk, []), f(degrees, [adj2(12)]), nil)]) :-
    sentence_templates("roll, pitch, and yaw the disk 12 degrees.", T,
                       [parser(plain)]).

% 5.4.3
test(completely_affix_the_peg,
     T == [com(v(affix, [completely]), nil, f(peg, []),
               tskpln(nil, nil, [gl(to, hole, [])]))]) :-
    sentence_templates("Completely affix the peg to the hole.", T).

% 5.4.2: all operations on one object before the next.
test(clean_and_dry,
     T == [com(v(clean, []), nil, f(floor, []), nil),
           com(v(dry, []), nil, f(floor, []), nil),
           com(v(clean, []), nil, f(window, []), nil),
           com(v(dry, []), nil, f(window, []), nil)]) :-
    sentence_templates("Clean and dry the floor and the window.", T).

test(particle_makes_indirect_and_direct_object,
     T == [com(v(move, [up]), f(box, []), f(inches, [adj2(5)]), nil)]) :-
    sentence_templates("Move the box 5 inches up.", T).

test(successive_locatives_nest,
     T == [com(v(find, []), nil,
               f(box, [loc(on, floor, [loc(in, closet, [])])]), nil)]) :-
    sentence_templates("find the box on the floor in the closet.", T).

test(conjoined_locatives_are_siblings,
     T == [com(v(find, []), nil,
               f(box, [loc(on, floor, []), loc(in, closet, [])]), nil)]) :-
    sentence_templates("find the box on the floor and in the closet.", T).

test(adjectives_before_locatives,
     T == [com(v(grasp, []), nil,
               f(bolt, [adj1(blue), adj1(large), loc(on, plate, [])]), nil)]) :-
    sentence_templates("grasp the blue, large bolt on the plate.", T).

test(verbs_and_plans_distributed,
     T == [com(v(lift, []), nil, f(jug, []), tskpln(nil, nil, [gl(to, kiln, [])])),
           com(v(move, []), nil, f(jug, []), tskpln(nil, nil, [gl(to, kiln, [])])),
           com(v(lift, []), nil, f(jug, []), tskpln(nil, nil, [gl(to, drier, [])])),
           com(v(move, []), nil, f(jug, []), tskpln(nil, nil, [gl(to, drier, [])]))]) :-
    sentence_templates("lift and move the jug to the kiln and to the drier.", T).

test(path_without_source,
     T == [com(v(move, []), nil, f(box, []),
               tskpln(nil, [pth(via, door, [])], [gl(onto, pallet, [])]))]) :-
    sentence_templates("move the box via the door onto the pallet.", T).

% Vectors wherever a noun can stand.
test(vector_goal,
     T == [com(v(move, []), nil, f(handle, []),
               tskpln(nil, nil, [gl1(to, dim7(17, 0, 0, 0, 180, 0, 0))]))]) :-
    sentence_templates("move the handle to xyzrpyg(17,0,0,0,180,0,0).", T).

test(vector_joint_position,
     T == [com(v(move, []), nil, f(robot, []),
               tskpln(nil, nil, [gl1(to, dim7(9000, 0, 0, 3000, 0, 0, 0))]))]) :-
    sentence_templates("move the robot to position(9000,0,0,3000,0,0,0).", T).

test(six_number_vector,
     T == [com(v(assign, []), nil, f(safe_place, []),
               tskpln(nil, nil, [gl1(to, dim6(17, 0, 0, 0, 0, 0))]))]) :-
    sentence_templates("assign safe_place to xyzrpyg<17,0,0,0,0,0>.", T).

test(vector_source_path_and_goal,
     T == [com(v(move, []), nil, f(gripper, []),
               tskpln([src1(from, dim3(0, 0, 10))], [pth1(via, dim2(5, -5))],
                      [gl1(to, dim3(1.5, 2, 0.5))]))]) :-
    sentence_templates("move the gripper from xyz(0,0,10) via (5,-5) to {1.5,2,.5}.", T).

test(vector_direct_object_and_dim1,
     T == [com(v(find, []), nil, f(dim1(5), []), nil)]) :-
    sentence_templates("find (5).", T).

test(vector_in_a_locative,
     T == [com(v(grasp, []), nil, f(box, [loc(at, dim3(1, 2, 3), [])]), nil)]) :-
    sentence_templates("grasp the box at xyz(1,2,3).", T).

% Conditions: s(Subject, is|not, Adjs).
test(condition_with_locative,
     T == [cond(if, [s(box, is, [loc(on, pallet, [])])],
                [com(v(grasp, []), nil, f(box, []), nil)])]) :-
    sentence_templates("If the box is on the pallet, grasp the box.", T).

test(condition_with_not,
     T == [cond(if, [s(box, not, [adj1(open)])],
                [com(v(open, []), nil, f(box, []), nil)])]) :-
    sentence_templates("If the box is not open, open the box.", T).

test(condition_with_not_on_the_pallet,
     T == [cond(if, [s(box, not, [loc(on, pallet, [])])],
                [com(v(grasp, []), nil, f(box, []), nil)])]) :-
    sentence_templates("If the box is not on the pallet, grasp the box.", T).

test(condition_with_not_and_locative,
     T == [cond(until, [s(box, not, [loc(on, pallet, [])])],
                [com(v(move, []), nil, f(box, []), nil)])]) :-
    sentence_templates("Until the box is not on the pallet, move the box.", T).

test(condition_on_several_subjects,
     T == [cond(if, [s(box, is, [adj1(closed)]), s(jug, is, [adj1(closed)]),
                     s(lid, is, [loc(on, jug, [])])],
                [com(v(grasp, []), nil, f(box, []), nil)])]) :-
    sentence_templates("If the box and the jug are closed and the lid is on the jug, grasp the box.", T).

test(condition_with_transitive_verb_is_unsupported,
     error(tskmstr(unsupported(condition_verb(grasp))), _)) :-
    sentence_templates("If the robot grasp the box, open the gripper.", _).

% Pronouns (6.1.3).
test(pronoun_in_the_same_sentence,
     T == [com(v(grasp, []), nil, f(box, []), nil),
           com(v(place, []), nil, f(box, [loc(on, pallet, [])]), nil)]) :-
    sentence_templates("Grasp the box and place it on the pallet.", T).

test(pronoun_from_a_condition,
     T == [cond(if, [s(box, is, [adj1(open)])],
                [com(v(close, []), nil, f(box, []), nil)])]) :-
    sentence_templates("If the box is open, close it.", T).

test(pronoun_skips_measures,
     T == [com(v(move, [up]), f(box, []), f(inches, [adj2(5)]), nil),
           com(v(move, []), nil, f(box, []), tskpln(nil, nil, [gl(to, pallet, [])]))]) :-
    sentence_templates("Move the box up 5 inches and move it to the pallet.", T).

test(it_is_the_last_of_the_group,
     T == [com(v(find, []), nil, f(jug, []), nil),
           com(v(find, []), nil, f(pot, []), nil),
           com(v(grasp, []), nil, f(pot, []), nil)]) :-
    sentence_templates("find the jug and the pot and grasp it.", T).

test(them_after_a_condition_on_two_clauses,
     T == [cond(if, [s(box, is, [adj1(open)]), s(jug, is, [adj1(closed)])],
                [com(v(close, []), nil, f(box, []), nil),
                 com(v(close, []), nil, f(jug, []), nil)])]) :-
    sentence_templates("If the box is open and the jug is closed, close them.",
                       T).

test(them_is_the_last_group,
     T == [com(v(find, []), nil, f(jug, []), nil),
           com(v(find, []), nil, f(pot, []), nil),
           com(v(grasp, []), nil, f(jug, []), nil),
           com(v(grasp, []), nil, f(pot, []), nil)]) :-
    sentence_templates("find the jug and the pot and grasp them.", T).

% 'them' in a goal: one goal per frame for the gripper; refused for one
% part moved to each.
test(them_in_a_relative_goal_of_the_gripper,
     [nondet, T == [com(v(find, []), nil, f(box, []), nil),
           com(v(find, []), nil, f(disk, []), nil),
           com(v(move, []), nil, f(gripper, []),
               tskpln(nil, nil, [gl(rel(above, dist(2, inches)), box, [])])),
           com(v(move, []), nil, f(gripper, []),
               tskpln(nil, nil, [gl(rel(above, dist(2, inches)), disk, [])]))
          ]]) :-
    sentence_templates("find the box and the disk.  \c
                        move the gripper 2 inches above them.", T).

test(them_as_the_goals_of_one_part,
     error(tskmstr(unsupported(one_part_group_goal(jug, [box, disk]))),
           _)) :-
    sentence_templates("find the box and the disk.  \c
                        put the jug next to them.", _).

test(them_as_the_goals_of_one_part_message, M == "Meaning unclear: 'them' \c
        names the box and the disk, several goals for the one jug (one part \c
        goes to one place): name one of them") :-
    catch(sentence_templates("find the box and the disk.  \c
                              put the jug next to them.", _), E, true),
    once(phrase(prolog:message(E), Lines)),
    with_output_to(string(M0),
                   print_message_lines(current_output, '', Lines)),
    split_string(M0, "", "\n", [M]).

% The respectively reading: as many objects as placing goals pairs them
% in order; a different count is refused; goals of a plain move are
% stops for every object (chapter 5).
test(respectively_pairs_objects_and_goals,
     T == [com(v(move, []), nil, f(box, []),
               tskpln(nil, nil, [gl(onto, pallet, [])])),
           com(v(move, []), nil, f(disk, []),
               tskpln(nil, nil, [gl(onto, tray, [])]))]) :-
    sentence_templates("move the box and the disk onto the pallet and \c
                        onto the tray.", T).

test(respectively_after_a_placement_verb,
     T == [com(v(put, []), nil, f(box, []),
               tskpln(nil, nil, [gl(to, pallet, [])])),
           com(v(put, []), nil, f(disk, []),
               tskpln(nil, nil, [gl(to, tray, [])]))]) :-
    sentence_templates("put the box and the disk to the pallet and \c
                        to the tray.", T).

test(respectively_of_a_plural_object,
     T == [com(v(put, []), nil, f(box, [both, respectively(1, 2)]),
               tskpln(nil, nil, [gl(into, pallet, [])])),
           com(v(put, []), nil, f(box, [both, respectively(2, 2)]),
               tskpln(nil, nil, [gl(into, tray, [])]))]) :-
    sentence_templates("put both boxes into the pallet and into the tray.",
                       T).

test(respectively_counts_differ,
     error(tskmstr(unsupported(respectively(2, 3))), _)) :-
    sentence_templates("move the box and the disk onto the pallet, onto \c
                        the jug and onto the tray.", _).

test(respectively_counts_differ_message, M == "Meaning unclear: 3 objects \c
        and 2 goals: name as many goals as objects, one for each in order") :-
    catch(sentence_templates("move the box, the jug and the disk onto the \c
                              pallet and onto the tray.", _), E, true),
    once(phrase(prolog:message(E), Lines)),
    with_output_to(string(M0),
                   print_message_lines(current_output, '', Lines)),
    split_string(M0, "", "\n", [M]).

test(goals_of_a_move_are_stops_for_each_object,
     T == [com(v(move, []), nil, f(box, []),
               tskpln(nil, nil, [gl(to, pallet, [])])),
           com(v(move, []), nil, f(box, []),
               tskpln(nil, nil, [gl(to, tray, [])])),
           com(v(move, []), nil, f(disk, []),
               tskpln(nil, nil, [gl(to, pallet, [])])),
           com(v(move, []), nil, f(disk, []),
               tskpln(nil, nil, [gl(to, tray, [])]))]) :-
    sentence_templates("move the box and the disk to the pallet and \c
                        to the tray.", T).

test(pronoun_from_the_previous_command,
     [T-C == [com(v(open, []), nil, f(box, [loc(on, pallet, [])]), nil)]
             -[f(box, [loc(on, pallet, [])])]]) :-
    parse_command("grasp the box on the pallet.", T1),
    tree_templates(T1, [], _, C1),
    parse_command("open it.", T2),
    tree_templates(T2, C1, T, C).

test(pronoun_with_nothing_to_refer_to,
     error(tskmstr(unresolved_pronoun(it)), _)) :-
    sentence_templates("grasp it.", _).

test(plural_pronoun_with_nothing_to_refer_to,
     error(tskmstr(unresolved_pronoun(them)), _)) :-
    sentence_templates("find them.", _).

% A measure left by the previous command is no referent either.
test(pronoun_after_only_a_measure,
     error(tskmstr(unresolved_pronoun(it)), _)) :-
    command_templates([], "open 10 units.", none, _, C),
    command_templates([], "close it.", C, _, _).

% A conjunction that can start a new command does (grammar/tskmstr.bnf,
% D-OBJECT): 'open it' is a command, not the object 'it' with the
% adjective open.
test(conjunction_before_a_verb_starts_a_command,
     T == [com(v(grasp, []), nil, f(box, []), nil),
           com(v(open, []), nil, f(box, []), nil)]) :-
    sentence_templates("Grasp the box and open it.", T).

test(three_commands_with_pronouns,
     T == [com(v(grasp, []), nil, f(box, []), nil),
           com(v(place, []), nil, f(box, [loc(on, pallet, [])]), nil),
           com(v(open, []), nil, f(box, [loc(on, pallet, [])]), nil)]) :-
    sentence_templates("Grasp the box and place it on the pallet and open it.",
                       T).

% Robot directions and units (prolog/tasks reads the direction adverbs).
test(direction_adverbs_go_to_the_verb,
     Bad == []) :-
    findall(W-T,
            ( member(W, [up, down, left, right, forward, backward]),
              format(string(S), "move the box ~w 5 inches.", [W]),
              sentence_templates(S, T),
              T \== [com(v(move, [W]), f(box, []), f(inches, [adj2(5)]), nil)]
            ),
            Bad).

test(rotation_senses_and_units,
     T == [com(v(roll, [clockwise]), f(disk, []), f(radians, [adj2(1.5)]),
               nil),
           com(v(yaw, [counterclockwise]), f(disk, []),
               f(degrees, [adj2(-20)]), nil),
           com(v(move, [left]), f(disk, []), f(mm, [adj2(3)]), nil),
           com(v(move, [right]), f(disk, []), f(cm, [adj2(0.5)]), nil)]) :-
    sentence_templates("roll the disk 1.5 radians clockwise and \c
                        yaw the disk -20 degrees counterclockwise and \c
                        move the disk 3 mm left and \c
                        move the disk .5 cm right.", T).

% 5.5: a feature of a part on a feature of another part.
test(feature_of_a_part_on_a_feature,
     T == [com(v(find, []), nil,
               f(bottom, [loc(of, box,
                              [loc(on, top, [loc(of, pallet, [])])])]),
               nil)]) :-
    sentence_templates("find the bottom of the box on the top of the \c
                        pallet.", T).

test(pronoun_error_message, Msg == "'it' does not refer to anything: name the object first") :-
    catch(sentence_templates("grasp it.", _), E, true),
    once(phrase(prolog:message(E), Lines)),
    with_output_to(string(Msg0), print_message_lines(current_output, '', Lines)),
    split_string(Msg0, "", "\n", [Msg]).

test(tree_must_be_a_parse_tree,
     error(type_error(tskmstr_parse_tree, command(open)), _)) :-
    tree_templates(command(open), [], _, _).

test(context_must_be_a_list, error(type_error(list, nothing), _)) :-
    parse_command("open the gripper.", T),
    tree_templates(T, nothing, _, _).

test(repl_parse_service_threads_the_context,
     [T1, T2, C] == [[com(v(grasp, []), nil, f(box, []), nil)],
                     [com(v(open, []), nil, f(box, []), nil)],
                     [f(box, [])]]) :-
    command_templates([], "grasp the box.", none, T1, C1),
    command_templates([], "open it", C1, T2, C).

test(repl_parse_service_uses_the_dictionary,
     T == [com(v(grasp, []), nil, f(bracket, []), nil)]) :-
    default_dictionary(D0),
    dictionary_add_words(noun, [bracket], D0, D),
    command_templates([dictionary(D)], "grasp the bracket", none, T, _).

test(long_compound_sentence, N == 20) :-
    numlist(1, 20, Ns),
    maplist([_, "move the disk up 5 inches"]>>true, Ns, Parts),
    atomic_list_concat(Parts, ' and ', S),
    sentence_templates(S, Ts),
    length(Ts, N).

test(unattached_adjective, error(tskmstr(unattached(adj2(5))), _)) :-
    sentence_templates("close 5.", _).

test(unattached_message, Msg == "Meaning unclear: no noun for 'on pallet' to describe") :-
    catch(sentence_templates("on the pallet, wait.", _), E, true),
    once(phrase(prolog:message(E), Lines)),
    with_output_to(string(Msg0), print_message_lines(current_output, '', Lines)),
    split_string(Msg0, "", "\n", [Msg]).

% Issue 4, rule 6: no registers.  No clause of the language modules
% asserts, retracts or sets a global variable (the default dictionary's
% constant cache in dictionary.pl aside), and none is dynamic.
test(semantic_processor_is_pure, Impure == []) :-
    findall(File-G,
            ( member(File, ['prolog/language/semantics.pl',
                            'prolog/language/scanner.pl',
                            'prolog/language/parser.pl',
                            'prolog/language/templates_tool.pl']),
              file_term_(File, T),
              sub_term(G, T),
              callable(G),
              functor(G, Name, _),
              memberchk(Name, [assert, asserta, assertz, retract,
                               retractall, abolish, nb_setval, b_setval,
                               recorda, recordz, flag, dynamic]) ),
            Impure).

:- end_tests(language_semantics).

file_term_(File, T) :-
    setup_call_cleanup(
        open(File, read, In),
        file_term_stream_(In, T),
        close(In)).

file_term_stream_(In, T) :-
    repeat,
    read_term(In, T0, [module(semantics)]),
    (   T0 == end_of_file
    ->  !,
        fail
    ;   T = T0
    ).
