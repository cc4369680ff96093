%  The estimated r-MDP of domain module flight (al: 133 r-states, 296 pairs, 193287 steps, el: 13 r-states, 38 pairs, 193287 steps), counted by pyrelrl from:
%    5 demonstration episodes: traces/00_pid.jsonl, traces/01_pid-noisy.jsonl, traces/02_pid-laggy.jsonl, traces/03_novice.jsonl, traces/04_pid.jsonl
%    100 greedy episodes of the policy (evaluation seed 0), in its training environment (config.toml)
%  r_transition(Kind, RState, Id, NextRState, Count), r_reward(Kind, RState, Id, Sum,
%  Count), r_offered(Kind, RState, Ids); [terminal(Outcome)] is how an episode ended.
%  After load.pl: relrl:r_transition_probability(Module, Kind, RState, Id, Next, P),
%  relrl:explain(Module, Kind, State, Why).
:- dynamic flight:r_transition/5, flight:r_reward/5, flight:r_offered/3.
:- multifile flight:r_transition/5, flight:r_reward/5, flight:r_offered/3.

flight:r_offered(al, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], [61]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 61, 20.0, 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 61, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 61, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], [22]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 22, 910.0, 71).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 22, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 24).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 22, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 22, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 23).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 22, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 22, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 22, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 12).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 22, [terminal(no_action)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 22, [terminal(trace_end)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], [247]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 247, 20.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 247, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], [165]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 165, 20.0, 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 165, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 165, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], [230]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 230, 40.0, 5).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 230, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 230, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 230, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 230, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], [179]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 179, 160.0, 10).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 179, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 179, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 179, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 179, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 179, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 179, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 179, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 179, [terminal(end)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], [166, 235]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166, 1100.0, 83).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 28).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 39).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 14).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166, [terminal(end)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 235, 40.0, 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 235, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], [205]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 205, 520.0, 66).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 205, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 17).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 205, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 23).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 205, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 18).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 205, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 7).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 205, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], [245]).
flight:r_reward(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 245, 0.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 245, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], [3, 4, 19, 239]).
flight:r_reward(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 3, 40.0, 17).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 3, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 3, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 12).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 3, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 3, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 4, 40.0, 9).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 4, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 4, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 4, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 19, 20.0, 8).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 19, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 19, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 19, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 239, 0.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 239, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], [58, 443]).
flight:r_reward(al, [distance_goal(close), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 58, 0.0, 5).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 58, [distance_goal(close), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 58, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 58, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], [54]).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 54, 20.0, 4).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 54, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 54, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 54, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], [20, 59, 237]).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 20, 0.0, 8).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 20, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 20, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 20, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 20, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 59, 0.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 59, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 237, 20.0, 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 237, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 237, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], [23, 38]).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 23, 160.0, 22).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 23, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 8).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 23, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 23, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 23, [terminal(trace_end)], 2).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 38, 20.0, 11).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 38, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 38, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 38, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], [21, 37]).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 21, -20.0, 21).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 21, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 21, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 21, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 21, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 21, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 21, [terminal(end)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 21, [terminal(no_action)], 8).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 37, 0.0, 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 37, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 3).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], [164, 246]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 164, 0.0, 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 164, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 164, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 246, 0.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 246, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], [249, 250]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 249, 0.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 249, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 250, 0.0, 4).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 250, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 250, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 3).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], [46, 223, 253]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 46, 20.0, 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 46, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 46, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 223, 40.0, 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 223, [terminal(trace_end)], 2).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 253, 0.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 253, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], [177]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 177, 0.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 177, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], [451]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 451, 40.0, 7).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 451, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 451, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 451, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 451, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], [178]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 178, 30.0, 11).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 178, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 178, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 178, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 178, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 178, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 178, [terminal(no_action)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], [204]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 204, 0.0, 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 204, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 204, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], [234]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 234, 0.0, 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 234, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 234, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], [228, 233]).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 228, 20.0, 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 228, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 228, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 233, 20.0, 19).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 233, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 12).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 233, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 233, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 233, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], [27, 28, 126, 127, 184]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 27, 0.0, 1703).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 27, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 1302).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 27, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 381).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 27, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 27, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 6).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 28, 0.0, 23).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 28, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 18).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 28, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 28, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 28, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 126, 0.0, 39).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 126, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 37).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 126, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 127, 0.0, 41).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 127, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 25).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 127, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 127, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 127, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 184, 0.0, 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 184, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 184, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], [128, 129, 186, 206, 207]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 128, 0.0, 264).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 128, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 178).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 128, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 86).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 129, 0.0, 22).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 129, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 21).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 129, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 186, 0.0, 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 186, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 186, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 186, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 206, 0.0, 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 206, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 206, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 206, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 207, 0.0, 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 207, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 207, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 207, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 207, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], [29, 30, 55, 185, 208]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 29, 0.0, 11290).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 29, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 31).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 29, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 87).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 29, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 10876).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 29, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 29, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 81).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 29, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 29, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 207).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 29, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 30, 0.0, 61).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 30, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 30, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 58).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 30, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 55, 0.0, 27).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 55, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 27).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 185, 0.0, 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 185, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 185, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 208, 0.0, 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 208, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 208, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 4).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], [124, 196]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 124, 0.0, 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 124, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 124, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 196, 0.0, 198).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 196, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 146).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 196, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 196, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 44).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 196, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], [122, 123, 216]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 122, 0.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 122, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 123, 0.0, 107).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 123, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 123, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 50).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 123, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 53).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 123, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 216, 0.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 216, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], [183]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 183, 0.0, 73).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 183, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 52).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 183, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 183, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 183, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], [6]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 6, 0.0, 353).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 6, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 169).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 6, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 180).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 6, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], [47, 180, 241, 242]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 47, 0.0, 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 47, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 47, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 47, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 180, 0.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 180, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 180, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 241, 0.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 241, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 242, 0.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 242, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], [5, 240]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 5, 0.0, 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 5, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 5, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 240, 0.0, 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 240, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 240, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 240, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], [24, 25, 26]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 24, 0.0, 44).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 24, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 17).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 24, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 27).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 25, 0.0, 1717).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 25, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 308).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 25, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 1392).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 25, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 25, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 25, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 12).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 26, 0.0, 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 26, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 6).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], [130, 252]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 130, 0.0, 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 130, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 130, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 130, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 7).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 252, 0.0, 385).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 252, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 289).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 252, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 96).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], [131]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 131, 0.0, 359).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 131, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 47).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 131, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 28).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 131, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 103).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 131, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 164).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 131, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 131, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 131, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 131, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 9).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], [125, 197]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 125, 0.0, 789).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 125, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 178).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 125, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 125, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 606).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 125, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 197, 0.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 197, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], [181, 182, 251]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 181, 0.0, 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 181, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 10).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 182, 0.0, 234).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 182, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 182, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 182, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 182, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 108).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 182, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 105).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 182, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 251, 0.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 251, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], [229, 360]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 229, 0.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 229, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 229, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 360, 0.0, 145).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 360, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 360, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 118).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 360, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 21).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 360, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], [81, 188]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 81, 0.0, 38).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 81, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 17).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 81, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 81, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 16).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 188, 0.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 188, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], [88, 413]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 88, 0.0, 1560).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 88, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 1138).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 88, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 418).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 88, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 88, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], [82]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 82, 0.0, 855).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 82, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 411).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 82, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 412).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 82, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 16).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 82, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 82, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 82, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 82, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], [89, 325, 423]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 89, 0.0, 16).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 89, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 89, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 4).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 325, 0.0, 598).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 325, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 364).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 325, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 185).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 325, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 34).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 325, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 15).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], [84]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84, 0.0, 195).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 71).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 89).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 14).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], [85]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 85, 0.0, 213).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 85, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 150).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 85, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 25).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 85, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 85, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 85, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 85, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 85, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], [63, 67, 74, 146, 293]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 63, 0.0, 99).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 63, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 55).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 63, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 16).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 63, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 27).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 63, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 67, 0.0, 82).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 67, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 70).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 67, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 67, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 74, 0.0, 56).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 74, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 23).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 74, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 30).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 74, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 146, 0.0, 1527).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 146, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 440).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 146, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 973).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 146, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 25).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 146, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 50).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 146, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 17).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 146, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 146, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 146, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 146, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 146, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], [64, 65, 66, 70, 144]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 64, 0.0, 86).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 64, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 73).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 64, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 13).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 65, 0.0, 1656).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 65, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 1083).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 65, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 52).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 65, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 477).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 65, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 23).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 65, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 65, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 65, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 65, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 66, 0.0, 35).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 66, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 66, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 21).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 66, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 5).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 70, 0.0, 63).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 70, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 25).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 70, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 38).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 144, 0.0, 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 144, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 144, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], [1, 43, 44, 62, 221]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, 0.0, 15446).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 678).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 13762).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 37).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 658).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 25).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 179).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 63).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 37).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 43, 0.0, 396).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 43, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 26).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 43, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 366).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 43, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 43, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 43, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 44, 0.0, 388).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 44, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 41).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 44, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 339).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 44, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 44, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 44, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 6).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 62, 0.0, 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 62, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 62, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 5).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 221, 0.0, 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 221, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 221, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], [68, 75, 79, 80, 145]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 68, 0.0, 55).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 68, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 68, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 35).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 68, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 18).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 68, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, 0.0, 169).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 41).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 99).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 79, 0.0, 49).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 79, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 79, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 39).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 79, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 79, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 80, 0.0, 17).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 80, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 80, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 80, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 145, 0.0, 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 145, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 145, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 16).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 145, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 3).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], [76, 143, 219, 220, 326]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 76, 0.0, 2720).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 76, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 570).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 76, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 2139).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 76, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 76, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 76, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 143, 0.0, 31).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 143, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 143, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 19).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 219, 0.0, 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 219, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 219, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 219, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 4).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 220, 0.0, 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 220, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 220, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], [18, 50, 51, 69]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 18, 0.0, 42943).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 18, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 18, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 105).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 18, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 18, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 18, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 41870).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 18, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 46).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 18, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 18, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 735).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 18, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 146).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 18, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 18, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 50, 0.0, 210).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 50, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 50, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 50, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 50, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 174).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 51, 0.0, 37).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 51, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 51, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 51, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 33).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 69, 0.0, 64).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 69, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 69, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 69, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 36).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 69, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 24).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 69, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], [73, 254, 255, 294, 295]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 73, 0.0, 129).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 73, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 48).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 73, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 73, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 69).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 73, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 73, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 73, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 4).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 295, 0.0, 2246).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 295, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 194).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 295, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 45).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 295, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 1202).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 295, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 767).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 295, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 295, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 295, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 295, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 295, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 295, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 295, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 295, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 295, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], [71, 77, 78, 83, 93]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 71, 0.0, 48).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 71, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 71, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 32).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 71, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 7).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 77, 0.0, 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 77, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 14).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 78, 0.0, 1039).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 78, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 34).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 78, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 78, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 78, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 98).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 78, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 348).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 78, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 468).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 78, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 78, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 78, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 78, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 78, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 71).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 83, 0.0, 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 83, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 83, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 18).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 93, 0.0, 21).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 93, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 21).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], [72, 173, 224, 313, 374]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 72, 0.0, 46).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 72, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 72, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 72, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 35).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 72, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 7).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 173, 0.0, 18).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 173, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 173, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 173, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 12).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, 0.0, 20745).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 127).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 394).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 228).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 19384).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 426).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 45).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 95).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], [10, 11, 132, 133, 139]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 10, 0.0, 492).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 10, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 10, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 347).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 10, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 141).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 11, 0.0, 38).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 11, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 29).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 11, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 9).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 132, 0.0, 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 132, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 12).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 133, 0.0, 55).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 133, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 133, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 133, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 31).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 133, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 133, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 14).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 139, 0.0, 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 139, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 12).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], [15, 49, 56, 135, 136]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 15, 0.0, 35).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 15, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 22).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 15, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 15, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 49, 0.0, 45).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 49, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 39).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 49, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 49, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 56, 0.0, 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 56, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 56, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 56, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 56, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 56, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 135, 0.0, 86).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 135, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 72).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 135, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 14).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 136, 0.0, 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 136, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 136, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], [12, 13, 14, 134, 217]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 12, 0.0, 18121).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 12, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 12, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 12, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 12, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 409).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 12, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 12, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 12, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 17662).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 12, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 31).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 13, 0.0, 33).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 13, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 13, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 31).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 14, 0.0, 103).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 14, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 14, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 85).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 14, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 7).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 134, 0.0, 26).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 134, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 134, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 134, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 9).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 217, 0.0, 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 217, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 217, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], [170]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 170, 0.0, 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 170, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 170, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 3).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], [168]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 168, 0.0, 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 168, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 168, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 4).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], [169]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 169, 0.0, 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 169, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 169, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 169, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], [48, 238, 317, 359, 411]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 48, 0.0, 17).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 48, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 48, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 48, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 48, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 12).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 238, 0.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 238, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 317, 0.0, 1248).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 317, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 317, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 317, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 751).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 317, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 197).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 317, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 222).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 317, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 51).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 317, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 317, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], [141, 142, 172]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 141, 0.0, 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 141, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 142, 0.0, 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 142, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 142, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 142, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 142, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 4).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 172, 0.0, 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 172, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 172, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 172, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], [52, 209, 210, 231, 232]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 52, 0.0, 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 52, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 52, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 52, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 209, 0.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 209, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 210, 0.0, 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 210, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 4).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 231, 0.0, 947).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 231, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 231, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 231, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 231, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 231, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 269).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 231, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 521).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 231, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 51).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 231, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 91).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 231, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 232, 0.0, 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 232, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 232, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], [7, 8, 9, 35, 39]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 7, 0.0, 65).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 7, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 7, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 7, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 50).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 8, 0.0, 24).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 8, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 8, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 8, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 19).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 9, 0.0, 1090).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 9, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 9, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 9, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 9, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 9, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 49).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 9, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 9, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 702).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 9, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 313).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 9, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 35, 0.0, 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 35, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 35, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 35, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 4).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 39, 0.0, 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 39, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 39, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], [40, 41, 60, 137, 140]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 40, 0.0, 30).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 40, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 30).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 41, 0.0, 60).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 41, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 41, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 41, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 42).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 41, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 14).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 60, 0.0, 38).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 60, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 60, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 60, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 21).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 60, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 13).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 137, 0.0, 24).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 137, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 137, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 137, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 9).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 140, 0.0, 30).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 140, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 140, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 26).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], [16, 17, 53, 138, 218]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 16, 0.0, 154).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 16, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 16, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 16, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 143).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 17, 0.0, 15001).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 17, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 281).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 17, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 17, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 62).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 17, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 23).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 17, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 24).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 17, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 17, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 14425).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 17, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 17, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 173).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 53, 0.0, 51).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 53, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 53, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 53, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 53, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 43).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 138, 0.0, 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 138, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 138, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 218, 0.0, 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 218, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 218, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 218, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], [171, 346, 410, 422]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 171, 0.0, 876).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 171, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 48).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 171, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 161).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 171, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 185).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 171, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 479).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 171, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 171, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], [167, 187]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 167, 0.0, 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 167, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 167, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 187, 0.0, 64).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 187, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 187, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 187, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 187, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 187, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 187, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 187, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 30).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 187, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 25).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], [211]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 211, 0.0, 687).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 211, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 211, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 34).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 211, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 18).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 211, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 28).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 211, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 211, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 378).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 211, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 226).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 211, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], [86]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 86, 0.0, 29).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 86, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 86, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 86, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 86, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 86, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 86, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], [91]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 91, 0.0, 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 91, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 91, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 91, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 8).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], [87]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 87, 0.0, 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 87, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 87, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 87, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 87, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 87, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], [103, 284, 298, 302, 316]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 103, 0.0, 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 103, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 103, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 316, 0.0, 1461).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 316, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 66).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 316, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 316, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 1044).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 316, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 327).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 316, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 4).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], [102, 281, 282, 329, 330]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 102, 0.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 102, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 281, 0.0, 2032).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 281, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 54).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 281, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 281, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1490).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 281, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 465).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 281, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 281, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], [213, 278, 279, 280, 283]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 213, 0.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 213, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 279, 0.0, 2216).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 279, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 279, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 81).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 279, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 371).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 279, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 1732).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 279, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 279, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 279, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 279, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 8).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], [94, 99, 104, 198, 291]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 94, 0.0, 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 94, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 6).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 99, 0.0, 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 99, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 5).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 104, 0.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 104, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 198, 0.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 198, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 291, 0.0, 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 291, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 13).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], [100, 256, 299, 324, 432]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 100, 0.0, 2291).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 100, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 29).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 100, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 18).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 100, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 1638).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 100, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 589).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 100, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 100, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 7).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], [292, 327, 328]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 328, 0.0, 365).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 328, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 18).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 328, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 328, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 328, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 27).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 328, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 259).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 328, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 328, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 45).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 328, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], [90, 95, 96, 212]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 90, 0.0, 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 90, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 90, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 3).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 95, 0.0, 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 95, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 5).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 96, 0.0, 48).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 96, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 96, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 96, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 96, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 22).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 96, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 96, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 6).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 212, 0.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 212, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], [92, 300, 301]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 92, 0.0, 47).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 92, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 92, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 92, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 92, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 27).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 92, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 300, 0.0, 4460).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 300, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 300, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 70).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 300, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 605).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 300, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 3757).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 300, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 300, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 25).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], [189]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 189, 0.0, 1472).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 189, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 189, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 189, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 23).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 189, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 189, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 189, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 189, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 704).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 189, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 729).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 189, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 189, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 4).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], [97, 262, 285, 288, 289]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 97, 0.0, 18).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 97, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 97, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 97, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 97, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 262, 0.0, 1916).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 262, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 262, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 311).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 262, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 262, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 262, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 262, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1528).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 262, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 45).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 262, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 262, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 7).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], [98, 101, 257, 286, 287]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 98, 0.0, 3959).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 98, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 24).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 98, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 142).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 98, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 538).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 98, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 3241).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 98, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 98, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 98, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 7).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 101, 0.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 101, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], [258, 259, 260, 261, 290]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 258, 0.0, 1160).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 258, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 258, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 77).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 258, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 258, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 258, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 258, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 258, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 106).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 258, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 939).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 258, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 258, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 4).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], [373, 401, 402, 420, 445]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 402, 240.0, 88).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 402, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 402, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 32).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 402, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 8).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 402, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 34).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 402, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 11).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], [356, 357, 358, 428]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 356, 0.0, 27).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 356, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 356, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 356, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 16).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 356, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 356, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 8).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], [392]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 392, 40.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 392, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 392, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 392, [distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], [266, 427, 446]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 446, 1230.0, 624).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 446, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 16).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 446, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 446, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 13).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 446, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 446, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 446, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 20).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 446, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 446, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 31).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 446, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 446, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 44).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 446, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 446, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 399).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 446, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 58).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 446, [terminal(end)], 17).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 446, [terminal(no_action)], 3).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], [394]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 394, 230.0, 473).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 394, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 394, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 394, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 394, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 394, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 394, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 15).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 394, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 394, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 9).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 394, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 394, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 219).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 394, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 186).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 394, [terminal(end)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 394, [terminal(no_action)], 15).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], [430]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 430, 20.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 430, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 430, [distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], [195, 214, 336, 337, 363]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 195, 0.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 195, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 195, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 214, 0.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 214, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], [121, 193, 321, 322, 339]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 121, 0.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 121, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 121, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 193, 0.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 193, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 193, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 322, 40.0, 55).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 322, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 29).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 322, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 322, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 25).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], [194, 335, 338, 340, 364]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 194, 0.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 194, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], [380]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 380, 0.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 380, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], [306]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 306, 100.0, 11).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 306, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 306, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 306, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 306, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 306, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 306, [terminal(end)], 2).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], [375]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 375, 0.0, 25).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 375, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 375, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 375, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 375, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 375, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 9).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], [412]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 412, 100.0, 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 412, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 412, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 412, [terminal(end)], 3).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], [119]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 119, 0.0, 13).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 119, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 119, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 119, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 119, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 8).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], [120, 361]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 120, 1540.0, 557).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 120, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 20).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 120, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 15).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 120, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 60).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 120, [distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 120, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 12).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 120, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 31).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 120, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 405).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 120, [terminal(end)], 13).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], [215]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 215, 80.0, 312).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 215, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 10).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 215, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 18).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 215, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 215, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 215, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 215, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 118).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 215, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 158).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], [396]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 396, 0.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 396, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], [384]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 384, 0.0, 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 384, [distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 384, [distance_goal(near), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], [417]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 417, -20.0, 26).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 417, [distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 10).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 417, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 9).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 417, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 417, [distance_goal(near), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 417, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 417, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 417, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 417, [terminal(no_action)], 2).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], [158, 159, 174, 175, 296]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 158, 0.0, 12).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 158, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 158, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 11).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 159, 0.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 159, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 159, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 174, 0.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 174, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 175, 0.0, 58).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 175, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 175, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 31).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 175, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 14).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 175, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 175, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 175, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 3).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], [150, 151, 222, 236, 367]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 150, 0.0, 8).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 150, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 150, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 151, 0.0, 9).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 151, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 151, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 3).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 222, 0.0, 20).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 222, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 10).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 222, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 222, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 222, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 236, 0.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 236, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], [2, 36, 45, 243, 264]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2, 0.0, 707).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 11).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2, [distance_goal(close), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 682).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, 0.0, 138).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 23).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 98).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 45, 0.0, 105).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 45, [distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 45, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 45, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 96).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 45, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 243, 0.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 243, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 243, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], [147, 176, 409]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 147, 0.0, 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 147, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 147, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 4).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 176, 0.0, 12).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 176, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 176, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 9).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 176, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], [149, 304, 305, 376, 398]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 149, 0.0, 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 149, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 149, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 305, 0.0, 14).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 305, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 9).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 305, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 305, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], [31, 57, 148, 263]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 31, 0.0, 2671).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 31, [distance_goal(close), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 31, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 31, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 31, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 31, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 31, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 31, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 2489).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 31, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 68).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 31, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 103).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 57, 0.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 57, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 57, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 148, 0.0, 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 148, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 148, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], [157, 201, 388, 389]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 157, 0.0, 8).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 157, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 157, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 157, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 201, 0.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 201, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 201, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 388, -20.0, 28).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 388, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 388, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 388, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 13).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 388, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 9).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 388, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 388, [terminal(no_action)], 2).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], [152, 153, 154, 155, 200]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 152, 0.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 152, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 153, 0.0, 8).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 153, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 153, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 154, 0.0, 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 154, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 5).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 155, 0.0, 219).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 155, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 155, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 208).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 155, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 155, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 5).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 200, 0.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 200, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], [156, 225, 244, 421]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 156, 0.0, 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 156, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 156, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 156, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 225, 0.0, 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 225, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 225, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 3).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 244, 0.0, 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 244, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 244, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 244, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 244, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 4).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 421, -20.0, 1557).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 421, [distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 421, [distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 11).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 421, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 421, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 210).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 421, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 1240).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 421, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 421, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 421, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 34).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 421, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 421, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 421, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 41).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 421, [terminal(no_action)], 2).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], [355, 404, 408, 429, 438]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 355, 20.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 355, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 355, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], [385]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 385, 20.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 385, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 385, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], [265, 391, 419]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 391, 0.0, 100).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 391, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 391, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 391, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 59).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 391, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 39).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], [42, 390]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 42, 0.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 42, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 390, 0.0, 11).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 390, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 390, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 390, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 390, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 4).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], [34, 349, 350, 351, 393]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 34, 0.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 34, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 350, -10.0, 214).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 350, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 350, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 350, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 350, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 167).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 350, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 33).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 350, [terminal(no_action)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], [32, 33, 348, 370, 414]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 32, -10.0, 6365).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 32, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 11).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 32, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 32, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 32, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 229).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 32, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 12).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 32, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 32, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 32, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 32, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 6091).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 32, [terminal(no_action)], 9).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 33, 0.0, 14).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 33, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 33, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 33, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 33, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 6).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], [386]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 386, -50.0, 169).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 386, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 386, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 386, [distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 386, [distance_goal(near), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 386, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 386, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 386, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 30).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 386, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 125).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 386, [terminal(no_action)], 5).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], [399]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 399, 0.0, 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 399, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 6).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], [400]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 400, -40.0, 80).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 400, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 41).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 400, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 35).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 400, [terminal(no_action)], 4).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], [107, 333, 381, 382, 383]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 107, 0.0, 11).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 107, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 107, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 107, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 4).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 333, 0.0, 114).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 333, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 92).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 333, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 22).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], [105, 106, 114, 115, 192]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 105, 0.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 105, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 106, 0.0, 26).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 106, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 106, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 12).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 106, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 11).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 114, 0.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 114, [distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 114, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 115, 0.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 115, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 3).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 192, 0.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 192, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 2).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], [116, 331, 332, 334, 362]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 116, 0.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 116, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 3).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 332, 10.0, 45).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 332, [distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 332, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 16).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 332, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 26).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 332, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 332, [terminal(no_action)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], [109, 163, 190]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 109, 0.0, 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 109, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 109, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 109, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 163, 0.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 163, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 163, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 163, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 190, 0.0, 11).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 190, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 190, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 190, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 190, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], [112, 368, 369]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 112, 0.0, 8).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 112, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 112, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 112, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 5).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 368, 0.0, 397).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 368, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 368, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 368, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 368, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 368, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 266).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 368, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 123).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], [226, 248]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 226, 0.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 226, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 226, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 226, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 248, 0.0, 115).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 248, [distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 248, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 9).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 248, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 248, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 248, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 64).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 248, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 18).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 248, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 20).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], [110]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 110, 0.0, 16).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 110, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 10).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 110, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 110, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], [111, 439]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 111, 0.0, 629).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 111, [distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 111, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 111, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 111, [distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 111, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 111, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 122).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 111, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 492).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], [199]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 199, 60.0, 219).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 199, [distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 199, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 199, [distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 199, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 199, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 199, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 199, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 105).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 199, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 105).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 199, [terminal(end)], 2).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], [108, 117, 118, 161, 162]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 108, 0.0, 9).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 108, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 108, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 7).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 117, 0.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 117, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 118, 0.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 118, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 118, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 161, 0.0, 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 161, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 161, [distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 161, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 162, 0.0, 157).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 162, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 162, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 162, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 10).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 162, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 162, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 162, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 162, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 39).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 162, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 102).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], [113, 191, 202, 203, 320]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 113, 0.0, 10).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 113, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 113, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 6).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 191, 0.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 191, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 191, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 202, 0.0, 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 202, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 203, 0.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 203, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 320, 0.0, 514).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 320, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 320, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 320, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 20).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 320, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 8).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 320, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 320, [distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 320, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 337).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 320, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 144).
flight:r_offered(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], [160, 227, 297, 318, 319]).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 160, 0.0, 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 160, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 160, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 227, 0.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 227, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_reward(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 319, 20.0, 2571).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 319, [distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 319, [distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 10).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 319, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 319, [distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 10).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 319, [distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 319, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 319, [distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 319, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 319, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 319, [distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 119).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 319, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 8).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 319, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 319, [distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 45).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 319, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 85).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 319, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 18).
flight:r_transition(al, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 319, [distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 2255).
flight:r_offered(el, [distance_goal(close), elevation_goal(down)], [17, 23, 28, 29, 34]).
flight:r_reward(el, [distance_goal(close), elevation_goal(down)], 17, 40.0, 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 17, [distance_goal(far), elevation_goal(in_front)], 2).
flight:r_reward(el, [distance_goal(close), elevation_goal(down)], 23, 40.0, 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 23, [distance_goal(far), elevation_goal(in_front)], 2).
flight:r_reward(el, [distance_goal(close), elevation_goal(down)], 28, 0.0, 3).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 28, [distance_goal(close), elevation_goal(down)], 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 28, [distance_goal(close), elevation_goal(far_down)], 1).
flight:r_reward(el, [distance_goal(close), elevation_goal(down)], 29, 1140.0, 145).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 29, [distance_goal(close), elevation_goal(down)], 75).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 29, [distance_goal(close), elevation_goal(far_down)], 6).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 29, [distance_goal(close), elevation_goal(in_front)], 5).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 29, [distance_goal(far), elevation_goal(up)], 57).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 29, [terminal(no_action)], 2).
flight:r_reward(el, [distance_goal(close), elevation_goal(down)], 34, 20.0, 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 34, [distance_goal(far), elevation_goal(in_front)], 1).
flight:r_offered(el, [distance_goal(close), elevation_goal(far_down)], [33]).
flight:r_reward(el, [distance_goal(close), elevation_goal(far_down)], 33, 340.0, 31).
flight:r_transition(el, [distance_goal(close), elevation_goal(far_down)], 33, [distance_goal(close), elevation_goal(far_down)], 13).
flight:r_transition(el, [distance_goal(close), elevation_goal(far_down)], 33, [distance_goal(far), elevation_goal(in_front)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(far_down)], 33, [distance_goal(far), elevation_goal(up)], 16).
flight:r_transition(el, [distance_goal(close), elevation_goal(far_down)], 33, [terminal(no_action)], 1).
flight:r_offered(el, [distance_goal(close), elevation_goal(far_up)], [25]).
flight:r_reward(el, [distance_goal(close), elevation_goal(far_up)], 25, 760.0, 69).
flight:r_transition(el, [distance_goal(close), elevation_goal(far_up)], 25, [distance_goal(close), elevation_goal(far_up)], 27).
flight:r_transition(el, [distance_goal(close), elevation_goal(far_up)], 25, [distance_goal(far), elevation_goal(down)], 26).
flight:r_transition(el, [distance_goal(close), elevation_goal(far_up)], 25, [distance_goal(far), elevation_goal(in_front)], 8).
flight:r_transition(el, [distance_goal(close), elevation_goal(far_up)], 25, [distance_goal(far), elevation_goal(up)], 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(far_up)], 25, [terminal(end)], 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(far_up)], 25, [terminal(no_action)], 4).
flight:r_offered(el, [distance_goal(close), elevation_goal(in_front)], [6, 9, 10, 13, 19]).
flight:r_reward(el, [distance_goal(close), elevation_goal(in_front)], 6, 60.0, 15).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 6, [distance_goal(close), elevation_goal(down)], 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 6, [distance_goal(close), elevation_goal(in_front)], 10).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 6, [distance_goal(far), elevation_goal(in_front)], 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 6, [distance_goal(far), elevation_goal(up)], 1).
flight:r_reward(el, [distance_goal(close), elevation_goal(in_front)], 9, 60.0, 16).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 9, [distance_goal(close), elevation_goal(down)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 9, [distance_goal(close), elevation_goal(in_front)], 12).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 9, [distance_goal(far), elevation_goal(in_front)], 3).
flight:r_reward(el, [distance_goal(close), elevation_goal(in_front)], 10, 560.0, 80).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 10, [distance_goal(close), elevation_goal(down)], 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 10, [distance_goal(close), elevation_goal(in_front)], 38).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 10, [distance_goal(close), elevation_goal(up)], 12).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 10, [distance_goal(far), elevation_goal(in_front)], 9).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 10, [distance_goal(far), elevation_goal(up)], 15).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 10, [terminal(trace_end)], 4).
flight:r_reward(el, [distance_goal(close), elevation_goal(in_front)], 13, 60.0, 14).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 13, [distance_goal(close), elevation_goal(in_front)], 10).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 13, [distance_goal(close), elevation_goal(up)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 13, [distance_goal(far), elevation_goal(in_front)], 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 13, [distance_goal(far), elevation_goal(up)], 1).
flight:r_reward(el, [distance_goal(close), elevation_goal(in_front)], 19, 40.0, 6).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 19, [distance_goal(close), elevation_goal(down)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 19, [distance_goal(close), elevation_goal(in_front)], 3).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 19, [distance_goal(far), elevation_goal(in_front)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 19, [distance_goal(far), elevation_goal(up)], 1).
flight:r_offered(el, [distance_goal(close), elevation_goal(up)], [11, 24]).
flight:r_reward(el, [distance_goal(close), elevation_goal(up)], 11, 260.0, 31).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 11, [distance_goal(close), elevation_goal(far_up)], 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 11, [distance_goal(close), elevation_goal(up)], 13).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 11, [distance_goal(far), elevation_goal(down)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 11, [distance_goal(far), elevation_goal(in_front)], 6).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 11, [distance_goal(far), elevation_goal(up)], 4).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 11, [terminal(end)], 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 11, [terminal(no_action)], 3).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 11, [terminal(trace_end)], 1).
flight:r_reward(el, [distance_goal(close), elevation_goal(up)], 24, 20.0, 1).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 24, [distance_goal(far), elevation_goal(in_front)], 1).
flight:r_offered(el, [distance_goal(far), elevation_goal(down)], [21, 22, 26, 27, 32]).
flight:r_reward(el, [distance_goal(far), elevation_goal(down)], 21, 0.0, 4).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 21, [distance_goal(far), elevation_goal(down)], 3).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 21, [distance_goal(far), elevation_goal(in_front)], 1).
flight:r_reward(el, [distance_goal(far), elevation_goal(down)], 22, 0.0, 5).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 22, [distance_goal(far), elevation_goal(down)], 3).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 22, [distance_goal(far), elevation_goal(in_front)], 2).
flight:r_reward(el, [distance_goal(far), elevation_goal(down)], 26, 0.0, 4).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 26, [distance_goal(far), elevation_goal(down)], 4).
flight:r_reward(el, [distance_goal(far), elevation_goal(down)], 27, 0.0, 31026).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 27, [distance_goal(far), elevation_goal(down)], 30376).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 27, [distance_goal(far), elevation_goal(in_front)], 400).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 27, [distance_goal(near), elevation_goal(down)], 250).
flight:r_reward(el, [distance_goal(far), elevation_goal(down)], 32, 0.0, 1).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 32, [distance_goal(far), elevation_goal(down)], 1).
flight:r_offered(el, [distance_goal(far), elevation_goal(in_front)], [1, 2, 3, 7, 12]).
flight:r_reward(el, [distance_goal(far), elevation_goal(in_front)], 1, 0.0, 88009).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 1, [distance_goal(far), elevation_goal(down)], 561).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 1, [distance_goal(far), elevation_goal(in_front)], 85779).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 1, [distance_goal(far), elevation_goal(up)], 1538).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 1, [distance_goal(near), elevation_goal(down)], 5).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 1, [distance_goal(near), elevation_goal(in_front)], 124).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 1, [distance_goal(near), elevation_goal(up)], 2).
flight:r_reward(el, [distance_goal(far), elevation_goal(in_front)], 2, 0.0, 3347).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 2, [distance_goal(far), elevation_goal(in_front)], 3338).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 2, [distance_goal(far), elevation_goal(up)], 1).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 2, [distance_goal(near), elevation_goal(in_front)], 8).
flight:r_reward(el, [distance_goal(far), elevation_goal(in_front)], 3, 0.0, 564).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 3, [distance_goal(far), elevation_goal(in_front)], 559).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 3, [distance_goal(near), elevation_goal(in_front)], 5).
flight:r_reward(el, [distance_goal(far), elevation_goal(in_front)], 7, 0.0, 4080).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 7, [distance_goal(far), elevation_goal(down)], 1).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 7, [distance_goal(far), elevation_goal(in_front)], 4064).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 7, [distance_goal(far), elevation_goal(up)], 5).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 7, [distance_goal(near), elevation_goal(in_front)], 10).
flight:r_reward(el, [distance_goal(far), elevation_goal(in_front)], 12, 0.0, 159).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 12, [distance_goal(far), elevation_goal(in_front)], 158).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 12, [distance_goal(near), elevation_goal(in_front)], 1).
flight:r_offered(el, [distance_goal(far), elevation_goal(up)], [15, 16, 30, 31, 35]).
flight:r_reward(el, [distance_goal(far), elevation_goal(up)], 15, 0.0, 45940).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 15, [distance_goal(far), elevation_goal(in_front)], 1567).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 15, [distance_goal(far), elevation_goal(up)], 44199).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 15, [distance_goal(near), elevation_goal(up)], 174).
flight:r_reward(el, [distance_goal(far), elevation_goal(up)], 16, 0.0, 5).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 16, [distance_goal(far), elevation_goal(up)], 5).
flight:r_reward(el, [distance_goal(far), elevation_goal(up)], 30, 0.0, 1).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 30, [distance_goal(far), elevation_goal(in_front)], 1).
flight:r_reward(el, [distance_goal(far), elevation_goal(up)], 31, 0.0, 2).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 31, [distance_goal(far), elevation_goal(up)], 2).
flight:r_reward(el, [distance_goal(far), elevation_goal(up)], 35, 0.0, 1).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 35, [distance_goal(far), elevation_goal(in_front)], 1).
flight:r_offered(el, [distance_goal(near), elevation_goal(down)], [44, 49, 50, 51]).
flight:r_reward(el, [distance_goal(near), elevation_goal(down)], 44, 540.0, 6301).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 44, [distance_goal(close), elevation_goal(down)], 67).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 44, [distance_goal(close), elevation_goal(far_down)], 4).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 44, [distance_goal(close), elevation_goal(in_front)], 7).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 44, [distance_goal(far), elevation_goal(in_front)], 1).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 44, [distance_goal(far), elevation_goal(up)], 27).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 44, [distance_goal(near), elevation_goal(down)], 5973).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 44, [distance_goal(near), elevation_goal(far_down)], 104).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 44, [distance_goal(near), elevation_goal(in_front)], 93).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 44, [terminal(no_action)], 25).
flight:r_offered(el, [distance_goal(near), elevation_goal(far_down)], [37, 38, 39, 55, 56]).
flight:r_reward(el, [distance_goal(near), elevation_goal(far_down)], 39, 180.0, 877).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_down)], 39, [distance_goal(close), elevation_goal(far_down)], 7).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_down)], 39, [distance_goal(far), elevation_goal(in_front)], 26).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_down)], 39, [distance_goal(far), elevation_goal(up)], 68).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_down)], 39, [distance_goal(near), elevation_goal(far_down)], 773).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_down)], 39, [terminal(no_action)], 3).
flight:r_offered(el, [distance_goal(near), elevation_goal(far_up)], [42, 43]).
flight:r_reward(el, [distance_goal(near), elevation_goal(far_up)], 42, 1560.0, 1138).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_up)], 42, [distance_goal(close), elevation_goal(far_up)], 36).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_up)], 42, [distance_goal(far), elevation_goal(down)], 46).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_up)], 42, [distance_goal(far), elevation_goal(in_front)], 86).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_up)], 42, [distance_goal(far), elevation_goal(up)], 1).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_up)], 42, [distance_goal(near), elevation_goal(far_up)], 914).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_up)], 42, [distance_goal(near), elevation_goal(up)], 1).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_up)], 42, [terminal(end)], 43).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_up)], 42, [terminal(no_action)], 11).
flight:r_offered(el, [distance_goal(near), elevation_goal(in_front)], [4, 5, 8, 14, 18]).
flight:r_reward(el, [distance_goal(near), elevation_goal(in_front)], 4, 0.0, 331).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 4, [distance_goal(close), elevation_goal(down)], 1).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 4, [distance_goal(close), elevation_goal(in_front)], 7).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 4, [distance_goal(near), elevation_goal(in_front)], 323).
flight:r_reward(el, [distance_goal(near), elevation_goal(in_front)], 5, 0.0, 389).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 5, [distance_goal(close), elevation_goal(in_front)], 9).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 5, [distance_goal(near), elevation_goal(in_front)], 380).
flight:r_reward(el, [distance_goal(near), elevation_goal(in_front)], 8, 40.0, 363).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 8, [distance_goal(close), elevation_goal(in_front)], 12).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 8, [distance_goal(far), elevation_goal(in_front)], 2).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 8, [distance_goal(near), elevation_goal(in_front)], 348).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 8, [distance_goal(near), elevation_goal(up)], 1).
flight:r_reward(el, [distance_goal(near), elevation_goal(in_front)], 14, 300.0, 2950).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 14, [distance_goal(close), elevation_goal(down)], 2).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 14, [distance_goal(close), elevation_goal(in_front)], 18).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 14, [distance_goal(close), elevation_goal(up)], 1).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 14, [distance_goal(far), elevation_goal(in_front)], 11).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 14, [distance_goal(far), elevation_goal(up)], 4).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 14, [distance_goal(near), elevation_goal(down)], 73).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 14, [distance_goal(near), elevation_goal(in_front)], 2741).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 14, [distance_goal(near), elevation_goal(up)], 97).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 14, [terminal(no_action)], 3).
flight:r_reward(el, [distance_goal(near), elevation_goal(in_front)], 18, 0.0, 26).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 18, [distance_goal(near), elevation_goal(in_front)], 26).
flight:r_offered(el, [distance_goal(near), elevation_goal(up)], [20, 48, 52, 53, 54]).
flight:r_reward(el, [distance_goal(near), elevation_goal(up)], 20, 800.0, 7348).
flight:r_transition(el, [distance_goal(near), elevation_goal(up)], 20, [distance_goal(close), elevation_goal(far_up)], 4).
flight:r_transition(el, [distance_goal(near), elevation_goal(up)], 20, [distance_goal(close), elevation_goal(up)], 5).
flight:r_transition(el, [distance_goal(near), elevation_goal(up)], 20, [distance_goal(far), elevation_goal(down)], 18).
flight:r_transition(el, [distance_goal(near), elevation_goal(up)], 20, [distance_goal(far), elevation_goal(in_front)], 20).
flight:r_transition(el, [distance_goal(near), elevation_goal(up)], 20, [distance_goal(far), elevation_goal(up)], 2).
flight:r_transition(el, [distance_goal(near), elevation_goal(up)], 20, [distance_goal(near), elevation_goal(far_up)], 224).
flight:r_transition(el, [distance_goal(near), elevation_goal(up)], 20, [distance_goal(near), elevation_goal(up)], 7073).
flight:r_transition(el, [distance_goal(near), elevation_goal(up)], 20, [terminal(no_action)], 2).
