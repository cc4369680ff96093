/*  plunit tests of library(relrl):  swipl -g run_tests -t halt prolog/relrl.plt
    (make check; pytest runs them too, tests/test_prolog_pack.py).

The test domain is module relrl_plt, a walk on a line towards a goal. Its state term is
p(X, G): the walker at X, the goal at G. Kinds:

  - line: features side (left, here or right of the goal) and parity (of X); hand-written
    r-actions 1 (step right when left of the goal), 2 (either step, away from the goal),
    3 (wait at the goal on an even square), 4 (step left anywhere: a fallback), 5 (jump
    from square 7 on: not a function of the r-state, so it breaks consistency) and 9 (wait:
    a last resort);
  - clone: feature side only, no postconditions; r-actions 50 (either step, away from the
    goal: a fallback) and 9 (wait at the goal: a last resort, since last_resort/1 names ids
    of every kind);
  - move: feature side, post feature progress (closer or farther), every step generalised
    to step(_); no r-actions until cloning induces them.
*/

:- use_module(relrl).
:- use_module(library(plunit)).
:- use_module(library(lists), [member/2]).

:- dynamic relrl_plt:r_action/4, relrl_plt:r_action/5.
:- multifile relrl_plt:r_action/4, relrl_plt:r_action/5.
:- dynamic relrl_plt:q/3, relrl_plt:q_default/2.

relrl_plt:feature(line, side).
relrl_plt:feature(line, parity).
relrl_plt:feature(clone, side).
relrl_plt:feature(move, side).
relrl_plt:feature(no_value, side).
relrl_plt:feature(no_value, origin).
relrl_plt:feature(two_values, colour).

relrl_plt:post_feature(move, progress).
relrl_plt:generalize(move, step(_), step(_)).
relrl_plt:last_resort(9).
relrl_plt:fallback(4).
relrl_plt:fallback(50).

relrl_plt:(side(p(X, G), Side) :-
               compare(O, X, G),
               side_of(O, Side)).
relrl_plt:side_of(<, left).
relrl_plt:side_of(=, here).
relrl_plt:side_of(>, right).
relrl_plt:(parity(p(X, _), P) :-
               (   X mod 2 =:= 0
               ->  P = even
               ;   P = odd
               )).
relrl_plt:(origin(p(0, _), yes)).             % no value off square 0
relrl_plt:colour(_, red).                     % two values everywhere
relrl_plt:colour(_, blue).

relrl_plt:(transition(move, p(X, G), step(D), p(X2, G)) :-
               member(D-Dx, [left-(-1), right-1]),
               X2 is X + Dx).
relrl_plt:(progress(p(X, G), p(X2, _), P) :-
               (   abs(X2 - G) < abs(X - G)
               ->  P = closer
               ;   P = farther
               )).

relrl_plt:(r_action(1, line, S, step(right)) :- side(S, left)).
relrl_plt:(r_action(2, line, S, step(D)) :-
               side(S, V), V \== here,
               member(D, [left, right])).
relrl_plt:(r_action(3, line, S, wait) :- side(S, here), parity(S, even)).
relrl_plt:r_action(4, line, _, step(left)).
relrl_plt:(r_action(5, line, p(X, _), jump) :- X >= 7).
relrl_plt:r_action(9, line, _, wait).
relrl_plt:(r_action(50, clone, S, step(D)) :-
               side(S, V), V \== here,
               member(D, [left, right])).
relrl_plt:(r_action(9, clone, S, wait) :- side(S, here)).

%   The q/3, q_default/2 facts and induced clauses (ids above 50) a test adds are taken out
%   again.
reset :-
    retractall(relrl_plt:q(_, _, _)),
    retractall(relrl_plt:q_default(_, _)),
    forall(( relrl_plt:clause(r_action(Id, clone, _, _), _, Ref), Id > 50 ),
           erase(Ref)),
    retractall(relrl_plt:r_action(_, move, _, _, _)).

:- begin_tests(rstate).

test(sorted_atoms_of_every_feature) :-
    rstate(relrl_plt, line, p(1, 3), RS),
    assertion(RS == [parity(odd), side(left)]).

test(one_feature) :-
    rstate(relrl_plt, clone, p(3, 3), RS),
    assertion(RS == [side(here)]).

