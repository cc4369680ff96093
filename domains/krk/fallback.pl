%  Fallback r-actions of the krk domain, consulted AFTER behavioural cloning (they would
%  cover expert moves and so stop cloning from inducing anything).
%
%  r-action 900001 gives a position whose r-state has no cloned r-action (an r-state never
%  met on the training board, or one whose cloned postconditions cannot be met here) a
%  sensible move instead of none; elsewhere it competes by its Q-value, seeded and learned
%  like every r-action's. It has no preconditions. Its instantiations are the moves
%  of the first non-empty class, in order: mates; safe rook moves that shrink the black
%  king's box and leave the rook beyond the black king's next step, guarded, or where the
%  white king can guard it after that step; safe king moves that bring the kings closer
%  without letting the box grow; safe king moves that bring the white king nearer its rook,
%  neither letting the box grow nor taking the kings apart; safe moves that do neither of
%  those two; any safe move (safe = the rook is not left hanging and black is not
%  stalemated).
%
%  r-action 900002, every safe move, is a last resort: it is offered only when no other
%  r-action is, which with avoid_revisits means when every instance of the others leads back
%  to a position of the game. On 5x5 a white king kept on its edge by the black king
%  otherwise never moved: the learned r-actions and 900001's first class there are all rook
%  moves, and the rook ran out of fresh squares. signature_test(krk, 900002, safe_signature)
%  lets relrl's index answer it from the post signatures it computes anyway (it is never
%  chosen but always applicable, and calling its clause made evaluation about 20% slower).
%
%  Both are declared fallback/1: they would cover every expert move, so they must not count
%  as covering one, and cloning after this file is consulted still induces r-actions.

:- multifile krk:r_action/4, krk:r_action/5, krk:last_resort/1, krk:fallback/1,
             krk:signature_test/3.
:- dynamic krk:r_action/4, krk:r_action/5, krk:last_resort/1, krk:fallback/1,
           krk:signature_test/3.

%  The clauses are compiled in module krk (krk:(Head :- Body)), not in the loading context:
%  one r_action clause with another body module makes SWI-Prolog report every later one as
%  krk:Body (relrl's index reads through that, but plain bodies keep listings readable).

krk:(r_action(900001, krk, S1, Move, S2) :-
        fallback_class(S1, Class),
        transition(krk, S1, Move, S2),
        fallback_fits(Class, S1, Move, S2)).

krk:(r_action(900002, krk, S1, Move, S2) :-
        transition(krk, S1, Move, S2),
        fallback_fits(safe, S1, Move, S2)).

krk:fallback(900001).
krk:fallback(900002).
krk:last_resort(900002).
krk:signature_test(krk, 900002, safe_signature).
