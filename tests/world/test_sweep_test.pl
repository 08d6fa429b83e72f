/*  The sweep's bound pre-test in one foreign call
    (kinematics:robot_fk_tool_sweep_test/6 over
    safety:safety_scene_sweep_test/2, used by
    kinematics_path:joint_sweep_check/4): over many random arcs through
    the parts of tests/world/safety_cell.pl and the demo cell, with the
    gripper free, grasping, holding a part and inserting it, the samples
    the C++ test flags are exactly those safety.pl's quick test (its
    Prolog code, no memo) does not show clear, each flagged pose is the
    one robot_fk_tool_sweep/5 gives, every sample it shows clear has the
    verdict ok of safety_scene_pose/3, and the planner's check of a
    sweep gives the same refusal (the same sample, reason and depth) or
    the same success with the pre-test as without.  Then the errors,
    and the scene of the world term asked about last (scene_last).
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(settings)).
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/kinematics_path').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/world/taskeq').
:- use_module('../../prolog/world/safety').
:- use_module('../../prolog/tasks/executor').
:- use_module(library(prolog_wrap)).

own_(W) :-
    cell_load('tests/world/safety_cell.pl', Cell),
    cell_world(Cell, W).

demo_disk_(W) :-
    cell_load(tskmstr(cells/demo), Cell),
    cell_world(Cell, W0),
    world_insert_seen(W0, 2, object(1, 'DISK', 167.7, 80, -57.89),
                      disk, W).

gripper_(node(gripper, gripper)).

% The worlds and scene options of the test: World-Options-Name, with the
% joints the arcs are drawn about (the gripper near the parts).
scene_case_(W, [], Q, free) :-
    own_(W0),
    gripper_(G),
    world_move(W0, move(G, onto, node(top, nut)), _, W),
    world_joints(W, Q).
scene_case_(W, [grasp(nut)], Q, grasp) :-
    scene_case_(W, [], Q, free).
scene_case_(W, [], Q, holding) :-
    scene_case_(W0, [], _, free),
    gripper_(G),
    world_affix(W0, G, node(top, nut), W1),
    world_move(W1, translate(G, v(0, 0, 30)), _, W),
    world_joints(W, Q).
scene_case_(W, [insert(bolt)], Q, insert) :-
    scene_case_(W, [], Q, holding).
scene_case_(W, [grasp(disk)], Q, demo_grasp) :-
    demo_disk_(W0),
    gripper_(G),
    world_move(W0, move(G, to, node(grasp_point, disk)), _, W),
    world_joints(W, Q).
scene_case_(W, [clearance(0)], Q, no_clearance) :-
    scene_case_(W, [], Q, free).

% Joints about Q: each joint up to Spread degrees away.
near_joints_(Q, Spread, J) :-
    maplist([A, B]>>( B is A + (random_float * 2 - 1) * Spread ), Q, J).

% The samples safety.pl's own quick test (quick_/5, no memo of margins)
% does not show clear, of the N samples from J0 to J1.
reference_flags_(R, Scene, J0, J1, N, Flags) :-
    robot_fk_tool_sweep(R, J0, J1, N, Gs),
    Scene = safety_scene(TableZ, Tol, _, _, _, _, _, _, _, Quick, _),
    findall(I-G, ( nth1(I, Gs, G),
                   nb_delete(safety_margins),
                   safety:quick_(Quick, G, TableZ, Tol, Q),
                   Q \== clear ),
            Flags).

arc_(Q, J0, J1, N) :-
    random_between(5, 60, Spread),
    near_joints_(Q, Spread, J0),
    near_joints_(Q, Spread, J1),
    random_between(1, 60, N).

:- begin_tests(sweep_test).

test(flags_are_the_quick_tests, [Bad, Some] == [[], true]) :-
    set_random(seed(2718)),
    findall(Name-K,
            ( scene_case_(W, Opts, Q, Name),
              world_robot(W, R),
              safety_scene(W, Opts, Scene),
              safety_scene_sweep_test(Scene, Test),
              between(1, 80, K),
              arc_(Q, J0, J1, N),
              robot_fk_tool_sweep_test(R, J0, J1, N, Test, Flags),
              reference_flags_(R, Scene, J0, J1, N, Ref),
              Flags \== Ref ),
            Bad),
    % the arcs do flag samples, and do leave some clear
    (   scene_case_(W, [], Q, free),
        world_robot(W, R),
        safety_scene(W, [], Scene),
        safety_scene_sweep_test(Scene, Test),
        findall(L-N, ( between(1, 40, _),
                       arc_(Q, J0, J1, N),
                       robot_fk_tool_sweep_test(R, J0, J1, N, Test, Fs),
                       length(Fs, L) ),
                LNs),
        member(L1-N1, LNs), L1 > 0, L1 < N1,
        member(0-_, LNs)
    ->  Some = true
    ;   Some = false
    ).

test(clear_samples_are_ok, Bad == []) :-
    set_random(seed(31415)),
    findall(Name-I,
            ( scene_case_(W, Opts, Q, Name),
              world_robot(W, R),
              safety_scene(W, Opts, Scene),
              safety_scene_sweep_test(Scene, Test),
              between(1, 40, _),
              arc_(Q, J0, J1, N),
              robot_fk_tool_sweep_test(R, J0, J1, N, Test, Flags),
              robot_fk_tool_sweep(R, J0, J1, N, Gs),
              nth1(I, Gs, G),
              \+ memberchk(I-_, Flags),
              safety_scene_pose(Scene, G, V),
              V \== ok ),
            Bad).

% What the planner's sweep check gives (executor.pl's path_check_/5 is
% the check; here safety_scene_pose/3 itself): ok or the refusal.
sweep_outcome_(R, J0, J1, Scene, Extra, Outcome) :-
    catch(( joint_sweep_check(R, J0, J1,
                              [check(sweep_check_(Scene))|Extra]),
            Outcome = ok ),
          error(E, _),
          Outcome = E).

sweep_check_(Scene, G, V) :-
    safety_scene_pose(Scene, G, V).

test(sweep_check_same_outcomes, [Bad, Refused] == [[], true]) :-
    set_random(seed(1618)),
    findall(O1-O2,
            ( scene_case_(W, Opts, Q, _),
              world_robot(W, R),
              safety_scene(W, Opts, Scene),
              safety_scene_sweep_test(Scene, Test),
              between(1, 40, _),
              arc_(Q, J0, J1, _),
              sweep_outcome_(R, J0, J1, Scene, [checked(true)], O1),
              sweep_outcome_(R, J0, J1, Scene,
                             [checked(true), sweep_test(Test)], O2) ),
            Pairs),
    exclude([A-B]>>(A == B), Pairs, Bad),
    (   member(tskmstr(path_refused(sweep, _, check(refused(inside(_, _,
                                                                   _))))) -_,
               Pairs),
        member(tskmstr(path_refused(sweep, _,
                                    check(refused(below_table(_, _)))))-_,
               Pairs),
        member(ok-_, Pairs)
    ->  Refused = true
    ;   Refused = false
    ).

test(sweep_check_limits_as_joint_sweep,
     [ error(tskmstr(path_refused(sweep, _, joint_limit(5, 130, _, _))),
             _) ]) :-
    scene_case_(W, [], _, free),
    world_robot(W, R),
    safety_scene(W, [], Scene),
    safety_scene_sweep_test(Scene, Test),
    joint_sweep_check(R, [0, 0, -90, 0, -90, 0], [0, 0, -90, 0, 130, 0],
                      [check(sweep_check_(Scene)), sweep_test(Test)]).

test(sweep_check_without_test_is_joint_sweep, O == ok) :-
    scene_case_(W, [], Q, free),
    world_robot(W, R),
    safety_scene(W, [], Scene),
    Q = [A|Qs],
    A1 is A + 5,
    sweep_outcome_(R, Q, [A1|Qs], Scene, [], O).

% The scene's compiled test (kinematics:sweep_test_compile/2) flags what
% its data flag, read at every call.
test(compiled_test_is_its_data, [Bad, N] == [[], 600]) :-
    set_random(seed(1618)),
    findall(Name-Same,
            ( scene_case_(W, Opts, Q, Name),
              world_robot(W, R),
              safety_scene(W, Opts, Scene),
              safety_scene_sweep_test(Scene, Compiled),
              Scene = safety_scene(TableZ, Tol, _, _, _, _, _, _, _,
                                   quick(_, Moving, Colls), _),
              safety:sweep_things_(Moving, Colls, Things),
              Data = sweep_test(TableZ, Tol, Things),
              between(1, 100, _),
              arc_(Q, J0, J1, N0),
              robot_fk_tool_sweep_test(R, J0, J1, N0, Compiled, Flags),
              robot_fk_tool_sweep_test(R, J0, J1, N0, Data, Flags1),
              robot_fk_tool(R, J1, G),
              (   sweep_test_clear(Compiled, G)
              ->  C = clear
              ;   C = flagged
              ),
              (   sweep_test_clear(Data, G)
              ->  C1 = clear
              ;   C1 = flagged
              ),
              (   Flags-C == Flags1-C1
              ->  Same = true
              ;   Same = false
              ) ),
            Cases),
    length(Cases, N),
    include([_-S]>>( S == false ), Cases, Bad).

test(compile_bad_test, [ error(type_error(sweep_test, nothing), _) ]) :-
    sweep_test_compile(nothing, _).

test(bad_test_term, [ error(type_error(sweep_test, nothing), _) ]) :-
    scene_case_(W, [], Q, free),
    world_robot(W, R),
    robot_fk_tool_sweep_test(R, Q, Q, 3, nothing, _).

test(bad_thing, [ error(type_error(sweep_test, sweep_test(0, 1, [x])), _) ]) :-
    scene_case_(W, [], Q, free),
    world_robot(W, R),
    robot_fk_tool_sweep_test(R, Q, Q, 3, sweep_test(0, 1, [x]), _).

test(bad_sphere_where,
     [ error(type_error(sweep_test, _), _) ]) :-
    scene_case_(W, [], Q, free),
    world_robot(W, R),
    robot_fk_tool_sweep_test(R, Q, Q, 3,
                             sweep_test(0, 1, [thing(v(0, 0, 0), 1,
                                                     h(1, 1, 1), [],
                                                     [sphere(mine, 1, [])])]),
                             _).

test(bad_number, [ error(type_error(number, a), _) ]) :-
    scene_case_(W, [], Q, free),
    world_robot(W, R),
    robot_fk_tool_sweep_test(R, Q, Q, 3, sweep_test(a, 1, []), _).

test(unbound_test, [ error(instantiation_error, _) ]) :-
    scene_case_(W, [], Q, free),
    world_robot(W, R),
    robot_fk_tool_sweep_test(R, Q, Q, 3, _, _).

test(bad_count, [ error(domain_error(positive_integer, 0), _) ]) :-
    scene_case_(W, [], Q, free),
    world_robot(W, R),
    robot_fk_tool_sweep_test(R, Q, Q, 0, sweep_test(0, 1, []), _).

test(short_joints,
     [ error(domain_error(joint_vector_of_length_6, [0, 0]), _) ]) :-
    scene_case_(W, [], Q, free),
    world_robot(W, R),
    robot_fk_tool_sweep_test(R, [0, 0], Q, 3, sweep_test(0, 1, []), _).

test(nothing_moving_all_clear, Flags == []) :-
    scene_case_(W, [], Q, free),
    world_robot(W, R),
    robot_fk_tool_sweep_test(R, Q, Q, 5, sweep_test(0, 1, []), Flags).

test(scene_not_a_scene, [ error(type_error(safety_scene, foo), _) ]) :-
    safety_scene_sweep_test(foo, _).

% The single-pose form (sweep_test_clear/2, safety_scene_pose/3's quick
% test): clear exactly when safety.pl's own quick test says clear.
test(single_pose_is_the_quick_test, [Bad, Both] == [[], true]) :-
    set_random(seed(4242)),
    findall(Name-G,
            ( scene_case_(W, Opts, Q, Name),
              world_robot(W, R),
              safety_scene(W, Opts, Scene),
              safety_scene_sweep_test(Scene, Test),
              Scene = safety_scene(TableZ, Tol, _, _, _, _, _, _, _, Quick, _),
              between(1, 60, _),
              random_between(5, 60, Spread),
              near_joints_(Q, Spread, J),
              robot_fk_tool(R, J, G),
              nb_delete(safety_margins),
              safety:quick_(Quick, G, TableZ, Tol, QP),
              (   sweep_test_clear(Test, G)
              ->  QP \== clear
              ;   QP == clear
              ) ),
            Bad),
    (   scene_case_(W, [], Q, free),
        world_robot(W, R),
        safety_scene(W, [], Scene),
        safety_scene_sweep_test(Scene, Test),
        findall(C, ( between(1, 40, _),
                     near_joints_(Q, 40, J),
                     robot_fk_tool(R, J, G),
                     ( sweep_test_clear(Test, G) -> C = clear ; C = not ) ),
                Cs),
        memberchk(clear, Cs),
        memberchk(not, Cs)
    ->  Both = true
    ;   Both = false
    ).

test(single_pose_bad_ht, [ error(type_error(ht, nowhere), _) ]) :-
    sweep_test_clear(sweep_test(0, 1, []), nowhere).

test(single_pose_bad_test, [ error(type_error(sweep_test, 3), _) ]) :-
    scene_case_(W, [], _, free),
    world_location(W, node(gripper, gripper), G),
    sweep_test_clear(3, G).

:- end_tests(sweep_test).

% The scene of the very world term asked about last (safety.pl,
% scene_last_/5): found again without the memo, and the same scene; an
% equal world that is another term, or other options, go to the memo.
% A scene as a value: its compiled sweep test (an atom of the kinematics
% library, kinematics:sweep_test_compile/2, made with the scene) stands
% for the test data it was compiled from, the scene's quick data, which
% are compared.
scene_value_(S, V) :-
    S =.. [safety_scene|Args0],
    once(append(Args, [Compiled], Args0)),
    assertion(blob(Compiled, kinematics_sweep_test)),
    append(Args, [compiled], Args1),
    V =.. [safety_scene|Args1].

:- begin_tests(scene_last).

test(same_world_term_no_memo, [V2, Memo] == [V1, none]) :-
    scene_case_(W, [], _, free),
    nb_delete(safety_scene_memo),
    safety_scene(W, [], S1),
    nb_delete(safety_scene_memo),
    safety_scene(W, [], S2),
    (   nb_current(safety_scene_memo, _)
    ->  Memo = made
    ;   Memo = none
    ),
    maplist(scene_value_, [S1, S2], [V1, V2]).

% An equal world that is another term (a copy: its robot and object
% library other terms too) is not the last world asked about, but its
% key is a recent one (the configuration's key, world_config_key/2, is
% the hash of the configuration, not the term): the same scene, found
% without the memo.
test(equal_world_other_term_is_a_recent_key, [V2, Memo] == [V1, none]) :-
    scene_case_(W, [], _, free),
    safety_scene(W, [], S1),
    duplicate_term(W, W2),
    nb_delete(safety_scene_memo),
    safety_scene(W2, [], S2),
    (   nb_current(safety_scene_memo, _)
    ->  Memo = made
    ;   Memo = none
    ),
    maplist(scene_value_, [S1, S2], [V1, V2]).

test(other_options_not_the_last_scene, Memo == made) :-
    scene_case_(W, [], _, free),
    safety_scene(W, [], _),
    nb_delete(safety_scene_memo),
    safety_scene(W, [grasp(nut)], _),
    (   nb_current(safety_scene_memo, _)
    ->  Memo = made
    ;   Memo = none
    ).

test(other_setting_not_the_last_scene, [Memo, V2] == [made, V3]) :-
    scene_case_(W, [], _, free),
    safety_scene(W, [], _),
    nb_delete(safety_scene_memo),
    setting(safety:circle_sides, Old),
    New is Old + 2,
    setup_call_cleanup(
        set_setting(safety:circle_sides, New),
        ( safety_scene(W, [], S2),
          (   nb_current(safety_scene_memo, _)
          ->  Memo = made
          ;   Memo = none
          ),
          nb_delete(safety_scene_memo),
          duplicate_term(W, W3),
          safety_scene(W3, [], S3) ),
        set_setting(safety:circle_sides, Old)),
    maplist(scene_value_, [S2, S3], [V2, V3]).

% A world that differs from one just asked about only by the arm (a new
% term of the same cell): its scene is that one's, found by its key
% among the last scenes (scene_recent_/4) without the memo, and it is
% the scene a fresh computation makes; with a part hanging on the arm
% (the key includes the T6) it is made anew.
forget_scenes_ :-
    nb_delete(safety_scene_memo),
    b_setval(safety_scene_last, []),
    b_setval(safety_scene_recent, []).

arm_moved_(W, W2) :-
    world_robot(W, R),
    J = [10, -5, -80, 0, -95, 20],
    robot_fk(R, J, T6),
    world_set_t6(W, T6, J, W2).

memo_made_(Memo) :-
    (   nb_current(safety_scene_memo, _)
    ->  Memo = made
    ;   Memo = none
    ).

test(arm_moved_recent_key_no_memo, [Memo, V2, V3] == [none, V1, V1]) :-
    demo_disk_(W),
    forget_scenes_,
    safety_scene(W, [], S1),
    nb_delete(safety_scene_memo),
    arm_moved_(W, W2),
    safety_scene(W2, [], S2),
    memo_made_(Memo),
    forget_scenes_,
    safety_scene(W2, [], S3),
    maplist(scene_value_, [S1, S2, S3], [V1, V2, V3]).

test(arm_moved_part_on_the_arm_made_anew, [Memo, V2] == [made, V3]) :-
    scene_case_(W, [], _, free),
    forget_scenes_,
    safety_scene(W, [], _),
    nb_delete(safety_scene_memo),
    arm_moved_(W, W2),
    safety_scene(W2, [], S2),
    memo_made_(Memo),
    forget_scenes_,
    safety_scene(W2, [], S3),
    maplist(scene_value_, [S2, S3], [V2, V3]).

:- end_tests(scene_last).

% The gripper's location of the last world terms (executor.pl,
% gripper_ht_/2): asked of the same term again, world_location/3 is not
% called again; an equal world that is another term is located again;
% the answer is world_location/3's.
:- begin_tests(gripper_ht).

located_(Goal, N) :-
    flag(gripper_ht_test, _, 0),
    setup_call_cleanup(
        wrap_predicate(world_graph:world_location(_, _, _), gripper_ht_test,
                       W, ( flag(gripper_ht_test, C, C + 1), W )),
        Goal,
        unwrap_predicate(world_graph:world_location(_, _, _),
                         gripper_ht_test)),
    flag(gripper_ht_test, N, N).

test(same_term_located_once, [N, G1, G2] == [1, G, G]) :-
    scene_case_(W, [], _, free),
    world_location(W, node(gripper, gripper), G),
    b_setval(executor_gripper_at, []),
    located_(( executor:gripper_ht_(W, G1),
               executor:gripper_ht_(W, G2) ), N).

test(equal_world_located_again, [N, G2] == [2, G]) :-
    scene_case_(W, [], _, free),
    world_location(W, node(gripper, gripper), G),
    duplicate_term(W, W2),
    b_setval(executor_gripper_at, []),
    located_(( executor:gripper_ht_(W, _),
               executor:gripper_ht_(W2, G2) ), N).

% A gripper's frame asked by name (world_query(W, feature(F, gripper)),
% F bound) is what the list of its frames says, for every frame of the
% world and for none.
test(gripper_feature_by_name) :-
    scene_case_(W, _, _, demo_grasp),
    world_part_features(W, gripper, Fs),
    assertion(Fs \== []),
    findall(F, world_node(W, node(F, _)), All0),
    sort([gripper, nowhere|All0], All),
    forall(member(F, All),
           (   memberchk(F, Fs)
           ->  assertion(executor:world_query(W, feature(F, gripper)))
           ;   assertion(\+ executor:world_query(W, feature(F, gripper)))
           )),
    findall(F, executor:world_query(W, feature(F, gripper)), Fs2),
    assertion(Fs2 == Fs).

:- end_tests(gripper_ht).
