/*  A command is planned before its other readings are looked for
    (session.pl, reading_/7; doc/repl.md "Speed"): when the first
    reading plans, saying and asking nothing, the other parse trees are
    not made and the command is planned once; when it does not (a
    refusal), the readings are looked for as before and the words and
    bytes are the real run's.  A command with a manner keeps the old
    order.  The session's keyword and manner scans give what they gave.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(prolog_wrap)).
:- use_module('../../prolog/repl/session').
:- use_module('../../prolog/sim/sim_cell').
:- use_module('../dialogues/run_session').

has(Out, Sub) :- sub_string(Out, _, _, _, Sub).

count(Out, Sub, N) :-
    aggregate_all(count, sub_string(Out, _, _, _, Sub), N).

% Script then Last on the demo cell (no vision), the simulator reset
% first; Calls how often parse_readings_/4 and the planner
% (plan_command_/6) ran for Last (the runs of Script alone subtracted);
% Sent the controller's lines for Last.
counted(Script, Last, Out, readings(R)-plans(P), Sent) :-
    run_counted_(Script, _, R0, P0, Log0),
    atomics_to_string([Script, Last], All),
    run_counted_(All, Out, R1, P1, Log1),
    R is R1 - R0,
    P is P1 - P0,
    append(Log0, New, Log1),
    findall(L, member(host(L), New), Sent).

run_counted_(Script, Out, R, P, Log) :-
    shared_cell([vision(none)], Cell),
    Cell = cell(_, _, handles(Sim, _, _, _)),
    sim_reset(Sim),
    flag(fp_readings, _, 0),
    flag(fp_plans, _, 0),
    setup_call_cleanup(
        ( wrap_predicate(session:parse_readings_(_, _, _, _), fp_test, W1,
                         ( flag(fp_readings, C, C + 1), W1 )),
          wrap_predicate(interpreter:plan_command_(_, _, _, _, _, _),
                         fp_test, W2,
                         ( flag(fp_plans, C2, C2 + 1), W2 )) ),
        script_session(Cell, Script, Out, _),
        ( unwrap_predicate(session:parse_readings_(_, _, _, _), fp_test),
          unwrap_predicate(interpreter:plan_command_(_, _, _, _, _, _),
                           fp_test) )),
    flag(fp_readings, R, R),
    flag(fp_plans, P, P),
    sim_log(Sim, Log).

% Envs: how often the session built an interpreter environment
% (session_interpreter/4) for Last, the runs of Script alone subtracted.
counted_envs(Script, Last, Out, Envs) :-
    run_envs_(Script, _, E0),
    atomics_to_string([Script, Last], All),
    run_envs_(All, Out, E1),
    Envs is E1 - E0.

run_envs_(Script, Out, E) :-
    shared_cell([vision(none)], Cell),
    Cell = cell(_, _, handles(Sim, _, _, _)),
    sim_reset(Sim),
    flag(fp_envs, _, 0),
    setup_call_cleanup(
        wrap_predicate(session:session_interpreter(_, _, _, _), fp_test, W,
                       ( flag(fp_envs, C, C + 1), W )),
        script_session(Cell, Script, Out, _),
        unwrap_predicate(session:session_interpreter(_, _, _, _), fp_test)),
    flag(fp_envs, E, E).

:- begin_tests(first_plan, [cleanup(close_shared_cells)]).

% The plan of the first reading runs in the environment it was made in
% (first_plan_/4: its port stopped the planning at any event, and is the
% session's once the plan is made): one environment a command.
test(planned_command_one_environment, [Envs, Ok] == [1, true]) :-
    counted_envs("", "open the gripper.\n", Out, Envs),
    ( has(Out, "Ok"), has(Out, "<open gripper") -> Ok = true ; Ok = false ).

test(planned_command_events_reach_the_dialogue, [N, Ok] == [1, true]) :-
    % the run's events (the device line, Ok) go through the plan's port
    counted("", "open the gripper 30 mm.\n", Out, _, Sent),
    count(Out, "<open gripper", N),
    ( has(Out, "Ok"), Sent = [_|_] -> Ok = true ; Ok = false ).

test(plain_command_planned_once_no_readings,
     [Calls, Ok] == [readings(0)-plans(1), true]) :-
    counted("", "open the gripper.\n", Out, Calls, Sent),
    ( has(Out, "Ok"), Sent = [_|_] -> Ok = true ; Ok = false ).

test(ambiguous_command_that_plans_no_readings,
     [Calls, Ok] == [readings(0)-plans(1), true]) :-
    counted("assign safe_place to xyzrpyg(17,0,3,0,0,0).\n",
            "move the gripper onto the safe_place.\n", Out, Calls, Sent),
    ( has(Out, "Ok"), Sent = [_|_] -> Ok = true ; Ok = false ).

test(refused_command_looks_for_readings,
     [R, N, Sent, Failed] == [readings(1), 1, [], true]) :-
    counted("move the gripper to xyzrpyg(17,0,3,0,180,0).\n",
            "move the gripper down 5 inches.\n", Out, R-_, Sent),
    count(Out, "below the table", N),
    ( has(Out, "Failed") -> Failed = true ; Failed = false ).

test(manner_command_keeps_the_old_order, [R, Ok] == [readings(1), true]) :-
    counted("", "move the gripper up 1 inch slowly.\n", Out, R-_, Sent),
    ( has(Out, "Ok"), Sent = [_|_] -> Ok = true ; Ok = false ).

:- end_tests(first_plan).

:- begin_tests(session_scans).

test(manner_phrases) :-
    forall(member(L-X-P,
                  [ "move up at 50 percent."-"move up              ."-
                        percent(50, "at 50 percent"),
                    "at 20 % move"-"        move"-percent(20, "at 20 %"),
                    "move at  3 mm/s up"-"move            up"-
                        mm_s(3, "at  3 mm/s"),
                    "moveat 50 percent"-"moveat 50 percent"-none,
                    "move the bat 3 at 40 per cent."-
                        "move the bat 3               ."-
                        percent(40, "at 40 per cent"),
                    "move at 40 percentage"-"move at 40 percentage"-none,
                    "close at 10%."-"close       ."-percent(10, "at 10%"),
                    "Move AT 12 Percent now"-"Move               now"-
                        percent(12, "AT 12 Percent"),
                    "flat at"-"flat at"-none,
                    "open the gripper."-"open the gripper."-none
                  ]),
           assertion(session:manner_phrase_(L, X, P))).

test(keyword_phrases) :-
    forall(member(Ws-K,
                  [ ["undo"]-undo, ["Undo", "that."]-undo,
                    [".", "undo"]-undo, ["do", "it", "again."]-again,
                    ["Repeat", "that", "!"]-again, ["stop."]-stop,
                    ["cancel"]-cancel, ["bye"]-leave
                  ]),
           assertion(session:phrase_keyword_(Ws, K))),
    forall(member(Ws, [["open", "the", "gripper."], ["undone"],
                       ["do", "it"], ["stop", "the", "nut"]]),
           assertion(\+ session:phrase_keyword_(Ws, _))).

test(ability_questions) :-
    forall(member(L, ["can you pick up the plate?",
                      "Can  you open the gripper ?",
                      "  CAN YOU\tclose the gripper?  "]),
           assertion(session:ability_question_(L))),
    forall(member(L, ["open the gripper.", "can you open the gripper",
                      "can you pick up the nut, please?",
                      "could you open it?", "you can open it?"]),
           assertion(\+ session:ability_question_(L))).

:- end_tests(session_scans).
