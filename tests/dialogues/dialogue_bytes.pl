/*  The controller bytes of a scripted dialogue: what the simulated
    controller received when the script ran as a session (but for the
    host's own MANIP and STATUS questions), and the recorded copy they
    are compared with (tests/dialogues/NAME.bytes, one line each).

    After a change that is meant to change what the controller gets,
    record again from the checkout root:

        swipl tests/dialogues/record_bytes.pl

    and commit the .bytes files with the change (git diff shows what
    changed on the wire).
*/
:- module(dialogue_bytes,
          [ dialogue_script/1,         % ?Script
            dialogue_sent/2,           % +Script, -Lines
            recorded_bytes/2,          % +Script, -Lines
            record_bytes/0
          ]).
:- use_module(library(lists)).
:- use_module(library(readutil)).
:- use_module(run_session).
:- use_module('../../prolog/sim/sim_cell').

%!  dialogue_script(?Script) is nondet.
%   The scripts whose bytes are recorded.
dialogue_script('tests/dialogues/executable.txt').
dialogue_script('tests/dialogues/teach.txt').

%!  dialogue_sent(+Script, -Lines) is det.
%   Lines (strings) the controller received while Script ran, in order,
%   on a cell of its own (the script is cut before `exit`).
dialogue_sent(Script, Lines) :-
    read_file_to_string(Script, Text0, []),
    (   sub_string(Text0, B, _, _, "exit\n")
    ->  sub_string(Text0, 0, B, _, Text)
    ;   Text = Text0
    ),
    setup_call_cleanup(
        shared_cell([], Cell),
        ( script_session(Cell, Text, _, _),
          Cell = cell(_, _, handles(Sim, _, _, _)),
          sim_log(Sim, Log) ),
        close_shared_cells),
    findall(L, ( member(host(L), Log),
                 \+ sub_string(L, 0, _, _, "MANIP"),
                 \+ sub_string(L, 0, _, _, "STATUS") ), Lines).

%!  recorded_bytes(+Script, -Lines) is det.
%   The recorded lines of Script (its .bytes file).
recorded_bytes(Script, Lines) :-
    bytes_file_(Script, File),
    read_file_to_string(File, Text, []),
    split_string(Text, "\n", "", Lines0),
    (   append(Lines, [""], Lines0)
    ->  true
    ;   Lines = Lines0
    ).

bytes_file_(Script, File) :-
    file_name_extension(Base, txt, Script),
    file_name_extension(Base, bytes, File).

%!  record_bytes is det.
%   Run every script and write its .bytes file.
record_bytes :-
    forall(dialogue_script(S),
           ( dialogue_sent(S, Lines),
             bytes_file_(S, F),
             setup_call_cleanup(open(F, write, Out),
                                forall(member(L, Lines),
                                       format(Out, "~s~n", [L])),
                                close(Out)),
             length(Lines, N),
             format("~w: ~d lines~n", [F, N]) )).
