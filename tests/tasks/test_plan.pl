/*  Execution you can trust (issue 12), through the launcher's own path
    against the simulated cell: the whole command planned before the
    first byte, the exact bytes the controller received, undo and again
    against the simulator's true state, teaching in the abstract
    (appendix C), and the event port of each stage with no REPL.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/paths').
:- use_module('../../prolog/repl/dialogue').
:- use_module('../../prolog/repl/session').
:- use_module('../../prolog/composition_root').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/world/world_vision').
:- use_module('../../prolog/world/taskeq').
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/links/robot_link').
:- use_module('../../prolog/sim/sim_cell').
:- use_module('../../prolog/tasks/port').
:- use_module('../../prolog/tasks/executor').
:- use_module('../../prolog/tasks/frames').
:- use_module('../../prolog/tasks/interpreter').
:- use_module('../../prolog/tasks/task_library').
:- use_module('../dialogues/run_session').

has(Out, Sub) :- sub_string(Out, _, _, _, Sub).

before(Out, A, B) :-
    once(sub_string(Out, I, _, _, A)),
    once(sub_string(Out, J, _, _, B)),
    I < J.

safety_present :-
    current_predicate(safety:safety_pose/4).

% A script on the shared cell of Options, the simulator reset first (arm
% home, parts from the cell file, log empty); Sent: the lines the
% controller received, Truth: its true state at the end.
scripted(Options, Script, Out, Session, Sent, Truth) :-
    shared_cell(Options, Cell),
    Cell = cell(_, _, handles(Sim, _, _, _)),
    sim_reset(Sim),
    script_session(Cell, Script, Out, Session),
    sim_log(Sim, Log),
    findall(L, member(host(L), Log), Sent),
    sim_truth(Sim, Truth).

demo(Script, Out, Session, Sent) :-
    scripted([vision(none)], Script, Out, Session, Sent, _).

moves(Sent, Kinds) :-
    maplist([L, K]>>split_string(L, " ", "", [K|_]), Sent, Kinds).

appc([cell('tests/cells/appendix_c.pl')]).

:- begin_tests(tasks_plan, [cleanup(close_shared_cells)]).

% ----------------------------------------------------------------------
% Appendix C: teaching in the abstract, a clean failure, then the nut.

test(appendix_c_flow) :-
    appc(Opts),
    scripted(Opts,
             "grasp the head of the bolt.\ny\ny\ny\ny\n\c
              open the gripper.\n\c
              move the gripper to the head.\ny\n\c
              close the gripper.\n\c
              affix the gripper to the head.\n\c
              end\ny\n\c
              log\n\c
              grasp the nut.\n", Out, Session, Sent, Truth),
    % teach mode first: no world lookup, no vision, before the question
    assertion(before(Out, "Unknown Task: grasp Do you wish to enter Teach \c
                           mode?(y/n)y", "consulting Vision System")),
    assertion(has(Out, "Is this command meant generally")),
    assertion(has(Out, "Is the head meant for anything")),
    assertion(has(Out, "Is 'of bolt' meant for any object")),
    % taught in the abstract, against the object library
    assertion(has(Out, "Meaning Unclear: Do you mean the head of the \c
                        bolt?(y/n)y")),
    assertion(has(Out, "unverified: the head of the bolt (no such part in \c
                        the cell")),
    assertion(has(Out, "task grasp taught: 4 step(s)")),
    % Execute? y: vision finds only the nut; a clean failure, nothing sent
    assertion(has(Out, "nut added to the world model")),
    assertion(has(Out, "target not found: the bolt")),
    once(sub_string(Out, I, _, _, "> log")),
    sub_string(Out, 0, I, _, BeforeLog),
    assertion(\+ has(BeforeLog, "<open gripper")),
    assertion(\+ has(BeforeLog, "<move command>")),
    % the nut, seen while the failed command was planned, is known
    once(sub_string(Out, J, _, _, "> grasp the nut.")),
    sub_string(Out, J, _, 0, Nut),
    assertion(\+ has(Nut, "consulting Vision System")),
    assertion(has(Nut, "the gripper affixed to the nut")),
    assertion(has(Nut, "\nOk\n")),
    moves(Sent, Kinds),
    assertion(Kinds == ["OPEN", "MOVETO", "CLOSE"]),
    assertion(Sent = ["OPEN 100", _, "CLOSE 0"]),
    assertion(Truth.gripper == 0),
    session_state(Session, S),
    cell_state(S, W, _, _),
    assertion(world_part_type(W, nut, nut)).

% ----------------------------------------------------------------------
% Nothing sent: the exact bytes the controller received.

% A taught task that cannot finish (the nut has no head): planned whole,
% the failing step named in the user's words and the task's clause.
test(taught_task_that_cannot_finish_sends_nothing, [Sent == []]) :-
    demo("lift the bolt1.\ny\ny\ny\ny\n\c
          open the gripper.\n\c
          move the gripper onto the head of bolt1.\n\c
          close the gripper.\n\c
          affix the gripper to the head of bolt1.\n\c
          move the bolt1 up 1 inches.\n\c
          end\nn\n\c
          lift the nut.\n", Out, _, Sent),
    assertion(has(Out, "task lift taught: 5 step(s)")),
    once(sub_string(Out, I, _, _, "> lift the nut.")),
    sub_string(Out, I, _, 0, Run),
    assertion(has(Run, "step 2 of lift (move the gripper onto the head of \c
                        the nut)")),
    assertion(has(Run, "Nothing was sent")),
    assertion(has(Run, "\nFailed\n")).

test(occupied_goal_sends_nothing, [condition(safety_present), Sent == []]) :-
    demo("move the gripper onto the top of the nut and close the gripper \c
          and affix the gripper to the top of the nut and move the nut \c
          onto the slot1 of the pallet.\n", Out, _, Sent),
    assertion(has(Out, "step 4 (move the nut onto the slot1 of the pallet)")),
    assertion(has(Out, "is occupied by the bolt1")).

% Taught for a free slot, run for one a bolt stands in (mount: put is a
% standard task, standard_tasks.pl).
test(taught_task_onto_an_occupied_goal_sends_nothing,
     [condition(safety_present), Sent == []]) :-
    demo("mount the nut onto the slot4 of the pallet.\ny\ny\ny\ny\ny\n\c
          move the gripper onto the top of the nut.\n\c
          close the gripper.\n\c
          affix the gripper to the top of the nut.\n\c
          move the nut onto the slot4 of the pallet.\n\c
          end\nn\n\c
          mount the nut onto the slot1 of the pallet.\n", Out, _, Sent),
    assertion(has(Out, "task mount taught: 4 step(s)")),
    assertion(has(Out, "step 4 of mount (move the nut onto the slot1 of the \c
                        pallet), step 4 of the plan: ")),
    assertion(has(Out, "the slot1 of the pallet is occupied by the bolt1")),
    assertion(has(Out, "Nothing was sent")).

% A part moved `to` a frame another part stands on is refused too.
test(part_moved_to_an_occupied_frame_sends_nothing,
     [condition(safety_present), Sent == []]) :-
    demo("move the gripper onto the top of the nut and close the gripper \c
          and affix the gripper to the top of the nut and move the nut \c
          to the slot2 of the pallet.\n", Out, _, Sent),
    assertion(has(Out, "the slot2 of the pallet is occupied by the bolt2")).

test(grasp_while_holding_sends_nothing, [Sent == []]) :-
    demo("move the gripper onto the head of bolt1 and close the gripper \c
          and affix the gripper to the head of bolt1 and affix the gripper \c
          to the head of bolt2.\n", Out, _, Sent),
    assertion(has(Out, "step 4 (affix the gripper to the head of the bolt2)")),
    assertion(has(Out, "the gripper already holds the bolt1")).

test(move_below_the_table_sends_nothing, [condition(safety_present),
                                          Sent == []]) :-
    demo("move the gripper onto the top of the nut and \c
          move the gripper down 2 inches.\n", Out, _, Sent),
    assertion(has(Out, "step 2 (move the gripper down 2 inches)")),
    assertion(has(Out, "below the table")).

test(pose_below_the_table_sends_nothing, [condition(safety_present),
                                          Sent == []]) :-
    demo("move the gripper to xyzrpy(17,0,-3,0,180,0).\n", Out, _, Sent),
    assertion(has(Out, "below the table")).

test(move_into_a_part_sends_nothing, [condition(safety_present),
                                      Sent == []]) :-
    % the plate is 10 mm high: its top at 0.39 in
    demo("move the gripper to xyzrpy(17.72,-11.81,0.1,0,180,0).\n",
         Out, _, Sent),
    assertion(has(Out, "inside the plate")).

test(gripper_out_of_range_sends_and_shows_nothing, [Sent == []]) :-
    demo("open the gripper 150 units.\n", Out, _, Sent),
    assertion(\+ has(Out, "<open gripper")),
    assertion(\+ has(Out, "Domain error")),
    assertion(has(Out, "150")),
    assertion(has(Out, "\nFailed\n")).

% The teach-time dry run applies the gripper range too.
test(teach_refuses_gripper_out_of_range, [Sent == []]) :-
    demo("wave the gripper.\ny\ny\nn\n\c
          open the gripper 101 units.\n\c
          open the gripper 50 units.\n\c
          end\nn\n", Out, Session, Sent),
    assertion(has(Out, "not added to the task")),
    assertion(has(Out, "task wave taught: 1 step(s)")),
    session_library(Session, Lib),
    task_library_verb_tasks(Lib, wave, [task(_, [_], _)]).

% ----------------------------------------------------------------------
% A controller error in the middle of a three-step task, then undo.

test(controller_error_mid_task_then_undo) :-
    shared_cell([vision(none)], Cell),
    Cell = cell(_, S0, handles(Sim, _, _, _)),
    sim_reset(Sim),
    sim_truth(Sim, T0),
    sim_fault(Sim, refuse_after(1)),
    script_session(Cell,
                   "open the gripper and move the gripper onto the head of \c
                    bolt1 and close the gripper.\nundo\ny\n", Out, Session),
    sim_log(Sim, Log),
    findall(L, member(host(L), Log), Sent),
    sim_truth(Sim, T1),
    % the report: what was done and what was not
    assertion(has(Out, "step 2 (move the gripper onto the head of the \c
                        bolt1) failed")),
    assertion(has(Out, "Done: open the gripper")),
    assertion(has(Out, "Not done: move the gripper onto the head of the \c
                        bolt1; close the gripper")),
    assertion(has(Out, "type undo to take back what was done")),
    assertion(has(Out, "undone: open the gripper and move")),
    moves(Sent, Kinds),
    assertion(Kinds == ["OPEN", "MOVETO", "MANIP", "CLOSE"]),
    assertion(Sent = ["OPEN 100", _, "MANIP", "CLOSE 0"]),
    % the arm and the world model are back where they were
    assertion(T1.joints == T0.joints),
    assertion(T1.gripper == T0.gripper),
    session_state(Session, S),
    cell_state(S, W, _, G),
    cell_state(S0, W0, _, G0),
    world_joints(W, J), world_joints(W0, J0),
    assertion(J == J0),
    assertion(G == G0).

% A command of two manners runs as two groups (the first slowly): a
% controller error in the first names the second group as not done too.
test(controller_error_in_a_slow_group_names_the_later_group_not_done) :-
    shared_cell([vision(none)], Cell),
    Cell = cell(_, _, handles(Sim, _, _, _)),
    sim_reset(Sim),
    sim_fault(Sim, refuse_after(3)),
    script_session(Cell,
                   "slowly open the gripper and slowly move the gripper \c
                    onto the head of bolt1 and close the gripper.\n",
                   Out, _),
    sim_log(Sim, Log),
    findall(L, member(host(L), Log), Sent),
    assertion(has(Out, "Done: open the gripper")),
    assertion(has(Out, "Not done: move the gripper onto the head of the \c
                        bolt1; close the gripper")),
    assertion(\+ member("CLOSE 0", Sent)).

% The same in a taught task of three steps: its clause is named.
test(controller_error_mid_taught_task_then_undo) :-
    shared_cell([vision(none)], Cell),
    Cell = cell(_, _, handles(Sim, _, _, _)),
    sim_reset(Sim),
    sim_truth(Sim, T0),
    sim_fault(Sim, refuse_after(1)),
    script_session(Cell,
                   "prepare the bolt1.\ny\ny\nn\n\c
                    open the gripper.\n\c
                    move the gripper onto the head of bolt1.\n\c
                    close the gripper.\n\c
                    end\nn\n\c
                    prepare the bolt1.\nundo\n", Out, _),
    sim_log(Sim, Log),
    findall(L, member(host(L), Log), Sent),
    sim_truth(Sim, T1),
    assertion(has(Out, "task prepare taught: 3 step(s)")),
    assertion(has(Out, "step 2 of prepare (move the gripper onto the head \c
                        of the bolt1), step 2 of the plan, failed: ")),
    assertion(has(Out, "Not done: move the gripper onto the head of the \c
                        bolt1; close the gripper")),
    assertion(has(Out, "the gripper holds no part (opening 100)")),
    assertion(Sent = ["OPEN 100", _, "MANIP", "CLOSE 0"]),
    assertion(T1.joints == T0.joints),
    assertion(T1.gripper == T0.gripper).

% ----------------------------------------------------------------------
% again and repeated undo over five commands, against the true state.

test(again_and_repeated_undo_against_the_true_state) :-
    shared_cell([vision(none)], Cell),
    Cell = cell(_, _, handles(Sim, _, _, _)),
    sim_reset(Sim),
    sim_truth(Sim, T0),
    script_session(Cell,
                   "move the gripper onto the head of bolt1.\n\c
                    open the gripper 60 units.\n\c
                    move the gripper up 1 inches.\n\c
                    again\n\c
                    close the gripper 30 units.\n\c
                    undo\nundo\nundo\nundo\nundo\nundo\n", Out, Session),
    sim_truth(Sim, T1),
    sim_log(Sim, Log),
    findall(L, member(host(L), Log), Sent),
    moves(Sent, Kinds),
    % undo: back to opening 60, down twice, closed again, home
    assertion(Kinds == ["MOVETO", "OPEN", "MOVETO", "MOVETO", "CLOSE",
                        "OPEN", "MOVETO", "MOVETO", "CLOSE", "MOVETO"]),
    assertion(nth1(6, Sent, "OPEN 60")),
    assertion(nth1(9, Sent, "CLOSE 0")),
    % again: the second "up 1 inches" went one inch further
    Sent = [_, _, U1, U2|_],
    assertion(U1 \== U2),
    assertion(has(Out, "again: move the gripper up 1 inches.")),
    assertion(has(Out, "Nothing to undo.")),
    assertion(T1.joints == T0.joints),
    assertion(T1.gripper == T0.gripper),
    session_state(Session, S),
    cell_state(S, W, _, _),
    world_joints(W, J),
    world_robot(W, Robot),
    robot_units_joints(Robot, T1.joints, TJ),
    assertion(maplist([A, B]>>(abs(A - B) < 0.02), J, TJ)).

test(undo_asks_before_undoing_an_affixment) :-
    demo("affix the gripper to the head of bolt1.\nundo\nn\n", Out, _, _),
    assertion(has(Out, "affix the gripper to the head of the bolt1; the \c
                        world model will say it was not done: go on?(y/n)n")),
    assertion(has(Out, "not undone")).

% A find changes nothing undo could take back: undo skips it and takes
% back the motion before it.
test(undo_skips_a_find) :-
    demo("move the gripper up 1 inch.\nfind the gripper.\nundo\nundo\n",
         Out, _, _),
    assertion(has(Out, "undone: move the gripper up 1 inch.")),
    assertion(\+ has(Out, "undone: find")),
    assertion(has(Out, "Nothing to undo.")).

:- end_tests(tasks_plan).

% ----------------------------------------------------------------------
% The event port, one stage at a time, with no REPL.

:- begin_tests(event_port, [cleanup(close_shared_cells)]).

demo_world(W) :-
    cell_load(tskmstr(cells/demo), Cell),
    cell_world(Cell, W).

% A close at another part while the gripper holds one is a grasp too:
% refused while planning, naming the part held.
test(close_on_another_part_while_holding_is_refused,
     [error(tskmstr(unsafe(holding(bolt1))))]) :-
    demo_world(W0),
    world_move(W0, move(node(gripper, gripper), onto, node(head, bolt1)), _,
               W1),
    world_affix(W1, node(gripper, gripper), node(head, bolt1), W2),
    world_move(W2, move(node(gripper, gripper), onto, node(top, nut)), _, W3),
    frames_empty(Fr),
    executor_context(none, devices(dry, none, []), [], Ctx),
    T = com(v(close, []), nil, f(gripper, []), nil),
    once(primitive(Ctx, form, T, A)),
    once(primitive(Ctx, plan, A, cell_state(W3, Fr, 100), _, _)).

test(close_with_nothing_held_is_planned) :-
    demo_world(W0),
    frames_empty(Fr),
    executor_context(none, devices(dry, none, []), [], Ctx),
    T = com(v(close, []), nil, f(gripper, []), nil),
    once(primitive(Ctx, form, T, A)),
    once(primitive(Ctx, plan, A, cell_state(W0, Fr, 100), S, Step)),
    assertion(Step = step([], gripper(close, 0), _)),
    assertion(S = cell_state(_, _, 0)).

test(robot_link_reports_the_line_it_sent) :-
    shared_cell([vision(none)], cell(_, _, handles(Sim, R, _, _))),
    sim_reset(Sim),
    port_collector([], P),
    robot_request(R, open(40), ok, [port(P)]),
    port_events(P, Es),
    R = robot_link(Spec, _, _, _),
    assertion(Es == [link_event(Spec, sent(open(40), "OPEN 40"))]),
    sim_log(Sim, Log),
    assertion(memberchk(host("OPEN 40"), Log)).

test(robot_link_warnings_are_events) :-
    shared_cell([vision(none)], cell(_, _, handles(Sim, R, _, _))),
    sim_reset(Sim),
    sim_fault(Sim, alarm),
    port_collector([], P),
    robot_request(R, open(30), ok, [port(P)]),
    port_events(P, Es),
    assertion(memberchk(link_event(_, alarm(11, _)), Es)).

test(executor_plan_then_run_events) :-
    shared_cell([vision(none)], cell(_, S0, handles(Sim, R, _, _))),
    sim_reset(Sim),
    port_collector([], P),
    executor_context(P, devices(R, none, []), [], Ctx),
    T = com(v(move, []), nil, f(gripper, []),
            tskpln([], [], [gl(onto, head, [loc(of, bolt1, [])])])),
    once(primitive(Ctx, form, T, A)),
    once(primitive(Ctx, resolve, T, _, S0, S1)),
    once(primitive(Ctx, plan, A, S1, S2, Step)),
    port_events(P, Planned),
    assertion(Planned == []),
    once(primitive(Ctx, run, Step, S1, done(S3))),
    assertion(S3 == S2),
    port_events(P, Es),
    % a motion is bracketed by motion/1 (the REPL watches its input)
    Es = [equation(_), motion(started(_, _)),
          link_event(_, sent(moveto(_, _), Line)), motion(ended)],
    assertion(sub_string(Line, 0, _, _, "MOVETO ")).

% A motion's planned step carries its task equation as the factors
% (equation_of/1); the string is made when the step runs, and is the
% equation the factors give (what the REPL prints before the MOVETO).
test(motion_step_equation_is_said_when_it_runs) :-
    shared_cell([vision(none)], cell(_, S0, handles(Sim, R, _, _))),
    sim_reset(Sim),
    port_collector([], P),
    executor_context(P, devices(R, none, []), [], Ctx),
    T = com(v(move, []), nil, f(gripper, []),
            tskpln([], [], [gl(onto, head, [loc(of, bolt1, [])])])),
    once(primitive(Ctx, form, T, A)),
    once(primitive(Ctx, resolve, T, _, S0, S1)),
    once(primitive(Ctx, plan, A, S1, _, Step)),
    Step = step([equation_of(Factors)], _, _),
    task_equation_string(Factors, Expected),
    assertion(sub_string(Expected, 0, _, _, "T6")),
    once(primitive(Ctx, run, Step, S1, done(_))),
    port_events(P, [Said|_]),
    assertion(Said == equation(Expected)).

test(interpreter_condition_note_is_an_event) :-
    task_library_empty(Lib),
    port_collector([], P),
    interpreter_env(Lib, cond_prims, [port(P)], Env),
    interpret_command([cond(if, [s(box, is, [loc(on, x, [])])],
                            [com(v(do, []), nil, nil, nil)])],
                      Env, [], S, O, _),
    assertion(O-S == ok-[]),
    port_events(P, Es),
    assertion(Es == [note("the condition does not hold: nothing done", [])]).

cond_prims(form, T, T) :- T = com(v(do, _), _, _, _).
cond_prims(begin, S, S).
cond_prims(resolve, _, _, _, _) :-
    throw(error(tskmstr(frame_disagrees("the box")), _)).
cond_prims(plan, T, S, [T|S], T).
cond_prims(run, T, S, done([T|S])).
cond_prims(keep, S, _, S).

test(vision_without_a_station_is_an_event, [Seen == []]) :-
    demo_world(W0),
    port_collector([], P),
    world_consult_vision(P, none, [1-100], W0, W, Seen),
    assertion(W == W0),
    port_events(P, [message(informational, error(tskmstr(no_vision), _))]).

test(vision_sightings_and_device_io_are_events) :-
    shared_cell([], cell(_, S0, handles(Sim, _, V, _))),
    sim_reset(Sim),
    cell_state(S0, W0, _, _),
    port_collector([], P),
    world_consult_vision(P, V, [2-100], W0, W, Seen),
    assertion(Seen = [seen(2, object(_, disk, _, _, _), disk)]),
    assertion(world_part_type(W, disk, disk)),
    port_events(P, Es),
    assertion(memberchk(io('capture image', 1), Es)),
    assertion(memberchk(note("~w added to the world model", [disk]), Es)),
    world_apply_sightings(Seen, W0, W1),
    assertion(world_part_type(W1, disk, disk)).

:- end_tests(event_port).

:- begin_tests(typed_stop, [cleanup(close_shared_cells)]).

% `stop` typed ahead in a batch file stops a command between two steps,
% as Ctrl-C does: the report says what was done, and undo is offered.
test(stop_typed_ahead_stops_between_steps) :-
    scripted([vision(none)],
             "open the gripper and close the gripper and open the gripper.\n\c
              stop\nfind the plate.\n", Out, _, Sent, _),
    assertion(Sent == ["OPEN 100"]),
    assertion(has(Out, "stop: the robot is stopped after this step")),
    assertion(has(Out, "step 2 (close the gripper) failed: stopped")),
    assertion(has(Out, "Done: open the gripper")),
    assertion(has(Out, "The plate is at :")).

:- end_tests(typed_stop).
