:- module(krk, []).

/** <module> King and rook against king: board-size independent relations and r-actions

State term (built by Python from a position, white to move):

    krk(N, sq(WKf, WKr), sq(WRf, WRr), sq(BKf, BKr))

N is the board size, files and ranks are 0-based (sq(0,0) is a1). The successor of a white
move (transition/4) has the same shape and means *black to move*.

One kind, `krk`, whose r-actions have postconditions (chapter Exhibits 1 and 3):

    r_action(Id, krk, State1, move(Piece, From, To), State2) :-
        Pre(State1)..., transition(krk, State1, move(Piece, From, To), State2), Post...

Relations never mention N except to know where the edges are, so the same r-state and
r-action vocabulary describes every board from 5x5 to 12x12. Distances and box sides are
counted in squares and capped, never as fractions of the board; wk_behind is relative (on
which side of the black king the white king stands, measured along the box's axes), so it
needs no cap at all.
*/

:- use_module(library(lists), [member/2, nth0/3]).
:- use_module(library(apply), [maplist/4]).

:- dynamic r_action/4, r_action/5.
:- multifile r_action/4, r_action/5.

% --- declarations for relrl ----------------------------------------------------------------

%!  feature(?Kind, ?Name) is nondet.
%   The relations of the r-state (each Name(+State, -Value) is det).
feature(krk, opposition).
feature(krk, rook_divides).
feature(krk, rook_threatened).
feature(krk, rook_protected).
feature(krk, l_pattern).
feature(krk, bk_edge).
feature(krk, box).
feature(krk, king_dist).
feature(krk, wk_box).
feature(krk, wk_behind).

%!  post_feature(?Kind, ?Name) is nondet.
%   Relations between a state and its successor (Name(+S1, +S2, -Value) is det).
post_feature(krk, outcome).
post_feature(krk, box_change).
post_feature(krk, kings_change).
post_feature(krk, box_after).
post_feature(krk, bk_mobility).
post_feature(krk, opposition_after).
post_feature(krk, rook_divides_after).
post_feature(krk, l_pattern_after).
post_feature(krk, rook_protected_after).
post_feature(krk, bk_edge_after).
post_feature(krk, wk_box_after).
post_feature(krk, wk_behind_after).

%!  generalize(+Kind, +Action, -General) is det.
%   An induced r-action stands for every move of the same piece that satisfies its
%   postconditions.
generalize(krk, move(P, _, _), move(P, _, _)).

%!  action_value(?Kind, ?Action) is nondet.
%   Generalized actions (for relrl:all_r_actions/3).
action_value(krk, move(king, _, _)).
action_value(krk, move(rook, _, _)).

%!  feature_value(?Name, ?Value) is nondet.
%   The possible values of each pre-feature.
feature_value(opposition, V) :- yes_no(V).
feature_value(rook_divides, V) :- yes_no(V).
feature_value(rook_threatened, V) :- yes_no(V).
feature_value(rook_protected, V) :- yes_no(V).
feature_value(l_pattern, V) :- yes_no(V).
feature_value(bk_edge, V) :- member(V, [corner, edge, near, mid, centre]).
feature_value(box, V) :- box_value(V).
feature_value(king_dist, V) :- member(V, [d2, d3, d4, far]).
feature_value(wk_box, V) :- member(V, [inside, line, outside]).
feature_value(wk_behind, V) :- member(V, [none, one, both, open]).

yes_no(yes).
yes_no(no).

box_value(open).
box_value(box(A, B)) :- member(A, [1, 2, 3, 4]), member(B, [1, 2, 3, 4, 5]), A =< B.

% --- geometry ------------------------------------------------------------------------------

%!  king_step(?DF, ?DR) is nondet.
%   The eight king steps.
king_step(1, 0). king_step(1, 1). king_step(0, 1). king_step(-1, 1).
king_step(-1, 0). king_step(-1, -1). king_step(0, -1). king_step(1, -1).

