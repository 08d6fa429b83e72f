/*  Byte equality of two wordings in tests: each command's device lines
    (- <move command> MOVETO ..., <open gripper ...>) in one session on
    the shared simulated cell, every command from the same joint
    position.
*/
:- module(same_bytes,
          [ sent_per_command/2,        % +Lines, -PerCommand
            same_bytes/2,              % +Canonical, +Operator
            reset_line/1,              % -Line
            script_commands/2,         % +OutLines, -Commands
            session_sent/4,            % +Lines, -Sent, -Out, -Session
            session_sent/5             % +Options, +Lines, -Sent, -Out,
                                       % -Session
          ]).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(run_session).

%!  reset_line(-Line) is det.
%
%   The command that puts the arm where every compared command starts.

reset_line("move the robot to position(0,0,-9000,0,-9000,0,0).").

%!  sent_per_command(+Lines, -PerCommand) is det.
%
%   The device lines each command of Lines sent, one list per command,
%   each command run from the reset position.

sent_per_command(Lines, PerCommand) :-
    reset_line(R),
    foldl(script_line_(R), Lines, "", Script),
    shared_cell([vision(none)], Cell),
    script_session(Cell, Script, Out, _),
    split_string(Out, "\n", "", Lines0),
    script_commands(Lines0, Cmds),
    exclude(reset_command_, Cmds, Ops),
    pairs_values(Ops, PerCommand).

script_line_(R, L, S0, S) :-
    format(string(S), "~s~s~n~s~n", [S0, R, L]).

reset_command_(C-_) :-
    sub_string(C, _, _, _, "position(").

%!  session_sent(+Lines, -Sent, -Out, -Session) is det.
%
%   Lines run in one session of their own (from the cell's first state,
%   the arm at the reset position, put there by a session before it):
%   Sent the device lines of all of them in order, Out the whole output,
%   Session the session afterwards (its world model).

session_sent(Lines, Sent, Out, Session) :-
    session_sent([vision(none)], Lines, Sent, Out, Session).

%!  session_sent(+Options, +Lines, -Sent, -Out, -Session) is det.
%
%   As session_sent/4 on the shared cell opened with Options.

session_sent(Options, Lines, Sent, Out, Session) :-
    reset_line(R),
    shared_cell(Options, Cell),
    format(string(Reset), "~s~n", [R]),
    script_session(Cell, Reset, _, _),
    atomic_list_concat(Lines, '\n', S0),
    atom_concat(S0, '\n', Script),
    script_session(Cell, Script, Out, Session),
    split_string(Out, "\n", "", OutLines),
    script_commands(OutLines, Cmds),
    pairs_values(Cmds, IOs),
    append(IOs, Sent).

%!  same_bytes(+Canonical, +Operator) is det.
%
%   Operator's wording sends exactly Canonical's device lines (a plunit
%   assertion), and Canonical sends some.

same_bytes(Canonical, Operator) :-
    sent_per_command([Canonical, Operator], [A, B]),
    assertion(A \== []),
    assertion(A == B).

%!  script_commands(+OutLines, -Commands) is det.
%
%   Command-IOLines for each line of a session's output echoed after the
%   prompt "> ", IOLines its device lines.

script_commands([], []).
script_commands([L|Ls], Cmds) :-
    (   sub_string(L, 0, 2, _, "> ")
    ->  device_lines_(Ls, IO, Rest),
        Cmds = [L-IO|Cmds1],
        script_commands(Rest, Cmds1)
    ;   script_commands(Ls, Cmds)
    ).

device_lines_([], [], []).
device_lines_([L|Ls], IO, Rest) :-
    (   sub_string(L, 0, 2, _, "> ")
    ->  IO = [],
        Rest = [L|Ls]
    ;   split_string(L, "", " ", [T]),
        sub_string(T, 0, _, _, "- <")
    ->  IO = [T|IO1],
        device_lines_(Ls, IO1, Rest)
    ;   device_lines_(Ls, IO, Rest)
    ).
