%  The estimated r-MDP of domain module flight (al_x: 130 r-states, 343 pairs, 41521 steps, el_x: 56 r-states, 191 pairs, 41521 steps), counted by pyrelrl from:
%    5 demonstration episodes: traces/00_pid.jsonl, traces/01_pid-noisy.jsonl, traces/02_pid-laggy.jsonl, traces/03_novice.jsonl, traces/04_pid.jsonl
%    100 greedy episodes of the policy (evaluation seed 0), in its training environment (config.toml)
%  r_transition(Kind, RState, Id, NextRState, Count), r_reward(Kind, RState, Id, Sum,
%  Count), r_offered(Kind, RState, Ids); [terminal(Outcome)] is how an episode ended.
%  After load.pl: relrl:r_transition_probability(Module, Kind, RState, Id, Next, P),
%  relrl:explain(Module, Kind, State, Why).
:- dynamic flight:r_transition/5, flight:r_reward/5, flight:r_offered/3.
:- multifile flight:r_transition/5, flight:r_reward/5, flight:r_offered/3.

flight:r_offered(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(dec)], [200]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(dec)], 200, -1.5, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(dec)], 200, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], [21, 311]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 21, 175.85755799204998, 9).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 21, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 21, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 21, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 4).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 311, 19.5, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 311, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], [182]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 182, 37.67667294580464, 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 182, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 182, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 182, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], [181, 199]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 181, -1.3565712390361038, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 181, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 199, -1.5, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 199, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], [58, 310]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 58, 30.183056280379596, 8).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 58, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 58, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 58, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 310, -2.8309109155850676, 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 310, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 310, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], [20, 304, 309]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 20, -7.496055457109091, 5).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 20, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 20, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 20, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 304, 37.65410743788281, 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 304, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 304, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 304, [terminal(trace_end)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 309, 33.51326645334523, 6).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 309, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 309, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 309, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], [204, 237, 313]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 204, -57.0, 38).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 204, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 25).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 204, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 5).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 204, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 8).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 237, -3.0, 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 237, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 2).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 313, -3.0, 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 313, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 2).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], [205]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 205, -46.5, 31).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 205, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 18).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 205, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 13).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], [236]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 236, -12.0, 8).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 236, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 8).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], [48, 328]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 48, -32.99853276497641, 22).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 48, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 11).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 48, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 48, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 7).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 48, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 328, -1.5, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 328, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], [6, 7, 49]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 6, -90.0, 60).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 6, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 51).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 6, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 9).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 7, -21.0, 14).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 7, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 7).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 7, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 7).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 49, -3.0, 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 49, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 2).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], [5, 254, 255, 327, 334]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 5, -24.0, 16).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 5, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 10).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 5, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 5, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 254, -3.0, 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 254, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 2).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 255, -6.0, 4).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 255, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 255, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 3).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 327, -3.0, 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 327, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 327, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 334, -1.5, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 334, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], [106, 115, 118, 156, 228]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 106, -42.20190741253693, 40).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 106, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 22).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 106, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 5).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 106, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 10).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 106, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 106, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 115, -5.2920913547390835, 5).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 115, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 115, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 118, -1.0781678268862456, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 118, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 156, -1.0880277925582316, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 156, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 228, -3.212928051311981, 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 228, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 228, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], [112]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 112, -47.877811995524425, 46).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 112, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 25).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 112, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 112, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 19).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 112, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], [107]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 107, -13.659470219310373, 13).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 107, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 8).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 107, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 107, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 3).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], [219, 226]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 219, -12.525866593231862, 10).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 219, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 6).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 219, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 4).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 226, -1.0780839853344546, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 226, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], [221]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 221, -8.452266670243857, 7).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 221, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 221, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 4).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], [220]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 220, -6.373869698605998, 5).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 220, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 220, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 2).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], [119, 121, 124, 126, 129]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 119, -140.59490187556165, 120).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 119, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 119, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 119, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 77).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 119, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 20).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 119, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 21).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 121, -12.909300191167715, 11).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 121, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 11).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 124, -6.878858171050554, 6).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 124, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 6).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 126, -1.1418213501943977, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 126, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 129, -5.738026107418257, 5).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 129, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 5).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], [22, 23]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22, -131.0719318327772, 114).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 5).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 76).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 9).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 2).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 23, -2.6181167191685883, 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 23, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 2).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], [120, 305]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 120, -31.268301682261146, 26).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 120, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 120, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 16).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 120, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 120, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 4).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 305, -1.4498876645921244, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 305, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], [147]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 147, -9.0, 6).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 147, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 147, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 147, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], [148]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 148, -15.0, 10).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 148, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 148, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 148, [terminal(no_action)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], [232]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 232, -1.5, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 232, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], [189]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 189, -3.2221264218999774, 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 189, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 189, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 189, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], [191]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 191, -4.21301362148997, 4).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 191, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 191, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 2).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], [190]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 190, -1.0515989269459871, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 190, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], [140, 141, 146, 198]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 140, -9.210825722000585, 7).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 140, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 140, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 140, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 5).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, -16.798229085375624, 13).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 6).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 146, -1.4815107566995644, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 146, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 198, -1.2673610918816423, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 198, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], [84]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84, -36.2720268687263, 27).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 17).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84, [terminal(no_action)], 5).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], [196]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 196, -1.0783023767496311, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 196, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], [75]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 75, 97.5, 5).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 75, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 75, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 75, [terminal(trace_end)], 2).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], [297, 326]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 297, 19.5, 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 297, [terminal(trace_end)], 1).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 326, 19.5, 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 326, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], [44]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 44, 64.62567757226347, 13).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 44, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 44, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 44, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 44, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 44, [terminal(trace_end)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], [322, 323]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 322, -1.3008513973969191, 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 322, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 323, 19.5, 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 323, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], [29, 30, 60, 85]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 29, -88.5, 59).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 29, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 44).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 29, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 29, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 13).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 30, -10.5, 7).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 30, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 30, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 3).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 60, -10.5, 7).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 60, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 60, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 4).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 85, -1.5, 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 85, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], [59, 201, 234, 289, 312]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 59, -60.0, 40).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 59, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 9).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 59, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 21).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 59, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 10).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 201, -13.5, 9).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 201, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 9).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 234, -3.0, 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 234, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 2).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 289, -1.5, 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 289, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 312, -1.5, 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 312, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], [28, 314]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 28, -18.0, 12).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 28, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 9).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 28, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 28, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 2).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 314, -3.0, 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 314, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 2).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], [262]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 262, -10.5, 7).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 262, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 262, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 5).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], [260]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 260, -18.0, 12).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 260, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 260, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 260, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 260, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], [261]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 261, -6.0, 4).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 261, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 261, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], [113]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 113, -62.236498105529385, 59).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 113, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 23).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 113, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 113, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 113, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 113, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 24).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 113, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 6).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], [110, 117, 122]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, -101.59662416661824, 98).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 16).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 57).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 23).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 117, -8.339679383112125, 8).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 117, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 8).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 122, -17.585387455296186, 17).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 122, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 17).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], [111]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 111, -23.991061019923876, 23).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 111, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 19).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 111, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 111, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 2).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], [215]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 215, -3.720220161444696, 3).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 215, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 3).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], [213, 227]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 213, -13.278356358314614, 11).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 213, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 213, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 213, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 213, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 3).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 227, -1.1537776177222165, 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 227, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], [214]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 214, -3.8150829824786, 3).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 214, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 214, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], [133]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 133, -29.089721116385576, 25).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 133, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 10).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 133, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 133, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 12).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], [132, 288]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 132, -25.600724148373576, 21).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 132, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 132, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 10).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 132, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 7).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 288, -1.1323925274999207, 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 288, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], [151]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 151, -8.873272247980411, 7).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 151, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 151, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], [194]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 194, -5.224846228478756, 5).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 194, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 194, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 194, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], [195]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 195, -1.0201184242331018, 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 195, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], [137]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 137, -8.114903754857927, 7).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 137, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 137, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 137, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 3).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], [135, 136, 231]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 135, -1.1206339566186103, 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 135, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 136, -17.790175889802697, 15).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 136, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 136, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 9).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 136, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 231, -1.2424170823231, 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 231, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], [144]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 144, -3.9784504896801716, 3).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 144, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 3).
flight:r_offered(al_x, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], [4, 341]).
flight:r_reward(al_x, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 4, 34.555864023173896, 6).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 4, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 4, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 4, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 4, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_reward(al_x, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 341, -1.0935099339106567, 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 341, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], [19, 27, 282, 303]).
flight:r_reward(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 19, -9.398707510713487, 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 19, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 19, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 19, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_reward(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 27, 35.10700582035298, 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 27, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 27, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 27, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 282, 19.5, 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 282, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 303, -5.937595055549284, 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 303, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 303, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], [203, 209, 235, 242, 292]).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 203, -6.0, 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 203, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 203, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 209, -19.5, 13).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 209, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 209, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 6).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 209, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 4).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 235, -4.5, 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 235, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 235, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 242, -15.0, 10).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 242, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 242, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 7).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 292, -6.0, 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 292, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 292, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 3).
flight:r_offered(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], [206, 315, 338]).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 206, -41.99553429872317, 28).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 206, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 12).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 206, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 206, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 10).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 206, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 5).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 315, -9.0, 6).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 315, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 315, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 3).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 338, -3.0, 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 338, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 2).
flight:r_offered(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], [293, 296, 339, 340]).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 293, -10.5, 7).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 293, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 293, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 3).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 296, -16.5, 11).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 296, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 296, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 296, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 339, -9.0, 6).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 339, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 339, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 2).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 340, -1.5, 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 340, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], [265, 266, 267, 286, 287]).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 265, -10.5, 7).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 265, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 265, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 265, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 266, -16.5, 11).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 266, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 266, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 7).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 266, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 267, -4.5, 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 267, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 267, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 286, -1.5, 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 286, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 287, -1.5, 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 287, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], [8, 50, 67, 256]).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 8, -28.5, 19).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 8, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 14).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 8, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 5).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 50, -13.5, 9).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 50, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 50, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 50, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 67, -15.0, 10).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 67, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 67, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 4).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 256, -31.5, 21).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 256, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 13).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 256, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 256, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 2).
flight:r_offered(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], [52, 80, 272, 333]).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 52, -49.49309910147464, 33).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 52, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 52, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 28).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 52, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 52, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 2).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 80, -9.0, 6).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 80, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 80, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 2).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 272, -4.5, 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 272, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 3).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 333, -1.5, 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 333, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], [91, 100, 114, 157, 158]).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 91, -55.39754975868298, 54).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 91, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 91, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 34).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 91, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 16).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, -40.22868485068128, 39).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 22).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 12).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 114, -11.718092303019857, 11).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 114, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 114, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 114, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 157, -7.271322695488852, 7).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 157, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 7).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 158, -14.577077973863947, 14).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 158, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 158, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 158, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 11).
flight:r_offered(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], [102, 252, 300]).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 102, -82.52112789521858, 80).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 102, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 30).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 102, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 35).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 102, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 15).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 252, -14.280765572905505, 14).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 252, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 7).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 252, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 7).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 300, -1.006044461655289, 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 300, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], [92, 101, 276, 302]).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 92, -6179.70716160902, 6036).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 92, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 7).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 92, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 3728).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 92, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 17).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 92, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 92, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 2261).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 92, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 92, [terminal(no_action)], 12).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, -46.295562396374095, 45).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 19).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 26).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 276, -98.96329915273151, 97).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 276, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 83).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 276, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 13).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 276, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 302, -6.098317758794362, 6).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 302, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 302, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 2).
flight:r_offered(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], [218, 224, 225, 245, 246]).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 218, -6.485474366713512, 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 218, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 218, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 3).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 224, -8.418884078516546, 7).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 224, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 224, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 6).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 225, -1.0920905709239492, 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 225, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245, -12.669665903865074, 10).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 4).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 246, -5.255967350340014, 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 246, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 246, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 246, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 246, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], [40, 74, 210]).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 40, -30.750113483415692, 25).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 40, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 13).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 40, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 7).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 40, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 40, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 74, -34.12909280614388, 28).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 74, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 19).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 74, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 9).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 210, -29.640057855677494, 24).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 210, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 18).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 210, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 210, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 4).
flight:r_offered(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], [38, 39, 89, 248]).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 38, -187.2882802531656, 151).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 38, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 38, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 135).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 38, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 13).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 39, -100.81290813795003, 83).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 39, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 13).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 39, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 62).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 39, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 39, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 7).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 89, -5.855584783664556, 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 89, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 5).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 248, -8.010809883367541, 7).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 248, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 248, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 4).
flight:r_offered(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], [123, 152, 154, 155, 184]).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 123, -23.046776786215453, 20).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 123, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 19).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 123, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 152, -5.088776362897311, 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 152, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 152, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 154, -14.58055805608362, 12).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 154, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 154, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 154, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 155, -9.92687240225078, 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 155, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 155, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 155, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 5).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 184, -11.034841198908122, 9).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 184, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 184, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 184, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_offered(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], [24, 25, 70, 127]).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 24, -10.682672905027198, 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 24, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 24, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 24, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25, -13.240887082114776, 10).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 2).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 70, -1.3201378276944713, 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 70, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 127, -51.75025312151108, 43).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 127, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 127, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 17).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 127, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 127, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 11).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 127, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 7).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 127, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 127, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], [187, 274, 306, 335]).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 187, -8.045156647028007, 7).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 187, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 187, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, -18.968135791402414, 16).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 11).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 306, -13.669280376845206, 12).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 306, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 10).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 306, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 306, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 335, -1.0885914435846662, 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 335, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], [149]).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 149, -5.947067474457384, 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 149, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 149, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 149, [bank_error(level), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 149, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], [160, 171, 172]).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 160, -4.260591720714685, 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 160, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 160, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 171, -8.351667481110791, 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 171, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 171, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 6).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 171, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 172, -5.1851954552715815, 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 172, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 172, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 3).
flight:r_offered(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], [162, 279, 336]).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 162, -8.340231574821802, 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 162, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 162, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 3).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 279, -2.022662124773864, 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 279, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 2).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 336, -1.0552678573903032, 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 336, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], [18, 71, 161, 308]).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 18, -182.49131357312058, 172).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 18, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 18, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 18, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 18, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 106).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 18, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 11).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 18, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 18, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 32).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 18, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 18, [terminal(no_action)], 13).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 71, -13.81669889983887, 13).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 71, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 71, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 71, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 71, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 71, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 161, -8.417422614649517, 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 161, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 161, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 161, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 308, -2.1499888603788633, 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 308, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 308, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], [139, 179, 180]).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 139, -9.228152241230429, 7).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 139, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 7).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 179, -2.319644096769579, 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 179, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 180, -3.651293864778138, 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 180, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 180, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 180, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], [56, 57]).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 56, -6.008855275656801, 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 56, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 56, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 56, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57, -46.5690719971465, 39).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 17).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57, [terminal(no_action)], 7).
flight:r_offered(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], [54, 55, 173, 337]).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 54, -6.649336138371212, 6).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 54, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 54, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 5).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 55, -95.64243367825951, 85).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 55, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 55, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 16).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 55, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 61).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 55, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 55, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 173, -1.0854341580856446, 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 173, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 337, -1.1222420227766263, 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 337, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], [280, 281]).
flight:r_reward(al_x, [bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 280, -1.049504587769106, 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 280, [bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 281, -1.1502136234167086, 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 281, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], [3]).
flight:r_reward(al_x, [bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 3, 9.19089606558608, 11).
flight:r_transition(al_x, [bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 3, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 3, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 3, [bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 6).
flight:r_transition(al_x, [bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 3, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], [33, 34, 241, 291]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 33, -6.0, 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 33, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 4).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 34, -35.993506311491814, 24).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 34, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 34, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 34, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 7).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 34, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 10).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 34, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 241, -10.5, 7).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 241, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 241, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 5).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 291, -12.0, 8).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 291, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 291, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 5).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], [207, 290, 294, 316]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 207, -4.5, 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 207, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 3).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 290, -15.0, 10).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 290, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 5).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 290, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 5).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 294, -22.5, 15).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 294, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 8).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 294, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 294, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 2).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 316, -6.0, 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 316, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 316, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 316, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], [35, 36, 72, 88]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 35, -1088.9580079648445, 726).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 35, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 35, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 710).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 35, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 12).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 35, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 2).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 36, -111.0, 74).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 36, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 36, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 69).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 36, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 2).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 72, -52.49469309699559, 35).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 72, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 72, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 33).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 72, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 88, -1.5, 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 88, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], [264, 270, 271, 332]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 264, -3.0, 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 264, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 2).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 270, -9.0, 6).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 270, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 270, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 4).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 271, -9.0, 6).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 271, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 271, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 271, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 332, -1.5, 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 332, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], [9, 51, 257, 284]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 9, -20.991011660635124, 14).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 9, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 5).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 9, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 9, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 9, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 3).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 51, -10.5, 7).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 51, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 51, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 3).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 257, -10.5, 7).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 257, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 257, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 4).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 284, -3.0, 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 284, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 2).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], [10, 11, 79]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 10, -350.97698275558884, 234).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 10, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 10, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 225).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 10, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 8).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 11, -92.99221509657978, 62).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 11, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 11, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 57).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 11, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 2).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 79, -13.5, 9).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 79, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 9).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], [90, 99, 105, 298]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 90, -66.70165975817396, 65).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 90, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 16).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 90, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 7).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 90, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 31).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 90, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 11).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 99, -62.42803306416119, 61).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 99, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 23).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 99, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 36).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 99, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 99, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 105, -13.505450579984608, 13).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 105, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 105, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 9).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 105, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 3).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 298, -6.116864123509206, 6).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 298, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 298, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 298, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 2).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], [93, 94, 108, 307]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 93, -55.05362225309861, 54).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 93, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 40).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 93, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 93, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 12).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, -69.15124694341372, 68).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 29).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 11).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 23).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 5).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 108, -20.604675501765023, 20).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 108, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 108, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 108, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 12).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 108, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 307, -2.0353146900289767, 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 307, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 307, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], [1, 63, 64]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1, -26589.25834813565, 26018).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 2283).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 9).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 23613).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 62).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 12).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1, [terminal(no_action)], 33).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 63, -399.910144306624, 390).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 63, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 10).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 63, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 13).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 63, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 363).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 63, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 63, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 63, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 2).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, -364.80830474983026, 356).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 23).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 328).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 3).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], [217, 244, 250]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 217, -4.9945692558928965, 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 217, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 217, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 3).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 244, -14.016982788737636, 11).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 244, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 244, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 6).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 250, -5.002132431578289, 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 250, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 250, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 250, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], [76, 77, 247]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 76, -16.0823845245425, 13).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 76, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 11).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 76, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 2).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 77, -37.783565798125885, 31).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 77, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 77, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 16).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 77, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 11).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 77, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 3).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 247, -7.278210776241358, 6).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 247, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 247, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 3).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], [37, 61, 73]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37, -945.4086409213497, 781).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 23).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 11).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 739).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 3).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 61, -68.23611271630244, 56).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 61, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 61, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 61, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 52).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 73, -54.826032570461656, 44).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 73, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 73, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 73, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 73, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 38).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 73, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], [17, 125, 183, 273]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 17, -50.61875289644931, 43).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 17, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 17, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 17, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 30).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 17, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 9).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 17, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 125, -19.97295290309051, 17).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 125, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 125, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 11).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 125, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 183, -21.52011513311959, 18).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 183, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 6).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 183, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 11).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 183, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 273, -10.718148322521127, 9).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 273, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 273, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 273, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], [26, 130, 185]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, -14.515653702477158, 11).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 130, -12.855623730551347, 11).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 130, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 130, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 10).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 185, -7.849477306862912, 6).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 185, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 185, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], [12, 13, 53]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, -95.34861845434304, 76).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 69).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 13, -998.690203392579, 831).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 13, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 13).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 13, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 13, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 791).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 13, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 23).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 53, -77.80824247937315, 65).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 53, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 53, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 57).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 53, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 6).
flight:r_offered(al_x, [bank_error(level), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], [233]).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 233, -1.5, 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 233, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], [169, 170, 278]).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 169, -2.1177797200520136, 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 169, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 169, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 170, -9.219543857379302, 9).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 170, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 170, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 6).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 278, -2.0259442013798408, 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 278, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 2).
flight:r_offered(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], [163, 164, 192]).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 163, -5.202999739732666, 5).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 163, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 163, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 164, -10.489033517736413, 10).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 164, [bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 164, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 164, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 164, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 164, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 164, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 192, -2.0654123984348614, 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 192, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 2).
flight:r_offered(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], [2, 65, 66, 319]).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2, -1090.3661852375956, 1054).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 48).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2, [bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 953).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 9).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2, [terminal(no_action)], 26).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 65, -63.59558678881099, 62).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 65, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 65, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 59).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 65, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 66, -46.25668041757389, 45).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 66, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 44).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 66, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 319, -1.0246943997409588, 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 319, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], [342]).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 342, -1.0955768271784563, 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 342, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], [145]).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 145, -5.420554653776136, 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 145, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 4).
flight:r_offered(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], [174, 175, 176]).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 174, -52.40136604355457, 46).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 174, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 174, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 39).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 174, [terminal(no_action)], 3).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 175, -1.0932758633158604, 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 175, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 176, -1.0996950386381934, 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 176, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], [82, 83, 178]).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 82, -1.0913519346034235, 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 82, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 83, -1.0994319147711242, 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 83, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 178, -14.354388754687864, 13).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 178, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 178, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 7).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 178, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 5).
flight:r_offered(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], [253, 324]).
flight:r_reward(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 253, 16.143457586222596, 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 253, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 253, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 253, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 2).
flight:r_reward(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 324, -1.0702291896316505, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 324, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], [62]).
flight:r_reward(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 62, -5.192840429941363, 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 62, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 4).
flight:r_offered(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], [47, 78, 325]).
flight:r_reward(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 47, -7.483026006941516, 6).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 47, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 47, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 47, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 47, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 78, -1.4138484759891639, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 78, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 325, -1.5, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 325, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], [31, 32, 202, 295]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 31, -31.5, 21).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 31, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 31, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 16).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 32, -10.5, 7).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 32, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 32, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 3).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 202, -40.5, 27).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 202, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 202, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 8).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 202, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 14).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 295, -7.5, 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 295, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 295, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 4).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], [208, 238, 239, 240]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 208, -12.0, 8).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 208, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 208, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 5).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 238, -9.0, 6).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 238, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 238, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 5).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 239, -16.5, 11).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 239, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 239, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 239, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 2).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 240, -12.0, 8).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 240, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 240, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 240, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 3).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], [86, 87, 243]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 86, -19.5, 13).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 86, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 86, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 11).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 87, -12.0, 8).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 87, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 87, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 6).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 243, -11.995330877100738, 8).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 243, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 243, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 243, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 243, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], [263, 269, 331]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 263, -14.990171996693883, 10).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 263, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 263, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 263, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 263, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 269, -6.0, 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 269, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 4).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 331, -1.5, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 331, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], [258, 259, 283, 285]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 258, -16.5, 11).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 258, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 258, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 258, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 4).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 259, -6.0, 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 259, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 259, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 283, -3.0, 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 283, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 2).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 285, -10.5, 7).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 285, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 285, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 285, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], [268, 329, 330]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 268, -7.498675225604538, 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 268, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 268, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 268, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 329, -12.0, 8).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 329, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 329, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 329, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 6).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 330, -6.0, 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 330, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 4).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], [98, 104, 301]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 98, -6.073433917956308, 6).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 98, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 98, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 104, -69.65090627187652, 67).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 104, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 10).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 104, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 104, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 27).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 104, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 104, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 21).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 301, -1.0068174674508361, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 301, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], [95, 96, 109, 116, 159]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 95, -34.69056271793782, 34).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 95, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 95, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 21).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 95, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 10).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 96, -44.82603331827399, 44).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 96, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 96, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 22).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 96, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 18).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 109, -12.219430774679182, 12).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 109, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 8).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 109, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 4).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 116, -18.75323464188121, 18).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 116, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 17).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 116, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 159, -15.275169752464889, 15).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 159, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 159, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 159, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 10).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], [97, 103, 275, 299]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 97, -108.40390038158455, 106).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 97, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 8).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 97, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 18).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 97, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 97, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 6).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 97, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 71).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 97, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 97, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, -35.63977481255956, 35).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 20).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 14).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 275, -45.97763636220906, 45).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 275, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 275, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 40).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 299, -4.178658336595488, 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 299, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 299, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 3).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], [216, 251]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 216, -15.500192510111091, 12).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 216, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 216, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 216, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 5).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 251, -1.0996938735806823, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 251, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], [211, 212, 222, 229]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 211, -5.003026084843356, 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 211, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 211, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 3).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 212, -11.365493227678586, 9).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 212, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 212, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 212, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 3).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 222, -3.928303059598404, 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 222, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 222, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 2).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 229, -3.5785305830041807, 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 229, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 229, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 2).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], [223, 249, 317]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 223, -7.297648658425086, 6).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 223, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 223, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 223, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 2).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 249, -14.503157182205106, 11).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 249, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 249, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 249, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 249, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 6).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 317, -11.543324594896868, 9).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 317, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 9).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], [16, 68, 81, 128]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 16, -37.30196101776686, 30).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 16, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 7).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 16, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 16, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 16).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 16, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 4).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 68, -39.139012916937816, 32).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 68, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 6).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 68, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 68, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 24).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 68, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 81, -1.254657697154289, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 81, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 128, -42.37133527385045, 35).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 128, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 11).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 128, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 12).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 128, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 12).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], [131, 134, 150, 153, 186]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 131, -8.23109206847681, 7).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 131, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 131, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 131, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 131, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 134, -3.2745088576732915, 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 134, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 134, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 150, -7.613322765774203, 6).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 150, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 150, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 153, -16.929795970665936, 14).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 153, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 153, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 153, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 9).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 153, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 186, -8.548884157722563, 7).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 186, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 186, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], [14, 15, 69, 188]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 14, -187.6342477720062, 155).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 14, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 14, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 13).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 14, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 6).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 14, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 135).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 15, -123.27306437155325, 102).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 15, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 15, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 15, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 15, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 15).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 15, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 80).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 69, -4.797947777130478, 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 69, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 69, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 188, -8.686017717504948, 7).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 188, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 188, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 4).
flight:r_offered(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], [168, 277]).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 168, -3.126713069932086, 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 168, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 168, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 277, -1.0006788639952684, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 277, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], [165, 166, 193, 197]).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 165, -4.073008250011284, 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 165, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 165, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 165, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 166, -1.0340271075056202, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 166, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 193, -1.00887211693639, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 193, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197, -1.0483652061357982, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], [45, 46, 167, 318]).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 45, -20.84829089859435, 20).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 45, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 45, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 45, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 13).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 45, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 2).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 46, -18.599250011815695, 18).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 46, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 46, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 46, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 46, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 46, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 12).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 46, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 2).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 167, -2.0802183406634684, 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 167, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 167, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 318, -1.029709655709764, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 318, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], [43, 343]).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 43, -7.196628874317062, 6).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 43, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 43, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 43, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 4).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 343, -1.2835455081088658, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 343, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], [320, 321]).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 320, -1.1158850599823216, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 320, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 321, -1.1666621152710381, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 321, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], [41, 42]).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 41, -3.3236837655754936, 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 41, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 41, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 2).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 42, -15.809808499973155, 14).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 42, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 42, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 42, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 42, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 7).
flight:r_offered(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], [138]).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 138, -7.626544817182027, 6).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 138, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 138, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 3).
flight:r_offered(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], [142, 143, 230]).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 142, -2.3384276695800335, 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 142, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 142, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 143, -3.5995182292171917, 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 143, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 143, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 230, -2.4622565151802354, 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 230, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 230, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], [177]).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 177, -1.1186870703133456, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 177, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_offered(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(banked)], [105]).
flight:r_reward(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 105, 19.753599367786613, 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 105, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_offered(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], [54, 78, 100, 138]).
flight:r_reward(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 54, 71.37254929917715, 11).
flight:r_transition(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 54, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 6).
flight:r_transition(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 54, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 54, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 54, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 54, [terminal(trace_end)], 1).
flight:r_reward(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 78, -5.905160091910464, 5).
flight:r_transition(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 78, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 78, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 100, 37.38865849471998, 4).
flight:r_transition(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 100, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 100, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 100, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 2).
flight:r_reward(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 138, -3.789018385618222, 3).
flight:r_transition(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 138, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 138, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 2).
flight:r_offered(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], [79, 139, 161, 172]).
flight:r_reward(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 79, 39.75179922895572, 2).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 79, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 79, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 139, 58.338883939577535, 4).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 139, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 139, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 139, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 2).
flight:r_reward(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 161, 18.151528505467716, 2).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 161, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 161, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 172, -1.5, 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 172, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], [42, 152]).
flight:r_reward(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 42, 151.60829860960584, 12).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 42, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 42, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 42, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 42, [terminal(trace_end)], 2).
flight:r_reward(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 152, 19.94692422746445, 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 152, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], [82, 106, 124, 191]).
flight:r_reward(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 82, 17.671221781392543, 3).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 82, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 82, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 82, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 106, -1.0664111526053275, 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 106, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 124, -2.029110021985173, 2).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 124, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 124, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 191, -1.063960901336202, 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 191, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], [18, 67, 83, 188]).
flight:r_reward(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 18, 17.827374786903718, 3).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 18, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 18, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 18, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 67, 19.713921325578067, 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 67, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 83, 37.60655565644528, 4).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 83, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 83, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 83, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 83, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 188, -5.290456827173811, 5).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 188, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 188, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 3).
flight:r_offered(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], [17, 66, 92, 104, 190]).
flight:r_reward(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 17, 16.723382209052208, 4).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 17, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 17, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 17, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 66, -2.055689238207317, 2).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 66, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 66, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 92, -2.099847804603722, 2).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 92, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 92, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 104, -1.0547658591555618, 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 104, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 190, -2.038041762664258, 2).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 190, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 190, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(banked)], [189]).
flight:r_reward(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 189, 19.718092418673884, 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 189, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_offered(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], [41, 85, 150, 151]).
flight:r_reward(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41, 129.8926126218727, 32).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 8).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 16).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41, [terminal(trace_end)], 2).
flight:r_reward(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 85, -2.2652356381649117, 2).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 85, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 2).
flight:r_reward(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 150, -1.219732256372059, 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 150, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 151, -1.4109312377614387, 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 151, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(close), elevation_error(up), elevation_trend(std), plane_bank(level)], [40]).
flight:r_reward(el_x, [distance_goal(close), elevation_error(up), elevation_trend(std), plane_bank(level)], 40, -4.3021766289694785, 4).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(std), plane_bank(level)], 40, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(std), plane_bank(level)], 40, [distance_goal(close), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], [56, 58, 145, 164, 180]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 56, -46.98175327296455, 44).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 56, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 8).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 56, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 56, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 10).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 56, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 14).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 56, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 56, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 56, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 56, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 58, -33.96778984088107, 32).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 58, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 9).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 58, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 58, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 58, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 9).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 58, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 58, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 58, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 2).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 145, -8.796280294513512, 8).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 145, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 145, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 145, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 145, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 164, -1.068943756550695, 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 164, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 180, -3.2781805281916756, 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 180, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 180, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 2).
flight:r_offered(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], [32, 34, 62, 146, 157]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 32, -116.68580012735899, 106).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 32, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 32, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 37).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 32, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 29).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 32, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 32, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 32).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 32, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 32, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 32, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 34, -7316.8716936871315, 6038).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 34, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 34, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 2867).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 34, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 432).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 34, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1557).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 34, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1101).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 34, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 47).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 34, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 24).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 34, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 34, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 34, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 4).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 62, -67.53619104696534, 62).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 62, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 19).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 62, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 14).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 62, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 21).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 62, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 62, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, -17.938387356868688, 16).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 10).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 157, -24.70656576550978, 22).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 157, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 17).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 157, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 157, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 157, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], [48, 50, 74, 121]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 48, -65.39479895905819, 58).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 48, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 48, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 48, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 43).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 48, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 8).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 48, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 5).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 50, -25.136645631937, 23).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 50, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 50, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 13).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 50, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 6).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 50, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 2).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 74, -8.284968331614849, 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 74, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 74, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 74, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 2).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 121, -62.506427819667365, 58).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 121, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 121, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 37).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 121, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 121, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 121, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 12).
flight:r_offered(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], [61, 77, 98, 99, 165]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 61, -70.29271998106086, 65).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 61, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 17).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 61, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 61, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 13).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 61, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 61, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 21).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 61, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 11).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 61, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 77, -86.43416315204223, 79).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 77, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 18).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 77, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 77, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 27).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 77, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 77, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 27).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 77, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 5).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, -12.516668359111119, 11).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 2).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, -7279.894818182105, 6025).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1055).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 3208).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1625).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 83).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 24).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 10).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 6).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 5).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 165, -1.09165630457519, 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 165, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], [49, 59, 75, 120]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 49, -37.41587595456423, 35).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 49, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 49, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 49, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 49, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 14).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 49, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 49, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 9).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 59, -18.30422740198365, 17).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 59, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 59, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 6).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 59, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 8).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 59, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 59, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 75, -40.79620968894778, 38).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 75, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 75, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 75, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 8).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 75, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 13).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 75, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 75, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 75, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 120, -1.18885139210671, 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 120, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], [33, 60, 76, 87, 158]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33, -5807.516069143495, 4801).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1956).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 826).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1490).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 444).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 49).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 24).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 3).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 60, -74.64190752115879, 69).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 60, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 21).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 60, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 22).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 60, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 14).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 60, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 11).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 60, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 76, -110.7845689775304, 101).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 76, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 76, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 20).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 76, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 37).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 76, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 76, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 9).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 76, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, -3.5289301090807514, 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 158, -7.728815881993443, 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 158, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 158, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 158, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], [88, 89]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 88, -2.5853559663974774, 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 88, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 88, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 89, -1.2638153346201293, 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 89, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], [72, 97, 134, 181]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 72, -3.936840904922538, 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 72, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 72, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 72, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 97, -5104.329594991708, 3894).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 97, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 182).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 97, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 38).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 97, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1651).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 97, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 694).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 97, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 97, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 1291).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 97, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 22).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 97, [terminal(no_action)], 15).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 134, -5.2738234359288425, 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 134, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 134, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 181, -2.7606122423055837, 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 181, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 181, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], [47, 90, 136]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 47, -3.729746286268026, 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 47, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 47, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 90, -7.581764918773762, 6).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 90, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 90, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 90, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 136, -4.985232567456802, 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 136, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 136, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 2).
flight:r_offered(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], [73, 135, 182, 183]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73, -2898.3079545086516, 2167).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 864).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 38).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 132).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 642).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 471).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73, [terminal(no_action)], 18).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 135, -2.6357555165595627, 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 135, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 135, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 182, -1.3255555577349227, 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 182, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 183, -1.314260622418614, 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 183, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], [46, 91, 159]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 46, -1.267069159188783, 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 46, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 91, -1.2530322716341942, 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 91, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 159, -2.5844890706523374, 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 159, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 159, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], [43, 44, 45, 133]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 43, -3543.069444214493, 2710).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 43, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 513).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 43, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 40).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 43, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 482).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 43, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 830).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 43, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 43, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 826).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 43, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 43, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 43, [terminal(no_action)], 12).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 44, -5.199950935771845, 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 44, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 44, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 44, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 2).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 45, -6.354666684405872, 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 45, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 45, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 45, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 45, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 45, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 133, -6.428320798351374, 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 133, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 133, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 2).
flight:r_offered(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], [69, 163, 177, 179]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 69, -31.960331129490832, 25).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 69, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 11).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 69, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 69, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 69, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 69, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 4).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 163, -3.85993942089363, 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 163, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 163, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 2).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 177, -3.996830294025044, 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 177, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 177, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 177, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 179, -2.6332018203451937, 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 179, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 2).
flight:r_offered(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], [132, 174, 175, 186]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 132, -2.5095816851608475, 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 132, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 132, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 174, -1.3236004670933226, 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 174, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 175, -1.3341833690303857, 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 175, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 186, -1.2380140316780015, 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 186, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], [96]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, -50.33633632776133, 38).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 21).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 12).
flight:r_offered(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], [176]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, -1.3620262276008006, 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], [68, 95, 178]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 68, -42.16626997618769, 33).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 68, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 13).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 68, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 68, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 9).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 68, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 68, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 95, -2.6789600823816215, 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 95, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 95, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 178, -1.4062532946070234, 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 178, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], [173]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 173, -2.6791487745895552, 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 173, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 173, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], [24, 55, 111, 112, 125]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, -563.6810043634433, 552).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 15).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 186).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 87).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 242).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 4).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 55, -133.70498174262045, 130).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 55, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 10).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 55, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 55, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 55, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 34).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 55, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 55, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 32).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 55, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 55, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 45).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 55, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 55, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 55, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 111, -46.96930966036285, 46).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 111, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 111, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 26).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 111, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 8).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 111, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 10).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 112, -23.596356083579543, 23).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 112, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 112, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 13).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 112, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 112, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 8).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 125, -12.397822946009958, 12).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 125, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 125, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 10).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 125, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], [5, 9, 30, 93, 108]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, -1672.601256259596, 1638).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 81).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 10).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 680).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 343).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 507).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 2).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 9, -523.9763637040517, 516).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 9, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 9, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 9, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 9, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 148).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 9, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 169).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 9, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 9, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 184).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 9, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 9, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 9, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 2).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, -779.0821957195504, 766).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 9).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 9).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 217).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 214).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 9).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 300).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 93, -64.05087988060342, 63).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 93, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 93, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 28).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 93, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 9).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 93, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 24).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 108, -31.881937072225806, 31).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 108, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 108, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 16).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 108, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 108, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 108, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 108, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 2).
flight:r_offered(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], [26, 27, 57]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 26, -436.85909362071925, 427).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 26, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 26, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 53).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 26, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 8).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 26, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 169).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 26, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 21).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 26, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 128).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 26, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 21).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 26, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 22).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 26, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 26, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 26, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, -233.03502877654012, 228).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 46).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 74).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 99).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 6).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 57, -50.60098414376055, 49).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 57, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 57, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 57, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 10).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 57, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 57, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 14).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 57, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 18).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 57, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 57, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], [7, 10, 31, 35, 102]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 7, -956.5917211766492, 941).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 7, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 24).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 7, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 7, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 300).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 7, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 254).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 7, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 353).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 7, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 7, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 7, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 3).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 10, -181.10666069161547, 179).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 10, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 10, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 62).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 10, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 53).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 10, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 62).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 10, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 31, -733.359968815156, 722).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 31, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 31, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 31, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 31, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 230).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 31, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 213).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 31, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 31, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 267).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 31, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, -693.93262376239, 681).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 6).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 169).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 260).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 224).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 2).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 102, -2.048212736096333, 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 102, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 2).
flight:r_offered(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], [25, 28, 70, 110]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, -795.0427083379592, 779).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 6).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 196).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 174).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 374).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 10).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 6).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 28, -292.60662743916464, 286).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 28, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 28, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 28, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 68).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 28, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 28, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 72).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 28, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 28, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 130).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 28, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 28, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 28, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 70, -37.979024554303756, 37).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 70, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 70, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 14).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 70, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 9).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 70, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 70, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 11).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 110, -4.043761582814932, 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 110, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 110, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 110, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], [6, 8, 29, 63, 109]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, -1431.6796951563683, 1403).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 39).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 470).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 365).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 509).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 3).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 8, -832.3058581650129, 821).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 8, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 9).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 8, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 8, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 270).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 8, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 261).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 8, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 8, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 274).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 8, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 8, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 8, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 2).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 29, -775.5047798865992, 762).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 29, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 6).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 29, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 29, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 11).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 29, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 243).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 29, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 6).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 29, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 228).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 29, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 29, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 249).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 29, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 6).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 29, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 29, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 29, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 29, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 29, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 63, -71.02675633158526, 70).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 63, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 63, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 29).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 63, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 9).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 63, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 31).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 109, -10.208546131078213, 10).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 109, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 109, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 109, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], [22, 153, 154, 155, 156]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 22, -311.26743585154503, 281).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 22, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 22, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 22, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 22, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 22, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 145).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 22, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 22, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 20).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 22, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 80).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 153, -26.711151653377616, 24).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 153, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 153, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 17).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 153, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 153, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 5).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 154, -15.496921495900363, 14).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 154, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 154, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 11).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 155, -22.16383927269842, 20).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 155, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 155, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 10).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 155, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 7).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 156, -16.71098675903777, 15).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 156, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 156, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 10).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 156, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 156, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 3).
flight:r_offered(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], [2, 52, 107, 141, 187]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 2, -12.824444209947009, 12).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 2, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 2, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 2, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 2, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 5).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 52, -171.38609094282492, 161).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 52, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 70).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 52, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 52, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 52, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 27).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 52, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 18).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 52, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 38).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 107, -3.1494181720532337, 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 107, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 107, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 141, -1.067954253287273, 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 141, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 187, -1.2222367207039255, 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 187, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], [19, 23, 81]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 19, -47.07186474437626, 43).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 19, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 6).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 19, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 24).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 19, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 19, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 12).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 23, -356.1402012430466, 317).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 23, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 23, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 23, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 23, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 23, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 39).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 23, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 23, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 172).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 23, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 23, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 91).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 23, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 81, -3.279293477819161, 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 81, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 81, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], [4, 51, 80, 162, 185]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 4, -8.525514049714607, 8).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 4, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 4, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 4, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 4, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 3).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, -113.75490089635727, 106).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 35).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 16).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 43).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 80, -9.76275071345346, 9).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 80, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 80, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 80, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 80, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 80, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 80, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 162, -2.13503506635395, 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 162, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 2).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 185, -1.2530400519867668, 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 185, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], [20, 21, 101]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, -32.47447906859715, 30).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 8).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 15).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 21, -370.73688643897015, 337).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 21, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 21, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 21, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 21).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 21, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 21, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 88).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 21, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 21, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 80).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 21, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 21, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 140).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 101, -11.380845631183035, 10).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 101, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 101, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 101, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 3).
flight:r_offered(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], [1, 3, 53, 140, 142]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1, -24.655422806680072, 23).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 7).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 3, -10.676220526707429, 10).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 3, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 3, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 3, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 3, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 4).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, -305.5477588154224, 287).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 37).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 91).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 55).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 99).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 140, -3.405769833818697, 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 140, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 140, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 140, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 142, -3.395549489055215, 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 142, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 142, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 2).
flight:r_offered(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], [103, 128, 166, 167, 184]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 103, -52.74126463899363, 44).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 103, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 103, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 103, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 13).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 103, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 103, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 103, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 6).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 103, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 17).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 103, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 128, -7.774922244838951, 7).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 128, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 128, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 128, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 128, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 128, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 166, -12.177058309772512, 11).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 166, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 8).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 166, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 166, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 166, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 167, -5.5491085180373165, 5).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 167, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 167, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 2).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 184, -1.0601733348657647, 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 184, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], [168, 170]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 168, -25.249086999813898, 21).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 168, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 6).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 168, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 168, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 7).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 168, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 168, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 2).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 170, -3.1777641395757614, 3).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 170, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 170, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], [130, 131]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 130, -1.0460673440664763, 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 130, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 131, -1.0259678489320962, 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 131, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_offered(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], [129, 137, 160, 169]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 129, -1.0530452572126534, 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 129, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 137, -4.286923256875252, 4).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 137, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 137, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 3).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 160, -32.48410447216237, 27).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 160, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 11).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 160, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 160, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 6).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 160, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 160, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 169, -1.1128433705862548, 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 169, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], [171]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 171, -1311.5741675323036, 533).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 171, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 171, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 171, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 476).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 171, [terminal(no_action)], 55).
flight:r_offered(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], [118, 122, 127]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 118, -2.0269177617622773, 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 118, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 2).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 122, -1.0055860563856798, 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 122, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 127, -2.06130038052125, 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 127, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 127, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_offered(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], [12, 14, 36, 94, 147]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 12, -99.59668133819153, 98).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 12, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 12, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 12, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 31).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 12, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 30).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 12, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 35).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, -91.12814822660025, 89).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 26).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 19).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 37).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 36, -128.01648631300984, 126).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 36, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 36, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 36, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 36, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 36, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 36).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 36, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 36, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 36).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 36, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 48).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 36, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 94, -9.279461234367893, 9).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 94, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 94, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 94, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 94, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 2).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 147, -11.369588908143054, 11).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 147, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 147, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 147, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 3).
flight:r_offered(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], [114, 115]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 114, -0.845020527319404, 21).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 114, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 114, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 12).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 114, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 114, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 114, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 114, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 3).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 115, -7.103037029515669, 7).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 115, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 4).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 115, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 3).
flight:r_offered(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], [13, 16, 38, 64]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13, -80.13402317467236, 79).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 23).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 23).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 32).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 16, -97.88095389645497, 96).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 16, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 16, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 16, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 32).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 16, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 24).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 16, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 35).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 16, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 3).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 38, -107.64087230463832, 105).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 38, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 38, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 38, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 38, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 38, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 21).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 38, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 44).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 38, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 29).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 38, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 6).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 38, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 64, -37.46654156956946, 37).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 64, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 11).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 64, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 10).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 64, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 16).
flight:r_offered(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], [113, 123, 126]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 113, 12.910202238291939, 8).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 113, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 113, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 113, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 113, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 3).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 123, -6.04424750230982, 6).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 123, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 123, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 3).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 126, -3.0573547247225723, 3).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 126, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 126, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 126, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_offered(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], [11, 15, 37, 65]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 11, -128.04562600665528, 126).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 11, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 11, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 11, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 11, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 44).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 11, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 28).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 11, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 48).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, -114.67094986570338, 113).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 35).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 40).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 37, -137.49293374149363, 135).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 37, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 37, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 37, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 37, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 35).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 37, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 40).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 37, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 37, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 52).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 37, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 4).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 65, -30.70113532447914, 30).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 65, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 65, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 65, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 65, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 7).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 65, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 9).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 65, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 11).
flight:r_offered(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], [117, 144]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 117, -5.259021112145449, 5).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 117, [distance_goal(close), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 117, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 117, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 2).
flight:r_reward(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 144, -2.140265226252782, 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 144, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 144, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], [116]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 116, 12.25816477934819, 8).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 116, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 116, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 4).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 116, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 116, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 2).
flight:r_offered(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], [39, 71, 84, 149]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, -30.534774295745436, 28).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, [distance_goal(close), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 10).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 9).
flight:r_reward(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 71, -6.4237808395161675, 6).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 71, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 71, [distance_goal(close), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 71, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 71, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 71, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 2).
flight:r_reward(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 84, -1.0682911713676817, 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 84, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 149, -2.3153517096623957, 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 149, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 149, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], [119]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 119, -3.229043327579386, 3).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 119, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 119, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 119, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], [86, 143, 148]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 86, -14.105724007439866, 13).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 86, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 86, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 86, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 8).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 86, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 2).
flight:r_reward(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 143, -4.2555523377402125, 4).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 143, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 143, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 143, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 143, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 148, -1.0498725389515016, 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 148, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