%!  rook_dir(?DF, ?DR) is nondet.
%   The four rook directions.
rook_dir(1, 0). rook_dir(0, 1). rook_dir(-1, 0). rook_dir(0, -1).

%!  on_board(+N, +Square) is semidet.
on_board(N, sq(F, R)) :- F >= 0, F < N, R >= 0, R < N.

%!  cheb(+A, +B, -D) is det.
%   King (Chebyshev) distance between two squares.
cheb(sq(F1, R1), sq(F2, R2), D) :- D is max(abs(F1 - F2), abs(R1 - R2)).

%!  near(+A, +B) is semidet.
%   A and B are the same square or neighbours.
near(A, B) :- cheb(A, B, D), D =< 1.

%!  between_sq(+A, +B, +C) is semidet.
%   C lies strictly between A and B on their common file or rank.
between_sq(sq(F, R1), sq(F, R2), sq(F, R)) :- !, R > min(R1, R2), R < max(R1, R2).
between_sq(sq(F1, R), sq(F2, R), sq(F, R)) :- F > min(F1, F2), F < max(F1, F2).

%!  rook_attacks(+Rook, +Target, +Blocker) is semidet.
%   A rook on Rook attacks Target along a file or rank that Blocker does not block.
rook_attacks(sq(F, R1), sq(F, R2), B) :- !, R1 =\= R2, \+ between_sq(sq(F, R1), sq(F, R2), B).
rook_attacks(sq(F1, R), sq(F2, R), B) :- F1 =\= F2, \+ between_sq(sq(F1, R), sq(F2, R), B).

%!  edge_dist(+N, +Square, -D) is det.
%   Distance from Square to the nearest edge of the N x N board.
edge_dist(N, sq(F, R), D) :- D is min(min(F, R), min(N - 1 - F, N - 1 - R)).

%!  bk_moves(+State, -Targets) is det.
%   Legal black king moves in State read as black to move (a capture of an unprotected
%   rook included).
bk_moves(krk(N, WK, WR, BK), Ts) :-
    BK = sq(F, R),
    findall(T,
            ( king_step(DF, DR), F1 is F + DF, R1 is R + DR, T = sq(F1, R1),
              on_board(N, T), \+ near(T, WK),
              ( T == WR -> true ; \+ rook_attacks(WR, T, WK) ) ),
            Ts).

%!  in_check(+State) is semidet.
%   The black king is attacked by the rook.
in_check(krk(_, WK, WR, BK)) :- rook_attacks(WR, BK, WK).

%!  hanging(+State) is semidet.
%   The black king could take the rook: adjacent to it and the white king does not guard it.
hanging(krk(_, WK, WR, BK)) :- cheb(BK, WR, 1), \+ cheb(WK, WR, 1).

% --- relations of the r-state ----------------------------------------------------------

%!  opposition(+State, -YesNo) is det.
%   The kings stand on one file or rank with exactly one square between them.
opposition(krk(_, sq(F1, R1), _, sq(F2, R2)), V) :-
    (   ( F1 =:= F2, abs(R1 - R2) =:= 2 ; R1 =:= R2, abs(F1 - F2) =:= 2 )
    ->  V = yes
    ;   V = no
    ).

%!  rook_divides(+State, -YesNo) is det.
%   The rook's file lies strictly between the kings' files, or its rank between their ranks.
rook_divides(krk(_, sq(KF, KR), sq(F, R), sq(BF, BR)), V) :-
    (   ( F > min(KF, BF), F < max(KF, BF) ; R > min(KR, BR), R < max(KR, BR) )
    ->  V = yes
    ;   V = no
    ).

%!  rook_threatened(+State, -YesNo) is det.
%   The black king is next to the rook and the white king does not protect it.
rook_threatened(S, V) :- ( hanging(S) -> V = yes ; V = no ).

