:- module(krk_fast, [view/8]).

/** <module> KRK's fast path for "r-state + every applicable r-action instantiation"

relrl's generic index (relrl:view/6) answers a KRK position by computing every legal white
move with its full post signature (krk:post_signature/4), looking each move up once, and by
calling the fallback r-action 900001 as it stands, which enumerates the moves again (once
per move class) and recomputes their outcomes. This module gives the same answers with less
work, for the r-action sets KRK actually has: relrl's index rows in the induced form (r-state,
piece, post signature), signature tests, and fallback.pl's 900001 clause.

  - The moves are generated once, with integer squares, and for each the cheap part of its
    signature first: outcome, box change, kings change and the black king's mobility (the
    values the fallbacks need for every move). The rest of the signature is computed only
    when some induced row of this r-state and piece has that prefix (prefix_/6, a copy of
    relrl's sig_/7 rows indexed on the r-state's hash, kept in step row by row).
  - 900001's move classes (krk:fallback_class/2, krk:fallback_fits/4) are decided from those
    values; krk:rook_holds/1 is called only for squeeze candidates.
  - signature_test(krk, Id, safe_signature) rows read the outcome only; other tests get the
    full signature.

Whenever relrl's index of kind krk holds any other row (an r-action in another shape, a
changed 900001 clause, other features), view/8 answers through relrl:rstate_and_actions/5
instead, so the answers are always relrl's. The test suite checks both paths on sampled
positions of several board sizes. Moves travel as one integer each:
Piece * 65536 + (From file * 16 + rank) * 256 + To file * 16 + rank (Piece 0 king, 1 rook),
whose numeric order is the standard order of the move terms (boards up to 16x16).
*/

% Arithmetic compiled inline, for this file only: most of its work is integer tests.
:- set_prolog_flag(optimise, true).

:- use_module(library(lists), [member/2, append/3, last/2, nth1/3]).
:- use_module(library(apply), [exclude/3, maplist/2]).
:- use_module(library(pairs), [group_pairs_by_key/2]).

:- dynamic synced_/2, rs_/2, prefix_/6, row_/15, test_/2, fallback_id_/1, mode_/2.

%!  view(+N, +WKf, +WKr, +WRf, +WRr, +BKf, +BKr, -Answer) is det.
%
%   Answer is the flat integer list [RStateNo, Id1, Count1, Code, ..., Id2, Count2, ...]
%   for the position krk(N, sq(WKf, WKr), sq(WRf, WRr), sq(BKf, BKr)) (white to move): the
%   r-state's relrl:intern/2 number, then per applicable r-action in increasing id order its
%   id, its number of instantiations and their move codes in increasing order. Integers
%   only, in and out: both bridges convert a flat list of integers fastest.

view(N, WF, WR, RF, RR, BF, BR, [RNo|Flat]) :-
    S = krk(N, sq(WF, WR), sq(RF, RR), sq(BF, BR)),
    current_mode(Mode),
    (   Mode == fast
    ->  fast_rstate(S, RS),
        fast_applicable(S, RS, Pairs)
    ;   relrl:rstate_and_actions(krk, krk, S, RS, App),
        findall(Id-C, ( member(Id-Ms, App), member(M, Ms), move_code(M, C) ), Pairs)
    ),
    relrl:intern(RS, RNo),
    group_pairs_by_key(Pairs, App1),
    flat_answer(App1, Flat).

flat_answer([], []).
flat_answer([Id-Codes|App], [Id, Count|Flat]) :-
    length(Codes, Count),
    append(Codes, Rest, Flat),
    flat_answer(App, Rest).

%!  move_code(+Move, -Code) is det.
%   The integer code of a move term (see the module comment).

move_code(move(P, sq(F1, R1), sq(F2, R2)), C) :-
    piece_code(P, PC),
    C is PC * 65536 + (F1 * 16 + R1) * 256 + F2 * 16 + R2.

piece_code(king, 0).
piece_code(rook, 1).

% --- which path ---------------------------------------------------------------------------

