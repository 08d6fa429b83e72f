/*  A small command-line driver for the simulated cell (`make sim`).

        swipl prolog/sim/sim_driver.pl [-- --time-scale=1 --wire-speed]

    starts the simulated controller, scene and vision station, connects
    the robot and vision links to them and reads commands from standard
    input, one per line:

        MOVETO j1 .. j6 g | MANIP | OPEN n | CLOSE n
                              a controller request (doc/protocols.md),
                              sent through robot_link (limits in units
                              are the controller's to check)
        picture C E           ask the vision station for a picture of
                              camera C with exposure E ms
        truth                 the simulator's true state
        fault F               arm a fault (drop_reply, corrupt_reply,
                              noise_reply, partial_reply, alarm,
                              alarm_now, stall(S), lose_request, exit)
        events                what the link noticed (alarms, resyncs)
        quit                  stop (end of input does the same)

    Every line sent and received is echoed (`> `, `< `).  Stopping the
    driver stops the simulator.  It stands in for the REPL until
    prolog/tskmstr.pl connects to the simulated cell itself.
*/
:- module(sim_driver, []).
:- use_module(library(main)).
:- use_module(library(readutil)).
:- use_module(library(option)).
:- use_module(library(filesex)).
:- use_module('../links/robot_link').
:- use_module('../links/vision_link').
:- use_module('../links/excalibur_protocol').
:- use_module(sim_cell).

:- initialization(main, main).

main(Argv) :-
    argv_options(Argv, _, Options0),
    driver_sim_options_(Options0, SimOptions),
    option(frames(Dir), SimOptions),
    setup_call_cleanup(
        sim_start(SimOptions, Sim),
        run_(Sim),
        ( sim_stop(Sim),
          catch(delete_directory_and_contents(Dir), _, true) )).

driver_sim_options_(Options, SimOptions) :-
    (   option(time_scale(TS), Options)
    ->  true
    ;   TS = 1
    ),
    (   option(wire_speed(true), Options)
    ->  Wire = true
    ;   Wire = false
    ),
    tmp_file(tskmstr_frames, Dir),
    SimOptions = [time_scale(TS), wire_speed(Wire), frames(Dir),
                  station(true)].

run_(Sim) :-
    sim_robot_spec(Sim, Spec),
    sim_vision_spec(Sim, VSpec),
    sim_frames_dir(Sim, Dir),
    format("Simulated cell: controller on ~w, vision station on ~w, \c
            camera frames in ~w~n", [Spec, VSpec, Dir]),
    robot_link_open(Spec, none, R,
                    [transcript(user_output), move_timeout(5)]),
    vision_link_open(VSpec, V, [transcript(user_output)]),
    format("Type a controller command (MANIP, MOVETO ..., OPEN n, \c
            CLOSE n, STOP, STATUS ms, SPEED p), picture C E, truth, \c
            fault F, events or quit.~n"),
    call_cleanup(loop_(Sim, R-V),
                 ( vision_link_close(V), robot_link_close(R) )).

loop_(Sim, R) :-
    prompt1('cell> '),
    read_line_to_string(user_input, Line0),
    (   Line0 == end_of_file
    ->  true
    ;   normalize_space(string(Line), Line0),
        (   Line == "quit"
        ->  true
        ;   catch(command_(Line, Sim, R), E, print_message(error, E)),
            loop_(Sim, R)
        )
    ).

command_("", _, _) :-
    !.
command_("truth", Sim, _) :-
    !,
    sim_truth(Sim, T),
    print_term(T, []),
    nl.
command_("events", _, R-_) :-
    !,
    robot_events(R, Es),
    forall(member(E, Es), format("  ~p~n", [E])).
command_(Line, Sim, _) :-
    string_concat("fault ", FaultText, Line),
    !,
    term_string(Fault, FaultText),
    sim_fault(Sim, Fault),
    format("  armed ~p~n", [Fault]).
command_(Line, _, _-V) :-
    split_string(Line, " ", "", ["picture", CS, ES]),
    number_string(C, CS),
    number_string(E, ES),
    !,
    vision_picture(V, C, E, Objects),
    forall(member(O, Objects), format("  ~p~n", [O])).
command_(Line, _, R-_) :-
    (   request_line(Request, Line)
    ->  robot_request(R, Request, _)
    ;   format("  not a controller command: ~s~n", [Line])
    ).
