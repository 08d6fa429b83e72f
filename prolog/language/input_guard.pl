/*  The input guard (issue 17): every line the session reads passes here
    once, before anything looks at it.

    A line holding a control character (NUL, ^A ... ^_, DEL, or a C1
    control U+0080-U+009F; a tab is a blank, a CR at the end of a CRLF
    line is dropped) is refused whole: with read_line_to_string/2 a NUL
    used to end the line, so `open the gripper` NUL ` 10 units.` ran as
    `open the gripper` (OPEN 100).  A line longer than
    input_guard_max_line/1 characters, or with a word longer than
    input_guard_max_word/1, is refused too, at once, before the parser
    sees it.  What is shown of a refused line is escaped and cut short:
    raw control bytes and escape sequences never reach the terminal.
*/
:- module(input_guard,
          [ input_guard_check/2,       % +Codes, -Result
            input_guard_shown/2,       % +Codes, -Shown
            input_guard_text/2,        % +Text, -Shown
            input_guard_escape/2,      % +Code, -Text
            input_guard_max_line/1,    % -Chars
            input_guard_max_word/1     % -Chars
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).

%!  input_guard_max_line(-Chars) is det.
%!  input_guard_max_word(-Chars) is det.
%
%   The longest line (2,000 characters: about 40 conjoined commands)
%   and the longest word (256 characters: a file name) accepted.

input_guard_max_line(2000).
input_guard_max_word(256).

%!  input_guard_check(+Codes, -Result) is det.
%
%   Result is ok(Line), Line a string (a final CR dropped, tabs as
%   blanks), or refused(Reason) with Reason one of
%   control(Code, Column), too_long(Length, Max),
%   word_too_long(Length, Max, Column); columns count from 0.

input_guard_check(Codes0, Result) :-
    must_be(codes, Codes0),
    (   append(Codes1, [0'\r], Codes0)
    ->  true
    ;   Codes1 = Codes0
    ),
    length(Codes1, Len),
    input_guard_max_line(MaxL),
    input_guard_max_word(MaxW),
    (   Len > MaxL
    ->  Result = refused(too_long(Len, MaxL))
    ;   scan_(Codes1, 0, 0, 0, MaxW, Bad)
    ->  Result = refused(Bad)
    ;   maplist(tab_blank_, Codes1, Codes),
        string_codes(Line, Codes),
        Result = ok(Line)
    ).

% scan_(+Codes, +Col, +WordStart, +WordLen, +MaxW, -Bad) succeeds with
% the first fault, fails when there is none.
scan_([], _, Start, WL, MaxW, word_too_long(WL, MaxW, Start)) :-
    WL > MaxW.
scan_([C|Cs], Col, Start, WL, MaxW, Bad) :-
    (   control_(C)
    ->  Bad = control(C, Col)
    ;   Col1 is Col + 1,
        (   blank_(C)
        ->  (   WL > MaxW
            ->  Bad = word_too_long(WL, MaxW, Start)
            ;   scan_(Cs, Col1, Col1, 0, MaxW, Bad)
            )
        ;   WL1 is WL + 1,
            scan_(Cs, Col1, Start, WL1, MaxW, Bad)
        )
    ).

control_(C) :- C < 32, C =\= 0'\t.
control_(127).
control_(C) :- C >= 0x80, C =< 0x9f.

blank_(0' ).
blank_(0'\t).

tab_blank_(0'\t, 0' ) :- !.
tab_blank_(C, C).

%!  input_guard_escape(+Code, -Text) is det.
%
%   How a character of a refused line is shown: NUL as `\x00`, the other
%   C0 controls in caret notation (`^A`, ESC as `^[`), DEL as `^?`, C1
%   controls as `\x9b`; anything else as itself.

input_guard_escape(0, "\\x00") :- !.
input_guard_escape(C, T) :-
    C < 32,
    C =\= 0'\t,
    !,
    C1 is C + 64,
    format(string(T), "^~c", [C1]).
input_guard_escape(127, "^?") :- !.
input_guard_escape(C, T) :-
    C >= 0x80, C =< 0x9f,
    !,
    format(string(T), "\\x~|~`0t~16r~2+", [C]).
input_guard_escape(C, T) :-
    string_codes(T, [C]).

%!  input_guard_shown(+Codes, -Shown) is det.
%
%   What may be shown of a line: each character escaped, cut after 60
%   characters with `... (N characters)`.

input_guard_shown(Codes, Shown) :-
    length(Codes, Len),
    (   Len > 60
    ->  length(Head, 60),
        append(Head, _, Codes),
        escaped_(Head, H),
        format(string(Shown), "~s... (~D characters)", [H, Len])
    ;   escaped_(Codes, Shown)
    ).

%!  input_guard_text(+Text, -Shown) is det.
%
%   Text (a file's contents, for `list FILE`) as it may be shown on the
%   terminal: its lines and tabs kept (a CR before a line end dropped),
%   every other control character escaped as input_guard_escape/2 does,
%   so that no raw control byte or escape sequence reaches the terminal.

input_guard_text(Text, Shown) :-
    must_be(text, Text),
    string_codes(Text, Codes),
    text_escape_(Codes, Parts),
    atomics_to_string(Parts, Shown).

text_escape_([], []).
text_escape_([0'\r, 0'\n|Cs], ["\n"|Ts]) :-
    !,
    text_escape_(Cs, Ts).
text_escape_([C|Cs], [T|Ts]) :-
    (   memberchk(C, [0'\n, 0'\t])
    ->  string_codes(T, [C])
    ;   input_guard_escape(C, T)
    ),
    text_escape_(Cs, Ts).

escaped_(Codes, S) :-
    foldl_escape_(Codes, Parts),
    atomics_to_string(Parts, S).

foldl_escape_([], []).
foldl_escape_([C|Cs], [T|Ts]) :-
    input_guard_escape(C, T),
    foldl_escape_(Cs, Ts).

:- multifile prolog:message//1.

prolog:message(tskmstr(input_refused(Reason, Shown))) -->
    [ 'Line refused, nothing was run: ' ],
    reason_(Reason),
    [ ': "~s"'-[Shown] ].

reason_(control(C, Col)) -->
    { input_guard_escape(C, T) },
    [ 'a control character ~s at column ~d'-[T, Col] ].
reason_(too_long(Len, Max)) -->
    [ '~D characters, more than the ~D a line may have (type one \c
       command at a time)'-[Len, Max] ].
reason_(word_too_long(Len, Max, Col)) -->
    [ 'a word of ~D characters at column ~d, more than the ~D a word \c
       may have'-[Len, Col, Max] ].