test(no_value, error(relrl_feature(no_value, relrl_plt:origin), p(2, 3))) :-
    rstate(relrl_plt, no_value, p(2, 3), _).

test(several_values, error(relrl_feature(several_values([red, blue]), relrl_plt:colour), _)) :-
    rstate(relrl_plt, two_values, p(2, 3), _).

test(unknown_kind, error(existence_error(relrl_kind, relrl_plt:nokind), _)) :-
    rstate(relrl_plt, nokind, p(2, 3), _).

:- end_tests(rstate).

:- begin_tests(applicable).

test(sorted_ids_with_sorted_instances) :-
    applicable(relrl_plt, line, p(1, 3), App),
    assertion(App == [1-[step(right)], 2-[step(left), step(right)], 4-[step(left)], 9-[wait]]).

test(preconditions_on_the_r_state) :-
    applicable(relrl_plt, line, p(2, 2), App),
    assertion(App == [3-[wait], 4-[step(left)], 9-[wait]]).

test(rstate_and_actions_agree) :-
    rstate_and_actions(relrl_plt, line, p(5, 3), RS, App),
    rstate(relrl_plt, line, p(5, 3), RS1),
    applicable(relrl_plt, line, p(5, 3), App1),
    assertion(RS == RS1),
    assertion(App == App1).

test(ids) :-
    r_action_ids(relrl_plt, line, Ids),
    assertion(Ids == [1, 2, 3, 4, 5, 9]).

:- end_tests(applicable).

:- begin_tests(fallbacks).

test(declared) :-
    fallbacks(relrl_plt, F),
    last_resorts(relrl_plt, L),
    assertion(F == [4, 50]),
    assertion(L == [9]).

test(none_declared) :-
    fallbacks(relrl, F),
    last_resorts(relrl, L),
    assertion(F-L == []-[]).

test(covering_is_the_smallest_id) :-
    covering_r_action(relrl_plt, line, p(1, 3), step(right), Id),
    assertion(Id == 1).

test(a_fallback_never_covers) :-
    % step(left) at p(5, 3): 2 and the fallback 4 have it; 2 covers.
    covering_r_action(relrl_plt, line, p(5, 3), step(left), Id),
    assertion(Id == 2).

test(only_a_fallback_has_it, fail) :-
    covering_r_action(relrl_plt, line, p(2, 2), step(left), _).

:- end_tests(fallbacks).

:- begin_tests(induce, [cleanup(reset)]).

test(new_then_existing, [setup(reset)]) :-
    induce(relrl_plt, clone, p(1, 3), step(right), R1),
    assertion(R1 = new(51, _)),               % after the largest id, the fallback's 50
    induce(relrl_plt, clone, p(0, 3), step(right), R2),
    assertion(R2 == existing(51)),            % same r-state, same action
    applicable(relrl_plt, clone, p(0, 3), App),
    assertion(App == [50-[step(left), step(right)], 51-[step(right)]]),
    applicable(relrl_plt, clone, p(4, 3), Right),
    assertion(Right == [50-[step(left), step(right)]]).

test(clause_names_every_feature, [setup(reset)]) :-
    induce(relrl_plt, clone, p(5, 3), step(left), new(Id, Clause)),
    Clause = (r_action(Id, clone, S, step(left)) :- side(S0, right)),
    assertion(S == S0).

test(text, [setup(reset)]) :-
    induce_text(relrl_plt, clone, p(1, 3), step(left), new(_, Text)),
    assertion(string(Text)),
    assertion(sub_string(Text, _, _, _, "relrl_plt:")).

test(postconditions, [setup(reset)]) :-
    induce(relrl_plt, move, p(1, 3), step(right), R),
    assertion(R = new(1, (r_action(1, move, _, step(_), _) :- _))),
    % the r-action stands for every step that brings the walker closer
    applicable(relrl_plt, move, p(0, 3), Left),
    assertion(Left == [1-[step(right)]]),
    applicable(relrl_plt, move, p(5, 3), Right),
    assertion(Right == []),
    induce(relrl_plt, move, p(5, 3), step(left), R2),
    assertion(R2 = new(2, _)),
    applicable(relrl_plt, move, p(6, 3), App),
    assertion(App == [2-[step(left)]]),
    findall(F-V, r_action_post(relrl_plt, move, 2, F, V), Post),
    assertion(Post == [progress-closer]).