%   current_mode(-Mode) is det.
%
%   fast or generic for the r-actions of kind krk as relrl indexes them now (rebuilt when
%   relrl's index generation changes).

current_mode(Mode) :-
    relrl:compiled(krk, krk),
    relrl:compiled_gen_(krk, krk, Gen),
    (   mode_(Gen0, Mode0), Gen0 == Gen
    ->  Mode = Mode0
    ;   rebuild(Gen),
        mode_(_, Mode)
    ).

rebuild(Gen) :-
    retractall(mode_(_, _)),
    retractall(test_(_, _)),
    retractall(fallback_id_(_)),
    (   fast_supported,
        sync_rows
    ->  forall(relrl:sig_test_(krk, krk, Id, Test), assertz(test_(Id, Test))),
        forall(relrl:subset_(krk, krk, _, Id, _), assertz(fallback_id_(Id))),
        Mode = fast
    ;   clear_rows,
        Mode = generic
    ),
    assertz(mode_(Gen, Mode)).

%   sync_rows is semidet.
%
%   Make prefix_/6 and row_/15 hold relrl's sig_/7 rows of kind krk. relrl extends its index
%   clause by clause when induce/5 adds an r-action and rebuilds it otherwise (erasing every
%   row), so when the rows synced last are still relrl's first ones only the rows after
%   them are added: an induction during training costs one row, not the whole table. Fails
%   when a row is not in the induced form about one piece.
sync_rows :-
    findall(Ref, clause(relrl:sig_(_, krk, krk, _, _, _, _), true, Ref), Refs),
    (   synced_(N, Last),
        nth1(N, Refs, Last0),
        Last0 == Last
    ->  length(Old, N),
        append(Old, New, Refs)
    ;   clear_rows,
        New = Refs
    ),
    maplist(add_ref_row, New),
    retractall(synced_(_, _)),
    length(Refs, Count),
    (   last(Refs, L)
    ->  assertz(synced_(Count, L))
    ;   true
    ).

clear_rows :-
    retractall(synced_(_, _)),
    retractall(rs_(_, _)),
    retractall(prefix_(_, _, _, _, _, _)),
    retractall(row_(_, _, _, _, _, _, _, _, _, _, _, _, _, _, _)).

add_ref_row(Ref) :-
    clause(relrl:sig_(_, krk, krk, Id, RS, Vs, G), true, Ref),
    one_piece(G),
    add_row(Id, RS, Vs, G).

%   The shapes this module answers: the features, post features and post signature as
%   rules.pl declares them, induced rows about one piece, and no clause of any other shape
%   but fallback.pl's 900001.
fast_supported :-
    findall(F, krk:feature(krk, F), Fs0),
    msort(Fs0, Fs),
    rstate_features(Fs),
    findall(F, krk:post_feature(krk, F), PFs),
    PFs == [outcome, box_change, kings_change, box_after, bk_mobility, opposition_after,
            rook_divides_after, l_pattern_after, rook_protected_after, bk_edge_after,
            wk_box_after, wk_behind_after],
    \+ relrl:exact_(_, krk, krk, _, _, _),
    \+ relrl:general_(krk, krk, _, _),
    \+ relrl:post_exact_(_, krk, krk, _, _, _, _),
    \+ relrl:post_subset_(krk, krk, _, _, _, _),
    forall(relrl:subset_(krk, krk, Pre, Id, Rest), fallback_clause(Pre, Id, Rest)).

rstate_features([bk_edge, box, king_dist, l_pattern, opposition, rook_divides,
                 rook_protected, rook_threatened, wk_behind, wk_box]).

fallback_clause([], 900001, rest5(S1, M, S2, Body)) :-
    Body =@= ( krk:fallback_class(S1, C), krk:transition(krk, S1, M, S2),
               krk:fallback_fits(C, S1, M, S2) ),
    !.
fallback_clause([], 900001, rest5(S1, M, S2, Body)) :-
    Body =@= ( fallback_class(S1, C), transition(krk, S1, M, S2), fallback_fits(C, S1, M, S2) ).

one_piece(G) :-
    nonvar(G),
    G = move(P, A, B),
    atom(P), var(A), var(B), A \== B.

%   Rows are flat facts on the r-state's hash H (first-argument indexing; an r-state has a
%   few rows): prefix_/6 for the values every move carries anyway, row_/15 for the whole
%   signature. Both are checked against the r-state itself (rs_/2) to rule out collisions.
add_row(Id, RS, [Out, BoxC, KC, BoxA, Mob, Opp, Div, L, Prot, Edge, WkB, Behind],
        move(P, _, _)) :-
    term_hash(RS, H),
    (   prefix_(H, P, Out, BoxC, KC, Mob)
    ->  true
    ;   assertz(prefix_(H, P, Out, BoxC, KC, Mob))
    ),
    (   rs_(H, RS0)
    ->  RS0 == RS                       % two r-states with one hash: use the generic path
    ;   assertz(rs_(H, RS))
    ),
    assertz(row_(H, P, Out, BoxC, KC, Mob, BoxA, Opp, Div, L, Prot, Edge, WkB, Behind, Id)).

