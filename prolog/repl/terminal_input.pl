/*  Reading a line at a terminal (issue 17): the prompt through prompt/2
    (editline shows it), Ctrl-C while the line is read, and the history.

    While a terminal line is read, SIGINT runs the handler below at once
    (editline has already thrown away what was typed), but an exception
    thrown there would only be raised after the next line has been read,
    which would then be lost; so the handler only acts on the terminal
    and leaves a mark:

    - at the command prompt: the prompt is drawn again on a fresh line,
      and the line typed next is the next command;
    - at a question (y/n, a file name): the question is cancelled: the
      handler says so, and the line read ends with `interrupted` (the
      dialogue stops the command); whatever was typed before the Enter
      that ends it is not taken as an answer.

    Only command lines go into editline's history; answers to questions
    never do.
*/
:- module(terminal_input,
          [ terminal_read_line/5,      % +In, +Out, +Prompt, +Kind, -Line
            terminal_cancelled_line/1  % -Text
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module('../language/input_guard').

%!  terminal_read_line(+In, +Out, +Prompt, +Kind, -Line) is det.
%
%   Show Prompt and read a line of In.  Kind is `command` or `question`.
%   Line is the codes of the line, `end_of_file`, or (a question after
%   Ctrl-C) `interrupted`.  A command line that is not blank (and that
%   the input guard accepts) is added to the editline history.

terminal_read_line(In, Out, Prompt, Kind, Line) :-
    must_be(oneof([command, question]), Kind),
    flush_output(Out),
    atom_string(PromptAtom, Prompt),        % prompt/2 takes an atom only
    prompt(Old, PromptAtom),
    on_signal(int, OldInt, OldInt),
    nb_setval(terminal_input_read, read(Out, PromptAtom, Kind)),
    nb_setval(terminal_input_sigint, false),
    setup_call_cleanup(
        on_signal(int, _, terminal_input:sigint_),
        ( read_codes_(In, Line0),
          signals_seen_
        ),
        ( on_signal(int, _, OldInt),
          prompt(_, Old)
        )),
    nb_getval(terminal_input_sigint, Hit),
    (   Line0 == end_of_file
    ->  Line = end_of_file,
        nl(Out)
    ;   Hit == true,
        Kind == question
    ->  Line = interrupted
    ;   Line = Line0,
        (   Kind == command
        ->  add_history_(In, Line0)
        ;   true
        )
    ).

% A SIGINT that editline passed on only when the line was done is handled
% at this call, while sigint_/1 is still the handler (after the cleanup
% the launcher's handler would throw into the next command).
signals_seen_.

% After an interrupt inside a read the stream may keep an error flag and
% the next read fails once without consuming anything.
read_codes_(In, Line) :-
    (   read_line_to_codes(In, Line0)
    ->  Line = Line0
    ;   read_line_to_codes(In, Line)
    ).

sigint_(_Signal) :-
    nb_setval(terminal_input_sigint, true),
    (   catch(nb_getval(terminal_input_read, read(Out, Prompt, Kind)), _, fail)
    ->  (   Kind == command
        ->  format(Out, "~w", [Prompt])
        ;   terminal_cancelled_line(Text),
            format(Out, "~s~n", [Text])
        ),
        flush_output(Out)
    ;   true
    ).

%!  terminal_cancelled_line(-Text) is det.
%
%   The line written when Ctrl-C cancels a question (without its
%   newline).

terminal_cancelled_line("    * question cancelled: the command is stopped \c
                         (press Enter)").

% A line the input guard refuses is not kept either.
add_history_(In, Codes) :-
    (   Codes \== [],
        \+ blank_(Codes),
        input_guard_check(Codes, ok(_)),
        current_predicate(editline:el_wrapped/1),
        editline:el_wrapped(In)
    ->  string_codes(S0, Codes),
        normalize_space(string(S), S0),
        editline:el_add_history(In, S)
    ;   true
    ).

blank_(Codes) :-
    forall(member(C, Codes), code_type(C, space)).
