:- module(grid, []).

/** <module> The grid world: the template of a pyrelrl domain's knowledge

The agent walks on an N x N board (cells 0..N-1 on both axes) towards a goal cell. The
simulator (gridworld.py) hands Prolog the ground *state term*

    grid(X, Y, GX, GY, N)      the agent at (X, Y), the goal at (GX, GY)

and this module says what the learner sees of it. Two *kinds* (learning problems) share the
relations, one per form of r-action:

  - nav:  r-actions without postconditions, r_action(Id, nav, State, move(Dir));
  - navp: r-actions with postconditions on the successor state,
          r_action(Id, navp, State1, move(Dir), State2).

This file holds knowledge only: no r-action is written here, so what cloning induces is what
you see (hand-written ones are in fallback.pl). docs/new-domain.md walks through it.
*/

% Induced and hand-written r-actions are added to these from other files.
:- dynamic r_action/4, r_action/5.
:- multifile r_action/4, r_action/5.

%!  feature(?Kind, ?Name) is nondet.
%
%   Name(+State, -Value) is det is a relation of Kind's r-state. The r-state is the sorted
%   list of the Name(Value) atoms, so nav has 3 x 3 = 9 r-states on every board size.

feature(nav, goal_x).
feature(nav, goal_y).
feature(navp, goal_x).
feature(navp, goal_y).
feature(navp, wall).

%!  post_feature(?Kind, ?Name) is nondet.
%
%   Name(+State1, +State2, -Value) is det is a relation between a state and its successor:
%   an r-action of Kind induced from an expert's move requires the value that move had.

post_feature(navp, progress).

%!  generalize(+Kind, +Action, -General) is det.
%
%   The action an induced r-action of Kind names. A navp r-action stands for every move
%   with the same postcondition; a nav one (no clause: the default) for the expert's move.

generalize(navp, move(_), move(_)).

%!  action_value(?Kind, ?Action) is nondet.
%
%   The actions of Kind, for r_actions.source = "all" (every feature value x action).

action_value(nav, move(D)) :- direction(D).

%!  feature_value(?Name, ?Value) is nondet.
%
%   The values a feature can take, for r_actions.source = "all".

feature_value(goal_x, V) :- member(V, [west, here, east]).
feature_value(goal_y, V) :- member(V, [south, here, north]).

%!  direction(?Direction) is nondet.

direction(north).
direction(south).
direction(east).
direction(west).

%!  goal_x(+State, -Where) is det.
%
%   Where the goal is along x: west, here (same column) or east. The values are direction
%   names on purpose: fallback.pl moves towards them.

goal_x(grid(X, _, GX, _, _), W) :- compare(O, GX, X), side(O, west, here, east, W).

%!  goal_y(+State, -Where) is det.
%
%   Where the goal is along y: south, here (same row) or north.

goal_y(grid(_, Y, _, GY, _), W) :- compare(O, GY, Y), side(O, south, here, north, W).

%!  side(+Order, +Lower, +Equal, +Greater, -Name) is det.

side(<, Lo, _, _, Lo).
side(=, _, Mid, _, Mid).
side(>, _, _, Hi, Hi).

%!  wall(+State, -Near) is det.
%
%   yes when the agent stands on the border of the board, else no.

wall(grid(X, Y, _, _, N), W) :-
    Max is N - 1,
    (   (X =:= 0 ; Y =:= 0 ; X =:= Max ; Y =:= Max)
    ->  W = yes
    ;   W = no
    ).

%!  transition(+Kind, +State1, ?Action, -State2) is nondet.
%
%   The legal moves of State1 with their successors, the same for every kind: a move into
%   the border leaves the agent where it is, as in the simulator.

transition(_, grid(X, Y, GX, GY, N), move(D), grid(X2, Y2, GX, GY, N)) :-
    direction(D),
    step(D, X, Y, X1, Y1),
    clamp(X1, N, X2),
    clamp(Y1, N, Y2).

%!  step(+Direction, +X, +Y, -X1, -Y1) is det.

step(north, X, Y, X, Y1) :- Y1 is Y + 1.
step(south, X, Y, X, Y1) :- Y1 is Y - 1.
step(east, X, Y, X1, Y) :- X1 is X + 1.
step(west, X, Y, X1, Y) :- X1 is X - 1.

%!  clamp(+V, +N, -C) is det.

clamp(V, N, C) :- C is max(0, min(N - 1, V)).

%!  progress(+State1, +State2, -Progress) is det.
%
%   Whether the move from State1 to State2 brings the agent closer to the goal, keeps the
%   same distance (a move into the border) or takes it farther (Manhattan distance).

progress(grid(X, Y, GX, GY, _), grid(X2, Y2, _, _, _), P) :-
    D1 is abs(GX - X) + abs(GY - Y),
    D2 is abs(GX - X2) + abs(GY - Y2),
    compare(O, D2, D1),
    side(O, closer, same, farther, P).
