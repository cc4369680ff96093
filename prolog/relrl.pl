:- module(relrl,
          [ rstate/4,                   % +Domain, +Kind, +State, -RState
            applicable/4,               % +Domain, +Kind, +State, -Applicable
            rstate_and_actions/5,       % +Domain, +Kind, +State, -RState, -Applicable
            view/6,                     % +Domain, +Kind, +State, -RStateNo, -Ids, -ActionNos
            views/4,                    % +Domain, +Kinds, +State, -Views
            view_answer/4,              % +No, -RStateNo, -Ids, -ActionNos
            interned/2,                 % ?No, ?Term
            induce/5,                   % +Domain, +Kind, +State, +Action, -Result
            induce_text/5,              % +Domain, +Kind, +State, +Action, -Result
            covering_r_action/5,        % +Domain, +Kind, +State, +Action, -Id
            r_action_ids/3,             % +Domain, +Kind, -Ids
            all_r_actions/3,            % +Domain, +Kind, -Clauses
            r_action_rstate/5,          % +Domain, +Kind, ?Id, -RState, -Action
            consistency/4,              % +Domain, +Kind, +States, -Violations
            clause_text/3,              % +Domain, +Clause, -Text
            policy_facts_text/3,        % +Domain, +Entries, -Text
            best_action/5,              % +Domain, +Kind, +State, -Id, -Actions
            best_fresh_action/6,        % +Domain, +Kind, +State, +Visited, -Id, -Actions
            last_resorts/2,             % +Domain, -Ids
            fallbacks/2,                % +Domain, -Ids
            post_values/5,              % +Domain, +Kind, +State1, +State2, -Values
            r_action_post/5,            % +Domain, +Kind, ?Id, ?Feature, ?Value
            r_action_general/4,         % +Domain, +Kind, ?Id, -General
            r_action_postcondition/5,   % +Domain, +Kind, ?Id, -General, -Post
            check_domain/2,             % +Domain, -Problems
            model_facts_text/3,         % +Domain, +Entries, -Text
            model_file_facts/2,         % +File, -Facts
            r_transition_probability/6, % +Domain, ?Kind, ?RState, ?Id, ?NextRState, -P
            r_visits/5,                 % +Domain, ?Kind, ?RState, ?Id, -N
            r_expected/5,               % +Domain, +Kind, +RState, +Id, -Expected
            r_action_clauses/4,         % +Domain, +Kind, +Id, -Clauses
            r_action_text/4,            % +Domain, +Kind, +Id, -Text
            r_action_files/4,           % +Domain, +Kind, +Id, -Files
            terms_text/2,               % +Terms, -Text
            explain/4                   % +Domain, +Kind, +State, -Explanation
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
    (best_action/5, best_fresh_action/6; pyrelrl's `offered`);
  - fallback(Id) (optional, like last_resort/1 declared dynamic and multifile by the file
    that adds it): r-action Id is offered like any other but never covers an expert's
    action, so behavioural cloning (covering_r_action/5, induce/5) still induces a new
    r-action where only fallbacks cover it; fallbacks/2 lists them;
  - post_signature(Kind, State1, State2, Values) (optional): the values of every
    post_feature/2 of Kind at once, in declaration order, when computing them together is
    cheaper than one by one (they share work); relrl then never calls the post features
    separately on the hot path. It must agree with them, and answer for every kind that has
    post features;
  - signature_test(Kind, Id, Test) (optional): r-action Id of Kind, with postconditions, is
    answered by call(Test, Values) on the post signature Values (post_values/5) of every
    legal move instead of by calling its clauses, so that an r-action about every move (a
    fallback, say) costs nothing beyond the signatures computed anyway. Test must hold of
    exactly the moves its clauses allow.

r-actions are clauses of the domain's dynamic, multifile predicates

  - r_action(Id, Kind, State, Action) without postconditions (Exhibits 2, 4, 5), and
  - r_action(Id, Kind, State1, Action, State2) with postconditions (Exhibits 1, 3).

The *r-state* of a state is the sorted list of Name(Value) atoms, one per feature of the
kind. Ids are unique within a kind: an r-action is known by its kind and id. Exported
policies (q/3, best_r_action/2) are keyed by r-state, so kinds exported together must have
different feature sets (pyrelrl's export checks this).

Applicability is answered from an index of the r-action clauses, kept up to date by the
database generation of the domain's predicates and extended clause by clause when induce/5
adds one. The answers are always those of calling every r_action clause; only fewer goals
run. Clauses in the shape behavioural cloning induces (preconditions naming every feature,
transition/4, then every post feature once with a ground value) are keyed by the hash of
their r-state and *post signature* (the list of post feature values of a move): once per
state relrl computes every legal move with its signature and looks each move up once.
*/

:- use_module(library(apply), [maplist/2, maplist/3, maplist/4, include/3, exclude/3, foldl/4]).
:- use_module(library(lists),
              [max_list/2, member/2, append/2, append/3, reverse/2, max_member/2, nth1/3]).
:- use_module(library(ordsets), [ord_subset/2]).
:- use_module(library(pairs),
              [group_pairs_by_key/2, pairs_keys/2, pairs_keys_values/3, pairs_values/2]).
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
    compiled(M, K),
    applicable_compiled(M, K, S, RS, Applicable).

applicable_compiled(M, K, S, RS, Applicable) :-
    lookup_compiled(M, K, S, RS, _, Q),
    findall(Id-A, solution(Q, [], Id, A), Pairs0),
    sort(Pairs0, Pairs),
    group_pairs_by_key(Pairs, Applicable).

%   lookup(+M, +K, +S, +RS, ?Pattern, -Query) is det.
%
%   What solution/4 needs for State: the index of Kind up to date, the hash of the r-state
%   and, when an indexed postcondition r-action needs it, the table of the moves that unify
%   with Pattern, each with its post signature.

lookup(M, K, S, RS, Pattern, Q) :-
    compiled(M, K),
    lookup_compiled(M, K, S, RS, Pattern, Q).

lookup_compiled(M, K, S, RS, Pattern, q(M, K, S, RS, H, Moves)) :-
    term_hash(RS, H),
    move_table(M, K, S, RS, H, Pattern, Moves).

%   solution(+Query, +Skip, -Id, ?A) is nondet.
%
%   r-actions whose clause bodies start with feature goals on the state are kept in an index
%   (see index_clause/5): their preconditions are checked against the r-state, computed
%   once. Those in the postcondition forms (preconditions, transition/4, post features) are
%   matched against the table of every possible move with its post signature, computed once
%   per state instead of once per r-action; in the induced form, by one hash lookup per
%   move. Of the others only the rest of the body runs; clauses of any other shape are
%   called as they stand. r-actions whose id is in Skip are left out before their bodies
%   run.

solution(q(M, K, S, RS, H, Moves), Skip, Id, A) :-
    (   exact_(H, M, K, RS, Id, Rest),
        kept(Skip, Id),
        run_rest(Rest, M, S, A)
    ;   subset_(M, K, Pre, Id, Rest),
        ord_subset(Pre, RS),
        kept(Skip, Id),
        run_rest(Rest, M, S, A)
    ;   general_(M, K, Id, Rest),
        kept(Skip, Id),
        run_rest(Rest, M, S, A)
    ;   Moves \== [],
        move_solution(M, K, RS, H, Moves, Skip, Id, A)
    ),
    ground(A),
    kept(Skip, Id).

move_solution(M, K, RS, H, Moves, Skip, Id, A) :-
    (   member(A-Vs, Moves),
        term_hash(k(H, Vs), HS),
        sig_(HS, M, K, Id, RS1, Vs1, G),
        RS1 == RS,
        Vs1 == Vs,
        kept(Skip, Id),
        A = G
    ;   sig_test_(M, K, Id, Test),
        kept(Skip, Id),
        member(A-Vs, Moves),
        call(M:Test, Vs)
    ;   (   post_exact_(H, M, K, RS, Id, G, Template)
        ;   post_subset_(M, K, Pre, Id, G, Template),
            ord_subset(Pre, RS)
        ),
        kept(Skip, Id),
        member(A-Vs, Moves),
        A = G,
        Vs = Template
    ).

% An id the clause itself binds is checked once its body has run.
kept([], _) :- !.
kept(Skip, Id) :-
    (   var(Id)
    ->  true
    ;   \+ memberchk(Id, Skip)
    ).

%   move_table(+M, +K, +S, +RS, +H, ?Pattern, -Moves) is det.
%
%   Action-Values for every move of State that unifies with Pattern, when an indexed
%   r-action needs them ([] otherwise).

move_table(M, K, S, RS, H, Pattern, Moves) :-
    (   needs_moves(M, K, RS, H)
    ->  signature_goal(M, K, Goal),
        findall(Pattern-Vs,
                ( M:transition(K, S, Pattern, S2),
                  call(Goal, S, S2, Vs) ),
                Moves)
    ;   Moves = []
    ).

needs_moves(M, K, RS, H) :-
    (   sig_rstate_(H, M, K, RS)
    ;   sig_test_(M, K, _, _)
    ;   post_exact_(H, M, K, RS, _, _, _)
    ;   post_subset_(M, K, Pre, _, _, _),
        ord_subset(Pre, RS)
    ),
    !.

%!  post_values(+Domain, +Kind, +State1, +State2, -Values) is det.
%
%   The post signature of the move from State1 to State2: the value of every post_feature/2
%   of Kind, in declaration order, by the domain's post_signature/4 when it has one. Raises
%   like rstate/4 when a post feature (or post_signature/4) has no value, several or a
%   non-ground one.

post_values(M, K, S1, S2, Values) :-
    signature_goal(M, K, Goal),
    call(Goal, S1, S2, Values).

signature_goal(M, K, Goal) :-
    post_features(M, K, PFs),
    (   PFs == []
    ->  Goal = no_post_values
    ;   current_predicate(M:post_signature/4)
    ->  length(PFs, N),
        Goal = hook_values(M, K, N)
    ;   Goal = feature_values(M, PFs)
    ).

no_post_values(_, _, []).

hook_values(M, K, N, S1, S2, Values) :-
    findall(Vs, M:post_signature(K, S1, S2, Vs), Found),
    single_value(Found, M:post_signature, S1, Values),
    (   length(Values, N)
    ->  true
    ;   throw(error(relrl_feature(not_one_value_per_post_feature(N), M:post_signature), S1))
    ).

feature_values(M, PFs, S1, S2, Values) :-
    maplist(post_value(M, S1, S2), PFs, Values).

post_value(M, S1, S2, F, V) :-
    findall(V0, call(M:F, S1, S2, V0), Vs),
    single_value(Vs, M:F, S1, V).

post_features(M, K, PFs) :-
    (   current_predicate(M:post_feature/2)
    ->  findall(F, M:post_feature(K, F), PFs)
    ;   PFs = []
    ).

run_rest(rest4(S, A, Goal), M, S, A) :-
    call(M:Goal).
run_rest(rest5(S, A, _, Goal), M, S, A) :-
    call(M:Goal).

%   The index, per domain module and kind (a cache of the clause database):
%
%     exact_(Hash, M, K, Pre, Id, Rest)      preconditions fixing the r-state, then Rest
%     subset_(M, K, Pre, Id, Rest)           preconditions on some features, then Rest
%     general_(M, K, Id, Call)               any other clause, called as it stands
%     sig_(SigHash, M, K, Id, RS, Values, G) the induced form: r-state, post signature and
%                                            generalized action; SigHash of k(Hash, Values)
%     sig_rstate_(Hash, M, K, RS)            some sig_/7 row has r-state RS
%     sig_test_(M, K, Id, Test)              signature_test/3
%     post_exact_(Hash, M, K, Pre, Id, G, T) other postcondition forms: T has the required
%     post_subset_(M, K, Pre, Id, G, T)      values and a variable for every other one
%     compiled_gen_(M, K, Generation)        the database generation indexed
%     rstate_determined_(M, K)               every r-action of Kind is an exact_/subset_
%                                            row without Rest: what applies in a state
%                                            follows from its r-state alone
%     view_memo_(Hash, M, K, RS, No)         the number of views/4's answer for r-state
%                                            RS of such a kind
%     view_answer_(No, M, K, RNo, Ids, ActionNos)
%                                            that answer (view_answer/4)
%     next_id_(M, K, Generation, Id)         the next free id of Kind at Generation

:- dynamic exact_/6, subset_/5, general_/4, sig_/7, sig_rstate_/4, sig_test_/4,
           post_exact_/7, post_subset_/6, compiled_gen_/3, next_id_/4,
           rstate_determined_/2, view_memo_/5, view_answer_/6.

compiled(M, K) :-
    generation(M, Gen),
    (   compiled_gen_(M, K, Gen0)
    ->  (   Gen0 == Gen
        ->  true
        ;   compile_kind(M, K, Gen)
        )
    ;   compile_kind(M, K, Gen)
    ).

% Only the last-modified generations: number_of_clauses counts the clauses of a dynamic
% predicate one by one (20 us each call with 8,000 r-actions).
generation(M, g(G4, G5, GF, GP, GT)) :-
    predicate_generation(M, r_action, 4, G4),
    predicate_generation(M, r_action, 5, G5),
    predicate_generation(M, feature, 2, GF),
    predicate_generation(M, post_feature, 2, GP),
    predicate_generation(M, signature_test, 3, GT).

% current_predicate/1 first: predicate_property/2 of an undefined predicate (a domain without
% signature_test/3, say) runs the autoloader's search on every call.
predicate_generation(M, Name, Arity, G) :-
    (   current_predicate(M:Name/Arity),
        functor(H, Name, Arity),
        predicate_property(M:H, last_modified_generation(G0))
    ->  G = G0
    ;   G = none
    ).

compile_kind(M, K, Gen) :-
    retractall(exact_(_, M, K, _, _, _)),
    retractall(subset_(M, K, _, _, _)),
    retractall(general_(M, K, _, _)),
    retractall(sig_(_, M, K, _, _, _, _)),
    retractall(sig_rstate_(_, M, K, _)),
    retractall(sig_test_(M, K, _, _)),
    retractall(post_exact_(_, M, K, _, _, _, _)),
    retractall(post_subset_(M, K, _, _, _, _)),
    retractall(compiled_gen_(M, K, _)),
    retractall(rstate_determined_(M, K)),
    forget_views(M, K),
    kind_info(M, K, Info),
    (   current_predicate(M:r_action/4)
    ->  forall(clause(M:r_action(Id, K, S, A), Body),
               index_clause(Info, M, K, r_action(Id, K, S, A), Body))
    ;   true
    ),
    (   current_predicate(M:r_action/5)
    ->  forall(clause(M:r_action(Id, K, S, A, S2), Body),
               index_clause(Info, M, K, r_action(Id, K, S, A, S2), Body))
    ;   true
    ),
    (   rstate_determined(M, K)
    ->  assertz(rstate_determined_(M, K))
    ;   true
    ),
    assertz(compiled_gen_(M, K, Gen)).

% No row of Kind (of r-action Id) runs code on the state itself or needs its moves.
rstate_determined(M, K) :-
    rstate_determined_id(M, K, _).

rstate_determined_id(M, K, Id) :-
    \+ general_(M, K, Id, _),
    \+ sig_(_, M, K, Id, _, _, _),
    \+ sig_test_(M, K, Id, _),
    \+ post_exact_(_, M, K, _, Id, _, _),
    \+ post_subset_(M, K, _, Id, _, _),
    \+ ( exact_(_, M, K, _, Id, Rest), \+ no_rest(Rest) ),
    \+ ( subset_(M, K, _, Id, Rest), \+ no_rest(Rest) ).

no_rest(rest4(_, _, true)).

forget_views(M, K) :-
    retractall(view_memo_(_, M, K, _, _)),
    retractall(view_answer_(_, M, K, _, _, _)).

kind_info(M, K, info(Fs, PFs)) :-
    findall(F, M:feature(K, F), Fs0),
    sort(Fs0, Fs),
    post_features(M, K, PFs).

%   index_clause(+Info, +M, +K, +Head, +Body) is det.
%
%   Add the index row of one r_action clause of Kind (Head :- Body, as clause/2 gives it).

index_clause(info(Fs, PFs), M, K, Head, Body) :-
    conj_list(Body, Goals),
    arg(1, Head, Id),
    (   Head = r_action(_, _, _, _, _),
        nonvar(Id),
        signature_test_of(M, K, Id, Test)
    ->  (   sig_test_(M, K, Id, _)
        ->  true
        ;   assertz(sig_test_(M, K, Id, Test))
        )
    ;   integer(Id),
        indexable_head(Head, S),
        \+ has_cut(Goals),
        pre_goals(Goals, M, S, Fs, Pre0, RestGoals)
    ->  sort(Pre0, Pre),
        (   Head = r_action(_, _, _, A, S2),
            post_shape(RestGoals, M, K, S, A, S2, PFs, Template)
        ->  index_post(M, K, Fs, Pre, Id, A, Template)
        ;   list_conj(RestGoals, Rest),
            rest_term(Head, Rest, RestTerm),
            (   exact_pre(Pre, Fs)
            ->  term_hash(Pre, H),
                assertz(exact_(H, M, K, Pre, Id, RestTerm))
            ;   assertz(subset_(M, K, Pre, Id, RestTerm))
            )
        )
    ;   rest_term(Head, Head, General),
        assertz(general_(M, K, Id, General))
    ).

signature_test_of(M, K, Id, Test) :-
    current_predicate(M:signature_test/3),
    M:signature_test(K, Id, Test),
    !.

indexable_head(r_action(_, _, S, _), S) :-
    var(S).
indexable_head(r_action(_, _, S, _, S2), S) :-
    var(S),
    var(S2),
    S \== S2.

rest_term(r_action(_, _, S, A), Goal, rest4(S, A, Goal)).
rest_term(r_action(_, _, S, A, S2), Goal, rest5(S, A, S2, Goal)).

index_post(M, K, Fs, Pre, Id, G, Template) :-
    (   exact_pre(Pre, Fs)
    ->  term_hash(Pre, H),
        (   ground(Template)
        ->  term_hash(k(H, Template), HS),
            assertz(sig_(HS, M, K, Id, Pre, Template, G)),
            (   sig_rstate_(H, M, K, Pre)
            ->  true
            ;   assertz(sig_rstate_(H, M, K, Pre))
            )
        ;   assertz(post_exact_(H, M, K, Pre, Id, G, Template))
        )
    ;   assertz(post_subset_(M, K, Pre, Id, G, Template))
    ).

% transition(K, S, A, S2) followed only by post features F(S, S2, Value), Value ground and
% one value per feature. Template lists, per post feature in declaration order, its
% required value, or a fresh variable when the clause does not mention it.
post_shape([T0|Goals], M, K, S, A, S2, PFs, Template) :-
    strip_module_of(T0, M, T),
    nonvar(T),
    T = transition(K0, S0, A0, S20),
    K0 == K, S0 == S, A0 == A, S20 == S2,
    term_variables(A, AVs),
    \+ ( member(V, AVs), ( V == S ; V == S2 ) ),
    post_pairs(Goals, M, S, S2, PFs, Pairs),
    maplist(template_value(Pairs), PFs, Template).

post_pairs([], _, _, _, _, []).
post_pairs([G0|Gs], M, S, S2, PFs, [F-V|Pairs]) :-
    strip_module_of(G0, M, G),
    compound(G),
    compound_name_arguments(G, F, [S0, S20, V]),
    S0 == S, S20 == S2,
    ground(V),
    memberchk(F, PFs),
    post_pairs(Gs, M, S, S2, PFs, Pairs).

% Two different required values of one feature: no template (the clause runs as it stands).
template_value(Pairs, F, V) :-
    findall(V0, member(F-V0, Pairs), Vs0),
    sort(Vs0, Vs),
    (   Vs == []
    ->  true
    ;   Vs = [V]
    ).

%   conj_list(+Body, -Goals) is det.
%
%   The goals of a clause body, each qualified by the module it runs in when that is not the
%   clause's own. clause/2 returns M:Body for every clause once one has another body module,
%   and Ctx:(M:G1, M:G2) for a clause written as M:Head :- M:G1, M:G2 in module Ctx; the
%   innermost qualifier decides.

conj_list(Body, Goals) :-
    conj_list(Body, none, Goals).

conj_list(Body, Ctx, Goals) :-
    (   nonvar(Body), Body = (A, B)
    ->  conj_list(A, Ctx, GA),
        conj_list(B, Ctx, GB),
        append(GA, GB, Goals)
    ;   nonvar(Body), Body = Q:Inner, atom(Q)
    ->  conj_list(Inner, Q, Goals)
    ;   Body == true
    ->  Goals = []
    ;   Ctx == none
    ->  Goals = [Body]
    ;   Goals = [Ctx:Body]
    ).

has_cut(Goals) :-
    member(G, Goals),
    (   G == !
    ->  true
    ;   nonvar(G), G = _:C, C == !
    ),
    !.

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

%   add_r_action(+M, +K, +Clause) is det.
%
%   Assert Clause, an r-action of kind K, at the end of its predicate. Where the index (and
%   the next-id cache) was up to date, only this clause is added to it: cloning asserts
%   thousands of clauses one at a time, and rebuilding after each would make it quadratic.
%   The clause cannot change the index of another kind, which only moves to the new
%   generation.

add_r_action(M, K, Clause) :-
    generation(M, Gen0),
    assertz(M:Clause, Ref),
    generation(M, Gen),
    forall(retract(compiled_gen_(M, K1, Gen0)),
           (   (   K1 == K
               ->  clause(M:Head, Body, Ref),
                   kind_info(M, K, Info),
                   index_clause(Info, M, K, Head, Body),
                   % The new r-action may apply in r-states answered before.
                   forget_views(M, K),
                   (   rstate_determined_(M, K),
                       arg(1, Head, Id),
                       \+ rstate_determined_id(M, K, Id)
                   ->  retractall(rstate_determined_(M, K))
                   ;   true
                   )
               ;   true
               ),
               assertz(compiled_gen_(M, K1, Gen))
           )),
    (   retract(next_id_(M, K, Gen0, Next0))
    ->  clause(M:Head1, _, Ref),
        arg(1, Head1, Id),
        (   integer(Id)
        ->  Next is max(Next0, Id + 1)
        ;   Next = Next0
        ),
        assertz(next_id_(M, K, Gen, Next))
    ;   true
    ).

%!  r_action_post(+Domain, +Kind, ?Id, ?Feature, ?Value) is nondet.
%
%   Indexed postcondition r-action Id of Kind requires post feature Feature to have Value
%   after the move (r-actions in another shape, or answered by signature_test/3, have no
%   such rows).

r_action_post(M, K, Id, F, V) :-
    compiled(M, K),
    post_features(M, K, PFs),
    indexed_post(M, K, Id, _, Template),
    nth1(I, PFs, F),
    nth1(I, Template, V0),
    nonvar(V0),
    V = V0.

%!  r_action_general(+Domain, +Kind, ?Id, -General) is nondet.
%
%   The generalized action of indexed postcondition r-action Id of Kind (see
%   r_action_post/5): what its instantiations unify with.

r_action_general(M, K, Id, G) :-
    compiled(M, K),
    indexed_post(M, K, Id, G, _).

%!  r_action_postcondition(+Domain, +Kind, ?Id, -General, -Post) is nondet.
%
%   r_action_general/4 with Post, the Feature-Value pairs r_action_post/5 gives for Id.

r_action_postcondition(M, K, Id, G, Post) :-
    r_action_general(M, K, Id, G),
    findall(F-V, r_action_post(M, K, Id, F, V), Post).

indexed_post(M, K, Id, G, Template) :-
    (   sig_(_, M, K, Id, _, Template, G)
    ;   post_exact_(_, M, K, _, Id, G, Template)
    ;   post_subset_(M, K, _, Id, G, Template)
    ).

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
    kind_view(M, S, K, View),
    (   integer(View)
    ->  view_answer(View, RNo, Ids, ActionNos)
    ;   View = [RNo, Ids, ActionNos]
    ).

%!  views(+Domain, +Kinds, +State, -Views) is det.
%
%   view/6 for every kind in Kinds on the same State, in the order of Kinds: one bridge
%   round trip per step for a domain with several controllers (flight's aileron and
%   elevator). Each element of Views is [RStateNo, Ids, ActionNos] or, for a kind whose
%   r-actions test the r-state alone, the number of that answer: the same r-state recurs
%   at most steps, and a caller that keeps the answers it has seen (view_answer/4 gives
%   them) then receives a single integer.

views(M, Ks, S, Views) :-
    maplist(kind_view(M, S), Ks, Views).

kind_view(M, S, K, View) :-
    rstate(M, K, S, RS),
    compiled(M, K),
    (   rstate_determined_(M, K)
    ->  term_hash(RS, H),
        (   view_memo_(H, M, K, RS, N)
        ->  View = N
        ;   numbered_view(M, K, S, RS, RNo, Ids, ActionNos),
            flag(relrl_answers, N, N + 1),
            assertz(view_memo_(H, M, K, RS, N)),
            assertz(view_answer_(N, M, K, RNo, Ids, ActionNos)),
            View = N
        )
    ;   numbered_view(M, K, S, RS, RNo, Ids, ActionNos),
        View = [RNo, Ids, ActionNos]
    ).

numbered_view(M, K, S, RS, RNo, Ids, ActionNos) :-
    applicable_compiled(M, K, S, RS, App),
    intern(RS, RNo),
    pairs_keys_values(App, Ids, Actions),
    maplist(maplist(intern), Actions, ActionNos).

%!  view_answer(+No, -RStateNo, -Ids, -ActionNos) is semidet.
%
%   The answer that views/4 numbered No; fails once the r-actions of its kind changed (a
%   new views/4 call then numbers the new answer).

view_answer(N, RNo, Ids, ActionNos) :-
    view_answer_(N, _, _, RNo, Ids, ActionNos).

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
%   Id is the smallest existing r-action of Kind, fallbacks (fallback/1) left out, that has
%   Action among its instantiations in State.

covering_r_action(M, K, S, A, Id) :-
    rstate(M, K, S, RS),
    fallbacks(M, Skip),
    % A ground action needs the signature of its own moves only.
    (   ground(A)
    ->  Pattern = A
    ;   true
    ),
    lookup(M, K, S, RS, Pattern, Q),
    aggregate_all(min(I), solution_for(Q, Skip, A, I), Id),
    integer(Id).

solution_for(Q, Skip, A, Id) :-
    (   ground(A)
    ->  solution(Q, Skip, Id, A)
    ;   solution(Q, Skip, Id, A1),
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
        add_r_action(M, K, Clause),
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
        post_features(M, K, PFs),
        post_values(M, K, S, S2, Values),
        maplist(post_atom, PFs, Values, PostAtoms),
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

post_atom(F, V, Atom) :-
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

% Cached per generation: finding the largest id reads every clause (milliseconds with
% thousands of r-actions), and add_r_action/3 keeps the cache current.
next_id(M, K, Id) :-
    generation(M, Gen),
    (   next_id_(M, K, Gen0, Id0),
        Gen0 == Gen
    ->  Id = Id0
    ;   findall(I, r_action_head_id(M, K, I), Ids),
        (   Ids == []
        ->  Id = 1
        ;   max_list(Ids, Max),
            Id is Max + 1
        ),
        retractall(next_id_(M, K, _, _)),
        assertz(next_id_(M, K, Gen, Id))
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
        add_r_action(M, K, Clause),
        Acc = [Clause|Acc0]
    ).

%!  r_action_rstate(+Domain, +Kind, ?Id, -RState, -Action) is nondet.
%
%   The r-actions of Kind whose precondition is one whole r-state: a Name(State, Value)
%   goal for every feature of Kind and nothing else, as cloning and all_r_actions/3 write
%   them. RState is that r-state as rstate/4 gives it, Action the generalized action. An
%   r-action with any other body (a test, a postcondition, several r-states) has no answer.

r_action_rstate(M, K, Id, RState, A) :-
    kind_info(M, K, info(Fs, _)),
    clause(M:r_action(Id, K, S, A), Body),
    conj_list(Body, Goals),
    pre_goals(Goals, M, S, Fs, Pre0, []),
    sort(Pre0, RState),
    exact_pre(RState, Fs).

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
%   Entries is a list of q_default(Kind, Value), q(RState, Id, Value) and
%   best_r_action(RState, Id) terms; Text is the consultable file that defines them as
%   facts of Domain.

policy_facts_text(M, Entries, Text) :-
    with_output_to(string(Text),
                   ( format(":- dynamic ~q:q/3, ~q:q_default/2, ~q:best_r_action/2.~n",
                            [M, M, M]),
                     format(":- multifile ~q:q/3, ~q:q_default/2, ~q:best_r_action/2.~n~n",
                            [M, M, M]),
                     forall(member(E, Entries), portray_clause(M:E))
                   )).

%!  best_action(+Domain, +Kind, +State, -Id, -Actions) is semidet.
%
%   The policy's choice in State, with its ground instantiations: the greedy rule (see
%   best_scored/6) over the applicable r-actions, last-resort r-actions (last_resort/1)
%   counting only when no other r-action applies.

best_action(M, K, S, Id, Actions) :-
    rstate_and_actions(M, K, S, RS, App0),
    last_resorts(M, Last),
    without_last_resorts(Last, App0, App),
    best_scored(M, K, RS, App, Id, Actions).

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
    best_scored(M, K, RS, Offered, Id, Actions).

%!  last_resorts(+Domain, -Ids) is det.
%
%   The sorted ids of Domain's last_resort/1 facts ([] when it has none).

last_resorts(M, Ids) :-
    (   current_predicate(M:last_resort/1)
    ->  findall(I, M:last_resort(I), Ids0),
        sort(Ids0, Ids)
    ;   Ids = []
    ).

%!  fallbacks(+Domain, -Ids) is det.
%
%   The sorted ids of Domain's fallback/1 facts ([] when it has none): r-actions that never
%   cover an expert's action (covering_r_action/5).

fallbacks(M, Ids) :-
    (   current_predicate(M:fallback/1)
    ->  findall(I, M:fallback(I), Ids0),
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

%   The greedy rule, the same as pyrelrl's (pyrelrl.learn.policy.greedy): the highest
%   Q-value, a pair without a q/3 fact valued at its kind's q_default/2 (-1.0e300 for a
%   policy exported without one), and on equal values the lowest id (App is sorted by id,
%   so the first of equals is kept).
best_scored(M, K, RS, App, Id, Actions) :-
    App \== [],
    (   current_predicate(M:q_default/2), M:q_default(K, D0)
    ->  Default = D0
    ;   Default = -1.0e300
    ),
    foldl(better_scored(M, RS, Default), App, none, best(_, Id, Actions)).

better_scored(M, RS, Default, I-As, Best0, Best) :-
    (   current_predicate(M:q/3), M:q(RS, I, Q0)
    ->  Q = Q0
    ;   Q = Default
    ),
    (   Best0 == none
    ->  Best = best(Q, I, As)
    ;   Best0 = best(BestQ, _, _),
        Q > BestQ
    ->  Best = best(Q, I, As)
    ;   Best = Best0
    ).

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


                 /*******************************
                 *   THE ESTIMATED R-MDP        *
                 *******************************/

%   A policy or run folder may hold model.pl (written by pyrelrl.learn.modelfile, consulted
%   by load.pl when present): counts in the domain module of
%
%     r_transition(Kind, RState, Id, NextRState, Count)   Id taken in RState, next RState2
%     r_reward(Kind, RState, Id, Sum, Count)              rewards observed for the pair
%     r_offered(Kind, RState, Ids)                        the ids on offer in some instance
%
%   An episode ends in an r-state of its own, [terminal(Outcome)] (e.g. terminal(mate),
%   terminal(no_action)). The predicates below read whichever model is loaded.

%!  model_facts_text(+Domain, +Entries, -Text) is det.
%
%   Entries is a list of r_transition/5, r_reward/5 and r_offered/3 terms; Text is the
%   consultable file that defines them as facts of Domain.

model_facts_text(M, Entries, Text) :-
    with_output_to(string(Text),
                   ( format(":- dynamic ~q:r_transition/5, ~q:r_reward/5, ~q:r_offered/3.~n",
                            [M, M, M]),
                     format(":- multifile ~q:r_transition/5, ~q:r_reward/5, ~q:r_offered/3.~n~n",
                            [M, M, M]),
                     forall(member(E, Entries), portray_clause(M:E))
                   )).

%!  model_file_facts(+File, -Facts) is det.
%
%   The r_transition/5, r_reward/5 and r_offered/3 facts of a model.pl file, in file order
%   and without their module qualifier, read without consulting the file.

model_file_facts(File, Facts) :-
    setup_call_cleanup(open(File, read, In),
                       read_model_terms(In, Facts),
                       close(In)).

read_model_terms(In, Facts) :-
    read_term(In, T, []),
    (   T == end_of_file
    ->  Facts = []
    ;   model_fact(T, F)
    ->  Facts = [F|Rest],
        read_model_terms(In, Rest)
    ;   read_model_terms(In, Facts)
    ).

model_fact(_:F, F) :- !,
    model_fact_(F).
model_fact(F, F) :-
    model_fact_(F).

model_fact_(F) :-
    compound(F),
    functor(F, N, A),
    memberchk(N/A, [r_transition/5, r_reward/5, r_offered/3]).

%!  r_transition_probability(+Domain, ?Kind, ?RState, ?Id, ?NextRState, -P) is nondet.
%
%   P is the estimated probability (chapter Definition 3) that r-action Id taken in RState
%   leads to NextRState: its count over the pair's visits in the loaded model. Fails when
%   no model is loaded or the pair was never taken.

r_transition_probability(M, K, RS, Id, RS2, P) :-
    current_predicate(M:r_transition/5),
    M:r_transition(K, RS, Id, RS2, C),
    r_visits(M, K, RS, Id, N),
    N > 0,
    P is C / N.

%!  r_visits(+Domain, ?Kind, ?RState, ?Id, -N) is nondet.
%
%   N is how often the model saw r-action Id taken in RState.

r_visits(M, K, RS, Id, N) :-
    current_predicate(M:r_reward/5),
    M:r_reward(K, RS, Id, _, N).

%!  r_expected(+Domain, +Kind, +RState, +Id, -Expected) is det.
%
%   Expected is the list of P-NextRState the model gives r-action Id in RState, most
%   probable first ([] when the pair was never taken or no model is loaded).

r_expected(M, K, RS, Id, Expected) :-
    findall(P-RS2, r_transition_probability(M, K, RS, Id, RS2, P), Pairs),
    sort(1, @>=, Pairs, Expected).

%!  r_action_clauses(+Domain, +Kind, +Id, -Clauses) is det.
%
%   The clauses (Head :- Body) of r-action Id of Kind, with or without postconditions.

r_action_clauses(M, K, Id, Clauses) :-
    findall((H :- B),
            ( member(N, [4, 5]),
              current_predicate(M:r_action/N),
              functor(H, r_action, N),
              arg(1, H, Id),
              arg(2, H, K),
              clause(M:H, B)
            ),
            Clauses).

%!  r_action_text(+Domain, +Kind, +Id, -Text) is det.
%
%   Text is r-action Id's clauses, pretty-printed by portray_clause/1.

r_action_text(M, K, Id, Text) :-
    r_action_clauses(M, K, Id, Clauses),
    with_output_to(string(Text), forall(member(C, Clauses), portray_clause(C))).

%!  r_action_files(+Domain, +Kind, +Id, -Files) is det.
%
%   The sorted files the clauses of r-action Id of Kind were loaded from ([] for clauses
%   asserted at run time).

r_action_files(M, K, Id, Files) :-
    findall(F,
            ( member(N, [4, 5]),
              current_predicate(M:r_action/N),
              functor(H, r_action, N),
              arg(1, H, Id),
              arg(2, H, K),
              clause(M:H, _, Ref),
              clause_property(Ref, file(F))
            ),
            Fs),
    sort(Fs, Files).

%!  terms_text(+Terms, -Text) is det.
%
%   Text is every term of Terms as a clause written by portray_clause/1 (consultable).

terms_text(Terms, Text) :-
    with_output_to(string(Text), forall(member(T, Terms), portray_clause(T))).

%!  explain(+Domain, +Kind, +State, -Explanation) is det.
%
%   Why the loaded policy takes its r-action in State. Explanation is
%   why(RState, Chosen, Alternatives, Expected, Clauses): Chosen is the id best_action/5
%   picks (none when nothing is on offer); Alternatives are the offered r-actions, best
%   first, as alt(Id, Q, Visits, Instances) with Q as best_action/5 values the pair, Visits
%   how often the model saw it taken (0 without a model) and Instances its ground actions
%   in State; Expected is r_expected/5 of the chosen r-action; Clauses are its clauses.

explain(M, K, S, why(RS, Chosen, Alternatives, Expected, Clauses)) :-
    rstate_and_actions(M, K, S, RS, App0),
    last_resorts(M, Last),
    without_last_resorts(Last, App0, App),
    (   best_scored(M, K, RS, App, Id, _)
    ->  Chosen = Id,
        r_expected(M, K, RS, Id, Expected),
        r_action_clauses(M, K, Id, Clauses)
    ;   Chosen = none,
        Expected = [],
        Clauses = []
    ),
    findall(k(NQ, I)-alt(I, Q, N, As),
            ( member(I-As, App),
              q_value(M, K, RS, I, Q),
              NQ is -Q,
              (   r_visits(M, K, RS, I, N0)
              ->  N = N0
              ;   N = 0
              )
            ),
            Keyed),
    keysort(Keyed, Sorted),
    pairs_values(Sorted, Alternatives).

%   The Q-value best_scored/6 gives a pair: its q/3 fact, else its kind's q_default/2,
%   else -1.0e300.
q_value(M, K, RS, I, Q) :-
    (   current_predicate(M:q/3), M:q(RS, I, Q0)
    ->  Q = Q0
    ;   current_predicate(M:q_default/2), M:q_default(K, D0)
    ->  Q = D0
    ;   Q = -1.0e300
    ).
