/*  Start, query and stop the simulated cell from Prolog (tests, the
    launcher of `make run`).
*/
:- module(sim_cell,
          [ sim_start/2,              % +Options, -Sim
            sim_stop/1,               % +Sim
            sim_robot_spec/2,         % +Sim, -LinkSpec
            sim_robot_tcp_spec/2,     % +Sim, -LinkSpec
            sim_frames_dir/2,         % +Sim, -Dir
            sim_vision_spec/2,        % +Sim, -LinkSpec
            sim_truth/2,              % +Sim, -State
            sim_fault/2,              % +Sim, +Fault
            sim_log/2,                % +Sim, -Entries
            sim_reset/1,              % +Sim
            sim_control/3             % +Sim, +Request, -Answer
          ]).
:- use_module(library(error)).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(process)).
:- use_module(library(socket)).
:- use_module('../paths').

/** <module> The simulated cell as a child process

sim_start/2 runs prolog/sim/sim.pl in its own swipl process, waits until
it is ready and returns

    sim(Pid, ToChild, Info)

Info is the list the simulator announced (robot_pty(Path),
robot_tcp(Port), control(Port), frames(Dir), and with station(true)
vision_pty(Path) and vision_pid(Pid), the station's process id).  The child ends when
sim_stop/1 closes its standard input, and also when this process dies
(its standard input closes), so no simulator outlives its user.

Every predicate taking a Sim raises instantiation_error for an unbound
one and type_error(sim, S) for anything that sim_start/2 did not make.

The child runs in a session of its own (`detached(true)`, setsid), and
so does the vision station it starts (station(true)): a Ctrl-C at the
terminal of the process that started it (the REPL of `make run`) goes
to that process's foreground process group only, so it interrupts the
REPL's command and leaves the simulated cell running.
*/

%!  sim_start(+Options, -Sim) is det.
%
%   Start a simulator with Options (see prolog/sim/sim_config.pl).
%   Waits at most 30 seconds for it to be ready.
%
%   @error the error that stopped the simulator starting (e.g. a bad
%   option), or tskmstr(sim_failed(Why)) when it died without one
sim_start(Options, Sim) :-
    must_be(list, Options),
    absolute_file_name(tskmstr(sim/sim), File,
                       [file_type(prolog), access(read)]),
    format(string(Arg), "~q", [Options]),
    process_create(path(swipl), [File, '--', Arg],
                   [ stdin(pipe(ToChild)),
                     stdout(pipe(FromChild)),
                     process(Pid),
                     detached(true)
                   ]),
    catch(ready_(FromChild, Info), E,
          ( kill_(Pid),
            catch(close(ToChild), _, true),
            throw(E)
          )),
    Sim = sim(Pid, ToChild, Info).

ready_(FromChild, Info) :-
    call_cleanup(ready_term_(FromChild, Term),
                 close(FromChild, [force(true)])),
    (   Term = sim_ready(Info)
    ->  true
    ;   Term = sim_failed(Error)
    ->  throw(Error)
    ;   throw(error(tskmstr(sim_failed(Term)), _))
    ).

ready_term_(In, Term) :-
    wait_for_input([In], Ready, 30),
    (   Ready == []
    ->  Term = timeout
    ;   catch(read_term(In, Term, []), E, Term = E)
    ).

%!  sim_stop(+Sim) is det.
%
%   Stop the simulator and wait for it (killing it after 5 seconds).
%   @error type_error(sim, S) if Sim is not a simulator
sim_stop(Sim) :-
    must_be_sim_(Sim),
    Sim = sim(Pid, ToChild, _),
    catch(close(ToChild), _, close(ToChild, [force(true)])),
    wait_exit_(Pid, 50).

wait_exit_(Pid, N) :-
    process_wait(Pid, Status, [timeout(0)]),
    (   Status \== timeout
    ->  true
    ;   N =< 0
    ->  kill_(Pid)
    ;   sleep(0.1),
        N1 is N - 1,
        wait_exit_(Pid, N1)
    ).

kill_(Pid) :-
    catch(process_kill(Pid, kill), _, true),
    catch(process_wait(Pid, _), _, true).

