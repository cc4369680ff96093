:- module(krk_index_baseline, []).

/** <module> Frozen copy of KRK's own applicability index, for benchmarks/bridge.py only

Until relrl's general signature index replaced it, domains/krk/rules.pl kept a second index
of the krk r-actions (reindex/0, r_sig/5, fast_rstate_and_codes/3, ...). This is that code,
moved into its own module and reading module krk's clauses, so that the bridge benchmark can
measure the old fast path beside the new generic one in the same run. Never used by pyrelrl.
Only what fast_rstate_and_codes/3 needs is kept; key_r_action/2 and safe_key/1 (which
fallback.pl declared) are frozen here as well.
*/

:- use_module(library(lists), [member/2]).
:- use_module(library(apply), [maplist/3]).
:- use_module(library(pairs), [group_pairs_by_key/2]).

:- dynamic r_sig/5, generic_r_action/1, key_sig/2, index_size/1.

%!  key_r_action(?Id, ?Test) is nondet.
%   The declaration fallback.pl made for the old index.
key_r_action(900002, safe_key).

%!  safe_key(+Values) is semidet.
safe_key([Out|_]) :- krk:safe_outcome(Out).

%!  reindex is det.
%   Rebuild the signature index of the r-actions of kind krk.
reindex :-
    retractall(r_sig(_, _, _, _, _)),
    retractall(generic_r_action(_)),
    retractall(key_sig(_, _)),
    retractall(index_size(_)),
    forall(clause(krk:r_action(Id, krk, S1, A, S2), Body),
           (   key_r_action(Id, Test)
           ->  assertz(key_sig(Id, Test))
           ;   index_clause(Id, S1, A, S2, Body)
           )),
    forall(clause(krk:r_action(Id, krk, _, _), _), assertz(generic_r_action(Id))),
    once(clause_count(C)),
    assertz(index_size(C)).

clause_count(C) :-
    predicate_property(krk:r_action(_, _, _, _, _), number_of_clauses(C5)),
    (   predicate_property(krk:r_action(_, _, _, _), number_of_clauses(C4)) -> true ; C4 = 0 ),
    C is C4 + C5.
clause_count(0).

ensure_index :-
    once(clause_count(C)),
    (   index_size(C) -> true ; reindex ).

index_clause(Id, S1, A, S2, Body0) :-
    (   nonvar(Body0), Body0 = krk:Body -> true ; Body = Body0 ),
    (   A = move(P, _, _), atom(P),
        conj_list(Body, Goals),
        split_goals(Goals, S1, S2, A, Pre, Post),
        findall(F, krk:feature(krk, F), Fs), length(Fs, NF), length(Pre, NF),
        findall(F, krk:post_feature(krk, F), PFs), length(PFs, NP), length(Post, NP),
        ground(Pre-Post)
    ->  msort(Pre, RS),
        post_key(PFs, Post, Key),
        term_hash(k(RS, P, Key), H),
        assertz(r_sig(H, RS, P, Key, Id))
    ;   assertz(generic_r_action(Id))
    ).

conj_list((A, B), [A|Bs]) :- !, conj_list(B, Bs).
conj_list(A, [A]).

split_goals([G|Gs], S1, S2, A, [Atom|Pre], Post) :-
    G =.. [F, S, V], S == S1, krk:feature(krk, F), !,
    Atom =.. [F, V],
    split_goals(Gs, S1, S2, A, Pre, Post).
split_goals([transition(krk, S, A1, T)|Gs], S1, S2, A, [], Post) :-
    S == S1, T == S2, A1 == A,
    maplist(post_goal_atom(S1, S2), Gs, Post).

post_goal_atom(S1, S2, G, F-V) :-
    G =.. [F, X, Y, V], X == S1, Y == S2, krk:post_feature(krk, F).

post_key(PFs, Post, Key) :-
    maplist(post_value(Post), PFs, Key).

post_value(Post, F, V) :- memberchk(F-V, Post).

%!  fast_rstate_and_actions(+State, -RState, -Applicable) is det.
fast_rstate_and_actions(S, RS, App) :-
    ensure_index,
    findall(F, krk:feature(krk, F), Fs),
    maplist(feature_atom(S), Fs, Atoms),
    msort(Atoms, RS),
    findall(M-Key,
            ( krk:transition(krk, S, M, S2), post_key_fast(S, S2, Key) ),
            Keyed),
    findall(Id-M, fast_solution(S, RS, Keyed, Id, M), Pairs0),
    sort(Pairs0, Pairs),
    group_pairs_by_key(Pairs, App).

feature_atom(S, F, Atom) :- call(krk:F, S, V), !, Atom =.. [F, V].

fast_solution(_, RS, Keyed, Id, M) :-
    member(M-Key, Keyed),
    M = move(P, _, _),
    term_hash(k(RS, P, Key), H),
    r_sig(H, RS1, P, Key, Id),
    RS1 == RS.
fast_solution(_, _, Keyed, Id, M) :-
    key_sig(Id, Test),
    member(M-Key, Keyed),
    call(Test, Key).
fast_solution(S, _, _, Id, M) :-
    generic_r_action(Id),
    (   clause(krk:r_action(Id, krk, _, _, _), _)
    ->  krk:r_action(Id, krk, S, M, _)
    ;   krk:r_action(Id, krk, S, M)
    ),
    ground(M).

%!  post_key_fast(+S1, +S2, -Values) is det.
post_key_fast(S1, S2, [Out, BoxC, KC, BoxA, Mob, Opp, Div, L, Prot, Edge, WkB, Behind]) :-
    krk:bk_moves(S2, Ms), length(Ms, NM),
    (   krk:in_check(S2)
    ->  ( NM =:= 0 -> Out = mate ; krk:hanging(S2) -> Out = hanging ; Out = check )
    ;   NM =:= 0
    ->  Out = stalemate
    ;   krk:hanging(S2)
    ->  Out = hanging
    ;   Out = quiet
    ),
    krk:box_change(S1, S2, BoxC),
    krk:kings_change(S1, S2, KC),
    krk:box(S2, BoxA),
    (   NM =:= 0 -> Mob = m0 ; NM =:= 1 -> Mob = m1 ; NM =:= 2 -> Mob = m2 ; Mob = many ),
    krk:opposition(S2, Opp),
    krk:rook_divides(S2, Div),
    krk:l_pattern(S2, L),
    krk:rook_protected(S2, Prot),
    krk:bk_edge(S2, Edge),
    krk:wk_box(S2, WkB),
    krk:wk_behind(S2, Behind).

%!  fast_rstate_and_codes(+State, -RState, -Applicable) is det.
%   As fast_rstate_and_actions/3 with every move written as one integer
%   Piece*65536 + (From file*16 + rank)*256 + To file*16 + rank (Piece 0 king, 1 rook).
fast_rstate_and_codes(S, RS, Codes) :-
    fast_rstate_and_actions(S, RS, App),
    maplist(id_codes, App, Codes).

id_codes(Id-Ms, Id-Cs) :- maplist(move_code, Ms, Cs).

move_code(move(P, sq(F1, R1), sq(F2, R2)), C) :-
    ( P == king -> PC = 0 ; PC = 1 ),
    C is PC * 65536 + (F1 * 16 + R1) * 256 + F2 * 16 + R2.
