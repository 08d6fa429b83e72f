/*  The semantic processor (thesis 5.4): parse tree to command templates.

    The slot-filler of 5.4, done by one pure traversal of the parse tree
    (6.1.2 recommends unification over the thesis's asserted register
    stacks): each clause of a sentence is reduced to its verbs, adverbs,
    indirect and direct objects, prepositional items and conditions, which
    are then distributed into templates (5.4.2).  The forms are documented
    in doc/templates.md.
*/
:- module(semantics,
          [ sentence_templates/2,      % +Text, -Templates
            sentence_templates/3,      % +Text, -Templates, +Options
            tree_templates/4,          % +Tree, +Context0, -Templates, -Context
            command_templates/5,       % +Options, +Text, +Context0,
                                       % -Templates, -Context
            template_readings/2,       % +Templates, -Readings
            template_first_reading/2,  % +Templates, -Reading
            sentence_readings/3,       % +Text, -Readings, +Options
            placement_verb/1,          % ?Verb
            manner_adverb/1            % ?Adverb
          ]).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(error)).
:- use_module(library(option)).
:- use_module(library(pairs)).
:- use_module(parser).

/** <module> Semantic processor

Templates (figure 5.17; doc/templates.md):

    com(v(Verb, Advs), IO, DO, TaskPlan)
    IO, DO    f(Object, Adjs) | nil
    TaskPlan  tskpln(Srcs, Paths, Goals) | nil   (an empty list is nil)
    Src       src(from, Object, Adjs) | src1(from, Vector)
    Path      pth(Prep, Object, Adjs) | pth1(Prep, Vector)
    Goal      gl(Prep, Object, Adjs)  | gl1(Prep, Vector)
    Adj       loc(Prep, Object, Adjs) | adj1(Word) | adj2(Number)
    Object    a word (atom) or a Vector
    Vector    dim1(X) | dim2(X,Y) | dim3(X,Y,Z) | dim6(..6..) | dim7(..7..)
    cond(SubConj, Checks, Templates)   a clause under 'if' / 'until' ...
    Check     s(Subject, is | not, Adjs)

A Context is the list of frames f(Object, Adjs) most recently named as
objects (the referents of `it` and `them`); [] when there is none (`none`
is accepted for [] as input).
*/

%!  sentence_templates(+Text, -Templates) is det.
%
%   As sentence_templates(Text, Templates, []).
%   @error as sentence_templates/3.
sentence_templates(Text, Templates) :-
    sentence_templates(Text, Templates, []).

%!  sentence_templates(+Text, -Templates, +Options) is det.
%
%   Parse Text and give its command templates, in execution order.
%   Options are those of parse_command/3 and context(Context0), the
%   referents of pronouns from the previous command (default []).
%   @error the errors of parse_command/3 and tree_templates/4.
sentence_templates(Text, Templates, Options) :-
    must_be(list, Options),
    option(context(C0), Options, []),
    parse_command(Text, Tree, Options),
    tree_templates(Tree, C0, Templates, _).

%!  tree_templates(+Tree, +Context0, -Templates, -Context) is det.
%
%   Templates of a parse tree (from parse_command/2,3).  Context0 holds
%   the referents left by the previous command, Context those left by this
%   one (the last group of objects it named).
%   @error tskmstr(unresolved_pronoun(Word)) when `it`/`them` refers to
%          nothing; tskmstr(unsupported(What)) for a legal construct with
%          no meaning here (a condition with a transitive verb, a
%          predicate nominative); tskmstr(unattached(What)) for a
%          locative or adjective with no noun to modify.
%   @error type_error(tskmstr_parse_tree, Tree) for a term that is no
%          parse tree of the command grammar; type_error(list, Context0).
tree_templates(Tree, C00, Templates, C) :-
    (   compound(Tree),
        functor(Tree, F, 1),
        memberchk(F, [commands, question])
    ->  true
    ;   type_error(tskmstr_parse_tree, Tree)
    ),
    (   C00 == none
    ->  C0 = []
    ;   must_be(list, C00),
        C0 = C00
    ),
    sentence_templates_(Tree, C0, C, Templates).

sentence_templates_(commands(Stream), C0, C, Templates) :-
    stream_templates_(Stream, C0, C, Templates0, []),
    maplist(own_direction_, Templates0, Templates1),
    maplist(display_question_, Templates1, Templates2),
    maplist(near_goal_, Templates2, Templates3),
    plural_goal_pairs_(Templates3, Templates).

sentence_templates_(question(Q), C0, C, [question(Term)]) :-
    question_(Q, C0, C, Term).

