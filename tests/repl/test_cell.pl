/*  The session on the real world model, kinematics, links and
    simulated cell (prolog/composition_root.pl).  The language is stood in for
    by a reader of templates written as Prolog terms, so these tests see
    the wiring alone; tests/repl/test_dialogue.pl runs English.
*/
:- use_module(library(plunit)).
:- use_module(library(memfile)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(process)).
:- use_module(library(filesex)).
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

% A line is a Prolog list of templates.
terms_parser(Text, C, Templates, C) :-
    term_string(Templates, Text),
    is_list(Templates).

% session(+Script, -Out, -Session, -Handles): a whole session.
session(Script, Out, Session, Handles) :-
    session(Script, [vision(none)], Out, Session, Handles).

% A session on the cell the tests share (those that do not look at how
% the cell starts and stops).
shared(Script, Out, Session) :-
    shared_cell([parse(terms_parser), vision(none)], Cell),
    script_session(Cell, Script, Out, Session).

session(Script, Options, Out, Session, Handles) :-
    new_memory_file(M),
    setup_call_cleanup(
        ( open_string(Script, In), open_memory_file(M, write, OutS) ),
        ( dialogue_open([in(In), out(OutS), mode(batch)], D),
          cell_open(D, [parse(terms_parser), time_scale(0)|Options], Sv, S0,
                    Handles),
          session_new(D, Sv, [state(S0)], Se0),
          session_run(Se0, Session)
        ),
        ( close(In), close(OutS) )),
    memory_file_to_string(M, Out),
    free_memory_file(M).

sim_gone(handles(Sim, _, _, _)) :-
    Sim = sim(Pid, _, Info),
    gone_(Pid),
    (   memberchk(vision_pid(SPid), Info)
    ->  pid_gone_(SPid, 50)
    ;   true
    ).

% The station is the simulator's child, not ours: gone when /proc no
% longer has it (init reaps it at once if the simulator did not).
pid_gone_(Pid, N) :-
    format(atom(Dir), '/proc/~w', [Pid]),
    (   \+ exists_directory(Dir)
    ->  true
    ;   N > 0
    ->  sleep(0.1),
        N1 is N - 1,
        pid_gone_(Pid, N1)
    ).

gone_(Pid) :-
    catch(process_wait(Pid, Status, [timeout(0)]), _, Status = gone),
    Status \== timeout.

:- begin_tests(repl_cell, [cleanup(close_shared_cells)]).

test(world_keyword_in_words) :-
    session("world\n", Out, _, H),
    assertion(sim_gone(H)),
    assertion(has(Out, "plate, a plate at X = 17.72in Y = -11.81in")),
    assertion(has(Out, "the bolt1 is on the slot1 of the pallet")).

test(find_through_the_session) :-
    shared("[com(v(find,[]),nil,f(plate,[]),tskpln([],[],[]))].\n",
           Out, _),
    assertion(has(Out, "The plate is at :\nX = 17.72in Y = -11.81in")),
    assertion(has(Out, "\nOk\n")).

test(end_of_input_stops_the_simulator_and_station) :-
    session("", [], Out, _, H),
    assertion(( H = handles(sim(_, _, Info), _, _, _),
                 memberchk(vision_pid(_), Info) )),
    assertion(has(Out, "vision station on pty:")),
    assertion(sim_gone(H)).

% A simulator that is killed (no at_halt, no disengage) must not leave
% its vision station behind: the station watches its parent.
test(station_ends_when_the_simulator_is_killed) :-
    tmp_file(frames, Dir),
    make_directory(Dir),
    sim_start([time_scale(0), frames(Dir), station(true)], Sim),
    Sim = sim(Pid, _, Info),
    memberchk(vision_pid(SPid), Info),
    format(atom(Proc), '/proc/~w', [SPid]),
    assertion(exists_directory(Proc)),
    process_kill(Pid, kill),
    process_wait(Pid, _),
    catch(sim_stop(Sim), _, true),
    assertion(pid_gone_(SPid, 50)),
    delete_directory_and_contents(Dir).

test(exit_stops_the_simulator) :-
    session("exit\n", Out, _, H),
    assertion(has(Out, "Shutting down")),
    assertion(has(Out, "no vision station")),
    assertion(sim_gone(H)).

test(bad_robot_device_is_an_error_and_starts_nothing,
     [error(_)]) :-
    open_string("", In),
    open_null_stream(Null),
    dialogue_open([in(In), out(Null), mode(batch)], D),
    call_cleanup(
        cell_open(D, [parse(terms_parser), robot('/dev/no_such_tty')], _, _),
        close(Null)).

% Planned first: the second goal names a frame that is nowhere, so not
% even the first is sent, and the world model still has the arm where it
% was.
test(failure_in_compound_plan_sends_nothing) :-
    Script = "[com(v(move,[]),nil,f(gripper,[]),tskpln([],[],[gl(onto,head,[loc(of,bolt1,[])])])), com(v(move,[]),nil,f(gripper,[]),tskpln([],[],[gl(to,nowhere,[])])), com(v(move,[]),nil,f(gripper,[]),tskpln([],[],[gl(onto,head,[loc(of,bolt2,[])])]))].\nexit\n",
    shared(Script, Out, Session),
    assertion(has(Out, "step 2 (move the gripper to the nowhere): target \c
                        not found: the nowhere")),
    assertion(has(Out, "\nFailed\n")),
    assertion(\+ has(Out, "<move command>")),
    session_state(Session, S),
    cell_state(S, W, _, _),
    shared_cell([vision(none)], cell(_, S0, _)),
    cell_state(S0, W0, _, _),
    world_joints(W, J),
    world_joints(W0, J0),
    assertion(J == J0).

test(condition_that_holds_runs_the_command) :-
    shared("[cond(if,[s(bolt1,is,[loc(on,pallet,[])])],[com(v(find,[]),nil,f(bolt1,[]),nil)])].\n",
            Out, _),
    assertion(has(Out, "The bolt1 is at :")).

test(condition_that_fails_does_nothing) :-
    shared("[cond(if,[s(bolt1,is,[loc(on,plate,[])])],[com(v(find,[]),nil,f(bolt1,[]),nil)])].\n",
            Out, _),
    assertion(\+ has(Out, "The bolt1 is at :")),
    assertion(has(Out, "the condition does not hold")).

test(negated_condition) :-
    shared("[cond(if,[s(bolt1,not,[loc(on,plate,[])])],[com(v(find,[]),nil,f(bolt1,[]),nil)])].\n",
            Out, _),
    assertion(has(Out, "The bolt1 is at :")).

test(condition_on_an_adjective_is_not_supported) :-
    shared("[cond(if,[s(box,is,[adj1(open)])],[com(v(find,[]),nil,f(bolt1,[]),nil)])].\n",
            Out, _),
    assertion(has(Out, "Conditions with adj1(open) are not supported")),
    assertion(has(Out, "Failed")).

:- end_tests(repl_cell).
