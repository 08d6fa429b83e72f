/*  Reference across a dialogue (issue 13, section 1) end to end on the
    simulated demo cell: pronouns that refer to the instance a command
    chose, `put X back`, one-anaphora (that one, the other one, the
    first one), answers that name or pick a candidate, verbless
    follow-ups and `close the gripper on X`.  Byte equality: each
    operator dialogue sends exactly the device lines of a canonical
    dialogue, each in a session of its own from the cell's first
    state; the world model afterwards is checked too.  The demo cell
    has bolt1 (slot1), bolt2 (slot2) and the nut (slot3) on the pallet.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../dialogues/run_session').
:- use_module('../dialogues/same_bytes').
:- use_module('../../prolog/repl/session').
:- use_module('../../prolog/repl/dialogue').
:- use_module('../../prolog/tasks/executor', [cell_state/4, world_query/2,
                                              primitive/5]).
:- use_module('../../prolog/world/world', [world_location/3]).
:- use_module('../../prolog/kinematics', [ht_xyzrpy/2]).
:- use_module('../../prolog/paths').
:- use_module('../../prolog/world/cell', [cell_load/2]).
:- use_module('../../prolog/repl/parse_service', [cell_dictionary/2]).
:- use_module('../../prolog/language/semantics', [sentence_templates/3]).

has(Out, Sub) :- sub_string(Out, _, _, _, Sub).

% same_dialogue_(+Canonical, +Operator, -Out, -State): both dialogues
% send the same device lines (some); Out and State (the cell's) are the
% operator's.
same_dialogue_(Canonical, Operator, Out, State) :-
    session_sent(Canonical, A, _, _),
    session_sent(Operator, B, Out, S),
    assertion(A \== []),
    assertion(A == B),
    session_state(S, State).

% What Part stands on in the cell's State: held, rests(Label, Node) ...
% (the executor's support operation, as put X back uses it).
on_(State, Part, Expected) :-
    once(primitive(none, support, Part, State, Sup)),
    assertion(Sup = Expected).

held_(State, Expected) :-
    cell_state(State, W, _, _),
    findall(P, world_query(W, held(P)), Ps),
    assertion(Ps == Expected).

:- begin_tests(repl_discourse, [cleanup(close_shared_cells)]).

% 5: `it` is the bolt `a bolt` took, not `a bolt` chosen again.
test(it_is_the_instance_chosen) :-
    same_dialogue_(["pick up bolt1.", "put bolt1 onto the plate."],
                   ["pick up a bolt.", "put it on the plate."], Out, W),
    assertion(\+ has(Out, "taking the bolt2")),
    assertion(\+ has(Out, "Error")),
    on_(W, bolt1, rests(_, node(top, plate))),
    held_(W, []).

% 5: `it` after `pick up the other bolt` is the bolt held: put, no grasp.
test(put_of_the_held_part_does_not_grasp_again) :-
    same_dialogue_(["pick up bolt1.", "put bolt1 into hole1 of the plate.",
                    "pick up bolt2.", "put bolt2 into hole3 of the plate."],
                   ["pick up bolt1.", "put it in the first hole of the plate.",
                    "now pick up the other bolt.",
                    "put it in the third hole."],
                   Out, W),
    assertion(\+ has(Out, "a grasp is refused")),
    on_(W, bolt1, rests(_, node(hole1, plate))),
    on_(W, bolt2, rests(_, node(hole3, plate))).

% 2: the other one, the first (a bare ordinal) after a bolt was taken.
test(the_other_one_and_the_first) :-
    same_dialogue_(["pick up bolt1.", "put bolt1 onto the plate.",
                    "pick up bolt2.", "put bolt2 next to bolt1."],
                   ["pick up a bolt.", "put it on the plate.",
                    "pick up the other one.", "put it next to the first."],
                   Out, W),
    assertion(\+ has(Out, "Error")),
    held_(W, []).

% A part a question named is the one mentioned last.
test(the_other_bolt_after_a_question) :-
    same_dialogue_(["move the gripper to the bolt1."],
                   ["where is the bolt2?",
                    "move the gripper to the other bolt."], Out, _),
    assertion(\+ has(Out, "Do you mean")).

test(that_one_is_it) :-
    same_dialogue_(["find the nut.", "move the gripper to the nut."],
                   ["find the nut.", "move the gripper to that one."], _, _),
    same_dialogue_(["find the nut.", "move the gripper to the nut."],
                   ["find the nut.", "move the gripper to this one."], _, _).

% The first one of a group named: in the order named.
test(the_first_one_of_a_group) :-
    same_dialogue_(["find bolt2 and bolt1.",
                    "move the gripper to the head of bolt2."],
                   ["find bolt2 and bolt1.",
                    "move the gripper to the head of the first one."], _, _),
    same_dialogue_(["find bolt2 and bolt1.",
                    "move the gripper to the head of bolt1."],
                   ["find bolt2 and bolt1.",
                    "move the gripper to the head of the last one."], _, _).

% 1: back to where it stood before it was last moved.
test(put_them_back) :-
    same_dialogue_(["Put both bolts into slot4 and into slot5.",
                    "put bolt1 onto slot1 of the pallet.",
                    "put bolt2 onto slot2 of the pallet."],
                   ["Put both bolts into slot4 and into slot5.",
                    "put them back"], Out, W),
    assertion(has(Out, "back: put the bolt1 onto the slot1 of the pallet")),
    assertion(has(Out, "back: put the bolt2 onto the slot2 of the pallet")),
    on_(W, bolt1, rests(_, node(slot1, pallet))),
    on_(W, bolt2, rests(_, node(slot2, pallet))).

test(put_that_one_back) :-
    same_dialogue_(["put the nut in slot4.",
                    "put the nut onto slot3 of the pallet."],
                   ["put the nut in slot4.", "Put that one back."], _, W),
    on_(W, nut, rests(_, node(slot3, pallet))).

% The place before the last move, not the first: slot4, then slot5.
test(back_is_before_the_last_move) :-
    same_dialogue_(["put bolt1 in slot4.", "put bolt1 in slot5.",
                    "put bolt1 into slot4 of the pallet."],
                   ["put bolt1 in slot4.", "put bolt1 in slot5.",
                    "put it back."], _, W),
    on_(W, bolt1, rests(_, node(slot4, pallet))).

% In one command: where it stood before the command (the table).
test(back_within_one_command) :-
    session_sent(["pick up the t_section then move it up 40 mm and then \c
                   put it back"], Sent, Out, S),
    assertion(Sent \== []),
    assertion(has(Out, "back: put the t_section onto the table at \c
                        (250.0, -380.0) mm")),
    assertion(\+ has(Out, "Error")),
    session_state(S, State),
    held_(State, []),
    cell_state(State, W, _, _),
    world_location(W, node(t_section, t_section), HT),
    ht_xyzrpy(HT, xyzrpy(X, Y, Z, R, P, Yw)),
    assertion(abs(X - 250) < 0.01),
    assertion(abs(Y + 380) < 0.01),
    assertion(abs(Z) < 0.01),
    assertion(abs(R - 90) < 0.01),
    assertion([P, Yw] == [0.0, 180.0]).

test(and_then_put_it_back) :-
    same_dialogue_(["pick up bolt1 and then put bolt1 onto slot1 of the \c
                     pallet."],
                   ["pick up bolt1 and then put it back."], _, W),
    on_(W, bolt1, rests(_, node(slot1, pallet))),
    held_(W, []).

% By type: the bolt is bolt2 (the one just moved, on the dialogue
% stack), back where it stood.
test(put_the_bolt_back) :-
    same_dialogue_(["put bolt2 in slot5.", "put bolt2 onto slot2 of the \c
                     pallet."],
                   ["put bolt2 in slot5.", "put the bolt back."], Out, W),
    assertion(\+ has(Out, "Do you mean")),
    on_(W, bolt2, rests(_, node(slot2, pallet))).

test(back_after_undo_forgets_the_undone_move) :-
    session_sent(["put bolt1 in slot4.", "undo", "y", "put bolt1 back."], _,
                 Out, _),
    assertion(has(Out, "where the bolt1 was before is not known to me")).

% 3: an answer that names or picks a candidate.
test(answer_the_first_one) :-
    same_dialogue_(["move the gripper to the bolt1."],
                   ["move the gripper to the bolt.", "the first one."],
                   Out, _),
    assertion(has(Out, "answer: the bolt1")),
    assertion(\+ has(Out, "Do you mean the bolt2")).

test(answer_by_name, [forall(member(A, ["bolt2", "the bolt2", "2",
                                       "the second", "the second one.",
                                       "the other one", "Bolt 2"]))]) :-
    same_dialogue_(["pick up bolt2."], ["pick up the bolt.", A], Out, W),
    assertion(has(Out, "answer: the bolt2")),
    held_(W, [bolt2]).

test(answer_y_n_as_before) :-
    same_dialogue_(["pick up bolt2."], ["pick up the bolt.", "n", "y"], Out,
                   _),
    assertion(\+ has(Out, "answer:")),
    assertion(has(Out, "Do you mean the bolt2?(y/n)")).

test(answer_not_a_candidate_is_a_command) :-
    session_sent(["pick up the bolt.", "the fourth one."], Sent, Out, _),
    assertion(has(Out, "'the fourth one.' is not an answer (y/n)")),
    assertion(Sent == []).

% At a terminal an answer that is neither is asked again, naming the
% candidates; y/n questions say what they always said.
terminal_choice_(Input, A, Out) :-
    open_string(Input, In),
    with_output_to(string(Out),
                   ( current_output(O),
                     dialogue_open([in(In), out(O), mode(terminal)], D),
                     dialogue_ask_choice(D, "Do you mean the bolt1?(y/n)",
                                         [bolt1, bolt2], bolt1, A) )).

test(terminal_choice_asks_again, [A == pick(bolt2)]) :-
    terminal_choice_("maybe\nthe second one\n", A, Out),
    assertion(has(Out, "Please answer y or n, or name one (bolt1, bolt2).")),
    assertion(has(Out, "answer: the bolt2")).

test(terminal_choice_yes, [A == yes]) :-
    terminal_choice_("Y\n", A, Out),
    assertion(\+ has(Out, "answer:")).

% 4: a verbless follow-up: the last command, one frame replaced.
test(follow_up_the_other_bolt) :-
    same_dialogue_(["move the gripper to the bolt1.",
                    "move the gripper to the bolt2.",
                    "move the gripper to the bolt1."],
                   ["move the gripper to the bolt.", "the first one.",
                    "now the other bolt.",
                    "move the gripper to the other bolt."], Out, _),
    assertion(has(Out, "now: move the gripper to the other bolt")).

% The noun is of the goal's type, not the object's: the goal.
test(follow_up_goal_of_its_type) :-
    same_dialogue_(["put the nut onto bolt1.", "put the nut onto bolt2."],
                   ["put the nut onto bolt1.", "now bolt2."], Out, W),
    assertion(has(Out, "now: put the nut onto the bolt2")),
    on_(W, nut, rests(_, node(head, bolt2))).

test(follow_up_feature_of_the_new_part) :-
    same_dialogue_(["move the gripper to the head of bolt1.",
                    "move the gripper to the head of bolt2."],
                   ["move the gripper to the head of bolt1.", "and bolt2."],
                   Out, _),
    assertion(has(Out, "head of the bolt2")).

test(follow_up_find) :-
    session_sent(["find bolt1.", "and the nut."], _, Out, _),
    assertion(has(Out, "now: find the nut")),
    assertion(has(Out, "The nut is at")).

% A command after a command is that command, never a follow-up.
test(a_command_is_not_a_follow_up) :-
    same_dialogue_(["put the nut in slot4.", "open the gripper."],
                   ["put the nut in slot4.", "open the gripper."], Out, _),
    assertion(\+ has(Out, "now:")).

% Beside a part that stands on another: kept on that support.
test(next_to_stays_on_the_support) :-
    session_sent(["pick up bolt1.", "put it on the plate.",
                  "pick up bolt2.", "put it next to bolt1."], _, Out, S),
    assertion(\+ has(Out, "Error")),
    session_state(S, State),
    cell_state(State, W, _, _),
    world_location(W, node(bolt2, bolt2), HT),
    ht_xyzrpy(HT, xyzrpy(X, Y, _, _, _, _)),
    % the plate: 160 x 100 mm about (450, -300); bolt2 inside its edge
    assertion(abs(X - 450) =< 80 - 9.24),
    assertion(abs(Y + 300) =< 50 - 9.24).

test(follow_up_with_nothing_before_is_the_syntax_error) :-
    session_sent(["now the nut."], Sent, Out, _),
    assertion(has(Out, "no verb in")),
    assertion(Sent == []).

% 6: close the gripper on X at X: a grasp; lift and put down then work.
test(close_the_gripper_on_it_grasps) :-
    same_dialogue_(["find the nut.", "move the gripper to the nut.",
                    "close the gripper.", "affix the gripper to the nut.",
                    "move the nut up 1 inch.", "put the nut down."],
                   ["find the nut.", "move the gripper to it.",
                    "close the gripper on it.", "lift it 1 inch.",
                    "put it down."], Out, W),
    assertion(has(Out, "the gripper affixed to the nut")),
    assertion(\+ has(Out, "Error")),
    on_(W, nut, rests(_, node(slot3, pallet))),
    held_(W, []).

test(close_the_gripper_on_the_nut_holds_it) :-
    session_sent(["move the gripper to the nut.",
                  "close the gripper on the nut."], _, _, S),
    session_state(S, W),
    held_(W, [nut]).

% `close the gripper` alone is the primitive: CLOSE, and a grasp only
% where the gripper stands at a frame of a part (doc/world.md); away
% from every part it holds nothing.
test(close_the_gripper_alone_is_the_primitive) :-
    session_sent(["close the gripper."], Sent, Out, S),
    assertion(Sent == ["- <close gripper 0> CLOSE 0"]),
    assertion(\+ has(Out, "affixed")),
    session_state(S, W),
    held_(W, []).

% A close by a number of units sets the opening: at a part it grasps
% nothing (figure 5.10 after the unfix; the cell view's test).
test(close_some_units_at_a_part_grasps_nothing) :-
    session_sent(["move the gripper to the nut.",
                  "close the gripper 10 units."], Sent, Out, S),
    assertion(memberchk("- <close gripper 10> CLOSE 10", Sent)),
    assertion(\+ has(Out, "affixed")),
    session_state(S, W),
    held_(W, []).

test(close_the_gripper_on_a_part_far_away_is_refused) :-
    session_sent(["close the gripper on the nut."], Sent, Out, _),
    assertion(has(Out, "mm from the nut: move it to the nut first")),
    assertion(Sent == []).

:- end_tests(repl_discourse).

% The templates of one-anaphora (semantics.pl, the parser's rewrite of
% `that one`), with the demo cell's words and a context of referents.
ts_(Context, Text, Ts) :-
    absolute_file_name(tskmstr('cells/demo.pl'), F, [access(read)]),
    cell_load(F, Cell),
    cell_dictionary(Cell, D),
    sentence_templates(Text, Ts, [dictionary(D), context(Context)]).

:- begin_tests(repl_discourse_templates).

test(that_one_is_that, [Ts == [com(v(put, [back]), nil, f(nut, []), nil)]]) :-
    ts_([f(nut, [])], "put that one back.", Ts).

test(that_one_in_a_goal,
     [Ts == [com(v(move, []), nil, f(gripper, []),
                 tskpln(nil, nil, [gl(to, nut, [])]))]]) :-
    ts_([f(nut, [])], "move the gripper to that one.", Ts).

test(this_one_is_it,
     [Ts == [com(v(pick, [up]), nil, f(nut, []), nil)]]) :-
    ts_([f(nut, [])], "pick up this one.", Ts).

test(first_one_of_a_group,
     [Ts == [com(v(find, []), nil, f(bolt2, []), nil)]]) :-
    ts_([f(bolt2, []), f(bolt1, [])], "find the first one.", Ts).

test(last_one_of_a_group,
     [Ts == [com(v(find, []), nil, f(bolt1, []), nil)]]) :-
    ts_([f(bolt2, []), f(bolt1, [])], "find the last one.", Ts).

% One referent: its noun with the marker, for the resolver (its type).
test(other_one_of_one_referent,
     [Ts == [com(v(pick, [up]), nil, f(bolt1, [other]), nil)]]) :-
    ts_([f(bolt1, [])], "pick up the other one.", Ts).

test(second_one_of_one_referent,
     [Ts == [com(v(find, []), nil, f(bolt1, [ord(2)]), nil)]]) :-
    ts_([f(bolt1, [])], "find the second one.", Ts).

test(one_with_nothing_named, [error(tskmstr(unresolved_pronoun(one)))]) :-
    ts_([], "find the first one.", _).

:- end_tests(repl_discourse_templates).