% Nearness in a goal (issue 13): 'put the nut on the bolt nearest to
% the plate', 'move the gripper to the slot closest to the nut', 'put
% bolt1 in the free slot nearest to the nut': a goal (or, after a
% placement verb with no goal, the direct object's last locative in or
% on) followed by the goal beside X (next to, nearest to, closest to)
% is one goal, the frame nearest to X: its adjectives get loc(near, X,
% XA) (frames.pl).  Not the table ('set the disk down on the table next
% to the plate' keeps beside).
near_goal_(T0, T) :-
    (   T0 = com(V, IO, DO, tskpln(S, P, Goals0)),
        is_list(Goals0),
        append(Before, [gl(G, Y, YA), gl(rel(beside, clearance), X, XA)
                       |After], Goals0),
        memberchk(G, [to, onto, into]),
        near_goal_noun_(Y),
        is_list(YA)
    ->  append(YA, [loc(near, X, XA)], YA1),
        append(Before, [gl(G, Y, YA1)|After], Goals),
        T = com(V, IO, DO, tskpln(S, P, Goals))
    ;   T0 = com(v(V, A), IO, f(O, OA0),
                 tskpln(nil, nil, [gl(rel(beside, clearance), X, XA)])),
        placement_verb(V),
        is_list(OA0),
        append(OA, [loc(Prep, Y, YA)], OA0),
        placement_goal_(Prep, G),
        near_goal_noun_(Y),
        is_list(YA)
    ->  append(YA, [loc(near, X, XA)], YA1),
        T = com(v(V, A), IO, f(O, OA), tskpln(nil, nil, [gl(G, Y, YA1)]))
    ;   T = T0
    ).

near_goal_noun_(Y) :-
    atom(Y),
    Y \== (table),
    \+ agent_word_(Y).

% A plural goal of several parts named one by one ('put the nut and
% the t_section on them', them the bolts; 'put bolt3 and bolt4 onto both
% bolts'): the K-th of the N parts to the K-th instance, respectively:
% the goal's frame gets respectively(K, N) after its quantity marker
% (frames.pl, distribute_template/4, refuses N parts and another count
% of instances naming both).  A run of two or more templates with one
% verb, each a part of its own and the same one-goal plan, and no other
% template of that verb in the command.
plural_goal_pairs_(Ts0, Ts) :-
    (   append(Pre, [T1|Rest0], Ts0),
        goal_pair_key_(T1, Key),
        goal_run_(Rest0, Key, Run, Rest),
        Run \== [],
        Key = key(V, _, _, _, _, _, _, _),
        \+ ( member(T, Pre), T = com(v(V, _), _, _, _) ),
        \+ ( member(T, Rest), T = com(v(V, _), _, _, _) )
    ->  length(Run, N0),
        N is N0 + 1,
        numlist(1, N, Ks),
        maplist(goal_pair_mark_(N), Ks, [T1|Run], Marked),
        plural_goal_pairs_(Rest, Rest1),
        append([Pre, Marked, Rest1], Ts)
    ;   Ts = Ts0
    ).

goal_run_([T|Ts], Key, [T|Run], Rest) :-
    goal_pair_key_(T, K),
    K =@= Key,
    !,
    goal_run_(Ts, Key, Run, Rest).
goal_run_(Ts, _, [], Ts).

goal_pair_key_(com(v(V, A), IO, f(O, OA), tskpln(S, P, [gl(G, Y, [M|YA])])),
               key(V, A, IO, S, P, G, Y, [M|YA])) :-
    atom(O),
    \+ agent_word_(O),
    is_list(OA),
    \+ memberchk(all, OA),
    \+ memberchk(both, OA),
    \+ memberchk(adj2(_), OA),
    memberchk(G, [to, onto, into]),
    memberchk(M, [all, both]),
    \+ memberchk(respectively(_, _), YA).

goal_pair_mark_(N, K, com(V, IO, DO, tskpln(S, P, [gl(G, Y, [M|YA])])),
                com(V, IO, DO, tskpln(S, P, [gl(G, Y, [M, respectively(K, N)
                                                       |YA])]))).


% A command of a display verb (list, show, display: 'list the parts',
% 'show me the world') is a question: the world keyword's listing
% (`world`) for the world, the cell or the world model, the taught tasks
% and the primitives (`abilities`) for tasks, else the parts listed
% (`list(F)`).  Any other template is kept.
display_question_(T0, T) :-
    (   T0 = com(v(V, []), IO, f(N, A), nil),
        memberchk(V, [list, show, display]),
        IO == nil,
        atom(N)
    ->  (   memberchk(N, [world, world_model, cell, scene])
        ->  T = question(world)
        ;   memberchk(N, [task, command, verb])
        ->  T = question(abilities)
        ;   list_term_(f(N, A), Q),
            T = question(Q)
        )
    ;   T = T0
    ).

% A clause keeps its own direction: 'move up 1 inch and down 2 inches'
% gives the verb's particle (up) to both clauses, and the second has
% its own (down).  Of several direction words in one template, the last
% (the clause's own) is kept; a template cannot move two ways at once.
own_direction_(T0, T) :-
    (   T0 = com(v(V, Advs0), IO, DO, P),
        is_list(Advs0),
        include(direction_adverb_, Advs0, [_, _|_])
    ->  last_direction_(Advs0, Advs),
        T = com(v(V, Advs), IO, DO, P)
    ;   T = T0
    ).

last_direction_(Advs0, Advs) :-
    include(direction_adverb_, Advs0, Dirs),
    last(Dirs, Keep),
    exclude([A]>>( direction_adverb_(A), A \== Keep ), Advs0, Advs).

direction_adverb_(A) :-
    memberchk(A, [up, down, left, right, forward, forwards, backward,
                  backwards, back]).
%!  command_templates(+Options, +Text, +Context0, -Templates, -Context) is det.
%
%   Parse Text and give its templates, pronouns resolved against Context0
%   (a list of frames, or `none`).  Options as parse_command/3.  The
%   templates of the first parse only: the REPL's parse service
%   (prolog/repl/parse_service.pl) tries the other parses when the
%   first has no meaning.
%   @error as parse_command/3 and tree_templates/4.
command_templates(Options, Text, C0, Templates, C) :-
    must_be(list, Options),
    parse_command(Text, Tree, Options),
    tree_templates(Tree, C0, Templates, C).

%!  placement_verb(?Verb) is nondet.
%
%   The placement verbs: after them 'on X' may be the goal 'onto X'
%   (template_readings/2).  Data: put, place, set, stack, lay, stand
%   (stack, lay and stand are not in the built-in dictionary; taught, they
%   read the same way).
placement_verb(put).
placement_verb(place).
placement_verb(set).
placement_verb(stack).
placement_verb(lay).
placement_verb(stand).
placement_verb(drop).

%!  manner_adverb(?Adverb) is nondet.
%
%   The manner adverbs (slowly, gently, quickly, carefully, firmly): they
%   stay in a template's adverb list, v(move, [slowly, up]); the executor
%   maps each to a speed or refuses it naming the word.
manner_adverb(slowly).
manner_adverb(gently).
manner_adverb(quickly).
manner_adverb(carefully).
manner_adverb(firmly).

%!  template_readings(+Templates, -Readings) is det.
%
%   Readings is the list of readings of Templates (each a list of
%   templates), Templates itself first.  A template of a placement verb
%   with no task plan whose direct object's last adjective is a locative
%   'on X' ('place the nut on the plate': the nut that is on the plate)
%   has a second reading, the goal 'onto X':
%
%       com(v(place,[]),nil,f(nut,[loc(on,plate,[])]),nil)
%       com(v(place,[]),nil,f(nut,[]),tskpln(nil,nil,[gl(onto,plate,[])])
%
%   (one reading per combination when several templates have two).  A
%   move of a part to a goal ('move bolt2 to slot5') has the second
%   reading put (to as onto): carried there.  A
%   move of the gripper `to` a frame has the second reading `onto` it:
%   to is the gripper's frame on the frame (a grasp_point), onto its
%   approach, pointing at the frame (the top of the nut, a hole).  The
%   resolver tries them in order and asks when more than one resolves.
%   @error type_error(list, Templates).
template_readings(Ts, Readings) :-
    must_be(list, Ts),
    findall(Rs, ( maplist(template_reading_, Ts, Rs0),
                  plural_goal_pairs_(Rs0, Rs) ), Readings0),
    list_to_set(Readings0, Readings).

%!  template_first_reading(+Templates, -Reading) is det.
%
%   Reading is the first of template_readings/2 (Templates as said, the
%   plural goals paired), without the others: the session plans it
%   first, and looks for the others only when it does not plan.
%   @error type_error(list, Templates).
template_first_reading(Ts, Reading) :-
    must_be(list, Ts),
    plural_goal_pairs_(Ts, Rs),
    copy_term(Rs, Reading).             % a copy, as findall/3's

template_reading_(T, T).
template_reading_(com(v(V, A), IO, f(O, Adjs), nil),
                  com(v(V, A), IO, f(O, Adjs1),
                      tskpln(nil, nil, [gl(G, X, XA)]))) :-
    placement_verb(V),
    append(Adjs1, [loc(P, X, XA)], Adjs),
    placement_goal_(P, G).
template_reading_(com(v(move, A), nil, f(X, XA), tskpln(S, P, [gl(G0, Y, YA)])),
                  com(v(put, A), nil, f(X, XA), tskpln(S, P, [gl(G, Y, YA)]))) :-
    % 'move bolt2 to slot5': a part moved to a place is carried there
    % (picked up first when it is not held: the standard put)
    atom(X),
    \+ agent_word_(X),
    ( S == nil ; S == [] ),
    ( P == nil ; P == [] ),
    atom(Y),
    move_put_goal_(G0, G).
template_reading_(com(v(move, A), nil, DO, tskpln(S, P, Goals0)),
                  com(v(move, A), nil, DO, tskpln(S, P, Goals))) :-
    (   DO == nil
    ->  true
    ;   DO = f(G, _),
        agent_word_(G)
    ),
    append(Before, [gl(to, X, XA)], Goals0),
    atom(X),
    X \== (table),
    append(Before, [gl(onto, X, XA)], Goals).
template_reading_(com(v(V, A), IO, f(O, OA),
                      tskpln(nil, nil, [gl(rel(beside, clearance), X, XA)])),
                  com(v(V, A), IO, f(O, OA1), nil)) :-
    % 'pick up the bolt next to the nut': the bolt nearest to the nut
    % (a verb that takes no goal: not move, go or a placement verb)
    atom(O),
    \+ agent_word_(O),
    \+ memberchk(V, [move, go]),
    \+ placement_verb(V),
    atom(X),
    append(OA, [loc(near, X, XA)], OA1).
template_reading_(cond(S, Cs, Ts), cond(S, Cs, Ts1)) :-
    maplist(template_reading_, Ts, Ts1),
    Ts1 \== Ts.

move_put_goal_(to, onto).
move_put_goal_(onto, onto).
move_put_goal_(into, into).
move_put_goal_(rel(D, Dist), rel(D, Dist)).

placement_goal_(on, onto).
placement_goal_(in, into).

%!  sentence_readings(+Text, -Readings, +Options) is det.
%
%   Every reading of Text: the templates of each parse tree
%   (parse_command_all/3, in its order), each expanded by
%   template_readings/2, without duplicates.  The first reading is
%   sentence_templates/3's when the first parse has templates.  Trees
%   whose templates raise an error are left out; when all do, the first
%   tree's error is raised.  Options: those of parse_command_all/3 and
%   context(C0).
%   @error as parse_command_all/3 and tree_templates/4.
sentence_readings(Text, Readings, Options) :-
    must_be(list, Options),
    option(context(C0), Options, []),
    parse_command_all(Text, Trees, Options),
    findall(R, ( member(Tree, Trees),
                 catch(tree_templates(Tree, C0, Ts, _), _, fail),
                 template_readings(Ts, Rs),
                 member(R, Rs) ),
            Readings0),
    (   Readings0 == []
    ->  Trees = [Tree1|_],
        tree_templates(Tree1, C0, _, _),
        Readings = []
    ;   list_to_set(Readings0, Readings)
    ).

stream_templates_(stream_more(Cmd, _, Rest), C0, C, Ts0, Ts) :-
    command_templates_(Cmd, C0, C1, Ts0, Ts1),
    stream_templates_(Rest, C1, C, Ts1, Ts).
stream_templates_(stream_end(Cmd, period), C0, C, Ts0, Ts) :-
    command_templates_(Cmd, C0, C, Ts0, Ts).

command_parts_(command_pre_post(M1, I, M2), some(M1), I, some(M2)).
command_parts_(command_pre(M1, I), some(M1), I, none).
command_parts_(command_post(I, M2), none, I, some(M2)).
command_parts_(command(I), none, I, none).

% One clause: collect, attach locatives, distribute (5.4.2).
% A pronoun in the modifiers after the predicate refers to what was named
% before this clause's objects ('find the nut.' 'move the gripper to it':
% the nut, not the gripper).
% Adverbs: those of the clause's modifiers and indirect objects go to
% every verb; a verb's particle ('pick up') to its verb; those inside a
% direct object ('up 1 inch and down 1 inch') to the commands on that
% object, a direct object with none taking those of the one before it
% ('up 5 inches and 3 inches').
command_templates_(Cmd, C0, C, Ts0, Ts) :-
    command_parts_(Cmd, Pre, Imp, Post),
    opt_mod_items_(Pre, C0, C1, PreItems),
    imp_pred_(Imp, C1, _, Verbs, VerbAdjs, Elems, ImpAdvs),
    opt_mod_items_(Post, C1, _, PostItems),
    append([PreItems, Elems, PostItems], Seq00),
    group_goals_check_(Seq00, Seq0),
    placement_locatives_(Verbs, Seq0, Seq0a),
    attach_locatives_(Seq0a, Seq1),
    measure_into_goal_(Seq1, Seq),
    seq_frames_(Seq, IOs0, DOs0, Owns0),
    inherit_advs_(Owns0, [], Owns),
    add_verb_adjs_(VerbAdjs, IOs0, DOs0, IOs, DOs),
    items_advs_(PreItems, PreAdvs),
    items_advs_(PostItems, PostAdvs),
    pairs_keys_values(DOOwns, DOs, Owns),
    seq_plans_(Seq, Plans),
    distribute_(IOs, DOOwns, Plans, PreAdvs-ImpAdvs-PostAdvs, Verbs, Coms),
    conds_(PreItems, PostItems, Conds),
    wrap_conds_(Conds, Coms, Wrapped),
    append(Wrapped, Ts, Ts0),
    clause_context_(IOs, DOs, Seq, C1, C).

% The referents a clause leaves: its direct objects, else its indirect
% objects; a measure (a frame with a number: 5 inches, 90 degrees) is
% never a referent ('Move the box up 5 inches and move it ...': it = box).
% The gripper (robot, hand, tool) is the moving object, not a part: when
% it is the only object, the objects of the clause's source, path and
% goal phrases are the referents ('move the gripper to the nut': it = the
% nut), else what was named before ('close the gripper': it stays the
% nut); with nothing named before, the gripper ('open the gripper and
% close it').
clause_context_(IOs, DOs, Seq, C0, C) :-
    exclude(measure_frame_, DOs, DOs1),
    exclude(measure_frame_, IOs, IOs1),
    (   DOs1 \== []
    ->  Cands = DOs1
    ;   Cands = IOs1
    ),
    (   Cands \== [],
        \+ maplist(agent_frame_, Cands)
    ->  C = Cands
    ;   plan_frames_(Seq, Fs),
        Fs \== []
    ->  C = Fs
    ;   Cands \== [],
        C0 == []
    ->  C = Cands
    ;   C = C0
    ).

% group_goals_check_(+Seq0, -Seq): Seq0 without its group_goals markers
% (a goal whose object is `them` naming several frames); such a goal is
% refused when a part other than the gripper is the one moved ('put the
% jug next to them': one jug cannot go next to each).
group_goals_check_(Seq0, Seq) :-
    (   selectchk(group_goals, Seq0, Seq1)
    ->  exclude(==(group_goals), Seq1, Seq),
        (   member(frame(do, F, _), Seq),
            \+ measure_frame_(F),
            \+ agent_frame_(F),
            F = f(Part, _)
        ->  findall(G, ( member(prep(gl, Item), Seq),
                         Item =.. [_, _, G, _],
                         atom(G) ), Gs),
            throw(error(tskmstr(unsupported(one_part_group_goal(Part, Gs))),
                        _))
        ;   true
        )
    ;   Seq = Seq0
    ).

agent_frame_(f(W, _)) :-
    agent_word_(W).

agent_word_(gripper).
agent_word_(robot).
agent_word_(hand).
agent_word_(tool).
agent_word_(arm).
agent_word_(palm).

% The parts named by the clause's source, path and goal phrases (a
% feature of a part, the part: 'to the grasp_point of the disk': it = the
% disk).
plan_frames_(Seq, Fs) :-
    findall(F, ( member(prep(_, Item), Seq),
                 Item =.. [_, _, O, A],
                 atom(O),
                 (   A = [loc(of, P, PA)|_]
                 ->  F = f(P, PA)
                 ;   F = f(O, A)
                 ) ),
            Fs).

measure_frame_(f(_, Adjs)) :-
    memberchk(adj2(_), Adjs).

is_frame_(Tag, frame(Tag, _, _)).

% seq_frames_(+Seq, -IOs, -DOs, -Owns): the frames of the indirect and
% direct objects, and each direct object's own adverbs.
seq_frames_([], [], [], []).
seq_frames_([E|Es], IOs, DOs, Owns) :-
    (   E = frame(io, F, _)
    ->  IOs = [F|IOs1],
        seq_frames_(Es, IOs1, DOs, Owns)
    ;   E = frame(do, F, Own)
    ->  DOs = [F|DOs1],
        Owns = [Own|Owns1],
        seq_frames_(Es, IOs, DOs1, Owns1)
    ;   seq_frames_(Es, IOs, DOs, Owns)
    ).

% placement_locatives_(+Verbs, +Seq0, -Seq): after a placement verb, a
% locative after several direct objects describes each of them ('put
% bolt1 and bolt2 back on the pallet'), so that each has the goal
% reading (template_readings/2).
placement_locatives_(Verbs, Seq0, Seq) :-
    (   member(V-_, Verbs),
        placement_verb(V),
        append(Front, [loc(Locs)|Back], Seq0),
        \+ memberchk(frame(_, _, _), Back),
        include(is_frame_(do), Front, [_, _|_])
    ->  maplist(add_locs_do_(Locs), Front, Front1),
        append(Front1, Back, Seq)
    ;   Seq = Seq0
    ).

add_locs_do_(Locs, E0, E) :-
    (   E0 = frame(do, f(O, A0), Own)
    ->  nest_in_adjs_(Locs, A0, A),
        E = frame(do, f(O, A), Own)
    ;   E = E0
    ).

inherit_advs_([], _, []).
inherit_advs_([A0|As0], Prev, [A|As]) :-
    (   A0 == []
    ->  A = Prev
    ;   A = A0
    ),
    inherit_advs_(As0, A, As).

% distribute_: every IO, every DO, every plan, then every verb: all
% operations on one object are done before the next (5.4.2).  Verbs are
% Verb-Particles.
distribute_(IOs, DOOwns, Plans, Pre-Imp-Post, Verbs, Coms) :-
    or_nil_(IOs, IOs1),
    (   DOOwns == []
    ->  DOs1 = [nil-[]]
    ;   DOs1 = DOOwns
    ),
    maplist(verb_advs_(Pre, Imp), Verbs, VAs),
    maplist(own_advs_(Post), DOs1, DOAs),
    length(DOAs, NDOs),
    length(Plans, NPlans),
    together_check_(Verbs, VAs, DOAs),
    (   IOs1 = [IO], DOAs = [DO-OwnPost], Plans = [P], VAs = [V-VA]
    ->  append(VA, OwnPost, Advs),
        Coms = [com(v(V, Advs), IO, DO, P)]
    ;   DOAs = [f(O, [M|A])-OwnPost],
        memberchk(M, [all, both]),
        NPlans >= 2,
        respectively_reading_(Verbs, Plans)
    ->  % 'put both bolts into slot4 and into slot5': the K-th instance
        % with the K-th plan (frames.pl, distribute_template/4)
        findall(com(v(V, Advs), IO, f(O, [M, respectively(K, NPlans)|A]),
                    P),
                ( member(IO, IOs1), nth1(K, Plans, P),
                  member(V-VA, VAs), append(VA, OwnPost, Advs) ),
                Coms)
    ;   NDOs >= 2,
        NPlans >= 2,
        \+ memberchk(nil-_, DOAs),
        respectively_reading_(Verbs, Plans)
    ->  (   NDOs =:= NPlans
        ->  respectively_(IOs1, DOAs, Plans, VAs, Coms)
        ;   throw(error(tskmstr(unsupported(respectively(NDOs, NPlans))),
                        _))
        )
    ;   DOAs = [f(O, A)-_],
        atom(O),
        \+ agent_word_(O),
        \+ memberchk(adj2(_), A),
        \+ memberchk(all, A),
        \+ memberchk(both, A),
        NPlans >= 2,
        member(V-_, Verbs),
        placement_verb(V),
        forall(member(P, Plans),
               ( P = tskpln(_, _, [gl(Prep, _, _)]),
                 memberchk(Prep, [onto, into]) ))
    ->  % 'put the nut into slots 4 and 5': one part, one place
        throw(error(tskmstr(unsupported(one_part_goals(O, NPlans))), _))
    ;   distribute_all_(IOs1, DOAs, Plans, VAs, Coms)
    ).

% together_check_(+Verbs, +VAs, +DOAs): 'pick up both bolts at once'
% (together, simultaneously) is refused: the gripper holds one part at
% a time.  Several direct objects, or a plural one, with such an adverb.
together_check_(Verbs, VAs, DOAs) :-
    (   nth1(I, VAs, V0-Advs),
        (   member(A, Advs)
        ;   member(_-Own, DOAs),
            member(A, Own)
        ),
        together_adverb_(A)
    ->  nth1(I, Verbs, V0-Part),
        atomic_list_concat([V0|Part], ' ', V),
        findall(O, ( member(f(O, Adjs)-_, DOAs),
                     \+ memberchk(adj2(_), Adjs) ), Os0),
        (   Os0 = [O1],
            member(f(O1, Adjs1)-_, DOAs),
            ( memberchk(all, Adjs1) ; memberchk(both, Adjs1) )
        ->  atom_concat(O1, s, Os1),
            Os = [Os1]
        ;   Os = Os0
        ),
        (   ( Os0 = [_, _|_] ; Os0 \== Os )
        ->  throw(error(tskmstr(unsupported(together(V, A, Os))), _))
        ;   true
        )
    ;   true
    ).

together_adverb_(together).
together_adverb_(simultaneously).
together_adverb_(once).

% The respectively reading: a placement verb ('put the box and the disk
% in the pallet and in the tray'), or every plan one placing goal (onto,
% into).  Otherwise several goals are stops on the way of every object
% (5.4.2: 'Move the jug and pot to the glazer, to the drier and to the
% kiln').
respectively_reading_(Verbs, Plans) :-
    (   member(V-_, Verbs),
        placement_verb(V)
    ->  true
    ;   forall(member(P, Plans),
               ( P = tskpln(_, _, [gl(Prep, _, _)]),
                 memberchk(Prep, [onto, into]) ))
    ).

% respectively_: as many direct objects as plans ('move the box and the
% disk onto the pallet and onto the tray'): the K-th object with the
% K-th plan, in order.
respectively_(IOs1, DOAs, Plans, VAs, Coms) :-
    pairs_keys_values(DOPs, DOAs, Plans),
    findall(com(v(V, Advs), IO, DO, P),
            ( member(IO, IOs1), member((DO-OwnPost)-P, DOPs),
              member(V-VA, VAs),
              append(VA, OwnPost, Advs) ),
            Coms).

distribute_all_(IOs1, DOAs, Plans, VAs, Coms) :-
    findall(com(v(V, Advs), IO, DO, P),
            ( member(IO, IOs1), member(DO-OwnPost, DOAs),
              member(P, Plans), member(V-VA, VAs),
              append(VA, OwnPost, Advs) ),
            Coms).

verb_advs_(Pre, Imp, V-Part, V-Advs) :-
    append(Part, Imp, A0),
    append(Pre, A0, Advs).

own_advs_(Post, DO-Own, DO-Advs) :-
    append(Own, Post, Advs).

% measure_into_goal_(+Seq0, -Seq): '2 inches above the disk': the first
% relative goal without a distance takes the first direct object that is
% a bare measure (a noun with only a number) as its distance (and so do
% the later goals of that direction without one); when no
% direct object is left, the indirect objects become the direct ones
% ('move the gripper 2 inches above the disk': the gripper moves).
measure_into_goal_(Seq0, Seq) :-
    (   ( memberchk(prep(gl, gl(rel(_, clearance), _, _)), Seq0)
        ; memberchk(prep(gl, gl1(rel(_, clearance), _)), Seq0)
        ),
        append(B1, [prep(gl, G0)|A1], Seq0),
        rel_clearance_(G0, Dir, G, Dist),
        append(B0, [frame(do, f(U, [adj2(N)]), _)|A0], B1)
    ->  Dist = dist(N, U),
        maplist(same_rel_dist_(Dir, Dist), A1, A2),
        append([B0, A0, [prep(gl, G)|A2]], Seq1),
        (   memberchk(frame(do, _, _), Seq1)
        ->  Seq = Seq1
        ;   maplist(io_to_do_, Seq1, Seq)
        ),
        Dir = Dir
    ;   Seq = Seq0
    ).

rel_clearance_(gl(rel(D, clearance), O, A), D, gl(rel(D, Dist), O, A), Dist).

rel_clearance_(gl1(rel(D, clearance), V), D, gl1(rel(D, Dist), V), Dist).

% The later goals of the same direction without a distance take it too
% ('2 inches above them', one goal per frame of them).
same_rel_dist_(Dir, Dist, I0, I) :-
    (   I0 = prep(gl, gl(rel(D, clearance), O, A)),
        D == Dir
    ->  I = prep(gl, gl(rel(D, Dist), O, A))
    ;   I = I0
    ).

io_to_do_(E0, E) :-
    (   E0 = frame(io, F, Own)
    ->  E = frame(do, F, Own)
    ;   E = E0
    ).

or_nil_([], [nil]) :- !.
or_nil_(L, L).

wrap_conds_([], Coms, Coms).
wrap_conds_([cond(S, Checks)|Cs], Coms, [cond(S, Checks, Inner)]) :-
    wrap_conds_(Cs, Coms, Inner).

conds_(Pre, Post, Conds) :-
    append(Pre, Post, Items),
    include(is_cond_, Items, Conds).

is_cond_(cond(_, _)).

items_advs_(Items, Advs) :-
    convlist(item_adv_, Items, Advs).

item_adv_(adv(A), A).

% Adjectives of the verb phrase (VERB ADJ, or the ADJ after the direct
% object) complement the direct objects, else the indirect objects.
add_verb_adjs_([], IOs, DOs, IOs, DOs) :- !.
add_verb_adjs_(Adjs, IOs, DOs0, IOs, DOs) :-
    DOs0 \== [],
    !,
    maplist(frame_add_adjs_(Adjs), DOs0, DOs).
add_verb_adjs_(Adjs, IOs0, [], IOs, []) :-
    IOs0 \== [],
    !,
    maplist(frame_add_adjs_(Adjs), IOs0, IOs).
add_verb_adjs_([A|_], _, _, _, _) :-
    throw(error(tskmstr(unattached(A)), _)).

frame_add_adjs_(More, f(O, A0), f(O, A)) :-
    append(A0, More, A).

% ---------------------------------------------------------------- verbs

imp_pred_(imp_io_do(CVP, IObj, DObj), C0, C, Vs, VAdjs, Elems, Advs) :-
    verb_phrase_(CVP, Vs, VAdjs),
    objects_(IObj, io, C0, C1, IOs, Advs1),
    objects_(DObj, do, C1, C, DOs, Advs2),
    append(Advs1, Advs2, Advs),
    append(IOs, DOs, Elems).
imp_pred_(imp_do_adj(CVP, DObj, Adj), C0, C, Vs, VAdjs, Elems, Advs) :-
    verb_phrase_(CVP, Vs, VAdjs0),
    (   Adj = adj_number(real(N))
    ->  pairs_keys(Vs, Verbs),
        verbs_unit_kind(Verbs, Kind),
        throw(error(tskmstr(missing_unit(N, Kind)), _))
    ;   true
    ),
    objects_(DObj, do, C0, C, Elems, Advs),
    adj_(Adj, A),
    append(VAdjs0, [A], VAdjs).
imp_pred_(imp_do(CVP, DObj), C0, C, Vs, VAdjs, Elems, Advs) :-
    verb_phrase_(CVP, Vs, VAdjs),
    objects_(DObj, do, C0, C, Elems, Advs).
imp_pred_(imp_verbs(CVP), C, C, Vs, VAdjs, [], []) :-
    verb_phrase_(CVP, Vs, VAdjs).

% verb_phrase_(+Tree, -Verbs, -Adjs): Verbs is a list of Verb-Particles.
verb_phrase_(verbs_conn(E, _, P), [V|Vs], Adjs) :-
    verb_exp_(E, V, A0),
    verb_phrase_(P, Vs, A1),
    append(A0, A1, Adjs).
verb_phrase_(verbs_one(E), [V], Adjs) :-
    verb_exp_(E, V, Adjs).

verb_exp_(verb_exp_particle(Verb, Adv), V-[P], []) :-
    verb_(Verb, V),
    adverb_(Adv, P).
verb_exp_(verb_exp_adj(Verb, Adj), V-[], [A]) :-
    verb_(Verb, V),
    adj_(Adj, A).
verb_exp_(verb_exp(Verb), V-[], []) :-
    verb_(Verb, V).

verb_(verb_word(verb(V)), V).

% Ordinals and 'other' are reference words for the resolver (ord(2),
% ord(last), other); other adjectives are adj1(Word).
adj_(adj_word(adjective(W)), A) :-
    (   ordinal_(W, N)
    ->  A = ord(N)
    ;   W == other
    ->  A = other
    ;   A = adj1(W)
    ).
adj_(adj_number(real(R)), adj2(R)).

ordinal_(first, 1).
ordinal_(second, 2).
ordinal_(third, 3).
ordinal_(fourth, 4).
ordinal_(fifth, 5).
ordinal_(last, last).
ordinal_(middle, middle).

adverb_(adverb_word(adverb(W)), W).

% ---------------------------------------------------------------- objects

% objects_(+Tree, +Tag, +C0, -C, -Elems, -Advs): the frames of an I-OBJECT
% or D-OBJECT as frame(Tag, F, Own) elements; adverbs in their
% descriptive phrases (particles: 'up 10 inches') go to the verb: those
% of an indirect object to every command of the clause (Advs), those of
% a direct object to the commands on it (Own).
objects_(Tree, Tag, C0, C, Elems, Advs) :-
    object_nps_(Tree, NPs),
    np_frame_advs_(NPs, C0, FAs),
    pairs_keys(FAs, Frames),
    (   Tag == io
    ->  pairs_values(FAs, Advss),
        append(Advss, Advs),
        maplist(io_elem_, Frames, Elems)
    ;   Advs = [],
        maplist(do_elem_, FAs, Elems)
    ),
    exclude(measure_frame_, Frames, Refs),
    (   Refs == []
    ->  C = C0
    ;   C = Refs
    ).

pair_all_([], _, []).
pair_all_([F|Fs], A, [F-A|FAs]) :-
    pair_all_(Fs, A, FAs).

io_elem_(F, frame(io, F, [])).
do_elem_(F-A, frame(do, F, A)).

% np_frame_advs_(+NPs, +C, -FrameAdvs): Frame-Advs for each frame, Advs
% the adverbs of its noun phrase.
np_frame_advs_([], _, []).
np_frame_advs_([NP|NPs], C, FAs) :-
    np_frames_(NP, C, Fs, A),
    pair_all_(Fs, A, FAs0),
    np_frame_advs_(NPs, C, FAs1),
    append(FAs0, FAs1, FAs).

object_nps_(io_one(NP), [NP]).
object_nps_(io_conn(NP, _, Rest), [NP|NPs]) :- object_nps_(Rest, NPs).
object_nps_(do_one(NP), [NP]).
object_nps_(do_conn(NP, _, Rest), [NP|NPs]) :- object_nps_(Rest, NPs).
object_nps_(subj_conn(NP, _, Rest), [NP|NPs]) :- object_nps_(Rest, NPs).
object_nps_(subj_one(NP), [NP]).

np_list_frames_([], _, [], []).
np_list_frames_([NP|NPs], C, Frames, Advs) :-
    np_frames_(NP, C, Fs, A0),
    np_list_frames_(NPs, C, Fs1, A1),
    append(Fs, Fs1, Frames),
    append(A0, A1, Advs).

% np_frames_(+NP, +Context, -Frames, -Advs): one frame, or several for
% `them`.
np_frames_(np_art_des(article(Art), DP, NG), C, Fs, Advs) :-
    des_phrase_(DP, Adjs0, Advs),
    article_adjs_(Art, Adjs0, Adjs),
    noun_group_(NG, C, Adjs, Fs).
np_frames_(np_art(article(Art), NG), C, Fs, []) :-
    article_adjs_(Art, [], Adjs),
    noun_group_(NG, C, Adjs, Fs).
np_frames_(np_des(DP, NG), C, Fs, Advs) :-
    des_phrase_(DP, Adjs, Advs),
    noun_group_(NG, C, Adjs, Fs).
np_frames_(np_bare(NG), C, Fs, []) :-
    noun_group_(NG, C, [], Fs).
np_frames_(np_quant(quant(Q), NP), C, Fs, Advs) :-
    np_frames_(NP, C, Fs0, Advs),
    maplist(quantify_(Q), Fs0, Fs).
np_frames_(np_quant_of(quant(Q), locative(P), NP), C, Fs, Advs) :-
    (   P == of
    ->  true
    ;   throw(error(tskmstr(unsupported(quantifier_locative(Q, P))), _))
    ),
    np_frames_(NP, C, Fs0, Advs),
    maplist(quantify_(Q), Fs0, Fs).

% 'a bolt', 'an insert': any one (the marker `any` first in the Adjs);
% the, my, your, this: no marker.
article_adjs_(a, Adjs, [any|Adjs]) :- !.
article_adjs_(an, Adjs, [any|Adjs]) :- !.
article_adjs_(_, Adjs, Adjs).

% The quantity marker of a noun phrase, first in its Adjs: `all` (all,
% every, each, a plural) or `both`; a quantifier replaces a plural's
% `all` and an article's `any`.
quantify_(Q, f(O, A0), f(O, [M|A])) :-
    quant_marker_(Q, M),
    (   A0 = [Q0|A], memberchk(Q0, [all, both, any])
    ->  true
    ;   A = A0
    ).

quant_marker_(all, all).
quant_marker_(every, all).
quant_marker_(each, all).
quant_marker_(both, both).

% A single frame (the object of a preposition).
np_frame_(NP, C, F, Advs) :-
    np_frames_(NP, C, Fs, Advs),
    (   Fs = [F]
    ->  true
    ;   findall(O, member(f(O, _), Fs), Os),
        throw(error(tskmstr(unsupported(plural_pronoun_object(Os))), _))
    ).

noun_group_(ng_loc(N, Loc), C, Adjs, Fs) :-
    location_(Loc, C, Locs),
    append(Adjs, Locs, All),
    noun_frames_(N, C, All, Fs).
noun_group_(ng(N), C, Adjs, Fs) :-
    noun_frames_(N, C, Adjs, Fs).

length_coord_(W) :-
    memberchk(W, [mm, millimetre, millimetres, millimeter, millimeters, cm,
                  centimetre, centimetres, centimeter, centimeters, inch,
                  inches]).

noun_frames_(noun_word(noun(one)), C, Adjs0, [F]) :-
    !,
    % one-anaphora: an ordinal over a group of referents is that one of
    % the group in the order named ('find bolt2 and bolt1. ... the first
    % one': bolt2); else the noun of the last referent, its markers for
    % the resolver ('the other one', 'the second one': of its type)
    (   C = [_, _|_],
        select(ord(K), Adjs0, Adjs),
        (   K == last
        ->  last(C, f(N, A))
        ;   integer(K)
        ->  nth1(K, C, f(N, A))
        )
    ->  append(A, Adjs, AllAdjs),
        F = f(N, AllAdjs)
    ;   last(C, f(N, _))
    ->  F = f(N, Adjs0)
    ;   throw(error(tskmstr(unresolved_pronoun(one)), _))
    ).
noun_frames_(noun_word(noun(W)), _, Adjs, [f(W, Adjs)]).
noun_frames_(noun_coord(coord(W), V), _, Adjs, Fs) :-
    vector_(V, Vec),
    (   length_coord_(W)
    ->  % a position with its unit (issue 13; the parser's coord(mm)
        % for x 400 y 0 z 300 mm, (400, 0, 300) mm): the vector among
        % the unit noun's adjectives
        Fs = [f(W, [Vec|Adjs])]
    ;   Fs = [f(Vec, Adjs)]
    ).
noun_frames_(noun_vector(V), _, Adjs, [f(Vec, Adjs)]) :-
    vector_(V, Vec).
noun_frames_(noun_plural(plural(W)), _, Adjs0, [f(W, Adjs)]) :-
    (   Adjs0 = [any|Adjs1]
    ->  true
    ;   Adjs1 = Adjs0
    ),
    Adjs = [all|Adjs1].
noun_frames_(noun_pronoun(pronoun(P)), C, Adjs, Fs) :-
    (   memberchk(adj1(A), Adjs)
    ->  % 'open it' is a verb and its object, not an adjective of it
        throw(error(tskmstr(unsupported(adjective_pronoun(A, P))), _))
    ;   true
    ),
    pronoun_frames_(P, C, Fs1),
    maplist(again_, Fs1, Fs0),
    maplist(frame_add_adjs_(Adjs), Fs0, Fs).

% A pronoun for an indefinite ('pick up a bolt and put it in slot4') or
% for `the other one`: the marker again first, so that it means the
% part that phrase chose, not any (or another) one again (frames.pl,
% resolve_frame/6).
again_(F0, F) :-
    (   F0 = f(N, [M|A]),
        memberchk(M, [any, other])      % a bolt, the other one
    ->  F = f(N, [again, M|A])
    ;   F = F0
    ).

% 6.1.3: `it` is the last frame named as an object, `them` the last group.
pronoun_frames_(P, C, Fs) :-
    (   C == []
    ->  throw(error(tskmstr(unresolved_pronoun(P)), _))
    ;   memberchk(P, [it, that])
    ->  last(C, F),
        Fs = [F]
    ;   Fs = C                          % them, they
    ).

vector_(V, Vec) :-
    V =.. [_|Args],
    convlist([real(X), X]>>true, Args, Xs),
    length(Xs, N),
    format(atom(F), 'dim~d', [N]),
    Vec =.. [F|Xs].

des_phrase_(des_conn(E, _, P), Adjs, Advs) :-
    des_exp_(E, Adjs0, Advs0),
    des_phrase_(P, Adjs1, Advs1),
    append(Adjs0, Adjs1, Adjs),
    append(Advs0, Advs1, Advs).
des_phrase_(des_more(E, P), Adjs, Advs) :-
    des_phrase_(des_conn(E, none, P), Adjs, Advs).
des_phrase_(des_one(E), Adjs, Advs) :-
    des_exp_(E, Adjs, Advs).

des_exp_(des_adj(Adj), [A], []) :- adj_(Adj, A).
des_exp_(des_adv(Adv), [], [W]) :- adverb_(Adv, W).

% location_(+Tree, +C, -Locs): conjoined locatives are siblings;
% successive ones nest (5.4.2: on the floor in the closet ->
% loc(on, floor, [loc(in, closet, [])])).
location_(loc_conn(One, _, Rest), C, [L|Ls]) :-
    one_location_(One, C, L),
    location_(Rest, C, Ls).
location_(loc_more(One, Rest), C, [L]) :-
    one_location_(One, C, L0),
    location_(Rest, C, Ls),
    nest_locs_(Ls, L0, L).
location_(loc_one(One), C, [L]) :-
    one_location_(One, C, L).

one_location_(onelocation(locative(P), NP), C, loc(P, O, Adjs)) :-
    np_frame_(NP, C, f(O, Adjs), _).

% nest_locs_(+Locs, +Host0, -Host): Locs go into the adjective list of the
% most recent noun of Host: its last locative, recursively.
nest_locs_(Locs, loc(P, O, A0), loc(P, O, A)) :-
    nest_in_adjs_(Locs, A0, A).

nest_in_adjs_(Locs, A0, A) :-
    (   append(Front, [Last], A0),
        Last = loc(_, _, _)
    ->  nest_locs_(Locs, Last, Last1),
        append(Front, [Last1], A)
    ;   append(A0, Locs, A)
    ).

% ---------------------------------------------------------------- modifiers

% Items of a MOD, in order: adv(A), prep(Kind, Item) (Kind src, pth or
% gl), loc(Locs), conn, cond(SubConj, Checks).
opt_mod_items_(none, C, C, []).
opt_mod_items_(some(M), C0, C, Items) :-
    mod_items_(M, C0, C, Items).

mod_items_(mod_conn(G, _, M), C0, C, Items) :-
    modgroup_items_(G, C0, C1, I0),
    mod_items_(M, C1, C, I1),
    append(I0, [conn|I1], Items).
mod_items_(mod_more(G, M), C0, C, Items) :-
    modgroup_items_(G, C0, C1, I0),
    mod_items_(M, C1, C, I1),
    append(I0, I1, Items).
mod_items_(mod_comma(G, comma), C0, C, Items) :-
    modgroup_items_(G, C0, C, I0),
    append(I0, [conn], Items).
mod_items_(mod_one(G), C0, C, Items) :-
    modgroup_items_(G, C0, C, Items).

modgroup_items_(group_pp_adv(PP, AE), C0, C, Items) :-
    prep_items_(PP, C0, I0),
    adv_exp_items_(AE, C0, C, I1),
    append(I0, I1, Items).
modgroup_items_(group_pp(PP), C, C, Items) :-
    prep_items_(PP, C, Items).
modgroup_items_(group_adv(AE), C0, C, Items) :-
    adv_exp_items_(AE, C0, C, Items).

adv_exp_items_(adv_cond(subconj(S), Dep), C0, C, [cond(S, Checks)]) :-
    dep_clause_(Dep, C0, C, Checks).
adv_exp_items_(adv_adverb(Adv), C, C, [adv(W)]) :-
    adverb_(Adv, W).

prep_items_(pp_src_path_goals(S, P, G), C, Items) :-
    source_items_(S, C, I0), path_items_(P, C, I1), goal_items_(G, C, I2),
    append([I0, I1, I2], Items).
prep_items_(pp_src_goals(S, G), C, Items) :-
    source_items_(S, C, I0), goal_items_(G, C, I1),
    append(I0, I1, Items).
prep_items_(pp_src(S), C, Items) :-
    source_items_(S, C, Items).
prep_items_(pp_goals(G), C, Items) :-
    goal_items_(G, C, Items).
prep_items_(pp_loc(L), C, [loc(Locs)]) :-
    location_(L, C, Locs).
prep_items_(pp_path_goals(P, G), C, Items) :-
    path_items_(P, C, I0), goal_items_(G, C, I1),
    append(I0, I1, Items).
prep_items_(pp_path(P), C, Items) :-
    path_items_(P, C, Items).

source_items_(source(source(P), NP), C, [prep(src, Item)]) :-
    plan_item_(src, P, NP, C, Item).

% PATH and GOALS are lists of one phrase each: X1(One, CONN, Rest) (a
% conjunction between), X2(One, Rest) or X3(One).
path_items_(T, C, Items) :-
    prep_list_items_(T, C, Items).

goal_items_(T, C, Items) :-
    prep_list_items_(T, C, Items).

prep_list_items_(T, C, Items) :-
    T =.. [_, One|Args],
    one_prep_items_(One, C, I),
    (   Args = [_, Rest]
    ->  append(I, [conn|Is], Items),
        prep_list_items_(Rest, C, Is)
    ;   Args = [Rest]
    ->  append(I, Is, Items),
        prep_list_items_(Rest, C, Is)
    ;   Items = I
    ).

% A goal whose object is `them` naming several frames ('find bolt1 and
% bolt2.' 'move the gripper to them.') is one goal per frame, each
% closing its plan as a conjunction does ('to bolt1 and to bolt2'): a
% command per frame, in order.
one_prep_items_(One, C, Items) :-
    (   One = onegoal(goal(P), NP)
    ->  goal_prep_items_(P, NP, C, One, Items)
    ;   One = onegoal_rel(relpos(R), NP)
    ->  goal_prep_items_(rel(R, clearance), NP, C, One, Items)
    ;   one_prep_(One, C, I),
        Items = [I]
    ).

goal_prep_items_(P, NP, C, One, Items) :-
    np_frames_(NP, C, Fs, _),
    (   Fs = [_, _|_],
        \+ ( member(f(O, _), Fs), vector_term_(O) )
    ->  foldl(group_goal_(P), Fs, Items0, []),
        append(Items1, [conn], Items0),
        Items = [group_goals|Items1]
    ;   one_prep_(One, C, I),
        Items = [I]
    ).

group_goal_(P, f(O, Adjs), [prep(gl, gl(P, O, Adjs)), conn|Is], Is).

one_prep_(onepath(path(P), NP), C, prep(pth, Item)) :-
    plan_item_(pth, P, NP, C, Item).
one_prep_(onegoal(goal(P), NP), C, prep(gl, Item)) :-
    plan_item_(gl, P, NP, C, Item).
one_prep_(onegoal_rel(relpos(R), NP), C, prep(gl, Item)) :-
    plan_item_(gl, rel(R, clearance), NP, C, Item).

% src(from, Object, Adjs), or src1(from, Vector) for a vector.
plan_item_(Kind, P, NP, C, Item) :-
    np_frame_(NP, C, f(O, Adjs), _),
    (   vector_term_(O)
    ->  (   Adjs == []
        ->  atom_concat(Kind, '1', F),
            Item =.. [F, P, O]
        ;   throw(error(tskmstr(unsupported(vector_with_modifiers(O))), _))
        )
    ;   Item =.. [Kind, P, O, Adjs]
    ).

vector_term_(O) :-
    compound(O),
    functor(O, F, _),
    memberchk(F, [dim1, dim2, dim3, dim6, dim7]).

% ---------------------------------------------------------------- locatives

% attach_locatives_(+Seq0, -Seq): each loc(Locs) item of a MOD goes into
% the adjective list of the nearest noun before it in the clause (5.4.2:
% "the preceding noun's adjective list"), or the first after it when
% none precedes.
attach_locatives_(Seq0, Seq) :-
    attach_fwd_(Seq0, [], Seq).

attach_fwd_([], Rev, Seq) :-
    reverse(Rev, Seq).
attach_fwd_([loc(Locs)|Es], Rev0, Seq) :-
    !,
    (   attach_first_(Rev0, Locs, Rev)
    ->  attach_fwd_(Es, Rev, Seq)
    ;   attach_first_(Es, Locs, Es1)
    ->  attach_fwd_(Es1, Rev0, Seq)
    ;   Locs = [L|_],
        throw(error(tskmstr(unattached(L)), _))
    ).
attach_fwd_([E|Es], Rev, Seq) :-
    attach_fwd_(Es, [E|Rev], Seq).

attach_first_([E0|Es], Locs, [E|Es]) :-
    host_attach_(E0, Locs, E),
    !.
attach_first_([E|Es0], Locs, [E|Es]) :-
    attach_first_(Es0, Locs, Es).

host_attach_(frame(T, f(O, A0), Own), Locs, frame(T, f(O, A), Own)) :-
    nest_in_adjs_(Locs, A0, A).
host_attach_(prep(K, Item0), Locs, prep(K, Item)) :-
    Item0 =.. [F, P, O, A0],
    nest_in_adjs_(Locs, A0, A),
    Item =.. [F, P, O, A].

% ---------------------------------------------------------------- plans

% seq_plans_(+Seq, -Plans): the task plans of a clause, in order.  A
% conjunction after a goal closes the plan: 'to the glazer, to the drier
% and to the kiln' is three plans; 'from the feeder through the washer to
% the drier' is one.  No plan at all gives [nil].
seq_plans_(Seq, Plans) :-
    plans_(Seq, p([], [], []), false, Plans0),
    (   Plans0 == []
    ->  Plans = [nil]
    ;   Plans = Plans0
    ).

plans_([], P, _, Plans) :-
    close_plan_(P, Plans, []).
plans_([E|Es], P0, ConnAfterGoal, Plans) :-
    (   E = prep(Kind, Item)
    ->  (   ConnAfterGoal == true
        ->  close_plan_(P0, Plans, Plans1),
            add_item_(Kind, Item, p([], [], []), P)
        ;   Plans = Plans1,
            add_item_(Kind, Item, P0, P)
        ),
        plans_(Es, P, false, Plans1)
    ;   E == conn,
        P0 = p(_, _, [_|_])
    ->  plans_(Es, P0, true, Plans)
    ;   plans_(Es, P0, ConnAfterGoal, Plans)
    ).

add_item_(src, I, p(S, P, G), p([I|S], P, G)).
add_item_(pth, I, p(S, P, G), p(S, [I|P], G)).
add_item_(gl, I, p(S, P, G), p(S, P, [I|G])).

close_plan_(p([], [], []), Plans, Plans) :- !.
close_plan_(p(S0, P0, G0), [tskpln(S, P, G)|Plans], Plans) :-
    rev_nil_(S0, S),
    rev_nil_(P0, P),
    rev_nil_(G0, G).

rev_nil_([], nil) :- !.
rev_nil_(L0, L) :- reverse(L0, L).

% ---------------------------------------------------------------- conditions

% dep_clause_(+Tree, +C0, -C, -Checks): s(Subject, is|not, Adjs) for each
% subject of each declarative clause; the subjects of all the clauses,
% in order, become the referents ('If the box is open and the jug is
% closed, close them.': them = box and jug).
dep_clause_(dep_conn(D, _, Rest), C0, C, Checks) :-
    dec_clause_(D, C0, C1, Ch0),
    dep_clause_(Rest, C1, C2, Ch1),
    append(C1, C2, C3),
    list_to_set(C3, C),
    append(Ch0, Ch1, Checks).
dep_clause_(dep_one(D), C0, C, Checks) :-
    dec_clause_(D, C0, C, Checks).

dec_clause_(dec_mod(M, Subj, Pred), C0, C, Checks) :-
    mod_items_(M, C0, C1, Items),
    complements_(Items, Decl0, Comp0),
    dec_clause_parts_(Subj, Pred, C1, C, Decl0, Comp0, Checks).
dec_clause_(dec(Subj, Pred), C0, C, Checks) :-
    dec_clause_parts_(Subj, Pred, C0, C, is, [], Checks).

dec_clause_parts_(Subj, Pred, C0, C, Decl0, Comp0, Checks) :-
    object_nps_(Subj, NPs),
    np_list_frames_(NPs, C0, Frames, _),
    predicate_(Pred, C0, Decl0, Decl, Comp1),
    append(Comp0, Comp1, Comp),
    maplist(check_(Decl, Comp), Frames, Checks),
    C = Frames.

check_(Decl, Comp, f(S, A0), s(S, Decl, A)) :-
    append(A0, Comp, A).

predicate_(pred_int_mod(IP, M), C, D0, D, Comp) :-
    int_pred_(IP, C, D0, D1, Comp0),
    mod_items_(M, C, _, Items),
    complements_(Items, D1, D, Comp1),
    append(Comp0, Comp1, Comp).
predicate_(pred_int(IP), C, D0, D, Comp) :-
    int_pred_(IP, C, D0, D, Comp).
predicate_(pred_t_mod(TP, M), C, D0, D, Comp) :-
    t_pred_(TP, Comp0),
    mod_items_(M, C, _, Items),
    complements_(Items, D0, D, Comp1),
    append(Comp0, Comp1, Comp).
predicate_(pred_t(TP), _, D, D, Comp) :-
    t_pred_(TP, Comp).

int_pred_(ipred_np(IVP, _), _, _, _, _) :-
    int_verbs_(IVP),
    throw(error(tskmstr(unsupported(predicate_nominative)), _)).
int_pred_(ipred_des(IVP, DP), _, D0, D, Adjs) :-
    int_verbs_(IVP),
    des_phrase_(DP, Adjs, Advs),
    foldl(decl_adverb_, Advs, D0, D).

int_verbs_(iverbs_conn(E, _, P)) :- int_verb_exp_(E), int_verbs_(P).
int_verbs_(iverbs_one(E)) :- int_verb_exp_(E).

int_verb_exp_(iverb_aux(_, Verb)) :- be_verb_(Verb).
int_verb_exp_(iverb(Verb)) :- be_verb_(Verb).

be_verb_(Verb) :-
    verb_(Verb, V),
    (   memberchk(V, [is, are, was, were, be])
    ->  true
    ;   throw(error(tskmstr(unsupported(condition_verb(V))), _))
    ).

t_pred_(tpred_verbs(TVP), Adjs) :-
    !,
    t_verbs_(TVP, Adjs).
t_pred_(_, _) :-
    throw(error(tskmstr(unsupported(transitive_condition)), _)).

t_verbs_(tverbs_conn(E, _, P), Adjs) :-
    t_verb_exp_(E, A0), t_verbs_(P, A1), append(A0, A1, Adjs).
t_verbs_(tverbs_one(E), Adjs) :-
    t_verb_exp_(E, Adjs).

t_verb_exp_(tverb_aux(_, CVE), Adjs) :- t_com_verb_(CVE, Adjs).
t_verb_exp_(tverb(CVE), Adjs) :- t_com_verb_(CVE, Adjs).

t_com_verb_(verb_exp_adj(Verb, Adj), [A]) :- be_verb_(Verb), adj_(Adj, A).
t_com_verb_(verb_exp(Verb), []) :- be_verb_(Verb).

% complements_(+Items, ...): a MOD inside a condition may say 'not' and
% give locatives; anything else has no meaning there.
complements_(Items, D, Comp) :-
    complements_(Items, is, D, Comp).

complements_([], D, D, []).
complements_([I|Is], D0, D, Comp) :-
    (   I = adv(A)
    ->  decl_adverb_(A, D0, D1),
        Comp = Comp1
    ;   I = loc(Locs)
    ->  D1 = D0,
        append(Locs, Comp1, Comp)
    ;   I == conn
    ->  D1 = D0,
        Comp = Comp1
    ;   throw(error(tskmstr(unsupported(in_condition(I))), _))
    ),
    complements_(Is, D1, D, Comp1).

decl_adverb_(not, _, not) :- !.
decl_adverb_(A, _, _) :-
    throw(error(tskmstr(unsupported(in_condition(adv(A)))), _)).

% ---------------------------------------------------------------- questions

% question_(+Tree, +C0, -C, -Term): the question term (doc/templates.md);
% the frames it asks about become the referents of pronouns.
question_(q_wh_np(wh(W), _, NP, _), C0, C, Term) :-
    np_frame_(NP, C0, F, _),
    (   W == where
    ->  Term = where(F)
    ;   W == what,
        F = f(Dim0, [loc(of, O, OA)]),
        dimension_noun_(Dim0, Dim)
    ->  measure_term_(Dim, f(O, OA), Term)
    ;   W == what,
        last_command_frame_(F)
    ->  Term = last_command
    ;   W == what,
        F = f(reach, _)
    ->  Term = reach
    ;   W == what
    ->  Term = describe(F)
    ;   unanswerable_(W)
    ),
    C = [F].
question_(q_wh_np_loc(wh(W), _, NP, locative(P), _), C0, C,
          support(F, P)) :-
    (   W == what
    ->  true
    ;   unanswerable_(W)
    ),
    np_frame_(NP, C0, F, _),
    C = [F].
question_(q_wh_np_des(wh(W), NP, _, DP, _), C0, C, which(F, Adjs)) :-
    (   memberchk(W, [which, what])
    ->  true
    ;   unanswerable_(W)
    ),
    np_frame_(NP, C0, F, _),
    des_phrase_(DP, Adjs, _),
    C = [F].
question_(q_wh_loc(wh(what), _, Loc, _), C, C, list(f(part, []))) :-
    location_(Loc, C, [L]),
    (   whole_cell_loc_(L)
    ;   L = loc(in, world, _)
    ),
    !.
question_(q_wh_loc(wh(W), _, Loc, _), C, C, what_at(P, f(O, A))) :-
    (   W == what
    ->  true
    ;   unanswerable_(W)
    ),
    location_(Loc, C, Locs),
    (   Locs = [loc(P, O, A)]
    ->  true
    ;   unanswerable_(W)
    ).
question_(q_wh_agent_verb(wh(W), be_word(auxverb(B)), Agent, Do, _), C0, C,
          Term) :-
    do_verb_(Do, V),
    (   W == why, memberchk(V, [fail, happen])
    ->  Term = why,
        C = C0
    ;   W == what, Agent = agent_you(_), V == do
    ->  (   B == did
        ->  Term = last_command
        ;   Term = abilities
        ),
        C = C0
    ;   W == how, Agent = agent_you(_)
    ->  Term = explain(V),
        C = C0
    ;   W == what, Agent = agent_you(_), V == know
    ->  Term = abilities,
        C = C0
    ;   W == what, memberchk(V, [hold, holding, carrying, have])
    ->  agent_frame_(Agent, C0, F),
        Term = holding(F),
        C = C0
    ;   W == what, V == see, seeing_agent_(Agent)
    ->  Term = seen,
        C = C0
    ;   W == what, V == opening, agent_frame_(Agent, C0, f(gripper, _))
    ->  Term = gripper_opening,
        C = C0
    ;   unanswerable_(W)
    ).
question_(q_wh_particle_verb(wh(W), B, Verb, _, Mean, _), C, C, T) :-
    question_(q_wh_verb_verb(wh(W), B, Verb, Mean, x), C, C, T).
question_(q_wh_np_agent_verb(wh(W), NP, _, Agent, Do, _), C0, C, Term) :-
    np_frame_(NP, C0, f(N, _), _),
    do_verb_(Do, V),
    (   W \== what, W \== which
    ->  unanswerable_(W)
    ;   memberchk(N, [part, object, thing]), memberchk(V, [know, have])
    ->  Term = list(f(part, []))
    ;   V == see
    ->  Term = seen
    ;   memberchk(N, [task, command, verb]), V == know
    ->  Term = abilities
    ;   memberchk(N, [unit, units]), V == use
    ->  Term = units
    ;   Agent = agent_you(_), memberchk(V, [take, hold, have, grasp])
    ->  Term = holding(f(gripper, []))
    ;   N == feature, memberchk(V, [have, has]), Agent = agent_np(ANP)
    ->  np_frame_(ANP, C0, F, _),
        Term = features(F)
    ;   unanswerable_(W)
    ),
    C = C0.
question_(q_wh_rel(wh(W), _, relpos(R), NP, _), C0, C0, what_at(R, F)) :-
    (   W == what
    ->  true
    ;   unanswerable_(W)
    ),
    np_frame_(NP, C0, F, _).
question_(q_count_have(wh(W), fixed(M), NP, _, NP2, Do, _), C0, C,
          how_many(f(O, A))) :-
    do_verb_(Do, V),
    (   W == how, M == many, memberchk(V, [have, has])
    ->  true
    ;   unanswerable_(W)
    ),
    np_frame_(NP, C0, f(O, A0), _),
    np_frame_(NP2, C0, f(O2, A2), _),
    append(A0, [loc(of, O2, A2)], A),
    C = [f(O2, A2)].
% how many parts do you know (have): the parts of the world model, as
% how many parts are there; see: what the cameras see is asked with
% what do you see.
question_(q_count_you(wh(W), fixed(M), NP, _, _, Do, _), C0, C,
          how_many(F)) :-
    do_verb_(Do, V),
    (   W == how, M == many, memberchk(V, [know, have])
    ->  true
    ;   unanswerable_(W)
    ),
    np_frame_(NP, C0, F, _),
    C = [F].
question_(q_wh_verb_verb(wh(W), _, Verb, Mean, _), C, C, explain(V)) :-
    verb_(Verb, V),
    verb_(Mean, M),
    (   W == what, M == mean
    ->  true
    ;   unanswerable_(W)
    ).
question_(q_wh_modal(wh(W), _, Agent, Do, _), C, C, Term) :-
    (   W == what, Agent = agent_you(_), Do = do_verb(auxverb(do))
    ->  Term = abilities
    ;   memberchk(W, [what, which]), do_verb_(Do, see),
        seeing_agent_(Agent)
    ->  Term = seen
    ;   unanswerable_(W)
    ).
question_(q_count_there(wh(W), fixed(M), NP, _, fixed(T), _), C0, C,
          how_many(F)) :-
    (   W == how, M == many, T == there
    ->  true
    ;   unanswerable_(W)
    ),
    np_frame_(NP, C0, F, _),
    C = [F].
question_(q_count_loc(wh(W), fixed(M), NP, _, Loc, _), C0, C,
          how_many(f(O, A))) :-
    (   W == how, M == many
    ->  true
    ;   unanswerable_(W)
    ),
    np_frame_(NP, C0, f(O, A0), _),
    location_(Loc, C0, Locs),
    append(A0, Locs, A),
    C = [f(O, A)].
question_(q_count(wh(W), fixed(M), NP, _), C0, C, how_many(F)) :-
    (   W == how, M == many
    ->  true
    ;   unanswerable_(W)
    ),
    np_frame_(NP, C0, F, _),
    C = [F].
question_(q_wh(wh(W), _), C, C, why) :-
    (   W == why
    ->  true
    ;   unanswerable_(W)
    ).
question_(q_yn_loc(_, NP, Loc, _), C0, C, check(Checks)) :-
    np_frames_(NP, C0, Fs, _),
    location_(Loc, C0, Locs),
    maplist(check_(is, Locs), Fs, Checks),
    C = Fs.
question_(q_yn_adv_loc(_, NP, Adv, Loc, _), C0, C, check(Checks)) :-
    np_frames_(NP, C0, Fs, _),
    adverb_(Adv, A),
    decl_adverb_(A, is, Decl),
    location_(Loc, C0, Locs),
    maplist(check_(Decl, Locs), Fs, Checks),
    C = Fs.
question_(q_yn_there(_, fixed(T), fixed(A), Loc, _), C, C,
          what_at(P, f(O, OA))) :-
    (   T == there, memberchk(A, [anything, something])
    ->  true
    ;   unanswerable_(is)
    ),
    location_(Loc, C, Locs),
    (   Locs = [loc(P, O, OA)]
    ->  true
    ;   unanswerable_(is)
    ).
question_(q_yn_des(_, NP, DP, _), C0, C, reach(F)) :-
    des_phrase_(DP, [adj1(reachable)], []),
    !,
    np_frame_(NP, C0, F, _),
    C = [F].
question_(q_yn_des(_, NP, DP, _), C0, C, check(Checks)) :-
    np_frames_(NP, C0, Fs, _),
    des_phrase_(DP, Adjs, Advs),
    foldl(decl_adverb_, Advs, is, Decl),
    maplist(check_(Decl, Adjs), Fs, Checks),
    C = Fs.

% Measures, distances, comparisons and the arm's reach (questions that
% answers.pl answers from the world model and the robot description).
question_(q_measure(wh(W), fixed(M), _, NP, _), C0, C, Term) :-
    np_frame_(NP, C0, F, _),
    (   W == how, measure_word_(M, Dim)
    ->  measure_term_(Dim, F, Term)
    ;   unanswerable_(W)
    ),
    C = [F].
question_(q_measure_adj(wh(W), Adj, _, NP, _), C0, C, Term) :-
    adj_(Adj, A),
    np_frame_(NP, C0, F, _),
    (   W == how, A = adj1(M), measure_word_(M, Dim)
    ->  measure_term_(Dim, F, Term)
    ;   W == how, memberchk(A, [adj1(open), adj1(closed)]),
        F = f(gripper, _)
    ->  Term = gripper_opening
    ;   unanswerable_(W)
    ),
    C = [F].
question_(q_measure_from(wh(W), fixed(M), _, NP1, _, NP2, _), C0, C,
          distance(F1, F2)) :-
    (   W == how, M == far
    ->  true
    ;   unanswerable_(W)
    ),
    np_frame_(NP1, C0, F1, _),
    np_frame_(NP2, C0, F2, _),
    C = [F1, F2].
question_(q_measure_apart(wh(W), fixed(M), fixed(A), _, DO, _), C0, C,
          Term) :-
    (   W == how, M == far, A == apart
    ->  true
    ;   unanswerable_(W)
    ),
    pair_question_(DO, C0, C, Term).
question_(q_between(wh(W), _, NP, fixed(B), DO, _), C0, C, Term) :-
    np_frame_(NP, C0, f(N, _), _),
    (   W == what, B == between, N == distance
    ->  true
    ;   unanswerable_(W)
    ),
    pair_question_(DO, C0, C, Term).
question_(q_from_to(wh(W), _, NP, _, NP1, _, NP2, _), C0, C,
          distance(F1, F2)) :-
    np_frame_(NP, C0, f(N, _), _),
    (   W == what, N == distance
    ->  true
    ;   unanswerable_(W)
    ),
    np_frame_(NP1, C0, F1, _),
    np_frame_(NP2, C0, F2, _),
    C = [F1, F2].
question_(q_compare_goal(wh(W), NP, _, fixed(M), _, NP2, _), C0, C, T) :-
    compare_question_(W, M, NP, NP2, C0, C, T).
question_(q_compare_source(wh(W), NP, _, fixed(M), _, NP2, _), C0, C, T) :-
    compare_question_(W, M, NP, NP2, C0, C, T).
question_(q_compare_np(wh(W), NP, _, fixed(M), NP2, _), C0, C, T) :-
    compare_question_(W, M, NP, NP2, C0, C, T).
question_(q_compare_any_goal(wh(W), _, fixed(M), _, NP2, _), C0, C, T) :-
    compare_question_(W, M, none, NP2, C0, C, T).
question_(q_compare_any_source(wh(W), _, fixed(M), _, NP2, _), C0, C, T) :-
    compare_question_(W, M, none, NP2, C0, C, T).
question_(q_modal_measure(wh(W), fixed(M), modal(_), Agent, Do, _), C, C,
          reach) :-
    do_verb_(Do, V),
    (   W == how, M == far, Agent = agent_you(_), V == reach
    ->  true
    ;   unanswerable_(W)
    ).
question_(q_can_verb_np(modal(Md), Agent, Verb, NP, _), C0, C, reach(F)) :-
    verb_(Verb, V),
    (   memberchk(Md, [can, could]), Agent = agent_you(_), V == reach
    ->  true
    ;   unanswerable_(Md)
    ),
    np_frame_(NP, C0, F, _),
    C = [F].
question_(q_can_verb(modal(Md), Agent, Verb, _), C, C, reach) :-
    verb_(Verb, V),
    (   memberchk(Md, [can, could]), Agent = agent_you(_), V == reach
    ->  true
    ;   unanswerable_(Md)
    ).
question_(q_how_command(wh(W), _, Agent, Command, _), C0, C0,
          explain_command(Templates)) :-
    (   W == how, Agent = agent_you(_)
    ->  true
    ;   unanswerable_(W)
    ),
    sentence_templates_(commands(stream_end(Command, period)), C0, _,
                        Templates).

question_(q_how_modal_command(wh(W), modal(_), Agent, Command, _), C0, C,
          T) :-
    question_(q_how_command(wh(W), x, Agent, Command, x), C0, C, T).
question_(q_measure_from_to(wh(W), fixed(M), _, NP0, _, NP1, _, NP2, _), C0,
          C, distance(F1, F2)) :-
    (   W == how, M == far, NP0 = np_bare(ng(noun_pronoun(pronoun(it))))
    ->  true
    ;   unanswerable_(W)
    ),
    np_frame_(NP1, C0, F1, _),
    np_frame_(NP2, C0, F2, _),
    C = [F1, F2].
question_(q_yn_there_rel(_, fixed(T), fixed(A), relpos(R), NP, _), C0, C0,
          what_at(R, F)) :-
    (   T == there, memberchk(A, [anything, something])
    ->  true
    ;   unanswerable_(is)
    ),
    np_frame_(NP, C0, F, _).
question_(q_compare_alone(wh(W), NP, _, fixed(there), _), C0, C0, T) :-
    memberchk(W, [what, which]),
    !,
    np_frame_(NP, C0, F, _),
    list_term_(F, T).
question_(q_compare_alone(wh(W), NP, _, fixed(M), _), C0, C, T) :-
    compare_question_(W, M, NP, np_bare(ng(noun_word(noun(gripper)))), C0,
                      C, T).
question_(q_yn_within(_, NP, fixed(Wi), NP2, _), C0, C, reach(F)) :-
    np_frame_(NP2, C0, f(N, _), _),
    (   Wi == within, N == reach
    ->  true
    ;   unanswerable_(is)
    ),
    np_frame_(NP, C0, F, _),
    C = [F].

% The cell's questions (issue 13, 3; doc/templates.md "Questions"):
% where am I / where are you: the gripper.
question_(q_wh_agent(wh(W), _, Agent, _), C, C, where(f(gripper, []))) :-
    (   W == where, Agent = agent_you(_)
    ->  true
    ;   unanswerable_(W)
    ).
% what is there: every part; where am I: the gripper.
question_(q_wh_there(wh(W), _, fixed(T), _), C, C, Term) :-
    (   W == what, T == there
    ->  Term = list(f(part, []))
    ;   W == where, T == i
    ->  Term = where(f(gripper, []))
    ;   unanswerable_(W)
    ).
% which parts (bolts ...) are on the pallet, what parts are in the cell:
% the parts listed, each with where it is.
question_(q_wh_np_be_loc(wh(W), NP, _, Loc, _), C0, C, Term) :-
    (   memberchk(W, [which, what])
    ->  true
    ;   unanswerable_(W)
    ),
    np_frame_(NP, C0, f(N, A0), _),
    location_(Loc, C0, Locs0),
    exclude(whole_cell_loc_, Locs0, Locs),
    append(A0, Locs, A),
    list_term_(f(N, A), Term),
    C = C0.
% how wide (far) is the gripper open: the gripper's opening.
question_(q_measure_des(wh(W), fixed(M), _, NP, DP, _), C0, C0,
          gripper_opening) :-
    np_frame_(NP, C0, F, _),
    des_phrase_(DP, Adjs, _),
    (   W == how, memberchk(M, [wide, far]), F = f(gripper, _),
        ( memberchk(adj1(open), Adjs) ; memberchk(adj1(opened), Adjs) )
    ->  true
    ;   unanswerable_(W)
    ).
% what parts can you see (can the camera see): what the cameras see.
question_(q_wh_np_modal(wh(W), _, _, Agent, Do, _), C, C, seen) :-
    do_verb_(Do, V),
    (   memberchk(W, [what, which]), V == see, seeing_agent_(Agent)
    ->  true
    ;   unanswerable_(W)
    ).

% measure_term_(+Dim, +F, -Term): the width (size) of the gripper is its
% opening; anything else is measured.
measure_term_(Dim, F, Term) :-
    (   F = f(gripper, _), memberchk(Dim, [width, size, far])
    ->  Term = gripper_opening
    ;   Term = measure(Dim, F)
    ).

% The last command: the last (previous) command (task, thing, action).
last_command_frame_(f(N, A)) :-
    memberchk(N, [command, task, thing, sentence, action, line]),
    (   memberchk(ord(last), A)
    ;   memberchk(adj1(last), A)
    ;   memberchk(adj1(previous), A)
    ),
    !.

% list_term_(+F, -Term): the parts F names listed; a noun for any part
% (part, object, thing) lists every part, a part type its instances.
list_term_(f(N, A), list(f(T, A))) :-
    (   memberchk(N, [part, object, thing])
    ->  T = part
    ;   T = N
    ).

% A locative that names the whole cell (in the cell, in the world model)
% narrows nothing.
whole_cell_loc_(loc(_, O, _)) :-
    memberchk(O, [cell, world_model]).

% Who can see: you, the camera(s), the vision station.
seeing_agent_(agent_you(_)).
seeing_agent_(agent_np(NP)) :-
    np_frames_(NP, [], [f(N, _)|_], _),
    memberchk(N, [camera, vision, station]).

% how tall (high, ...) is X: the dimension asked for.
measure_word_(tall, height).
measure_word_(high, height).
measure_word_(thick, height).
measure_word_(deep, height).
measure_word_(long, length).
measure_word_(short, length).
measure_word_(wide, width).
measure_word_(big, size).
measure_word_(large, size).
measure_word_(small, size).
measure_word_(far, far).

% The distance between two frames named together (X and Y, the bolts):
% the frames of the objects DO; they become the referents.
pair_question_(DO, C0, Fs, Term) :-
    object_nps_(DO, NPs),
    np_list_frames_(NPs, C0, Fs, _),
    (   Fs = [F1, F2]
    ->  Term = distance(F1, F2)
    ;   Fs = [F]
    ->  Term = apart(F)
    ;   throw(error(tskmstr(unsupported(distance_of(Fs))), _))
    ).

% which bolt is closer to (nearest, farthest from) X: the instances of
% the noun (any part for `which is ...`), nearest or farthest.
compare_question_(W, M, NP, NP2, C0, C, nearest(Way, Cands, F)) :-
    (   memberchk(W, [which, what]), compare_word_(M, Way)
    ->  true
    ;   unanswerable_(W)
    ),
    (   NP == none
    ->  Cands = f(part, [])
    ;   np_frame_(NP, C0, Cands, _)
    ),
    np_frame_(NP2, C0, F, _),
    C = [F].

compare_word_(near, min).
compare_word_(nearer, min).
compare_word_(nearest, min).
compare_word_(closer, min).
compare_word_(closest, min).
compare_word_(far, max).
compare_word_(farther, max).
compare_word_(farthest, max).
compare_word_(further, max).
compare_word_(furthest, max).

do_verb_(do_verb(auxverb(V)), V).
do_verb_(do_verb_word(Verb), V) :-
    verb_(Verb, V).

agent_frame_(agent_you(_), _, f(gripper, [])).
agent_frame_(agent_np(NP), C, F) :-
    np_frame_(NP, C, F, _).

% what is the height (width, size ...) of X
dimension_noun_(height, height).
dimension_noun_(thickness, height).
dimension_noun_(depth, height).
dimension_noun_(length, length).
dimension_noun_(width, width).
dimension_noun_(diameter, width).
dimension_noun_(size, size).
dimension_noun_(opening, width).

unanswerable_(W) :-
    throw(error(tskmstr(unsupported(question(W))), _)).

% ---------------------------------------------------------------- messages

:- multifile prolog:message//1.

prolog:message(error(tskmstr(unresolved_pronoun(P)), _)) -->
    [ '\'~w\' does not refer to anything: name the object first'-[P] ].
prolog:message(error(tskmstr(missing_unit(N, Kind)), _)) -->
    [ '~w what? '-[N] ],
    (   { Kind == angle }
    ->  [ 'degrees or radians' ]
    ;   [ 'mm, cm or inches' ]
    ).
prolog:message(error(tskmstr(unattached(What)), _)) -->
    [ 'Meaning unclear: no noun for ' ], modifier_(What), [ ' to describe' ].
prolog:message(error(tskmstr(unsupported(What)), _)) -->
    [ 'Meaning unclear: ' ], unsupported_(What).

unsupported_(predicate_nominative) -->
    !, [ 'a condition must describe its subject (is open, is on ...)' ].
unsupported_(transitive_condition) -->
    !, [ 'a condition cannot have an object' ].
unsupported_(condition_verb(V)) -->
    !, [ 'a condition needs the verb \'is\', not \'~w\''-[V] ].
unsupported_(adjective_pronoun(A, P)) -->
    !, [ '\'~w ~w\': a pronoun takes no adjective'-[A, P] ].
unsupported_(one_part_group_goal(Part, Gs)) -->
    { atomic_list_concat(Gs, ' and the ', GW) },
    !, [ '\'them\' names the ~w, several goals for the one ~w (one part \c
          goes to one place): name one of them'-[GW, Part] ].
unsupported_(one_part_group_goal(Part)) -->
    !, [ '\'them\' names several goals for the one ~w: name one of \c
          them'-[Part] ].
unsupported_(respectively(NObjects, NGoals)) -->
    !, [ '~w objects and ~w goals: name as many goals as objects, \c
          one for each in order'-[NObjects, NGoals] ].
unsupported_(together(V, A, Os)) -->
    { (   A == together
      ->  How = 'at once'
      ;   How = A
      ),
      atomic_list_concat(Os, ' and the ', OW)
    },
    !, [ 'the gripper holds one part at a time: it cannot ~w the ~w ~w; \c
          nothing was moved (name one part at a time)'-[V, OW, How] ].
unsupported_(one_part_goals(Part, NGoals)) -->
    !, [ 'one ~w and ~w goals: a part goes to one place; name one goal, \c
          or as many objects as goals'-[Part, NGoals] ].
unsupported_(plural_pronoun_object(Os)) -->
    { atomic_list_concat(Os, ' and the ', OW) },
    !, [ '\'them\' names the ~w, several places where one is needed (one \c
          part goes to one place): name one of them'-[OW] ].
unsupported_(plural_pronoun_object) -->
    !, [ '\'them\' names several objects where one is needed' ].
unsupported_(vector_with_modifiers(V)) -->
    !, [ 'a vector such as ~q takes no adjectives or locatives'-[V] ].
unsupported_(in_condition(adv(A))) -->
    !, [ 'the adverb \'~w\' has no meaning in a condition'-[A] ].
unsupported_(in_condition(_)) -->
    !, [ 'a condition may only say where or what its subject is' ].
unsupported_(question(W)) -->
    !, [ 'I cannot answer that \'~w\' question.  I can answer: where is X, \c
          what is on X, what is the gripper holding, is X on Y, \c
          how many Xs are there, what can you do, how do you VERB, \c
          why, how tall is X, how far is X from Y, which bolt is closer \c
          to X, what is below X, can you reach X'-[W] ].
unsupported_(distance_of(Fs)) -->
    !, { length(Fs, N) },
    [ 'a distance is between two things, not ~w: name two'-[N] ].
unsupported_(quantifier_locative(Q, P)) -->
    !, [ '\'~w ~w\' is not understood: say \'~w of the ...\''-[Q, P, Q] ].
unsupported_(What) --> [ '~q is not supported'-[What] ].

modifier_(adj1(W)) --> [ '\'~w\''-[W] ].
modifier_(adj2(N)) --> [ '\'~w\''-[N] ].
modifier_(loc(P, O, _)) --> [ '\'~w ~w\''-[P, O] ].
