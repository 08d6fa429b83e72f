/*  Cell files: the description of a work cell, read as data.

    A cell file is a sequence of Prolog facts (doc/world.md has the format;
    prolog/cells/demo.pl is the demo cell).  It is read term by term and
    checked, never consulted, so a cell cannot run code and two cells can
    be loaded side by side.  The result is a cell value that the world
    model (world.pl) and the simulator read through the accessors below.
*/
:- module(cell,
          [ cell_load/2,            % +File, -Cell
            cell_from_terms/3,      % +Source, +Terms, -Cell
            cell_source/2,          % +Cell, -Source
            cell_robot/3,           % +Cell, -RobotSpec, -BaseXyzrpy
            cell_robot_file/2,      % +Cell, -AbsoluteFile
            cell_tool/2,            % +Cell, -ToolXyzrpy
            cell_tool_feature/3,    % +Cell, ?Name, -Xyzrpy
            cell_table/3,           % +Cell, -Z, -area(X0,Y0,X1,Y1)
            cell_camera/3,          % +Cell, ?Id, -Props
            cell_part_type/3,       % +Cell, ?Type, -Props
            cell_part/5,            % +Cell, ?Name, ?Type, ?Placement, ?Status
            cell_label/3,           % +Cell, ?Label, -Xyzrpy
            cell_nouns/2,           % +Cell, -Nouns
            cell_motion_default/4   % +Cell, ?Verb, ?Phase, -Path
          ]).
