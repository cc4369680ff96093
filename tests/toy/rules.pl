:- module(grid, []).

/** <module> A toy grid world for pyrelrl's own tests

State term: grid(X, Y, GX, GY, N): the agent at (X, Y), the goal at (GX, GY), on an N x N
board (0-based). Two kinds share the relations:

  - nav:  r-actions without postconditions, r_action(Id, nav, State, move(Dir));
  - navp: r-actions with postconditions on the successor, r_action(Id, navp, S1, A, S2).
*/

:- dynamic r_action/4, r_action/5.
:- multifile r_action/4, r_action/5.

feature(nav, goal_x).
feature(nav, goal_y).
feature(navp, goal_x).
feature(navp, goal_y).
feature(navp, wall).

post_feature(navp, progress).

%!  generalize(+Kind, +Action, -General) is det.
%   navp r-actions stand for any move with the same postconditions.
generalize(navp, move(_), move(_)).

action_value(nav, move(D)) :- direction(D).

feature_value(goal_x, V) :- member(V, [west, here, east]).
feature_value(goal_y, V) :- member(V, [south, here, north]).

direction(north).
direction(south).
direction(east).
direction(west).

%!  goal_x(+State, -Where) is det.
goal_x(grid(X, _, GX, _, _), W) :- compare(O, GX, X), side(O, west, here, east, W).

%!  goal_y(+State, -Where) is det.
goal_y(grid(_, Y, _, GY, _), W) :- compare(O, GY, Y), side(O, south, here, north, W).

side(<, Lo, _, _, Lo).
side(=, _, Mid, _, Mid).
side(>, _, _, Hi, Hi).

%!  wall(+State, -Near) is det.
%   Whether the agent stands on the border of the board.
wall(grid(X, Y, _, _, N), W) :-
    Max is N - 1,
    (   (X =:= 0 ; Y =:= 0 ; X =:= Max ; Y =:= Max)
    ->  W = yes
    ;   W = no
    ).

%!  transition(+Kind, +State1, ?Action, -State2) is nondet.
transition(_, grid(X, Y, GX, GY, N), move(D), grid(X2, Y2, GX, GY, N)) :-
    direction(D),
    step(D, X, Y, X1, Y1),
    clamp(X1, N, X2),
    clamp(Y1, N, Y2).

step(north, X, Y, X, Y1) :- Y1 is Y + 1.
step(south, X, Y, X, Y1) :- Y1 is Y - 1.
step(east, X, Y, X1, Y) :- X1 is X + 1.
step(west, X, Y, X1, Y) :- X1 is X - 1.

clamp(V, N, C) :- C is max(0, min(N - 1, V)).

%!  progress(+State1, +State2, -Progress) is det.
progress(grid(X, Y, GX, GY, _), grid(X2, Y2, _, _, _), P) :-
    D1 is abs(GX - X) + abs(GY - Y),
    D2 is abs(GX - X2) + abs(GY - Y2),
    compare(O, D2, D1),
    side(O, closer, same, farther, P).
