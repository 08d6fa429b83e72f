/*  Issue 12 as an operator tries it (the acceptance audit): the gaps
    found by typing the issue's bullets in other words, each through the
    launcher's own path against the simulated cell, with the exact bytes
    the controller received.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/sim/sim_cell').
:- use_module('../dialogues/run_session').
:- use_module('../dialogues/pipe_session').
:- use_module('../../prolog/repl/dialogue').
:- use_module('../../prolog/composition_root').
:- use_module('../../prolog/repl/session').

has(Out, Sub) :- sub_string(Out, _, _, _, Sub).

% Script on the demo cell (no vision), the simulator reset first; Sent:
% the lines the controller received, but for its STATUS queries (the
% first session on the shared cell asks the controller what it has).
demo(Script, Out, Sent) :-
    demo_script(Script, Out, Sent, _, _).

% The output from the last occurrence of Prompt on.
after(Out, Prompt, Rest) :-
    aggregate_all(max(I), sub_string(Out, I, _, _, Prompt), I),
    sub_string(Out, I, _, 0, Rest).

% The waypoint line L with the gripper opening G (its last field).
opening_(G, L, L1) :-
    split_string(L, " ", "", Fs),
    append(Js, [_], Fs),
    append(Js, [G], Fs1),
    atomic_list_concat(Fs1, ' ', A),
    atom_string(A, L1).

% The sent lines after the first N.
sent_after(Sent, N, New) :-
    length(Old, N),
    append(Old, New, Sent).

% The thesis's grasp, taught generally (open, move onto the head,
% close, affix the gripper to the head), then pick up the bolt1.
taught_grasp_then_pick_up(
    "grasp the head of bolt1.\ny\ny\ny\ny\n\c
     open the gripper.\n\c
     move the gripper onto the head of bolt1.\n\c
     close the gripper.\n\c
     affix the gripper to the head of bolt1.\n\c
     end\nn\n\c
     pick up the bolt1.\n").

:- begin_tests(acceptance, [cleanup(close_shared_cells)]).

% ----------------------------------------------------------------------
% A taught task that affixes the gripper, run while the gripper holds a
% part, is a grasp while holding: refused naming the part held, nothing
% sent (its first step, OPEN, would drop the part from where it is
% carried).

test(taught_grasp_while_holding_the_same_part_sends_nothing,
     [New == []]) :-
    taught_grasp_then_pick_up(Script0),
    demo(Script0, _, Sent0),
    length(Sent0, N),
    string_concat(Script0, "grasp the head of bolt1.\n", Script),
    demo(Script, Out, Sent),
    sent_after(Sent, N, New),
    after(Out, "> grasp the head of bolt1.", Run),
    assertion(has(Run, "the gripper already holds the bolt1")),
    assertion(has(Run, "\nFailed\n")).

test(taught_grasp_while_holding_another_part_names_the_part_held,
     [New == []]) :-
    taught_grasp_then_pick_up(Script0),
    demo(Script0, _, Sent0),
    length(Sent0, N),
    string_concat(Script0, "grasp the head of bolt2.\n", Script),
    demo(Script, Out, Sent),
    sent_after(Sent, N, New),
    after(Out, "> grasp the head of bolt2.", Run),
    assertion(has(Run, "the gripper already holds the bolt1")),
    assertion(\+ has(Run, "inside the bolt1")),
    assertion(has(Run, "\nFailed\n")).

% The same task with the gripper free still runs.
test(taught_grasp_with_nothing_held_runs) :-
    demo("grasp the head of bolt1.\ny\ny\ny\ny\n\c
          open the gripper.\n\c
          move the gripper onto the head of bolt1.\n\c
          close the gripper.\n\c
          affix the gripper to the head of bolt1.\n\c
          end\nn\n\c
          grasp the head of bolt2.\n", Out, Sent),
    after(Out, "> grasp the head of bolt2.", Run),
    assertion(has(Run, "the gripper affixed to the head of the bolt2")),
    assertion(has(Run, "\nOk\n")),
    assertion(last(Sent, "CLOSE 0")).

% A taught task that puts the held part down (unfix) before it grasps
% another is not a grasp while holding: it is planned as it is.
test(taught_task_that_releases_before_it_grasps_is_not_refused) :-
    demo("pick up the bolt1.\n\c
          swap the bolt1 and the bolt2.\ny\ny\nn\nn\n\c
          move the bolt1 onto the slot4 of the pallet.\n\c
          open the gripper.\n\c
          unfix the gripper from the bolt1.\n\c
          move the gripper onto the head of bolt2.\n\c
          close the gripper.\n\c
          affix the gripper to the head of bolt2.\n\c
          end\n", Out, _),
    after(Out, "> swap", Run),
    assertion(\+ has(Run, "already holds")),
    assertion(has(Run, "task swap taught: 6 step(s)")).

% Nor one that sets the held part down (open where it moved it: open
% lets go) before it grasps another, nor one that calls put first.
test(taught_task_that_sets_down_before_it_grasps_is_not_refused) :-
    demo("pick up the bolt1.\n\c
          swap the bolt1 and the bolt2.\ny\ny\nn\nn\n\c
          move the bolt1 onto the slot4 of the pallet.\n\c
          open the gripper.\n\c
          move the gripper onto the head of bolt2.\n\c
          close the gripper.\n\c
          affix the gripper to the head of bolt2.\n\c
          end\n", Out, _),
    after(Out, "> swap", Run),
    assertion(\+ has(Run, "already holds")),
    assertion(has(Run, "task swap taught: 5 step(s)")).

test(taught_task_that_puts_down_before_it_grasps_is_not_refused) :-
    demo("pick up the bolt1.\n\c
          swap the bolt1 and the bolt2.\ny\ny\nn\nn\n\c
          put the bolt1 onto the slot4 of the pallet.\n\c
          open the gripper.\n\c
          move the gripper onto the head of bolt2.\n\c
          close the gripper.\n\c
          affix the gripper to the head of bolt2.\n\c
          end\ny\n", Out, _),
    after(Out, "> swap", Run),
    assertion(\+ has(Run, "already holds")),
    assertion(has(Run, "task swap taught: 5 step(s)")),
    assertion(has(Run, "the gripper affixed to the head of the bolt2")).

% In teach mode (the dry run) the same refusal: not added to the task.
test(teach_refuses_a_taught_grasp_while_holding, [New == []]) :-
    taught_grasp_then_pick_up(Script0),
    demo(Script0, _, Sent0),
    length(Sent0, N),
    string_concat(Script0,
                  "lift the bolt2.\ny\nn\n\c
                   grasp the head of bolt2.\n\c
                   cancel\n", Script),
    demo(Script, Out, Sent),
    sent_after(Sent, N, New),
    after(Out, "teach 0> grasp the head of bolt2.", Run),
    assertion(has(Run, "the gripper already holds the bolt1")),
    assertion(has(Run, "not added to the task")).

% ----------------------------------------------------------------------
% Teach mode says a standard task's refusal, as the prompt does: `put X
% on Y` onto an occupied frame is the occupied goal, not "Unknown Task:
% put" (the reading `put the X that is on Y`).

test(teach_says_why_a_standard_task_is_refused) :-
    demo("lift the bolt1.\ny\nn\n\c
          pick up the bolt1.\n\c
          put the bolt1 on the slot3 of the pallet.\n\c
          cancel\n", Out, _),
    after(Out, "teach 0> put the bolt1 on the slot3", Run),
    assertion(has(Run, "the slot3 of the pallet is occupied by the nut")),
    assertion(has(Run, "not added to the task")),
    assertion(\+ has(Run, "Unknown Task: put")).

% ----------------------------------------------------------------------
% save FILE in teach mode is the keyword, not English: nothing written.

test(teach_save_file_is_a_keyword) :-
    tmp_file(tskmstr_save, File),
    format(string(Script), "lift the nut.\ny\nn\nsave ~w\ncancel\n",
           [File]),
    demo(Script, Out, _),
    format(string(Note), "save ~w: not while teaching; finish the \c
                          explanation first (end), then save ~w at the \c
                          prompt", [File, File]),
    assertion(has(Out, Note)),
    assertion(\+ has(Out, "Unknown word 'save'")),
    assertion(\+ exists_file(File)).

% ----------------------------------------------------------------------
% A teach keyword leaves no choice point: the session goes on
% deterministically after the explanation ends (script_session/4 reads
% its output only once the session is done; a choice point left open
% would keep the output stream open).

test(teach_keywords_leave_the_session_deterministic) :-
    demo("lift the nut.\ny\nn\nworld\nlog\nhelp\nsave\n\c
          open the gripper.\nend\nn\n", Out, _),
    assertion(has(Out, "task lift taught: 1 step(s)")).

% ----------------------------------------------------------------------
% undo moves the arm back along the reverse of what the command sent: a
% straight line (pick up's approach and depart) back along its own
% waypoints, not one joint-interpolated MOVETO that leaves the line the
% command kept to near the parts.

test(undo_goes_back_along_the_straight_lines_it_came) :-
    demo("pick up the bolt1.\n", _, Fwd),
    demo("pick up the bolt1.\nundo\ny\n", Out, Sent),
    assertion(has(Out, "undone: pick up the bolt1.")),
    append(Fwd, Back, Sent),
    % forward: OPEN, MOVETO (travel), MOVEL 3 (approach), CLOSE, MOVEL 2
    % (depart); back: the depart reversed, OPEN, the approach reversed,
    % the travel, CLOSE
    Fwd = ["OPEN 100", Travel, "MOVEL 3", A1, A2, A3, "CLOSE 0",
           "MOVEL 2", D1, _D2],
    assertion(Back = ["MOVEL 2", D1, _, "OPEN 100", "MOVEL 3", _, _, _,
                      "MOVETO 0 0 -9000 0 -9000 0 100", "CLOSE 0"]),
    Back = [_, _, B2, _, _, R1, R2, R3|_],
    % the waypoints, walked backwards (the gripper's opening of each)
    once(opening_("0", A3, Grasp)),
    assertion(B2 == Grasp),
    assertion([R1, R2] == [A2, A1]),
    split_string(Travel, " ", "", ["MOVETO"|TJ]),
    split_string(R3, " ", "", RJ),
    assertion(RJ == TJ).

% ----------------------------------------------------------------------
% A controller error on a gripper request in the middle of a command
% (CLOSE refused: ERROR 3, nothing moves): the report says what the
% gripper holds and where it is (a MANIP asks), not that the motion was
% lost; undo asks about no affixment, since none was done, and takes
% the arm back.

test(refused_close_mid_command_report_and_undo) :-
    shared_cell([vision(none)], Cell),
    Cell = cell(_, _, handles(Sim, _, _, _)),
    sim_reset(Sim),
    sim_truth(Sim, T0),
    % OPEN, MOVETO, STATUS, MOVEL (the approach) pass; CLOSE is refused
    sim_fault(Sim, refuse_after(4)),
    script_session(Cell, "pick up the bolt1 and put it on the slot4 of \c
                          the pallet.\nundo\n", Out, _),
    sim_log(Sim, Log),
    findall(L, ( member(host(L), Log),
                 \+ sub_string(L, 0, _, _, "STATUS") ), Sent),
    sim_truth(Sim, T1),
    assertion(has(Out, "step 3 of pick (close the gripper)")),
    assertion(has(Out, "Done: open the gripper; move the gripper onto \c
                        the bolt1")),
    assertion(has(Out, "the gripper holds no part (opening 100)")),
    assertion(\+ has(Out, "the motion was lost")),
    assertion(\+ has(Out, "it did affix")),
    assertion(has(Out, "undone: pick up the bolt1 and put it")),
    once(append(_, ["CLOSE 0", "MANIP"|_], Sent)),
    assertion(last(Sent, "CLOSE 0")),
    assertion(T1.joints == T0.joints),
    assertion(T1.gripper == T0.gripper),
    assertion(T1.held == none).

% ----------------------------------------------------------------------
% In teach mode the English forms of the session keywords are keywords
% too (stop the robot, undo that, do it again, repeat that): never read
% as English, never offered as a new task or verb.

test(teach_keyword_phrases_are_keywords) :-
    demo("lift the nut.\ny\nn\n\c
          stop the robot\nundo that\ndo it again\nrepeat that\nStop!\n\c
          open the gripper.\nend\nn\n", Out, Sent),
    assertion(Sent == []),
    forall(member(K-P, [stop-"stop the robot", undo-"undo that",
                        again-"do it again", again-"repeat that",
                        stop-"Stop!"]),
           ( format(string(Note), "teach 0> ~s\n    * ~w: not while \c
                                   teaching", [P, K]),
             assertion(has(Out, Note)) )),
    assertion(\+ has(Out, "Unknown Task: stop")),
    assertion(\+ has(Out, "Unknown word")),
    assertion(has(Out, "task lift taught: 1 step(s)")).

test(teach_cancel_that_abandons_the_explanation) :-
    demo("lift the nut.\ny\nn\nopen the gripper.\ncancel that\n\c
          lift the nut.\nn\n", Out, Sent),
    assertion(Sent == []),
    assertion(has(Out, "teach 0> cancel that\n    * teaching abandoned: \c
                        nothing was added")).

:- end_tests(acceptance).

% ----------------------------------------------------------------------
% undo after a motion that was lost (the controller went away: where the
% arm is is not known) says plainly that it cannot be undone yet, and
% sends nothing: the way back would start from a pose nobody knows.
% (A cell of its own: its simulator exits.)

:- begin_tests(acceptance_lost).

test(undo_after_a_lost_motion_is_refused_nothing_sent,
     [cleanup(catch(cell_close(H), _, true))]) :-
    open_null_stream(Null),
    open_string("", In),
    dialogue_open([in(In), out(Null), mode(batch)], D),
    cell_open(D, [vision(none)], Sv, S0, H),
    H = handles(Sim, _, _, _),
    sim_fault(Sim, exit),
    script_session(cell(Sv, S0, H), "move the gripper up 1 inch.\nundo\n",
                   Out, _),
    assertion(has(Out, "where the gripper is is not known")),
    after(Out, "> undo", Undo),
    assertion(has(Undo, "where the arm is is not known (the last motion \c
                         was lost): type reconnect first")),
    assertion(has(Undo, "cannot undo \"move the gripper up 1 inch.\": \c
                         nothing was sent")),
    assertion(\+ has(Undo, "<move command>")).

% The report after a lost motion says what the gripper held.
test(lost_motion_report_names_the_part_held,
     [cleanup(catch(cell_close(H), _, true))]) :-
    open_null_stream(Null),
    open_string("", In),
    dialogue_open([in(In), out(Null), mode(batch)], D),
    cell_open(D, [vision(none)], Sv, S0, H),
    H = handles(Sim, _, _, _),
    script_session(cell(Sv, S0, H), "pick up the bolt1.\n", _, Se1),
    session_state(Se1, S1),
    sim_fault(Sim, exit),
    script_session(cell(Sv, S1, H), "move the gripper up 1 inch.\n",
                   Out, _),
    assertion(has(Out, "where the gripper is is not known: the motion \c
                        was lost\n    * the gripper held the bolt1 when \c
                        the motion began")).

% A straight line stopped half way (stop typed during it): undo goes
% back along the part of the line the arm did, waypoint by waypoint, to
% where it started, not one joint-interpolated MOVETO off the line.
test(undo_of_a_stopped_straight_line_goes_back_along_it,
     [cleanup(catch(cell_close(H), _, true))]) :-
    open_null_stream(Null),
    open_string("", In),
    dialogue_open([in(In), out(Null), mode(batch)], D),
    cell_open(D, [vision(none), time_scale(1), live(true)], Sv, S0, H),
    H = handles(Sim, _, _, _),
    script_session(cell(Sv, S0, H),
                   "move the gripper to xyzrpy(17,-8,3,0,180,0).\n", _, Se1),
    session_state(Se1, S1),
    sim_log(Sim, Log0),
    pipe_session(cell(Sv, S1, H),
                 [ line("move the gripper slowly straight to \c
                         xyzrpy(17,8,3,0,180,0)."),
                   sleep(1.5), line("stop"), sleep(0.5), line("undo") ],
                 Out, _, _),
    sim_log(Sim, Log),
    append(Log0, New, Log),
    findall(L, member(host(L), New), Sent),
    assertion(has(Out, "The motion was stopped")),
    assertion(has(Out, "undone: move the gripper slowly straight")),
    findall(L, member(host(L), Log0), Sent0),
    last(Sent0, Start0),                % the MOVETO to the start
    split_string(Start0, " ", "", ["MOVETO"|StartJ]),
    atomic_list_concat(StartJ, ' ', SA),
    atom_string(SA, Start),
    once(( append(_, [MoveL|Rest], Sent),
           split_string(MoveL, " ", "", ["MOVEL", NS]) )),
    number_string(N, NS),
    length(Fwd, N),
    append(Fwd, ["STOP", "SPEED 100", Back0|Back], Rest),
    split_string(Back0, " ", "", ["MOVEL", KS]),
    number_string(K, KS),
    assertion(length(Back, K)),
    assertion(K < N),
    % the waypoints the arm passed, in reverse, then the start
    length(Passed, K),
    append(Passed1, [_|_], Fwd),
    K1 is K - 1,
    length(Passed1, K1),
    reverse(Passed1, RPassed),
    append(RPassed, [Start], Passed),
    assertion(Back == Passed),
    sim_truth(Sim, T),
    split_string(Start, " ", "", SJ),
    append(SJs, [_], SJ),
    maplist(number_string, SN, SJs),
    assertion(T.joints == SN).

:- end_tests(acceptance_lost).
