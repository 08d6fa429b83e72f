/*  Teach mode (thesis 5.5.1, 6.1.3; issue 9): explaining an unknown
    command in English.

    The unknown command stays in view; yes/no questions decide which of
    its terms are general (each becomes a variable throughout the taught
    task); then the user types the explanation, command by command, each
    parsed, resolved and run against a copy of the world model with the
    dry-run primitives (solved and checked, never sent), so that a frame
    that does not exist or a target out of reach is reported while
    teaching (the thesis's 6.1.4 names the lack of this its serious
    failing).  An unknown command inside an explanation opens a teach
    session on it (descent); `end` finishes the innermost one (ascent).
    When the outermost session ends, the task joins the library and the
    system asks `Execute?(y/n)`.
*/
:- module(teach,
          [ teach_unknown/4,           % +Session0, +Verb, +Template, -Session
            generalise/4               % +Map, +Term0, -Term, -VarNames
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(dialogue).
:- use_module(session).
:- use_module('../tasks/interpreter').
:- use_module('../tasks/task_library').
:- use_module('../tasks/task_file').
:- use_module('../tasks/frames', [unit_noun/2, template_words/2]).
:- use_module('../language/semantics', [template_readings/2]).

/** <module> Teach mode

The teach context, threaded through nested sessions, is

    teach(Library, World, LangCtx)

the task library (which grows as inner sessions end), the world model
copy the explanation runs on (a cell_state), and the language context.
*/

%!  teach_unknown(+Session0, +Verb, +Template, -Session) is det.
%
%   The session's teach service: teach the unknown command Template
%   (resolved), add the task, and offer to execute it.  End of input
%   abandons the teaching; nothing is added.

teach_unknown(S0, _Verb, T, S) :-
    session_dialogue(S0, D),
    session_library(S0, Lib0),
    session_state(S0, W0),
    session_lang(S0, LC0),
    last_command_text_(S0, Text),
    catch(( teach_(S0, 0, [], T, Text, teach(Lib0, W0, LC0),
                   teach(Lib, _, LC)),
            Taught = true ),
          Ball,
          ( abandon_ball_(Ball),
            dialogue_note(D, "teaching abandoned: nothing was added", []),
            Lib = Lib0, LC = LC0, Taught = false
          )),
    session_update(S0, [library(Lib), lang(LC)], S1),
    (   Taught == false
    ->  S = S1,
        dialogue_say(D, "Not done", [])
    ;   % a line that is no answer (batch) is read as the next command
        catch(dialogue_ask_yn(D, "Execute?(y/n)", Answer), cancelled,
              Answer = no),
        (   Answer == yes
        ->  session_execute(T, S1, S)
        ;   S = S1
        )
    ).

abandon_ball_(Ball) :-
    (   memberchk(Ball, [teach_abandoned, teach_cancelled, cancelled])
    ->  true
    ;   throw(Ball)
    ).

last_command_text_(S, Text) :-
    session_log(S, Entries),
    (   last(Entries, entry(_, Text, _, _, _))
    ->  true
    ;   Text = ""
    ).

% teach_(+Session, +Depth, +Heads, +Template, +Text, +Teach0, -Teach)
% Heads: the generalised heads of the sessions in progress above and
% this one, so that a command calling one of them (recursion) is taken
% as a call, not as an unknown task.
teach_(S, Depth, Heads0, T0, Text, teach(Lib0, W0, LC0), teach(Lib, W, LC)) :-
    session_dialogue(S, D),
    resolve_taught_(S, T0, W0, T),
    T = com(v(Verb, _), _, _, _),
    dialogue_say(D, "----- Teach Interface ~w -----", [Depth]),
    dialogue_say(D, "? ~s", [Text]),
    questions_(D, T, Map),
    generalise(Map, T, GenHead, _),
    dialogue_say(D, "ACTION: ~w", [Verb]),
    dialogue_say(D, "  type English commands; 'list': the tasks; \c
                     'cut': commit to this task here; 'end': finish", []),
    dialogue_say(D, "PATH:", []),
    explain_(S, Depth, [GenHead|Heads0], teach(Lib0, W0, LC0),
             teach(Lib1, W, LC), [], RevBody),
    reverse(RevBody, Body0),
    generalise(Map, T-Body0, Head-Body, Names),
    Task = task(Head, Body, Names),
    task_library_add(Task, Lib1, Lib, Added),
    length(Body, N),
    (   Added == added
    ->  session_journal_task(S, Task),
        dialogue_note(D, "task ~w taught: ~d step(s)", [Verb, N])
    ;   dialogue_note(D, "task ~w: the library already has this clause; \c
                          not added again", [Verb])
    ),
    dialogue_say(D, "----- end of ~w (level ~w) -----", [Verb, Depth]).

% The command being taught, its frames resolved as the explanation's
% will be (in the abstract when no such part is in the cell), so that
% its head matches the command when it is run.  A frame that cannot be
% resolved is reported and left as the user typed it.
resolve_taught_(S, T0, W0, T) :-
    session_service(S, dry_primitives, Dry),
    (   Dry \== none
    ->  session_port(S, Port),
        catch(( once(call(Dry, Port, begin, W0, W1)),
                once(call(Dry, Port, resolve, T0, T1, W1, _)) ),
              E, true),
        (   var(E)
        ->  T = T1
        ;   E == cancelled
        ->  throw(E)
        ;   session_dialogue(S, D),
            dialogue_message(D, warning, E),
            T = T0
        )
    ;   T = T0
    ).

% The same without a word to the user (no questions: none is asked,
% every one taken as no): is this a call of a task being taught?
quiet_resolution_(S, T0, W0, T) :-
    session_service(S, dry_primitives, Dry),
    Dry \== none,
    catch(( once(call(Dry, none, begin, W0, W1)),
            once(call(Dry, none, resolve, T0, T, W1, _)) ),
          _, fail).

% 5.5.1: whether the command generalises at all; then each noun; then
% each locative modifier.  Map is a list w(Word, Var, LocVar).
questions_(D, T, Map) :-
    template_words_(T, Nouns, Locs),
    catch(( word_answer_(D, "Is this command meant generally, not just \c
                             for these objects?(y/n)", General),
            (   General == no
            ->  Map = []
            ;   foldl(ask_noun_(D), Nouns, [], Map1),
                foldl(ask_loc_(D), Locs, Map1, Map)
            ) ),
          teach_rest_yes,
          rest_yes_(D, Nouns, Locs, Map)).

% Issue 13: a command typed where a generality question stands (a batch
% file written without knowing how many words are asked about) is the
% first step: the words not yet answered are taken as meant generally
% (the default of 5.5.1's questions), and teaching goes on.
rest_yes_(D, Nouns, Locs, Map) :-
    dialogue_note(D, "the other words taken as meant generally: \c
                      teaching goes on, that line is its first step", []),
    pairs_values(Locs, LocWords),
    append(Nouns, LocWords, Words0),
    list_to_set(Words0, Words),
    foldl(add_word_(yes), Words, [], Map).

% A word's question; a line that is no answer (batch) ends the
% questions (teach_rest_yes); cancel still cancels.
word_answer_(D, Q, A) :-
    catch(dialogue_ask_yn(D, Q, A0), cancelled, A0 = not_an_answer),
    (   A0 == not_an_answer
    ->  (   D = dialogue(_, _, batch, Pending),
            arg(1, Pending, [_|_])
        ->  throw(teach_rest_yes)
        ;   throw(cancelled)
        )
    ;   A = A0
    ).

ask_noun_(D, W, Map0, Map) :-
    (   memberchk(w(W, _, _), Map0)
    ->  Map = Map0
    ;   format(string(Q), "Is the ~w meant for anything, not just the \c
                           ~w?(y/n)", [W, W]),
        word_answer_(D, Q, A),
        add_word_(A, W, Map0, Map)
    ).

ask_loc_(D, P-W, Map0, Map) :-
    (   memberchk(w(W, _, _), Map0)
    ->  Map = Map0
    ;   format(string(Q), "Is '~w ~w' meant for any object, not just \c
                           the ~w?(y/n)", [P, W, W]),
        word_answer_(D, Q, A),
        add_word_(A, W, Map0, Map)
    ).

add_word_(yes, W, Map, [w(W, _, _)|Map]).
add_word_(no, _, Map, Map).

% The nouns of a template (frame heads and task-plan objects) and its
% locative modifiers (Prep-Object), in order, without repeats, without
% units and the world.
template_words_(com(_, IO, DO, Plan), Nouns, Locs) :-
    plan_frames_(Plan, PFs),
    include(is_frame_, [IO, DO|PFs], Frames),
    findall(N, ( member(f(N, _), Frames), atom(N), \+ unit_noun(N, _) ),
            Nouns0),
    list_to_set(Nouns0, Nouns),
    findall(P-X, ( member(f(_, Adjs), Frames), adj_loc_(Adjs, P, X),
                   atom(X), X \== world, \+ memberchk(X, Nouns) ),
            Locs0),
    list_to_set(Locs0, Locs).

is_frame_(F) :-
    nonvar(F),
    F = f(_, _).

plan_frames_(tskpln(S, P, G), Fs) :-
    !,
    findall(f(N, A), ( member(L, [S, P, G]), is_list(L), member(I, L),
                       compound(I),
                       compound_name_arguments(I, _, [_, N, A]) ),
            Fs).
plan_frames_(_, []).

adj_loc_(Adjs, P, X) :-
    is_list(Adjs),
    member(loc(P0, X0, A0), Adjs),
    (   P = P0, X = X0
    ;   adj_loc_(A0, P, X)
    ).

%!  generalise(+Map, +Term0, -Term, -VarNames) is det.
%
%   5.5.1: every generalised word of Map becomes its variable throughout
%   Term0: a noun f(Word, Adjs) becomes f(WORD, Adjs') (f(WORD, WORD_LOC)
%   when it has no adjectives), a locative loc(P, Word, Adjs) becomes
%   loc(P, WORD, WORD_LOC), and so for task-plan items.  VarNames names
%   the variables used: 'BOLT1' = V, 'BOLT1_LOC' = L.

generalise(Map, T0, T, Names) :-
    gen_(Map, T0, T),
    term_variables(T, Vars),
    foldl(word_names_(Vars), Map, Names, []).

% Names of the variables of one word that the term uses (no findall: it
% would copy the variables).
word_names_(Vars, w(W, WV, LV), Names0, Names) :-
    upcase_atom(W, Up),
    atom_concat(Up, '_LOC', UpLoc),
    used_name_(Vars, Up, WV, Names0, Names1),
    used_name_(Vars, UpLoc, LV, Names1, Names).

used_name_(Vars, Name, V, Names0, Names) :-
    (   member(V1, Vars),
        V1 == V
    ->  Names0 = [Name = V|Names]
    ;   Names0 = Names
    ).

gen_(_, X, X) :-
    var(X),
    !.
gen_(Map, f(N, Adjs), f(N1, Adjs1)) :-
    atom(N),
    !,
    (   memberchk(w(N, V, LV), Map)
    ->  N1 = V,
        (   Adjs == []
        ->  Adjs1 = LV
        ;   gen_(Map, Adjs, Adjs1)
        )
    ;   N1 = N,
        gen_(Map, Adjs, Adjs1)
    ).
gen_(Map, loc(P, X, XA), loc(P, X1, XA1)) :-
    atom(X),
    !,
    (   memberchk(w(X, V, LV), Map)
    ->  X1 = V,
        XA1 = LV
    ;   X1 = X,
        gen_(Map, XA, XA1)
    ).
gen_(Map, Item, Item1) :-
    compound(Item),
    compound_name_arguments(Item, Name, [Prep, N, Adjs]),
    memberchk(Name, [gl, src, pth]),
    atom(N),
    !,
    gen_(Map, f(N, Adjs), f(N1, Adjs1)),
    compound_name_arguments(Item1, Name, [Prep, N1, Adjs1]).
gen_(Map, T0, T) :-
    compound(T0),
    !,
    compound_name_arguments(T0, Name, Args0),
    maplist(gen_(Map), Args0, Args),
    compound_name_arguments(T, Name, Args).
gen_(_, X, X).

% The explanation: read commands until `end`.
explain_(S, Depth, Heads, Teach0, Teach, Body0, Body) :-
    session_dialogue(S, D),
    format(string(Prompt), "teach ~w> ", [Depth]),
    dialogue_read_command(D, Prompt, Line),
    (   Line == end_of_file
    ->  throw(teach_abandoned)
    ;   Line == ""
    ->  explain_(S, Depth, Heads, Teach0, Teach, Body0, Body)
    ;   string_lower(Line, "end")
    ->  Teach = Teach0,
        Body = Body0
    ;   string_lower(Line, "list")
    ->  list_tasks_(D, Teach0),
        explain_(S, Depth, Heads, Teach0, Teach, Body0, Body)
    ;   string_lower(Line, "cut")
    ->  dialogue_note(D, "cut: once here, no other task for this command \c
                          is tried", []),
        explain_(S, Depth, Heads, Teach0, Teach, [!|Body0], Body)
    ;   split_string(Line, " ", " ", [P0|Args]),
        string_lower(P0, "picture"),
        length(Args, NA), NA =< 1
    ->  teach_picture_(S, Args, Teach0),
        explain_(S, Depth, Heads, Teach0, Teach, Body0, Body)
    ;   teach_keyword_(Line, K)
    ->  once(teach_keyword_run_(K, S, Teach0, Body0)),
        explain_(S, Depth, Heads, Teach0, Teach, Body0, Body)
    ;   explain_line_(S, Depth, Heads, Line, Teach0, Teach1, Body0, Body1),
        explain_(S, Depth, Heads, Teach1, Teach, Body1, Body)
    ).

% Teach mode's keywords (not new verbs): world (the teach copy of the
% world model), log, help, save (the library so far), cancel (abandon
% this explanation), exit (abandon teaching; the session goes on).
teach_keyword_(Line, cancel) :-
    % never mind: cancel by another name (issue 13)
    split_string(Line, " ", " .", Ws0),
    exclude(==(""), Ws0, Ws),
    maplist(string_lower, Ws, ["never", "mind"]),
    !.
teach_keyword_(Line, K) :-
    % the English forms of the session keywords (stop the robot, undo
    % that, do it again, repeat that, cancel that; quit or bye: exit),
    % never offered as new verbs here either
    split_string(Line, " ", " ", Ws0),
    exclude(==(""), Ws0, Ws1),
    maplist(teach_keyword_word_, Ws1, Ws),
    session_keyword_phrase(Ws, K0),
    !,
    (   K0 == leave
    ->  K = exit
    ;   K = K0
    ).
teach_keyword_(Line, save(File)) :-
    % save FILE, as at the prompt: a keyword here too, not a new verb
    split_string(Line, " ", " ", Ws0),
    exclude(==(""), Ws0, [W0, File]),
    string_lower(W0, "save"),
    !.
teach_keyword_(Line, K) :-
    split_string(Line, " ", " .", [W0]),
    string_lower(W0, W),
    atom_string(K, W),
    memberchk(K, [world, log, help, save, cancel, exit, stop, undo,
                  again]).

teach_keyword_word_(W, A) :-
    string_lower(W, L0),
    split_string(L0, "", ".!", [L]),
    atom_string(A, L).

teach_keyword_run_(world, S, teach(_, W, _), _) :-
    session_dialogue(S, D),
    session_service(S, describe, Describe),
    call(Describe, D, W).
teach_keyword_run_(log, S, _, Body) :-
    session_dialogue(S, D),
    length(Body, N),
    dialogue_say(D, "~d step(s) explained so far:", [N]),
    reverse(Body, Steps),
    forall(member(T, Steps),
           ( T == ! -> dialogue_say(D, "  cut", [])
           ; template_words(T, Ws), dialogue_say(D, "  ~s", [Ws]) )).
teach_keyword_run_(help, S, _, _) :-
    session_dialogue(S, D),
    forall(teach_help_(L), dialogue_say(D, "~w", [L])).
teach_keyword_run_(save, S, teach(Lib, _, _), _) :-
    session_dialogue(S, D),
    (   session_option(S, journal(_))
    ->  dialogue_note(D, "the task is saved when its explanation ends \c
                          (end); the finished tasks are in the journal", [])
    ;   dialogue_note(D, "save: finish the explanation first (end), \c
                          then save at the prompt", [])
    ),
    _ = Lib.
teach_keyword_run_(save(File), S, _, _) :-
    session_dialogue(S, D),
    dialogue_note(D, "save ~s: not while teaching; finish the explanation \c
                      first (end), then save ~s at the prompt",
                  [File, File]).
teach_keyword_run_(cancel, _, _, _) :-
    throw(teach_cancelled).
teach_keyword_run_(exit, S, _, _) :-
    session_dialogue(S, D),
    dialogue_note(D, "exit: teaching abandoned; type exit again at the \c
                      prompt to leave", []),
    throw(teach_abandoned).
teach_keyword_run_(K, S, _, _) :-
    memberchk(K, [stop, undo, again]),
    session_dialogue(S, D),
    dialogue_note(D, "~w: not while teaching (nothing moves in teach \c
                      mode); end or cancel the explanation first", [K]).

% picture FILE: the world the explanation is dry-run on (the teach
% copy, after the steps explained so far).
teach_picture_(S, Args, teach(_, W, _)) :-
    session_dialogue(S, D),
    (   Args = [F]
    ->  atom_string(File, F)
    ;   dialogue_ask_line(D, "Write the picture to which file?", L),
        (   ( L == end_of_file ; L == "" )
        ->  File = none
        ;   atom_string(File, L)
        )
    ),
    (   File == none
    ->  dialogue_note(D, "no file given", [])
    ;   session_service(S, picture, P),
        catch(( call(P, File, W),
                dialogue_note(D, "picture of the dry-run world written to \c
                                  ~w", [File]) ),
              E, dialogue_message(D, error, E))
    ).

teach_help_("Teach mode: type the explanation, one English command a line.").
teach_help_("  end     finish this explanation (the task is added)").
teach_help_("  cut     commit to this task at this point").
teach_help_("  list    the tasks taught so far").
teach_help_("  world   the world model the explanation is tried on").
teach_help_("  picture FILE  the views of that world to FILE (.svg, .png)").
teach_help_("  log     the steps explained so far").
teach_help_("  cancel  abandon this explanation").
teach_help_("  exit    abandon teaching").

list_tasks_(D, teach(Lib, _, _)) :-
    task_library_listing(Lib, Text),
    dialogue_say_text(D, Text).

explain_line_(S, Depth, Heads, Line, teach(Lib, W0, LC0), Teach, Body0,
              Body) :-
    session_dialogue(S, D),
    catch(session_parse(S, Line, LC0, Templates, LC1), E, true),
    (   E == interrupted
    ->  throw(E)
    ;   nonvar(E)
    ->  dialogue_message(D, error, E),
        Teach = teach(Lib, W0, LC0),
        Body = Body0
    ;   dialogue_note(D, "Syntax : ok", []),
        foldl(explain_template_(S, Depth, Heads, Line), Templates,
              ok-(teach(Lib, W0, LC1)-Body0), Status-(Teach1-Body1)),
        line_kept_(Status, D, teach(Lib, W0, LC0), Body0, Teach1, Body1,
                   Teach, Body)
    ).

% A line is one group of steps: when one of its commands is refused,
% the commands before it on the line are not kept either (the task, and
% the world it is dry-run on, stay as they were before the line); the
% tasks taught on the way stay taught.
line_kept_(ok, _, _, _, Teach, Body, Teach, Body).
line_kept_(failed, D, teach(_, W0, _), Body0, teach(Lib, _, LC), Body1,
           teach(Lib, W0, LC), Body0) :-
    length(Body0, N0),
    length(Body1, N1),
    K is N1 - N0,
    (   K > 0
    ->  dialogue_note(D, "nor the ~d command(s) before it on this line: \c
                          a line is added whole or not at all; the task \c
                          keeps its ~d step(s)", [K, N0])
    ;   true
    ).

% One template of the explanation; after a failure the rest of the line
% is skipped.  The template is planned on the teach copy of the world
% (plan only, nothing sent; a part type with no instance in the cell is
% checked against the object library and the step marked unverified).
explain_template_(_, _, _, _, _, failed-TB, failed-TB) :-
    !.
explain_template_(S, Depth, Heads, Line, T0, ok-(teach(Lib, W0, LC)-Body0),
                  Status-(Teach-Body)) :-
    session_dialogue(S, D),
    (   T0 = cond(_, _, _)
    ->  not_added_(D, error(tskmstr(unsupported_condition(teach)), _)),
        Status = failed, Teach = teach(Lib, W0, LC), Body = Body0
    ;   member(H, Heads),
        H = com(v(HV, _), _, _, _),
        T0 = com(v(HV, _), _, _, _),
        (   \+ \+ H = T0
        ->  true
        ;   quiet_resolution_(S, T0, W0, TR),
            \+ \+ H = TR
        )
    ->  T0 = com(v(RV, _), _, _, _),
        dialogue_note(D, "a call of ~w, being taught: not run while \c
                          teaching", [RV]),
        Status = ok, Teach = teach(Lib, W0, LC), Body = [T0|Body0]
    ;   teach_reading_(S, Lib, T0, W0, T0R),
        dry_run_(S, Lib, T0R, W0, W2, Outcome, T),
        (   Outcome == ok
        ->  Status = ok, Teach = teach(Lib, W2, LC), Body = [T|Body0]
        ;   Outcome = unknown_task(Verb, TU)
        ->  format(string(Q), "Unknown Task: ~w Do you wish to enter Teach \c
                               mode?(y/n)", [Verb]),
            dialogue_ask_yn(D, Q, Answer),
            (   Answer == yes
            ->  Depth1 is Depth + 1,
                catch(( teach_(S, Depth1, Heads, TU, Line, teach(Lib, W0, LC),
                               teach(Lib1, W3, LC3)),
                        Status = ok, Teach = teach(Lib1, W3, LC3),
                        Body = [TU|Body0] ),
                      teach_cancelled,
                      ( dialogue_note(D, "explanation of ~w cancelled: not \c
                                          added to the task", [Verb]),
                        Status = failed, Teach = teach(Lib, W0, LC),
                        Body = Body0 ))
            ;   dialogue_note(D, "not added to the task", []),
                Status = failed, Teach = teach(Lib, W0, LC), Body = Body0
            )
        ;   Outcome = failed(E2),
            not_added_(D, E2),
            Status = failed, Teach = teach(Lib, W0, LC), Body = Body0
        )
    ).

not_added_(D, E) :-
    dialogue_message(D, error, E),
    dialogue_note(D, "not added to the task; type it again or go on", []).

% The dry run: the interpreter plans T0 on the teach copy W0 (every
% check of a real command: frames, task equation, limits, gripper range,
% geometry) and executes nothing.  T is T0 with its frames as resolved.
% The readings of a step (semantics.pl, template_readings/2: a
% placement's goal, the gripper `onto` a frame): the first that plans
% on a quiet dry run; else, when the step as it is is no task (`put X
% on Y` read as `put the X that is on Y`), a reading that fails with an
% error (its refusal is said, as at the prompt: session.pl,
% reading_among_/5); else the step as it is.
teach_reading_(S, Lib, T0, W0, T) :-
    template_readings([T0], [[T0]|Others]),
    (   Others == []
    ->  T = T0
    ;   quiet_plans_(S, Lib, W0, [T0])
    ->  T = T0
    ;   member([T1], Others),
        quiet_plans_(S, Lib, W0, [T1])
    ->  T = T1
    ;   quiet_outcome_(S, Lib, W0, [T0], unknown_task(_, _)),
        member([T1], Others),
        quiet_outcome_(S, Lib, W0, [T1], failed(_))
    ->  T = T1                          % its error, not Unknown Task
    ;   T = T0
    ).

quiet_plans_(S, Lib, W0, Ts) :-
    quiet_outcome_(S, Lib, W0, Ts, ok).

% The outcome of Ts on a quiet dry run (nothing said, nothing asked).
quiet_outcome_(S, Lib, W0, Ts, Outcome) :-
    session_update(S, [library(Lib)], S1),
    session_interpreter(S1, dry, [port(session:reading_port_)], Env),
    catch(interpret_command(Ts, Env, W0, _, Outcome0, _), _, fail),
    Outcome0 = Outcome.

dry_run_(S, Lib, T0, W0, W, Outcome, T) :-
    session_update(S, [library(Lib)], S1),
    session_interpreter(S1, dry, [], Env),
    interpret_command([T0], Env, W0, W, Outcome, report(Trace, _, _)),
    (   member(E, Trace),
        ( E = primitive(0, T1) ; E = call(0, T1) )
    ->  T = T1
    ;   T = T0
    ).
