%  The estimated r-MDP of domain module flight (al: 111 r-states, 253 pairs, 40815 steps, el: 11 r-states, 36 pairs, 40815 steps), counted by pyrelrl from:
%    5 demonstration episodes: traces/00_pid.jsonl, traces/01_pid-noisy.jsonl, traces/02_pid-laggy.jsonl, traces/03_novice.jsonl, traces/04_pid.jsonl
%    100 greedy episodes of the policy (evaluation seed 0), in its training environment (config.toml)
%  r_transition(Kind, RState, Id, NextRState, Count), r_reward(Kind, RState, Id, Sum,
%  Count), r_offered(Kind, RState, Ids); [terminal(Outcome)] is how an episode ended.
%  After load.pl: relrl:r_transition_probability(Module, Kind, RState, Id, Next, P),
%  relrl:explain(Module, Kind, State, Why).
:- dynamic flight:r_transition/5, flight:r_reward/5, flight:r_offered/3.
:- multifile flight:r_transition/5, flight:r_reward/5, flight:r_offered/3.

flight:r_offered(al, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], [61]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 61, 20.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 61, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], [22]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 22, 200.0, 10).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 22, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 22, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 8).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 22, [terminal(trace_end)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], [247]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 247, 20.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 247, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], [165]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 165, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 165, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], [230]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 230, 20.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 230, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], [179]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 179, 20.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 179, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], [166, 235]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166, 40.0, 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 235, 40.0, 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 235, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], [205]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 205, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 205, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], [245]).
flight:r_reward(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 245, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 245, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], [3, 4, 19, 239]).
flight:r_reward(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 3, 25.0, 17).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 3, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 3, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 12).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 3, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 3, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 4, 33.0, 9).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 4, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 4, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 4, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 19, 13.0, 8).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 19, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 19, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 19, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 239, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 239, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], [58]).
flight:r_reward(al, [distance_goal(close), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 58, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 58, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], [54]).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 54, 20.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 54, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], [20, 59, 237]).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 20, -8.0, 8).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 20, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 20, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 20, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 20, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 59, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 59, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 237, 19.0, 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 237, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 237, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], [23, 38]).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 23, 146.0, 22).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 23, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 8).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 23, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 23, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 23, [terminal(trace_end)], 2).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 38, -4.0, 4).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 38, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_offered(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], [21, 37]).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 21, -3.0, 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 21, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 21, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 37, -3.0, 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 37, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 3).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], [164, 246]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 164, -2.0, 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 164, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 164, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 246, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 246, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], [249, 250]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 249, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 249, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 250, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 250, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], [46, 223, 253]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 46, 19.0, 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 46, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 46, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 223, 40.0, 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 223, [terminal(trace_end)], 2).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 253, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 253, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], [177]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 177, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 177, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], [178]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 178, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 178, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], [204]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 204, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 204, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], [234]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 234, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 234, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], [228, 233]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 228, 18.0, 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 228, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 228, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 233, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 233, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], [27, 28, 126, 127, 184]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 27, -59.0, 59).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 27, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 50).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 27, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 9).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 28, -23.0, 23).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 28, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 18).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 28, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 28, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 28, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 126, -2403.0, 1560).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 126, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 1463).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 126, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 126, [terminal(crash)], 77).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 126, [terminal(no_action)], 15).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 127, -41.0, 41).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 127, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 25).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 127, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 127, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 127, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 184, -20.0, 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 184, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 184, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], [128, 129, 186, 206, 207]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 128, -54.0, 54).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 128, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 53).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 128, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 129, -22.0, 22).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 129, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 21).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 129, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 186, -15.0, 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 186, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 186, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 186, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 206, -7.0, 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 206, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 206, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 206, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 207, -15.0, 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 207, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 207, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 207, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 207, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], [29, 30, 55, 185, 208]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 29, -481.0, 481).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 29, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 29, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 29, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 470).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 29, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 9).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 30, -61.0, 61).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 30, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 30, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 58).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 30, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 55, -27.0, 27).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 55, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 27).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 185, -13.0, 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 185, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 185, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 208, -8.0, 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 208, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 208, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 4).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], [124, 196]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 124, -17.0, 17).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 124, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 124, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 7).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 196, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 196, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], [122, 123, 216]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 122, -2.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 122, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 123, -14.0, 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 123, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 123, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 123, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 8).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 216, -2.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 216, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], [183]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 183, -13.0, 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 183, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 183, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 183, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 4).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], [6]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 6, -155.0, 135).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 6, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 66).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 6, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 65).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 6, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 6, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 6, [terminal(no_action)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], [47, 180, 241, 242]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 47, -41.0, 41).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 47, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 18).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 47, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 23).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 180, -2.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 180, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 180, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 241, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 241, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 242, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 242, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], [5, 240]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 5, -79.0, 79).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 5, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 44).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 5, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 27).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 5, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 5, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 5, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 240, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 240, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], [24, 25, 26]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 24, -567.0, 547).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 24, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 111).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 24, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 429).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 24, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 24, [terminal(no_action)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 25, -10.0, 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 25, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 25, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 7).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 26, -6.0, 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 26, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 6).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], [130, 252]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 130, -66.0, 66).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 130, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 130, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 130, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 130, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 31).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 130, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 28).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 252, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 252, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], [131]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 131, -51.0, 51).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 131, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 131, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 35).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 131, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 15).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], [125, 197]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 125, -93.0, 93).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 125, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 125, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 125, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 125, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 60).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 125, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 10).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 197, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 197, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], [181, 182, 251]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 181, -10.0, 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 181, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 10).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 182, -82.0, 82).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 182, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 182, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 182, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 28).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 182, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 46).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 251, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 251, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], [229]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 229, -143.0, 123).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 229, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 229, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 229, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 229, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 18).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 229, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 39).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 229, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 61).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 229, [terminal(no_action)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], [81, 188]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 81, -33.0, 33).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 81, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 16).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 81, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 81, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 12).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 188, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 188, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], [88]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 88, -32.0, 32).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 88, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 88, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 88, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 88, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], [82]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 82, -14.0, 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 82, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 82, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], [89]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 89, -201.0, 201).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 89, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 48).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 89, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 149).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 89, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 4).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], [84]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84, -308.0, 308).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 147).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 132).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], [85]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 85, -135.0, 135).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 85, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 130).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 85, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 5).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], [63, 67, 74, 146]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 63, -99.0, 99).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 63, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 55).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 63, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 16).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 63, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 27).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 63, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 67, -535.0, 535).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 67, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 227).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 67, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 60).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 67, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 247).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 67, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 74, -56.0, 56).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 74, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 23).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 74, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 30).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 74, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 146, -23.0, 23).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 146, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 146, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 146, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 146, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 146, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], [64, 65, 66, 70, 144]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 64, -86.0, 86).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 64, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 73).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 64, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 13).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 65, -116.0, 116).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 65, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 86).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 65, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 65, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 65, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 66, -715.0, 715).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 66, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 293).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 66, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 184).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 66, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 68).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 66, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 112).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 66, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 36).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 66, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 66, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 70, -63.0, 63).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 70, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 25).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 70, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 38).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 144, -4.0, 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 144, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 144, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], [1, 43, 44, 62, 221]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, -4304.0, 4304).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 4249).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 25).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 43, -396.0, 396).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 43, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 26).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 43, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 366).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 43, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 43, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 43, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 44, -388.0, 388).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 44, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 41).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 44, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 339).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 44, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 44, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 44, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 6).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 62, -11.0, 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 62, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 62, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 5).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 221, -899.0, 899).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 221, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 58).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 221, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 262).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 221, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 408).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 221, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 126).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 221, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 221, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 221, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 12).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], [68, 75, 79, 80, 145]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 68, -55.0, 55).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 68, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 68, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 35).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 68, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 18).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 68, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, -771.0, 771).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 473).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 254).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 79, -49.0, 49).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 79, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 79, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 39).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 79, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 79, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 80, -17.0, 17).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 80, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 80, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 80, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 145, -20.0, 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 145, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 145, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 16).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 145, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 3).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], [76, 143, 219, 220]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 76, -161.0, 161).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 76, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 60).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 76, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 97).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 76, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 76, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 143, -533.0, 533).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 143, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 138).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 143, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 363).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 143, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 17).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 143, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 15).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 219, -13.0, 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 219, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 219, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 219, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 4).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 220, -3.0, 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 220, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 220, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], [18, 50, 51, 69]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 18, -1107.0, 1107).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 18, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 34).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 18, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 18, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1072).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 50, -210.0, 210).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 50, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 50, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 50, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 50, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 174).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 51, -37.0, 37).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 51, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 51, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 51, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 33).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 69, -353.0, 353).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 69, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 69, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 69, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 193).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 69, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 85).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 69, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 43).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 69, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 24).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], [73]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 73, -934.0, 934).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 73, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 246).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 73, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 73, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 676).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 73, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 73, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 73, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 4).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], [71, 77, 78, 83, 93]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 71, -48.0, 48).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 71, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 71, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 32).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 71, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 7).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 77, -14.0, 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 77, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 14).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 78, -98.0, 98).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 78, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 78, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 78, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 47).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 78, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 30).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 78, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 83, -20.0, 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 83, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 83, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 18).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 93, -1241.0, 1241).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 93, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 135).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 93, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 1046).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 93, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 93, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 93, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 43).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], [72, 173, 224]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 72, -206.0, 206).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 72, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 26).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 72, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 105).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 72, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 40).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 72, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 35).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 173, -18.0, 18).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 173, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 173, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 173, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 12).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, -6.0, 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 4).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], [10, 11, 132, 133, 139]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 10, -55.0, 55).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 10, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 45).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 10, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 10).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 11, -38.0, 38).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 11, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 29).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 11, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 9).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 132, -12.0, 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 132, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 12).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 133, -55.0, 55).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 133, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 133, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 133, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 31).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 133, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 133, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 14).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 139, -12.0, 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 139, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 12).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], [15, 49, 56, 135, 136]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 15, -137.0, 117).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 15, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 15, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 81).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 15, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 30).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 15, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 15, [terminal(no_action)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 49, -45.0, 45).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 49, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 39).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 49, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 49, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 56, -10.0, 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 56, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 56, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 56, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 135, -86.0, 86).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 135, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 72).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 135, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 14).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 136, -3.0, 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 136, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 136, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], [12, 13, 14, 134, 217]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 12, -444.0, 444).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 12, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 12, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 12, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 424).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 12, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 13).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 13, -33.0, 33).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 13, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 13, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 31).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 14, -103.0, 103).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 14, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 14, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 85).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 14, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 7).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 134, -56.0, 56).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 134, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 134, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 38).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 134, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 134, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 217, -4.0, 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 217, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 217, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], [170]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 170, -400.0, 400).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 170, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 170, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 170, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 181).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 170, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 200).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], [168]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 168, -450.0, 450).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 168, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 168, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 168, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 168, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 222).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 168, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 223).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], [169]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 169, -273.0, 273).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 169, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 169, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 219).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 169, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 45).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], [48, 238]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 48, -1536.0, 1536).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 48, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 48, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 48, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 48, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 48, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 960).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 48, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 48, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 535).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 48, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 238, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 238, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], [141, 142, 172]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 141, -2236.0, 2236).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 735).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1369).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 101).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 142, -3.0, 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 142, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 142, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 172, -4.0, 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 172, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 172, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 172, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], [52, 209, 210, 231, 232]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 52, -12.0, 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 52, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 52, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 52, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 209, -2.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 209, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 210, -6300.0, 6300).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 210, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 210, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 210, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 210, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 210, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 210, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 210, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 47).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 210, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 210, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 210, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 107).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 210, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 844).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 210, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 4828).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 210, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 210, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 169).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 210, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 264).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 231, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 231, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 232, -3.0, 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 232, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 232, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], [7, 8, 9, 35, 39]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 7, -65.0, 65).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 7, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 7, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 7, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 50).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 8, -24.0, 24).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 8, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 8, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 8, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 19).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 9, -22.0, 22).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 9, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 9, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 9, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 9, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 35, -12.0, 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 35, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 35, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 35, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 4).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 39, -1710.0, 1710).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 39, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 39, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 39, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 39, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 39, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 39, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 39, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 39, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1164).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 39, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 39, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 527).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], [40, 41, 60, 137, 140]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 40, -30.0, 30).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 40, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 30).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 41, -60.0, 60).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 41, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 41, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 41, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 42).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 41, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 14).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 60, -20.0, 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 60, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 60, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 60, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 8).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 137, -24.0, 24).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 137, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 137, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 137, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 9).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 140, -1811.0, 1811).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 140, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 140, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 140, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 577).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 140, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 1208).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], [16, 17, 53, 138, 218]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 16, -154.0, 154).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 16, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 16, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 16, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 143).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 17, -1027.0, 1027).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 17, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 21).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 17, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 17, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 17, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1001).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 53, -51.0, 51).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 53, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 53, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 53, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 53, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 43).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 138, -14.0, 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 138, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 138, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 218, -938.0, 938).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 218, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 218, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 218, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 218, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 218, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 218, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 218, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 543).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 218, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 370).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], [171]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 171, -847.0, 847).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 171, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 171, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 41).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 171, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 166).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 171, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 637).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], [167, 187]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 167, -1481.0, 1481).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 167, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 167, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 167, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 206).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 167, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 1265).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 187, -11.0, 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 187, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 187, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 187, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 187, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], [211]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 211, -636.0, 636).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 211, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 211, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 211, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 211, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 291).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 211, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 63).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 211, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 211, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 270).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], [86]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 86, -29.0, 29).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 86, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 86, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 86, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 86, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 86, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 86, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], [91]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 91, -11.0, 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 91, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 91, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 91, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 8).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], [87]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 87, -8.0, 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 87, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 87, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 87, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], [103]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 103, -5.0, 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 103, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 103, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 3).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], [102]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 102, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 102, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], [213]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 213, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 213, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], [94, 99, 104, 198]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 94, -6.0, 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 94, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 6).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 99, -5.0, 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 99, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 5).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 104, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 104, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 198, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 198, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], [100]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 100, -7.0, 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 100, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 100, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 100, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], [90, 95, 96, 212]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 90, -4.0, 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 90, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 90, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 95, -5.0, 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 95, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 5).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 96, -48.0, 48).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 96, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 96, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 96, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 96, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 22).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 96, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 96, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 6).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 212, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 212, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], [92]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 92, -47.0, 47).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 92, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 92, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 92, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 92, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 27).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 92, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], [189]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 189, -6.0, 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 189, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 189, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], [97]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 97, -18.0, 18).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 97, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 97, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 97, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 97, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], [98, 101]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 98, -6.0, 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 98, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 98, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 98, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 101, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 101, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], [195, 214]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 195, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 195, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 195, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 214, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 214, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], [121, 193]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 121, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 121, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 121, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 193, -3.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 193, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 193, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], [194]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 194, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 194, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], [119]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 119, -5.0, 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 119, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 119, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 119, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], [120]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 120, -5.0, 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 120, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 120, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 120, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 3).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], [215]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 215, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 215, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], [158, 159, 174, 175]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 158, -12.0, 12).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 158, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 158, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 11).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 159, -3.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 159, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 159, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 174, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 174, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 175, -21.0, 21).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 175, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 175, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 13).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 175, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 175, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], [150, 151, 222, 236]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 150, -8.0, 8).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 150, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 150, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 151, -9.0, 9).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 151, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 151, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 3).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 222, -20.0, 20).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 222, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 10).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 222, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 222, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 222, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 236, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 236, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], [2, 36, 45, 243]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2, -707.0, 707).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 11).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2, [distance_goal(close), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 682).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, -77.0, 77).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 61).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 45, -105.0, 105).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 45, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 45, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 45, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 96).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 45, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 243, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 243, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 243, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], [147, 176]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 147, -6.0, 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 147, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 147, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 4).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 176, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 176, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], [149]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 149, -6.0, 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 149, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 149, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], [31, 57, 148]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 31, -16.0, 16).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 31, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 10).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 31, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 6).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 57, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 57, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 57, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 148, -5.0, 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 148, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 148, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], [157, 201]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 157, -8.0, 8).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 157, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 157, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 157, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 201, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 201, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 201, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], [152, 153, 154, 155, 200]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 152, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 152, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 153, -8.0, 8).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 153, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 153, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 154, -5.0, 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 154, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 5).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 155, -8.0, 8).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 155, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 155, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 5).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 200, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 200, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], [156, 225, 244]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 156, -7.0, 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 156, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 156, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 156, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 225, -4.0, 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 225, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 225, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 3).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 244, -7.0, 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 244, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 244, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 244, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 244, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 4).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], [42]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 42, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 42, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], [34]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 34, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 34, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], [32, 33]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 32, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 32, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 33, -14.0, 14).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 33, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 33, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 33, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 33, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 6).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], [107]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 107, -11.0, 11).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 107, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 107, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 107, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 4).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], [105, 106, 114, 115, 192]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 105, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 105, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 106, -12.0, 12).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 106, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 106, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 106, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 3).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 114, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 114, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 114, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 115, -3.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 115, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 3).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 192, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 192, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 2).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], [116]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 116, -3.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 116, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 3).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], [109, 163, 190]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 109, -4.0, 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 109, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 109, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 109, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 163, -3.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 163, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 163, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 163, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 190, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 190, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], [112]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 112, -8.0, 8).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 112, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 112, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 112, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 5).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], [226, 248]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 226, -3.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 226, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 226, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 226, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 248, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 248, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], [110]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 110, -16.0, 16).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 110, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 10).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 110, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 110, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], [111]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 111, -11.0, 11).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 111, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 111, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 6).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], [199]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 199, -3.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 199, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 199, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], [108, 117, 118, 161, 162]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 108, -9.0, 9).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 108, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 108, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 7).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 117, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 117, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 118, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 118, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 118, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 161, -4.0, 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 161, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 161, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 161, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 162, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 162, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 162, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], [113, 191, 202, 203]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 113, -10.0, 10).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 113, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 113, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 6).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 191, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 191, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 191, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 202, -2.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 202, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 203, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 203, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], [160, 227]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 160, -3.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 160, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 160, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 227, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 227, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(el, [distance_goal(close), elevation_goal(down)], [17, 23, 28, 29, 34]).
flight:r_reward(el, [distance_goal(close), elevation_goal(down)], 17, 40.0, 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 17, [distance_goal(far), elevation_goal(in_front)], 2).
flight:r_reward(el, [distance_goal(close), elevation_goal(down)], 23, 40.0, 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 23, [distance_goal(far), elevation_goal(in_front)], 2).
flight:r_reward(el, [distance_goal(close), elevation_goal(down)], 28, -3.0, 3).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 28, [distance_goal(close), elevation_goal(down)], 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 28, [distance_goal(close), elevation_goal(far_down)], 1).
flight:r_reward(el, [distance_goal(close), elevation_goal(down)], 29, 20.0, 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 29, [distance_goal(far), elevation_goal(up)], 1).
flight:r_reward(el, [distance_goal(close), elevation_goal(down)], 34, 20.0, 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 34, [distance_goal(far), elevation_goal(in_front)], 1).
flight:r_offered(el, [distance_goal(close), elevation_goal(far_down)], [33]).
flight:r_reward(el, [distance_goal(close), elevation_goal(far_down)], 33, 20.0, 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(far_down)], 33, [distance_goal(far), elevation_goal(in_front)], 1).
flight:r_offered(el, [distance_goal(close), elevation_goal(far_up)], [25]).
flight:r_reward(el, [distance_goal(close), elevation_goal(far_up)], 25, 20.0, 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(far_up)], 25, [distance_goal(far), elevation_goal(in_front)], 1).
flight:r_offered(el, [distance_goal(close), elevation_goal(in_front)], [6, 9, 10, 13, 19]).
flight:r_reward(el, [distance_goal(close), elevation_goal(in_front)], 6, 48.0, 15).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 6, [distance_goal(close), elevation_goal(down)], 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 6, [distance_goal(close), elevation_goal(in_front)], 10).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 6, [distance_goal(far), elevation_goal(in_front)], 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 6, [distance_goal(far), elevation_goal(up)], 1).
flight:r_reward(el, [distance_goal(close), elevation_goal(in_front)], 9, 47.0, 16).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 9, [distance_goal(close), elevation_goal(down)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 9, [distance_goal(close), elevation_goal(in_front)], 12).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 9, [distance_goal(far), elevation_goal(in_front)], 3).
flight:r_reward(el, [distance_goal(close), elevation_goal(in_front)], 10, 185.0, 46).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 10, [distance_goal(close), elevation_goal(down)], 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 10, [distance_goal(close), elevation_goal(in_front)], 26).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 10, [distance_goal(close), elevation_goal(up)], 7).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 10, [distance_goal(far), elevation_goal(in_front)], 7).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 10, [terminal(trace_end)], 4).
flight:r_reward(el, [distance_goal(close), elevation_goal(in_front)], 13, 49.0, 14).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 13, [distance_goal(close), elevation_goal(in_front)], 10).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 13, [distance_goal(close), elevation_goal(up)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 13, [distance_goal(far), elevation_goal(in_front)], 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 13, [distance_goal(far), elevation_goal(up)], 1).
flight:r_reward(el, [distance_goal(close), elevation_goal(in_front)], 19, 36.0, 6).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 19, [distance_goal(close), elevation_goal(down)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 19, [distance_goal(close), elevation_goal(in_front)], 3).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 19, [distance_goal(far), elevation_goal(in_front)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 19, [distance_goal(far), elevation_goal(up)], 1).
flight:r_offered(el, [distance_goal(close), elevation_goal(up)], [11, 24]).
flight:r_reward(el, [distance_goal(close), elevation_goal(up)], 11, 116.0, 10).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 11, [distance_goal(close), elevation_goal(far_up)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 11, [distance_goal(close), elevation_goal(up)], 3).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 11, [distance_goal(far), elevation_goal(down)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 11, [distance_goal(far), elevation_goal(in_front)], 4).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 11, [terminal(trace_end)], 1).
flight:r_reward(el, [distance_goal(close), elevation_goal(up)], 24, 20.0, 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 24, [distance_goal(far), elevation_goal(in_front)], 1).
flight:r_offered(el, [distance_goal(far), elevation_goal(down)], [21, 22, 26, 27, 32]).
flight:r_reward(el, [distance_goal(far), elevation_goal(down)], 21, -4.0, 4).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 21, [distance_goal(far), elevation_goal(down)], 3).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 21, [distance_goal(far), elevation_goal(in_front)], 1).
flight:r_reward(el, [distance_goal(far), elevation_goal(down)], 22, -5.0, 5).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 22, [distance_goal(far), elevation_goal(down)], 3).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 22, [distance_goal(far), elevation_goal(in_front)], 2).
flight:r_reward(el, [distance_goal(far), elevation_goal(down)], 26, -4.0, 4).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 26, [distance_goal(far), elevation_goal(down)], 4).
flight:r_reward(el, [distance_goal(far), elevation_goal(down)], 27, -17461.0, 17361).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 27, [distance_goal(far), elevation_goal(down)], 17108).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 27, [distance_goal(far), elevation_goal(in_front)], 242).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 27, [terminal(no_action)], 11).
flight:r_reward(el, [distance_goal(far), elevation_goal(down)], 32, -1.0, 1).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 32, [distance_goal(far), elevation_goal(down)], 1).
flight:r_offered(el, [distance_goal(far), elevation_goal(far_up)], [37]).
flight:r_reward(el, [distance_goal(far), elevation_goal(far_up)], 37, -37.0, 37).
flight:r_transition(el, [distance_goal(far), elevation_goal(far_up)], 37, [distance_goal(far), elevation_goal(far_up)], 35).
flight:r_transition(el, [distance_goal(far), elevation_goal(far_up)], 37, [terminal(no_action)], 2).
flight:r_offered(el, [distance_goal(far), elevation_goal(in_front)], [1, 2, 3, 7, 12]).
flight:r_reward(el, [distance_goal(far), elevation_goal(in_front)], 1, -14211.0, 13752).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 1, [distance_goal(far), elevation_goal(down)], 254).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 1, [distance_goal(far), elevation_goal(in_front)], 13393).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 1, [distance_goal(far), elevation_goal(up)], 28).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 1, [distance_goal(near), elevation_goal(in_front)], 16).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 1, [terminal(crash)], 51).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 1, [terminal(no_action)], 10).
flight:r_reward(el, [distance_goal(far), elevation_goal(in_front)], 2, -3347.0, 3347).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 2, [distance_goal(far), elevation_goal(in_front)], 3338).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 2, [distance_goal(far), elevation_goal(up)], 1).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 2, [distance_goal(near), elevation_goal(in_front)], 8).
flight:r_reward(el, [distance_goal(far), elevation_goal(in_front)], 3, -564.0, 564).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 3, [distance_goal(far), elevation_goal(in_front)], 559).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 3, [distance_goal(near), elevation_goal(in_front)], 5).
flight:r_reward(el, [distance_goal(far), elevation_goal(in_front)], 7, -4080.0, 4080).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 7, [distance_goal(far), elevation_goal(down)], 1).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 7, [distance_goal(far), elevation_goal(in_front)], 4064).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 7, [distance_goal(far), elevation_goal(up)], 5).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 7, [distance_goal(near), elevation_goal(in_front)], 10).
flight:r_reward(el, [distance_goal(far), elevation_goal(in_front)], 12, -159.0, 159).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 12, [distance_goal(far), elevation_goal(in_front)], 158).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 12, [distance_goal(near), elevation_goal(in_front)], 1).
flight:r_offered(el, [distance_goal(far), elevation_goal(up)], [15, 16, 30, 31, 35]).
flight:r_reward(el, [distance_goal(far), elevation_goal(up)], 15, -392.0, 158).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 15, [distance_goal(far), elevation_goal(far_up)], 2).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 15, [distance_goal(far), elevation_goal(in_front)], 9).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 15, [distance_goal(far), elevation_goal(up)], 121).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 15, [terminal(crash)], 26).
flight:r_reward(el, [distance_goal(far), elevation_goal(up)], 16, -5.0, 5).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 16, [distance_goal(far), elevation_goal(up)], 5).
flight:r_reward(el, [distance_goal(far), elevation_goal(up)], 30, -1.0, 1).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 30, [distance_goal(far), elevation_goal(in_front)], 1).
flight:r_reward(el, [distance_goal(far), elevation_goal(up)], 31, -2.0, 2).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 31, [distance_goal(far), elevation_goal(up)], 2).
flight:r_reward(el, [distance_goal(far), elevation_goal(up)], 35, -1.0, 1).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 35, [distance_goal(far), elevation_goal(in_front)], 1).
flight:r_offered(el, [distance_goal(near), elevation_goal(in_front)], [4, 5, 8, 14, 18]).
flight:r_reward(el, [distance_goal(near), elevation_goal(in_front)], 4, -331.0, 331).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 4, [distance_goal(close), elevation_goal(down)], 1).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 4, [distance_goal(close), elevation_goal(in_front)], 7).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 4, [distance_goal(near), elevation_goal(in_front)], 323).
flight:r_reward(el, [distance_goal(near), elevation_goal(in_front)], 5, -389.0, 389).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 5, [distance_goal(close), elevation_goal(in_front)], 9).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 5, [distance_goal(near), elevation_goal(in_front)], 380).
flight:r_reward(el, [distance_goal(near), elevation_goal(in_front)], 8, -321.0, 363).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 8, [distance_goal(close), elevation_goal(in_front)], 12).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 8, [distance_goal(far), elevation_goal(in_front)], 2).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 8, [distance_goal(near), elevation_goal(in_front)], 348).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 8, [distance_goal(near), elevation_goal(up)], 1).
flight:r_reward(el, [distance_goal(near), elevation_goal(in_front)], 14, -105.0, 105).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 14, [distance_goal(close), elevation_goal(in_front)], 8).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 14, [distance_goal(near), elevation_goal(in_front)], 97).
flight:r_reward(el, [distance_goal(near), elevation_goal(in_front)], 18, -26.0, 26).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 18, [distance_goal(near), elevation_goal(in_front)], 26).
flight:r_offered(el, [distance_goal(near), elevation_goal(up)], [20]).
flight:r_reward(el, [distance_goal(near), elevation_goal(up)], 20, 20.0, 1).
flight:r_transition(el, [distance_goal(near), elevation_goal(up)], 20, [distance_goal(far), elevation_goal(up)], 1).
