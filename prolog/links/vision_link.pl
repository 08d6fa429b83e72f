/*  The host side of the VISYS remote mode (thesis 4.2.2).

    '0' -> "Ok"; '1' then "Camera Exposure" -> the number of objects, one
    line per object, "Ok"; '-1' -> "Ok" and the station leaves remote
    mode.  The bytes are in doc/protocols.md; the station is
    `visys station` (vision/), over the same link layer.
*/
:- module(vision_link,
          [ vision_link_open/3,       % +Spec, -V, +Options
            vision_link_close/1,      % +V
            vision_reconnect/1,       % +V
            vision_acknowledge/1,     % +V
            vision_picture/4,         % +V, +Camera, +ExposureMs, -Objects
            vision_picture/5,         % +V, +Camera, +ExposureMs, -Objects,
                                      % +Options
            vision_disengage/1,       % +V
            vision_events/2,          % +V, -Events
            vision_object_line/2      % ?Object, ?Line
          ]).
:- use_module(library(error)).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(dcg/basics), [digits//1]).
:- use_module(link).
:- use_module(link_box).

/** <module> Vision station link, host side

A vision link is the term

    vision_link(Spec, Options, box(Link, Events, Port))

box/3 is the mutable box of link_box.pl (the link, replaced by
vision_reconnect/1, the events not yet collected, and the event port of
the picture in progress, tasks/port.pl, `none` between pictures).  A
picture asked with the option port(Port) (vision_picture/5) reports
each event to Port as
`vision_event(Spec, Event)` as it happens; without a port nothing is
printed and the events are kept for vision_events/2.

Options (besides those of link_open/3):

  - ack_timeout(+S): deadline of an `Ok` (default 5)
  - picture_timeout(+S): deadline of each line of a picture reply
    (default 60; VISYS took about 5 s a blob, 6.2.2)
  - quiet(+S): how long the line must be quiet when draining (0.2)
  - retries(+N): how often a picture is asked again after a garbled or
    late reply (default 1)
  - transcript(+Stream): write every line sent (`> `) and received
    (`< `) to Stream

Objects are object(I, Name, X, Y, Angle): I the object number in the
view, Name a lower-case atom (spaces become `_`), X and Y the centroid in
camera coordinates (mm), Angle in degrees (floats).

Events (vision_events/2): noise(Codes), resync(Why), retried(picture).

Errors:

  - tskmstr(vision_error(Text)): the station answered `Error Text`
  - tskmstr(vision_link_down(Spec)): the station went away
  - tskmstr(vision_no_reply(Spec)): no `Ok` even after resyncing
  - tskmstr(vision_garbled(Spec, Line)): a reply that is not the
    protocol's, after the retries
*/

:- multifile prolog:error_message//1, prolog:message//1.

%!  vision_link_open(+Spec, -V, +Options) is det.
%
%   Open the link to a station and acknowledge it ('0' -> "Ok").
%   @error the errors of link_open/3
%   @error tskmstr(vision_no_reply(Spec)), tskmstr(vision_link_down(Spec))
vision_link_open(Spec, V, Options) :-
    must_be(list, Options),
    link_open(Spec, Link, Options),
    link_spec(Link, Spec1),
    link_box(Link, [], Box),
    V = vision_link(Spec1, Options, Box),
    catch(vision_acknowledge(V), E,
          ( link_close(Link),
            throw(E)
          )).

%!  vision_link_close(+V) is det.
%   @error type_error(vision_link, V) if V is not a vision link
vision_link_close(V) :-
    must_be_vision_link_(V),
    V = vision_link(_, _, Box),
    box_link(Box, Link),
    link_close(Link).

%!  vision_reconnect(+V) is det.
%
%   Open the link again (same spec and options) and acknowledge.
%   @error type_error(vision_link, V) if V is not a vision link
%   @error tskmstr(vision_link_down(Spec)) if it cannot be opened again
vision_reconnect(V) :-
    must_be_vision_link_(V),
    V = vision_link(Spec, Options, Box),
    box_reopen(Box, Spec, Options,
               error(tskmstr(vision_link_down(Spec)), _)),
    vision_acknowledge(V).

%!  vision_events(+V, -Events) is det.
%
%   The events since the last call, oldest first; clears them.
%   @error type_error(vision_link, V) if V is not a vision link
vision_events(V, Events) :-
    must_be_vision_link_(V),
    V = vision_link(_, _, Box),
    box_events(Box, Events).

event_(V, Event) :-
    V = vision_link(Spec, _, Box),
    box_event(Box, vision_event(Spec), Event).

%!  vision_acknowledge(+V) is det.
%
%   '0' -> "Ok": the station is there and in step.  After a late or
%   garbled answer it drains the line and asks once more.
%
%   @error tskmstr(vision_no_reply(Spec))
vision_acknowledge(V) :-
    must_be_vision_link_(V),
    send_(V, "0"),
    ack_timeout_(V, T),
    (   expect_ok_(V, T)
    ->  true
    ;   resync_(V)
    ).

%!  vision_disengage(+V) is det.
%
%   '-1' -> "Ok": the station leaves remote mode.
%   @error type_error(vision_link, V) if V is not a vision link
%   @error tskmstr(vision_no_reply(Spec)), tskmstr(vision_link_down(Spec))
vision_disengage(V) :-
    must_be_vision_link_(V),
    send_(V, "-1"),
    ack_timeout_(V, T),
    (   expect_ok_(V, T)
    ->  true
    ;   V = vision_link(Spec, _, _),
        throw(error(tskmstr(vision_no_reply(Spec)), _))
    ).

%!  vision_picture(+V, +Camera, +ExposureMs, -Objects) is det.
%
%   Ask the station for a picture of Camera with the given exposure and
%   return the objects it found (figures 5.2, 5.3).  A late or garbled
%   reply makes it resynchronise ('0' -> "Ok") and ask again, at most
%   retries(N) times.
%
%   @error tskmstr(vision_error(Text)) when the station refuses
vision_picture(V, Camera, Exposure, Objects) :-
    vision_picture(V, Camera, Exposure, Objects, []).

%!  vision_picture(+V, +Camera, +ExposureMs, -Objects, +Options) is det.
%
%   As vision_picture/4; Options: port(Port), where the picture reports
%   its events (see above).

vision_picture(V, Camera, Exposure, Objects, PicOptions) :-
    must_be_vision_link_(V),
    must_be(positive_integer, Camera),
    must_be(positive_integer, Exposure),
    must_be(list, PicOptions),
    V = vision_link(_, Options, Box),
    option(retries(Retries), Options, 1),
    option(port(Port), PicOptions, none),
    box_with_port(Box, Port,
                  picture_(V, Camera, Exposure, Retries, Objects)).

picture_(V, Camera, Exposure, Retries, Objects) :-
    send_(V, "1"),
    format(string(CE), "~d ~d", [Camera, Exposure]),
    send_(V, CE),
    picture_reply_(V, Result),
    (   Result = objects(Objects)
    ->  true
    ;   Result = error(Text)
    ->  throw(error(tskmstr(vision_error(Text)), _))
    ;   event_(V, resync(Result)),
        resync_(V),
        (   Retries > 0
        ->  event_(V, retried(picture)),
            Retries1 is Retries - 1,
            picture_(V, Camera, Exposure, Retries1, Objects)
        ;   V = vision_link(Spec, _, _),
            bad_reply_(Result, Spec)
        )
    ).

bad_reply_(garbled(Line), Spec) :-
    !,
    throw(error(tskmstr(vision_garbled(Spec, Line)), _)).
bad_reply_(_, Spec) :-
    throw(error(tskmstr(vision_no_reply(Spec)), _)).

%   picture_reply_(+V, -Result)
%   Result is objects(List), error(Text), timeout, garbled(Line) or
%   noise(Codes).
picture_reply_(V, Result) :-
    V = vision_link(_, Options, _),
    option(picture_timeout(T), Options, 60),
    read_(V, T, Got),
    (   Got = line(Line)
    ->  (   error_line_(Line, Text)
        ->  Result = error(Text)
        ;   number_string(N, Line),
            integer(N),
            N >= 0
        ->  object_lines_(V, T, N, Result)
        ;   Result = garbled(Line)
        )
    ;   Result = Got
    ).

object_lines_(V, T, N, Result) :-
    lines_(N, V, T, Lines, Got),
    (   Got \== ok
    ->  Result = Got
    ;   maplist(object_line_or_fail_, Lines, Objects)
    ->  read_(V, T, Last),
        (   Last = line("Ok")
        ->  Result = objects(Objects)
        ;   Last = line(Other)
        ->  Result = garbled(Other)
        ;   Result = Last
        )
    ;   member(Line, Lines),
        \+ vision_object_line(_, Line)
    ->  Result = garbled(Line)
    ).

%   Counting down rather than making a list of N first: a count garbled
%   into a huge number then ends in a timeout and a resync, not in a
%   resource error.
lines_(0, _, _, [], ok) :-
    !.
lines_(N, V, T, Lines, Got) :-
    read_(V, T, G),
    (   G = line(L)
    ->  Lines = [L|Ls],
        N1 is N - 1,
        lines_(N1, V, T, Ls, Got)
    ;   Lines = [],
        Got = G
    ).

object_line_or_fail_(Line, Object) :-
    vision_object_line(Object, Line).

error_line_(Line, Text) :-
    string_concat("Error", Rest, Line),
    normalize_space(string(Text), Rest).

%!  vision_object_line(?Object, ?Line) is semidet.
%
%   Object is object(I, Name, X, Y, Angle) and Line its wire form, e.g.
%   "1 DISK 1.677E+02 2.378E+01 -5.789E+01".  Parsing takes the first
%   field as I, the last three as X, Y, Angle and the words between as
%   the name; formatting writes the name in upper case with spaces for
%   `_` and the numbers as %.3E.
%   @error type errors (must_be/2) for a malformed Object or a non-string Line
vision_object_line(Object, Line) :-
    (   nonvar(Object)
    ->  Object = object(I, Name, X, Y, A),
        must_be(positive_integer, I),
        must_be(atom, Name),
        maplist(must_be(number), [X, Y, A]),
        atomic_list_concat(Words, '_', Name),
        atomic_list_concat(Words, ' ', Spaced),
        upcase_atom(Spaced, Upper),
        maplist(sci_, [X, Y, A], [SX, SY, SA]),
        format(string(Line), "~d ~w ~w ~w ~w", [I, Upper, SX, SY, SA])
    ;   must_be(string, Line),
        split_string(Line, " ", " ", Parts0),
        exclude(==(""), Parts0, Parts),
        once(append([IS|NameWords], [XS, YS, AS], Parts)),  % one split
        NameWords \== [],
        string_codes(IS, ICs),
        phrase(digits(IDs), ICs),
        IDs \== [],
        number_codes(I, IDs),
        maplist(float_string_, [X, Y, A], [XS, YS, AS]),
        atomic_list_concat(NameWords, '_', Name0),
        downcase_atom(Name0, Name),
        Object = object(I, Name, X, Y, A)
    ).

%   A decimal or E-notation number ([+-]digits[.digits][(e|E)[+-]digits],
%   digits on at least one side of the point), and only that: Prolog's
%   own number syntax would also take 0x10, 1r3, 0'a and 1.0Inf, and
%   1.5NaN would raise an evaluation error.  Too large for a float fails,
%   so the line counts as garbled.
float_string_(F, S) :-
    string_codes(S, Cs),
    phrase(decimal_(Sign, Int0, Frac0, Exp), Cs),
    \+ ( Int0 == [], Frac0 == [] ),
    digits_or_zero_(Int0, Int),
    digits_or_zero_(Frac0, Frac),
    append([Sign, Int, `.`, Frac, `e`, Exp], Norm),
    catch(number_codes(F, Norm), error(syntax_error(_), _), fail).

decimal_(Sign, Int, Frac, Exp) -->
    sign_(Sign),
    digits(Int),
    (   "."
    ->  digits(Frac)
    ;   { Frac = [] }
    ),
    (   ( "e" | "E" )
    ->  sign_(ESign),
        digits(EDs),
        { EDs \== [],
          append(ESign, EDs, Exp) }
    ;   { Exp = `0` }
    ).

sign_(`-`) --> "-", !.
sign_([]) --> "+", !.
sign_([]) --> [].

digits_or_zero_([], `0`) :-
    !.
digits_or_zero_(Ds, Ds).

%   %.3E as in figure 5.3: 1.677E+02
sci_(X, S) :-
    format(string(S0), "~3e", [X]),
    string_upper(S0, S).

%   read_(+V, +Timeout, -Got): line(String), timeout or noise(Codes)
read_(V, Timeout, Got) :-
    V = vision_link(Spec, _, Box),
    box_receive(Box, Timeout, vision_event(Spec),
                error(tskmstr(vision_link_down(Spec)), _), Got).

expect_ok_(V, T) :-
    read_(V, T, Got),
    Got == line("Ok").

%   Drain until quiet, send '0', skip lines up to an "Ok", and drain
%   again: if that "Ok" was the stale end of a late reply, the drain
%   takes the real one, and the line is quiet and in step either way.
%   Tried twice.
resync_(V) :-
    ack_timeout_(V, T),
    between(1, 2, _),
    drain_(V),
    send_(V, "0"),
    get_time(Now),
    Deadline is Now + T,
    skip_to_ok_(V, Deadline),
    drain_(V),
    !.
resync_(V) :-
    V = vision_link(Spec, _, _),
    throw(error(tskmstr(vision_no_reply(Spec)), _)).

drain_(V) :-
    V = vision_link(Spec, Options, Box),
    option(quiet(Quiet), Options, 0.2),
    ack_timeout_(V, T),
    box_drain(Box, [quiet(Quiet), max_time(T)],
              error(tskmstr(vision_link_down(Spec)), _), _).

skip_to_ok_(V, Deadline) :-
    get_time(Now),
    Left is Deadline - Now,
    Left > 0,
    read_(V, Left, Got),
    (   Got == line("Ok")
    ->  true
    ;   Got == timeout
    ->  fail
    ;   skip_to_ok_(V, Deadline)
    ).

ack_timeout_(vision_link(_, Options, _), T) :-
    option(ack_timeout(T), Options, 5).

send_(V, Line) :-
    V = vision_link(Spec, _, Box),
    box_send_line(Box, Line, error(tskmstr(vision_link_down(Spec)), _)).

must_be_vision_link_(V) :-
    (   var(V)
    ->  instantiation_error(V)
    ;   V = vision_link(_, _, box(_, _, _))
    ->  true
    ;   type_error(vision_link, V)
    ).

prolog:error_message(tskmstr(vision_error(Text))) -->
    [ 'The vision station reports an error: ~s'-[Text] ].
prolog:error_message(tskmstr(vision_link_down(Spec))) -->
    [ 'The vision station on ~w has gone away'-[Spec] ].
prolog:error_message(tskmstr(vision_no_reply(Spec))) -->
    [ 'The vision station on ~w does not answer'-[Spec] ].
prolog:error_message(tskmstr(vision_garbled(Spec, Line))) -->
    [ 'The vision station on ~w sent "~s", not a reply'-[Spec, Line] ].

prolog:message(tskmstr(vision_event(Spec, Event))) -->
    [ 'Vision link ~w: ~p'-[Spec, Event] ].
