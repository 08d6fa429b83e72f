/*  Wording and units of what the user reads: the stages report in
    millimetres and degrees; the find report (the REPL's, and the
    answer to `where is X?`) is in inches and degrees (thesis 5.6.2,
    figure 5.10).
*/
:- module(wording,
          [ find_report/3,             % +Words, +HT, -Lines
            mm_inches/2,               % +Mm, -Inches
            capitalised/2              % +Words, -Capitalised
          ]).
:- use_module(library(apply)).
:- use_module('../kinematics').

%!  mm_inches(+Mm, -Inches) is det.

mm_inches(Mm, In) :-
    In is Mm / 25.4.

%!  find_report(+Words, +HT, -Lines) is det.
%
%   The report of figure 5.10 for the frame named Words at HT (world
%   coordinates, mm): position in inches, orientation in degrees.

find_report(Words, HT, [L1, L2, L3]) :-
    ht_xyzrpy(HT, xyzrpy(X, Y, Z, R, P, W)),
    maplist(mm_inches, [X, Y, Z], [Xi, Yi, Zi]),
    maplist(clean_zero_, [Xi, Yi, Zi, R, P, W], [Xc, Yc, Zc, Rc, Pc, Wc]),
    capitalised(Words, Cap),
    format(string(L1), "~s is at :", [Cap]),
    format(string(L2), "X = ~2fin Y = ~2fin Z = ~2fin", [Xc, Yc, Zc]),
    format(string(L3), "Roll = ~2f\u00B0 Pitch = ~2f\u00B0 Yaw = ~2f\u00B0",
           [Rc, Pc, Wc]).

% -0.00 reads oddly in a report.
clean_zero_(V, C) :-
    (   abs(V) < 0.005
    ->  C = 0.0
    ;   C = V
    ).

%!  capitalised(+Words, -Capitalised) is det.
%
%   Words (a string) with its first letter in upper case.

capitalised(Words, Cap) :-
    (   sub_string(Words, 0, 1, After, First)
    ->  string_upper(First, Up),
        sub_string(Words, 1, After, 0, Rest),
        string_concat(Up, Rest, Cap)
    ;   Cap = Words
    ).
