/*  Answering questions (issue 13, section 3) from the world model, the
    task library and the last failure, moving nothing.

    A question is the term of a `question(Q)` template (doc/templates.md,
    "Questions"); the answer is a list of lines of text for the command
    channel.  Pure: the world and the library are values passed in.
*/
:- module(answers,
          [ question_answer/3,         % +Question, +Facts, -Lines
            question_unknown_parts/3,  % +Question, +World, -Names
            template_english/2,        % +Template, -Text
            task_english/2             % +Task, -Lines
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module('../world/world').
:- use_module('../tasks/task_library').
:- use_module('../tasks/primitive_forms', [primitive_verb/1,
                                          position_pose/2]).
:- use_module(templates_tool, [message_text/2]).
:- use_module(wording, [find_report/3, capitalised/2, mm_inches/2]).
:- use_module('../kinematics', [robot_property/2, ht_xyzrpy/2]).
:- use_module(answers_measure).
:- use_module('../tasks/standard_tasks', [standard_task_verb/1,
                                          standard_task_body/4]).
:- use_module(semantics, [template_readings/2]).

/** <module> Answers to questions

Facts is a list of options:

    world(World)        the world model (required)
    library(Library)    the task library (default: empty)
    failure(Error)      the error term of the last failed command, or
                        `none` (default)
    gripper(Units)      the gripper's opening in units (0 closed), or
                        `unknown` (default)
    last(Text)          the last command line run, or `none` (default)
    last_outcome(O)     how it ended (the session log's outcome: ok,
                        failed(Error), unknown_task(Verb, T)), or `none`
                        (default: not said)
    seen(Looked)        what the vision station reported for `seen`
                        (what do you see?): `none` (no station, the
                        default) or [camera(Id, Sightings), ...], each
                        sighting saw(Type, Part, HT, Status), Status
                        `known` (Part already in the world model) or
                        `added` (Part added), HT where it was seen
                        (world, mm); or saw(Name, none, cam(X, Y),
                        unknown) for an object the library does not know

A frame of a question (f(Name, Adjs)) names a part (bolt1), a part type
(bolt: every instance), a feature of a part (the head of bolt1, the
second hole of the plate: hole2), the gripper, the table or a label.
*/

%!  question_answer(+Question, +Facts, -Lines) is det.
%
%   Lines (strings) answer Question from Facts, without moving anything.
%   A question about a part the world model does not know says so
%   ("Cannot find the disk in the world model"): ask the vision station
%   first for question_unknown_parts/3.
%   @error domain_error(tskmstr_question, Q) for a term that is no
%          question; existence_error(option, world(_), Facts).
question_answer(Q, Facts, Lines) :-
    must_be(list, Facts),
    (   option(world(W), Facts)
    ->  true
    ;   existence_error(option, world(_), Facts)
    ),
    (   catch(answer_(Q, W, Facts, Lines0),
              error(tskmstr(no_such_instance(K, N, Len)), _),
              only_instances_(Q, W, K, N, Len, Lines0))
    ->  Lines = Lines0
    ;   domain_error(tskmstr_question, Q)
    ).

% only_instances_(+Q, +W, +K, +Noun, +Count, -Lines): a question about
% the K-th Noun when the cell has fewer: said, with where each one is
% (the find report for a where question).
only_instances_(Q, W, K, N, Len, Lines) :-
    findall(node(P, P), world_part_type(W, P, N), Nodes0),
    sort(Nodes0, Nodes),
    ordinal_word_(K, OW),
    (   Len =:= 1
    ->  Nodes = [node(P1, _)],
        rests_words_(W, P1, Rest),
        (   Rest == ""
        ->  Where = ""
        ;   sub_string(Rest, 2, _, 0, R),
            format(string(Where), ": it is ~s", [R])
        ),
        format(string(L), "There is only one ~w, the ~w~s (no ~w ~w).",
               [N, P1, Where, OW, N])
    ;   maplist([node(P, _), T]>>( rests_words_(W, P, R0),
                                   format(string(T), "the ~w~s", [P, R0]) ),
                Nodes, Ts),
        atomic_list_concat(Ts, '; ', All),
        format(string(L), "There are only ~d ~ws (no ~w ~w): ~w.",
               [Len, N, OW, N, All])
    ),
    (   Q = where(_)
    ->  where_lines_(W, Nodes, Ls)
    ;   Ls = []
    ),
    Lines = [L|Ls].

%!  question_unknown_parts(+Question, +World, -Names) is det.
%
%   Names are the nouns of Question's frames that name nothing in World
%   (the parts to look for with the vision station before answering,
%   as `find` does).
question_unknown_parts(Q, W, Names) :-
    findall(N, ( question_frame_(Q, F),
                 F = f(N, _),
                 atom(N),
                 \+ memberchk(N, [part, cell, world_model]),
                 \+ feature_stem_(W, N),
                 catch(resolve_(W, F, []),
                       error(tskmstr(no_such_instance(_, _, _)), _),
                       fail) ),
            Names0),
    sort(Names0, Names).

% feature_stem_(+W, +T): T names features of a part of W (slot: slot1
% ... of the pallet), not a part: nothing for vision to look for.
feature_stem_(W, T) :-
    world_part_type(W, P, _),
    catch(world_part_features(W, P, Fs), _, fail),
    member(F, Fs),
    sub_atom(F, 0, _, _, T),
    !.

question_frame_(where(F), F).
question_frame_(describe(F), F).
question_frame_(what_at(_, F), F).
question_frame_(support(F, _), F).
question_frame_(holding(F), F).
question_frame_(features(F), F).
question_frame_(how_many(f(T, A)), f(T, A)) :-
    \+ memberchk(loc(of, _, _), A).
question_frame_(how_many(f(_, A)), f(O, OA)) :-
    member(loc(_, O, OA), A).
question_frame_(check(Cs), f(S, A)) :-
    member(s(S, _, A0), Cs),
    exclude(is_loc_, A0, A).
question_frame_(check(Cs), f(O, A)) :-
    member(s(_, _, A0), Cs),
    member(loc(_, O, A), A0).
question_frame_(measure(_, F), F).
question_frame_(distance(F, _), F).
question_frame_(distance(_, F), F).
question_frame_(apart(F), F).
question_frame_(nearest(_, _, F), F).
question_frame_(nearest(_, F, _), F) :-
    F = f(T, _),
    \+ memberchk(T, [object, one]).
question_frame_(reach(F), F) :-
    \+ position_pose(F, _).
question_frame_(list(f(T, A)), F) :-
    (   T \== part,
        exclude(is_loc_, A, Own),
        F = f(T, Own)
    ;   member(loc(_, O, OA), A),
        \+ memberchk(O, [cell, world_model]),
        F = f(O, OA)
    ).

is_loc_(loc(_, _, _)).

% ---------------------------------------------------------------- answers

answer_(where(F), W, _, Lines) :-
    with_nodes_(W, F, Nodes, Lines, where_lines_(W, Nodes)).
answer_(describe(F), W, _, Lines) :-
    with_nodes_(W, F, Nodes, Lines, describe_lines_(W, Nodes)).
answer_(what_at(P, F), W, _, Lines) :-
    (   memberchk(P, [on, in, at])
    ->  with_nodes_(W, F, Nodes, Lines, what_at_lines_(W, P, F, Nodes))
    ;   P == above, F = f(T, _), memberchk(T, [table, world])
    ->  answer_(what_at(on, F), W, [], Lines)
    ;   memberchk(P, [below, above])
    ->  held_parts_(W, Held),
        with_nodes_(W, F, Nodes, Lines, straight_lines(W, Held, P, Nodes))
    ;   format(string(L), "I can say what is on, in, at, below or above \c
                           a part or a feature, not what is ~w it.", [P]),
        Lines = [L]
    ).
answer_(measure(Dim, F), W, _, Lines) :-
    with_nodes_(W, F, Nodes, Lines, measure_lines(W, Dim, Nodes)).
answer_(distance(F1, F2), W, _, Lines) :-
    with_nodes_(W, F1, Ns1, Lines, distance_to_(W, F2, Ns1)).
answer_(apart(F), W, _, Lines) :-
    with_nodes_(W, F, Nodes, Lines, apart_lines(W, Nodes)).
answer_(nearest(Way, f(T, A), F), W, _, Lines) :-
    (   memberchk(T, [part, object, one])
    ->  findall(node(P, P), world_part_type(W, P, _), Cands)
    ;   resolve_(W, f(T, A), Cands)
    ),
    (   Cands == []
    ->  format(string(L), "Cannot find the ~w in the world model", [T]),
        Lines = [L]
    ;   with_nodes_(W, F, Nodes, Lines, nearest_lines(W, Way, Cands, Nodes))
    ).
answer_(reach(F), W, _, Lines) :-
    % can you reach x 500 y 0 z 300 mm? (issue 13): the gripper there,
    % pointing down, as `move the gripper to` it plans
    position_pose(F, Pose),
    !,
    reach_pose_lines(W, Pose, Lines).
answer_(reach(F), W, _, Lines) :-
    with_nodes_(W, F, Nodes, Lines, reach_lines(W, Nodes)).
answer_(reach, W, _, Lines) :-
    arm_reach_lines(W, Lines).
answer_(explain_command(Templates), W, Facts, Lines) :-
    option(library(Lib), Facts, none),
    explain_command_lines_(Templates, W, Lib, Lines).
answer_(support(F, _), W, _, Lines) :-
    with_nodes_(W, F, Nodes, Lines, support_lines_(W, Nodes)).
answer_(holding(_), W, _, [Line]) :-
    held_parts_(W, Held),
    (   Held == []
    ->  Line = "The gripper is holding nothing."
    ;   words_list_(Held, Ws),
        format(string(Line), "The gripper is holding ~s.", [Ws])
    ).
answer_(check(Checks), W, Facts, Lines) :-
    foldl(check_lines_(W, Facts), Checks, Lines, []).
answer_(which(F, Adjs), W, _, Lines) :-
    which_lines_(W, F, Adjs, Lines).
answer_(how_many(F), W, _, Lines) :-
    how_many_lines_(W, F, Lines).
answer_(abilities, _, Facts, Lines) :-
    option(library(Lib), Facts, none),
    findall(V, primitive_verb(V), Ps),
    words_list_(Ps, PWs),
    format(string(L1), "I can ~s (the primitives).", [PWs]),
    library_verbs_(Lib, Vs),
    (   Vs == []
    ->  L2 = "No task has been taught yet: a command I do not know \c
              opens teach mode."
    ;   words_list_(Vs, VWs),
        format(string(L2), "Taught: ~s.", [VWs])
    ),
    Lines = [L1, L2].
answer_(explain(V), W, Facts, Lines) :-
    option(library(Lib), Facts, none),
    library_tasks_(Lib, V, Tasks),
    (   Tasks \== []
    ->  foldl(task_lines_, Tasks, Lines, [])
    ;   standard_task_verb(V),
        standard_any_(V, W, T, Steps)
    ->  standard_lines_(T, Steps, Lines)
    ;   primitive_verb(V)
    ->  format(string(L), "'~w' is a primitive: I do it myself, \c
                           no task explains it.", [V]),
        Lines = [L]
    ;   unknown_verb_lines_(V, none, Lines)
    ).
answer_(why, _, Facts, Lines) :-
    option(failure(E), Facts, none),
    (   E == none
    ->  Lines = ["Nothing has failed."]
    ;   message_text(E, Text),
        split_string(Text, "\n", "", Ls),
        Lines = ["The last command failed:"|Ls]
    ).
answer_(parts, W, Facts, Lines) :-
    answer_(list(f(part, [])), W, Facts, Lines).
answer_(list(F), W, _, Lines) :-
    list_lines_(W, F, Lines).
answer_(seen, _, Facts, Lines) :-
    option(seen(Looked), Facts, none),
    seen_lines_(Looked, Lines).
answer_(gripper_opening, W, Facts, [Line]) :-
    option(gripper(U), Facts, unknown),
    gripper_words_(W, U, Words),
    held_parts_(W, Held),
    (   Held == []
    ->  Holds = "it holds nothing"
    ;   words_list_(Held, HW),
        format(string(Holds), "it holds the ~s", [HW])
    ),
    capitalised(Words, Cap),
    format(string(Line), "~s; ~s.", [Cap, Holds]).
answer_(features(F), W, _, Lines) :-
    with_nodes_(W, F, Nodes, Lines, features_lines_(W, Nodes)).
answer_(units, _, _, ["Lengths in mm, cm, inches or metres; angles in \c
                         degrees or radians; the gripper in units \c
                         (0 closed to 100 open).",
                         "The cell's own units are millimetres and degrees."]).
answer_(last_command, _, Facts, Lines) :-
    option(last(Last), Facts, none),
    (   Last == none
    ->  Lines = ["Nothing has been done yet."]
    ;   format(string(Line), "The last command was: ~w", [Last]),
        option(last_outcome(O), Facts, none),
        outcome_lines_(O, OLs),
        Lines = [Line|OLs]
    ).

% outcome_lines_(+Outcome, -Lines): how the last command ended (the
% session log's outcome), none: nothing said.
outcome_lines_(none, []).
outcome_lines_(ok, ["It was done (Ok)."]).
outcome_lines_(failed(cancelled), ["It was not done: it was cancelled."]) :-
    !.
outcome_lines_(failed(E), [L]) :-
    message_text(E, Text),
    split_string(Text, "\n", "", [First|_]),
    format(string(L), "It failed: ~s", [First]).
outcome_lines_(unknown_task(V, _), [L]) :-
    format(string(L), "It was not done: ~w is a task I have not been \c
                       taught.", [V]).

distance_to_(W, F2, Ns1, Lines) :-
    with_nodes_(W, F2, Ns2, Lines, distance_lines(W, Ns1, Ns2)).

% ---------------------------------------------------------------- how

% unknown_verb_lines_(+Verb, +Example, -Lines): a verb neither taught
% nor a primitive or a standard task: how to teach it, with Example
% (a command with it, or none) as the way to start.
unknown_verb_lines_(V, Example, [L1, L2]) :-
    format(string(L1), "I do not know how to ~w yet: it is not a task I \c
                        have been taught.", [V]),
    (   Example == none
    ->  format(string(Ex), "~w the nut onto the plate.", [V])
    ;   Ex = Example
    ),
    format(string(L2), "To teach me, type it as a command (for example: \c
                        ~s), answer y to enter teach mode, type the \c
                        steps and then end.", [Ex]).

% how do you put a bolt in a hole: the steps of the task each command
% would run (a taught task of its verb, else a standard task, else a
% primitive), in English.
explain_command_lines_(Templates, W, Lib, Lines) :-
    foldl(explain_template_(W, Lib), Templates, Lines, []).

explain_template_(W, Lib, T, Lines0, Lines) :-
    (   T = com(v(V, _), _, _, _)
    ->  true
    ;   V = none
    ),
    library_tasks_(Lib, V, Tasks),
    template_english(T, TE),
    (   Tasks \== []
    ->  foldl(task_lines_, Tasks, Lines0, Lines)
    ;   standard_task_verb(V),
        standard_steps_(T, W, R, Steps)
    ->  standard_lines_(R, Steps, Ls),
        append(Ls, Lines, Lines0)
    ;   primitive_verb(V)
    ->  format(string(L), "To ~s: that is a primitive, I do it in one \c
                           step (nothing to explain).", [TE]),
        Lines0 = [L|Lines]
    ;   standard_task_verb(V),
        standard_any_(V, W, R, Steps)
    ->  refused_words_(T, W, Why),
        format(string(L0), "As said, ~s would be refused: ~s", [TE, Why]),
        standard_lines_(R, Steps, Ls),
        append([L0|Ls], Lines, Lines0)
    ;   format(string(Ex), "~s.", [TE]),
        unknown_verb_lines_(V, Ex, Ls),
        append(Ls, Lines, Lines0)
    ).

% standard_lines_(+T, +Steps, -Lines): "To T (a standard task):" and
% each step in English.
standard_lines_(T, Steps, [L|SLs]) :-
    template_english(T, TE),
    format(string(L), "To ~s (a standard task):", [TE]),
    maplist([S, SL]>>( template_english(S, SE),
                       format(string(SL), "  ~s.", [SE]) ),
            Steps, SLs).

% standard_any_(+Verb, +W, -T, -Steps): the standard task of Verb said
% of any part: the first of V up a part, V a part, V a part onto a
% place, V the part the gripper holds (the held part then named 'a
% part') that has a body.
standard_any_(V, W, T, Steps) :-
    Any = f(part, [any]),
    (   T = com(v(V, [up]), nil, Any, nil),
        W1 = W
    ;   T = com(v(V, []), nil, Any, nil),
        W1 = W
    ;   T = com(v(V, []), nil, Any,
                tskpln(nil, nil, [gl(onto, place, [any])])),
        W1 = W
    ;   world_part_type(W, Q, _),
        \+ world_query_fixed_(W, Q),
        catch(world_affix(W, node(gripper, gripper), node(Q, Q), W1), _,
              fail),
        T0 = com(v(V, []), nil, f(Q, []), nil),
        T = com(v(V, []), nil, Any, nil)
    ),
    (   var(T0)
    ->  T0 = T
    ;   true
    ),
    catch(standard_task_body(T0, T0, W1, Steps0), error(tskmstr(_), _),
          fail),
    (   var(Q)
    ->  Steps = Steps0
    ;   mapsubterms(any_part_(Q), Steps0, Steps)
    ),
    !.

% any_part_(+Q, +X, -Y): a frame or a plan item of the part Q as one of
% any part.
any_part_(Q, f(Q1, A), f(part, [any|A])) :-
    Q1 == Q,
    !.
any_part_(Q, X, Y) :-
    compound(X),
    X =.. [F, P, Q1, A],
    memberchk(F, [src, pth, gl]),
    Q1 == Q,
    Y =.. [F, P, part, [any|A]].

world_query_fixed_(W, Q) :-
    world_arc(W, arc(node(w(Q), world), F, t(at, _), _, _)),
    F == fixed.

% Why the standard task refuses T as said (its error's message).
refused_words_(T, W, Why) :-
    (   catch(( standard_task_body(T, T, W, _), E = none ), E0, E = E0),
        E \== none
    ->  message_text(E, Why)
    ;   Why = "its frames do not name parts of the cell"
    ).

% The body of the standard task of T, in its first reading that has one
% ('put a bolt in a hole': into a hole), the frames as said.
standard_steps_(T, W, R, Steps) :-
    template_readings([T], Readings),
    member([R], Readings),
    catch(standard_task_body(R, R, W, Steps), error(tskmstr(_), _), fail),
    !.

% with_nodes_(+W, +F, -Nodes, -Lines, :Goal): Lines from Goal when F
% names something, else that it is unknown.
with_nodes_(W, F, Nodes, Lines, Goal) :-
    resolve_(W, F, Nodes),
    (   Nodes == []
    ->  F = f(N, _),
        format(string(L), "Cannot find the ~w in the world model", [N]),
        Lines = [L]
    ;   call(Goal, Lines)
    ).

where_lines_(W, Nodes, Lines) :-
    foldl(where_node_(W), Nodes, Lines, []).

where_node_(W, Node, Lines0, Lines) :-
    world_location(W, Node, HT),
    node_words_(Node, Words),
    find_report(Words, HT, Ls),
    append(Ls, Lines, Lines0).

describe_lines_(W, Nodes, Lines) :-
    foldl(describe_node_(W), Nodes, Lines, []).

describe_node_(W, node(F, P), [L|Ls], Ls) :-
    node_words_(node(F, P), Words),
    capitalised(Words, Cap),
    (   F == P, world_part_type(W, P, T)
    ->  rests_words_(W, P, Rest),
        format(string(L), "~s is a ~w~s.", [Cap, T, Rest])
    ;   F == P
    ->  format(string(L), "~s is a frame of the cell.", [Cap])
    ;   format(string(L), "~s is a feature of the ~w.", [Cap, P])
    ).

% what X is on (in, at): "The bolt1 is on the slot1 of the pallet." /
% "The plate is at the table." / held / on nothing.
support_lines_(W, Nodes, Lines) :-
    foldl(support_node_(W), Nodes, Lines, []).

support_node_(W, node(F, P), [L|Ls], Ls) :-
    node_words_(node(F, P), Words),
    capitalised(Words, Cap),
    (   F == P,
        rests_words_(W, P, Rest),
        Rest \== ""
    ->  sub_string(Rest, 2, _, 0, Place),
        format(string(L), "~s is ~s.", [Cap, Place])
    ;   F == P
    ->  format(string(L), "~s rests on nothing I know of.", [Cap])
    ;   format(string(L), "~s is a feature of the ~w: it rests where \c
                           the ~w does.", [Cap, P, P])
    ).

% ", on slot3 of the pallet" / ", on the table" / ", in the gripper".
rests_words_(W, P, Words) :-
    (   held_parts_(W, Held), memberchk(P, Held)
    ->  Words = ", held by the gripper"
    ;   rests_on_(W, P, Node, Label)
    ->  place_words_(W, Node, PW),
        format(string(Words), ", ~w ~s", [Label, PW])
    ;   Words = ""
    ).

place_words_(W, Node, "the table") :-
    table_node_(W, Node),
    !.
place_words_(_, Node, Words) :-
    node_words_(Node, Words).

% table_node_(+W, +Node): Node is the table: the world feature under a
% part the cell file puts on the table, or a pose on the table top (a
% part put down on the table, `put the nut on the table`).
table_node_(_, node(w(_), world)) :-
    !.
table_node_(W, node(Pose, world)) :-
    compound(Pose),
    Pose = xyzrpy(_, _, Z, _, _, _),
    world_table_z(W, TZ),
    abs(Z - TZ) < 0.5.

what_at_lines_(W, P, F, Nodes, [Line]) :-
    findall(Q, ( member(N, Nodes),
                 resting_on_(W, N, Q) ),
            Qs0),
    sort(Qs0, Qs),
    (   F = f(T, _), memberchk(T, [table, world])
    ->  Where = "the table"
    ;   Nodes = [N1],
        node_words_(N1, Where)
    ->  true
    ;   F = f(T, _),
        format(string(Where), "the ~w", [T])
    ),
    (   Qs == []
    ->  format(string(Line), "Nothing is ~w ~s.", [P, Where])
    ;   maplist(part_place_(W, Nodes), Qs, Ws),
        words_list_(Ws, All),
        capitalised(P, CP),
        format(string(Line), "~s ~s: ~s.", [CP, Where, All])
    ).

% "the bolt1 (at slot1)" when the question named the part, not the
% feature.
part_place_(W, Nodes, Q, Text) :-
    (   rests_on_(W, Q, node(F, P), _), F \== P, P \== world,
        \+ memberchk(node(F, P), Nodes)
    ->  format(atom(Text), "the ~w (at ~w)", [Q, F])
    ;   format(atom(Text), "the ~w", [Q])
    ).

% resting_on_(+W, +Node, -Part): Part rests on Node (a feature node:
% that feature; a part's own node: any of its features; the table:
% every part standing on it).
resting_on_(W, node(world, world), Q) :-
    !,
    world_part_type(W, Q, _),
    rests_on_(W, Q, Node, _),
    table_node_(W, Node).
resting_on_(W, node(F, P), Q) :-
    world_part_type(W, Q, _),
    Q \== P,
    rests_on_(W, Q, node(F1, P), _),
    (   F == P
    ->  true
    ;   F1 == F
    ).

% rests_on_(+W, +Part, -Node, -Label): an arc on/in/at joins Part's own
% node and Node of another part or of the world.
rests_on_(W, Q, Node, Label) :-
    world_arc(W, arc(N1, _, t(Label, _), _, N2)),
    memberchk(Label, [on, in, at]),
    (   N1 = node(Q, Q), Node = N2
    ;   N2 = node(Q, Q), Node = N1
    ),
    Node = node(_, O),
    O \== Q,
    !.

% held_parts_(+W, -Parts): the parts joined to a gripper node by an arc
% that is not one of the gripper's own, fixed at the gripper's end (an
% opened or unfixed gripper holds nothing).
held_parts_(W, Parts) :-
    findall(Q, ( world_arc(W, arc(N1, F1, t(L, _), F2, N2)),
                 \+ L = feat(_, _),
                 L \== 'TOOL',
                 (   N1 = node(_, gripper), F1 == fixed, N2 = node(_, Q)
                 ;   N2 = node(_, gripper), F2 == fixed, N1 = node(_, Q)
                 ),
                 Q \== gripper,
                 world_part_type(W, Q, _) ),
            Ps0),
    sort(Ps0, Parts).

features_lines_(W, Nodes, Lines) :-
    findall(L, ( member(node(_, P), Nodes),
                 catch(world_part_features(W, P, Fs), _, fail),
                 words_list_(Fs, FWs),
                 format(string(L), "The ~w has the features ~s.", [P, FWs])
               ),
            Lines0),
    (   Lines0 == []
    ->  Lines = ["It has no features."]
    ;   Lines = Lines0
    ).

% ---------------------------------------------------------------- the cell

% list_lines_(+W, +F, -Lines): the parts F names (f(part, A): every
% part), narrowed by F's locatives, one line each with where it rests
% and where it is (inches, as the find report).
list_lines_(W, f(T, A), Lines) :-
    exclude(is_loc_, A, Own),
    include(is_loc_, A, Locs0),
    exclude([loc(_, O, _)]>>memberchk(O, [cell, world_model]), Locs0, Locs),
    (   T == part
    ->  findall(Q, world_part_type(W, Q, _), Qs0)
    ;   resolve_(W, f(T, Own), Ns),
        findall(Q, ( member(node(Q, Q), Ns), world_part_type(W, Q, _) ),
                Qs0)
    ),
    sort(Qs0, Qs1),
    foldl(narrow_by_loc_(W), Locs, Qs1, Qs),
    length(Qs, N),
    list_head_(T, Locs, N, Head),
    maplist(part_line_(W), Qs, PLs),
    Lines = [Head|PLs].

narrow_by_loc_(W, loc(_, O, OA), Qs0, Qs) :-
    resolve_(W, f(O, OA), ONodes),
    include(resting_on_one_of_(W, ONodes), Qs0, Qs).

% "The world model knows 7 parts:", "2 bolts are on the pallet:", "No
% part is on the plate."
list_head_(T, Locs, N, Head) :-
    (   Locs = [loc(P, O, _)|_]
    ->  place_name_(O, ON),
        format(string(Where), " ~w ~s", [P, ON])
    ;   Where = ""
    ),
    (   N =:= 0, Locs == []
    ->  format(string(Head), "The world model has no ~w.", [T])
    ;   N =:= 0
    ->  format(string(Head), "No ~w is~s.", [T, Where])
    ;   Locs == []
    ->  plural_words_(N, T, NW),
        format(string(Head), "The world model knows ~s:", [NW])
    ;   plural_words_(N, T, NW),
        is_are_(N, IsAre),
        format(string(Head), "~s ~w~s:", [NW, IsAre, Where])
    ).

place_name_(O, "the table") :-
    memberchk(O, [table, world]),
    !.
place_name_(O, S) :-
    format(string(S), "the ~w", [O]).

plural_words_(1, T, S) :-
    !,
    format(string(S), "1 ~w", [T]).
plural_words_(N, T, S) :-
    format(string(S), "~d ~ws", [N, T]).

% "  bolt1 (a bolt), on the slot1 of the pallet, at X = 10.63in Y =
% 15.16in Z = 0.59in"
part_line_(W, Q, Line) :-
    world_part_type(W, Q, Type),
    (   \+ ( held_parts_(W, Held), memberchk(Q, Held) ),
        rests_on_(W, Q, Node, _),
        table_node_(W, Node)
    ->  Rest = ", on the table"
    ;   rests_words_(W, Q, Rest)
    ),
    world_location(W, node(Q, Q), HT),
    xyz_words_(HT, XYZ),
    format(string(Line), "  ~w (a ~w)~s, at ~s", [Q, Type, Rest, XYZ]).

xyz_words_(HT, Words) :-
    ht_xyzrpy(HT, xyzrpy(X, Y, Z, _, _, _)),
    maplist([Mm, C]>>( mm_inches(Mm, In),
                       (   abs(In) < 0.005
                       ->  C = 0.0
                       ;   C = In
                       ) ), [X, Y, Z], [Xi, Yi, Zi]),
    format(string(Words), "X = ~2fin Y = ~2fin Z = ~2fin", [Xi, Yi, Zi]).

% seen_lines_(+Looked, -Lines): what the vision station reported, each
% object with its camera and where it was seen.
seen_lines_(none, ["No vision station is connected: I cannot see; \c
                    what parts are there? says what the world model \c
                    knows."]).
seen_lines_(Cams, Lines) :-
    is_list(Cams),
    foldl(camera_lines_, Cams, Lines, []).

camera_lines_(camera(Id, []), [L|Ls], Ls) :-
    !,
    format(string(L), "Camera ~w sees nothing.", [Id]).
camera_lines_(camera(Id, Saws), Lines0, Lines) :-
    foldl(saw_line_(Id), Saws, Lines0, Lines).

saw_line_(Id, saw(Name, none, cam(X, Y), unknown), [L|Ls], Ls) :-
    !,
    format(string(L), "Camera ~w sees an object it cannot name (~w) at \c
                       ~1f, ~1f in its picture: not added.", [Id, Name, X, Y]).
saw_line_(Id, saw(Type, Part, HT, Status), [L|Ls], Ls) :-
    xyz_words_(HT, XYZ),
    (   Status == added
    ->  format(string(What), "added to the world model as the ~w", [Part])
    ;   format(string(What), "the ~w, already in the world model", [Part])
    ),
    format(string(L), "Camera ~w sees a ~w at ~s: ~s.", [Id, Type, XYZ, What]).

% gripper_words_(+W, +Units, -Words): "the gripper is fully open (100
% units, 80.0 mm between the jaws)", "the gripper is open 40 units of 100
% (32.0 mm ...)", "the gripper is closed (0 units, 0.0 mm ...)"; the
% width in mm when the robot description gives the gripper's width and
% units (robot_property/2), else units of 0 (closed) to 100.
gripper_words_(_, unknown, "the gripper's opening is not known yet") :-
    !.
gripper_words_(W, U, Words) :-
    (   world_robot(W, Robot),
        robot_property(Robot, gripper(width(Min, Max), units(U0, U1))),
        U1 =\= U0
    ->  Mm is Min + (U - U0) * (Max - Min) / (U1 - U0),
        format(string(Jaws), ", ~1f mm between the jaws", [Mm])
    ;   U0 = 0,
        U1 = 100,
        Jaws = ""
    ),
    (   U >= U1
    ->  format(string(Words), "the gripper is fully open (~w units~s)",
               [U, Jaws])
    ;   U > U0
    ->  (   Jaws == ""
        ->  J2 = ""
        ;   sub_string(Jaws, 2, _, 0, J1),
            format(string(J2), " (~s)", [J1])
        ),
        format(string(Words), "the gripper is open ~w units of ~w~s",
               [U, U1, J2])
    ;   format(string(Words), "the gripper is closed (~w units~s)",
               [U, Jaws])
    ).

% ---------------------------------------------------------------- checks

check_lines_(W, _, s(S, Decl, Adjs), [L|Lines], Lines) :-
    memberchk(loc(in, world_model, _), Adjs),
    !,
    exclude(is_loc_, Adjs, Own),
    resolve_(W, f(S, Own), Nodes),
    (   Nodes == []
    ->  Holds = false,
        format(string(Why), ": the ~w is not in the world model yet.", [S])
    ;   Holds = true,
        format(string(Why), ": the world model has the ~w.", [S])
    ),
    yes_no_(Holds, Decl, YN),
    format(string(L), "~w~s", [YN, Why]).
check_lines_(W, Facts, s(S, Decl, Adjs), Lines0, Lines) :-
    exclude(is_loc_, Adjs, Own),
    include(is_loc_, Adjs, Locs),
    resolve_(W, f(S, Own), Nodes),
    (   Nodes == []
    ->  format(string(L), "Cannot find the ~w in the world model", [S]),
        Lines0 = [L|Lines]
    ;   exclude([A]>>memberchk(A, [all, both, any]), Own, Props),
        foldl(node_check_(W, Facts, Decl, Locs, Props), Nodes, Lines0, Lines)
    ).

node_check_(W, Facts, Decl, Locs, Props, Node, [L|Ls], Ls) :-
    Node = node(_, Q),
    (   Locs = [loc(_, O, OA)|_]
    ->  loc_holds_(W, Q, f(O, OA), Holds),
        relation_words_(W, Q, Found)
    ;   Props = [adj1(A)|_],
        feature_state_holds_(W, Node, A, Holds, Found)
    ->  true
    ;   Props = [adj1(A)|_]
    ->  prop_holds_(W, Facts, Q, A, Holds, Found)
    ;   Holds = unknown,
        Found = ""
    ),
    yes_no_(Holds, Decl, YN),
    format(string(L), "~w~s", [YN, Found]).

yes_no_(unknown, _, 'I do not know').
yes_no_(true, is, 'Yes').
yes_no_(false, is, 'No').
yes_no_(true, not, 'No').
yes_no_(false, not, 'Yes').

loc_holds_(W, Q, G, Holds) :-
    resolve_(W, G, GNodes),
    (   member(N, GNodes),
        resting_on_(W, N, Q)
    ->  Holds = true
    ;   Holds = false
    ).

relation_words_(W, Q, Words) :-
    (   held_parts_(W, Held), memberchk(Q, Held)
    ->  format(string(Words), ": the ~w is held by the gripper.", [Q])
    ;   rests_on_(W, Q, Node, Label)
    ->  place_words_(W, Node, PW),
        format(string(Words), ": the ~w is ~w ~s.", [Q, Label, PW])
    ;   Words = "."
    ).

% feature_state_holds_(+W, +Node, +Adjective, -Holds, -Found): is slot4
% free (empty, vacant, unoccupied; occupied, full, taken): whether a part
% stands on, in or at the feature Node, and which.
feature_state_holds_(W, node(F, P), A, Holds, Found) :-
    F \== P,
    feature_state_word_(A, Want),
    (   resting_on_(W, node(F, P), R)
    ->  Occupied = true,
        format(string(Found), ": the ~w stands on the ~w of the ~w.",
               [R, F, P])
    ;   Occupied = false,
        format(string(Found), ": nothing stands on the ~w of the ~w.",
               [F, P])
    ),
    (   Want == occupied
    ->  Holds = Occupied
    ;   negate_(Occupied, Holds)
    ).

feature_state_word_(free, free).
feature_state_word_(empty, free).
feature_state_word_(vacant, free).
feature_state_word_(unoccupied, free).
feature_state_word_(occupied, occupied).
feature_state_word_(full, occupied).
feature_state_word_(taken, occupied).

prop_holds_(W, Facts, Q, A, Holds, Found) :-
    (   Q == gripper, memberchk(A, [empty, full])
    ->  held_parts_(W, Held),
        (   Held == []
        ->  Found = ": the gripper holds nothing.",
            Empty = true
        ;   words_list_(Held, HW),
            format(string(Found), ": the gripper holds the ~s.", [HW]),
            Empty = false
        ),
        (   A == empty
        ->  Holds = Empty
        ;   negate_(Empty, Holds)
        )
    ;   Q == gripper, memberchk(A, [open, opened, closed])
    ->  option(gripper(U), Facts, unknown),
        (   U == unknown
        ->  Holds = unknown,
            Found = ": the gripper's opening is not known yet."
        ;   (   U > 0
            ->  IsOpen = true
            ;   IsOpen = false
            ),
            (   A \== closed
            ->  Holds = IsOpen
            ;   negate_(IsOpen, Holds)
            ),
            gripper_words_(W, U, GW),
            format(string(Found), ": ~s.", [GW])
        )
    ;   A == fixed
    ->  (   world_arc(W, arc(node(w(Q), world), F1, t(at, _), _, _)),
            F1 == fixed
        ->  Holds = true,
            format(string(Found), ": the ~w is fixed to the table.", [Q])
        ;   Holds = false,
            Found = "."
        )
    ;   Holds = unknown,
        format(string(Found), ": I cannot tell whether it is ~w.", [A])
    ).

negate_(true, false).
negate_(false, true).

resting_on_one_of_(W, Nodes, Q) :-
    member(N, Nodes),
    resting_on_(W, N, Q),
    !.

% ---------------------------------------------------------------- counting

how_many_lines_(W, f(T, Adjs), [Line]) :-
    (   member(loc(Prep, P, _), Adjs),
        memberchk(Prep, [on, in, at, of]),
        catch(world_part_features(W, P, Fs0), _, fail),
        include([Fe]>>sub_atom(Fe, 0, _, _, T), Fs0, Ms0),
        Ms0 \== [],
        ( Prep \== of ; member(adj1(A), Adjs), feature_state_word_(A, _) )
    ->  % how many free slots are on the pallet: its features, by state
        (   member(adj1(A), Adjs),
            feature_state_word_(A, Want)
        ->  include([Fe]>>feature_in_state_(W, node(Fe, P), Want), Ms0, Ms),
            format(string(TW), "~w ~w", [A, T])
        ;   Ms = Ms0,
            TW = T
        ),
        count_words_(Ms, TW, Head, List),
        (   Prep == of
        ->  format(string(Line), "The ~w has ~s~s.", [P, Head, List])
        ;   length(Ms, N),
            is_are_(N, IsAre),
            format(string(Line), "There ~w ~s ~w the ~w~s.",
                   [IsAre, Head, Prep, P, List])
        )
    ;   memberchk(loc(of, P, _), Adjs)
    ->  (   catch(world_part_features(W, P, Fs), _, fail)
        ->  include([Fe]>>sub_atom(Fe, 0, _, _, T), Fs, Ms),
            count_words_(Ms, T, Head, List),
            format(string(Line), "The ~w has ~s~s.", [P, Head, List])
        ;   format(string(Line), "Cannot find the ~w in the world model",
                   [P])
        )
    ;   (   T == part
        ->  findall(Q, world_part_type(W, Q, _), Qs0)
        ;   findall(Q, world_part_type(W, Q, T), Qs0)
        ),
        (   memberchk(loc(Prep, O, OA), Adjs),
            \+ memberchk(O, [cell, world, world_model])
        ->  resolve_(W, f(O, OA), ONodes),
            include(resting_on_one_of_(W, ONodes), Qs0, Qs),
            format(string(Where), " ~w the ~w", [Prep, O])
        ;   Qs = Qs0,
            Where = ""
        ),
        length(Qs, N),
        is_are_(N, IsAre),
        count_words_(Qs, T, Head, List),
        format(string(Line), "There ~w ~s~s~s.", [IsAre, Head, Where, List])
    ).

feature_in_state_(W, Node, Want) :-
    (   resting_on_(W, Node, _)
    ->  Want == occupied
    ;   Want == free
    ).

% count_words_(+Items, +Noun, -Head, -List): "2 bolts", ": bolt1 and
% bolt2"; "no bolt", "".
count_words_([], T, Head, "") :-
    !,
    format(string(Head), "no ~ws", [T]).
count_words_(Items, T, Head, List) :-
    length(Items, N),
    (   N =:= 1
    ->  format(string(Head), "1 ~w", [T])
    ;   format(string(Head), "~d ~ws", [N, T])
    ),
    words_list_(Items, Ws),
    format(string(List), ": ~s", [Ws]).

is_are_(N, W) :-
    (   N =:= 1
    ->  W = is
    ;   W = are
    ).

% ---------------------------------------------------------------- resolution

% resolve_(+W, +F, -Nodes): the nodes F names in W (see the module
% comment); [] when none.
resolve_(W, f(N, Adjs), Nodes) :-
    (   \+ atom(N)
    ->  Nodes = []
    ;   memberchk(N, [gripper, robot, hand, arm, tool])
    ->  Nodes = [node(gripper, gripper)]
    ;   memberchk(N, [table, world])
    ->  Nodes = [node(world, world)]
    ;   memberchk(loc(of, P0, PA), Adjs)
    ->  resolve_(W, f(P0, PA), PNodes),
        findall(node(Fe, P), ( member(node(P, P), PNodes),
                               feature_named_(W, P, N, Adjs, Fe) ),
                Nodes)
    ;   world_part_type(W, N, _),
        \+ ( memberchk(ord(_), Adjs), world_part_type(W, _, N) )
    ->  Nodes = [node(N, N)]
    ;   findall(node(Q, Q), world_part_type(W, Q, N), Ns0),
        Ns0 \== []
    ->  (   memberchk(ord(K), Adjs)
        ->  sort(Ns0, Ns1),
            (   K == last
            ->  last(Ns1, Nd),
                Nodes = [Nd]
            ;   integer(K),
                nth1(K, Ns1, Nd)
            ->  Nodes = [Nd]
            ;   length(Ns1, Len),
                throw(error(tskmstr(no_such_instance(K, N, Len)), _))
            )
        ;   Nodes = Ns0
        )
    ;   world_node(W, node(N, world))
    ->  Nodes = [node(N, world)]
    ;   findall(node(N, P), ( world_part_type(W, P, _),
                              catch(world_part_features(W, P, Fs), _, fail),
                              memberchk(N, Fs) ),
                Nodes)
    ).

% A feature of P named N, or N with an ordinal (the second hole: hole2).
feature_named_(W, P, N, Adjs, Fe) :-
    catch(world_part_features(W, P, Fs), _, fail),
    (   memberchk(ord(K), Adjs)
    ->  include([F]>>sub_atom(F, 0, _, _, N), Fs, Ms),
        (   integer(K)
        ->  nth1(K, Ms, Fe)
        ;   K == last
        ->  last(Ms, Fe)
        )
    ;   memberchk(N, Fs),
        Fe = N
    ).

node_words_(node(F, P), Words) :-
    (   F == P
    ->  format(string(Words), "the ~w", [P])
    ;   P == world
    ->  format(string(Words), "the ~w", [F])
    ;   format(string(Words), "the ~w of the ~w", [F, P])
    ).

pairs_keys_([], []).
pairs_keys_([K-_|Ps], [K|Ks]) :-
    pairs_keys_(Ps, Ks).

% "a, b and c"
words_list_([], "nothing").
words_list_([W], S) :-
    !,
    format(string(S), "~w", [W]).
words_list_(Ws, S) :-
    append(Front, [Last], Ws),
    atomic_list_concat(Front, ', ', F),
    format(string(S), "~w and ~w", [F, Last]).

% ---------------------------------------------------------------- tasks

library_verbs_(none, []) :- !.
library_verbs_(Lib, Vs) :-
    task_library_verbs(Lib, Vs).

library_tasks_(none, _, []) :- !.
library_tasks_(Lib, V, Ts) :-
    task_library_verb_tasks(Lib, V, Ts).

task_lines_(Task, Lines0, Lines) :-
    task_english(Task, Ls),
    append(Ls, Lines, Lines0).

%!  task_english(+Task, -Lines) is det.
%
%   A taught task (task(Head, Body, VarNames), task_library.pl) in
%   English: "To insert the X into the Y:" and one line per step, each
%   variable named after the word it came from.
task_english(task(Head0, Body0, Names), [L1|Ls]) :-
    copy_term(Head0-Body0-Names, Head-Body-Names1),
    bind_names_(Names1),
    template_english(Head, H),
    format(string(L1), "To ~s:", [H]),
    exclude(==(!), Body, Steps),
    maplist([T, L]>>( template_english(T, E),
                      format(string(L), "  ~s.", [E]) ),
            Steps, Ls).

bind_names_([]).
bind_names_([N = V|Ns]) :-
    (   var(V)
    ->  atom_string(N, S),
        string_upper(S, U),
        atom_string(A, U),
        V = A
    ;   true
    ),
    bind_names_(Ns).

%!  template_english(+Template, -Text) is det.
%
%   A command template (doc/templates.md) as an English command:
%   com(v(move,[up]),f(disk,[]),f(inches,[adj2(10)]),nil) -> "move up the
%   disk 10 inches".  Unbound parts read as "something".
template_english(cond(S, Checks, Ts), Text) :-
    !,
    maplist(check_english_, Checks, Cs),
    atomic_list_concat(Cs, ' and ', C),
    maplist(template_english, Ts, Es),
    atomic_list_concat(Es, ', then ', E),
    format(string(Text), "~w ~w, ~w", [S, C, E]).
template_english(com(v(V, Advs), IO, DO, Plan), Text) :-
    !,
    words_(V, VW),
    maplist(words_, Advs, AWs),
    frame_english_(IO, IOW),
    frame_english_(DO, DOW),
    plan_english_(Plan, PW),
    exclude(==(''), [VW|AWs], Vs),
    exclude(==(''), [IOW, DOW, PW], Os),
    append(Vs, Os, All),
    atomic_list_concat(All, ' ', A),
    atom_string(A, Text).
template_english(T, Text) :-
    format(string(Text), "~q", [T]).

words_(W, A) :-
    (   var(W)
    ->  A = something
    ;   format(atom(A), "~w", [W])
    ).

check_english_(s(S, D, Adjs), A) :-
    (   D == not
    ->  Is = 'is not'
    ;   Is = is
    ),
    maplist(adj_english_, Adjs, Ws),
    atomic_list_concat(Ws, ' ', AW),
    format(atom(A), "the ~w ~w ~w", [S, Is, AW]).

frame_english_(nil, '') :- !.
frame_english_(F, '') :- var(F), !.
frame_english_(f(O, Adjs), A) :-
    !,
    partition(pre_adj_, Adjs, Pre, Post),
    maplist(adj_english_, Pre, PreWs),
    maplist(adj_english_, Post, PostWs),
    (   compound(O), \+ is_list(O)
    ->  vector_english_(O, OW),
        Det = ''
    ;   memberchk(adj2(_), Adjs)
    ->  words_(O, OW),
        Det = ''
    ;   words_(O, OW),
        (   Pre = [Q|_], memberchk(Q, [any, all, both])
        ->  Det = ''
        ;   Det = the
        )
    ),
    exclude(==(''), [Det|PreWs], Ws0),
    append(Ws0, [OW|PostWs], Ws),
    atomic_list_concat(Ws, ' ', A).
frame_english_(T, A) :-
    format(atom(A), "~q", [T]).

pre_adj_(A) :-
    \+ A = loc(_, _, _).

adj_english_(A, W) :-
    (   var(A)
    ->  W = something
    ;   adj_word_(A, W)
    ->  true
    ;   format(atom(W), "~q", [A])
    ).

adj_word_(adj1(W), W).
adj_word_(adj2(N), A) :- format(atom(A), "~w", [N]).
adj_word_(ord(last), last).
adj_word_(ord(N), A) :- integer(N), format(atom(A), "number ~d", [N]).
adj_word_(any, a).
adj_word_(all, all).
adj_word_(both, both).
adj_word_(other, other).
adj_word_(loc(P, O, A), W) :-
    frame_english_(f(O, A), FW),
    format(atom(W), "~w ~w", [P, FW]).

vector_english_(V, A) :-
    V =.. [_|Xs],
    atomic_list_concat(Xs, ',', X),
    format(atom(A), "(~w)", [X]).

plan_english_(nil, '') :- !.
plan_english_(P, '') :- var(P), !.
plan_english_(tskpln(S, P, G), A) :-
    maplist(items_english_, [S, P, G], Ws0),
    exclude(==(''), Ws0, Ws),
    atomic_list_concat(Ws, ' ', A).

items_english_(nil, '') :- !.
items_english_(L, '') :- var(L), !.
items_english_(Items, A) :-
    maplist(item_english_, Items, Ws),
    atomic_list_concat(Ws, ' ', A).

item_english_(Item, A) :-
    Item =.. [_, P, O|Rest],
    (   Rest = [Adjs]
    ->  frame_english_(f(O, Adjs), OW)
    ;   vector_english_(O, OW)
    ),
    prep_english_(P, PW),
    format(atom(A), "~w ~w", [PW, OW]).

prep_english_(rel(D, clearance), A) :-
    !,
    rel_words_(D, A).
prep_english_(rel(D, dist(N, U)), A) :-
    !,
    rel_words_(D, DW),
    format(atom(A), "~w ~w ~w", [N, U, DW]).
prep_english_(P, A) :-
    words_(P, A).

rel_words_(left_of, 'left of') :- !.
rel_words_(right_of, 'right of') :- !.
rel_words_(in_front_of, 'in front of') :- !.
rel_words_(between, 'between') :- !.
rel_words_(D, D).

prolog:message(error(tskmstr(no_such_instance(K, N, Len)), _)) -->
    { ordinal_word_(K, OW) },
    (   { Len =:= 1 }
    ->  [ 'There is no ~w ~w: the cell has one ~w'-[OW, N, N] ]
    ;   [ 'There is no ~w ~w: the cell has ~d'-[OW, N, Len] ]
    ).

ordinal_word_(2, second) :- !.
ordinal_word_(3, third) :- !.
ordinal_word_(4, fourth) :- !.
ordinal_word_(5, fifth) :- !.
ordinal_word_(K, K).

% which slots (of the pallet) are free / empty / full: the numbered
% features of that stem (slot1 ...) of the part named, or of every part
% that has them, and whether a part rests on or in each.
which_lines_(W, f(N, A), Adjs, Lines) :-
    (   Adjs = [adj1(Adj)],
        which_state_(Adj, State)
    ->  (   memberchk(loc(of, P0, _), A)
        ->  Ps = [P0]
        ;   findall(P, world_part_type(W, P, _), Ps)
        ),
        findall(P-Fs, ( member(P, Ps),
                        catch(world_part_features(W, P, Fs0), _, fail),
                        stem_features_(N, Fs0, Fs),
                        Fs \== [] ),
                PFs),
        (   PFs == []
        ->  format(string(L), "No part has a ~w.", [N]),
            Lines = [L]
        ;   maplist(which_part_line_(W, State, N), PFs, Lines)
        )
    ;   Adjs = [adj1(Adj)|_]
    ->  format(string(L), "I can say which are free (empty) or full, not \c
                           which are ~w.", [Adj]),
        Lines = [L]
    ;   Lines = ["I can say which are free (empty) or full."]
    ).

which_state_(free, free).
which_state_(empty, free).
which_state_(full, taken).

stem_features_(Stem, Fs0, Fs) :-
    findall(I-F, ( member(F, Fs0),
                   atom_concat(Stem, D, F),
                   atom_number(D, I),
                   integer(I) ), Ps0),
    keysort(Ps0, Ps),
    pairs_values(Ps, Fs).

which_part_line_(W, State, N, P-Fs, Line) :-
    partition([F]>>( resting_on_(W, node(F, P), _) ), Fs, Taken, Free),
    (   State == free
    ->  Sel = Free, Word = free
    ;   Sel = Taken, Word = 'taken'
    ),
    (   Sel == []
    ->  format(string(Line), "No ~w of the ~w is ~w.", [N, P, Word])
    ;   words_list_(Sel, SW),
        capitalised(Word, CW),
        format(string(Line), "~s on the ~w: ~s.", [CW, P, SW])
    ).