% --- the r-state ---------------------------------------------------------------------------

%   fast_rstate(+State, -RState) is det.
%   relrl:rstate/4 of kind krk: the features in standard order, called directly.

fast_rstate(S, [bk_edge(A), box(B), king_dist(C), l_pattern(D), opposition(E),
                rook_divides(F), rook_protected(G), rook_threatened(H), wk_behind(I),
                wk_box(J)]) :-
    krk:bk_edge(S, A), krk:box(S, B), krk:king_dist(S, C), krk:l_pattern(S, D),
    krk:opposition(S, E), krk:rook_divides(S, F), krk:rook_protected(S, G),
    krk:rook_threatened(S, H), krk:wk_behind(S, I), krk:wk_box(S, J).

% --- the moves and their r-actions ---------------------------------------------------------

%   fast_applicable(+State, +RState, -Pairs) is det.
%   Id-Code for every applicable r-action instantiation, sorted.

fast_applicable(S, RS, Pairs) :-
    S = krk(N, WK, WR, BK),
    term_hash(RS, H),
    krk:box_area(S, A1),
    krk:box(S, Box1),
    krk:cheb(WK, BK, D1),
    krk:cheb(WK, WR, DR1),
    krk:opposition(S, Opp1),
    krk:bk_edge(S, Edge),
    bk_targets(N, BK, Ts0),
    % A rook move leaves the white king where it is: the targets next to it go at once.
    WK = sq(KF, KR),
    exclude(next_to(KF, KR), Ts0, TsR),
    C = c(S, RS, H, A1, Box1, D1, Opp1, Ts0-TsR, Edge),
    findall(Move, white_move(C, Move), Moves),
    fallback_pairs(Moves, WR, DR1, Pairs0, Tail0),
    findall(Id-Code, ( member(Mv, Moves), mv_code(Mv, Code), move_id(Mv, C, Id) ), Tail0),
    sort(Pairs0, Pairs).

mv_code(mv(Code, _, _, _, _, _, _), Code).

