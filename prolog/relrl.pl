:- module(relrl,
          [ rstate/4,                   % +Domain, +Kind, +State, -RState
            applicable/4,               % +Domain, +Kind, +State, -Applicable
            rstate_and_actions/5,       % +Domain, +Kind, +State, -RState, -Applicable
            view/6,                     % +Domain, +Kind, +State, -RStateNo, -Ids, -ActionNos
            interned/2,                 % ?No, ?Term
            induce/5,                   % +Domain, +Kind, +State, +Action, -Result
            induce_text/5,              % +Domain, +Kind, +State, +Action, -Result
            covering_r_action/5,        % +Domain, +Kind, +State, +Action, -Id
            r_action_ids/3,             % +Domain, +Kind, -Ids
            all_r_actions/3,            % +Domain, +Kind, -Clauses
            consistency/4,              % +Domain, +Kind, +States, -Violations
            clause_text/3,              % +Domain, +Clause, -Text
            policy_facts_text/3,        % +Domain, +Entries, -Text
            best_action/5,              % +Domain, +Kind, +State, -Id, -Actions
            best_fresh_action/6,        % +Domain, +Kind, +State, +Visited, -Id, -Actions
            last_resorts/2,             % +Domain, -Ids
            check_domain/2              % +Domain, -Problems
          ]).

/** <module> Domain-independent relational reinforcement learning

A *domain* is a module (a `rules.pl` file) that declares, for each learning problem or
*kind* it supports:

  - feature(Kind, Name): Name(+State, -Value) is det computes one relation of the r-state;
  - post_feature(Kind, Name) (optional): Name(+State1, +State2, -Value) is det, a relation
    that must hold after the move, for r-actions with postconditions (chapter Exhibits 1, 3);
  - transition(Kind, State1, Action, State2) (with postconditions): enumerates the primitive
    actions that are possible in State1 with their successor states;
  - action_value(Kind, Action): the generalized actions (for the all-r-actions generator);
  - feature_value(Name, Value): the possible values of a feature (for the generator);
  - generalize(Kind, Action, General) (optional): the generalized form of a primitive
    action; the default is the action itself;
  - last_resort(Id) (optional): r-action Id is offered only when no other r-action is
    (best_action/5, best_fresh_action/6; pyrelrl's `offered`).

r-actions are clauses of the domain's dynamic, multifile predicates

  - r_action(Id, Kind, State, Action) without postconditions (Exhibits 2, 4, 5), and
  - r_action(Id, Kind, State1, Action, State2) with postconditions (Exhibits 1, 3).

The *r-state* of a state is the sorted list of Name(Value) atoms, one per feature of the
kind. Ids are unique within a kind: an r-action is known by its kind and id. Exported
policies (q/3, best_r_action/2) are keyed by r-state, so kinds exported together must have
different feature sets (pyrelrl's export checks this).
*/

:- use_module(library(apply), [maplist/3, maplist/2, include/3, exclude/3, foldl/4]).
:- use_module(library(lists), [max_list/2, member/2, append/2, append/3, reverse/2, max_member/2]).
:- use_module(library(ordsets), [ord_subset/2]).
:- use_module(library(pairs), [group_pairs_by_key/2, pairs_keys/2, pairs_keys_values/3]).
:- use_module(library(aggregate), [aggregate_all/3]).

%!  rstate(+Domain, +Kind, +State, -RState) is det.
%
%   RState is the sorted list of Name(Value) atoms of every feature of Kind. Raises
%   error(relrl_feature(Why, Domain:Name), State) when a feature fails, has more than one
%   value or returns a non-ground value.

rstate(M, K, S, RState) :-
    findall(F, M:feature(K, F), Fs),
    (   Fs == []
    ->  existence_error(relrl_kind, M:K)
    ;   true
    ),
    maplist(feature_atom(M, S), Fs, Atoms),
    sort(Atoms, RState).

