%  The estimated r-MDP of domain module blocks (stack: 6 r-states, 20 pairs, 569 steps), counted by pyrelrl from:
%    20 demonstration episodes: scripted expert, noise 0.3, seed 100
%    100 greedy episodes of the policy (evaluation seed 0), in its training environment (config.toml)
%  r_transition(Kind, RState, Id, NextRState, Count), r_reward(Kind, RState, Id, Sum,
%  Count), r_offered(Kind, RState, Ids); [terminal(Outcome)] is how an episode ended.
%  After load.pl: relrl:r_transition_probability(Module, Kind, RState, Id, Next, P),
%  relrl:explain(Module, Kind, State, Why).
:- dynamic blocks:r_transition/5, blocks:r_reward/5, blocks:r_offered/3.
:- multifile blocks:r_transition/5, blocks:r_reward/5, blocks:r_offered/3.

blocks:r_offered(stack, [next(clear), target(clear), tower(empty)], [9, 14, 17]).
blocks:r_reward(stack, [next(clear), target(clear), tower(empty)], 9, -56.0, 56).
blocks:r_transition(stack, [next(clear), target(clear), tower(empty)], 9, [next(clear), target(clear), tower(started)], 49).
blocks:r_transition(stack, [next(clear), target(clear), tower(empty)], 9, [next(covered), target(clear), tower(started)], 7).
blocks:r_reward(stack, [next(clear), target(clear), tower(empty)], 14, -4.0, 4).
blocks:r_transition(stack, [next(clear), target(clear), tower(empty)], 14, [next(covered), target(clear), tower(empty)], 4).
blocks:r_reward(stack, [next(clear), target(clear), tower(empty)], 17, -3.0, 3).
blocks:r_transition(stack, [next(clear), target(clear), tower(empty)], 17, [next(clear), target(clear), tower(empty)], 3).
blocks:r_offered(stack, [next(clear), target(clear), tower(started)], [1, 2, 3, 4, 8, 10, 19]).
blocks:r_reward(stack, [next(clear), target(clear), tower(started)], 1, 959.0, 361).
blocks:r_transition(stack, [next(clear), target(clear), tower(started)], 1, [next(clear), target(clear), tower(started)], 231).
blocks:r_transition(stack, [next(clear), target(clear), tower(started)], 1, [next(covered), target(clear), tower(started)], 10).
blocks:r_transition(stack, [next(clear), target(clear), tower(started)], 1, [terminal(goal)], 100).
blocks:r_transition(stack, [next(clear), target(clear), tower(started)], 1, [terminal(trace_end)], 20).
blocks:r_reward(stack, [next(clear), target(clear), tower(started)], 2, -7.0, 7).
blocks:r_transition(stack, [next(clear), target(clear), tower(started)], 2, [next(clear), target(clear), tower(empty)], 2).
blocks:r_transition(stack, [next(clear), target(clear), tower(started)], 2, [next(clear), target(clear), tower(started)], 5).
blocks:r_reward(stack, [next(clear), target(clear), tower(started)], 3, -7.0, 7).
blocks:r_transition(stack, [next(clear), target(clear), tower(started)], 3, [next(clear), target(clear), tower(started)], 7).
blocks:r_reward(stack, [next(clear), target(clear), tower(started)], 4, -6.0, 6).
blocks:r_transition(stack, [next(clear), target(clear), tower(started)], 4, [next(clear), target(covered), tower(started)], 2).
blocks:r_transition(stack, [next(clear), target(clear), tower(started)], 4, [next(covered), target(clear), tower(started)], 4).
blocks:r_reward(stack, [next(clear), target(clear), tower(started)], 8, -5.0, 5).
blocks:r_transition(stack, [next(clear), target(clear), tower(started)], 8, [next(clear), target(clear), tower(started)], 5).
blocks:r_reward(stack, [next(clear), target(clear), tower(started)], 10, -3.0, 3).
blocks:r_transition(stack, [next(clear), target(clear), tower(started)], 10, [next(clear), target(clear), tower(started)], 3).
blocks:r_reward(stack, [next(clear), target(clear), tower(started)], 19, -1.0, 1).
blocks:r_transition(stack, [next(clear), target(clear), tower(started)], 19, [next(clear), target(clear), tower(empty)], 1).
blocks:r_offered(stack, [next(clear), target(covered), tower(started)], [5, 6, 11]).
blocks:r_reward(stack, [next(clear), target(covered), tower(started)], 5, -41.0, 41).
blocks:r_transition(stack, [next(clear), target(covered), tower(started)], 5, [next(clear), target(clear), tower(started)], 27).
blocks:r_transition(stack, [next(clear), target(covered), tower(started)], 5, [next(clear), target(covered), tower(started)], 14).
blocks:r_reward(stack, [next(clear), target(covered), tower(started)], 6, -3.0, 3).
blocks:r_transition(stack, [next(clear), target(covered), tower(started)], 6, [next(clear), target(covered), tower(started)], 1).
blocks:r_transition(stack, [next(clear), target(covered), tower(started)], 6, [next(covered), target(covered), tower(started)], 2).
blocks:r_reward(stack, [next(clear), target(covered), tower(started)], 11, -1.0, 1).
blocks:r_transition(stack, [next(clear), target(covered), tower(started)], 11, [next(clear), target(covered), tower(started)], 1).
blocks:r_offered(stack, [next(covered), target(clear), tower(empty)], [15, 20]).
blocks:r_reward(stack, [next(covered), target(clear), tower(empty)], 15, -23.0, 23).
blocks:r_transition(stack, [next(covered), target(clear), tower(empty)], 15, [next(clear), target(clear), tower(empty)], 19).
blocks:r_transition(stack, [next(covered), target(clear), tower(empty)], 15, [next(covered), target(clear), tower(empty)], 4).
blocks:r_reward(stack, [next(covered), target(clear), tower(empty)], 20, -1.0, 1).
blocks:r_transition(stack, [next(covered), target(clear), tower(empty)], 20, [next(covered), target(clear), tower(empty)], 1).
blocks:r_offered(stack, [next(covered), target(clear), tower(started)], [12, 13, 16, 18]).
blocks:r_reward(stack, [next(covered), target(clear), tower(started)], 12, -35.0, 35).
blocks:r_transition(stack, [next(covered), target(clear), tower(started)], 12, [next(clear), target(clear), tower(started)], 30).
blocks:r_transition(stack, [next(covered), target(clear), tower(started)], 12, [next(covered), target(clear), tower(started)], 5).
blocks:r_reward(stack, [next(covered), target(clear), tower(started)], 13, -2.0, 2).
blocks:r_transition(stack, [next(covered), target(clear), tower(started)], 13, [next(clear), target(clear), tower(empty)], 1).
blocks:r_transition(stack, [next(covered), target(clear), tower(started)], 13, [next(clear), target(clear), tower(started)], 1).
blocks:r_reward(stack, [next(covered), target(clear), tower(started)], 16, -1.0, 1).
blocks:r_transition(stack, [next(covered), target(clear), tower(started)], 16, [next(covered), target(clear), tower(started)], 1).
blocks:r_reward(stack, [next(covered), target(clear), tower(started)], 18, -1.0, 1).
blocks:r_transition(stack, [next(covered), target(clear), tower(started)], 18, [next(clear), target(clear), tower(started)], 1).
blocks:r_offered(stack, [next(covered), target(covered), tower(started)], [7]).
blocks:r_reward(stack, [next(covered), target(covered), tower(started)], 7, -8.0, 8).
blocks:r_transition(stack, [next(covered), target(covered), tower(started)], 7, [next(clear), target(covered), tower(started)], 8).
