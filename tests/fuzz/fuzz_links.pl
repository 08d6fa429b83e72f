/*  make fuzz: the robot link against the simulated controller under
    random faults.  After every command the controller must be where the
    command said, having executed it exactly once, whatever fault was
    armed: nothing lost, nothing done twice.

        swipl tests/fuzz/fuzz_links.pl [N]      (default 300 commands)
*/
:- use_module(library(random)).
:- use_module(library(lists)).
:- use_module('../../prolog/links/robot_link').
:- use_module('../../prolog/sim/sim_cell').

:- initialization(main, main).

limits([-13500-13500, -4500-13500, -13500-13500,
        -18000-18000, -9000-9000, -18000-18000]).

faults([none, none, none, drop_reply, corrupt_reply, noise_reply,
        partial_reply, alarm, alarm_now, stall(0.3), lose_request,
        corrupt_request]).

main(Argv) :-
    (   Argv = [A]
    ->  atom_number(A, N)
    ;   N = 300
    ),
    set_random(seed(42)),
    limits(L),
    sim_start([cell(none), limits(L), time_scale(0)], Sim),
    sim_robot_spec(Sim, Spec),
    robot_link_open(Spec, none, R, [quiet(0.05), move_timeout(0.2),
                                    reply_timeout(0.2), resync_timeout(0.5)]),
    call_cleanup(run_(Sim, R, N, 0, Bad),
                 ( robot_link_close(R), sim_stop(Sim) )),
    format("fuzz_links: ~d commands under random faults, ~d wrong~n",
           [N, Bad]),
    (   Bad =:= 0
    ->  halt(0)
    ;   halt(1)
    ).

run_(_, _, 0, Bad, Bad) :-
    !.
run_(Sim, R, N, Bad0, Bad) :-
    faults(Fs),
    random_member(F, Fs),
    (   F == none
    ->  true
    ;   sim_fault(Sim, F)
    ),
    random_command_(Cmd),
    sim_truth(Sim, T0),
    catch(( robot_request(R, Cmd, _), Result = ok ), E, Result = E),
    sim_truth(Sim, T),
    Done is T.executed - T0.executed,
    (   Result == ok,
        at_target_(Cmd, T),
        (   Done =:= 1
        ->  true
        ;   % a lost command that asked for where the arm already was
            % cannot be told from one whose reply was lost; both are
            % harmless, neither is sent again
            Done =:= 0,
            at_target_(Cmd, T0)
        )
    ->  Bad1 = Bad0
    ;   format("WRONG: ~p with fault ~p: ~p, executed ~d -> ~d~n",
               [Cmd, F, Result, T0.executed, T.executed]),
        Bad1 is Bad0 + 1
    ),
    N1 is N - 1,
    run_(Sim, R, N1, Bad1, Bad).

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
