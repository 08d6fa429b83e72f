/*  `tskmstr --templates`: sentences in, command templates out (issue 4).

        swipl prolog/tskmstr.pl --templates < sentences.txt

    The launcher prolog/tskmstr.pl calls templates_tool/5 with the cell's
    dictionary.
*/
:- module(templates_tool,
          [ templates_tool/5,          % +In, +Out, +Err, +Options, -Errors
            write_templates/2,         % +Out, +Templates
            message_text/2             % +Message, -String
          ]).
:- use_module(library(error)).
:- use_module(library(option)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(semantics).
:- use_module(input_guard).

/** <module> The templates tool

Reads one sentence per line; for each, writes its templates to Out one per
line, each a Prolog term written with writeq/1 and a full stop (so the
output can be read back with read/1), or writes the error to Err as
`Line N: <message>` and goes on.  Blank lines are skipped.  Each line
passes the session's input guard (prolog/language/input_guard.pl) first: a
line with a NUL or another control character, or too long, is refused
whole (read_line_to_string/2 used to end a line at a NUL).  Pronouns refer
back across lines, as in a session: the referents of one command are the
context of the next (a line that fails leaves the context as it was).
*/

%!  templates_tool(+In, +Out, +Err, +Options, -Errors) is det.
%
%   Process the lines of In; Errors is the number of lines that gave an
%   error.  Options: those of parse_command/3 (dictionary(D),
%   parser(P)).  An error in a line is reported and counted, never
%   raised.
%   @error type_error(list, Options); type_error(stream, S) for a
%          stream argument that is not a stream.
templates_tool(In, Out, Err, Options, Errors) :-
    must_be(list, Options),
    maplist(must_be(stream), [In, Out, Err]),
    lines_(In, Out, Err, Options, 1, [], 0, Errors).

lines_(In, Out, Err, Options, N, C0, E0, E) :-
    read_line_to_codes(In, Codes),
    (   Codes == end_of_file
    ->  E = E0
    ;   input_guard_check(Codes, Guarded),
        line_(Guarded, Codes, Out, Err, Options, N, C0, C, E0, E1),
        N1 is N+1,
        lines_(In, Out, Err, Options, N1, C, E1, E)
    ).

% line_(+Guarded, +Codes, +Out, +Err, +Options, +N, +C0, -C, +E0, -E)
line_(refused(Reason), Codes, _, Err, _, N, C, C, E0, E) :-
    input_guard_shown(Codes, Shown),
    message_text(tskmstr(input_refused(Reason, Shown)), Text),
    format(Err, "Line ~d: ~s~n", [N, Text]),
    E is E0+1.
line_(ok(Line), _, Out, Err, Options, N, C0, C, E0, E) :-
    (   split_string(Line, "", " \t\r", [""])
    ->  C = C0,
        E = E0
    ;   catch(command_templates(Options, Line, C0, Ts, C1), Ex, true),
        (   var(Ex)
        ->  write_templates(Out, Ts),
            C = C1,
            E = E0
        ;   message_text(Ex, Text),
            format(Err, "Line ~d: ~s~n", [N, Text]),
            C = C0,
            E is E0+1
        ),
        flush_output(Out)
    ).

%!  write_templates(+Out, +Templates) is det.
%
%   Write each template on its own line, writeq/1 and a full stop.
%   @error type_error(list, Templates).
write_templates(Out, Templates) :-
    must_be(list, Templates),
    forall(member(T, Templates),
           format(Out, "~q.~n", [T])).

%!  message_text(+Message, -String) is det.
%
%   The text of Message as print_message/2 would show it (one string,
%   lines joined by newlines), e.g. "Unknown word 'gripepr' at column 9;
%   did you mean 'gripper'?".
message_text(Message, Text) :-
    message_to_codes_(Message, Codes),
    string_codes(Text, Codes).

message_to_codes_(Message, Codes) :-
    (   catch(once(phrase(prolog:message(Message), Lines)), _, fail)
    ->  true
    ;   catch(once(phrase('$messages':translate_message(Message), Lines)),
              _, fail)
    ->  true
    ;   Lines = ['~q'-[Message]]
    ),
    with_output_to(codes(Codes0),
                   print_message_lines(current_output, '', Lines)),
    strip_nl_(Codes0, Codes).

strip_nl_(Codes0, Codes) :-
    (   append(Codes, [0'\n], Codes0)
    ->  true
    ;   Codes = Codes0
    ).
