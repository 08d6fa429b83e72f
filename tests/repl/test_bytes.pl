/*  The controller bytes of the scripted dialogues (figures 5.2 to 5.10,
    the teach dialogue of 5.11 to 5.15) are the recorded ones,
    tests/dialogues/NAME.bytes: a change that was not meant to change
    what the controller gets cannot (tests/dialogues/dialogue_bytes.pl
    says how to record them again when it was).
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module('../dialogues/dialogue_bytes').

:- begin_tests(repl_bytes).

test(controller_bytes_as_recorded, [forall(dialogue_script(S)),
                                    Sent == Recorded]) :-
    recorded_bytes(S, Recorded),
    dialogue_sent(S, Sent).

% Each recorded line is a controller command, or a waypoint line of a
% MOVEL (six joints and the gripper).
test(recorded_bytes_are_commands, [forall(dialogue_script(S))]) :-
    recorded_bytes(S, Lines),
    Lines = [_|_],
    forall(member(L, Lines),
           ( split_string(L, " ", "", [K|Ws]),
             (   memberchk(K, ["OPEN", "CLOSE", "MOVETO", "MOVEL", "SPEED",
                               "STOP"])
             ->  true
             ;   length(Ws, 6),
                 forall(member(W, [K|Ws]),
                        ( number_string(N, W), integer(N) ))
             ) )).

:- end_tests(repl_bytes).
