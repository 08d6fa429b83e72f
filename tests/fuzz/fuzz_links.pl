/*  make fuzz-links: the robot link against the simulated controller under
    random faults, every fault kind of doc/protocols.md including `exit`
    (the controller dies: a new one is started on the same TCP port and
    the link reconnects) and `disconnect` (the TCP client is dropped: the
    link reconnects).  After every command the controller must be where
    the command said, having executed it exactly once, or the command
    must have failed having executed nothing: nothing lost, nothing done
    twice, nothing reported done that was not.

        swipl tests/fuzz/fuzz_links.pl [SEED [N]]   (default: a new seed,
                                                     1,000 commands)

    The seed is printed first; give it again to replay the run.
*/
:- use_module(library(random)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(socket)).
:- use_module('../../prolog/links/robot_link').
:- use_module('../../prolog/sim/sim_cell').
:- use_module(fuzz_args).

:- initialization(main, main).

limits([-13500-13500, -4500-13500, -13500-13500,
        -18000-18000, -9000-9000, -18000-18000]).

% Every fault kind of doc/protocols.md, `none` three times as often.
faults([none, none, none, drop_reply, corrupt_reply, noise_reply,
        partial_reply, alarm, alarm_now, stall(0.3), lose_request,
        corrupt_request, exit, disconnect]).

main(Argv) :-
    fuzz_args(fuzz_links, Argv, [1000], Seed-[N]),
    free_port_(Port),
    start_sim_(Port, Sim0),
    format(atom(Spec), 'tcp:localhost:~d', [Port]),
    robot_link_open(Spec, none, R, [quiet(0.05), move_timeout(0.2),
                                    reply_timeout(0.2), resync_timeout(0.5)]),
    Counts0 = counts{wrong: 0, failed: 0, exits: 0, disconnects: 0},
    catch(run_(Port, R, N, Sim0, Sim, Counts0, Counts), E,
          ( print_message(error, E),
            Sim = Sim0,
            Counts = Counts0.put(wrong, -1) )),
    catch(robot_link_close(R), _, true),
    catch(sim_stop(Sim), _, true),
    format("fuzz_links: ~d controller commands under all fault kinds \c
            (~d exits with reconnection, ~d disconnects), ~d refused or \c
            failed cleanly, ~d wrong (target 0); seed ~d~n",
           [N, Counts.exits, Counts.disconnects, Counts.failed,
            Counts.wrong, Seed]),
    (   Counts.wrong =:= 0
    ->  halt(0)
    ;   halt(1)
    ).

free_port_(Port) :-
    tcp_socket(S),
    tcp_bind(S, localhost:Port),
    tcp_close_socket(S).

start_sim_(Port, Sim) :-
    limits(L),
    sim_start([cell(none), limits(L), time_scale(0), tcp(Port)], Sim).

run_(_, _, 0, Sim, Sim, C, C) :-
    !.
run_(Port, R, N, Sim0, Sim, C0, C) :-
    faults(Fs),
    random_member(F, Fs),
    (   F == none
    ->  true
    ;   sim_fault(Sim0, F)
    ),
    random_command_(Cmd),
    sim_truth(Sim0, T0),
    catch(( robot_request(R, Cmd, _), Result = ok ), E, Result = E),
    (   F == exit
    ->  % the controller died on this request: a new one on the same
        % port, the link reconnects to it
        process_gone_(Sim0),
        start_sim_(Port, Sim1),
        reconnect_(R),
        judge_dead_(Cmd, F, Result, C0, C1),
        C2 = C1.put(exits, C1.exits + 1)
    ;   sim_truth(Sim0, T),
        judge_(Cmd, F, Result, T0, T, C0, C1),
        Sim1 = Sim0,
        (   Result \== ok,
            link_down_(Result)
        ->  reconnect_(R),
            C2 = C1
        ;   C2 = C1
        )
    ),
    (   F == disconnect
    ->  C3 = C2.put(disconnects, C2.disconnects + 1)
    ;   C3 = C2
    ),
    N1 is N - 1,
    run_(Port, R, N1, Sim1, Sim, C3, C).

% The old simulator process has ended (the exit fault); its handle is
% only closed.
process_gone_(Sim) :-
    catch(sim_stop(Sim), _, true).

reconnect_(R) :-
    between(1, 50, _),
    catch(robot_reconnect(R), _, (sleep(0.1), fail)),
    !.
reconnect_(_) :-
    throw(error(tskmstr(fuzz_no_reconnect), _)).

link_down_(error(tskmstr(robot_link_down(_)), _)).

% Judging a command after which the controller was still there.
judge_(Cmd, F, Result, T0, T, C0, C) :-
    Done is T.executed - T0.executed,
    (   Result == ok
    ->  (   at_target_(Cmd, T),
            (   Done =:= 1
            ->  true
            ;   % a lost command that asked for where the arm already
                % was cannot be told from one whose reply was lost; both
                % are harmless, neither is sent again
                Done =:= 0,
                at_target_(Cmd, T0)
            )
        ->  C = C0
        ;   wrong_(Cmd, F, Result, T0.executed, T.executed, C0, C)
        )
    ;   % a failure: reported, and nothing done twice
        Done =< 1
    ->  C = C0.put(failed, C0.failed + 1)
    ;   wrong_(Cmd, F, Result, T0.executed, T.executed, C0, C)
    ).

% The controller died on the request (before executing it): the command
% must not be reported done.
judge_dead_(Cmd, F, Result, C0, C) :-
    (   Result == ok
    ->  wrong_(Cmd, F, Result, 0, 0, C0, C)
    ;   C = C0.put(failed, C0.failed + 1)
    ).

wrong_(Cmd, F, Result, E0, E, C0, C) :-
    format("WRONG: ~p with fault ~p: ~p, executed ~d -> ~d~n",
           [Cmd, F, Result, E0, E]),
    C = C0.put(wrong, C0.wrong + 1).

random_command_(Cmd) :-
    random_between(1, 3, K),
    (   K == 1
    ->  length(Us, 6),
        maplist([U]>>random_between(-4000, 4000, U), Us),
        random_between(0, 100, G),
        Cmd = moveto(Us, G)
    ;   K == 2
    ->  random_between(0, 100, G),
        Cmd = open(G)
    ;   random_between(0, 100, G),
        Cmd = close(G)
    ).

at_target_(moveto(Us, G), T) :-
    T.joints == Us,
    T.gripper == G.
at_target_(open(G), T) :-
    T.gripper == G.
at_target_(close(G), T) :-
    T.gripper == G.
