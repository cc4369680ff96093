%  The estimated r-MDP of domain module flight (al: 120 r-states, 307 pairs, 56042 steps, el: 13 r-states, 37 pairs, 56042 steps), counted by pyrelrl from:
%    5 demonstration episodes: traces/00_pid.jsonl, traces/01_pid-noisy.jsonl, traces/02_pid-laggy.jsonl, traces/03_novice.jsonl, traces/04_pid.jsonl
%    100 greedy episodes of the policy (evaluation seed 0), in its training environment (config.toml)
%  r_transition(Kind, RState, Id, NextRState, Count), r_reward(Kind, RState, Id, Sum,
%  Count), r_offered(Kind, RState, Ids); [terminal(Outcome)] is how an episode ended.
%  After load.pl: relrl:r_transition_probability(Module, Kind, RState, Id, Next, P),
%  relrl:explain(Module, Kind, State, Why).
:- dynamic flight:r_transition/5, flight:r_reward/5, flight:r_offered/3.
:- multifile flight:r_transition/5, flight:r_reward/5, flight:r_offered/3.

flight:r_offered(al, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], [300, 329]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 300, 20.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 300, [terminal(trace_end)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 329, 20.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 329, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], [102]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 102, 100.0, 5).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 102, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 102, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 102, [terminal(trace_end)], 2).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], [216]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 216, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 216, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], [217]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 217, 20.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 217, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], [31, 310]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 31, 180.0, 9).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 31, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 31, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 31, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 310, 20.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 310, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], [198]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 198, 19.0, 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 198, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 198, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], [8, 10, 327]).
flight:r_reward(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 8, 26.0, 16).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 8, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 11).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 8, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 8, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 8, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 10, 36.0, 6).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 10, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 10, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 10, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 10, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 10, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 327, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 327, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], [290, 291]).
flight:r_reward(al, [distance_goal(close), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 290, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 290, [distance_goal(close), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 291, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 291, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], [321, 323]).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 321, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 321, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 323, 20.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 323, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], [299, 328]).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 299, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 299, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 328, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 328, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], [61]).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 61, 67.0, 17).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 61, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 61, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 8).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 61, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 61, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 61, [terminal(trace_end)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], [64, 104]).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 64, -5.0, 5).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 64, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 64, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 104, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 104, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], [27, 42, 307]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 27, 14.0, 7).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 27, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 27, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 27, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 27, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 42, 39.0, 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 42, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 42, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 42, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 307, 16.0, 5).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 307, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 307, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 307, [terminal(trace_end)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], [215]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 215, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 215, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], [197]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 197, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 197, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], [75, 308]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 75, 34.0, 8).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 75, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 75, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 75, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 308, -2.0, 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 308, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 308, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], [29, 30, 292, 303]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 29, 14.0, 7).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 29, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 29, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 29, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 30, -7.0, 7).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 30, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 30, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 30, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 4).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 292, 20.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 292, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 303, 18.0, 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 303, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 303, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], [47, 48, 220, 221, 254]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 47, -762.0, 762).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 47, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 668).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 47, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 88).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 47, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 47, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 48, -26.0, 26).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 48, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 22).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 48, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 4).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 220, -38.0, 38).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 220, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 38).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 221, -42.0, 42).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 221, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 26).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 221, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 221, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 11).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 254, -16.0, 16).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 254, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 16).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], [222, 223, 256, 257, 259]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 222, -493.0, 493).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 222, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 421).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 222, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 71).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 222, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 223, -25.0, 25).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 223, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 17).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 223, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 223, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 256, -22.0, 22).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 256, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 21).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 256, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 257, -15.0, 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 257, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 257, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 257, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 259, -8.0, 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 259, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 259, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 259, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], [49, 50, 94, 111, 255]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 49, -740.0, 740).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 49, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 49, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 726).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 49, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 12).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 50, -88.0, 88).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 50, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 50, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 85).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 94, -500.0, 500).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 94, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 75).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 94, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 417).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 94, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 94, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 7).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 111, -9.0, 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 111, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 111, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 111, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 255, -15.0, 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 255, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 255, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 3).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], [253]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 253, -79.0, 79).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 253, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 63).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 253, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 16).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], [251, 252, 296]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 251, -2.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 251, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 252, -39.0, 39).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 252, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 252, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 21).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 252, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 16).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 296, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 296, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], [297]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 297, -17.0, 17).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 297, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 297, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 297, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], [44]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 44, -32.0, 32).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 44, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 44, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 24).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], [219]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 219, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 219, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], [43, 325]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 43, -3.0, 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 43, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 43, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 325, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 325, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], [45, 46, 78, 110]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 45, -255.0, 255).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 45, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 92).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 45, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 159).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 45, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 45, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 46, -7.0, 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 46, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 46, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 78, -7.0, 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 78, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 78, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 110, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 110, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], [218, 224, 298]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 218, -2.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 218, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 218, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 224, -232.0, 232).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 224, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 224, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 150).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 224, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 79).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 298, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 298, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], [258, 314]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 258, -6.0, 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 258, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 258, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 314, -423.0, 423).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 314, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 314, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 314, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 66).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 314, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 350).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 314, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], [77]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 77, -89.0, 89).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 77, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 21).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 77, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 77, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 64).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], [76, 311, 312]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 76, -13.0, 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 76, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 76, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 76, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 311, -10.0, 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 311, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 311, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 6).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 312, -5.0, 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 312, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 5).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], [93]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 93, -2.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 93, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], [278, 279, 280, 281, 284]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 278, -20.0, 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 278, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 278, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 279, -14.0, 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 279, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 279, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 279, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 280, -12.0, 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 280, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 280, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 280, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 281, -3.0, 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 281, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 281, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 284, -11.0, 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 284, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 11).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], [15, 68, 83, 275, 276]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 15, -40.0, 40).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 15, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 33).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 15, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 15, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 68, -27.0, 27).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 68, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 68, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 8).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 83, -19.0, 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 83, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 19).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 275, -385.0, 313).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 275, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 300).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 275, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 275, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 275, [terminal(crash)], 8).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 276, -16.0, 16).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 276, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 276, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 276, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 3).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], [17, 18, 106, 277, 285]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 17, -244.0, 244).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 17, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 236).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 17, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 8).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 18, -95.0, 95).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 18, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 18, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 90).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 18, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 106, -18.0, 18).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 106, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 106, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 16).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 277, -9.0, 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 277, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 277, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 277, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 285, -5.0, 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 285, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 285, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 3).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], [353]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 353, -14.0, 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 353, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 353, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 353, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], [12]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 12, -52.0, 52).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 12, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 25).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 12, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 24).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 12, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 12, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], [11, 272, 274, 331]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 11, -13.0, 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 11, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 11, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 11, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 272, -2.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 272, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 274, -2.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 274, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 331, -2.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 331, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 331, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], [65]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 65, -11.0, 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 65, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 65, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 65, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 6).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], [66]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 66, -9.0, 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 66, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 66, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], [105]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 105, -8.0, 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 105, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 105, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 105, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 105, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], [282, 332]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 282, -14.0, 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 282, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 282, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 282, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 282, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 282, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 332, -12.0, 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 332, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 332, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 332, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 332, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 332, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], [13, 14, 67]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 13, -44.0, 44).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 13, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 13, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 35).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 14, -171.0, 171).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 14, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 17).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 14, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 14, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 142).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 14, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 14, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 14, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 7).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 67, -2.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 67, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], [283, 294, 333]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 283, -8.0, 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 283, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 283, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 283, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 4).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 294, -2.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 294, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 294, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 333, -26.0, 26).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 333, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 333, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 333, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], [130]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 130, -385.0, 385).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 130, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 245).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 130, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 130, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 129).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 130, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 130, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], [137]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 137, -324.0, 324).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 137, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 178).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 137, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 145).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 137, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], [131]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 131, -151.0, 151).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 131, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 134).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 131, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 131, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 131, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], [138]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 138, -184.0, 184).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 138, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 145).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 138, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 33).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 138, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 138, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 5).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], [133]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 133, -62.0, 62).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 133, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 133, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 32).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 133, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 133, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 133, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 133, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], [134]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 134, -50.0, 50).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 134, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 27).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 134, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 134, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 134, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], [112, 116, 123, 177, 205]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 112, -91.0, 91).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 112, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 52).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 112, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 23).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 112, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 112, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 116, -695.0, 695).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 116, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 349).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 116, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 116, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 120).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 116, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 116, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 116, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 200).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 116, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 116, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 11).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 123, -22.0, 22).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 123, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 123, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 123, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 123, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 177, -24.0, 24).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 177, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 177, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 177, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 177, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 177, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 205, -3.0, 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 205, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 205, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], [113, 114, 115, 119]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 113, -51.0, 51).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 113, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 42).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 113, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 113, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 7).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 114, -479.0, 479).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 114, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 239).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 114, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 73).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 114, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 150).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 114, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 114, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 114, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 115, -12.0, 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 115, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 115, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 8).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 119, -65.0, 65).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 119, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 37).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 119, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 28).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], [1, 80, 81, 206, 271]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, -3977.0, 3977).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 3921).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 31).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 80, -419.0, 419).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 80, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 80, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 392).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 80, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 80, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 80, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 81, -341.0, 341).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 81, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 26).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 81, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 310).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 81, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 81, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 81, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 206, -10.0, 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 206, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 206, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 5).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 271, -369.0, 369).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 271, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 146).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 271, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 171).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 271, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 22).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 271, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 271, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 271, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 271, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 271, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], [117, 124, 128, 129, 245]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 117, -26.0, 26).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 117, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 117, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 117, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 117, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 124, -34.0, 34).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 124, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 124, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 124, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 124, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 16).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 124, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 124, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 128, -21.0, 21).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 128, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 128, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 128, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 129, -671.0, 671).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 129, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 119).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 129, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 521).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 129, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 129, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 30).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 245, -6.0, 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 245, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 245, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 245, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], [125, 268, 269, 270]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 125, -65.0, 65).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 125, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 26).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 125, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 37).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 125, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 125, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 268, -13.0, 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 268, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 268, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 5).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 269, -1207.0, 1207).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 269, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 21).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 269, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 269, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 922).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 269, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 211).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 269, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 269, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 32).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 269, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 15).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 270, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 270, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], [55, 99, 100, 118]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 55, -564.0, 564).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 55, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 55, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 549).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 99, -600.0, 600).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 99, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 99, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 24).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 99, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 99, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 129).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 99, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 354).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 99, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 99, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 99, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 56).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 99, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 15).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 100, -23.0, 23).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 100, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 100, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 22).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 118, -45.0, 45).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 118, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 118, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 118, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 17).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 118, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 21).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], [122, 203, 204]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 122, -98.0, 98).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 122, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 31).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 122, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 122, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 51).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 122, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 122, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 11).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 203, -7.0, 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 203, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 203, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 203, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 204, -1138.0, 1138).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 204, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 136).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 204, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 204, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 586).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 204, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 69).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 204, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 204, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 204, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 58).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 204, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 204, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 260).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 204, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 15).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], [120, 126, 127, 132, 142]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 120, -50.0, 50).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 120, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 120, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 28).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 120, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 9).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 126, -16.0, 16).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 126, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 16).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 127, -1381.0, 1381).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 127, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 127, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 127, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 544).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 127, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 726).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 127, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 127, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 127, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 82).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 132, -28.0, 28).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 132, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 132, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 132, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 142, -22.0, 22).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 142, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 22).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], [24, 86, 87, 121]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 24, -660.0, 660).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 24, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 24, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 24, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 638).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 86, -104.0, 104).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 86, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 86, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 86, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 86, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 89).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 86, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 86, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 87, -44.0, 44).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 87, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 87, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 42).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 121, -1004.0, 1004).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 121, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 62).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 121, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 121, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 549).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 121, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 147).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 121, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 121, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 17).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 121, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 121, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 202).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 121, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 21).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], [230, 231, 232, 234, 260]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 230, -8.0, 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 230, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 8).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 231, -11.0, 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 231, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 11).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 232, -13.0, 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 232, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 232, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 5).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 234, -189.0, 189).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 234, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 234, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 157).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 234, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 26).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 260, -6.0, 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 260, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 260, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 3).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], [53, 96, 225, 226, 261]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 53, -32.0, 32).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 53, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 22).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 53, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 53, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 96, -26.0, 26).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 96, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 22).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 96, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 225, -20.0, 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 225, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 17).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 225, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 226, -207.0, 207).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 226, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 226, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 226, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 226, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 79).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 226, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 115).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 226, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 226, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 261, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 261, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], [51, 52, 95, 233, 262]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 51, -351.0, 351).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 51, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 51, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 51, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 339).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 51, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 7).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 52, -417.0, 417).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 52, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 52, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 52, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 52, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 134).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 52, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 260).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 52, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 52, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 12).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 95, -29.0, 29).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 95, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 95, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 26).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 233, -9.0, 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 233, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 233, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 233, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 262, -2.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 262, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 262, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], [239]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 239, -67.0, 67).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 239, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 33).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 239, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 34).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], [238, 241, 246]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 238, -40.0, 40).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 238, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 238, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 238, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 19).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 241, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 241, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 246, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 246, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], [335]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 335, -19.0, 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 335, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 19).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], [229, 240, 264, 265, 266]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 229, -173.0, 173).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 229, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 229, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 229, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 28).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 229, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 134).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 240, -7.0, 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 240, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 240, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 240, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 264, -6.0, 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 264, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 6).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 265, -4.0, 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 265, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 265, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 265, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 266, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 266, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], [227, 235, 236, 237, 263]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 227, -6.0, 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 227, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 227, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 235, -134.0, 134).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 235, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 235, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 115).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 236, -19.0, 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 236, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 236, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 18).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 237, -10.0, 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 237, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 237, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 237, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 5).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 263, -26.0, 26).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 263, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 16).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 263, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 10).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], [54, 97, 98, 228, 267]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 54, -590.0, 590).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 54, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 54, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 54, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 54, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 576).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 97, -79.0, 79).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 97, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 97, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 73).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 98, -31.0, 31).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 98, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 98, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 98, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 28).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 228, -6.0, 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 228, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 228, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 267, -23.0, 23).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 267, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 16).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 267, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 7).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], [244]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 244, -6.0, 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 244, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 244, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], [242]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 242, -5.0, 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 242, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 242, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 242, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], [243]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 243, -2.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 243, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], [135]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 135, -43.0, 43).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 135, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 135, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 135, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 135, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 135, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 135, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 135, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], [140]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 140, -34.0, 34).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 140, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 140, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 17).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 140, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 15).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], [136]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 136, -11.0, 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 136, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 136, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 136, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], [22, 84, 107, 150, 295]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 22, -34.0, 34).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 22, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 22, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 21).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 22, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 22, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 84, -26.0, 26).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 84, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 22).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 84, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 84, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 107, -5.0, 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 107, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 107, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 107, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 150, -41.0, 41).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 150, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 28).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 150, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 13).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 295, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 295, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], [39, 91, 92, 149, 171]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 39, -26.0, 26).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 39, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 21).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 39, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 5).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 91, -139.0, 139).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 91, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 40).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 91, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 99).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 92, -9.0, 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 92, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 92, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 149, -26.0, 26).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 149, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 149, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 149, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 7).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 171, -10.0, 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 171, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 10).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], [19, 20, 21, 168, 305]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 19, -816.0, 816).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 19, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 16).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 19, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 82).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 19, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 718).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 20, -346.0, 346).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 20, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 20, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 328).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 20, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 11).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 21, -70.0, 70).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 21, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 21, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 58).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 21, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 168, -12.0, 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 168, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 168, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 305, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 305, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], [143, 147, 151, 173, 176]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 143, -11.0, 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 143, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 11).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 147, -6.0, 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 147, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 6).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 151, -3.0, 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 151, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 173, -9.0, 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 173, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 173, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 173, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 173, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 176, -4826.0, 4826).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 176, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 176, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 176, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 3144).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 176, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 840).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 176, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 711).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 176, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 115).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 176, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 176, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 6).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], [148]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 148, -4953.0, 4953).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 148, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 148, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 142).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 148, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 205).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 148, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 3199).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 148, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1382).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 148, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 148, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 5).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], [202]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 202, -1809.0, 1809).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 202, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 25).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 202, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 202, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 202, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 202, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 202, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 887).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 202, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 867).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 202, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 202, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 16).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 202, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], [139, 144, 145]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 139, -7.0, 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 139, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 139, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 6).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 144, -4.0, 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 144, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 145, -1235.0, 1235).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 145, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 145, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 145, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 145, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 145, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 145, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 17).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 145, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 145, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 449).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 145, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 145, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 729).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 145, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 145, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 7).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], [141]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 141, -913.0, 913).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 490).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 384).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 141, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], [175]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 175, -1325.0, 1325).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 175, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 175, [distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 175, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 175, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 175, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 373).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 175, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 80).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 175, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 408).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 175, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 447).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 175, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 175, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 175, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], [108, 146, 169, 172, 174]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 108, -46.0, 46).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 108, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 108, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 36).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 108, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 8).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 146, -3404.0, 3404).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 146, [distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 146, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 146, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1403).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 146, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 146, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1982).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 146, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 146, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 5).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 169, -18.0, 18).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 169, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 169, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 169, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 169, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 6).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 172, -16.0, 16).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 172, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 172, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 172, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 8).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 174, -27.0, 27).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 174, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 25).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 174, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], [33, 36, 38, 199, 200]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 33, -55.0, 55).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 33, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 33, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 33, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 41).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 33, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 33, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 36, -14.0, 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 36, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 36, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 36, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 36, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 38, -5175.0, 5175).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 38, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 38, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 38, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 38, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 469).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 38, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 30).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 38, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 38, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 3774).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 38, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 857).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 38, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 30).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 38, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 4).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 199, -2.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 199, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 199, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 200, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 200, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], [23, 40, 85, 170, 201]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 23, -652.0, 652).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 23, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 23, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 23, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 634).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 40, -98.0, 98).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 40, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 40, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 40, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 88).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 85, -55.0, 55).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 85, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 85, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 85, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 85, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 49).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 170, -9.0, 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 170, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 170, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 201, -1803.0, 1803).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 201, [distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 201, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 201, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 201, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 201, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 937).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 201, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 828).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 201, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 201, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 6).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], [363]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 363, -12.0, 12).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 363, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 363, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 363, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 363, [terminal(no_action)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], [167]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 167, -97.0, 97).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 167, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 13).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 167, [distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 167, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 8).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 167, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 68).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 167, [terminal(no_action)], 7).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], [347]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 347, -9.0, 9).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 347, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 347, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 347, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 347, [terminal(no_action)], 2).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], [249]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 249, -25.0, 25).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 249, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 249, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 16).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 249, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 249, [terminal(no_action)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], [349]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 349, -47.0, 47).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 349, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 19).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 349, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 20).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 349, [terminal(no_action)], 8).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], [250]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 250, -35.0, 35).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 250, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 18).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 250, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 12).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 250, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 250, [terminal(no_action)], 4).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], [165]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 165, -105.0, 105).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 165, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 8).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 165, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 58).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 165, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 165, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 33).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 165, [terminal(no_action)], 5).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], [166]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166, -288.0, 288).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 22).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 200).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166, [terminal(no_action)], 54).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], [348]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 348, -52.0, 52).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 348, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 27).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 348, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 17).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 348, [terminal(no_action)], 8).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], [188, 189, 190, 209, 286]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 188, -7.0, 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 188, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 7).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 189, -4.0, 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 189, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 189, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 189, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 190, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 190, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 190, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 209, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 209, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 286, -8.0, 8).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 286, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 286, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], [180, 181, 287, 288]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 180, -9.0, 9).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 180, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 180, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 181, -5.0, 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 181, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 181, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 287, -5.0, 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 287, [distance_goal(close), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 287, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 287, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 288, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 288, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], [5, 26, 82, 191, 315]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 5, -731.0, 731).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 5, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 8).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 5, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 5, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 707).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 5, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 8).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 5, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 5, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 26, -81.0, 81).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 26, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 26, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 26, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 26, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 26, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 71).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 26, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 26, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 82, -54.0, 54).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 82, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 82, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 49).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 82, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 82, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 191, -5.0, 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 191, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 191, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 191, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 315, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 315, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], [178, 210, 316]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 178, -5.0, 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 178, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 178, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 178, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 210, -3.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 210, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 210, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 316, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 316, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], [207, 317]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 207, -4.0, 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 207, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 207, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 317, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 317, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], [57, 63, 101, 179]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 57, -28.0, 28).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 57, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 22).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 57, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 6).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 63, -3.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 63, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 63, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 63, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 101, -6.0, 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 101, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 101, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 5).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 179, -4.0, 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 179, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 179, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 179, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 179, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], [186, 187]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 186, -4.0, 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 186, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 186, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 3).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 187, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 187, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], [182, 183, 184, 208, 212]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 182, -4.0, 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 182, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 182, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 183, -3.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 183, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 3).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 184, -6.0, 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 184, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 184, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 184, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 208, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 208, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 212, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 212, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], [70, 88, 185, 289]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 70, -45.0, 45).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 70, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 70, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 39).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 70, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 3).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 88, -3.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 88, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 88, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 185, -3.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 185, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 185, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 289, -8.0, 8).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 289, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 289, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 289, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 289, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], [319]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 319, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 319, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], [60, 334]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 60, -6.0, 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 60, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 60, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 334, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 334, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], [318]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 318, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 318, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], [58, 59]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 58, -4.0, 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 58, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 58, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 59, -14.0, 14).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 59, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 59, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 59, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 59, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 7).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], [154]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 154, -228.0, 228).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 154, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 154, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 154, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 128).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 154, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 92).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], [152, 153, 160, 161, 247]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 152, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 152, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 153, -15.0, 15).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 153, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 153, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 9).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 153, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 3).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 160, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 160, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 161, -360.0, 360).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 161, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 161, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 161, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 260).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 161, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 98).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 247, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 247, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 2).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], [162]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 162, -188.0, 188).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 162, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 162, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 162, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 97).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 162, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 87).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], [156, 213, 214]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 156, -5.0, 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 156, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 156, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 156, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 3).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 213, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 213, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 214, -173.0, 173).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 214, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 214, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 214, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 214, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 90).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 214, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 69).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 214, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 214, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], [159]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 159, -226.0, 226).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 159, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 159, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 9).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 159, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 126).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 159, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 88).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], [192, 302, 306]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 192, -110.0, 110).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 192, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 192, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 192, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 61).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 192, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 38).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 192, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 4).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 302, -3.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 302, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 302, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 306, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 306, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 306, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], [157]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 157, -22.0, 22).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 157, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 9).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 157, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 157, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 10).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], [158]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 158, -15.0, 15).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 158, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 11).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 158, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], [211]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 211, -29.0, 29).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 211, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 211, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 9).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 211, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 211, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 211, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 10).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], [155, 163, 164, 196, 248]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 155, -9.0, 9).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 155, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 155, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 5).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 163, -4.0, 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 163, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 163, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 163, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 164, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 164, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 196, -543.0, 543).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 196, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 196, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 35).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 196, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 71).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 196, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 434).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 248, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 248, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 248, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], [73, 74, 193, 194]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 73, -7.0, 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 73, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 73, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 6).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 74, -668.0, 668).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 74, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 74, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 21).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 74, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 103).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 74, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 539).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 74, [terminal(no_action)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 193, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 193, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 194, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 194, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 194, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], [71, 72, 195]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 71, -5.0, 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 71, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 5).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 72, -13.0, 13).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 72, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 72, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 72, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 7).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 195, -30.0, 30).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 195, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 12).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 195, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 18).
flight:r_offered(el, [distance_goal(close), elevation_goal(down)], [69, 293, 309, 322]).
flight:r_reward(el, [distance_goal(close), elevation_goal(down)], 69, 40.0, 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 69, [distance_goal(far), elevation_goal(in_front)], 2).
flight:r_reward(el, [distance_goal(close), elevation_goal(down)], 293, 59.0, 4).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 293, [distance_goal(close), elevation_goal(down)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 293, [distance_goal(far), elevation_goal(in_front)], 3).
flight:r_reward(el, [distance_goal(close), elevation_goal(down)], 309, 19.0, 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 309, [distance_goal(close), elevation_goal(down)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 309, [distance_goal(far), elevation_goal(up)], 1).
flight:r_reward(el, [distance_goal(close), elevation_goal(down)], 322, -1.0, 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 322, [distance_goal(close), elevation_goal(down)], 1).
flight:r_offered(el, [distance_goal(close), elevation_goal(far_up)], [330]).
flight:r_reward(el, [distance_goal(close), elevation_goal(far_up)], 330, 20.0, 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(far_up)], 330, [distance_goal(far), elevation_goal(down)], 1).
flight:r_offered(el, [distance_goal(close), elevation_goal(in_front)], [9, 28, 41, 79, 109]).
flight:r_reward(el, [distance_goal(close), elevation_goal(in_front)], 9, 48.0, 15).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 9, [distance_goal(close), elevation_goal(down)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 9, [distance_goal(close), elevation_goal(in_front)], 11).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 9, [distance_goal(far), elevation_goal(in_front)], 3).
flight:r_reward(el, [distance_goal(close), elevation_goal(in_front)], 28, 123.0, 45).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 28, [distance_goal(close), elevation_goal(in_front)], 29).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 28, [distance_goal(close), elevation_goal(up)], 8).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 28, [distance_goal(far), elevation_goal(down)], 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 28, [distance_goal(far), elevation_goal(in_front)], 4).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 28, [terminal(trace_end)], 2).
flight:r_reward(el, [distance_goal(close), elevation_goal(in_front)], 41, 109.0, 17).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 41, [distance_goal(close), elevation_goal(down)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 41, [distance_goal(close), elevation_goal(in_front)], 9).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 41, [distance_goal(close), elevation_goal(up)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 41, [distance_goal(far), elevation_goal(in_front)], 3).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 41, [distance_goal(far), elevation_goal(up)], 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 41, [terminal(trace_end)], 1).
flight:r_reward(el, [distance_goal(close), elevation_goal(in_front)], 79, 50.0, 13).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 79, [distance_goal(close), elevation_goal(down)], 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 79, [distance_goal(close), elevation_goal(in_front)], 8).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 79, [distance_goal(far), elevation_goal(down)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 79, [distance_goal(far), elevation_goal(in_front)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 79, [distance_goal(far), elevation_goal(up)], 1).
flight:r_reward(el, [distance_goal(close), elevation_goal(in_front)], 109, 36.0, 6).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 109, [distance_goal(close), elevation_goal(down)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 109, [distance_goal(close), elevation_goal(in_front)], 3).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 109, [distance_goal(far), elevation_goal(in_front)], 2).
flight:r_offered(el, [distance_goal(close), elevation_goal(up)], [32, 304]).
flight:r_reward(el, [distance_goal(close), elevation_goal(up)], 32, 136.0, 11).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 32, [distance_goal(close), elevation_goal(far_up)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 32, [distance_goal(close), elevation_goal(up)], 3).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 32, [distance_goal(far), elevation_goal(down)], 4).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 32, [distance_goal(far), elevation_goal(in_front)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 32, [terminal(trace_end)], 2).
flight:r_reward(el, [distance_goal(close), elevation_goal(up)], 304, 20.0, 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 304, [distance_goal(far), elevation_goal(in_front)], 1).
flight:r_offered(el, [distance_goal(far), elevation_goal(down)], [34, 35, 37, 90, 273]).
flight:r_reward(el, [distance_goal(far), elevation_goal(down)], 34, -7.0, 7).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 34, [distance_goal(far), elevation_goal(down)], 7).
flight:r_reward(el, [distance_goal(far), elevation_goal(down)], 35, -13.0, 13).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 35, [distance_goal(far), elevation_goal(down)], 10).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 35, [distance_goal(far), elevation_goal(in_front)], 3).
flight:r_reward(el, [distance_goal(far), elevation_goal(down)], 37, -16920.0, 16920).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 37, [distance_goal(far), elevation_goal(down)], 15095).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 37, [distance_goal(far), elevation_goal(far_down)], 1).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 37, [distance_goal(far), elevation_goal(in_front)], 1728).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 37, [distance_goal(near), elevation_goal(down)], 94).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 37, [distance_goal(near), elevation_goal(in_front)], 2).
flight:r_reward(el, [distance_goal(far), elevation_goal(down)], 90, -9.0, 9).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 90, [distance_goal(far), elevation_goal(down)], 8).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 90, [distance_goal(far), elevation_goal(in_front)], 1).
flight:r_reward(el, [distance_goal(far), elevation_goal(down)], 273, -14.0, 14).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 273, [distance_goal(far), elevation_goal(down)], 12).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 273, [distance_goal(far), elevation_goal(in_front)], 2).
flight:r_offered(el, [distance_goal(far), elevation_goal(far_down)], [361]).
flight:r_reward(el, [distance_goal(far), elevation_goal(far_down)], 361, -3.0, 3).
flight:r_transition(el, [distance_goal(far), elevation_goal(far_down)], 361, [distance_goal(far), elevation_goal(down)], 1).
flight:r_transition(el, [distance_goal(far), elevation_goal(far_down)], 361, [distance_goal(far), elevation_goal(far_down)], 2).
flight:r_offered(el, [distance_goal(far), elevation_goal(far_up)], [346]).
flight:r_reward(el, [distance_goal(far), elevation_goal(far_up)], 346, -5705.0, 5705).
flight:r_transition(el, [distance_goal(far), elevation_goal(far_up)], 346, [distance_goal(far), elevation_goal(down)], 9).
flight:r_transition(el, [distance_goal(far), elevation_goal(far_up)], 346, [distance_goal(far), elevation_goal(far_up)], 5425).
flight:r_transition(el, [distance_goal(far), elevation_goal(far_up)], 346, [distance_goal(far), elevation_goal(up)], 248).
flight:r_transition(el, [distance_goal(far), elevation_goal(far_up)], 346, [distance_goal(near), elevation_goal(far_up)], 23).
flight:r_offered(el, [distance_goal(far), elevation_goal(in_front)], [2, 3, 4, 16, 89]).
flight:r_reward(el, [distance_goal(far), elevation_goal(in_front)], 2, -3907.0, 3907).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 2, [distance_goal(far), elevation_goal(in_front)], 3895).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 2, [distance_goal(near), elevation_goal(in_front)], 12).
flight:r_reward(el, [distance_goal(far), elevation_goal(in_front)], 3, -2620.0, 2620).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 3, [distance_goal(far), elevation_goal(in_front)], 2608).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 3, [distance_goal(near), elevation_goal(in_front)], 12).
flight:r_reward(el, [distance_goal(far), elevation_goal(in_front)], 4, -415.0, 415).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 4, [distance_goal(far), elevation_goal(in_front)], 413).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 4, [distance_goal(far), elevation_goal(up)], 1).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 4, [distance_goal(near), elevation_goal(in_front)], 1).
flight:r_reward(el, [distance_goal(far), elevation_goal(in_front)], 16, -18869.0, 18806).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 16, [distance_goal(far), elevation_goal(down)], 1789).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 16, [distance_goal(far), elevation_goal(in_front)], 16954).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 16, [distance_goal(far), elevation_goal(up)], 39).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 16, [distance_goal(near), elevation_goal(down)], 2).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 16, [distance_goal(near), elevation_goal(in_front)], 15).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 16, [terminal(crash)], 7).
flight:r_reward(el, [distance_goal(far), elevation_goal(in_front)], 89, -96.0, 96).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 89, [distance_goal(far), elevation_goal(down)], 1).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 89, [distance_goal(far), elevation_goal(in_front)], 93).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 89, [distance_goal(near), elevation_goal(in_front)], 2).
flight:r_offered(el, [distance_goal(far), elevation_goal(up)], [62, 103, 313, 324, 326]).
flight:r_reward(el, [distance_goal(far), elevation_goal(up)], 62, -98.0, 98).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 62, [distance_goal(far), elevation_goal(in_front)], 9).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 62, [distance_goal(far), elevation_goal(up)], 89).
flight:r_reward(el, [distance_goal(far), elevation_goal(up)], 103, -5.0, 5).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 103, [distance_goal(far), elevation_goal(up)], 5).
flight:r_reward(el, [distance_goal(far), elevation_goal(up)], 313, -5.0, 5).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 313, [distance_goal(far), elevation_goal(in_front)], 3).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 313, [distance_goal(far), elevation_goal(up)], 2).
flight:r_reward(el, [distance_goal(far), elevation_goal(up)], 324, -3.0, 3).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 324, [distance_goal(far), elevation_goal(up)], 3).
flight:r_reward(el, [distance_goal(far), elevation_goal(up)], 326, -2893.0, 2884).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 326, [distance_goal(far), elevation_goal(far_up)], 280).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 326, [distance_goal(far), elevation_goal(in_front)], 3).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 326, [distance_goal(far), elevation_goal(up)], 2600).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 326, [terminal(crash)], 1).
flight:r_offered(el, [distance_goal(near), elevation_goal(down)], [320]).
flight:r_reward(el, [distance_goal(near), elevation_goal(down)], 320, -3833.0, 2976).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 320, [distance_goal(close), elevation_goal(down)], 1).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 320, [distance_goal(far), elevation_goal(in_front)], 4).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 320, [distance_goal(far), elevation_goal(up)], 3).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 320, [distance_goal(near), elevation_goal(down)], 2869).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 320, [distance_goal(near), elevation_goal(in_front)], 7).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 320, [terminal(no_action)], 92).
flight:r_offered(el, [distance_goal(near), elevation_goal(far_up)], [339]).
flight:r_reward(el, [distance_goal(near), elevation_goal(far_up)], 339, -166.0, 166).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_up)], 339, [distance_goal(far), elevation_goal(down)], 23).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_up)], 339, [distance_goal(near), elevation_goal(far_up)], 143).
flight:r_offered(el, [distance_goal(near), elevation_goal(in_front)], [6, 7, 25, 56, 301]).
flight:r_reward(el, [distance_goal(near), elevation_goal(in_front)], 6, -320.0, 320).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 6, [distance_goal(close), elevation_goal(in_front)], 11).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 6, [distance_goal(near), elevation_goal(in_front)], 309).
flight:r_reward(el, [distance_goal(near), elevation_goal(in_front)], 7, -348.0, 348).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 7, [distance_goal(close), elevation_goal(in_front)], 8).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 7, [distance_goal(near), elevation_goal(down)], 1).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 7, [distance_goal(near), elevation_goal(in_front)], 339).
flight:r_reward(el, [distance_goal(near), elevation_goal(in_front)], 25, -397.0, 460).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 25, [distance_goal(close), elevation_goal(in_front)], 13).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 25, [distance_goal(far), elevation_goal(in_front)], 3).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 25, [distance_goal(near), elevation_goal(in_front)], 444).
flight:r_reward(el, [distance_goal(near), elevation_goal(in_front)], 56, -84.0, 84).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 56, [distance_goal(close), elevation_goal(in_front)], 4).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 56, [distance_goal(near), elevation_goal(in_front)], 80).
flight:r_reward(el, [distance_goal(near), elevation_goal(in_front)], 301, -59.0, 59).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 301, [distance_goal(near), elevation_goal(down)], 10).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 301, [distance_goal(near), elevation_goal(in_front)], 48).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 301, [distance_goal(near), elevation_goal(up)], 1).
flight:r_offered(el, [distance_goal(near), elevation_goal(up)], [336]).
flight:r_reward(el, [distance_goal(near), elevation_goal(up)], 336, 20.0, 1).
flight:r_transition(el, [distance_goal(near), elevation_goal(up)], 336, [distance_goal(far), elevation_goal(up)], 1).
