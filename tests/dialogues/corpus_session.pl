/*  The operator corpora end to end (issue 13): each corpus line through
    a real session on the simulated cell (controller and vision
    station), what the session printed for it, and the device lines it
    sent.  A line before the first `# dialogue:` block is a session of
    its own; a block is one session, its lines in order (an answer such
    as `y` is read by the question before it and printed there).  Every
    session starts from the cell's first state, the simulator reset
    (its parts where the cell file puts them) and the arm put at the
    reset position (same_bytes.pl) by a session before it, so what a
    line does does not depend on the lines before its block.  What a
    session taught is in the corpus's journal (prolog/tasks/journal.pl)
    when it ends, never saved: each later session recovers it
    (recover(yes)), as an operator's next session would, so a block can
    use a task an earlier block taught (the teach-nested-assemble block
    uses the insert of teach-insert).
*/
:- module(corpus_session,
          [ corpus_units/2,            % +File, -Units
            corpus_printed/2,          % +File, -Printed
            unit_printed/2,            % +Unit, -Printed
            printed_sent/2,            % +Text, -DeviceLines
            line_status/2,             % +Text, -Status
            close_corpus_scratch/0
          ]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(filesex)).

:- dynamic scratch_/1.
:- use_module(run_session).
:- use_module(same_bytes, [reset_line/1]).
:- use_module('../../prolog/sim/sim_cell', [sim_reset/1]).
:- use_module('../../prolog/tasks/journal', [journal_open/2,
                                             journal_close/1]).

%!  corpus_units(+File, -Units) is det.
%
%   The corpus File (SENTENCE<TAB>KIND<TAB>MEANING lines, `#` lines
%   starting a dialogue block) as units, each `unit(Lines)`, Lines a
%   list of N-Sentence (N the line number in File).

corpus_units(File, Units) :-
    read_file_to_string(File, Text, []),
    split_string(Text, "\n", "\r", Lines0),
    foldl(unit_line_, Lines0, s(1, standalone, [], []), s(_, _, Cur, Us0)),
    close_block_(Cur, Us0, Us),
    reverse(Us, Units).

unit_line_(Line, s(N, B0, Cur0, Us0), s(N1, B, Cur, Us)) :-
    N1 is N+1,
    (   Line == ""
    ->  B = B0, Cur = Cur0, Us = Us0
    ;   sub_string(Line, 0, _, _, "#")
    ->  B = dialogue,
        close_block_(Cur0, Us0, Us),
        Cur = []
    ;   split_string(Line, "\t", "", [S, _|More])
    ->  B = B0,
        (   B0 == standalone
        ->  Cur = [],
            (   More = [Meaning|_]
            ->  context_lines_(Meaning, N, Ctx)
            ;   Ctx = []
            ),
            append(Ctx, [N-S], ULs),
            Us = [unit(ULs)|Us0]
        ;   Cur = [N-S|Cur0],
            Us = Us0
        )
    ;   B = B0, Cur = Cur0, Us = Us0
    ).

% context_lines_(+Meaning, +N, -Lines): a standalone line whose meaning
% opens with the context it assumes runs after that context, so that it
% is judged as its writer meant: '(After "S1" ... "S2")' and '(Right
% after "S")' run each quoted command of two words or more first;
% '(Holding X)', '(While holding X)' and '(Just after picking up X)'
% run "pick up X" first (X one word, or the and one word, and nothing
% more: '(Holding bolt2 standing in a slot)' is no context run).  Lines are
% ctx(N)-S: their print is not judged.
context_lines_(Meaning, N, Lines) :-
    (   sub_string(Meaning, 0, 1, _, "("),
        once(sub_string(Meaning, B, 1, _, ")")),
        L is B - 1,
        sub_string(Meaning, 1, L, _, P)
    ->  context_commands_(P, Ss),
        findall(ctx(N)-S, member(S, Ss), Lines)
    ;   Lines = []
    ).

context_commands_(P, Ss) :-
    split_string(P, " ", "", Ws0),
    exclude(==(""), Ws0, Ws),
    (   ( Ws = [A|_] ; Ws = [_, A|_] ),
        memberchk(A, ["After", "after"]),
        \+ ( Ws = [_, "after", "picking"|_] )
    ->  split_string(P, "\"", "", Parts),
        quoted_(Parts, Ss)
    ;   ( Ws = ["Holding"|Rest]
        ; Ws = ["While", "holding"|Rest]
        ; Ws = ["Just", "after", "picking", "up"|Rest]
        ),
        ( Rest = ["the", _] ; Rest = [_] )
    ->  atomic_list_concat(["pick up"|Rest], ' ', S0),
        atom_string(S0, S),
        Ss = [S]
    ;   Ss = []
    ).

% The odd parts of a text split at its double quotes, of two words or
% more.
quoted_([_, Q|Parts], Ss) :-
    !,
    (   sub_string(Q, _, _, _, " ")
    ->  Ss = [Q|Ss1]
    ;   Ss = Ss1
    ),
    quoted_(Parts, Ss1).
quoted_(_, []).

close_block_([], Us, Us) :- !.
close_block_(Cur, Us, [unit(Ls)|Us]) :-
    reverse(Cur, Ls).

%!  corpus_printed(+File, -Printed) is det.
%
%   Printed is a list of N-Text, for every line N of the corpus File,
%   Text what the session printed for it (`answer` for a line read as
%   the answer to a question of the line before it).