:- use_module(library(error)).
:- use_module(library(readutil)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module('../paths').

/** <module> Cell files read as data

The cell value is

    cell(Source, Robot, Tool, ToolFeatures, Table, Cameras, Types, Parts,
         Labels)

with each field a checked list of the facts of that kind; use the
accessors, not the term.  Each accessor raises instantiation_error for
an unbound cell and type_error(cell, C) for anything that is not one.
*/

%!  cell_load(+File, -Cell) is det.
%
%   Read and check the cell file File (a path or an alias such as
%   tskmstr(cells/demo)).  Directives, unknown facts and inconsistent
%   facts are errors; nothing in the file is executed.
%
%   @error existence_error(source_sink, File) if there is no such file.
%   @error syntax_error(_) if the file is not valid Prolog text.
%   @error tskmstr(bad_cell(Source, Term, Reason)) if a fact is wrong
%          (Reason is a term such as unknown_fact, duplicate(Name),
%          unknown_type(Type), unknown_support(Part), support_cycle(Part),
%          missing(Kind), type_error(...)).

cell_load(File, Cell) :-
    must_be(ground, File),
    absolute_file_name(File, Path,
                       [file_type(prolog), access(read)]),
    setup_call_cleanup(
        open(Path, read, In),
        read_terms_(In, Terms),
        close(In)),
    cell_from_terms(Path, Terms, Cell).

read_terms_(In, Terms) :-
    read_term(In, T, [syntax_errors(error)]),
    (   T == end_of_file
    ->  Terms = []
    ;   Terms = [T|Rest],
        read_terms_(In, Rest)
    ).

%!  cell_from_terms(+Source, +Terms, -Cell) is det.
%
%   Check the list of cell facts Terms and make the cell value; Source
%   names where they came from in error terms.  Used by cell_load/2 and
%   by tests and bench programs that generate cells.
%
%   @error tskmstr(bad_cell(Source, Term, Reason)) as cell_load/2.

cell_from_terms(Source, Terms, Cell) :-
    must_be(list, Terms),
    maplist(check_fact_(Source), Terms),
    single_(Source, Terms, cell_format(_), cell_format(Format)),
    (   Format == 1
    ->  true
    ;   bad_(Source, cell_format(Format), unsupported_format)
    ),
    single_(Source, Terms, units(_, _), units(LU, AU)),
    (   LU-AU == mm-degrees
    ->  true
    ;   bad_(Source, units(LU, AU), unsupported_units)
    ),
    single_(Source, Terms, robot(_), robot(RSpec)),
    optional_(Source, Terms, base(_), base(E)),
    optional_(Source, Terms, tool(_), tool(Tool)),
    single_(Source, Terms, table(_, _), table(z(Z), Area)),
    findall(F-X, member(tool_feature(F, X), Terms), ToolFeatures),
    findall(Id-P, member(camera(Id, P), Terms), Cameras),
    findall(T-P, member(part_type(T, P), Terms), Types),
    findall(part(N, T, Pl, S), member(part(N, T, Pl, S), Terms), Parts),
    findall(L-X, member(label(L, X), Terms), Labels),
    unique_keys_(Source, tool_feature, ToolFeatures),
    unique_keys_(Source, camera, Cameras),
    unique_keys_(Source, part_type, Types),
    unique_keys_(Source, label, Labels),
    findall(N-P, member(part(N, _, _, _), Parts), PartKeys),
    unique_keys_(Source, part, PartKeys),
    maplist(check_part_type_(Source, Types), Parts),
    maplist(check_support_(Source, Parts, Types), Parts),
    Cell = cell(Source, robot(RSpec, E), Tool, ToolFeatures,
                table(Z, Area), Cameras, Types, Parts, Labels).

%!  cell_source(+Cell, -Source) is det.
%   The absolute file (or the Source given to cell_from_terms/3).
%   @error type_error(cell, C) if Cell is not a cell
cell_source(Cell, S) :-
    must_be_cell_(Cell),
    Cell = cell(S, _, _, _, _, _, _, _, _).

%!  cell_robot(+Cell, -RobotSpec, -Base) is det.
%   The robot description (a file spec, e.g. tskmstr(robots/excalibur))
%   and the base transform E as xyzrpy(X,Y,Z,R,P,Yw), or `default` when
%   the cell takes the robot description's base(E).
%   @error type_error(cell, C) if Cell is not a cell
cell_robot(Cell, Spec, E) :-
    must_be_cell_(Cell),
    Cell = cell(_, robot(Spec, E), _, _, _, _, _, _, _).

%!  cell_robot_file(+Cell, -File) is det.
%   The absolute path of the robot description.
%   @error existence_error(source_sink, Spec) if it does not exist.
cell_robot_file(Cell, File) :-
    cell_robot(Cell, Spec, _),
    absolute_file_name(Spec, File, [file_type(prolog), access(read)]).

%!  cell_tool(+Cell, -Tool) is det.
%   The gripper frame TOOL relative to the T6 frame, as xyzrpy/6, or
%   `default` when the cell takes the robot description's tool(TOOL).
%   @error type_error(cell, C) if Cell is not a cell
cell_tool(Cell, Tool) :-
    must_be_cell_(Cell),
    Cell = cell(_, _, Tool, _, _, _, _, _, _).

%!  cell_tool_feature(+Cell, ?Name, -Xyzrpy) is nondet.
%   A further frame on the gripper, relative to the gripper frame.
%   @error type_error(cell, C) if Cell is not a cell
cell_tool_feature(Cell, Name, X) :-
    must_be_cell_(Cell),
    Cell = cell(_, _, _, Fs, _, _, _, _, _),
    key_member_(Name, X, Fs).

%!  cell_table(+Cell, -Z, -Area) is det.
%   The table surface height Z and its extent area(X0, Y0, X1, Y1).
%   @error type_error(cell, C) if Cell is not a cell
cell_table(Cell, Z, Area) :-
    must_be_cell_(Cell),
    Cell = cell(_, _, _, _, table(Z, Area), _, _, _, _).

%!  cell_camera(+Cell, ?Id, -Props) is nondet.
%   Props holds pose(xyzrpy(...)), image(W, H) and scale(MmPerPixel).
%   @error type_error(cell, C) if Cell is not a cell
cell_camera(Cell, Id, Props) :-
    must_be_cell_(Cell),
    Cell = cell(_, _, _, _, _, Cs, _, _, _),
    key_member_(Id, Props, Cs).

%!  cell_part_type(+Cell, ?Type, -Props) is nondet.
%   Props holds height(H), silhouette(Shapes) and features([F-X, ...]),
%   and optionally approach(F) (the feature a goal naming the part alone
%   means, doc/world.md).
%   @error type_error(cell, C) if Cell is not a cell
cell_part_type(Cell, Type, Props) :-
    must_be_cell_(Cell),
    Cell = cell(_, _, _, _, _, _, Ts, _, _),
    key_member_(Type, Props, Ts).

%!  cell_part(+Cell, ?Name, ?Type, ?Placement, ?Status) is nondet.
%   A part in the cell.  Placement is table(X, Y, Angle),
%   onto(Feature, Support, Angle) or pose(xyzrpy(...)); Status is known,
%   unknown (only the simulated scene has it) or fixed.
%   @error type_error(cell, C) if Cell is not a cell
cell_part(Cell, Name, Type, Placement, Status) :-
    must_be_cell_(Cell),
    Cell = cell(_, _, _, _, _, _, _, Ps, _),
    (   atom(Name)
    ->  memberchk(part(Name, Type0, Placement0, Status0), Ps),
        Type = Type0, Placement = Placement0, Status = Status0
    ;   member(part(Name, Type, Placement, Status), Ps)
    ).

%!  cell_label(+Cell, ?Label, -Xyzrpy) is nondet.
%   A labelled world feature given in the cell (as if assigned).
%   @error type_error(cell, C) if Cell is not a cell
cell_label(Cell, Label, X) :-
    must_be_cell_(Cell),
    Cell = cell(_, _, _, _, _, _, _, _, Ls),
    key_member_(Label, X, Ls).

%   A cell is the term cell(Source, Robot, Tool, ToolFeatures, Table,
%   Cameras, Types, Parts, Labels) that cell_from_terms/3 makes;
%   anything else given for one is an error, never a silent failure.
must_be_cell_(Cell) :-
    (   compound(Cell),
        functor(Cell, cell, 9)
    ->  true
    ;   must_be(nonvar, Cell),
        type_error(cell, Cell)
    ).

%!  cell_nouns(+Cell, -Nouns) is det.
%
%   The nouns the cell gives the dictionary, a sorted list of atoms: the
%   names of all parts (unknown ones too: the user names the disk before
%   vision has found it), part types, their features, the gripper and its
%   features, and the labels.
%   @error type_error(cell, C) if Cell is not a cell

cell_nouns(Cell, Nouns) :-
    findall(N, cell_noun_(Cell, N), Ns),
    sort(Ns, Nouns).

cell_noun_(_, gripper).
cell_noun_(Cell, N) :- cell_part(Cell, N, _, _, _).
cell_noun_(Cell, N) :- cell_part_type(Cell, N, _).
cell_noun_(Cell, N) :-
    cell_part_type(Cell, _, Props),
    option(features(Fs), Props),
    member(N-_, Fs).
cell_noun_(Cell, N) :- cell_tool_feature(Cell, N, _).
cell_noun_(Cell, N) :- cell_label(Cell, N, _).

% Deterministic when the key is given (keys are unique).
key_member_(Key, Value, Pairs) :-
    (   ground(Key)
    ->  memberchk(Key-Value0, Pairs),
        Value = Value0
    ;   member(Key-Value, Pairs)
    ).

% ----------------------------------------------------------------------
% Checking

bad_(Source, Term, Reason) :-
    throw(error(tskmstr(bad_cell(Source, Term, Reason)), _)).

single_(Source, Terms, Pattern, Fact) :-
    findall(Pattern, member(Pattern, Terms), Found),
    (   Found = [Fact]
    ->  true
    ;   Found == []
    ->  functor(Pattern, Name, Arity),
        bad_(Source, Name/Arity, missing(Name/Arity))
    ;   Found = [_, Second|_],
        bad_(Source, Second, duplicate(Second))
    ).

% At most one fact like Pattern: Fact is it, or Fact's argument stays
% `default` when there is none.
optional_(Source, Terms, Pattern, Fact) :-
    findall(Pattern, member(Pattern, Terms), Found),
    (   Found = [Fact]
    ->  true
    ;   Found == []
    ->  arg(1, Fact, default)
    ;   Found = [_, Second|_],
        bad_(Source, Second, duplicate(Second))
    ).

unique_keys_(Source, Kind, Pairs) :-
    pairs_keys(Pairs, Keys),
    msort(Keys, Sorted),
    (   append(_, [K, K|_], Sorted)
    ->  bad_(Source, Kind, duplicate(K))
    ;   true
    ).

check_fact_(Source, Term) :-
    (   var(Term)
    ->  bad_(Source, Term, not_a_fact)
    ;   Term = (:- _)
    ->  bad_(Source, Term, directive)
    ;   Term = (_ :- _)
    ->  bad_(Source, Term, rule)
    ;   \+ ground(Term)
    ->  bad_(Source, Term, not_ground)
    ;   \+ ( functor(Term, Name, Arity),
              memberchk(Name/Arity, [cell_format/1, units/2, robot/1,
                                     base/1, tool/1, tool_feature/2, (table)/2,
                                     camera/2, part_type/2, part/4,
                                     label/2, motion_default/3]) )
    ->  bad_(Source, Term, unknown_fact)
    ;   catch(valid_fact_(Term), error(Formal, _),
              bad_(Source, Term, Formal))
    ->  true
    ;   bad_(Source, Term, invalid)
    ).

valid_fact_(cell_format(F)) :- must_be(integer, F).
valid_fact_(units(L, A)) :- must_be(atom, L), must_be(atom, A).
valid_fact_(robot(Spec)) :- must_be(ground, Spec).
valid_fact_(base(X)) :- xyzrpy_(X).
valid_fact_(tool(X)) :- xyzrpy_(X).
valid_fact_(tool_feature(N, X)) :- must_be(atom, N), xyzrpy_(X).
valid_fact_(table(z(Z), area(X0, Y0, X1, Y1))) :-
    maplist(must_be(number), [Z, X0, Y0, X1, Y1]).
valid_fact_(camera(Id, Props)) :-
    must_be(integer, Id),
    must_be(list, Props),
    option(pose(P), Props), xyzrpy_(P),
    option(image(W, H), Props),
    must_be(positive_integer, W), must_be(positive_integer, H),
    option(scale(S), Props), must_be(number, S), S > 0.
valid_fact_(part_type(T, Props)) :-
    must_be(atom, T),
    must_be(list, Props),
    option(height(H), Props), must_be(number, H), H > 0,
    option(silhouette(Shapes), Props),
    must_be(list, Shapes), Shapes \== [],
    maplist(shape_, Shapes),
    option(features(Fs), Props),
    must_be(list, Fs),
    maplist(feature_, Fs),
    pairs_keys(Fs, Names),
    sort(Names, Unique),
    length(Names, N), length(Unique, N),
    \+ memberchk(T, Names),
    (   option(approach(A), Props)
    ->  must_be(atom, A),
        (   memberchk(A, Names)
        ->  true
        ;   domain_error(approach_feature(T), A)
        )
    ;   true
    ).
valid_fact_(part(N, T, Placement, Status)) :-
    must_be(atom, N), must_be(atom, T),
    (   memberchk(N, [world, robot, gripper])
    ->  domain_error(part_name, N)
    ;   true
    ),
    placement_(Placement),
    (   memberchk(Status, [known, unknown, fixed])
    ->  true
    ;   domain_error(part_status, Status)
    ).
valid_fact_(motion_default(Verb, Phase, Path)) :-
    must_be(atom, Verb),
    must_be(oneof([approach, travel, depart]), Phase),
    (   Path == joint
    ->  true
    ;   Path = straight(Mm),
        (   Mm == all
        ->  true
        ;   must_be(positive_number_mm_, Mm)
        )
    ->  true
    ;   domain_error(motion_path, Path)
    ).
valid_fact_(label(L, X)) :-
    must_be(atom, L),
    (   L == world
    ->  domain_error(label, L)
    ;   true
    ),
    xyzrpy_(X).

xyzrpy_(X) :-
    (   X = xyzrpy(A, B, C, D, E, F)
    ->  maplist(must_be(number), [A, B, C, D, E, F])
    ;   type_error(xyzrpy, X)
    ).

placement_(table(X, Y, A)) :- !, maplist(must_be(number), [X, Y, A]).
placement_(onto(F, P, A)) :- !,
    must_be(atom, F), must_be(atom, P), must_be(number, A).
placement_(pose(X)) :- !, xyzrpy_(X).
placement_(P) :- type_error(placement, P).

feature_(Name-X) :- !, must_be(atom, Name), xyzrpy_(X).
feature_(F) :- type_error(feature, F).

shape_(hole(S)) :- !, outline_(S).
shape_(S) :- outline_(S).

outline_(circle(X, Y, R)) :- !,
    maplist(must_be(number), [X, Y, R]), R > 0.
outline_(rect(X, Y, W, H, A)) :- !,
    maplist(must_be(number), [X, Y, W, H, A]), W > 0, H > 0.
outline_(polygon(Ps)) :- !,
    must_be(list, Ps),
    length(Ps, N), N >= 3,
    maplist(point_, Ps).
outline_(S) :- type_error(shape, S).

point_(X-Y) :- !, must_be(number, X), must_be(number, Y).
point_(P) :- type_error(point, P).

check_part_type_(Source, Types, part(N, T, Pl, S)) :-
    (   memberchk(T-_, Types)
    ->  true
    ;   bad_(Source, part(N, T, Pl, S), unknown_type(T))
    ).

% An onto/3 placement must name a feature of a part of the cell, and
% following supports must end on the table (no cycle).  An unknown part
% (seen by vision only) must stand on the table.
check_support_(Source, Parts, Types, Part) :-
    Part = part(N, _, Pl, Status),
    (   Status == unknown, Pl \= table(_, _, _)
    ->  bad_(Source, Part, unknown_part_not_on_table(N))
    ;   true
    ),
    support_chain_(Source, Parts, Types, Part, [N]).

support_chain_(Source, Parts, Types, Part, Seen) :-
    Part = part(N, _, Pl, _),
    (   Pl = onto(F, S, _)
    ->  (   memberchk(part(S, ST, SPl, SStatus), Parts)
        ->  true
        ;   bad_(Source, Part, unknown_support(S))
        ),
        (   SStatus == unknown
        ->  bad_(Source, Part, support_unknown(S))
        ;   true
        ),
        memberchk(ST-TProps, Types),
        option(features(Fs), TProps),
        (   memberchk(F-_, Fs)
        ->  true
        ;   bad_(Source, Part, unknown_feature(F, S))
        ),
        (   memberchk(S, Seen)
        ->  bad_(Source, Part, support_cycle(N))
        ;   support_chain_(Source, Parts, Types,
                           part(S, ST, SPl, SStatus), [S|Seen])
        )
    ;   true
    ).

:- multifile prolog:message//1.

prolog:message(error(tskmstr(bad_cell(Source, Term, Reason)), _)) -->
    [ 'Cell file ~w: ~p: '-[Source, Term] ],
    bad_cell_reason_(Reason).

bad_cell_reason_(missing(What)) --> !, [ 'missing fact ~w'-[What] ].
bad_cell_reason_(duplicate(What)) --> !, [ 'duplicate ~p'-[What] ].
bad_cell_reason_(unknown_type(T)) --> !, [ 'no part_type ~w'-[T] ].
bad_cell_reason_(unknown_support(P)) --> !, [ 'no part ~w to rest on'-[P] ].
bad_cell_reason_(unknown_feature(F, P)) --> !,
    [ 'part ~w has no feature ~w'-[P, F] ].
bad_cell_reason_(support_cycle(P)) --> !,
    [ 'part ~w rests on itself through its supports'-[P] ].
bad_cell_reason_(Reason) --> [ '~p'-[Reason] ].

%!  cell_motion_default(+Cell, ?Verb, ?Phase, -Path) is nondet.
%
%   The cell file's motion_default(Verb, Phase, Path) facts
%   (doc/world.md): how the planner moves the gripper in Phase
%   (approach: the end of a motion onto a grasp or a goal; travel: the
%   rest; depart: the start of the motion after a grasp or a release)
%   of a command with Verb when the command says nothing: Path is
%   joint (one joint-interpolated MOVETO, its sweep checked) or
%   straight(Mm) (a straight line over the last, or first, Mm mm;
%   straight(all) for the whole motion).  The facts are read from the
%   cell's source file again: they are few and asked once a command.
%   @error type_error(cell, C) if Cell is not a cell
cell_motion_default(Cell, Verb, Phase, Path) :-
    cell_source(Cell, Source),
    (   atom(Source),
        exists_file(Source)
    ->  read_file_to_terms(Source, Terms, []),
        member(motion_default(Verb, Phase, Path), Terms)
    ;   fail
    ).

:- multifile error:has_type/2.
error:has_type(positive_number_mm_, X) :-
    number(X),
    X > 0.
