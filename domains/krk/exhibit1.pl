%  The chapter's Exhibit 1 (its r-action 2, id 0 here), written as the chapter states it:
%  with the kings in opposition and the rook dividing them, move the rook so that it is not
%  threatened and the three pieces form an L-shaped pattern. Consult it after rules.pl
%  (`[r_actions] extra = ["exhibit1.pl"]`, or `pyrelrl krk exhibit1`, which counts its
%  r-state's extension and the positions where it applies).
%
%  The L: the kings stand on one line (a file or a rank, one square between them) and the
%  rook stands on the perpendicular line through the black king, so that the rook checks it
%  and the black king, facing the white king, must step back: the manoeuvre of the chapter's
%  Figure 1. rules.pl's l_pattern/2 (kings a knight's move apart) is another relation of the
%  project's r-state, which a rook move from opposition can never give.
%
%  Not part of the shipped policy: its r-states and Q-table are those of rules.pl alone.

:- multifile krk:r_action/4, krk:r_action/5.
:- dynamic krk:r_action/4, krk:r_action/5.

krk:(r_action(0, krk, S1, move(rook, From, To), S2) :-
        rook_divides(S1, yes),
        opposition(S1, yes),
        make_move(S1, move(rook, From, To), S2, krk),
        rook_threatened(S2, no),
        l_shape(S2, yes)).

%!  l_shape(+State, -YesNo) is det.
%
%   yes when the kings are in opposition and the rook stands on the black king's line across
%   theirs: on its rank when the kings share a file, on its file when they share a rank.

krk:(l_shape(krk(_, sq(KF, KR), sq(F, R), sq(BF, BR)), V) :-
        (   (   KF =:= BF, abs(KR - BR) =:= 2, R =:= BR
            ;   KR =:= BR, abs(KF - BF) =:= 2, F =:= BF
            )
        ->  V = yes
        ;   V = no
        )).

%!  exhibit1_extension(+N, -Positions) is det.
%
%   Every legal white-to-move position of the N x N board in Exhibit 1's r-state (kings in
%   opposition, rook dividing them), as p(State, Moves) with the moves r-action 0 allows
%   there ([] where it does not apply). Legal: three distinct squares, the kings apart,
%   the black king not in check.

krk:(exhibit1_extension(N, Positions) :-
        M is N - 1,
        findall(p(S, Moves),
                ( between(0, M, KF), between(0, M, KR),
                  between(0, M, BF), between(0, M, BR),
                  S0 = krk(N, sq(KF, KR), sq(0, 0), sq(BF, BR)),
                  opposition(S0, yes),
                  between(0, M, F), between(0, M, R),
                  S = krk(N, sq(KF, KR), sq(F, R), sq(BF, BR)),
                  sq(F, R) \== sq(KF, KR), sq(F, R) \== sq(BF, BR),
                  \+ in_check(S),
                  rook_divides(S, yes),
                  findall(Move, r_action(0, krk, S, Move, _), Moves)
                ),
                Positions)).