feature_atom(M, S, F, Atom) :-
    findall(V, call(M:F, S, V), Vs),
    single_value(Vs, M:F, S, V),
    Atom =.. [F, V].

single_value([V], MF, S, V) :- !,
    (   ground(V)
    ->  true
    ;   throw(error(relrl_feature(non_ground, MF), S))
    ).
single_value([], MF, S, _) :- !,
    throw(error(relrl_feature(no_value, MF), S)).
single_value(Vs, MF, S, _) :-
    throw(error(relrl_feature(several_values(Vs), MF), S)).

%!  applicable(+Domain, +Kind, +State, -Applicable) is det.
%
%   Applicable is a list of Id-Actions, sorted by Id, one per applicable r-action of Kind,
%   where Actions is the sorted list of its ground instantiations in State.

applicable(M, K, S, Applicable) :-
    rstate(M, K, S, RS),
    applicable_in(M, K, S, RS, Applicable).

applicable_in(M, K, S, RS, Applicable) :-
    lookup(M, K, S, RS, H, Moves),
    findall(Id-A, solution(M, K, S, RS, H, Moves, Id, A), Pairs0),
    sort(Pairs0, Pairs),
    group_pairs_by_key(Pairs, Applicable).

%   lookup(+M, +K, +S, +RS, -Hash, -Moves) is det.
%
%   What solution/8 needs for State: the index of Kind up to date, the hash of the r-state
%   and, when an indexed postcondition r-action needs it, the table of moves.

lookup(M, K, S, RS, H, Moves) :-
    compiled(M, K),
    term_hash(RS, H),
    move_table(M, K, S, RS, H, Moves).

%   solution(+M, +K, +S, +RS, +Hash, +Moves, -Id, ?A) is nondet.
%
%   r-actions whose clause bodies start with feature goals on the state are kept in an index
%   (see compile_kind/3): their preconditions are checked against the r-state, computed once.
%   Those in the induced postcondition form (preconditions, transition/4, post features) are
%   matched against a table of every possible move with its postcondition values, computed
%   once per state instead of once per r-action. Of the others only the rest of the body
%   runs; clauses of any other shape are called as they stand. The answers are the same as
%   calling every r_action clause; only fewer goals run.

solution(M, K, S, RS, H, Moves, Id, A) :-
    (   exact_(H, M, K, RS, Id, Rest),
        run_rest(Rest, M, S, A)
    ;   subset_(M, K, Pre, Id, Rest),
        ord_subset(Pre, RS),
        run_rest(Rest, M, S, A)
    ;   general_(M, K, Id, Rest),
        run_rest(Rest, M, S, A)
    ;   Moves \== [],
        (   post_exact_(H, M, K, RS, Id, G, Post)
        ;   post_subset_(M, K, Pre, Id, G, Post),
            ord_subset(Pre, RS)
        ),
        member(A-Sig, Moves),
        A = G,
        ord_subset(Post, Sig)
    ),
    ground(A).

% The moves of State with their postcondition values, when an indexed r-action needs them.
move_table(M, K, S, RS, H, Moves) :-
    (   (   post_exact_(H, M, K, RS, _, _, _)
        ;   post_subset_(M, K, Pre, _, _, _),
            ord_subset(Pre, RS)
        )
    ->  findall(PF, M:post_feature(K, PF), PFs),
        findall(A-Sig, ( M:transition(K, S, A, S2),
                         post_signature(PFs, M, S, S2, Sig) ),
                Moves0),
        sort(Moves0, Moves)
    ;   Moves = []
    ).

% Every value of every post feature (a failing one contributes none), as a sorted set.
post_signature(PFs, M, S1, S2, Sig) :-
    findall(Atom, ( member(F, PFs),
                    call(M:F, S1, S2, V),
                    Atom =.. [F, V] ),
            Atoms),
    sort(Atoms, Sig).

