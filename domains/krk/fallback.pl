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

%  The clause is compiled in module krk (krk:(Head :- Body)), not in the loading context:
%  one r_action clause with another body module makes SWI-Prolog report every later one as
%  krk:Body, which the signature index then no longer recognises.

krk:(r_action(900001, krk, S1, Move, S2) :-
        fallback_class(S1, Class),
        transition(krk, S1, Move, S2),
        fallback_fits(Class, S1, Move, S2)).