%!  rook_protected(+State, -YesNo) is det.
%   The white king stands next to its rook.
rook_protected(krk(_, WK, WR, _), V) :- ( cheb(WK, WR, 1) -> V = yes ; V = no ).

%!  l_pattern(+State, -YesNo) is det.
%   The kings a knight's move apart and the rook on the line that separates them. A relation
%   of this project's r-state, not the chapter's L of Exhibit 1 (exhibit1.pl's l_shape/2,
%   the kings in opposition and the rook on the black king's line across theirs).
l_pattern(krk(_, sq(KF, KR), sq(F, R), sq(BF, BR)), V) :-
    DF is abs(KF - BF), DR is abs(KR - BR),
    (   (   DF =:= 1, DR =:= 2, R > min(KR, BR), R < max(KR, BR)
        ;   DF =:= 2, DR =:= 1, F > min(KF, BF), F < max(KF, BF)
        )
    ->  V = yes
    ;   V = no
    ).

%!  bk_edge(+State, -Where) is det.
%   corner, edge (first rank or file), near (second), mid (third) or centre (farther in:
%   only the four middle squares of 8x8, most of a 12x12 board).
bk_edge(krk(N, _, _, BK), V) :-
    edge_dist(N, BK, D),
    BK = sq(F, R),
    M is N - 1,
    (   ( F =:= 0 ; F =:= M ), ( R =:= 0 ; R =:= M )
    ->  V = corner
    ;   D =:= 0
    ->  V = edge
    ;   D =:= 1
    ->  V = near
    ;   D =:= 2
    ->  V = mid
    ;   V = centre
    ).

%!  box_sides(+State, -Cols, -Rows) is det.
%   Files and ranks the rook fences the black king into (the board side when the king
%   stands on the rook's file or rank).
box_sides(krk(N, _, sq(F, R), sq(BF, BR)), C, Rw) :-
    (   BF < F -> C = F ; BF > F -> C is N - 1 - F ; C = N ),
    (   BR < R -> Rw = R ; BR > R -> Rw is N - 1 - R ; Rw = N ).

%!  box_area(+State, -Area) is det.
%   Squares of the black king's box (N*N when it is not fenced in at all).
box_area(S, A) :-
    S = krk(N, _, sq(F, R), sq(BF, BR)),
    (   ( BF =:= F ; BR =:= R )
    ->  A is N * N
    ;   box_sides(S, C, Rw), A is C * Rw
    ).

%!  box(+State, -Box) is det.
%   open when the black king shares a line with the rook, else box(Short, Long) with the
%   box's shorter side capped at 4 and the longer at 5 squares.
box(S, V) :-
    S = krk(_, _, sq(F, R), sq(BF, BR)),
    (   ( BF =:= F ; BR =:= R )
    ->  V = open
    ;   box_sides(S, C, Rw),
        A0 is min(min(C, Rw), 4), B0 is min(max(C, Rw), 5),
        V = box(A0, B0)
    ).

%!  king_dist(+State, -Dist) is det.
%   King distance between the kings: d2, d3, d4 or far.
king_dist(krk(_, WK, _, BK), V) :-
    cheb(WK, BK, D),
    (   D =< 2 -> V = d2 ; D =:= 3 -> V = d3 ; D =:= 4 -> V = d4 ; V = far ).

%!  wk_box(+State, -Where) is det.
%   Where the white king stands relative to the rook's lines: on the black king's side of
%   both (inside the box), on the rook's file or rank (line), or outside.
wk_box(krk(_, sq(KF, KR), sq(F, R), sq(BF, BR)), V) :-
    (   ( KF =:= F ; KR =:= R )
    ->  V = line
    ;   same_side(KF, BF, F), same_side(KR, BR, R)
    ->  V = inside
    ;   V = outside
    ).

same_side(A, B, X) :- ( A < X, B < X ; A > X, B > X ), !.
same_side(_, B, X) :- B =:= X.

%!  wk_behind(+State, -Where) is det.
%   On how many of the box's two axes the white king stands beyond the black king, on the
%   side of the board edge the rook's lines push it towards: none, one or both; open when
%   the black king shares a file or rank with the rook. A white king "behind" the black king
%   pushes it back towards the rook instead of towards the edge. Relative, so it means the
%   same on every board size (unlike the capped box sides).
wk_behind(krk(_, sq(KF, KR), sq(F, R), sq(BF, BR)), V) :-
    (   ( BF =:= F ; BR =:= R )
    ->  V = open
    ;   SF is sign(BF - F), SR is sign(BR - R),
        ( (KF - BF) * SF > 0 -> A = 1 ; A = 0 ),
        ( (KR - BR) * SR > 0 -> B = 1 ; B = 0 ),
        C is A + B,
        nth0(C, [none, one, both], V)
    ).

% --- postconditions ------------------------------------------------------------------------

%!  outcome(+S1, +S2, -What) is det.
%   What the move does: mate, stalemate, hanging (black can take the rook), check or quiet.
outcome(_, S2, V) :-
    bk_moves(S2, Ms),
    (   in_check(S2)
    ->  ( Ms == [] -> V = mate ; hanging(S2) -> V = hanging ; V = check )
    ;   Ms == []
    ->  V = stalemate
    ;   hanging(S2)
    ->  V = hanging
    ;   V = quiet
    ).

%!  box_change(+S1, +S2, -Change) is det.
%   Whether the black king's box shrinks, stays or grows (by area in squares).
box_change(S1, S2, V) :-
    box_area(S1, A1), box_area(S2, A2),
    compare(O, A2, A1), order_word(O, shrinks, same, grows, V).

%!  kings_change(+S1, +S2, -Change) is det.
%   Whether the kings get closer, stay or get farther apart.
kings_change(krk(_, WK1, _, BK), krk(_, WK2, _, _), V) :-
    cheb(WK1, BK, D1), cheb(WK2, BK, D2),
    compare(O, D2, D1), order_word(O, closer, same, farther, V).

order_word(<, Lo, _, _, Lo).
order_word(=, _, Mid, _, Mid).
order_word(>, _, _, Hi, Hi).

%!  box_after(+S1, +S2, -Box) is det.
%   box/2 after the move.
box_after(_, S2, V) :- box(S2, V).

%!  bk_mobility(+S1, +S2, -Moves) is det.
%   How many moves the black king has after the move: m0, m1, m2 or many (3 or more).
bk_mobility(_, S2, V) :-
    bk_moves(S2, Ms), length(Ms, L),
    (   L =:= 0 -> V = m0 ; L =:= 1 -> V = m1 ; L =:= 2 -> V = m2 ; V = many ).

%!  opposition_after(+S1, +S2, -YesNo) is det.
opposition_after(_, S2, V) :- opposition(S2, V).

%!  rook_divides_after(+S1, +S2, -YesNo) is det.
rook_divides_after(_, S2, V) :- rook_divides(S2, V).

%!  l_pattern_after(+S1, +S2, -YesNo) is det.
l_pattern_after(_, S2, V) :- l_pattern(S2, V).

%!  rook_protected_after(+S1, +S2, -YesNo) is det.
rook_protected_after(_, S2, V) :- rook_protected(S2, V).

%!  bk_edge_after(+S1, +S2, -Where) is det.
bk_edge_after(_, S2, V) :- bk_edge(S2, V).

%!  wk_box_after(+S1, +S2, -Where) is det.
wk_box_after(_, S2, V) :- wk_box(S2, V).

%!  wk_behind_after(+S1, +S2, -Where) is det.
wk_behind_after(_, S2, V) :- wk_behind(S2, V).

% --- moves -----------------------------------------------------------------------------

%!  transition(+Kind, +State1, ?Move, -State2) is nondet.
%   The legal white moves move(Piece, From, To) in State1 (white to move) with the position
%   after each (black to move). The rook slides until a king stops it and never captures.
transition(krk, krk(N, WK, WR, BK), move(king, WK, T), krk(N, T, WR, BK)) :-
    WK = sq(F, R),
    king_step(DF, DR), F1 is F + DF, R1 is R + DR, T = sq(F1, R1),
    on_board(N, T), T \== WR, \+ near(T, BK).
transition(krk, krk(N, WK, WR, BK), move(rook, WR, T), krk(N, WK, T, BK)) :-
    rook_dir(DF, DR),
    WR = sq(F, R),
    slide(N, F, R, DF, DR, WK, BK, T).

slide(N, F, R, DF, DR, WK, BK, T) :-
    F1 is F + DF, R1 is R + DR, T1 = sq(F1, R1),
    on_board(N, T1), T1 \== WK, T1 \== BK,
    (   T = T1
    ;   slide(N, F1, R1, DF, DR, WK, BK, T)
    ).

%!  make_move(+State1, ?Move, -State2, -Kind) is nondet.
%   The chapter's make_move/6 in this representation: transition/4 with Kind last.
make_move(S1, M, S2, krk) :- transition(krk, S1, M, S2).

% --- Exhibit 1 ----------------------------------------------------------------------

%   The chapter's r-action 2 (Exhibit 1) is in exhibit1.pl, with the L of its Figure 1
%   (l_shape/2). It is not loaded with these rules: the shipped policy never offered it.

% --- the fallback's move classes (used by fallback.pl) --------------------------------

%!  fallback_class(+State, -Class) is det.
%   The first class (mate, squeeze, approach, guard, hold, safe) that some legal move of
%   State fits.
fallback_class(S1, Class) :-
    member(Class, [mate, squeeze, approach, guard, hold, safe]),
    once(( transition(krk, S1, M, S2), fallback_fits(Class, S1, M, S2) )),
    !.
fallback_class(_, none).

%!  fallback_fits(+Class, +S1, +Move, +S2) is semidet.
%   Move (from S1 to S2) belongs to Class.
fallback_fits(mate, S1, _, S2) :- outcome(S1, S2, mate).
fallback_fits(squeeze, S1, move(rook, _, _), S2) :-
    safe_after(S1, S2), box_change(S1, S2, shrinks), rook_holds(S2).
fallback_fits(approach, S1, move(king, _, _), S2) :-
    safe_after(S1, S2), kings_change(S1, S2, closer), box_change(S1, S2, C), C \== grows.
% guard: when the rook cannot squeeze safely and the kings cannot come closer (two apart,
% say), bring the white king nearer the rook, so that it guards the next squeeze, without
% giving anything back. Before it, hold played any such move, and the kings could circle
% each other in the middle of a large box: in 500 10x10 games of training seed 5 the
% fallback's moves in one such r-state wasted 527 moves, and 94.0% were mated (96.6% with
% guard and the same Q-table; `pyrelrl krk waste` found it).
fallback_fits(guard, S1, move(king, _, _), S2) :-
    safe_after(S1, S2),
    box_change(S1, S2, C), C \== grows,
    kings_change(S1, S2, K), K \== farther,
    S1 = krk(_, WK1, WR, _), S2 = krk(_, WK2, _, _),
    cheb(WK1, WR, D1), cheb(WK2, WR, D2), D2 < D1.
% hold: give nothing back when neither squeezing nor approaching is possible (the kings two
% apart, say). Without it the last class was any safe move, and a precondition-free policy
% of these classes mated in 1% of 12x12 games instead of 38%.
fallback_fits(hold, S1, _, S2) :-
    safe_after(S1, S2),
    box_change(S1, S2, C), C \== grows,
    kings_change(S1, S2, K), K \== farther.
fallback_fits(safe, S1, _, S2) :- safe_after(S1, S2).

%!  safe_after(+S1, +S2) is semidet.
%   The move from S1 to S2 neither leaves the rook hanging nor stalemates black.
safe_after(S1, S2) :- outcome(S1, S2, O), safe_outcome(O).

%!  safe_outcome(+Outcome) is semidet.
%   An outcome/3 value that keeps the win: not hanging, not stalemate.
safe_outcome(O) :- O \== hanging, O \== stalemate.

%!  rook_holds(+State) is semidet.
%   The black king (to move) cannot attack the rook with its next step, the white king
%   guards the rook, or it can guard it after any such step. A squeeze that the black king
%   can answer by attacking the rook makes it run and gives the box back: with squeezes like
%   that, the precondition-free fallback alone mated in 38% of 12x12 games; with the first
%   two tests, 70% (in an older fallback). The third admits squeezes that end two squares
%   from the black king with the white king at hand, often the optimal move (Kb3 Rc4 / ke6:
%   Rd4 and Rc5, and Ke5 is met by Kc3), which the first two refused. With it the fallback
%   alone mates 63.6% of 12x12 games instead of 55.4%, and ten training seeds 91.2% on
%   average instead of 87.8%.
rook_holds(S) :-
    S = krk(_, _, WR, BK),
    (   cheb(BK, WR, D), D >= 3
    ->  true
    ;   rook_protected(S, yes)
    ->  true
    ;   rook_guardable(S)
    ).

%!  rook_guardable(+State) is semidet.
%   Every black king step next to the (unguarded) rook leaves the white king a legal move
%   next to the rook.
rook_guardable(S) :-
    S = krk(N, WK, WR, _),
    bk_moves(S, Ts),
    forall(( member(T, Ts), T \== WR, cheb(T, WR, 1) ),
           ( transition(krk, krk(N, WK, WR, T), move(king, _, G), _), cheb(G, WR, 1) )).

% --- the post signature, for relrl's index ------------------------------------------------

%!  post_signature(+Kind, +S1, +S2, -Values) is det.
%   The values of every post_feature/2 in declaration order (relrl's optional hook),
%   computing the black king's replies once for outcome/3 and bk_mobility/3 instead of once
%   each (the test suite checks it against the separate predicates).
post_signature(krk, S1, S2, [Out, BoxC, KC, BoxA, Mob, Opp, Div, L, Prot, Edge, WkB, Behind]) :-
    bk_moves(S2, Ms), length(Ms, NM),
    (   in_check(S2)
    ->  ( NM =:= 0 -> Out = mate ; hanging(S2) -> Out = hanging ; Out = check )
    ;   NM =:= 0
    ->  Out = stalemate
    ;   hanging(S2)
    ->  Out = hanging
    ;   Out = quiet
    ),
    box_change(S1, S2, BoxC),
    kings_change(S1, S2, KC),
    box(S2, BoxA),
    (   NM =:= 0 -> Mob = m0 ; NM =:= 1 -> Mob = m1 ; NM =:= 2 -> Mob = m2 ; Mob = many ),
    opposition(S2, Opp),
    rook_divides(S2, Div),
    l_pattern(S2, L),
    rook_protected(S2, Prot),
    bk_edge(S2, Edge),
    wk_box(S2, WkB),
    wk_behind(S2, Behind).

%!  safe_signature(+Values) is semidet.
%   The post signature of a safe move (the outcome comes first): fallback.pl's
%   signature_test(krk, 900002, safe_signature) lets relrl answer "every safe move" from the
%   signatures it computes anyway instead of calling that r-action's clause.
safe_signature([Out|_]) :- safe_outcome(Out).

%!  move_signature(+State, +Move, -Post) is semidet.
%   The postcondition values of Move in State as Name(Value) atoms, in post_feature/2 order
%   (for inspection).
move_signature(S, M, Post) :-
    transition(krk, S, M, S2), !,
    post_signature(krk, S, S2, Vs),
    findall(F, post_feature(krk, F), PFs),
    maplist(feature_atom, PFs, Vs, Post).

feature_atom(F, V, Atom) :- Atom =.. [F, V].