run_rest(rest4(S, A, Goal), M, S, A) :-
    call(M:Goal).
run_rest(rest5(S, A, _, Goal), M, S, A) :-
    call(M:Goal).

:- dynamic exact_/6, subset_/5, general_/4, post_exact_/7, post_subset_/6, compiled_gen_/3.

compiled(M, K) :-
    generation(M, Gen),
    (   compiled_gen_(M, K, Gen0)
    ->  (   Gen0 == Gen
        ->  true
        ;   compile_kind(M, K, Gen)
        )
    ;   compile_kind(M, K, Gen)
    ).

generation(M, g(G4, G5, GF)) :-
    predicate_generation(M, r_action, 4, G4),
    predicate_generation(M, r_action, 5, G5),
    predicate_generation(M, feature, 2, GF).

predicate_generation(M, Name, Arity, G) :-
    functor(H, Name, Arity),
    (   predicate_property(M:H, number_of_clauses(N)),
        predicate_property(M:H, last_modified_generation(G0))
    ->  G = N-G0
    ;   G = none
    ).

compile_kind(M, K, Gen) :-
    retractall(exact_(_, M, K, _, _, _)),
    retractall(subset_(M, K, _, _, _)),
    retractall(general_(M, K, _, _)),
    retractall(post_exact_(_, M, K, _, _, _, _)),
    retractall(post_subset_(M, K, _, _, _, _)),
    retractall(compiled_gen_(M, K, _)),
    findall(F, M:feature(K, F), Fs0),
    sort(Fs0, Fs),
    (   current_predicate(M:r_action/4)
    ->  forall(clause(M:r_action(Id, K, S, A), Body),
               compile_clause(M, K, Fs, Id, S, rest4(S, A, Rest), Rest, Body))
    ;   true
    ),
    (   current_predicate(M:r_action/5)
    ->  forall(clause(M:r_action(Id, K, S, A, S2), Body),
               compile_clause(M, K, Fs, Id, S, rest5(S, A, S2, Rest), Rest, Body))
    ;   true
    ),
    assertz(compiled_gen_(M, K, Gen)).

compile_clause(M, K, Fs, Id, S, RestTerm, Rest, Body0) :-
    % clause/2 returns M:Body for every clause once one has another body module (a file of
    % r-actions written as M:Head :- M:Goal from another module).
    strip_module_of(Body0, M, Body),
    conj_list(Body, Goals),
    (   integer(Id),
        var(S),
        \+ memberchk(!, Goals),
        pre_goals(Goals, M, S, Fs, Pre0, RestGoals)
    ->  sort(Pre0, Pre),
        (   RestTerm = rest5(S, A, S2, _),
            post_shape(RestGoals, M, K, S, A, S2, Post)
        ->  (   exact_pre(Pre, Fs)
            ->  term_hash(Pre, H),
                assertz(post_exact_(H, M, K, Pre, Id, A, Post))
            ;   assertz(post_subset_(M, K, Pre, Id, A, Post))
            )
        ;   list_conj(RestGoals, Rest),
            (   exact_pre(Pre, Fs)
            ->  term_hash(Pre, H),
                assertz(exact_(H, M, K, Pre, Id, RestTerm))
            ;   assertz(subset_(M, K, Pre, Id, RestTerm))
            )
        )
    ;   (   RestTerm = rest4(S, A, _)
        ->  General = rest4(S, A, r_action(Id, K, S, A))
        ;   RestTerm = rest5(S, A, S2, _),
            General = rest5(S, A, S2, r_action(Id, K, S, A, S2))
        ),
        assertz(general_(M, K, Id, General))
    ).

% transition(K, S, A, S2) followed only by post features F(S, S2, Value), Value ground.
post_shape([T0|Goals], M, K, S, A, S2, Post) :-
    strip_module_of(T0, M, T),
    nonvar(T),
    T = transition(K0, S0, A0, S20),
    K0 == K, S0 == S, A0 == A, S20 == S2,
    current_predicate(M:post_feature/2),
    findall(F, M:post_feature(K, F), PFs),
    post_atoms(Goals, M, S, S2, PFs, Post0),
    sort(Post0, Post).

