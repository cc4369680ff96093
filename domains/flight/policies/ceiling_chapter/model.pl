%  The estimated r-MDP of domain module flight (al: 87 r-states, 87 pairs, 263259 steps, el: 13 r-states, 13 pairs, 263259 steps), counted by pyrelrl from:
%    100 greedy episodes of the policy (evaluation seed 0), in its training environment (config.toml)
%  r_transition(Kind, RState, Id, NextRState, Count), r_reward(Kind, RState, Id, Sum,
%  Count), r_offered(Kind, RState, Ids); [terminal(Outcome)] is how an episode ended.
%  After load.pl: relrl:r_transition_probability(Module, Kind, RState, Id, Next, P),
%  relrl:explain(Module, Kind, State, Why).
:- dynamic flight:r_transition/5, flight:r_reward/5, flight:r_offered/3.
:- multifile flight:r_transition/5, flight:r_reward/5, flight:r_offered/3.

flight:r_offered(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], [11, 12, 13, 14, 15]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 15, 1371.0, 99).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 15, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 14).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 15, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 15).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 15, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 9).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 15, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 21).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 15, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 15, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 15, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 8).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 15, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 14).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 15, [terminal(end)], 9).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], [1, 2, 3, 4, 5]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 2, 40.0, 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 2, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 2, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], [6, 7, 8, 9, 10]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 8, 3098.0, 262).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 8, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 8, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 8, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 75).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 8, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 8, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 18).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 8, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 8, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 46).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 8, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 8, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 8, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 23).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 8, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 8, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 8, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 48).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 8, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 8, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 11).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 8, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 8, [terminal(end)], 19).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], [36, 37, 38, 39, 40]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 39, 40.0, 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 39, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 39, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], [26, 27, 28, 29, 30]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 30, 1133.0, 148).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 30, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 30, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 30, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 13).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 30, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 64).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 30, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 30, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 30, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 19).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 30, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 30, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 30, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 30, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 30, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 17).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 30, [terminal(end)], 6).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], [16, 17, 18, 19, 20]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 19, 1052.0, 61).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 19, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 19, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 19, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 21).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 19, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 19, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 19, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 17).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 19, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 19, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 19, [terminal(end)], 3).
flight:r_offered(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], [21, 22, 23, 24, 25]).
flight:r_reward(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 25, 5739.0, 498).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 25, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 25, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 7).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 25, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 25, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 23).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 25, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 169).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 25, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 25, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 42).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 25, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 43).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 25, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 25, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 16).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 25, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 9).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 25, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 25, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 25, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 25, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 58).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 25, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 60).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 25, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 25, [terminal(end)], 58).
flight:r_offered(al, [distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], [86, 87, 88, 89, 90]).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 87, -8.0, 8).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 87, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 87, [distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_offered(al, [distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], [81, 82, 83, 84, 85]).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 85, -58.0, 58).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 85, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 85, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 30).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 85, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 11).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 85, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 85, [distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 7).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 85, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 85, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], [116, 117, 118, 119, 120]).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 120, -4.0, 4).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 120, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 120, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 120, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], [111, 112, 113, 114, 115]).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 113, -1.0, 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 113, [distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], [101, 102, 103, 104, 105]).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 103, -80.0, 80).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 103, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 103, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 38).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 103, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 29).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 103, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 8).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 103, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 4).
flight:r_offered(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], [91, 92, 93, 94, 95]).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 95, -4.0, 4).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 95, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_offered(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], [96, 97, 98, 99, 100]).
flight:r_reward(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 97, -147.0, 147).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 97, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 97, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 12).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 97, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 32).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 97, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 97, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 69).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 97, [distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 97, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 11).
flight:r_transition(al, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 97, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 17).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], [761, 762, 763, 764, 765]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 764, -82.0, 82).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 764, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 34).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 764, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 48).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], [751, 752, 753, 754, 755]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 752, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 752, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], [756, 757, 758, 759, 760]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 758, -13633.0, 13633).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 758, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 758, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 758, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 13376).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 758, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 758, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 35).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 758, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 218).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], [791, 792, 793, 794, 795]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 792, -3.0, 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 792, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 792, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], [786, 787, 788, 789, 790]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 786, -2.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 786, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 786, [distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], [776, 777, 778, 779, 780]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 780, -5.0, 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 780, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 780, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 780, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], [766, 767, 768, 769, 770]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 768, -254.0, 254).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 768, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 148).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 768, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 103).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 768, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_offered(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], [771, 772, 773, 774, 775]).
flight:r_reward(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 773, -4986.0, 4986).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 773, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 111).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 773, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 773, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 39).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 773, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 4761).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 773, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 773, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 773, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 72).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], [911, 912, 913, 914, 915]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 914, -19.0, 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 914, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 914, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 14).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], [901, 902, 903, 904, 905]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 904, -36.0, 36).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 904, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 904, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 23).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], [906, 907, 908, 909, 910]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 910, -173.0, 173).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 910, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 22).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 910, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 45).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 910, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 29).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 910, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 76).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 910, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], [971, 972, 973, 974, 975]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 971, -3.0, 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 971, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 971, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], [961, 962, 963, 964, 965]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 961, -3.0, 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 961, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 961, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], [966, 967, 968, 969, 970]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 968, -22.0, 22).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 968, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 968, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 18).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 968, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], [941, 942, 943, 944, 945]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 944, -3006.0, 3006).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 944, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1046).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 944, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1551).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 944, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 348).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 944, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 36).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 944, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 944, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 944, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 944, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 944, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], [931, 932, 933, 934, 935]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 934, -10184.0, 10184).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 934, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 7059).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 934, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 934, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 2923).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 934, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 934, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 126).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 934, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 30).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 934, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 934, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 4).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], [936, 937, 938, 939, 940]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 939, -24062.0, 24062).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 939, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 939, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 411).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 939, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 19179).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 939, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 16).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 939, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 220).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 939, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 3531).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 939, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 27).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 939, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 422).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 939, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 6).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 939, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 217).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 939, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 24).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 939, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 939, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], [926, 927, 928, 929, 930]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 929, -4160.0, 4160).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 929, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 2656).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 929, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 922).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 929, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 267).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 929, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 313).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 929, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], [916, 917, 918, 919, 920]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 920, -11758.0, 11758).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 920, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 2529).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 920, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 8770).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 920, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 87).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 920, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 326).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 920, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 9).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 920, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 36).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 920, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], [921, 922, 923, 924, 925]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 924, -12327.0, 12327).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 924, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 924, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 112).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 924, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 110).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 924, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 2883).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 924, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 8222).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 924, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 924, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 21).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 924, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 193).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 924, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 688).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 924, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 17).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 924, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 66).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 924, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 924, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], [956, 957, 958, 959, 960]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 958, -1652.0, 1652).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 958, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 951).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 958, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 958, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 689).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 958, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 958, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 958, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 958, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 958, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 958, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], [946, 947, 948, 949, 950]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 947, -6748.0, 6748).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 947, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 3573).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 947, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 3115).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 947, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 11).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 947, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 32).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 947, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 947, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 947, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 6).
flight:r_offered(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], [951, 952, 953, 954, 955]).
flight:r_reward(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 953, -42997.0, 42997).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 953, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 953, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 428).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 953, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2881).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 953, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 950).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 953, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 953, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 36305).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 953, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 112).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 953, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 2253).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 953, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 953, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 953, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 953, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 953, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 43).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 953, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 953, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 6).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], [836, 837, 838, 839, 840]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 839, -79.0, 79).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 839, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 839, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 29).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 839, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 47).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 839, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], [826, 827, 828, 829, 830]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 828, -1217.0, 1217).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 828, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 535).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 828, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 565).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 828, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 65).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 828, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 52).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], [831, 832, 833, 834, 835]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 834, -5984.0, 5984).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 834, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 834, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 38).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 834, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 834, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 23).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 834, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 681).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 834, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 3406).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 834, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 107).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 834, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1727).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], [866, 867, 868, 869, 870]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 866, -7910.0, 7910).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 866, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 462).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 866, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 508).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 866, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 4991).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 866, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1914).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 866, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 24).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 866, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 11).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], [856, 857, 858, 859, 860]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 857, -609.0, 609).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 857, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 61).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 857, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 48).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 857, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 857, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 857, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 267).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 857, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 191).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 857, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 857, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 857, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 857, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], [861, 862, 863, 864, 865]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 862, -2865.0, 2865).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 862, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 38).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 862, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 158).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 862, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 862, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 17).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 862, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 868).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 862, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1583).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 862, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 22).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 862, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 102).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 862, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 61).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 862, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 862, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 4).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], [851, 852, 853, 854, 855]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 853, -9388.0, 9388).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 853, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 853, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 637).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 853, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 22).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 853, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 853, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 853, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 7158).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 853, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1480).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 853, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 73).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 853, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 14).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], [841, 842, 843, 844, 845]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 842, -1507.0, 1507).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 842, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 842, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 842, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 842, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 29).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 842, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 38).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 842, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 98).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 842, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 15).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 842, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 613).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 842, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 696).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 842, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], [846, 847, 848, 849, 850]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 848, -65655.0, 65655).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 848, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 848, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 34).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 848, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 848, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 848, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 848, [distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 2939).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 848, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 848, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 1651).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 848, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 64).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 848, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 17).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 848, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 121).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 848, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 60426).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 848, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 848, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 377).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], [881, 882, 883, 884, 885]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 882, -175.0, 175).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 882, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 882, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 882, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 142).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 882, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 18).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], [871, 872, 873, 874, 875]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 872, -85.0, 85).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 872, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 10).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 872, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 13).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 872, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 19).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 872, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 43).
flight:r_offered(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], [876, 877, 878, 879, 880]).
flight:r_reward(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 876, -4577.0, 4577).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 876, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 64).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 876, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 876, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 876, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 20).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 876, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 1906).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 876, [distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 442).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 876, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 157).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 876, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 1966).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 876, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 876, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 4).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], [981, 982, 983, 984, 985]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 985, -2.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 985, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 985, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], [1046, 1047, 1048, 1049, 1050]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 1049, -16.0, 16).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 1049, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 1049, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 1049, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 1049, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], [1036, 1037, 1038, 1039, 1040]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1036, -18.0, 18).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1036, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1036, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1036, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1036, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 8).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], [1041, 1042, 1043, 1044, 1045]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 1042, -25.0, 25).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 1042, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 1042, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 12).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 1042, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 5).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], [1016, 1017, 1018, 1019, 1020]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1017, -1.0, 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1017, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], [1006, 1007, 1008, 1009, 1010]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 1010, -8.0, 8).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 1010, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 1010, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 4).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], [991, 992, 993, 994, 995]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 995, -25.0, 25).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 995, [distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 995, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 21).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], [996, 997, 998, 999, 1000]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 1000, -2.0, 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 1000, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 1000, [distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], [1031, 1032, 1033, 1034, 1035]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1035, -14.0, 14).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1035, [distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1035, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1035, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1035, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1035, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 8).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], [1021, 1022, 1023, 1024, 1025]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1025, -46.0, 46).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1025, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1025, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1025, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1025, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 34).
flight:r_offered(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], [1026, 1027, 1028, 1029, 1030]).
flight:r_reward(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1030, -38.0, 38).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1030, [distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1030, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1030, [distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1030, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1030, [distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1030, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 7).
flight:r_transition(al, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1030, [distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 21).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], [386, 387, 388, 389, 390]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 388, 1070.0, 148).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 388, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 20).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 388, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 388, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 22).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 388, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 388, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 388, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 388, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 26).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 388, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 388, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 49).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 388, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 13).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], [381, 382, 383, 384, 385]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 383, 1004.0, 319).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 383, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 383, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 63).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 383, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 383, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 11).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 383, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 383, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 24).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 383, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 383, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 383, [distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 383, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 25).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 383, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 383, [distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 383, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 8).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 383, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 156).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 383, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 10).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 383, [terminal(end)], 4).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], [401, 402, 403, 404, 405]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 404, 138.0, 72).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 404, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 404, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 404, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 404, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 10).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 404, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 404, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 404, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 404, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 404, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 404, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 15).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 404, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 404, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 404, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 18).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], [391, 392, 393, 394, 395]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 392, -17.0, 17).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 392, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 392, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 392, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 9).
flight:r_offered(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], [396, 397, 398, 399, 400]).
flight:r_reward(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 396, 138.0, 282).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 396, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 35).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 396, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 396, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 32).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 396, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 28).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 396, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 8).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 396, [distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 396, [distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 396, [distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 396, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 396, [distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 396, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 66).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 396, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 396, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 31).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 396, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 61).
flight:r_transition(al, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 396, [terminal(end)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], [536, 537, 538, 539, 540]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 538, -4.0, 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 538, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 538, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], [531, 532, 533, 534, 535]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 534, -37.0, 37).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 534, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 25).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 534, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 534, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 534, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], [566, 567, 568, 569, 570]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 566, -553.0, 553).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 566, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 304).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 566, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 246).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 566, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 566, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], [556, 557, 558, 559, 560]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 557, -451.0, 451).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 557, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 283).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 557, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 137).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 557, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 557, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 557, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 15).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 557, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 5).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], [561, 562, 563, 564, 565]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 561, -336.0, 336).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 561, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 168).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 561, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 157).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 561, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 561, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 561, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 561, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 561, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 561, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], [551, 552, 553, 554, 555]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 554, -1202.0, 1202).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 554, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 554, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 861).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 554, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 267).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 554, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 38).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 554, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 35).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], [541, 542, 543, 544, 545]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 545, -865.0, 865).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 545, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 138).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 545, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 610).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 545, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 26).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 545, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 91).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], [546, 547, 548, 549, 550]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 549, -2006.0, 2006).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 549, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 549, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 549, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 549, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 549, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 202).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 549, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1577).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 549, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 549, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 37).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 549, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 181).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], [581, 582, 583, 584, 585]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 584, -53.0, 53).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 584, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 40).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 584, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 584, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 584, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 3).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], [571, 572, 573, 574, 575]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 571, -22.0, 22).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 571, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 571, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 19).
flight:r_offered(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], [576, 577, 578, 579, 580]).
flight:r_reward(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 576, -113.0, 113).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 576, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 32).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 576, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 576, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 43).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 576, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 31).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 576, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 576, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 2).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], [461, 462, 463, 464, 465]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 465, -407.0, 407).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 465, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 465, [distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 465, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 26).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 465, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 465, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 369).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], [451, 452, 453, 454, 455]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 452, -7.0, 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 452, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 452, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 452, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 5).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], [456, 457, 458, 459, 460]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 459, -2789.0, 2789).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 459, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 34).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 459, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 459, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 459, [distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 36).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 459, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 459, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 85).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 459, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 12).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 459, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 23).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 459, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 459, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 5).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 459, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 1838).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 459, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 221).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 459, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 514).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], [491, 492, 493, 494, 495]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 492, -306.0, 306).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 492, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 492, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 492, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 191).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 492, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 113).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], [481, 482, 483, 484, 485]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 482, -146.0, 146).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 482, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 482, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 84).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 482, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 61).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], [486, 487, 488, 489, 490]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 486, -156.0, 156).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 486, [distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 486, [distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 486, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 486, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 67).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 486, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 70).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 486, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 9).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 486, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], [476, 477, 478, 479, 480]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 478, -4099.0, 4099).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 478, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 478, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 13).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 478, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 14).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 478, [distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 478, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 36).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 478, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 29).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 478, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 478, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 14).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 478, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 19).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 478, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 478, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 47).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 478, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 14).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 478, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 109).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 478, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 90).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 478, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 2169).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 478, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 1539).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], [466, 467, 468, 469, 470]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 467, -555.0, 555).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 467, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 467, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 3).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 467, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 2).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 467, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 467, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 11).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 467, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 19).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 467, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 467, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 197).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 467, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 315).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], [471, 472, 473, 474, 475]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, -10552.0, 10552).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, [distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 18).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, [distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 68).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, [distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, [distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 7).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 25).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, [distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 87).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 10).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, [distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 24).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 20).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, [distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 130).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, [distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 38).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, [distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 64).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 298).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, [distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 491).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 1684).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 4).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, [distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 7566).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], [506, 507, 508, 509, 510]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 508, -1.0, 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 508, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 1).
flight:r_offered(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], [501, 502, 503, 504, 505]).
flight:r_reward(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 502, -25.0, 25).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 502, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 502, [distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 6).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 502, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 1).
flight:r_transition(al, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 502, [distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 12).
flight:r_offered(el, [distance_goal(close), elevation_goal(down)], [16, 17, 18, 19, 20]).
flight:r_reward(el, [distance_goal(close), elevation_goal(down)], 20, 2662.0, 467).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 20, [distance_goal(close), elevation_goal(down)], 218).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 20, [distance_goal(close), elevation_goal(far_down)], 100).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 20, [distance_goal(far), elevation_goal(down)], 18).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 20, [distance_goal(far), elevation_goal(in_front)], 49).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 20, [distance_goal(far), elevation_goal(up)], 9).
flight:r_transition(el, [distance_goal(close), elevation_goal(down)], 20, [terminal(end)], 73).
flight:r_offered(el, [distance_goal(close), elevation_goal(far_down)], [21, 22, 23, 24, 25]).
flight:r_reward(el, [distance_goal(close), elevation_goal(far_down)], 25, 6648.0, 492).
flight:r_transition(el, [distance_goal(close), elevation_goal(far_down)], 25, [distance_goal(close), elevation_goal(far_down)], 152).
flight:r_transition(el, [distance_goal(close), elevation_goal(far_down)], 25, [distance_goal(far), elevation_goal(down)], 42).
flight:r_transition(el, [distance_goal(close), elevation_goal(far_down)], 25, [distance_goal(far), elevation_goal(in_front)], 126).
flight:r_transition(el, [distance_goal(close), elevation_goal(far_down)], 25, [distance_goal(far), elevation_goal(up)], 160).
flight:r_transition(el, [distance_goal(close), elevation_goal(far_down)], 25, [terminal(end)], 12).
flight:r_offered(el, [distance_goal(close), elevation_goal(far_up)], [1, 2, 3, 4, 5]).
flight:r_reward(el, [distance_goal(close), elevation_goal(far_up)], 2, 1854.0, 183).
flight:r_transition(el, [distance_goal(close), elevation_goal(far_up)], 2, [distance_goal(close), elevation_goal(far_up)], 86).
flight:r_transition(el, [distance_goal(close), elevation_goal(far_up)], 2, [distance_goal(far), elevation_goal(in_front)], 97).
flight:r_offered(el, [distance_goal(close), elevation_goal(in_front)], [11, 12, 13, 14, 15]).
flight:r_reward(el, [distance_goal(close), elevation_goal(in_front)], 11, 328.0, 71).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 11, [distance_goal(close), elevation_goal(down)], 7).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 11, [distance_goal(close), elevation_goal(in_front)], 37).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 11, [distance_goal(close), elevation_goal(up)], 8).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 11, [distance_goal(far), elevation_goal(down)], 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 11, [distance_goal(far), elevation_goal(in_front)], 11).
flight:r_transition(el, [distance_goal(close), elevation_goal(in_front)], 11, [terminal(end)], 6).
flight:r_offered(el, [distance_goal(close), elevation_goal(up)], [6, 7, 8, 9, 10]).
flight:r_reward(el, [distance_goal(close), elevation_goal(up)], 10, 679.0, 161).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 10, [distance_goal(close), elevation_goal(far_up)], 36).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 10, [distance_goal(close), elevation_goal(up)], 85).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 10, [distance_goal(far), elevation_goal(down)], 2).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 10, [distance_goal(far), elevation_goal(in_front)], 34).
flight:r_transition(el, [distance_goal(close), elevation_goal(up)], 10, [terminal(end)], 4).
flight:r_offered(el, [distance_goal(far), elevation_goal(down)], [66, 67, 68, 69, 70]).
flight:r_reward(el, [distance_goal(far), elevation_goal(down)], 66, -14969.0, 14969).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 66, [distance_goal(far), elevation_goal(down)], 11058).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 66, [distance_goal(far), elevation_goal(in_front)], 3725).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 66, [distance_goal(near), elevation_goal(down)], 167).
flight:r_transition(el, [distance_goal(far), elevation_goal(down)], 66, [distance_goal(near), elevation_goal(in_front)], 19).
flight:r_offered(el, [distance_goal(far), elevation_goal(in_front)], [61, 62, 63, 64, 65]).
flight:r_reward(el, [distance_goal(far), elevation_goal(in_front)], 64, -203574.0, 203574).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 64, [distance_goal(far), elevation_goal(down)], 3846).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 64, [distance_goal(far), elevation_goal(in_front)], 197905).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 64, [distance_goal(far), elevation_goal(up)], 1216).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 64, [distance_goal(near), elevation_goal(down)], 26).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 64, [distance_goal(near), elevation_goal(in_front)], 579).
flight:r_transition(el, [distance_goal(far), elevation_goal(in_front)], 64, [distance_goal(near), elevation_goal(up)], 2).
flight:r_offered(el, [distance_goal(far), elevation_goal(up)], [56, 57, 58, 59, 60]).
flight:r_reward(el, [distance_goal(far), elevation_goal(up)], 60, -17819.0, 17819).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 60, [distance_goal(far), elevation_goal(in_front)], 1508).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 60, [distance_goal(far), elevation_goal(up)], 16304).
flight:r_transition(el, [distance_goal(far), elevation_goal(up)], 60, [distance_goal(near), elevation_goal(up)], 7).
flight:r_offered(el, [distance_goal(near), elevation_goal(down)], [41, 42, 43, 44, 45]).
flight:r_reward(el, [distance_goal(near), elevation_goal(down)], 43, -13091.0, 13574).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 43, [distance_goal(close), elevation_goal(down)], 234).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 43, [distance_goal(close), elevation_goal(far_down)], 117).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 43, [distance_goal(far), elevation_goal(down)], 1).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 43, [distance_goal(far), elevation_goal(in_front)], 10).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 43, [distance_goal(far), elevation_goal(up)], 7).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 43, [distance_goal(near), elevation_goal(down)], 12846).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 43, [distance_goal(near), elevation_goal(far_down)], 253).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 43, [distance_goal(near), elevation_goal(in_front)], 101).
flight:r_transition(el, [distance_goal(near), elevation_goal(down)], 43, [terminal(end)], 5).
flight:r_offered(el, [distance_goal(near), elevation_goal(far_down)], [46, 47, 48, 49, 50]).
flight:r_reward(el, [distance_goal(near), elevation_goal(far_down)], 47, 2196.0, 534).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_down)], 47, [distance_goal(close), elevation_goal(far_down)], 123).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_down)], 47, [distance_goal(far), elevation_goal(in_front)], 7).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_down)], 47, [distance_goal(far), elevation_goal(up)], 123).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_down)], 47, [distance_goal(near), elevation_goal(far_down)], 281).
flight:r_offered(el, [distance_goal(near), elevation_goal(far_up)], [26, 27, 28, 29, 30]).
flight:r_reward(el, [distance_goal(near), elevation_goal(far_up)], 27, -34.0, 76).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_up)], 27, [distance_goal(close), elevation_goal(far_up)], 36).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_up)], 27, [distance_goal(far), elevation_goal(in_front)], 2).
flight:r_transition(el, [distance_goal(near), elevation_goal(far_up)], 27, [distance_goal(near), elevation_goal(far_up)], 38).
flight:r_offered(el, [distance_goal(near), elevation_goal(in_front)], [36, 37, 38, 39, 40]).
flight:r_reward(el, [distance_goal(near), elevation_goal(in_front)], 40, -9386.0, 9386).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 40, [distance_goal(close), elevation_goal(down)], 8).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 40, [distance_goal(close), elevation_goal(in_front)], 34).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 40, [distance_goal(close), elevation_goal(up)], 5).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 40, [distance_goal(near), elevation_goal(down)], 535).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 40, [distance_goal(near), elevation_goal(in_front)], 8679).
flight:r_transition(el, [distance_goal(near), elevation_goal(in_front)], 40, [distance_goal(near), elevation_goal(up)], 125).
flight:r_offered(el, [distance_goal(near), elevation_goal(up)], [31, 32, 33, 34, 35]).
flight:r_reward(el, [distance_goal(near), elevation_goal(up)], 35, -1953.0, 1953).
flight:r_transition(el, [distance_goal(near), elevation_goal(up)], 35, [distance_goal(close), elevation_goal(far_up)], 25).
flight:r_transition(el, [distance_goal(near), elevation_goal(up)], 35, [distance_goal(close), elevation_goal(up)], 63).
flight:r_transition(el, [distance_goal(near), elevation_goal(up)], 35, [distance_goal(near), elevation_goal(far_up)], 38).
flight:r_transition(el, [distance_goal(near), elevation_goal(up)], 35, [distance_goal(near), elevation_goal(in_front)], 8).
flight:r_transition(el, [distance_goal(near), elevation_goal(up)], 35, [distance_goal(near), elevation_goal(up)], 1819).
