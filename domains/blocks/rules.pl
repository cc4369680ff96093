:- module(blocks, []).

/** <module> Blocks World: stack every block into one tower, in order

N blocks, numbered 1..N, stand on a table. A move takes a clear block (nothing on it) onto
another clear block or onto the table (a block already on the table cannot move there). The
goal is the one tower 1, 2, ..., N with block 1 on the table and block I+1 on block I: the
order is fixed. The simulator (pyrelrl/blocks/env.py) hands Prolog the ground *state term*

    blocks(On)      On = [S1, ..., SN]: block I stands on SI, a block number or table

e.g. blocks([table, 1, table, 3]): 2 on 1, 4 on 3, 1 and 3 on the table.

The learner sees the state through the *tower*: the longest prefix 1..K of the blocks that
already stands in order on the table (its height K, 0..N). The *next* block is K+1, the one
to place; the *target* is where it goes: block K, or the table when K = 0. Every relation is
about these roles, never about N or a block's number, so a policy learned with 4 blocks
applies unchanged to 5 or 6: there are 6 r-states whatever N (and the goal's).

One kind, stack, with postconditions: r_action(Id, stack, State1, move(Block, To), State2).
This file holds knowledge only: the r-actions come from cloning the scripted expert
(pyrelrl/blocks/experts.py); see domains/blocks/README.md.
*/

:- use_module(library(apply), [exclude/3]).
:- use_module(library(lists), [append/3, member/2, nth1/3]).

% Induced and hand-written r-actions are added to these from other files.
:- dynamic r_action/4, r_action/5.
:- multifile r_action/4, r_action/5.

%!  feature(?Kind, ?Name) is nondet.
%
%   Name(+State, -Value) is det is a relation of Kind's r-state (the sorted list of the
%   Name(Value) atoms).

feature(stack, tower).
feature(stack, next).
feature(stack, target).

%!  post_feature(?Kind, ?Name) is nondet.
%
%   Name(+State1, +State2, -Value) is det relates a state and its successor: an r-action
%   induced from an expert's move requires the values that move had.

post_feature(stack, height).
post_feature(stack, onto).
post_feature(stack, cover).

%!  generalize(+Kind, +Action, -General) is det.
%
%   A stack r-action stands for every move with the same postcondition, whichever blocks
%   it names.

generalize(stack, move(_, _), move(_, _)).

%!  feature_value(?Name, ?Value) is nondet.
%
%   The values a feature can take (the r-state vocabulary of the Gymnasium view,
%   pyrelrl/envs/gym.py).

feature_value(tower, V) :- member(V, [empty, started]).
feature_value(next, V) :- member(V, [clear, covered, none]).
feature_value(target, V) :- member(V, [clear, covered]).

%!  tower(+State, -Started) is det.
%
%   started when block 1 stands on the table (the tower has at least one block), else
%   empty.

tower(S, V) :-
    tower_height(S, K),
    (   K > 0
    ->  V = started
    ;   V = empty
    ).

%!  next(+State, -Next) is det.
%
%   Whether the next block to place is clear or covered; none when the tower is complete
%   (the goal).

next(S, V) :-
    next_block(S, B),
    (   B == none
    ->  V = none
    ;   clear(S, B)
    ->  V = clear
    ;   V = covered
    ).

%!  target(+State, -Target) is det.
%
%   Whether the place of the next block (the tower's top block, or the table while the
%   tower is empty) is clear or covered. The table is always clear; a complete tower's
%   top is clear.

target(S, V) :-
    target_place(S, T),
    (   ( T == (table) ; clear(S, T) )
    ->  V = clear
    ;   V = covered
    ).

%!  height(+State1, +State2, -Change) is det.
%
%   Whether the move from State1 to State2 makes the tower higher (up), leaves its height
%   (same) or lowers it (down).

height(S1, S2, V) :-
    tower_height(S1, K1),
    tower_height(S2, K2),
    compare(O, K2, K1),
    order_name(O, V).

%!  onto(+State1, +State2, -Where) is det.
%
%   Where the moved block went: onto the table or onto another block.

onto(blocks(L1), blocks(L2), V) :-
    moved(L1, L2, To),
    (   To == (table)
    ->  V = (table)
    ;   V = block
    ).

%!  cover(+State1, +State2, -Change) is det.
%
%   Whether the move leaves fewer, the same number or more blocks above the next block or
%   above its place (those of State1, counted in both states). The next block itself counts
%   when it stands higher up on its place's stack, not once it stands on its place.

