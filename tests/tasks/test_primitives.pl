/*  The primitives of table 5.5 on the demo cell's world model and the
    simulated controller: the bytes the controller receives, the world
    model against the simulator's truth, and the safety rules (nothing
    sent that the kinematics rejected; the first failure stops a
    compound task and the world stays true to the robot).
*/
:- use_module(library(plunit)).
:- use_module(library(memfile)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/paths').
:- use_module('../../prolog/repl/dialogue').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/links/robot_link').
:- use_module('../../prolog/sim/sim_cell').
:- use_module('../../prolog/tasks/executor').
:- use_module('../../prolog/tasks/frames').
:- use_module('../../prolog/tasks/interpreter').
:- use_module('../../prolog/tasks/task_library').

% The simulator starts on first use, inside a test, so that a failure to
% start fails that test instead of skipping the unit unnoticed.
env_(Env) :-
    (   nb_current(prim_test, Env0), Env0 \== none
    ->  Env = Env0
    ;   start,
        nb_getval(prim_test, Env)
    ).

start :-
    sim_start([time_scale(0)], Sim),
    sim_robot_spec(Sim, Spec),
    cell_load(tskmstr(cells/demo), Cell),
    cell_world(Cell, W0),
    world_robot(W0, Robot),
    robot_link_open(Spec, Robot, R, []),
    robot_manip(R, _, G0),
    nb_setval(prim_test, env(Sim, R, W0, G0)).

stop :-
    (   nb_current(prim_test, env(Sim, R, _, _))
    ->  catch(robot_link_close(R), _, true),
        sim_stop(Sim),
        nb_setval(prim_test, none)
    ;   true
    ).

% run(+Templates, -Outcome, -State, -Out, -SentLines)
% Run each template through the interpreter from the start state (the
% simulator is reset to the home joints first), collecting the output
% and the lines the controller received.
run(Ts, Outcome, S, Out, Sent) :-
    env_(env(Sim, R, W0, G0)),
    home_(R, W0, G0),
    sim_control(Sim, clear_log, ok),
    frames_empty(Fr0),
    cell_state(S0, W0, Fr0, G0),
    new_memory_file(M),
    setup_call_cleanup(
        ( open_string("", In), open_memory_file(M, write, OutS) ),
        ( dialogue_open([in(In), out(OutS), mode(batch)], D),
          dialogue_port(D, P),
          executor_context(P, devices(R, none, []), [], Ctx),
          task_library_empty(L0),
          lib_(Ts, L0, Lib, Goal),
          interpreter_env(Lib, primitive(Ctx), [], Env),
          interpret(Goal, Env, S0, S, Outcome)
        ),
        ( close(In), close(OutS) )),
    memory_file_to_string(M, Out),
    free_memory_file(M),
    sim_log(Sim, Log),
    findall(L, member(host(L), Log), Sent).

% One template runs as is; several run as the body of a task `seq`.
lib_([T], L, L, T) :- !.
lib_(Ts, L0, L, Goal) :-
    Goal = com(v(seq, []), nil, nil, tskpln([], [], [])),
    task_library_add(task(Goal, Ts, []), L0, L).

home_(R, W0, G0) :-
    world_joints(W0, J),
    robot_moveto(R, J, G0).

gripper(f(gripper, [])).
move_to(Prep, F, Adjs, com(v(move, []), nil, G, tskpln([], [], [gl(Prep, F, Adjs)]))) :-
    gripper(G).

has(Out, Sub) :- sub_string(Out, _, _, _, Sub).

truth_joints(Joints) :-
    env_(env(Sim, R, _, _)),
    sim_truth(Sim, T),
    R = robot_link(_, Robot, _, _),
    robot_units_joints(Robot, T.joints, Joints).

close_joints(A, B) :-
    maplist([X, Y]>>(abs(X - Y) < 0.02), A, B).

:- begin_tests(tasks_primitives, [cleanup(stop)]).

test(move_gripper_onto_head_sends_moveto_and_world_follows) :-
    move_to(onto, head, [loc(of, bolt1, [])], T),
    run([T], Outcome, S, Out, Sent),
    assertion(Outcome == ok),
    assertion(has(Out, "T6 = ")),
    assertion(has(Out, "<move command> MOVETO ")),
    assertion((Sent = [Line], sub_string(Line, 0, _, _, "MOVETO "))),
    cell_state(S, W, _, _),
    world_joints(W, J),
    truth_joints(TJ),
    assertion(close_joints(J, TJ)).

test(printed_command_is_the_one_sent) :-
    move_to(onto, head, [loc(of, bolt1, [])], T),
    run([T], ok, _, Out, [Line]),
    format(string(Shown), "<move command> ~s", [Line]),
    assertion(has(Out, Shown)).

test(out_of_reach_sends_nothing_and_keeps_world,
     [Outcome-Sent = failed(error(tskmstr(step_failed(2, _, in(seq, 2),
                      error(tskmstr(cannot("move the gripper to the far",
                                           out_of_reach(_))), _))), _))-[]]) :-
    A = com(v(assign, []), nil, f(far, []),
            tskpln([], [], [gl1(to, dim6(400, 0, 0, 0, 0, 0))])),
    move_to(to, far, [], M),
    run([A, M], Outcome, S, _, Sent),
    cell_state(S, W, _, _),
    env_(env(_, _, W0, _)),
    world_joints(W, J), world_joints(W0, J0),
    assertion(J == J0).

% Planned first: the second step cannot be planned, so nothing is sent
% (not even the first step) and the error names the step.
test(failure_in_plan_sends_nothing_world_true_to_robot) :-
    move_to(onto, head, [loc(of, bolt1, [])], M1),
    move_to(to, nowhere_at_all, [], M2),
    move_to(onto, head, [loc(of, bolt2, [])], M3),
    run([M1, M2, M3], Outcome, S, Out, Sent),
    assertion(Outcome = failed(error(tskmstr(step_failed(2, _, in(seq, 2),
                                  error(tskmstr(no_frame(_)), _))), _))),
    assertion(Sent == []),
    assertion(\+ has(Out, "T6 = ")),
    cell_state(S, W, _, _),
    world_joints(W, J),
    truth_joints(TJ),
    assertion(close_joints(J, TJ)).

test(joint_out_of_range_sends_nothing_and_names_the_joint) :-
    run([com(v(move, []), nil, f(robot, []),
             tskpln(nil, nil, [gl1(to, dim7(30000, 0, 0, 3000, 0, 0, 0))]))],
        Outcome, _, _, Sent),
    assertion(Sent == []),
    assertion(Outcome = failed(error(tskmstr(cannot(_,
                                 out_of_joint_range(1, _, _, _))), _))),
    Outcome = failed(E),
    message_to_codes_(E, Text),
    assertion(sub_string(Text, _, _, _, "joint 1")).

message_to_codes_(E, Text) :-
    '$messages':translate_message(E, Lines, []),
    with_output_to(string(Text), print_message_lines(current_output, '', Lines)).

test(open_and_close_units_in_order, [Sent == ["OPEN 10", "CLOSE 20"]]) :-
    gripper(G),
    run([com(v(open, []), G, f(units, [adj2(10)]), tskpln([], [], [])),
         com(v(close, []), G, f(units, [adj2(20)]), tskpln([], [], []))],
        ok, S, Out, Sent),
    cell_state(S, _, _, Grip),
    assertion(Grip == 20),
    assertion(has(Out, "<open gripper 10> OPEN 10")),
    assertion(has(Out, "<close gripper 20> CLOSE 20")).

test(find_reports_inches_and_degrees) :-
    run([com(v(find, []), nil, f(plate, []), tskpln([], [], []))], ok, _, Out, []),
    % the plate is on the table at (450, -300) mm
    assertion(has(Out, "The plate is at :\nX = 17.72in Y = -11.81in Z = 0.00in")).

test(affix_then_move_up_carries_the_part) :-
    gripper(G),
    move_to(to, grasp_point, [loc(of, t_section, [])], M1),
    run([com(v(open, []), nil, G, tskpln([], [], [])),
         M1,
         com(v(close, []), G, f(units, [adj2(0)]), tskpln([], [], [])),
         com(v(affix, []), nil, G,
             tskpln([], [], [gl(to, grasp_point, [loc(of, t_section, [])])])),
         com(v(move, [up]), f(t_section, []), f(inches, [adj2(2)]),
             tskpln([], [], []))],
        Outcome, S, Out, Sent),
    assertion(Outcome == ok),
    assertion(Sent = ["OPEN 100", _, "CLOSE 0", _]),
    assertion(has(Out, "the gripper affixed to \c
                        the grasp_point of the t_section")),
    cell_state(S, W, _, _),
    world_location(W, node(t_section, t_section), HT),
    ht_xyzrpy(HT, xyzrpy(_, _, Z, _, _, _)),
    assertion(abs(Z - 50.8) < 0.5),
    env_(env(Sim, _, _, _)),
    sim_truth(Sim, Truth),
    assertion(Truth.held == t_section).

% `affix F to G` reads as the user said it, and F goes with G: the
% bolt with the plate, not the plate with the bolt (thesis 5.6.1).
test(affix_a_part_to_a_hole_the_part_goes_with_the_hole) :-
    Shaft = f(shaft, [loc(of, bolt1, [])]),
    Hole = [loc(of, plate, [])],
    run([com(v(affix, []), nil, Shaft,
             tskpln([], [], [gl(to, hole1, Hole)])),
         com(v(unfix, []), nil, Shaft,
             tskpln([src(from, hole1, Hole)], [], []))],
        Outcome, _, Out, Sent),
    assertion(Outcome == ok),
    assertion(Sent == []),
    assertion(has(Out, "the shaft of the bolt1 affixed \c
                        to the hole1 of the plate")),
    assertion(has(Out, "the shaft of the bolt1 unfixed \c
                        from the hole1 of the plate")).

test(affix_makes_the_hole_hold_the_shaft) :-
    run([com(v(affix, []), nil, f(shaft, [loc(of, bolt1, [])]),
             tskpln([], [], [gl(to, hole1, [loc(of, plate, [])])]))],
        ok, S, _, _),
    cell_state(S, W, _, _),
    world_arc_between(W, node(hole1, plate), node(shaft, bolt1), Arc),
    assertion(Arc = arc(node(hole1, plate), fixed, t(affix, _), unfixed,
                        node(shaft, bolt1))).

test(unfix_the_gripper_from_the_head) :-
    gripper(G),
    move_to(onto, head, [loc(of, bolt1, [])], M),
    Head = [loc(of, bolt1, [])],
    run([M,
         com(v(affix, []), nil, G, tskpln([], [], [gl(to, head, Head)])),
         com(v(unfix, []), nil, G, tskpln([src(from, head, Head)], [], []))],
        ok, S, Out, _),
    assertion(has(Out, "the gripper affixed to the head of the bolt1")),
    assertion(has(Out, "the gripper unfixed from the head of the bolt1")),
    cell_state(S, W, _, _),
    world_arc_between(W, node(gripper, gripper), node(head, bolt1),
                      arc(N1, F1, _, F2, _)),
    (   N1 == node(gripper, gripper)
    ->  assertion(F1 == unfixed)
    ;   assertion(F2 == unfixed)
    ).

test(no_robot_refuses_motion,
     [O = failed(error(tskmstr(no_robot), _))]) :-
    env_(env(_, _, W0, G0)),
    frames_empty(Fr0),
    cell_state(S0, W0, Fr0, G0),
    open_string("", In),
    open_null_stream(Null),
    dialogue_open([in(In), out(Null), mode(batch)], D),
    dialogue_port(D, P),
    executor_context(P, devices(none, none, []), [], Ctx),
    task_library_empty(L),
    interpreter_env(L, primitive(Ctx), [], Env),
    move_to(onto, head, [loc(of, bolt1, [])], T),
    interpret(T, Env, S0, _, O),
    close(Null).

test(unknown_part_without_vision_says_so,
     [O = failed(error(tskmstr(no_frame("the disk")), _))]) :-
    move_to(to, grasp_point, [loc(on, disk, [])], T),
    run([T], O, _, Out, []),
    assertion(has(Out, "* No vision station is connected")).

:- end_tests(tasks_primitives).

% Faults on the link, each with a simulator of its own (short deadlines).
start_faulty(Sim, R, W0, G0) :-
    sim_start([time_scale(0)], Sim),
    sim_robot_spec(Sim, Spec),
    cell_load(tskmstr(cells/demo), Cell),
    cell_world(Cell, W0),
    world_robot(W0, Robot),
    robot_link_open(Spec, Robot, R, [quiet(0.05), move_timeout(0.5),
                                     reply_timeout(0.5), retries(1),
                                     resync_timeout(0.6)]),
    robot_manip(R, _, G0).

stop_faulty(Sim, R) :-
    catch(robot_link_close(R), _, true),
    sim_stop(Sim).

run_on(R, W0, G0, T, Outcome, S) :-
    frames_empty(Fr0),
    cell_state(S0, W0, Fr0, G0),
    open_string("", In),
    open_null_stream(Null),
    dialogue_open([in(In), out(Null), mode(batch)], D),
    dialogue_port(D, P),
    executor_context(P, devices(R, none, []), [], Ctx),
    task_library_empty(L),
    interpreter_env(L, primitive(Ctx), [], Env),
    call_cleanup(interpret(T, Env, S0, S, Outcome), close(Null)).

:- begin_tests(tasks_primitives_faults).

test(dropped_reply_resynchronised_sent_once,
     [ setup(start_faulty(Sim, R, W0, G0)), cleanup(stop_faulty(Sim, R)) ]) :-
    sim_fault(Sim, drop_reply),
    move_to(onto, head, [loc(of, bolt1, [])], T),
    run_on(R, W0, G0, T, Outcome, S),
    assertion(Outcome == ok),
    sim_log(Sim, Log),
    aggregate_all(count, ( member(host(L), Log),
                           sub_string(L, 0, _, _, "MOVETO") ), N),
    assertion(N == 1),
    cell_state(S, W, _, _),
    world_joints(W, J),
    sim_truth(Sim, Truth),
    world_robot(W, Robot),
    robot_units_joints(Robot, Truth.joints, TJ),
    assertion(close_joints(J, TJ)).

test(controller_gone_reported_world_unchanged,
     [ setup(start_faulty(Sim, R, W0, G0)), cleanup(stop_faulty(Sim, R)) ]) :-
    sim_fault(Sim, exit),
    move_to(onto, head, [loc(of, bolt1, [])], T),
    run_on(R, W0, G0, T, Outcome, S),
    assertion(Outcome = failed(_)),
    cell_state(S, W, _, _),
    world_joints(W, J),
    world_joints(W0, J0),
    assertion(J == J0).

:- end_tests(tasks_primitives_faults).