post_atoms([], _, _, _, _, []).
post_atoms([G0|Gs], M, S, S2, PFs, [Atom|Atoms]) :-
    strip_module_of(G0, M, G),
    compound(G),
    compound_name_arguments(G, F, [S0, S20, V]),
    S0 == S, S20 == S2,
    ground(V),
    memberchk(F, PFs),
    Atom =.. [F, V],
    post_atoms(Gs, M, S, S2, PFs, Atoms).

conj_list(Body, Goals) :-
    (   nonvar(Body), Body = (A, B)
    ->  conj_list(A, GA),
        conj_list(B, GB),
        append(GA, GB, Goals)
    ;   Body == true
    ->  Goals = []
    ;   Goals = [Body]
    ).

% The leading goals F(S, Value) with F a feature of the kind and Value ground.
pre_goals([G0|Gs], M, S, Fs, [Atom|Pre], Rest) :-
    strip_module_of(G0, M, G),
    compound(G),
    compound_name_arguments(G, F, [S0, V]),
    S0 == S,
    ground(V),
    memberchk(F, Fs),
    !,
    Atom =.. [F, V],
    pre_goals(Gs, M, S, Fs, Pre, Rest).
pre_goals(Gs, _, _, _, [], Gs).

strip_module_of(G0, M, G) :-
    (   nonvar(G0), G0 = M1:G1, M1 == M
    ->  G = G1
    ;   G = G0
    ).

% Preconditions that name every feature of the kind once fix the whole r-state.
exact_pre(Pre, Fs) :-
    findall(F, (member(A, Pre), functor(A, F, 1)), Names),
    msort(Names, Fs).

%!  rstate_and_actions(+Domain, +Kind, +State, -RState, -Applicable) is det.
%
%   Both of the above in one call: what a learner needs at every step.

rstate_and_actions(M, K, S, RState, Applicable) :-
    rstate(M, K, S, RState),
    applicable_in(M, K, S, RState, Applicable).

%!  view(+Domain, +Kind, +State, -RStateNo, -Ids, -ActionNos) is det.
%
%   rstate_and_actions/5 with the r-state and every ground action replaced by a small
%   integer (see interned/2). A learner calls this at every step; integers cross to Python
%   much faster than terms and the caller decodes each number once.

view(M, K, S, RNo, Ids, ActionNos) :-
    rstate_and_actions(M, K, S, RS, App),
    intern(RS, RNo),
    pairs_keys_values(App, Ids, Actions),
    maplist(maplist(intern), Actions, ActionNos).

:- dynamic interned_/3.

%!  intern(+Term, -No) is det.
%
%   The number of ground Term in this process, assigning the next one when new. Indexed on
%   the term's hash, so lookups stay fast with many thousands of terms.

intern(T, N) :-
    term_hash(T, H),
    (   interned_(H, T, N0)
    ->  N = N0
    ;   flag(relrl_interned, N, N + 1),
        assertz(interned_(H, T, N))
    ).

%!  interned(?No, ?Term) is nondet.
%
%   The ground term that intern/2 numbered No.

interned(N, T) :-
    interned_(_, T, N).

%!  covering_r_action(+Domain, +Kind, +State, +Action, -Id) is semidet.
%
%   Id is the smallest existing r-action of Kind that has Action among its instantiations
%   in State.

covering_r_action(M, K, S, A, Id) :-
    rstate(M, K, S, RS),
    lookup(M, K, S, RS, H, Moves),
    aggregate_all(min(I), solution_for(M, K, S, RS, H, Moves, A, I), Id),
    integer(Id).

