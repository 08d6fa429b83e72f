/*  The world model says what the cell does (issues 12, 13): an opened
    gripper lets go of the part it held, a closed one grasps the part it
    stands at, a held part brought above a feature arrives the way up it
    is held, a feature a part lacks is
    named with the features it has, a direction without a distance says
    what is missing, and an unknown placement verb is taught with its
    goal ('stack the nut on bolt2': stack X onto Y).  End to end on the
    simulated cell, with the bytes the controller received.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/paths').
:- use_module('../../prolog/repl/session').
:- use_module('../../prolog/tasks/task_library').
:- use_module('../dialogues/run_session').
:- use_module('../fixtures/repl_fixture').

session(Script, Out, Session, Sent) :-
    cell_script_sent([vision(none)], Script, [], Out, Session, Sent).

% The command word of each line sent (a MOVEL's waypoint lines left out).
kinds(Sent, Kinds) :-
    maplist([L, K]>>split_string(L, " ", "", [K|_]), Sent, Kinds0),
    exclude([K]>>catch(number_string(_, K), _, fail), Kinds0, Kinds).

:- begin_tests(repl_world_truth, [cleanup(close_shared_cells)]).

% After an open the gripper holds nothing: the nut stays where it was
% let go when the gripper moves on.
test(open_lets_go_of_the_held_part) :-
    session("pick up the nut.\nopen the gripper.\n\c
             what is the gripper holding?\nwhere is the nut?\n\c
             move the gripper up 2 inches.\nwhere is the nut?\n",
            Out, _, Sent),
    assertion(has(Out, "The gripper is holding nothing.")),
    split_string(Out, "\n", "", Lines),
    findall(L, ( member(L, Lines), sub_string(L, 0, _, _, "X = ") ), Xs),
    assertion(Xs = [X, X]),
    kinds(Sent, Kinds),
    assertion(last(Kinds, "MOVETO")).

% A close at a part's frame grasps it: the part goes with the gripper,
% and an affix after it (chapter 5's figures) changes nothing.
test(close_at_a_part_grasps_it) :-
    session("open the gripper.\n\c
             move the gripper to the grasp_point of the t_section.\n\c
             close the gripper.\nwhat is the gripper holding?\n\c
             affix the gripper to the grasp_point.\n\c
             move the gripper up 1 inch.\nwhere is the t_section?\n",
            Out, _, _),
    assertion(has(Out, "The gripper is holding t_section.")),
    assertion(has(Out, "the gripper affixed to the grasp_point of the \c
                        t_section\nOk")),
    assertion(\+ has(Out, "Error")),
    assertion(has(Out, "Z = 1.00in")).

% An explicit unfix after the open changes nothing and is no error.
test(unfix_after_open_is_no_error) :-
    session("pick up the nut.\nopen the gripper.\n\c
             unfix the gripper from the nut.\n", Out, _, _),
    assertion(\+ has(Out, "Error")),
    assertion(has(Out, "the gripper unfixed from the nut")).

test(held_part_above_a_feature_is_reachable) :-
    session("pick up the nut.\n\c
             move it 1 inch above the top of the t_section.\n",
            Out, _, Sent),
    assertion(\+ has(Out, "Error")),
    assertion(has(Out, "xyzrpy(290.0,-380.0,50.4,90.0,0.0,180.0) . at^ \c
                        . nut.top . on^ . TOOL^")),
    kinds(Sent, Kinds),
    assertion(last(Kinds, "MOVETO")).

test(feature_the_part_lacks_is_named, [Sent == []]) :-
    session("move the gripper to the top of bolt1.\n", Out, _, Sent),
    assertion(has(Out, "Error: the bolt1 has no top: its features are \c
                        head, shaft, tip")).

test(direction_without_distance_says_what_is_missing, [Sent == []]) :-
    session("move the gripper up.\nmove down.\nmove the nut left.\n",
            Out, _, Sent),
    assertion(has(Out, "Error: up how far? say a distance")),
    assertion(has(Out, "Error: down how far? say a distance")),
    assertion(has(Out, "Error: left how far? say a distance")),
    assertion(\+ has(Out, "Unknown Task")).

% An unknown placement verb with 'on X' is taught with X as its goal,
% so the taught task runs for another goal (the thesis teaches
% generally: stack X onto Y).
test(unknown_placement_verb_taught_with_its_goal) :-
    session("stack the nut on bolt2.\ny\ny\ny\ny\n\c
             pick up the nut.\nmove it 1 inch above the head of bolt2.\n\c
             lower it 1 inch.\nopen the gripper.\nend\nn\n\c
             stack the nut on bolt1.\n", Out, Session, Sent),
    assertion(has(Out, "task stack taught: 4 step(s)")),
    assertion(\+ has(Out, "does not agree")),
    % the second run goes above bolt1's head (bolt1 in slot1, y 385)
    assertion(has(Out, "xyzrpy(270.0,385.0,60.4,0.0,0.0,180.0)")),
    session_library(Session, Lib),
    task_library_verb_tasks(Lib, stack, [Task]),
    arg(1, Task, Head),
    assertion(Head = com(_, _, _, tskpln(_, _, [gl(onto, _, _)]))),
    kinds(Sent, Kinds),
    assertion(Kinds == ["OPEN", "MOVETO", "MOVEL", "CLOSE", "MOVEL",
                        "MOVETO", "MOVETO", "OPEN"]).

:- end_tests(repl_world_truth).