corpus_printed(File, Printed) :-
    corpus_units(File, Units),
    scratch_dir_(Dir),
    file_base_name(File, Base),
    file_name_extension(Name, _, Base),
    atom_concat('journal-', Name, JName),
    directory_file_path(Dir, JName, JDir),
    maplist(unit_printed_(journal(JDir)), Units, Ps),
    append(Ps, Printed).

%!  unit_printed(+Unit, -Printed) is det.
%
%   Run Unit as one session from the reset position; Printed as for
%   corpus_printed/2.

unit_printed(Unit, Printed) :-
    unit_printed_(none, Unit, Printed).

% unit_printed_(+Journal, +Unit, -Printed): journal(JDir), the sessions'
% journal folder (each session recovers what the earlier ones taught),
% or none.
unit_printed_(Journal, unit(Lines), Printed) :-
    reset_line(R),
    pairs_values(Lines, Ss),
    atomic_list_concat(Ss, '\n', Script0),
    atom_concat(Script0, '\n', Script),
    shared_cell([], Cell),
    % the simulated parts back where the cell file puts them, then the
    % arm's reset in a session of its own (not the unit's last command)
    Cell = cell(_, _, handles(Sim, _, _, _)),
    sim_reset(Sim),
    format(string(Reset), "~s~n", [R]),
    script_session(Cell, Reset, _, _),
    % in a folder of its own: `save mytasks.pl` writes there
    scratch_dir_(Dir),
    setup_call_cleanup(( working_directory(Old, Dir),
                         unit_journal_(Journal, J, Options) ),
                       script_session(Cell, Script, Options, Out, _),
                       ( (   J == none
                         ->  true
                         ;   journal_close(J)
                         ),
                         working_directory(_, Old) )),
    split_string(Out, "\n", "", OutLines),
    segments_(Lines, OutLines, Printed0),
    exclude([ctx(_)-_]>>true, Printed0, Printed).

% segments_(+Lines, +OutLines, -Printed): each corpus line's segment is
% the output from its echo ("> S" or a teach prompt "? S") to the next
% line's echo; a line with no echo was read as an answer.
scratch_dir_(Dir) :-
    (   scratch_(Dir0)
    ->  Dir = Dir0
    ;   tmp_file(corpus, Dir),
        make_directory(Dir),
        assertz(scratch_(Dir))
    ).

unit_journal_(none, none, []).
unit_journal_(journal(JDir), J, [journal(J), recover(yes)]) :-
    journal_open(JDir, J).

%!  close_corpus_scratch is det.
%
%   Remove the folder the sessions ran in (and what they saved there).

close_corpus_scratch :-
    forall(retract(scratch_(Dir)),
           catch(delete_directory_and_contents(Dir), _, true)).

segments_([], _, []).
segments_([N-S|Ls], Out, [N-P|Ps]) :-
    (   echo_rest_(Out, S, Rest)
    ->  next_echo_(Ls, Rest, Seg, Out1),
        atomic_list_concat(Seg, '\n', P0),
        atom_string(P0, P)
    ;   P = answer,
        Out1 = Out
    ),
    segments_(Ls, Out1, Ps).

echo_rest_([L|Ls], S, [L|Ls]) :-
    echo_(L, S),
    !.
echo_rest_([_|Ls], S, Rest) :-
    echo_rest_(Ls, S, Rest).

% The echo of a command ("> S"), of the command being taught ("? S")
% or of a teach step ("teach 0> S").
echo_(L, S) :-
    string_concat(Prompt, S, L),
    (   memberchk(Prompt, ["> ", "? "])
    ->  true
    ;   sub_string(Prompt, 0, _, _, "teach "),
        sub_string(Prompt, _, 2, 0, "> ")
    ),
    !.

% The segment of the line whose echo heads Out: up to the echo of the
% first later line that has one.
next_echo_(Ls, [Echo|Out], [Echo|Seg], Rest) :-
    (   member(_-S, Ls),
        append(Seg, [L|Rest0], Out),
        echo_(L, S)
    ->  Rest = [L|Rest0]
    ;   trailing_(Out, Seg),
        Rest = []
    ).

trailing_(Out, Seg) :-
    reverse(Out, R0),
    drop_blank_(R0, R),
    reverse(R, Seg).

drop_blank_([L|Ls], R) :-
    split_string(L, "", " ", [""]),
    !,
    drop_blank_(Ls, R).
drop_blank_(Ls, Ls).

%!  printed_sent(+Text, -DeviceLines) is det.
%
%   The device lines (`- <move command> MOVETO ...`) in a printed
%   segment, without their indentation.

printed_sent(answer, []) :- !.
printed_sent(Text, Sent) :-
    split_string(Text, "\n", "", Ls),
    foldl(device_line_, Ls, [], Sent0),
    reverse(Sent0, Sent).

device_line_(L, S0, S) :-
    split_string(L, "", " ", [T]),
    (   sub_string(T, 0, _, _, "- <")
    ->  S = [T|S0]
    ;   S = S0
    ).

%!  line_status(+Text, -Status) is det.
%
%   How the session ended a printed segment: ok, failed, not_done,
%   keyword (a keyword's note, no status line), answer (the line was
%   an answer) or none.

line_status(answer, answer) :- !.
line_status(Text, Status) :-
    split_string(Text, "\n", "", Ls),
    (   findall(S, ( member(L, Ls), status_line_(L, S) ), Ss),
        last(Ss, Status0)
    ->  Status = Status0
    ;   Ls = [_, L2|_], sub_string(L2, 0, _, _, "    * "),
        \+ sub_string(L2, _, _, _, "Imperative Command")
    ->  Status = keyword
    ;   Status = none
    ).

status_line_("Ok", ok).
status_line_("Failed", failed).
status_line_("Not done", not_done).