solution_for(M, K, S, RS, H, Moves, A, Id) :-
    (   ground(A)
    ->  solution(M, K, S, RS, H, Moves, Id, A)
    ;   solution(M, K, S, RS, H, Moves, Id, A1),
        A1 =@= A
    ).

%!  induce(+Domain, +Kind, +State, +Action, -Result) is det.
%
%   Behavioural cloning of one frame (chapter Algorithm 2). Result is existing(Id) when
%   Action is already an instance of r-action Id in State; otherwise a new r-action built
%   from the r-state of State and the generalized Action is asserted and Result is
%   new(Id, Clause). Kinds with post_feature/2 declarations get an r-action with
%   postconditions evaluated on the successor state of Action.

induce(M, K, S, A, Result) :-
    (   covering_r_action(M, K, S, A, Id)
    ->  Result = existing(Id)
    ;   new_clause(M, K, S, A, Id, Clause),
        assertz(M:Clause),
        Result = new(Id, Clause)
    ).

%!  induce_text(+Domain, +Kind, +State, +Action, -Result) is det.
%
%   As induce/5, but a new r-action comes back as new(Id, Text) with the clause written by
%   clause_text/3, so that callers never have to carry its variables.

induce_text(M, K, S, A, Result) :-
    induce(M, K, S, A, R0),
    (   R0 = new(Id, Clause)
    ->  clause_text(M, Clause, Text),
        Result = new(Id, Text)
    ;   Result = R0
    ).

new_clause(M, K, S, A, Id, Clause) :-
    next_id(M, K, Id),
    rstate(M, K, S, RState),
    generalized(M, K, A, G),
    (   has_post_features(M, K)
    ->  (   M:transition(K, S, A, S2)
        ->  true
        ;   domain_error(relrl_possible_action(M:K), A)
        ),
        findall(F, M:post_feature(K, F), PFs),
        maplist(post_atom(M, S, S2), PFs, PostAtoms),
        maplist(pre_goal(S1), RState, Pre),
        maplist(post_goal(S1, S2v), PostAtoms, Post),
        append([Pre, [transition(K, S1, G, S2v)], Post], Goals),
        list_conj(Goals, Body),
        Clause = (r_action(Id, K, S1, G, S2v) :- Body)
    ;   maplist(pre_goal(S1), RState, Pre),
        list_conj(Pre, Body),
        Clause = (r_action(Id, K, S1, G) :- Body)
    ).

has_post_features(M, K) :-
    current_predicate(M:post_feature/2),
    M:post_feature(K, _),
    !.

generalized(M, K, A, G) :-
    (   current_predicate(M:generalize/3),
        M:generalize(K, A, G0)
    ->  G = G0
    ;   G = A
    ).

post_atom(M, S1, S2, F, Atom) :-
    findall(V, call(M:F, S1, S2, V), Vs),
    single_value(Vs, M:F, S1, V),
    Atom =.. [F, V].

pre_goal(S, Atom, Goal) :-
    Atom =.. [F, V],
    Goal =.. [F, S, V].

post_goal(S1, S2, Atom, Goal) :-
    Atom =.. [F, V],
    Goal =.. [F, S1, S2, V].

list_conj([], true).
list_conj([G], G) :- !.
list_conj([G|Gs], (G, C)) :- list_conj(Gs, C).

next_id(M, K, Id) :-
    findall(I, r_action_head_id(M, K, I), Ids),
    (   Ids == []
    ->  Id = 1
    ;   max_list(Ids, Max),
        Id is Max + 1
    ).

r_action_head_id(M, K, Id) :-
    (   current_predicate(M:r_action/4),
        clause(M:r_action(Id, K, _, _), _)
    ;   current_predicate(M:r_action/5),
        clause(M:r_action(Id, K, _, _, _), _)
    ),
    integer(Id).

%!  r_action_ids(+Domain, ?Kind, -Ids) is det.
%
%   Ids is the sorted list of the ids of the r-actions of Kind.