%   white_move(+Context, -Move) is nondet.
%   mv(Code, Piece, Out, BoxC, KC, Mob, S2) for every legal white move (transition/4's).

white_move(c(S, _, _, _, _, D1, _, Ts-_, _), mv(Code, king, Out, same, KC, Mob, S2)) :-
    S = krk(N, sq(KF, KR), WR, BK),
    BK = sq(BF, BR),
    king_step(DF, DR),
    F is KF + DF, R is KR + DR,
    F >= 0, F < N, R >= 0, R < N,
    T = sq(F, R),
    T \== WR,
    D2 is max(abs(F - BF), abs(R - BR)),      % krk:cheb(T, BK, D2)
    D2 > 1,                                   % \+ krk:near(T, BK)
    Code is (KF * 16 + KR) * 256 + F * 16 + R,
    S2 = krk(N, T, WR, BK),
    compare(O, D2, D1), krk:order_word(O, closer, same, farther, KC),
    outcome_mob(S2, Ts, any, Out, Mob).
white_move(c(S, _, _, A1, _, _, _, _-TsR, _), mv(Code, rook, Out, BoxC, same, Mob, S2)) :-
    S = krk(N, WK, sq(RF, RR), BK),
    rook_dir(DF, DR),
    slide(N, RF, RR, DF, DR, WK, BK, F, R),
    Code is 65536 + (RF * 16 + RR) * 256 + F * 16 + R,
    S2 = krk(N, WK, sq(F, R), BK),
    krk:box_area(S2, A2),
    compare(O, A2, A1), krk:order_word(O, shrinks, same, grows, BoxC),
    outcome_mob(S2, TsR, far, Out, Mob).

king_step(1, 0). king_step(1, 1). king_step(0, 1). king_step(-1, 1).
king_step(-1, 0). king_step(-1, -1). king_step(0, -1). king_step(1, -1).

rook_dir(1, 0). rook_dir(0, 1). rook_dir(-1, 0). rook_dir(0, -1).

slide(N, F0, R0, DF, DR, WK, BK, F, R) :-
    F1 is F0 + DF, R1 is R0 + DR,
    F1 >= 0, F1 < N, R1 >= 0, R1 < N,
    T1 = sq(F1, R1), T1 \== WK, T1 \== BK,
    (   F = F1, R = R1
    ;   slide(N, F1, R1, DF, DR, WK, BK, F, R)
    ).

%   bk_targets(+N, +BK, -Targets) is det.
%   The on-board neighbours of the black king.
bk_targets(N, sq(F, R), Ts) :-
    findall(F1-R1,
            ( king_step(DF, DR), F1 is F + DF, R1 is R + DR,
              F1 >= 0, F1 < N, R1 >= 0, R1 < N ),
            Ts).

%   outcome_mob(+S2, +Targets, +Which, -Out, -Mob) is det.
%   krk:outcome/3 and krk:bk_mobility/3 of the position after a move, sharing one count of
%   the black king's legal moves (krk:bk_moves/2) among Targets: the black king's
%   neighbours (Which = any) or those of them not next to the white king (far).

outcome_mob(S2, Ts, Which, Out, Mob) :-
    S2 = krk(_, sq(KF, KR), sq(RF, RR), sq(BF, BR)),
    (   Which == far
    ->  bk_count_far(Ts, KF, KR, RF, RR, 0, NM)
    ;   bk_count(Ts, KF, KR, RF, RR, 0, NM)
    ),
    % krk:hanging(S2): the black king next to the rook, the white king not.
    (   max(abs(BF - RF), abs(BR - RR)) =:= 1, max(abs(KF - RF), abs(KR - RR)) =\= 1
    ->  Hanging = true
    ;   Hanging = false
    ),
    (   attacks(RF, RR, BF, BR, KF, KR)
    ->  ( NM =:= 0 -> Out = mate ; Hanging == true -> Out = hanging ; Out = check )
    ;   NM =:= 0
    ->  Out = stalemate
    ;   Hanging == true
    ->  Out = hanging
    ;   Out = quiet
    ),
    mobility(NM, Mob).

mobility(0, m0) :- !.
mobility(1, m1) :- !.
mobility(2, m2) :- !.
mobility(_, many).

%   bk_count(+Targets, +KF, +KR, +RF, +RR, +N0, -N) is det.
%   N0 plus the number of Targets the black king may step to (krk:bk_moves/2): not next to
%   the white king, and the rook's own square or one it does not attack; counting stops at
%   3, all that outcome and bk_mobility tell apart.
bk_count([], _, _, _, _, N, N).
bk_count([F-R|Ts], KF, KR, RF, RR, N0, N) :-
    (   N0 =:= 3
    ->  N = 3
    ;   bk_count_(F, R, Ts, KF, KR, RF, RR, N0, N)
    ).

bk_count_(F, R, Ts, KF, KR, RF, RR, N0, N) :-
    (   abs(F - KF) =< 1, abs(R - KR) =< 1
    ->  N1 = N0
    ;   F =:= RF, R =:= RR
    ->  N1 is N0 + 1
    ;   attacks(RF, RR, F, R, KF, KR)
    ->  N1 = N0
    ;   N1 is N0 + 1
    ),
    bk_count(Ts, KF, KR, RF, RR, N1, N).

%   bk_count_far(+Targets, +KF, +KR, +RF, +RR, +N0, -N) is det.
%   bk_count/7 of targets none of which is next to the white king.
bk_count_far([], _, _, _, _, N, N).
bk_count_far([F-R|Ts], KF, KR, RF, RR, N0, N) :-
    (   N0 =:= 3
    ->  N = 3
    ;   (   F =:= RF, R =:= RR
        ->  N1 is N0 + 1
        ;   attacks(RF, RR, F, R, KF, KR)
        ->  N1 = N0
        ;   N1 is N0 + 1
        ),
        bk_count_far(Ts, KF, KR, RF, RR, N1, N)
    ).

next_to(KF, KR, F-R) :-
    abs(F - KF) =< 1,
    abs(R - KR) =< 1.

%   attacks(+RF, +RR, +TF, +TR, +KF, +KR) is semidet.
%   krk:rook_attacks/3 on coordinates: a rook on (RF, RR) hits (TF, TR), another square,
%   unless the white king on (KF, KR) stands between them.
attacks(RF, RR, TF, TR, KF, KR) :-
    (   RF =:= TF
    ->  RR =\= TR,
        \+ ( KF =:= RF, KR > min(RR, TR), KR < max(RR, TR) )
    ;   RR =:= TR,
        \+ ( KR =:= RR, KF > min(RF, TF), KF < max(RF, TF) )
    ).

%   move_id(+Move, +Context, -Id) is nondet.
%   The induced r-actions and signature tests that have Move among their instantiations.

move_id(Mv, C, Id) :-
    (   induced_id(Mv, C, Id)
    ;   test_id(Mv, C, Id)
    ).

induced_id(mv(_, P, Out, BoxC, KC, Mob, S2), c(_, _, H, _, Box1, _, Opp1, _, Edge), Id) :-
    prefix_(H, P, Out, BoxC, KC, Mob),
    !,
    % The three cheapest of the other values first: most moves that reach here fail on them.
    krk:rook_divides(S2, Div),
    krk:l_pattern(S2, L),
    krk:rook_protected(S2, Prot),
    \+ \+ row_(H, P, Out, BoxC, KC, Mob, _, _, Div, L, Prot, _, _, _, _),
    rest_signature(P, S2, Box1, Opp1, BoxA, Opp, WkB, Behind),
    row_(H, P, Out, BoxC, KC, Mob, BoxA, Opp, Div, L, Prot, Edge, WkB, Behind, Id).
test_id(mv(_, P, Out, BoxC, KC, Mob, S2), c(_, _, _, _, Box1, _, Opp1, _, Edge), Id) :-
    test_(Id, Test),
    (   Test == safe_signature
    ->  krk:safe_outcome(Out)
    ;   krk:rook_divides(S2, Div),
        krk:l_pattern(S2, L),
        krk:rook_protected(S2, Prot),
        rest_signature(P, S2, Box1, Opp1, BoxA, Opp, WkB, Behind),
        call(krk:Test, [Out, BoxC, KC, BoxA, Mob, Opp, Div, L, Prot, Edge, WkB, Behind])
    ).

%   rest_signature(+Piece, +S2, +Box1, +Opp1, -BoxA, -Opp, -WkB, -Behind) is det.
%   The post signature's box_after, opposition_after, wk_box_after and wk_behind_after. Box1
%   and Opp1 are the box and opposition before the move: a king move leaves the box, a rook
%   move the opposition as they are. (No white move changes bk_edge: bk_edge_after is the
%   r-state's bk_edge.)

rest_signature(P, S2, Box1, Opp1, BoxA, Opp, WkB, Behind) :-
    (   P == king
    ->  BoxA = Box1,
        krk:opposition(S2, Opp)
    ;   krk:box(S2, BoxA),
        Opp = Opp1
    ),
    krk:wk_box(S2, WkB),
    krk:wk_behind(S2, Behind).

%   fallback_pairs(+Moves, +WR, +DR1, -Pairs, ?Tail) is det.
%
%   900001-Code for the moves of the first move class some move fits (krk:fallback_class/2
%   and krk:fallback_fits/4, decided from the values every move carries), before Tail. WR
%   is the rook's square and DR1 the white king's distance to it before the move (guard).

fallback_pairs(Moves, WR, DR1, Pairs, Tail) :-
    (   fallback_id_(Id),
        member(Class, [mate, squeeze, approach, guard, hold, safe]),
        findall(Id-Code,
                ( member(Mv, Moves), fits(Class, Mv, WR, DR1), mv_code(Mv, Code) ),
                Found),
        Found \== []
    ->  append(Found, Tail, Pairs)
    ;   Pairs = Tail
    ).

fits(mate, mv(_, _, mate, _, _, _, _), _, _).
fits(squeeze, mv(_, rook, Out, shrinks, _, _, S2), _, _) :-
    krk:safe_outcome(Out),
    krk:rook_holds(S2).
fits(approach, mv(_, king, Out, BoxC, closer, _, _), _, _) :-
    krk:safe_outcome(Out),
    BoxC \== grows.
fits(guard, mv(_, king, Out, BoxC, KC, _, krk(_, WK2, _, _)), WR, DR1) :-
    krk:safe_outcome(Out),
    BoxC \== grows, KC \== farther,
    krk:cheb(WK2, WR, D2), D2 < DR1.
fits(hold, mv(_, _, Out, BoxC, KC, _, _), _, _) :-
    krk:safe_outcome(Out),
    BoxC \== grows, KC \== farther.
fits(safe, mv(_, _, Out, _, _, _, _), _, _) :-
    krk:safe_outcome(Out).
