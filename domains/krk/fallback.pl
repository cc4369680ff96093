%  Fallback r-action of the krk domain, consulted AFTER behavioural cloning (it would cover
%  expert moves and so stop cloning from inducing anything). It gives a position whose
%  r-state has no cloned r-action (an r-state never met on the training board, or one whose
%  cloned postconditions cannot be met here) a sensible move instead of none.
%
%  r-action 900001 has no preconditions. Its instantiations are the moves of the first
%  non-empty class, in order: mates; safe rook moves that shrink the black king's box; safe
%  king moves that bring the kings closer without letting the box grow; any safe move
%  (safe = the rook is not left hanging and black is not stalemated).

:- multifile krk:r_action/4, krk:r_action/5.
:- dynamic krk:r_action/4, krk:r_action/5.

krk:r_action(900001, krk, S1, Move, S2) :-
    krk:fallback_class(S1, Class),
    krk:transition(krk, S1, Move, S2),
    krk:fallback_fits(Class, S1, Move, S2).
