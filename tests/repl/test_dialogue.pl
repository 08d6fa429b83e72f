/*  The executable dialogue of thesis figures 5.2 to 5.10, in English,
    replayed from tests/dialogues/executable.txt against the simulated
    cell and its vision station: the bytes the controller received, the
    world model against the simulator's truth, when vision was asked.

    The cell is the demo cell, prolog/cells/demo.pl.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module('../../prolog/paths').
:- use_module('../../prolog/repl/dialogue').
:- use_module('../../prolog/repl/session').
:- use_module('../../prolog/composition_root').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/sim/sim_cell').
:- use_module('../../prolog/tasks/executor').
:- use_module('../dialogues/run_session').
:- use_module('../fixtures/repl_fixture').

:- dynamic result_ran_/4.

% Run the whole script once; the tests look at what it left.  The script
% is cut before `exit`, so the simulator can be asked for its truth.
run_dialogue :-
    read_file_to_string('tests/dialogues/executable.txt', Script0, []),
    (   sub_string(Script0, B, _, _, "exit\n")
    ->  sub_string(Script0, 0, B, _, Script)
    ;   Script = Script0
    ),
    shared_cell([], Cell),
    script_session(Cell, Script, Out, Session),
    Cell = cell(_, _, handles(Sim, _, _, _)),
    sim_truth(Sim, Truth),
    sim_log(Sim, Log),
    close_shared_cells,
    session_state(Session, State),
    assertz(result_ran_(Out, Truth, Log, State)).

done :-
    retractall(result_ran_(_, _, _, _)).


sent(Log, Lines) :-
    findall(L, ( member(host(L), Log), L \== "MANIP" ), Lines).

words(Line, Word) :-
    split_string(Line, " ", "", [Word|_]).

% The controller command lines the REPL printed, in order: the text
% after "<Label> " on each device line of a motion or the gripper.
shown(Out, Lines) :-
    split_string(Out, "\n", "", All),
    findall(L, ( member(A, All),
                 sub_string(A, 0, _, _, "      - <"),
                 sub_string(A, B, 2, _, "> "),
                 sub_string(A, 0, B, _, Label),
                 ( sub_string(Label, _, _, _, "move command")
                 ; sub_string(Label, _, _, _, "gripper")
                 ),
                 B2 is B + 2,
                 sub_string(A, B2, _, 0, L) ),
            Lines).

% The numbers of the find report "The Part is at :\nX = ..in Y = ..in
% Z = ..in".
reported(Out, Part, X, Y, Z) :-
    format(string(Head), "The ~w is at :\n", [Part]),
    once(sub_string(Out, B, L, _, Head)),
    P is B + L,
    sub_string(Out, P, _, 0, Rest),
    split_string(Rest, "\n", "", [Line|_]),
    split_string(Line, " ", "", ["X", "=", XS, "Y", "=", YS, "Z", "=", ZS]),
    maplist([S, N]>>( sub_string(S, 0, _, 2, NS), number_string(N, NS) ),
            [XS, YS, ZS], [X, Y, Z]).

close_to(A, B, Tol) :- abs(A - B) =< Tol.

% The find report of Part shows X, Y, Z (mm) to its 0.01 inch.
reported_at(Out, Part, X, Y, Z) :-
    reported(Out, Part, Xi, Yi, Zi),
    assertion(close_to(Xi * 25.4, X, 0.13)),
    assertion(close_to(Yi * 25.4, Y, 0.13)),
    assertion(close_to(Zi * 25.4, Z, 0.13)).

% The dialogue runs once, on first use, inside a test: a failure to run
% it is then a failing test, not a silently skipped unit.
result_(Out, Truth, Log, State) :-
    (   result_ran_(_, _, _, _)
    ->  true
    ;   run_dialogue
    ),
    result_ran_(Out, Truth, Log, State).

:- begin_tests(repl_dialogue, [cleanup(done)]).

test(every_command_said_ok) :-
    result_(Out, _, _, _),
    assertion(\+ has(Out, "Failed")),
    assertion(\+ has(Out, "Error")),
    count(Out, "\nOk\n", N),
    assertion(N == 14).

test(controller_received_the_commands_in_order) :-
    result_(Out, _, Log, _),
    sent(Log, Sent),
    maplist(words, Sent, Kinds),
    assertion(Kinds == ["OPEN", "MOVETO", "CLOSE", "MOVETO", "MOVETO",
                        "MOVETO", "MOVETO", "MOVETO", "MOVETO", "MOVETO",
                        "MOVETO", "MOVETO", "OPEN", "CLOSE", "OPEN",
                        "CLOSE"]),
    shown(Out, Shown),
    assertion(Shown == Sent).

test(compound_gripper_command_in_the_order_of_figure_5_9) :-
    result_(_, _, Log, _),
    sent(Log, Sent),
    once(append(_, ["OPEN 10", "CLOSE 10", "OPEN 20", "CLOSE 20"], Sent)).

test(vision_consulted_once_when_the_disk_was_unknown) :-
    result_(Out, _, _, _),
    count(Out, "consulting Vision System", N),
    assertion(N == 1),
    once(sub_string(Out, V, _, _, "consulting Vision System")),
    once(sub_string(Out, C, _, _,
                    "> move the gripper to the grasp_point on the disk.")),
    once(sub_string(Out, C2, _, _, "> close the gripper.")),
    assertion((C < V, V < C2)),
    assertion(has(Out, "<object> 1 DISK ")),
    assertion(has(Out, "disk added to the world model")).

% Camera 1 sees the pallet the cell already has: the same part, not a
% second one (the sighting lies on the known pallet).
test(a_known_part_seen_again_is_not_added, Parts == [disk, pallet]) :-
    result_(Out, _, _, State),
    assertion(has(Out, "pallet is already in the world model")),
    cell_state(State, W, _, _),
    findall(P, ( member(T, [disk, pallet]), world_part_type(W, P, T) ),
            Parts0),
    msort(Parts0, Parts).

test(task_equations_printed) :-
    result_(Out, _, _, _),
    assertion(has(Out, "T6 = E^ . W.disk . disk.grasp_point . at^ . TOOL^")),
    assertion(has(Out, "T6 = E^ . U.safe_place . on^ . disk.grasp_point . TOOL^")),
    assertion(has(Out, "roll(90)")),
    assertion(has(Out, "yaw(12)")),
    assertion(has(Out, "pitch(12)")).

% The world model knows the disk where vision saw it; the simulator has
% it where it truly is, so they differ by the station's error (well under
% a millimetre), not more.
test(find_agrees_with_the_truth) :-
    result_(Out, Truth, _, State),
    memberchk(part(disk, _, xyzrpy(X, Y, Z, _, _, _)), Truth.parts),
    cell_state(State, W, _, _),
    world_location(W, node(disk, disk), HT),
    ht_apply(HT, v(0, 0, 0), v(Xw, Yw, Zw)),
    assertion(close_to(Xw, X, 1.0)),
    assertion(close_to(Yw, Y, 1.0)),
    assertion(close_to(Zw, Z, 1.0)),
    reported_at(Out, disk, Xw, Yw, Zw).

test(gripper_find_agrees_with_the_controllers_joints) :-
    result_(Out, Truth, _, State),
    cell_state(State, W, _, _),
    world_robot(W, Robot),
    robot_units_joints(Robot, Truth.joints, TJ),
    robot_fk(Robot, TJ, T6r),
    robot_ht_mm(Robot, T6r, T6),
    world_base(W, E),
    world_locate(W, node(t6, robot), node(gripper, gripper), Tool),
    ht_compose_list([E, T6, Tool], G),
    ht_apply(G, v(0, 0, 0), v(X, Y, Z)),
    reported_at(Out, gripper, X, Y, Z).

test(world_joints_are_the_controllers) :-
    result_(_, Truth, _, State),
    cell_state(State, W, _, _),
    world_robot(W, Robot),
    robot_units_joints(Robot, Truth.joints, TJ),
    world_joints(W, J),
    maplist([A, B]>>close_to(A, B, 0.011), J, TJ).

:- end_tests(repl_dialogue).
