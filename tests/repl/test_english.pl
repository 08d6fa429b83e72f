/*  English sessions on the demo cell, through the launcher's own path
    (language, resolution, interpreter, primitives, simulated cell):
    ambiguous features, the dialogue stack, Assuming you mean, unknown
    tasks, and every error path with the session going on.
*/
:- use_module(library(plunit)).
:- use_module(library(memfile)).
:- use_module(library(lists)).
:- use_module('../../prolog/paths').
:- use_module('../../prolog/repl/dialogue').
:- use_module('../../prolog/repl/session').
:- use_module('../../prolog/composition_root').
:- use_module('../dialogues/run_session').
:- use_module('../fixtures/repl_fixture').

session(Script, Out) :-
    shared_cell([vision(none)], Cell),
    script_session(Cell, Script, Out, _).


:- begin_tests(repl_english, [cleanup(close_shared_cells)]).

test(ambiguous_feature_then_assuming_you_mean) :-
    session("move the gripper onto the head.\nn\ny\n\c
             move the gripper onto the head of bolt1.\n\c
             find the head.\ny\n", Out),
    assertion(has(Out, "* Meaning Unclear: Do you mean the head of the bolt1?(y/n)n")),
    assertion(has(Out, "* Meaning Unclear: Do you mean the head of the bolt2?(y/n)y")),
    assertion(has(Out, "* Assuming you mean the head of the bolt2?(y/n)y")),
    assertion(has(Out, "The head of the bolt2 is at :")).

% A sentence with other readings (the units to each verb, or both to
% each) is planned once when its first reading plans: each of its four
% goals' form is taken once (twice when the first reading was planned
% on a dry run and again for real), and it runs as before.
test(first_reading_planned_once, [N == 4]) :-
    shared_cell([vision(none)], Cell),
    flag(plan_once_forms, _, 0),
    setup_call_cleanup(
        wrap_predicate(primitive_forms:primitive_action(_, _),
                       plan_once_count, W,
                       ( flag(plan_once_forms, C, C + 1), W )),
        script_session(Cell, "open and close the gripper 10 units and \c
                              20 units.\n", Out, _),
        unwrap_predicate(primitive_forms:primitive_action(_, _),
                         plan_once_count)),
    flag(plan_once_forms, N, N),
    assertion(has(Out, "<open gripper 10> OPEN 10\n      - <close \c
                        gripper 10> CLOSE 10\n      - <open gripper 20> \c
                        OPEN 20\n      - <close gripper 20> CLOSE 20\nOk")).

test(dialogue_stack_picks_the_recent_part) :-
    session("find the plate.\nfind the top.\n", Out),
    assertion(\+ has(Out, "Meaning Unclear")),
    assertion(has(Out, "The top of the plate is at :")).

test(unknown_task_offers_teach_mode) :-
    session("grasp the head of bolt1.\nN\nfind the plate.\n", Out),
    assertion(has(Out, "* Unknown Task: grasp Do you wish to enter Teach mode?(y/n)N")),
    assertion(has(Out, "(y/n)N\nNot done\n> find the plate.")),
    % before any world lookup: no vision, no frame question
    assertion(\+ has(Out, "consulting Vision")),
    assertion(\+ has(Out, "Teach Interface")),
    assertion(has(Out, "The plate is at :")).

test(error_paths_each_reported_session_goes_on) :-
    % a misspelt verb is offered as a new verb (issue 9); n: the error
    session("@#$%\n\nmoov the box.\nn\nthe the the.\n\c
             move the gripper to the box.\n\c
             move the robot to position(30000,0,0,3000,0,0,0).\n\c
             move the plate up 1 inches.\n\c
             move the gripper up 5 degrees.\n\c
             find the plate.\n", Out),
    assertion(has(Out, "teach it as a new verb?(y/n)n\n")),
    assertion(has(Out, "Error: Unknown word 'moov' at column 0")),
    assertion(has(Out, "Syntax error at column 0")),
    assertion(has(Out, "target not found: the box (not in the world model")),
    assertion(has(Out, "joint 1")),
    assertion(has(Out, "the plate is fixed to the table: it cannot be \c
                        picked up")),
    assertion(has(Out, "is not a distance")),
    assertion(has(Out, "The plate is at :")),
    assertion(before(Out, "joint 1", "The plate is at :")).

test(compound_stops_at_first_failure) :-
    session("open the gripper and move the gripper to the box and close the gripper.\n",
            Out),
    % planned first: the open is not sent either
    assertion(\+ has(Out, "<open gripper 100> OPEN 100")),
    assertion(\+ has(Out, "CLOSE")),
    assertion(has(Out, "step 2 (move the gripper to the box): target not \c
                        found: the box")),
    assertion(has(Out, "Nothing was sent")),
    assertion(has(Out, "Failed")).

test(batch_non_answer_runs_as_the_next_command) :-
    session("grasp the head of bolt1.\nfind the plate.\n", Out),
    assertion(has(Out, "'find the plate.' is not an answer (y/n)")),
    assertion(has(Out, "The plate is at :")).

test(log_after_commands) :-
    session("find the plate.\nlog\n", Out),
    assertion(has(Out, "1: find the plate.")),
    assertion(has(Out, "template com(v(find,[]),nil,f(plate,[]),nil)")),
    assertion(has(Out, "primitive com(v(find,[])")).

:- end_tests(repl_english).