r_action_ids(M, K, Ids) :-
    findall(I, r_action_head_id(M, K, I), Ids0),
    sort(Ids0, Ids).

%!  all_r_actions(+Domain, +Kind, -Clauses) is det.
%
%   Asserts and returns the full cross product of Kind's feature values with its
%   action_value/2 actions (the chapter's experiment 4 baseline), skipping combinations
%   an existing r-action already covers with the same preconditions.

all_r_actions(M, K, Clauses) :-
    findall(F, M:feature(K, F), Fs),
    findall(A, M:action_value(K, A), As),
    findall(Atoms, feature_combination(M, Fs, Atoms), Combos),
    foldl(add_combo_actions(M, K, As), Combos, [], Rev),
    reverse(Rev, Clauses).

feature_combination(M, Fs, Atoms) :-
    maplist(feature_value_atom(M), Fs, Atoms0),
    sort(Atoms0, Atoms).

feature_value_atom(M, F, Atom) :-
    M:feature_value(F, V),
    Atom =.. [F, V].

add_combo_actions(M, K, As, Atoms, Acc0, Acc) :-
    foldl(add_combo_action(M, K, Atoms), As, Acc0, Acc).

add_combo_action(M, K, Atoms, A, Acc0, Acc) :-
    maplist(pre_goal(S), Atoms, Pre),
    list_conj(Pre, Body),
    (   clause(M:r_action(_, K, S0, A0), Body00),
        strip_module_of(Body00, M, Body0),
        A0 =@= A,
        (S0-Body0) =@= (S-Body)
    ->  Acc = Acc0
    ;   next_id(M, K, Id),
        Clause = (r_action(Id, K, S, A) :- Body),
        assertz(M:Clause),
        Acc = [Clause|Acc0]
    ).

%!  consistency(+Domain, +Kind, +States, -Violations) is det.
%
%   Checks the chapter's condition on sampled States: an r-action applicable in one
%   instance of an r-state must be applicable in all its instances. Violations is a list of
%   violation(RState, Id, Applicable, Instances): Id applied in Applicable of the
%   Instances sampled states of RState, with 0 < Applicable < Instances.

consistency(M, K, States, Violations) :-
    findall(RS-Ids,
            ( member(S, States),
              rstate(M, K, S, RS),
              applicable(M, K, S, App),
              pairs_keys(App, Ids)
            ),
            Pairs0),
    keysort(Pairs0, Pairs),
    group_pairs_by_key(Pairs, Groups),
    findall(V, (member(G, Groups), group_violation(G, V)), Violations).

group_violation(RS-IdLists, violation(RS, Id, N, Total)) :-
    length(IdLists, Total),
    Total > 1,
    foldl(union_ids, IdLists, [], All),
    member(Id, All),
    aggregate_all(count, (member(L, IdLists), memberchk(Id, L)), N),
    N < Total.

union_ids(L, Acc0, Acc) :-
    append(L, Acc0, Acc1),
    sort(Acc1, Acc).

%!  clause_text(+Domain, +Clause, -Text) is det.
%
%   Text is Clause written as a module-qualified clause of Domain, ready to be appended to a
%   learned-clause file.

clause_text(M, Clause, Text) :-
    with_output_to(string(Text), portray_clause(M:Clause)).

%!  policy_facts_text(+Domain, +Entries, -Text) is det.
%
%   Entries is a list of q(RState, Id, Value) and best_r_action(RState, Id) terms; Text is
%   the consultable file that defines them as facts of Domain.

policy_facts_text(M, Entries, Text) :-
    with_output_to(string(Text),
                   ( format(":- dynamic ~q:q/3, ~q:best_r_action/2.~n", [M, M]),
                     format(":- multifile ~q:q/3, ~q:best_r_action/2.~n~n", [M, M]),
                     forall(member(E, Entries), portray_clause(M:E))
                   )).

%!  best_action(+Domain, +Kind, +State, -Id, -Actions) is semidet.
%
%   The policy's choice in State: the applicable r-action with the highest exported
%   Q-value for the r-state of State, with its ground instantiations. Last-resort
%   r-actions (last_resort/1) count only when no other r-action applies.

best_action(M, K, S, Id, Actions) :-
    rstate_and_actions(M, K, S, RS, App0),
    last_resorts(M, Last),
    without_last_resorts(Last, App0, App),
    best_scored(M, RS, App, Id, Actions).

%!  best_fresh_action(+Domain, +Kind, +State, +Visited, -Id, -Actions) is semidet.
%
%   As best_action/5 for a player who never goes back to a state of the same episode
%   (what `run_episode(..., avoid_revisits=True)` does in Python): the instantiations whose
%   successor state, by the domain's transition/4, is in the list Visited are left out, and
%   so are the r-actions left without one. A last-resort r-action counts only when no other
%   has an instantiation left. When every instantiation leads into Visited the answer is
%   best_action/5's. For kinds with transition/4 (those with postconditions).

best_fresh_action(M, K, S, Visited, Id, Actions) :-
    rstate_and_actions(M, K, S, RS, App),
    findall(I-Fresh,
            ( member(I-As, App),
              exclude(leads_into(M, K, S, Visited), As, Fresh),
              Fresh \== []
            ),
            FreshApp0),
    last_resorts(M, Last),
    (   FreshApp0 == []
    ->  without_last_resorts(Last, App, Offered)
    ;   without_last_resorts(Last, FreshApp0, Offered)
    ),
    best_scored(M, RS, Offered, Id, Actions).

%!  last_resorts(+Domain, -Ids) is det.
%
%   The sorted ids of Domain's last_resort/1 facts ([] when it has none).

last_resorts(M, Ids) :-
    (   current_predicate(M:last_resort/1)
    ->  findall(I, M:last_resort(I), Ids0),
        sort(Ids0, Ids)
    ;   Ids = []
    ).

%   App without the last-resort r-actions, unless nothing else would be left.
without_last_resorts(Last, App, Offered) :-
    exclude(last_pair(Last), App, Regular),
    (   Regular == []
    ->  Offered = App
    ;   Offered = Regular
    ).

last_pair(Last, I-_) :- memberchk(I, Last).

leads_into(M, K, S, Visited, A) :-
    M:transition(K, S, A, S2),
    memberchk(S2, Visited),
    !.

best_scored(M, RS, App, Id, Actions) :-
    findall(Q-I-As,
            ( member(I-As, App),
              (   current_predicate(M:q/3), M:q(RS, I, Q0)
              ->  Q = Q0
              ;   Q = -1.0e300
              )
            ),
            Scored),
    Scored \== [],
    max_member(_-Id-Actions, Scored).

%!  check_domain(+Domain, -Problems) is det.
%
%   Problems lists what the domain module lacks: kinds without features, features that
%   are not defined, and r_action predicates that are not dynamic and multifile.

check_domain(M, Problems) :-
    findall(P, domain_problem(M, P), Problems).

domain_problem(M, no_features) :-
    \+ (current_predicate(M:feature/2), M:feature(_, _)).
domain_problem(M, undefined_feature(K, F/2)) :-
    current_predicate(M:feature/2),
    M:feature(K, F),
    \+ current_predicate(M:F/2).
domain_problem(M, undefined_post_feature(K, F/3)) :-
    current_predicate(M:post_feature/2),
    M:post_feature(K, F),
    \+ current_predicate(M:F/3).
domain_problem(M, not_dynamic(r_action/N)) :-
    member(N, [4, 5]),
    current_predicate(M:r_action/N),
    functor(H, r_action, N),
    \+ ( predicate_property(M:H, dynamic),
         predicate_property(M:H, multifile) ).
