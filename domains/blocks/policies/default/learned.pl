%  r-actions induced by pyrelrl for domain module blocks.
%  Consult after the domain's rules.pl; each clause is an ordinary r-action.
:- multifile blocks:r_action/4, blocks:r_action/5.
:- dynamic blocks:r_action/4, blocks:r_action/5.

% r-action 1, kind stack, from expert episode 0 frame 0
blocks:(r_action(1, stack, A, move(B, C), D):-next(A, clear), target(A, clear), tower(A, started), transition(stack, A, move(B, C), D), height(A, D, up), onto(A, D, block), cover(A, D, same)).

% r-action 2, kind stack, from expert episode 0 frame 2
blocks:(r_action(2, stack, A, move(B, C), D):-next(A, clear), target(A, clear), tower(A, started), transition(stack, A, move(B, C), D), height(A, D, down), onto(A, D, block), cover(A, D, more)).

% r-action 3, kind stack, from expert episode 1 frame 1
blocks:(r_action(3, stack, A, move(B, C), D):-next(A, clear), target(A, clear), tower(A, started), transition(stack, A, move(B, C), D), height(A, D, down), onto(A, D, table), cover(A, D, same)).

% r-action 4, kind stack, from expert episode 1 frame 2
blocks:(r_action(4, stack, A, move(B, C), D):-next(A, clear), target(A, clear), tower(A, started), transition(stack, A, move(B, C), D), height(A, D, same), onto(A, D, block), cover(A, D, more)).

% r-action 5, kind stack, from expert episode 1 frame 3
blocks:(r_action(5, stack, A, move(B, C), D):-next(A, clear), target(A, covered), tower(A, started), transition(stack, A, move(B, C), D), height(A, D, same), onto(A, D, table), cover(A, D, fewer)).

% r-action 6, kind stack, from expert episode 2 frame 0
blocks:(r_action(6, stack, A, move(B, C), D):-next(A, clear), target(A, covered), tower(A, started), transition(stack, A, move(B, C), D), height(A, D, same), onto(A, D, block), cover(A, D, more)).

% r-action 7, kind stack, from expert episode 2 frame 1
blocks:(r_action(7, stack, A, move(B, C), D):-next(A, covered), target(A, covered), tower(A, started), transition(stack, A, move(B, C), D), height(A, D, same), onto(A, D, table), cover(A, D, fewer)).

% r-action 8, kind stack, from expert episode 2 frame 4
blocks:(r_action(8, stack, A, move(B, C), D):-next(A, clear), target(A, clear), tower(A, started), transition(stack, A, move(B, C), D), height(A, D, same), onto(A, D, block), cover(A, D, same)).

% r-action 9, kind stack, from expert episode 3 frame 0
blocks:(r_action(9, stack, A, move(B, C), D):-next(A, clear), target(A, clear), tower(A, empty), transition(stack, A, move(B, C), D), height(A, D, up), onto(A, D, table), cover(A, D, same)).

% r-action 10, kind stack, from expert episode 4 frame 3
blocks:(r_action(10, stack, A, move(B, C), D):-next(A, clear), target(A, clear), tower(A, started), transition(stack, A, move(B, C), D), height(A, D, same), onto(A, D, table), cover(A, D, same)).

% r-action 11, kind stack, from expert episode 5 frame 0
blocks:(r_action(11, stack, A, move(B, C), D):-next(A, clear), target(A, covered), tower(A, started), transition(stack, A, move(B, C), D), height(A, D, same), onto(A, D, table), cover(A, D, same)).

% r-action 12, kind stack, from expert episode 5 frame 6
blocks:(r_action(12, stack, A, move(B, C), D):-next(A, covered), target(A, clear), tower(A, started), transition(stack, A, move(B, C), D), height(A, D, same), onto(A, D, table), cover(A, D, fewer)).

% r-action 13, kind stack, from expert episode 7 frame 2
blocks:(r_action(13, stack, A, move(B, C), D):-next(A, covered), target(A, clear), tower(A, started), transition(stack, A, move(B, C), D), height(A, D, down), onto(A, D, block), cover(A, D, more)).

% r-action 14, kind stack, from expert episode 7 frame 3
blocks:(r_action(14, stack, A, move(B, C), D):-next(A, clear), target(A, clear), tower(A, empty), transition(stack, A, move(B, C), D), height(A, D, same), onto(A, D, block), cover(A, D, more)).

% r-action 15, kind stack, from expert episode 7 frame 4
blocks:(r_action(15, stack, A, move(B, C), D):-next(A, covered), target(A, clear), tower(A, empty), transition(stack, A, move(B, C), D), height(A, D, same), onto(A, D, table), cover(A, D, fewer)).

% r-action 16, kind stack, from expert episode 8 frame 4
blocks:(r_action(16, stack, A, move(B, C), D):-next(A, covered), target(A, clear), tower(A, started), transition(stack, A, move(B, C), D), height(A, D, same), onto(A, D, block), cover(A, D, more)).

% r-action 17, kind stack, from expert episode 9 frame 0
blocks:(r_action(17, stack, A, move(B, C), D):-next(A, clear), target(A, clear), tower(A, empty), transition(stack, A, move(B, C), D), height(A, D, same), onto(A, D, block), cover(A, D, same)).

% r-action 18, kind stack, from expert episode 14 frame 7
blocks:(r_action(18, stack, A, move(B, C), D):-next(A, covered), target(A, clear), tower(A, started), transition(stack, A, move(B, C), D), height(A, D, down), onto(A, D, table), cover(A, D, same)).

% r-action 19, kind stack, from expert episode 16 frame 4
blocks:(r_action(19, stack, A, move(B, C), D):-next(A, clear), target(A, clear), tower(A, started), transition(stack, A, move(B, C), D), height(A, D, down), onto(A, D, block), cover(A, D, same)).

% r-action 20, kind stack, from expert episode 18 frame 1
blocks:(r_action(20, stack, A, move(B, C), D):-next(A, covered), target(A, clear), tower(A, empty), transition(stack, A, move(B, C), D), height(A, D, same), onto(A, D, block), cover(A, D, more)).
