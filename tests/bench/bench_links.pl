/*  make bench: the links.  Each figure beside its baseline or target.

    Baseline: the thesis's 9600 baud line, 10 bits a character: a MANIP
    cycle costs 23 ms on the wire alone with all-zero joints, 45 ms with
    figure 5.4's.  Target: the link layer and the simulator add well
    under a millisecond to that.
*/
:- use_module('../../prolog/links/robot_link').
:- use_module('../../prolog/sim/sim_cell').

:- initialization(main, main).

limits([-13500-13500, -4500-13500, -13500-13500,
        -18000-18000, -9000-9000, -18000-18000]).

main :-
    limits(L),
    get_time(T0),
    sim_start([cell(none), limits(L), time_scale(0), tcp(0)], Sim),
    get_time(T1),
    Start is T1 - T0,
    format("sim_start (controller only): ~3f s (target < 2 s)~n", [Start]),
    sim_robot_spec(Sim, Pty),
    sim_robot_tcp_spec(Sim, Tcp),
    round_trips(Pty, manip, 500, Ms1),
    wire_ms(`MANIP\r\n`, `0 0 0 0 0 0 0\r\n`, Wire1),
    format("MANIP round trip, pty:  ~3f ms (9600 baud wire alone: ~1f ms)~n",
           [Ms1, Wire1]),
    round_trips(Tcp, manip, 500, Ms2),
    format("MANIP round trip, tcp:  ~3f ms (9600 baud wire alone: ~1f ms)~n",
           [Ms2, Wire1]),
    round_trips(Pty, moveto([100, 200, 300, 0, 0, 0], 10), 500, Ms3),
    wire_ms(`MOVETO 100 200 300 0 0 0 10\r\n`, `OK\r\n`, Wire3),
    format("MOVETO round trip, pty (no motion time): ~3f ms \c
            (9600 baud wire alone: ~1f ms)~n", [Ms3, Wire3]),
    sim_stop(Sim),
    sim_start([cell(none), limits(L), time_scale(0), wire_speed(true)],
              Slow),
    sim_robot_spec(Slow, SlowPty),
    round_trips(SlowPty, manip, 20, Ms4),
    format("MANIP round trip, simulator at wire speed: ~1f ms \c
            (reply alone at 9600 baud: ~1f ms)~n",
           [Ms4, 15 * 10 / 9.6]),
    sim_stop(Slow).

round_trips(Spec, Request, N, Ms) :-
    robot_link_open(Spec, none, R, []),
    get_time(T0),
    forall(between(1, N, _), robot_request(R, Request, _)),
    get_time(T1),
    robot_link_close(R),
    Ms is (T1 - T0) * 1000 / N.

wire_ms(Out, In, Ms) :-
    length(Out, A),
    length(In, B),
    Ms is (A + B) * 10 / 9.6.