cover(S1, S2, V) :-
    next_block(S1, B),
    target_place(S1, T),
    blocks_above(S1, B, T, N1),
    blocks_above(S2, B, T, N2),
    compare(O, N2, N1),
    change_name(O, V).

%!  change_name(+Order, -Name) is det.

change_name(<, fewer).
change_name(=, same).
change_name(>, more).

%!  blocks_above(+State, +Next, +Place, -N) is det.
%
%   N blocks stand above Next or above Place, directly or not, not counting Next when it
%   stands directly on Place.

blocks_above(S, B, T, N) :-
    stack_above(S, B, AboveB),
    stack_above(S, T, AboveT),
    append(AboveB, AboveT, All),
    sort(All, Above0),
    (   S = blocks(L),
        nth1(B, L, On),
        On == T
    ->  exclude(==(B), Above0, Above)
    ;   Above = Above0
    ),
    length(Above, N).

%!  stack_above(+State, +Block, -Above) is det.
%
%   Above are the blocks standing on Block, directly or not, bottom up; [] for a clear
%   block, the table and none.

stack_above(S, X, Above) :-
    (   integer(X),
        S = blocks(L),
        nth1(Y, L, X)
    ->  Above = [Y|Rest],
        stack_above(S, Y, Rest)
    ;   Above = []
    ).

%!  order_name(+Order, -Name) is det.

order_name(<, down).
order_name(=, same).
order_name(>, up).

%!  moved(+On1, +On2, -To) is det.
%
%   To is the new support of the one block whose support differs between On1 and On2
%   (table when none does: never for a legal move).

moved([S1|L1], [S2|L2], To) :-
    (   S1 == S2
    ->  moved(L1, L2, To)
    ;   To = S2
    ).
moved([], [], (table)).

%!  transition(+Kind, +State1, ?Action, -State2) is nondet.
%
%   The legal moves of State1 with their successors, exactly as the simulator allows them:
%   a clear block onto another clear block, or onto the table when it is not on it.
%   Action may come partly bound (move(2, table) when relrl checks an expert's move).
%   table is a prefix operator of SWI-Prolog (tabling), hence (table) in this file's code.

transition(_, blocks(L), move(X, To), blocks(L2)) :-
    clear_block(blocks(L), X),
    nth1(X, L, From),
    (   From \== (table),
        To = (table)
    ;   To \== (table),
        clear_block(blocks(L), To),
        To \== X
    ),
    replace(L, X, To, L2).

%!  replace(+List, +Index, +Value, -List2) is det.
%
%   List2 is List with its Index-th element (from 1) replaced by Value.

replace([_|T], 1, V, [V|T]) :- !.
replace([H|T], I, V, [H|T2]) :-
    I1 is I - 1,
    replace(T, I1, V, T2).

%!  tower_height(+State, -K) is det.
%
%   K is the height of the tower: blocks 1..K stand in order, block 1 on the table and block
%   I+1 on block I.

tower_height(blocks(L), K) :-
    tower_from(L, (table), 1, K).

%!  tower_from(+On, +Below, +I, -K) is det.
%
%   Block I stands on Below: the tower reaches at least I; K is where it ends.

tower_from(L, Below, I, K) :-
    (   nth1(I, L, S),
        S == Below
    ->  I1 is I + 1,
        tower_from(L, I, I1, K)
    ;   K is I - 1
    ).

%!  next_block(+State, -Block) is det.
%
%   The next block to place on the tower (K+1), or none when all N are in place.

next_block(blocks(L), B) :-
    tower_height(blocks(L), K),
    length(L, N),
    (   K < N
    ->  B is K + 1
    ;   B = none
    ).

%!  target_place(+State, -Place) is det.
%
%   Where the next block goes: the tower's top block K, or table while K = 0.

target_place(S, T) :-
    tower_height(S, K),
    (   K =:= 0
    ->  T = (table)
    ;   T = K
    ).

%!  clear(+State, +Block) is semidet.
%
%   No block stands on Block.

clear(blocks(L), B) :-
    \+ memberchk(B, L).

%!  clear_block(+State, -Block) is nondet.
%
%   Block is a clear block of State, in increasing order.

clear_block(blocks(L), B) :-
    length(L, N),
    between(1, N, B),
    clear(blocks(L), B).