%!  sim_robot_spec(+Sim, -Spec) is det.
%
%   The link spec of the controller's pty: `pty:/dev/pts/N`.
%   @error type_error(sim, S) if Sim is not a simulator
sim_robot_spec(Sim, Spec) :-
    must_be_sim_(Sim),
    Sim = sim(_, _, Info),
    memberchk(robot_pty(Path), Info),
    atom_concat('pty:', Path, Spec).

%!  sim_robot_tcp_spec(+Sim, -Spec) is semidet.
%
%   `tcp:localhost:Port` when the simulator serves TCP (tcp(Port)).
%   @error type_error(sim, S) if Sim is not a simulator
sim_robot_tcp_spec(Sim, Spec) :-
    must_be_sim_(Sim),
    Sim = sim(_, _, Info),
    memberchk(robot_tcp(Port), Info),
    format(atom(Spec), 'tcp:localhost:~w', [Port]).

%!  sim_frames_dir(+Sim, -Dir) is semidet.
%
%   The folder where camera N's current frame is camN.pgm.
%   @error type_error(sim, S) if Sim is not a simulator
sim_frames_dir(Sim, Dir) :-
    must_be_sim_(Sim),
    Sim = sim(_, _, Info),
    memberchk(frames(Dir), Info).

%!  sim_vision_spec(+Sim, -Spec) is semidet.
%
%   `pty:/dev/pts/N` of the vision station the simulator started
%   (station(true)).
%   @error type_error(sim, S) if Sim is not a simulator
sim_vision_spec(Sim, Spec) :-
    must_be_sim_(Sim),
    Sim = sim(_, _, Info),
    memberchk(vision_pty(Path), Info),
    atom_concat('pty:', Path, Spec).

%!  sim_truth(+Sim, -State) is det.
%
%   The simulator's true state, a dict:
%     joints (controller units), gripper (set point), held (a part
%     name or none), parts (list of part(Name, Type, xyzrpy(...)) in the
%     world frame, mm and degrees), requests (lines received), executed
%     (motions performed).
%   @error type_error(sim, S) if Sim is not a simulator
sim_truth(Sim, State) :-
    sim_control(Sim, truth, State).

%!  sim_fault(+Sim, +Fault) is det.
%
%   Arm a fault (doc/protocols.md): drop_reply, corrupt_reply,
%   noise_reply, partial_reply, alarm, stall(Seconds), lose_request,
%   corrupt_request, exit act on the next request; alarm_now and
%   disconnect at once.
%   @error type_error(sim, S) if Sim is not a simulator
sim_fault(Sim, Fault) :-
    must_be(ground, Fault),
    sim_control(Sim, fault(Fault), ok).

%!  sim_reset(+Sim) is det.
%
%   Back to the state the simulator started in: the arm at home, the
%   parts where the cell file puts them, no faults armed, counters and
%   log cleared (so tests can share one simulator).
%   @error type_error(sim, S) if Sim is not a simulator
sim_reset(Sim) :-
    sim_control(Sim, reset, ok).

%!  sim_log(+Sim, -Entries) is det.
%
%   The byte log, oldest first: host(Line), controller(Line),
%   dropped(Line).
%   @error type_error(sim, S) if Sim is not a simulator
sim_log(Sim, Entries) :-
    sim_control(Sim, log, Entries).

%!  sim_control(+Sim, +Request, -Answer) is det.
%
%   One request on the control side channel (doc/protocols.md).
%
%   @error domain_error(sim_control_request, Request) for an unknown
%   request, and whatever error the simulator met doing it
sim_control(Sim, Request, Answer) :-
    must_be_sim_(Sim),
    Sim = sim(_, _, Info),
    memberchk(control(Port), Info),
    setup_call_cleanup(
        tcp_connect(localhost:Port, Pair, []),
        ( format(Pair, "~q.~n", [Request]),
          flush_output(Pair),
          read_term(Pair, Answer0, [])
        ),
        close(Pair, [force(true)])),
    (   Answer0 = failed(Error)
    ->  throw(Error)
    ;   Answer = Answer0
    ).

must_be_sim_(Sim) :-
    (   compound(Sim),
        Sim = sim(_, _, _)
    ->  true
    ;   must_be(nonvar, Sim),
        type_error(sim, Sim)
    ).

:- multifile prolog:error_message//1.
prolog:error_message(tskmstr(sim_failed(Why))) -->
    [ 'The simulated cell did not start: ~p'-[Why] ].