test(rstate_of_clauses, [setup(reset)]) :-
    induce(relrl_plt, clone, p(1, 3), step(right), new(Id, _)),
    findall(I-R-A, r_action_rstate(relrl_plt, clone, I, R, A), Rows),
    % 50 tests more than its r-state (a \== goal, a member/2 choice): no answer
    assertion(Rows == [9-[side(here)]-wait, Id-[side(left)]-step(right)]),
    % kind line has side and parity: 1 names only side, 2 and 5 test more
    findall(I, r_action_rstate(relrl_plt, line, I, _, _), Line),
    assertion(Line == [3]).

test(impossible_action, [setup(reset), error(domain_error(relrl_possible_action(relrl_plt:move), jump))]) :-
    induce(relrl_plt, move, p(1, 3), jump, _).

:- end_tests(induce).

:- begin_tests(best_action, [setup(reset), cleanup(reset)]).

test(no_q_values_lowest_id) :-
    best_action(relrl_plt, line, p(1, 3), Id, As),
    assertion(Id-As == 1-[step(right)]).

test(highest_q) :-
    assertz(relrl_plt:q([parity(odd), side(left)], 2, 0.5)),
    assertz(relrl_plt:q_default(line, 0.0)),
    best_action(relrl_plt, line, p(1, 3), Id, _),
    reset,
    assertion(Id == 2).

test(q_default_for_unlearned_pairs) :-
    % 1 is unlearned at 1.0: above 2's 0.5
    assertz(relrl_plt:q([parity(odd), side(left)], 2, 0.5)),
    assertz(relrl_plt:q_default(line, 1.0)),
    best_action(relrl_plt, line, p(1, 3), Id, _),
    reset,
    assertion(Id == 1).

test(ties_to_the_lowest_id) :-
    assertz(relrl_plt:q([parity(odd), side(left)], 4, 0.0)),
    assertz(relrl_plt:q([parity(odd), side(left)], 2, 0.0)),
    assertz(relrl_plt:q([parity(odd), side(left)], 1, -0.5)),
    assertz(relrl_plt:q_default(line, -1.0)),
    best_action(relrl_plt, line, p(1, 3), Id, As),
    reset,
    assertion(Id-As == 2-[step(left), step(right)]).

test(last_resort_only_when_nothing_else) :-
    assertz(relrl_plt:q([parity(even), side(here)], 9, 100.0)),
    best_action(relrl_plt, line, p(2, 2), Id, _),
    reset,
    assertion(Id == 3).

test(a_fallback_is_offered_like_any_other) :-
    best_action(relrl_plt, clone, p(1, 3), Id, As),
    assertion(Id-As == 50-[step(left), step(right)]).

test(last_resort_when_alone) :-
    best_action(relrl_plt, clone, p(3, 3), Id, As),
    assertion(Id-As == 9-[wait]).

test(nothing_on_offer, fail) :-
    best_action(relrl_plt, move, p(1, 3), _, _).

test(fresh_leaves_out_visited_successors) :-
    induce(relrl_plt, move, p(1, 3), step(right), _),
    induce(relrl_plt, move, p(5, 3), step(left), _),
    best_fresh_action(relrl_plt, move, p(1, 3), [p(2, 3)], Id, As),
    reset,
    assertion(Id-As == 1-[step(right)]).       % every instance revisits: best_action's answer

:- end_tests(best_action).

:- begin_tests(consistency).

test(violation_within_an_r_state) :-
    % p(5, 3) and p(7, 3) share r-state [parity(odd), side(right)]; 5 applies only in p(7, 3)
    consistency(relrl_plt, line, [p(5, 3), p(7, 3), p(1, 3)], Vs),
    assertion(Vs == [violation([parity(odd), side(right)], 5, 1, 2)]).

test(consistent) :-
    consistency(relrl_plt, line, [p(1, 3), p(3, 5), p(2, 2), p(4, 4)], Vs),
    assertion(Vs == []).

test(check_domain) :-
    check_domain(relrl_plt, Problems),
    assertion(Problems == []).

:- end_tests(consistency).
