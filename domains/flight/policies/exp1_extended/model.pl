%  The estimated r-MDP of domain module flight (al_x: 166 r-states, 379 pairs, 250959 steps, el_x: 67 r-states, 202 pairs, 250959 steps), counted by pyrelrl from:
%    5 demonstration episodes: traces/00_pid.jsonl, traces/01_pid-noisy.jsonl, traces/02_pid-laggy.jsonl, traces/03_novice.jsonl, traces/04_pid.jsonl
%    100 greedy episodes of the policy (evaluation seed 0), in its training environment (config.toml)
%  r_transition(Kind, RState, Id, NextRState, Count), r_reward(Kind, RState, Id, Sum,
%  Count), r_offered(Kind, RState, Ids); [terminal(Outcome)] is how an episode ended.
%  After load.pl: relrl:r_transition_probability(Module, Kind, RState, Id, Next, P),
%  relrl:explain(Module, Kind, State, Why).
:- dynamic flight:r_transition/5, flight:r_reward/5, flight:r_offered/3.
:- multifile flight:r_transition/5, flight:r_reward/5, flight:r_offered/3.

flight:r_offered(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(dec)], [200]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(dec)], 200, -3.0, 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(dec)], 200, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 2).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], [21, 311]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 21, 175.85755799204998, 9).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 21, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 21, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 21, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 4).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 311, 2254.5, 163).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 311, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 44).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 311, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 46).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 311, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 71).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 311, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 2).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], [182]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 182, 1261.6766729458045, 83).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 182, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 14).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 182, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 182, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 26).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 182, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 182, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 182, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 24).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 182, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 10).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], [393]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 393, -1.1231406539800672, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 393, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], [385]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 385, -1.064126267598731, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 385, [bank_error(far_left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], [181, 199]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 181, -1.3565712390361038, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 181, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 199, 49.85122266093714, 9).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 199, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 199, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 199, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 199, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], [58, 310]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 58, 30.183056280379596, 8).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 58, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 58, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 58, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 310, -136.4192718834202, 151).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 310, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 89).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 310, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 55).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 310, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 310, [bank_error(left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 3).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], [20, 304, 309]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 20, -79.99006735051258, 96).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 20, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 15).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 20, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 61).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 20, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 8).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 20, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 9).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 20, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 20, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 20, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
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
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 236, -27.0, 18).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 236, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 8).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 236, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 10).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], [48, 328]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 48, -2396.6265550255894, 1612).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 48, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1066).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 48, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 48, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 528).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 48, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 48, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 10).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 48, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 328, -1.5, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 328, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], [6, 7, 49]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 6, -4480.083326757223, 3310).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 6, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 2614).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 6, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 58).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 6, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 6, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 6, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 607).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 6, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 6, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 6, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 6, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 7, -21.0, 14).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 7, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 7).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 7, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 7).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 49, -3.0, 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 49, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 2).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], [5, 254, 255, 327, 334]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 5, -1304.309374546029, 954).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 5, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 5, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 548).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 5, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 373).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 5, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 20).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 5, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 5, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 5, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 5, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 2).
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
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 106, -315.35511600975786, 297).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 106, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 46).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 106, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 5).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 106, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 220).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 106, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 106, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 106, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 106, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 16).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 106, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 2).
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
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 112, -182.22472949439677, 172).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 112, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 35).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 112, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 112, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 123).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 112, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 10).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 112, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], [107]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 107, -384.1282832592991, 361).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 107, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 118).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 107, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 66).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 107, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 107, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 107, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 148).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 107, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 14).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 107, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 13).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], [219, 226]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 219, -832.2622135133856, 690).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 219, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 219, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 22).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 219, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 159).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 219, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 219, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 484).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 219, [bank_error(far_left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 219, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 19).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 226, -1.0780839853344546, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 226, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], [221]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 221, -706.5990437918631, 575).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 221, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 179).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 221, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 396).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], [220]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 220, -1120.1397701180135, 927).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 220, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 220, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 220, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 389).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 220, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 251).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 220, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 220, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 243).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 220, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 33).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], [119, 121, 124, 126, 129]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 119, -140.59490187556165, 120).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 119, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 119, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 119, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 77).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 119, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 20).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 119, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 21).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 121, -12.909300191167715, 11).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 121, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 11).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 124, -272.93792338420457, 218).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 124, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 124, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 168).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 124, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 48).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 124, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 126, -1.1418213501943977, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 126, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 129, -5.738026107418257, 5).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 129, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 5).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], [22, 23]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22, -724.0913418437076, 600).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 31).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 5).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 379).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 11).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 10).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 154).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 2).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 23, -2.6181167191685883, 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 23, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 2).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], [120, 305]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 120, -31.268301682261146, 26).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 120, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 120, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 16).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 120, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 120, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 4).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 305, -383.6629479715526, 308).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 305, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 5).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 305, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 9).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 305, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 77).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 305, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 184).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 305, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 305, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 305, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 305, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 305, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 305, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 26).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], [147]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 147, 108.51692485556524, 12).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 147, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 147, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 147, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 147, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 147, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 147, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 147, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 147, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], [148]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 148, 1768.3040325084914, 159).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 148, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 148, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 22).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 148, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 148, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 45).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 148, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 28).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 148, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 148, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 148, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 148, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 18).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 148, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 18).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 148, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 148, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 12).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], [232]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 232, 467.9218333795023, 39).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 232, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 232, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 232, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 232, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 7).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 232, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 7).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 232, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 7).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 232, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 7).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 232, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 232, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 232, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], [189]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 189, -243.56268274258753, 248).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 189, [bank_error(far_left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 189, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 189, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 86).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 189, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 139).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 189, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 10).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 189, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 9).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 189, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 189, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], [191]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 191, -82.7647027795353, 97).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 191, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 11).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 191, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 191, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 191, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 81).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 191, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], [190]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 190, -240.65690218331463, 246).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 190, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 85).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 190, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 87).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 190, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 190, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 190, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 190, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 61).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 190, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 5).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], [380]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 380, -2.222237656752327, 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 380, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 2).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], [140, 141, 146, 198]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 140, -9.210825722000585, 7).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 140, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 140, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 140, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 5).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, -204.0127709815683, 308).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 7).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 6).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 125).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 152).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 146, -1.4815107566995644, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 146, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 198, -1.2673610918816423, 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 198, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], [84]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84, -314.9378012917082, 416).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 50).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 74).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 239).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 8).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 32).
flight:r_offered(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], [196]).
flight:r_reward(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 196, -83.12225612098224, 281).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 196, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 15).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 196, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 9).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 196, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 5).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 196, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 196, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 196, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 18).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 196, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 17).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 196, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 196, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 132).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 196, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 76).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 196, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 196, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 196, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], [75]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 75, 172.5, 11).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 75, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 75, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 75, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 75, [terminal(trace_end)], 2).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], [297, 326]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 297, 19.5, 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 297, [terminal(trace_end)], 1).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 326, 19.5, 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 326, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], [375]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 375, -1.0093764065172914, 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 375, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], [44]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 44, 76.87845967066917, 19).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 44, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 44, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 9).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 44, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 44, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 44, [terminal(trace_end)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], [322, 323]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 322, 18.19914860260308, 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 322, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 322, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 323, 19.5, 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 323, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], [368]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 368, 19.5, 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 368, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], [29, 30, 60, 85]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 29, -88.5, 59).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 29, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 44).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 29, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 29, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 13).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 30, -10.5, 7).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 30, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 30, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 3).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 60, -6926.8101607362505, 5136).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 60, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 26).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 60, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 60, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 3882).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 60, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1056).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 60, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 110).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 60, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 20).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 60, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 60, [terminal(end)], 40).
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
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 289, -508.5, 353).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 289, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 289, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 204).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 289, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 148).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 312, -1.5, 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 312, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], [28, 314]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 28, -2107.5, 1545).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 28, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 28, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 28, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 1199).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 28, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 286).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 28, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 32).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 28, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 28, [terminal(end)], 16).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 314, -3.0, 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 314, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 2).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], [262]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 262, -15.0, 10).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 262, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 262, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 8).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], [260]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 260, -55.49570066371193, 37).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 260, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 260, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 260, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 27).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 260, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 260, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], [261]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 261, -93.0, 62).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 261, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 6).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 261, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 15).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 261, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 31).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 261, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 10).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], [113]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 113, -477.74353685006275, 461).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 113, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 33).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 113, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 113, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 113, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 113, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 414).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 113, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 6).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], [110, 117, 122]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, -1124.083662543769, 1105).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 89).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 216).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 745).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 32).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 10).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 117, -8.339679383112125, 8).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 117, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 8).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 122, -17.585387455296186, 17).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 122, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 17).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], [111]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 111, -830.3372778398186, 800).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 111, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 328).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 111, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 26).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 111, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 111, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 111, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 435).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 111, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 6).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 111, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], [215]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 215, -1328.7839200458475, 1153).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 215, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 215, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 28).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 215, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 161).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 215, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 215, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 7).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 215, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 37).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 215, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 915).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 215, [terminal(end)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], [213, 227]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 213, -13.278356358314614, 11).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 213, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 213, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 213, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 213, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 3).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 227, -5234.9062405007935, 4339).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 227, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 227, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 227, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 11).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 227, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 11).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 227, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 14).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 227, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 2440).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 227, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1846).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 227, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 227, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 7).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 227, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 5).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], [214]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 214, -3823.168635068062, 3190).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 214, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 214, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 214, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 6).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 214, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 10).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 214, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 13).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 214, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 985).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 214, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1335).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 214, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 214, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 214, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 29).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 214, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 788).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 214, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 14).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], [133]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 133, -83.30622941712119, 71).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 133, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 34).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 133, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 133, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 34).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], [132, 288]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 132, -25.600724148373576, 21).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 132, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 132, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 10).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 132, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 7).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 288, -67.31325267317494, 58).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 288, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 36).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 288, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 22).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], [151]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 151, -43.30307898737969, 36).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 151, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 25).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 151, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 151, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 6).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], [354]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 354, 661.9378832271784, 63).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 354, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 7).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 354, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 354, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 17).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 354, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 7).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 354, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 10).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 354, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 20).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(inc)], [363]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(inc)], 363, 39.0, 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(inc)], 363, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(inc)], 363, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], [365]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 365, 117.0, 6).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 365, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 365, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 365, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 365, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], [359]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 359, -12.76227219019395, 12).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 359, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 359, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 359, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 359, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 359, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 8).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], [194]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 194, -78.79403153293322, 76).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 194, [bank_error(far_right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 194, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 194, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 8).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 194, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 53).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 194, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 194, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 194, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 10).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], [195]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 195, -84.99281645811821, 82).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 195, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 9).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 195, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 12).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 195, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 195, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 195, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 50).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 195, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 7).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], [353]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 353, -149.00410907943507, 245).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 353, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 353, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 353, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 353, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 353, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 46).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 353, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 116).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 353, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 32).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 353, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 41).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], [358]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 358, -43.287421350400066, 36).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 358, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 358, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 358, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 5).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 358, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 26).
flight:r_offered(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], [352]).
flight:r_reward(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 352, -32.8587803490615, 75).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 352, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 352, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 352, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 352, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 352, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 352, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 59).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 352, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 10).
flight:r_transition(al_x, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 352, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 1).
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
flight:r_offered(al_x, [bank_error(left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], [372]).
flight:r_reward(al_x, [bank_error(left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 372, 58.5, 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 372, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 372, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 2).
flight:r_offered(al_x, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], [366]).
flight:r_reward(al_x, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 366, -2.3059663726222475, 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 366, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 366, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], [4, 341]).
flight:r_reward(al_x, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 4, 32.2921128342416, 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 4, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 4, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 4, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 4, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 4, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 341, -1.0935099339106567, 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 341, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], [382]).
flight:r_reward(al_x, [bank_error(left), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 382, -1.1961984526885998, 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 382, [bank_error(level), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], [367]).
flight:r_reward(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 367, -5.719654688561184, 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 367, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 367, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_offered(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], [371]).
flight:r_reward(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 371, -38.7354182356409, 28).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 371, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 371, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 371, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 19).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 371, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 371, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_offered(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], [19, 27, 282, 303]).
flight:r_reward(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 19, -91.02335044585342, 66).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 19, [bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 14).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 19, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 19, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 45).
flight:r_transition(al_x, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 19, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 4).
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
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 292, -593.9904082609553, 578).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 292, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 292, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 292, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 118).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 292, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 441).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 292, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 292, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 292, [terminal(end)], 4).
flight:r_offered(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], [206, 315, 338]).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 206, -41.99553429872317, 28).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 206, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 12).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 206, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 206, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 10).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 206, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 5).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 315, -245.9917952137605, 164).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 315, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 83).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 315, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 315, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 315, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 69).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 315, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 315, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 1).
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
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 339, -15304.949342766273, 10204).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 339, [bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 10).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 339, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 141).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 339, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 72).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 339, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 9577).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 339, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 212).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 339, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 19).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 339, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 166).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 339, [terminal(end)], 7).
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
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 286, -2047.4966146346917, 1365).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 286, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 446).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 286, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 914).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 286, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 5).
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
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 256, -2198.671401369818, 1705).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 256, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 256, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 256, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 256, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 1075).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 256, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 36).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 256, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 569).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 256, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 17).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 256, [bank_error(level), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 1).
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
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 333, 8.539871503859722, 51).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 333, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 333, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 333, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 12).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 333, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 27).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 333, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 333, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 333, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 333, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], [91, 100, 114, 157, 158]).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 91, -55.39754975868298, 54).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 91, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 91, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 34).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 91, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 16).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, -14340.873731565003, 13811).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 208).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 37).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 7227).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 6106).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 20).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 12).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 99).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 35).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 30).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 31).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1).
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
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 252, -7741.297036248223, 7445).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 252, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 252, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 2060).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 252, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 9).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 252, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 165).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 252, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 252, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 252, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 5028).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 252, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 16).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 252, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 121).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 252, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 252, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 30).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 300, -1.006044461655289, 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 300, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], [92, 101, 276, 302]).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 92, -175.41882554046094, 172).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 92, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 7).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 92, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 130).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 92, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 92, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 27).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, -12856.04509124134, 12436).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 5019).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 6076).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 23).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 16).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 10).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 20).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 30).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1204).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 18).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 3).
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
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245, -4405.552691086525, 3686).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 26).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 526).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 150).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 101).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 9).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 2385).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 443).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 19).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 6).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 10).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 2).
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
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 210, -4663.583953349279, 3828).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 210, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 2378).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 210, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 210, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 210, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 1430).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 210, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 210, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 9).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 210, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 1).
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
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 248, -1727.3673331229782, 1348).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 248, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 248, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 248, [bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 35).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 248, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 248, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 248, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 248, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 248, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 603).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 248, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 604).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 248, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 248, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 248, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 63).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 248, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 10).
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
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 184, -8724.046000699534, 7283).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 184, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 184, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 40).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 184, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 184, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 11).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 184, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 184, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 184, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 29).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 184, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 4232).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 184, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 184, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 2955).
flight:r_offered(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], [24, 25, 70, 127]).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 24, -10.682672905027198, 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 24, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 24, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 24, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25, -6385.070969101107, 5313).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 19).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 40).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 38).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1989).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 2071).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 7).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 33).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 19).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 542).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 533).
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
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, -13695.602818636977, 11547).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 11).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 33).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 6).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 77).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 113).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 3077).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 6380).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 12).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 50).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 30).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 772).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 972).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 306, -13.669280376845206, 12).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 306, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 10).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 306, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 306, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 335, -1.0885914435846662, 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 335, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], [149]).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 149, 536.5506008662483, 52).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 149, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 149, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 11).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 149, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 149, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 149, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 18).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 149, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 149, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 149, [bank_error(level), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 149, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 7).
flight:r_offered(al_x, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], [344]).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 344, 19.55624200407545, 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 344, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], [160, 171, 172]).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 160, -4.260591720714685, 4).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 160, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 160, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 171, -1313.2747709696655, 1246).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 171, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 161).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 171, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 14).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 171, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 16).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 171, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 171, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 171, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 171, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 889).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 171, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 126).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 171, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 7).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 171, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 25).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 171, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 171, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 2).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 172, -5.1851954552715815, 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 172, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 172, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 3).
flight:r_offered(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], [162, 279, 336]).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 162, -963.6846877616398, 915).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 162, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 571).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 162, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 18).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 162, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 317).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 162, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 162, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 7).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 279, -2.022662124773864, 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 279, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 2).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 336, -1.0552678573903032, 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 336, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], [18, 71, 161, 308]).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 18, -28.428523823892284, 27).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 18, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 18, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 18, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 18, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 16).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 18, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 18, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 18, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 71, -13.81669889983887, 13).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 71, [bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 71, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 71, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 8).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 71, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 71, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 161, -429.8930298446963, 411).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 161, [bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 161, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 176).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 161, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 216).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 161, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 161, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 161, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 161, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 9).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 161, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 308, -2.1499888603788633, 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 308, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 308, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], [369]).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 369, -73.27343676884426, 64).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 369, [bank_error(far_left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 369, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 369, [bank_error(left), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 369, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 24).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 369, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 369, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 33).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 369, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 369, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], [356]).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 356, -86.77797585798493, 75).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 356, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 32).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 356, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 43).
flight:r_offered(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], [355]).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 355, -63.70871044965398, 55).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 355, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 355, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 33).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 355, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 7).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 355, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 11).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 355, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 355, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 2).
flight:r_offered(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], [139, 179, 180]).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 139, -9.228152241230429, 7).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 139, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 7).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 179, -2.319644096769579, 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 179, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 180, -252.94398078753653, 240).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 180, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 180, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 180, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 123).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 180, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 180, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 111).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 180, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 2).
flight:r_offered(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], [56, 57]).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 56, -6.008855275656801, 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 56, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 56, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 56, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57, -273.27806086931423, 247).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 7).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 22).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 19).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57, [bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 156).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 26).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_offered(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], [54, 55, 173, 337]).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 54, -6.649336138371212, 6).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 54, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 54, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 5).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 55, -17.113891157561735, 15).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 55, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 55, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 55, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 7).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 173, -1.0854341580856446, 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 173, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 337, -204.25997302521967, 162).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 337, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 337, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 9).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 337, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 337, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 7).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 337, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 26).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 337, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 29).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 337, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 6).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 337, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 11).
flight:r_transition(al_x, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 337, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 72).
flight:r_offered(al_x, [bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], [378]).
flight:r_reward(al_x, [bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 378, -1.1078662919742925, 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 378, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 1).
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
flight:r_offered(al_x, [bank_error(level), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], [388]).
flight:r_reward(al_x, [bank_error(level), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 388, -1.439578745236405, 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 388, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], [389]).
flight:r_reward(al_x, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 389, 15.729091736895514, 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 389, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 389, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 389, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_offered(al_x, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], [383]).
flight:r_reward(al_x, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 383, -7.732384782964202, 6).
flight:r_transition(al_x, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 383, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 383, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 383, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_offered(al_x, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], [395]).
flight:r_reward(al_x, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 395, -27.559307523611356, 21).
flight:r_transition(al_x, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 395, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 9).
flight:r_transition(al_x, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 395, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 12).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], [33, 34, 241, 291]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 33, -973.4832048468556, 761).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 33, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 6).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 33, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 33, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 205).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 33, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 20).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 33, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 33, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 271).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 33, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 253).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 33, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 33, [terminal(end)], 3).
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
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 294, -367.47085833868806, 245).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 294, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 140).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 294, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 73).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 294, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 294, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 294, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 19).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 294, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 294, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 294, [terminal(end)], 1).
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
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 88, -1204.4746537961842, 803).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 88, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 104).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 88, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 154).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 88, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 88, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 88, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 233).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 88, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 303).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 88, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 88, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 88, [terminal(end)], 3).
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
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 332, -1268.9670925965, 846).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 332, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 419).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 332, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 8).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 332, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 332, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 341).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 332, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 69).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 332, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 332, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], [9, 51, 257, 284]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 9, -20.991011660635124, 14).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 9, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 5).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 9, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 9, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 9, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 3).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 51, -1247.5189062004645, 846).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 51, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 51, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 262).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 51, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 21).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 51, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 51, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 529).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 51, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 13).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 51, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 12).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 51, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 2).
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
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 11, -1111.2935172959023, 741).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 11, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 7).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 11, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 11, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 14).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 11, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 598).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 11, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 47).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 11, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 12).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 11, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 55).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 11, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 79, -13.5, 9).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 79, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 9).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], [90, 99, 105, 298]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 90, -66.70165975817396, 65).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 90, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 16).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 90, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 7).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 90, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 31).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 90, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 11).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 99, -12929.229707641787, 12478).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 99, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 99, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 6201).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 99, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 99, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 150).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 99, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 12).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 99, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 5981).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 99, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 99, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 6).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 99, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 99, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 108).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 99, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 12).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 99, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 1).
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
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, -17096.907751824157, 16560).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 10076).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 3936).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 138).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 9).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 42).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 19).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1140).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1101).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 58).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 12).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 108, -20.604675501765023, 20).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 108, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 108, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 108, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 12).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 108, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 307, -2.0353146900289767, 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 307, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 307, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], [1, 63, 64]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1, -5187.207888927349, 5059).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 17).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 9).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 4989).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 30).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 12).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 63, -399.910144306624, 390).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 63, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 10).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 63, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 13).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 63, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 363).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 63, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 63, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 63, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 2).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, -17564.353358563265, 17066).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 142).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 16).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 20).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 10).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 4188).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 5).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 11930).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 75).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 97).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 17).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 67).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 485).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], [217, 244, 250]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 217, -4.9945692558928965, 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 217, [bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 217, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 3).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 244, -1774.5547538136389, 1478).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 244, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 244, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 136).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 244, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1183).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 244, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 7).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 244, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 244, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 10).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 244, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 117).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 244, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 244, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 15).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 244, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 3).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 250, -5.002132431578289, 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 250, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 250, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 250, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], [76, 77, 247]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 76, -3188.969882180657, 2608).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 76, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 7).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 76, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 76, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 828).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 76, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 76, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 76, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 76, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 1754).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 76, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 7).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 76, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 4).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 77, -37.783565798125885, 31).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 77, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 77, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 16).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 77, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 11).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 77, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 3).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 247, -7.278210776241358, 6).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 247, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 247, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 3).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], [37, 61, 73]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37, -1093.145104520675, 901).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 27).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 19).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 9).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 815).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 7).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 15).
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
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 125, -5913.439767776513, 4932).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 125, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 125, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 10).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 125, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 2772).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 125, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 125, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 125, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 125, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 2138).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 183, -21.52011513311959, 18).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 183, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 6).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 183, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 11).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 183, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 273, -10.718148322521127, 9).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 273, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 273, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 273, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], [26, 130, 185]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, -6143.359745754238, 5211).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 13).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 59).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 84).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1634).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 2362).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 33).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 17).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 499).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 499).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 130, -12.855623730551347, 11).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 130, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 130, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 10).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 185, -7.849477306862912, 6).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 185, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 185, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_offered(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], [12, 13, 53]).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, -12595.086313587939, 10554).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 10).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 32).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 73).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 123).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 57).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 2222).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 5960).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 7).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 25).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 28).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 767).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1239).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 13, -998.690203392579, 831).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 13, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 13).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 13, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 13, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 791).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 13, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 23).
flight:r_reward(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 53, -77.80824247937315, 65).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 53, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 53, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 57).
flight:r_transition(al_x, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 53, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 6).
flight:r_offered(al_x, [bank_error(level), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], [373]).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 373, 97.5, 5).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 373, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 373, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 3).
flight:r_offered(al_x, [bank_error(level), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], [233]).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 233, 57.34713698805396, 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 233, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 233, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 233, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 233, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], [169, 170, 278]).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 169, -2.1177797200520136, 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 169, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 169, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 170, -458.9571465499318, 438).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 170, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 308).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 170, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 21).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 170, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 100).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 170, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 170, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 170, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 2).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 278, -2.0259442013798408, 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 278, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 2).
flight:r_offered(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], [163, 164, 192]).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 163, -5.202999739732666, 5).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 163, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 163, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 164, -7.237199273778511, 7).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 164, [bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 164, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 164, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 164, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 192, -715.4214922144557, 687).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 192, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 192, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 287).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 192, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 192, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 9).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 192, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 378).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 192, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 192, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 9).
flight:r_offered(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], [2, 65, 66, 319]).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2, -791.0925607755053, 771).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 13).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2, [bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 737).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 9).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 3).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 65, -63.59558678881099, 62).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 65, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 65, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 59).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 65, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 66, -46.25668041757389, 45).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 66, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 44).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 66, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 319, -135.8526528012751, 131).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 319, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 319, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 6).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 319, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 319, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 80).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 319, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 41).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 319, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 319, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], [351]).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 351, -102.9386500586743, 85).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 351, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 351, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 351, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 351, [bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 6).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 351, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 49).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 351, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 351, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 17).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 351, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 5).
flight:r_offered(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], [357]).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 357, -93.1107242586326, 79).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 357, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 19).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 357, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 357, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 42).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 357, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 17).
flight:r_offered(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], [342]).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 342, -12.796834682537487, 11).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 342, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 342, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 342, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 5).
flight:r_offered(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], [145]).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 145, -81.14177949996599, 71).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 145, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 145, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 145, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 67).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 145, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], [174, 175, 176]).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 174, -1.0883745025743867, 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 174, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 175, -1.0932758633158604, 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 175, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 176, -127.02507181714508, 128).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 176, [bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 176, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 176, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 176, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 176, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 176, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 19).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 176, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 11).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 176, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 176, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 68).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 176, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 12).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 176, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 6).
flight:r_offered(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], [82, 83, 178]).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 82, -75.75374352041736, 97).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 82, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 82, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 82, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 82, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 24).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 82, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 82, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 82, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 44).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 82, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 82, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 23).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 83, -1.0994319147711242, 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 83, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 178, -3.3880854932461744, 3).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 178, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 178, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 178, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], [400]).
flight:r_reward(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 400, 7.4614499582082665, 12).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 400, [bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 400, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 400, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 400, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 400, [bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 400, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 400, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 6).
flight:r_offered(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], [374]).
flight:r_reward(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 374, -1.0328354706948508, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 374, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], [253, 324]).
flight:r_reward(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 253, 49.91470927697823, 11).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 253, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 253, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 253, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 253, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 253, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 2).
flight:r_reward(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 324, -1.0702291896316505, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 324, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], [62]).
flight:r_reward(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 62, -8.820828502361502, 7).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 62, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 6).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 62, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], [47, 78, 325]).
flight:r_reward(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 47, 31.516973993058485, 8).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 47, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 47, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 47, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 47, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 47, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 78, -1.4138484759891639, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 78, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 325, -1.5, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 325, [bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], [391]).
flight:r_reward(al_x, [bank_error(right), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 391, -3.609724028543455, 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 391, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 391, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 391, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], [415]).
flight:r_reward(al_x, [bank_error(right), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 415, -1.230342704705642, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 415, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 1).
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
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 295, -1559.9909789804162, 1334).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 295, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 13).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 295, [bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 295, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 231).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 295, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 295, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 1046).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 295, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 19).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 295, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 295, [terminal(end)], 22).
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
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 240, -62.93285570492556, 42).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 240, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 240, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 240, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 12).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 240, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 17).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 240, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 240, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 8).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], [86, 87, 243]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 86, -212.97820014962736, 156).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 86, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 6).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 86, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 86, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 86, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 86, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 47).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 86, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 91).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 86, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 86, [terminal(end)], 2).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 87, -12.0, 8).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 87, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 87, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 6).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 243, -11.995330877100738, 8).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 243, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 243, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 243, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 243, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], [263, 269, 331]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 263, -1514.9671396162632, 1010).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 263, [bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 263, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 447).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 263, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 263, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 552).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 263, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 5).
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
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 285, -2720.873467411886, 1814).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 285, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 26).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 285, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 13).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 285, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 1267).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 285, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 475).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 285, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 21).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 285, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], [268, 329, 330]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 268, -7.498675225604538, 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 268, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 268, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 268, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 329, -2650.3461871699474, 1767).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 329, [bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 7).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 329, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 42).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 329, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 47).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 329, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 329, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 417).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 329, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1211).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 329, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 329, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 36).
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
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 301, -4783.288013849357, 4601).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 301, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 301, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 1120).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 301, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 28).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 301, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 12).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 301, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 301, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 301, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 3287).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 301, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 118).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 301, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 6).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 301, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 301, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 13).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 301, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 11).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 301, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], [95, 96, 109, 116, 159]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 95, -34.69056271793782, 34).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 95, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 95, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 21).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 95, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 10).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 96, -44.82603331827399, 44).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 96, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 96, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 22).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 96, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 18).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 109, -6389.500864718354, 6149).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 109, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 840).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 109, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 10).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 109, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 109, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 4953).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 109, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 210).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 109, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 99).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 109, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 109, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 12).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 109, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 109, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 16).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 109, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 109, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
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
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, -3203.210508697245, 3092).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 1017).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 764).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 43).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 7).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 233).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1004).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 9).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 275, -45.97763636220906, 45).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 275, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 275, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 40).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 299, -4.178658336595488, 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 299, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 299, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 3).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], [216, 251]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 216, -4572.342362546314, 3813).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 216, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 216, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 216, [bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 9).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 216, [bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 95).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 216, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 9).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 216, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 144).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 216, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1317).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 216, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 216, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 13).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 216, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 163).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 216, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 2051).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 216, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 4).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 251, -1.0996938735806823, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 251, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], [211, 212, 222, 229]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 211, -8836.54303016799, 7276).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 211, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 211, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 1889).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 211, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 6).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 211, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 211, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 13).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 211, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 5348).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 211, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 211, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 8).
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
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 223, -119.82905241098103, 100).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 223, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 223, [bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 223, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 9).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 223, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 223, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 17).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 223, [bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 7).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 223, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 223, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 223, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 33).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 223, [bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 27).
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
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 128, -2590.2113762156587, 2109).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 128, [bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 14).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 128, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 8).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 128, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1437).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 128, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 128, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 6).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 128, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 643).
flight:r_offered(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], [131, 134, 150, 153, 186]).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 131, -8.23109206847681, 7).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 131, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 131, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 131, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 131, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 3).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 134, -3.2745088576732915, 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 134, [bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 134, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 150, -1665.2805862827406, 1386).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 150, [bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 10).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 150, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 150, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 66).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 150, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 150, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 150, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 150, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 21).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 150, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 150, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 52).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 150, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1231).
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
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 15, -9245.311578041537, 7677).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 15, [bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 15, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 15, [bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 15, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1052).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 15, [bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 499).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 15, [bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 15, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 10).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 15, [bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 80).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 15, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 1403).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 15, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 4627).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 69, -4.797947777130478, 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 69, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 69, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 3).
flight:r_reward(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 188, -8.686017717504948, 7).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 188, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 188, [bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 4).
flight:r_offered(al_x, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], [362]).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 362, 1438.5, 147).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 362, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 10).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 362, [bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 362, [bank_error(level), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 362, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 67).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 362, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 362, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 62).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 362, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(inc)], [401]).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(inc)], 401, -1.5, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(inc)], 401, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], [409]).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 409, 39.0, 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 409, [bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 2).
flight:r_offered(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], [168, 277]).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 168, -609.8064085466485, 641).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 168, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 168, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 168, [bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 168, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 168, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 220).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 168, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 168, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 26).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 168, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 168, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 364).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 168, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 8).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 168, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 15).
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
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197, -1553.242624628943, 1533).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197, [bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197, [bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197, [bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 63).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 14).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197, [bank_error(right), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 1137).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 217).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 83).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 5).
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
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 167, -462.35610262851316, 444).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 167, [bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 167, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 167, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 167, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 167, [bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 167, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 167, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 167, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 167, [bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 167, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 207).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 167, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 204).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 167, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 167, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 7).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 167, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 11).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 318, -1.029709655709764, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 318, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], [43, 343]).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 43, -447.2474754619089, 366).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 43, [bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 43, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 43, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 8).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 43, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 43).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 43, [bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 22).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 43, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 43, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 31).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 43, [bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 43, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 257).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 343, -1.2835455081088658, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 343, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], [320, 321]).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 320, -1.1158850599823216, 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 320, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 321, -119.7406988962832, 101).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 321, [bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 321, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 321, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 17).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 321, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 321, [bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 321, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 37).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 321, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 40).
flight:r_offered(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], [41, 42]).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 41, -3.3236837655754936, 3).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 41, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 41, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 2).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 42, -221.71404360164925, 181).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 42, [bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 42, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 7).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 42, [bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 25).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 42, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 42, [bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 42, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 34).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 42, [bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 108).
flight:r_offered(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], [138]).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 138, -65.69386976340463, 58).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 138, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 6).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 138, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 138, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 33).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 138, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 18).
flight:r_offered(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], [142, 143, 230]).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 142, -2.3384276695800335, 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 142, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 142, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 143, -232.38150324887695, 205).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 143, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 143, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 143, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 143, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 143, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 10).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 143, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 9).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 143, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 15).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 143, [bank_error(right), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 143, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 104).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 143, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 57).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 230, -2.4622565151802354, 2).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 230, [bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 230, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 1).
flight:r_offered(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], [177]).
flight:r_reward(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 177, -143.72867710156504, 115).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 177, [bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 6).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 177, [bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 5).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 177, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 177, [bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 10).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 177, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 4).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 177, [bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 34).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 177, [bank_error(right), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 1).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 177, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 11).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 177, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 42).
flight:r_transition(al_x, [bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 177, [terminal(no_action)], 1).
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
flight:r_reward(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 138, -6.424149606188001, 5).
flight:r_transition(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 138, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 138, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 3).
flight:r_offered(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], [199]).
flight:r_reward(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 199, 204.9647297352437, 35).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 199, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 20).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 199, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 199, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 8).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 199, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 4).
flight:r_offered(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], [79, 139, 161, 172]).
flight:r_reward(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 79, 39.75179922895572, 2).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 79, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 79, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 139, 477.6254655483755, 82).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 139, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 4).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 139, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 50).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 139, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 139, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 139, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 13).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 139, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 9).
flight:r_reward(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 161, 18.151528505467716, 2).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 161, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 161, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 172, -1.5, 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 172, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], [198]).
flight:r_reward(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 198, 1299.7096777715587, 187).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 198, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 109).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 198, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 198, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 45).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 198, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 29).
flight:r_offered(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], [42, 152]).
flight:r_reward(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 42, 151.60829860960584, 12).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 42, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 42, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 42, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 42, [terminal(trace_end)], 2).
flight:r_reward(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 152, 1517.1688727377707, 256).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 152, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 17).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 152, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 150).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 152, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 7).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 152, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 45).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 152, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 6).
flight:r_transition(el_x, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 152, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 31).
flight:r_offered(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], [82, 106, 124, 191]).
flight:r_reward(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 82, 17.671221781392543, 3).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 82, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 82, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 82, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 106, -1.0664111526053275, 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 106, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 124, -3.1035657191364607, 3).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 124, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 124, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 124, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 191, -1.063960901336202, 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 191, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], [210]).
flight:r_reward(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 210, 15.678744965331546, 5).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 210, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 210, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 210, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 210, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 1).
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
flight:r_reward(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 188, -6.35220565816973, 6).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 188, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 188, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 4).
flight:r_offered(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], [204]).
flight:r_reward(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 204, -2.1270634154193884, 2).
flight:r_transition(el_x, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 204, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 2).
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
flight:r_reward(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 189, 44.29848949646694, 31).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 189, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 17).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 189, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 9).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 189, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 189, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 189, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 3).
flight:r_offered(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], [41, 85, 150, 151]).
flight:r_reward(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41, 144.5511980332222, 104).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 40).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 48).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 6).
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
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 164, -771.9337073818274, 705).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 164, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 260).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 164, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 53).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 164, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 131).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 164, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 17).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 164, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 190).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 164, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 22).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 164, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 164, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 18).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 164, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 164, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 9).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 164, [terminal(end)], 1).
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
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 34, -120.58163401577873, 111).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 34, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 34, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 24).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 34, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 33).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 34, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 42).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 34, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 9).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 34, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 2).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 62, -67.53619104696534, 62).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 62, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 19).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 62, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 14).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 62, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 21).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 62, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 62, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, -9143.101074959639, 8467).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 25).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 4296).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 8).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 1559).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 13).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 2266).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 238).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 43).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 6).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, [terminal(end)], 2).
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
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 74, -4504.006042128621, 3975).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 74, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 56).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 74, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 8).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 74, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 2827).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 74, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 102).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 74, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 557).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 74, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 27).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 74, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 74, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 74, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 74, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 365).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 74, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 74, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 9).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 74, [terminal(end)], 1).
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
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, -6649.940726055434, 6242).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 95).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 71).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 2691).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 20).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 690).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 33).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 2599).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 25).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, [terminal(end)], 2).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, -127.83923947612784, 117).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 18).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 51).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 35).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 8).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 2).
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
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 120, -1492.1070014408172, 1312).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 120, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 110).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 120, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 120, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 665).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 120, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 33).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 120, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 360).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 120, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 23).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 120, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 11).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 120, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 120, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 91).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 120, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 6).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 120, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 120, [terminal(end)], 2).
flight:r_offered(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], [33, 60, 76, 87, 158]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33, -140.33592595795264, 129).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 30).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 32).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 52).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 12).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 2).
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
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, -4618.929041216035, 4295).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 10).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 630).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 30).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 1795).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 15).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1025).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 8).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 716).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 43).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, [terminal(end)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 158, -7.728815881993443, 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 158, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 158, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 158, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], [88, 89]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 88, -656.444445719127, 480).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 88, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 88, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 88, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 137).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 88, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 88, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 97).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 88, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 88, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 223).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 88, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 5).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 89, -1.2638153346201293, 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 89, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], [72, 97, 134, 181]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 72, -3.936840904922538, 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 72, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 72, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 72, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 97, -7.876009721901599, 6).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 97, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 97, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 97, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 97, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 134, -5.2738234359288425, 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 134, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 134, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 181, -244.78608225749508, 180).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 181, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 181, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 14).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 181, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 55).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 181, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 181, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 44).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 181, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 181, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 53).
flight:r_offered(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], [47, 90, 136]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 47, -3801.413523654879, 2843).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 47, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 180).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 47, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 6).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 47, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 8).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 47, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 47, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 46).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 47, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 47, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 1864).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 47, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 9).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 47, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 721).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 47, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 7).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 90, -7.581764918773762, 6).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 90, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 90, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 90, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 136, -4.985232567456802, 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 136, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 136, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 2).
flight:r_offered(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], [73, 135, 182, 183]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73, -457.65769758836626, 343).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 20).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 15).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 39).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 179).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 11).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 73).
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
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 159, -2504.6538950005634, 1851).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 159, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 52).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 159, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 159, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 239).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 159, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 159, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 827).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 159, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 14).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 159, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 698).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 159, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 7).
flight:r_offered(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], [43, 44, 45, 133]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 43, -6.333808834303153, 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 43, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 43, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 43, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 2).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 44, -420.8108805236391, 312).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 44, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 44, [distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 18).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 44, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 19).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 44, [distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 86).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 44, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 10).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 44, [distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 91).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 44, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 10).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 44, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 75).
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
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 177, -7409.492378836448, 5043).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 177, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 1505).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 177, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 276).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 177, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 1063).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 177, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 114).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 177, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 1862).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 177, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 197).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 177, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 13).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 177, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 177, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 177, [terminal(end)], 9).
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
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 186, -14044.702957894024, 9418).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 186, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 90).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 186, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 2941).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 186, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 86).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 186, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 3023).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 186, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 87).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 186, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 3170).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 186, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 16).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 186, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 186, [terminal(end)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], [96]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, -33862.636596365395, 23272).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 36).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 22).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 1290).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 126).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 15103).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 488).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 5819).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 254).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 15).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 10).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 11).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 64).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, [terminal(end)], 28).
flight:r_offered(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], [176]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, -79431.04762097326, 53164).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 24).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 72).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 2811).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 897).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 41135).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 181).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 7704).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 11).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 13).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 8).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 12).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 265).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, [distance_goal(near), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, [terminal(end)], 11).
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
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 178, -18589.636702423657, 12755).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 178, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 1992).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 178, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 224).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 178, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 5442).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 178, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 218).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 178, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 4621).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 178, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 227).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 178, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 17).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 178, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 6).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 178, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 178, [terminal(end)], 7).
flight:r_offered(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], [173]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 173, -24478.958663044137, 16421).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 173, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 96).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 173, [distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 3041).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 173, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 227).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 173, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 8040).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 173, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 144).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 173, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 4851).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 173, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 20).
flight:r_transition(el_x, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 173, [terminal(end)], 2).
flight:r_offered(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], [24, 55, 111, 112, 125]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, -2745.089452453526, 2678).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 173).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 17).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 8).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 1024).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 54).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 333).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 10).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 976).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 43).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 20).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 10).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, [terminal(end)], 8).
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
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, -932.8720318847866, 918).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 12).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 250).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 294).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 346).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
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
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, -17613.364080716838, 17101).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 10).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 2638).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 77).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 46).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 8300).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 22).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1654).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 44).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 4203).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 33).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 6).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 17).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, [terminal(end)], 2).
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
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, -4820.103199875706, 4708).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 10).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 352).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 19).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 2675).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 38).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1237).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 20).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 328).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 18).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, [terminal(end)], 7).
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
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 7, -825.2231696500074, 814).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 7, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 6).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 7, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 7, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 258).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 7, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 235).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 7, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 308).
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
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, -18781.32839672378, 18443).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 77).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 17).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 23).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 2980).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 119).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 10575).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 41).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 4314).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 207).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 17).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 8).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 47).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 11).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, [terminal(end)], 4).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 102, -2.048212736096333, 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 102, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 2).
flight:r_offered(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], [25, 28, 70, 110]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, -4363.056245480015, 4263).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 66).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 9).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 1014).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 48).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 1138).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 14).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1799).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 33).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 106).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 21).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, [terminal(end)], 7).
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
flight:r_reward(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, -13314.716113240547, 13015).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 654).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 42).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 39).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5293).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 22).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 2718).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 35).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 4082).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 70).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 9).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 21).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 6).
flight:r_transition(el_x, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 18).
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
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 153, -1321.9951302643453, 1159).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 153, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 9).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 153, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 153, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 19).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 153, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 153, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 153, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 296).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 153, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 24).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 153, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 268).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 153, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 14).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 153, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 483).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 153, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 37).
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
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 52, -60.487002520792565, 55).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 52, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 52, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 52, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 22).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 52, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 7).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 52, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 17).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 107, -3.1494181720532337, 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 107, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 107, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 141, -1.067954253287273, 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 141, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 187, -1455.7691496112795, 1281).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 187, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 11).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 187, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 187, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 142).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 187, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 11).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 187, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 25).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 187, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 397).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 187, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 21).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 187, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 267).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 187, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 23).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 187, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 381).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 187, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], [19, 23, 81]).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 19, -8721.629040528458, 7516).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 19, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 344).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 19, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 19, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 22).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 19, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 20).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 19, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 12).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 19, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 309).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 19, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 21).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 19, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 4978).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 19, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 22).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 19, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 1752).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 19, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 34).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 19, [terminal(end)], 1).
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
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, -2696.956555233496, 2355).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 88).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 105).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 21).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 12).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 346).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 31).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1053).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 33).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 647).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 4).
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
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, -4334.902637230082, 3770).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 81).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 6).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 39).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 11).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 463).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 29).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 1719).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 25).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 1351).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 37).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, [terminal(end)], 2).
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
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, -2238.1410322274405, 1974).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 42).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 112).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 9).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 21).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 438).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 49).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 637).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 28).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 625).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, [terminal(end)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 140, -3.405769833818697, 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 140, [distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 140, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 140, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 142, -3.395549489055215, 3).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 142, [distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 142, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 2).
flight:r_offered(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(banked)], [201]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 201, -20.458894623874425, 17).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 201, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 11).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 201, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 201, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 201, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], [103, 128, 166, 167, 184]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 103, -15.27095317355858, 14).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 103, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 103, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 103, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 103, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 103, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 103, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 103, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 128, -560.5513625177094, 492).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 128, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 128, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 128, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 128, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 295).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 128, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 32).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 128, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 128, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 110).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 128, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 33).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 128, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 128, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 3).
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
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 168, -96.42356824649073, 90).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 168, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 29).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 168, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 22).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 168, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 20).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 168, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 19).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 170, -3.1777641395757614, 3).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 170, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 170, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], [130, 131]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 130, -1.0460673440664763, 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 130, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 131, -6.989600484355735, 6).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 131, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 131, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 131, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_offered(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], [129, 137, 160, 169]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 129, -218.06574232090574, 198).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 129, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 129, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 96).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 129, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 24).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 129, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 129, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 61).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 129, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 129, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 11).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 129, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 137, -4.286923256875252, 4).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 137, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 137, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 3).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 160, -5.302742758432297, 5).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 160, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 160, [distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 160, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 160, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 169, -1.1128433705862548, 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 169, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], [203]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 203, -37.484161360051004, 25).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 203, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 11).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 203, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 14).
flight:r_offered(el_x, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], [171]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 171, -317.9002139627145, 225).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 171, [distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 25).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 171, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 11).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 171, [distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 189).
flight:r_offered(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], [196]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 196, -9.159138642441846, 7).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 196, [distance_goal(near), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 196, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 196, [distance_goal(near), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], [193]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 193, -1927.9542951889014, 1310).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 193, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 31).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 193, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 193, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 28).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 193, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 193, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 141).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 193, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 193, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 18).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 193, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 4).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 193, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 193, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 193, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 1026).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 193, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 55).
flight:r_offered(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], [192]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 192, -5880.0836409866815, 3996).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 192, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 9).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 192, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 68).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 192, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 7).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 192, [distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 192, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 8).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 192, [distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 77).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 192, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 4).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 192, [distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 9).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 192, [distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 192, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 8).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 192, [distance_goal(near), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 192, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 192).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 192, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 3540).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 192, [distance_goal(near), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 33).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 192, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_offered(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(std), plane_bank(level)], [195]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 195, -63.63833409890769, 47).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 195, [distance_goal(near), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 195, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 32).
flight:r_transition(el_x, [distance_goal(near), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 195, [distance_goal(near), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 12).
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
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, -574.2598124606914, 560).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, [distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 36).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 178).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 139).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 189).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 11).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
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
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 115, -21.376821515571674, 21).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 115, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 115, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 10).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 115, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 6).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 115, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 115, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_offered(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], [13, 16, 38, 64]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13, -1025.085649301566, 998).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 5).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 136).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 3).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 446).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 284).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 114).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 5).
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
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 123, -15.261799822620866, 15).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 123, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 123, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 6).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 123, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 5).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 123, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 123, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 1).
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
flight:r_reward(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, -801.9607054680209, 783).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, [distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, [distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, [distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, [distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 17).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, [distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 148).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, [distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 305).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 250).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 54).
flight:r_transition(el_x, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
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
flight:r_offered(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(banked)], [202]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 202, -4.397000846400047, 4).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 202, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 202, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 3).
flight:r_offered(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], [117, 144]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 117, -5.259021112145449, 5).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 117, [distance_goal(close), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 117, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 117, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 2).
flight:r_reward(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 144, -311.2145558612234, 284).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 144, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 144, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 12).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 144, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 144, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 64).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 144, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 144, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 112).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 144, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 92).
flight:r_offered(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], [116]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 116, -167.9075370180642, 163).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 116, [distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 116, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 17).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 116, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 116, [distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 116, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 11).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 116, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 96).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 116, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 16).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 116, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 14).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 116, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 116, [terminal(no_action)], 1).
flight:r_offered(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], [39, 71, 84, 149]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, -1824.4649773797473, 1606).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 36).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, [distance_goal(close), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 5).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 88).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 7).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 120).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 31).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 912).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 7).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 396).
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
flight:r_reward(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 119, -35.538336886258456, 32).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 119, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 119, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 119, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 13).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 119, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 6).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 119, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 8).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 119, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 2).
flight:r_offered(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], [86, 143, 148]).
flight:r_reward(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 86, -811.669248669457, 731).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 86, [distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 86, [distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 4).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 86, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 18).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 86, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 86, [distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 3).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 86, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 86, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 97).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 86, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 11).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 86, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 366).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 86, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 2).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 86, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 224).
flight:r_reward(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 143, -4.2555523377402125, 4).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 143, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 143, [distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 143, [distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 143, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 1).
flight:r_reward(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 148, -1.0498725389515016, 1).
flight:r_transition(el_x, [distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 148, [distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 1).
