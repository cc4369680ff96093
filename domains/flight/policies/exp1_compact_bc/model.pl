%  The estimated r-MDP of domain module flight (al_c: 14 r-states, 28 pairs, 293802 steps, el_c: 45 r-states, 45 pairs, 293802 steps), counted by pyrelrl from:
%    5 demonstration episodes: traces/00_discrete.jsonl, traces/01_discrete.jsonl, traces/02_discrete.jsonl, traces/03_discrete.jsonl, traces/04_discrete.jsonl
%    100 greedy episodes of the policy (evaluation seed 0), in its training environment (config.toml)
%  r_transition(Kind, RState, Id, NextRState, Count), r_reward(Kind, RState, Id, Sum,
%  Count), r_offered(Kind, RState, Ids); [terminal(Outcome)] is how an episode ended.
%  After load.pl: relrl:r_transition_probability(Module, Kind, RState, Id, Next, P),
%  relrl:explain(Module, Kind, State, Why).
:- dynamic flight:r_transition/5, flight:r_reward/5, flight:r_offered/3.
:- multifile flight:r_transition/5, flight:r_reward/5, flight:r_offered/3.

flight:r_offered(al_c, [bank_error(far_left), plane_rol_trend(inc)], [7, 8]).
flight:r_reward(al_c, [bank_error(far_left), plane_rol_trend(inc)], 7, -4841.165633124097, 1923).
flight:r_transition(al_c, [bank_error(far_left), plane_rol_trend(inc)], 7, [bank_error(far_left), plane_rol_trend(inc)], 1623).
flight:r_transition(al_c, [bank_error(far_left), plane_rol_trend(inc)], 7, [bank_error(left), plane_rol_trend(inc)], 300).
flight:r_reward(al_c, [bank_error(far_left), plane_rol_trend(inc)], 8, -27.24194534536014, 15).
flight:r_transition(al_c, [bank_error(far_left), plane_rol_trend(inc)], 8, [bank_error(left), plane_rol_trend(inc)], 15).
flight:r_offered(al_c, [bank_error(far_left), plane_rol_trend(std)], [6]).
flight:r_reward(al_c, [bank_error(far_left), plane_rol_trend(std)], 6, -1851.0, 617).
flight:r_transition(al_c, [bank_error(far_left), plane_rol_trend(std)], 6, [bank_error(far_left), plane_rol_trend(inc)], 315).
flight:r_transition(al_c, [bank_error(far_left), plane_rol_trend(std)], 6, [bank_error(far_left), plane_rol_trend(std)], 302).
flight:r_offered(al_c, [bank_error(far_right), plane_rol_trend(dec)], [18, 19, 22]).
flight:r_reward(al_c, [bank_error(far_right), plane_rol_trend(dec)], 18, -3951.9010354408247, 1574).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(dec)], 18, [bank_error(far_right), plane_rol_trend(dec)], 1274).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(dec)], 18, [bank_error(right), plane_rol_trend(dec)], 300).
flight:r_reward(al_c, [bank_error(far_right), plane_rol_trend(dec)], 19, -23.995388041500973, 13).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(dec)], 19, [bank_error(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(dec)], 19, [bank_error(right), plane_rol_trend(dec)], 11).
flight:r_reward(al_c, [bank_error(far_right), plane_rol_trend(dec)], 22, -6.808526789524235, 4).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(dec)], 22, [bank_error(right), plane_rol_trend(dec)], 4).
flight:r_offered(al_c, [bank_error(far_right), plane_rol_trend(inc)], [28]).
flight:r_reward(al_c, [bank_error(far_right), plane_rol_trend(inc)], 28, -7.055775535325459, 3).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(inc)], 28, [bank_error(far_right), plane_rol_trend(std)], 3).
flight:r_offered(al_c, [bank_error(far_right), plane_rol_trend(std)], [17]).
flight:r_reward(al_c, [bank_error(far_right), plane_rol_trend(std)], 17, -1534.4469941569532, 515).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(std)], 17, [bank_error(far_right), plane_rol_trend(dec)], 315).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(std)], 17, [bank_error(far_right), plane_rol_trend(std)], 191).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(std)], 17, [bank_error(right), plane_rol_trend(dec)], 6).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(std)], 17, [bank_error(right), plane_rol_trend(std)], 3).
flight:r_offered(al_c, [bank_error(left), plane_rol_trend(dec)], [26]).
flight:r_reward(al_c, [bank_error(left), plane_rol_trend(dec)], 26, -642.4869002821572, 472).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(dec)], 26, [bank_error(left), plane_rol_trend(dec)], 177).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(dec)], 26, [bank_error(left), plane_rol_trend(std)], 295).
flight:r_offered(al_c, [bank_error(left), plane_rol_trend(inc)], [9, 15]).
flight:r_reward(al_c, [bank_error(left), plane_rol_trend(inc)], 9, -2680.3774607238724, 2032).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(inc)], 9, [bank_error(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(inc)], 9, [bank_error(left), plane_rol_trend(inc)], 1136).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(inc)], 9, [bank_error(left), plane_rol_trend(std)], 248).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(inc)], 9, [bank_error(level), plane_rol_trend(inc)], 462).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(inc)], 9, [bank_error(level), plane_rol_trend(std)], 176).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(inc)], 9, [bank_error(right), plane_rol_trend(inc)], 4).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(inc)], 9, [bank_error(right), plane_rol_trend(std)], 5).
flight:r_reward(al_c, [bank_error(left), plane_rol_trend(inc)], 15, -37.719509403112816, 25).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(inc)], 15, [bank_error(left), plane_rol_trend(inc)], 24).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(inc)], 15, [bank_error(left), plane_rol_trend(std)], 1).
flight:r_offered(al_c, [bank_error(left), plane_rol_trend(std)], [11, 14, 16]).
flight:r_reward(al_c, [bank_error(left), plane_rol_trend(std)], 11, -66756.33572595251, 56724).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 11, [bank_error(far_left), plane_rol_trend(std)], 18).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 11, [bank_error(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 11, [bank_error(far_right), plane_rol_trend(std)], 61).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 11, [bank_error(left), plane_rol_trend(inc)], 572).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 11, [bank_error(left), plane_rol_trend(std)], 35354).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 11, [bank_error(level), plane_rol_trend(inc)], 1059).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 11, [bank_error(level), plane_rol_trend(std)], 19405).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 11, [bank_error(right), plane_rol_trend(inc)], 18).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 11, [bank_error(right), plane_rol_trend(std)], 215).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 11, [terminal(end)], 21).
flight:r_reward(al_c, [bank_error(left), plane_rol_trend(std)], 14, -16.992034614269205, 10).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 14, [bank_error(left), plane_rol_trend(inc)], 5).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 14, [bank_error(left), plane_rol_trend(std)], 5).
flight:r_reward(al_c, [bank_error(left), plane_rol_trend(std)], 16, -283.4666549216597, 236).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 16, [bank_error(left), plane_rol_trend(std)], 92).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 16, [bank_error(level), plane_rol_trend(std)], 138).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 16, [bank_error(right), plane_rol_trend(std)], 6).
flight:r_offered(al_c, [bank_error(level), plane_rol_trend(dec)], [5, 20]).
flight:r_reward(al_c, [bank_error(level), plane_rol_trend(dec)], 5, -2028.2775102212142, 1848).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(dec)], 5, [bank_error(left), plane_rol_trend(dec)], 246).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(dec)], 5, [bank_error(left), plane_rol_trend(std)], 23).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(dec)], 5, [bank_error(level), plane_rol_trend(dec)], 962).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(dec)], 5, [bank_error(level), plane_rol_trend(std)], 617).
flight:r_reward(al_c, [bank_error(level), plane_rol_trend(dec)], 20, -14.488138588604553, 14).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(dec)], 20, [bank_error(level), plane_rol_trend(dec)], 7).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(dec)], 20, [bank_error(level), plane_rol_trend(std)], 7).
flight:r_offered(al_c, [bank_error(level), plane_rol_trend(inc)], [10, 25]).
flight:r_reward(al_c, [bank_error(level), plane_rol_trend(inc)], 10, -3281.308046946825, 3055).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 10, [bank_error(far_right), plane_rol_trend(inc)], 2).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 10, [bank_error(far_right), plane_rol_trend(std)], 1).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 10, [bank_error(left), plane_rol_trend(inc)], 3).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 10, [bank_error(left), plane_rol_trend(std)], 13).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 10, [bank_error(level), plane_rol_trend(inc)], 1403).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 10, [bank_error(level), plane_rol_trend(std)], 1503).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 10, [bank_error(right), plane_rol_trend(inc)], 78).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 10, [bank_error(right), plane_rol_trend(std)], 52).
flight:r_reward(al_c, [bank_error(level), plane_rol_trend(inc)], 25, -2.0900484809450073, 2).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 25, [bank_error(level), plane_rol_trend(inc)], 1).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 25, [bank_error(level), plane_rol_trend(std)], 1).
flight:r_offered(al_c, [bank_error(level), plane_rol_trend(std)], [1, 2, 21]).
flight:r_reward(al_c, [bank_error(level), plane_rol_trend(std)], 1, -227363.00429814984, 215549).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 1, [bank_error(far_left), plane_rol_trend(std)], 297).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 1, [bank_error(far_right), plane_rol_trend(std)], 252).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 1, [bank_error(left), plane_rol_trend(dec)], 49).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 1, [bank_error(left), plane_rol_trend(inc)], 2).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 1, [bank_error(left), plane_rol_trend(std)], 20799).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 1, [bank_error(level), plane_rol_trend(dec)], 140).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 1, [bank_error(level), plane_rol_trend(inc)], 130).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 1, [bank_error(level), plane_rol_trend(std)], 193171).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 1, [bank_error(right), plane_rol_trend(inc)], 6).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 1, [bank_error(right), plane_rol_trend(std)], 620).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 1, [terminal(end)], 79).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 1, [terminal(trace_end)], 4).
flight:r_reward(al_c, [bank_error(level), plane_rol_trend(std)], 2, -2554.859841206129, 2272).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 2, [bank_error(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 2, [bank_error(left), plane_rol_trend(std)], 140).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 2, [bank_error(level), plane_rol_trend(std)], 2123).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 2, [bank_error(right), plane_rol_trend(std)], 6).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 2, [terminal(trace_end)], 1).
flight:r_reward(al_c, [bank_error(level), plane_rol_trend(std)], 21, -37.139066213797896, 33).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 21, [bank_error(level), plane_rol_trend(std)], 33).
flight:r_offered(al_c, [bank_error(right), plane_rol_trend(dec)], [4, 13, 24]).
flight:r_reward(al_c, [bank_error(right), plane_rol_trend(dec)], 4, -3753.2695875002432, 2781).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(dec)], 4, [bank_error(level), plane_rol_trend(dec)], 551).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(dec)], 4, [bank_error(level), plane_rol_trend(std)], 92).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(dec)], 4, [bank_error(right), plane_rol_trend(dec)], 1705).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(dec)], 4, [bank_error(right), plane_rol_trend(std)], 433).
flight:r_reward(al_c, [bank_error(right), plane_rol_trend(dec)], 13, -30.424049523697423, 21).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(dec)], 13, [bank_error(right), plane_rol_trend(dec)], 21).
flight:r_reward(al_c, [bank_error(right), plane_rol_trend(dec)], 24, -1.0947082827803565, 1).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(dec)], 24, [bank_error(level), plane_rol_trend(dec)], 1).
flight:r_offered(al_c, [bank_error(right), plane_rol_trend(inc)], [27]).
flight:r_reward(al_c, [bank_error(right), plane_rol_trend(inc)], 27, -160.75993497670663, 113).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(inc)], 27, [bank_error(level), plane_rol_trend(inc)], 2).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(inc)], 27, [bank_error(level), plane_rol_trend(std)], 2).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(inc)], 27, [bank_error(right), plane_rol_trend(inc)], 7).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(inc)], 27, [bank_error(right), plane_rol_trend(std)], 102).
flight:r_offered(al_c, [bank_error(right), plane_rol_trend(std)], [3, 12, 23]).
flight:r_reward(al_c, [bank_error(right), plane_rol_trend(std)], 3, -5501.825707599927, 3925).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 3, [bank_error(far_right), plane_rol_trend(std)], 4).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 3, [bank_error(level), plane_rol_trend(dec)], 198).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 3, [bank_error(level), plane_rol_trend(std)], 480).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 3, [bank_error(right), plane_rol_trend(dec)], 751).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 3, [bank_error(right), plane_rol_trend(std)], 2492).
flight:r_reward(al_c, [bank_error(right), plane_rol_trend(std)], 12, -35.74704234051619, 21).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 12, [bank_error(right), plane_rol_trend(dec)], 5).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 12, [bank_error(right), plane_rol_trend(std)], 16).
flight:r_reward(al_c, [bank_error(right), plane_rol_trend(std)], 23, -4.712805611761036, 4).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 23, [bank_error(level), plane_rol_trend(dec)], 3).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 23, [bank_error(level), plane_rol_trend(std)], 1).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], [34]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, -7878.676820153882, 4911).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(banked), elevation_trend(dec), path_error(down)], 1802).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(banked), elevation_trend(inc), path_error(down)], 867).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 305).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(banked), elevation_trend(std), path_error(down)], 1715).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(banked), elevation_trend(std), path_error(in_front)], 74).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(level), elevation_trend(dec), path_error(down)], 59).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(level), elevation_trend(inc), path_error(down)], 18).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(level), elevation_trend(inc), path_error(in_front)], 3).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(level), elevation_trend(std), path_error(down)], 45).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(steep), elevation_trend(dec), path_error(down)], 7).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(steep), elevation_trend(inc), path_error(down)], 3).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(steep), elevation_trend(std), path_error(down)], 13).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_down)], [44]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_down)], 44, -19.474961132617576, 9).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_down)], 44, [bank_level(banked), elevation_trend(dec), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_down)], 44, [bank_level(banked), elevation_trend(inc), path_error(down)], 2).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_down)], 44, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 4).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_down)], 44, [bank_level(banked), elevation_trend(std), path_error(far_down)], 2).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], [12]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, -8868.69849380051, 3946).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 1384).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(banked), elevation_trend(dec), path_error(up)], 247).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 555).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(banked), elevation_trend(std), path_error(far_up)], 1582).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(banked), elevation_trend(std), path_error(up)], 37).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 75).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(steep), elevation_trend(dec), path_error(up)], 4).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 14).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(steep), elevation_trend(std), path_error(far_up)], 47).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(steep), elevation_trend(std), path_error(up)], 1).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], [19]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, -12325.626351133229, 9377).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(banked), elevation_trend(dec), path_error(down)], 1246).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 3191).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 1277).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(banked), elevation_trend(inc), path_error(up)], 105).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(banked), elevation_trend(std), path_error(down)], 118).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(banked), elevation_trend(std), path_error(in_front)], 3242).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(banked), elevation_trend(std), path_error(up)], 39).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(level), elevation_trend(dec), path_error(down)], 27).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(level), elevation_trend(dec), path_error(in_front)], 61).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(level), elevation_trend(inc), path_error(in_front)], 17).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(level), elevation_trend(inc), path_error(up)], 4).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(level), elevation_trend(std), path_error(down)], 2).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(level), elevation_trend(std), path_error(in_front)], 43).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(level), elevation_trend(std), path_error(up)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(steep), elevation_trend(std), path_error(in_front)], 2).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], [17]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, -15171.486178748517, 8414).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 447).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(banked), elevation_trend(dec), path_error(up)], 3085).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 91).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(banked), elevation_trend(inc), path_error(up)], 1311).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(banked), elevation_trend(std), path_error(far_up)], 34).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(banked), elevation_trend(std), path_error(in_front)], 54).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(banked), elevation_trend(std), path_error(up)], 3213).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(level), elevation_trend(dec), path_error(in_front)], 10).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(level), elevation_trend(dec), path_error(up)], 76).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(level), elevation_trend(inc), path_error(up)], 22).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(level), elevation_trend(std), path_error(up)], 56).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(steep), elevation_trend(dec), path_error(up)], 5).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(steep), elevation_trend(std), path_error(far_up)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(steep), elevation_trend(std), path_error(up)], 7).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], [27]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, -6729.312280181062, 4195).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(banked), elevation_trend(dec), path_error(down)], 251).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(banked), elevation_trend(dec), path_error(far_down)], 3).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(banked), elevation_trend(inc), path_error(down)], 1630).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 917).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(banked), elevation_trend(std), path_error(down)], 1113).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(banked), elevation_trend(std), path_error(in_front)], 64).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(level), elevation_trend(dec), path_error(down)], 9).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(level), elevation_trend(inc), path_error(down)], 33).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(level), elevation_trend(inc), path_error(in_front)], 12).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(level), elevation_trend(std), path_error(down)], 22).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(level), elevation_trend(std), path_error(in_front)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(steep), elevation_trend(dec), path_error(down)], 5).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(steep), elevation_trend(inc), path_error(down)], 79).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 16).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(steep), elevation_trend(std), path_error(down)], 40).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], [26]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, -2774.606899270465, 1219).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, [bank_level(banked), elevation_trend(dec), path_error(far_down)], 4).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, [bank_level(banked), elevation_trend(inc), path_error(down)], 100).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 915).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, [bank_level(banked), elevation_trend(std), path_error(down)], 7).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, [bank_level(banked), elevation_trend(std), path_error(far_down)], 89).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, [bank_level(steep), elevation_trend(inc), path_error(down)], 10).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 74).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, [bank_level(steep), elevation_trend(std), path_error(down)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, [bank_level(steep), elevation_trend(std), path_error(far_down)], 18).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], [13]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, -6004.081493452182, 2678).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 646).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(banked), elevation_trend(dec), path_error(up)], 129).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 658).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(banked), elevation_trend(std), path_error(far_up)], 1185).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(banked), elevation_trend(std), path_error(up)], 24).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(level), elevation_trend(std), path_error(far_up)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 6).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(steep), elevation_trend(dec), path_error(up)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 9).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(steep), elevation_trend(std), path_error(far_up)], 19).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], [21]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, -12825.543270377737, 9954).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(banked), elevation_trend(dec), path_error(down)], 149).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 1606).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 3678).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(banked), elevation_trend(inc), path_error(up)], 679).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(banked), elevation_trend(std), path_error(down)], 41).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(banked), elevation_trend(std), path_error(in_front)], 3616).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(banked), elevation_trend(std), path_error(up)], 70).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(level), elevation_trend(dec), path_error(in_front)], 17).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(level), elevation_trend(inc), path_error(in_front)], 18).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(level), elevation_trend(inc), path_error(up)], 6).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(level), elevation_trend(std), path_error(in_front)], 17).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 2).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 21).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(steep), elevation_trend(inc), path_error(up)], 5).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(steep), elevation_trend(std), path_error(in_front)], 29).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], [18]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, -12637.80883975021, 7044).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 253).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(banked), elevation_trend(dec), path_error(up)], 1433).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 169).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(banked), elevation_trend(inc), path_error(up)], 2104).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(banked), elevation_trend(std), path_error(far_up)], 29).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(banked), elevation_trend(std), path_error(in_front)], 60).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(banked), elevation_trend(std), path_error(up)], 2829).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(level), elevation_trend(dec), path_error(in_front)], 3).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(level), elevation_trend(dec), path_error(up)], 27).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(level), elevation_trend(inc), path_error(up)], 24).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(level), elevation_trend(std), path_error(up)], 34).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(steep), elevation_trend(dec), path_error(up)], 4).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 5).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(steep), elevation_trend(inc), path_error(up)], 41).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(steep), elevation_trend(std), path_error(up)], 29).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], [35]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, -7408.287192783824, 4663).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(banked), elevation_trend(dec), path_error(down)], 709).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(banked), elevation_trend(inc), path_error(down)], 1450).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 785).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(banked), elevation_trend(std), path_error(down)], 1478).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(banked), elevation_trend(std), path_error(in_front)], 85).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(level), elevation_trend(dec), path_error(down)], 21).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(level), elevation_trend(inc), path_error(down)], 29).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(level), elevation_trend(inc), path_error(in_front)], 9).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(level), elevation_trend(std), path_error(down)], 23).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(level), elevation_trend(std), path_error(in_front)], 2).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(steep), elevation_trend(dec), path_error(down)], 7).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(steep), elevation_trend(inc), path_error(down)], 33).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 2).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(steep), elevation_trend(std), path_error(down)], 30).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(std), path_error(far_down)], [40]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(std), path_error(far_down)], 40, -293.07938281252973, 133).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_down)], 40, [bank_level(banked), elevation_trend(inc), path_error(down)], 14).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_down)], 40, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 86).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_down)], 40, [bank_level(banked), elevation_trend(std), path_error(far_down)], 26).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_down)], 40, [bank_level(steep), elevation_trend(inc), path_error(down)], 2).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_down)], 40, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 4).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_down)], 40, [bank_level(steep), elevation_trend(std), path_error(far_down)], 1).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], [14]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, -11390.96377813818, 5086).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 1658).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(banked), elevation_trend(dec), path_error(up)], 332).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 905).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(banked), elevation_trend(std), path_error(far_up)], 2049).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(banked), elevation_trend(std), path_error(up)], 52).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 31).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(steep), elevation_trend(dec), path_error(up)], 3).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 11).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(steep), elevation_trend(std), path_error(far_up)], 45).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], [20]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, -15302.634672850923, 11853).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(banked), elevation_trend(dec), path_error(down)], 661).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 3231).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 2895).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(banked), elevation_trend(inc), path_error(up)], 365).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(banked), elevation_trend(std), path_error(down)], 79).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(banked), elevation_trend(std), path_error(in_front)], 4441).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(banked), elevation_trend(std), path_error(up)], 47).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(level), elevation_trend(dec), path_error(down)], 14).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(level), elevation_trend(dec), path_error(in_front)], 27).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(level), elevation_trend(inc), path_error(in_front)], 14).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(level), elevation_trend(inc), path_error(up)], 8).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(level), elevation_trend(std), path_error(down)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(level), elevation_trend(std), path_error(in_front)], 39).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(level), elevation_trend(std), path_error(up)], 2).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 4).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 11).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(steep), elevation_trend(inc), path_error(up)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(steep), elevation_trend(std), path_error(in_front)], 12).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(steep), elevation_trend(std), path_error(up)], 1).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], [16]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, -19062.205124086737, 10536).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 553).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(banked), elevation_trend(dec), path_error(up)], 3096).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 222).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(banked), elevation_trend(inc), path_error(up)], 2320).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(banked), elevation_trend(std), path_error(far_up)], 38).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(banked), elevation_trend(std), path_error(in_front)], 75).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(banked), elevation_trend(std), path_error(up)], 4054).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(level), elevation_trend(dec), path_error(in_front)], 16).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(level), elevation_trend(dec), path_error(up)], 42).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(level), elevation_trend(inc), path_error(up)], 21).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(level), elevation_trend(std), path_error(up)], 45).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(steep), elevation_trend(dec), path_error(up)], 10).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 3).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(steep), elevation_trend(inc), path_error(up)], 20).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(steep), elevation_trend(std), path_error(far_up)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(steep), elevation_trend(std), path_error(up)], 20).
flight:r_offered(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], [6]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, -2088.5611672208147, 3025).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(banked), elevation_trend(dec), path_error(down)], 4).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(banked), elevation_trend(inc), path_error(down)], 3).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(banked), elevation_trend(std), path_error(down)], 2).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(level), elevation_trend(dec), path_error(down)], 880).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(level), elevation_trend(dec), path_error(far_down)], 21).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(level), elevation_trend(inc), path_error(down)], 447).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(level), elevation_trend(inc), path_error(in_front)], 590).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(level), elevation_trend(std), path_error(down)], 861).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(level), elevation_trend(std), path_error(far_down)], 58).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(level), elevation_trend(std), path_error(far_up)], 70).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(level), elevation_trend(std), path_error(in_front)], 89).
flight:r_offered(el_c, [bank_level(level), elevation_trend(dec), path_error(far_down)], [24]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(dec), path_error(far_down)], 24, -468.2762514579672, 364).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_down)], 24, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_down)], 24, [bank_level(banked), elevation_trend(std), path_error(far_down)], 2).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_down)], 24, [bank_level(level), elevation_trend(dec), path_error(far_down)], 88).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_down)], 24, [bank_level(level), elevation_trend(inc), path_error(far_down)], 125).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_down)], 24, [bank_level(level), elevation_trend(std), path_error(far_down)], 128).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_down)], 24, [bank_level(level), elevation_trend(std), path_error(far_up)], 19).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_down)], 24, [terminal(end)], 1).
flight:r_offered(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], [11]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, -15662.159663677576, 7740).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 128).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [bank_level(banked), elevation_trend(dec), path_error(up)], 3).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [bank_level(banked), elevation_trend(std), path_error(far_up)], 46).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [bank_level(level), elevation_trend(dec), path_error(far_up)], 2378).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [bank_level(level), elevation_trend(dec), path_error(up)], 668).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [bank_level(level), elevation_trend(inc), path_error(far_up)], 1724).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [bank_level(level), elevation_trend(std), path_error(far_down)], 59).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [bank_level(level), elevation_trend(std), path_error(far_up)], 2599).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [bank_level(level), elevation_trend(std), path_error(up)], 80).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [terminal(end)], 42).
flight:r_offered(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], [4]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, -26545.968930766518, 21818).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(banked), elevation_trend(dec), path_error(down)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 2).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 4).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(banked), elevation_trend(inc), path_error(up)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(banked), elevation_trend(std), path_error(in_front)], 9).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(level), elevation_trend(dec), path_error(down)], 1481).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(level), elevation_trend(dec), path_error(far_down)], 2).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(level), elevation_trend(dec), path_error(in_front)], 9138).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(level), elevation_trend(inc), path_error(in_front)], 3688).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(level), elevation_trend(inc), path_error(up)], 481).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(level), elevation_trend(std), path_error(down)], 105).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(level), elevation_trend(std), path_error(far_down)], 38).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(level), elevation_trend(std), path_error(far_up)], 43).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(level), elevation_trend(std), path_error(in_front)], 6707).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(level), elevation_trend(std), path_error(up)], 118).
flight:r_offered(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], [2]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, -32332.880679858397, 19488).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 2).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(banked), elevation_trend(dec), path_error(up)], 6).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(banked), elevation_trend(inc), path_error(up)], 7).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(banked), elevation_trend(std), path_error(far_up)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(banked), elevation_trend(std), path_error(up)], 9).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(level), elevation_trend(dec), path_error(down)], 3).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(level), elevation_trend(dec), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(level), elevation_trend(dec), path_error(in_front)], 3002).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(level), elevation_trend(dec), path_error(up)], 6725).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(level), elevation_trend(inc), path_error(far_up)], 314).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(level), elevation_trend(inc), path_error(up)], 3273).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(level), elevation_trend(std), path_error(far_down)], 36).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(level), elevation_trend(std), path_error(far_up)], 85).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(level), elevation_trend(std), path_error(in_front)], 149).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(level), elevation_trend(std), path_error(up)], 5873).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [terminal(end)], 1).
flight:r_offered(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], [25]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, -2857.10691777708, 1926).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(banked), elevation_trend(dec), path_error(down)], 2).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(banked), elevation_trend(inc), path_error(down)], 39).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 10).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(banked), elevation_trend(std), path_error(down)], 13).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(level), elevation_trend(dec), path_error(down)], 50).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(level), elevation_trend(inc), path_error(down)], 793).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(level), elevation_trend(inc), path_error(in_front)], 692).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(level), elevation_trend(inc), path_error(up)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(level), elevation_trend(std), path_error(down)], 295).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(level), elevation_trend(std), path_error(far_down)], 2).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(level), elevation_trend(std), path_error(far_up)], 5).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(level), elevation_trend(std), path_error(in_front)], 24).
flight:r_offered(el_c, [bank_level(level), elevation_trend(inc), path_error(far_down)], [23]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(inc), path_error(far_down)], 23, -3375.530483795708, 1434).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_down)], 23, [bank_level(banked), elevation_trend(inc), path_error(down)], 23).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_down)], 23, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 184).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_down)], 23, [bank_level(banked), elevation_trend(std), path_error(far_down)], 8).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_down)], 23, [bank_level(level), elevation_trend(dec), path_error(far_down)], 32).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_down)], 23, [bank_level(level), elevation_trend(inc), path_error(down)], 154).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_down)], 23, [bank_level(level), elevation_trend(inc), path_error(far_down)], 902).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_down)], 23, [bank_level(level), elevation_trend(std), path_error(down)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_down)], 23, [bank_level(level), elevation_trend(std), path_error(far_down)], 130).
flight:r_offered(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], [9]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, -30500.178173392334, 14067).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 18).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [bank_level(level), elevation_trend(dec), path_error(far_up)], 2459).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [bank_level(level), elevation_trend(dec), path_error(up)], 354).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [bank_level(level), elevation_trend(inc), path_error(far_up)], 6584).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [bank_level(level), elevation_trend(std), path_error(far_down)], 86).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [bank_level(level), elevation_trend(std), path_error(far_up)], 4445).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [bank_level(level), elevation_trend(std), path_error(up)], 70).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [terminal(end)], 35).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [terminal(trace_end)], 1).
flight:r_offered(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], [7]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, -23694.889464517986, 18400).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 3).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 34).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(banked), elevation_trend(inc), path_error(up)], 11).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(banked), elevation_trend(std), path_error(in_front)], 16).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(banked), elevation_trend(std), path_error(up)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(level), elevation_trend(dec), path_error(down)], 39).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(level), elevation_trend(dec), path_error(in_front)], 2013).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(level), elevation_trend(inc), path_error(far_up)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7005).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(level), elevation_trend(inc), path_error(up)], 4162).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(level), elevation_trend(std), path_error(down)], 20).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(level), elevation_trend(std), path_error(far_down)], 14).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(level), elevation_trend(std), path_error(far_up)], 34).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(level), elevation_trend(std), path_error(in_front)], 4796).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(level), elevation_trend(std), path_error(up)], 251).
flight:r_offered(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], [3]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, -43925.39521592585, 26345).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 2).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(banked), elevation_trend(dec), path_error(up)], 16).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(banked), elevation_trend(inc), path_error(up)], 65).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(banked), elevation_trend(std), path_error(in_front)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(banked), elevation_trend(std), path_error(up)], 38).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(level), elevation_trend(dec), path_error(in_front)], 1045).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(level), elevation_trend(dec), path_error(up)], 4796).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(level), elevation_trend(inc), path_error(far_up)], 929).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(level), elevation_trend(inc), path_error(up)], 10465).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(level), elevation_trend(std), path_error(down)], 5).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(level), elevation_trend(std), path_error(far_down)], 34).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(level), elevation_trend(std), path_error(far_up)], 140).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(level), elevation_trend(std), path_error(in_front)], 183).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(level), elevation_trend(std), path_error(up)], 8626).
flight:r_offered(el_c, [bank_level(level), elevation_trend(std), path_error(down)], [8]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, -2337.5212502602285, 1811).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(banked), elevation_trend(dec), path_error(down)], 4).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(banked), elevation_trend(inc), path_error(down)], 15).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(banked), elevation_trend(std), path_error(down)], 9).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(banked), elevation_trend(std), path_error(in_front)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(level), elevation_trend(dec), path_error(down)], 146).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(level), elevation_trend(dec), path_error(far_down)], 4).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(level), elevation_trend(inc), path_error(down)], 438).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(level), elevation_trend(inc), path_error(in_front)], 751).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(level), elevation_trend(std), path_error(down)], 377).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(level), elevation_trend(std), path_error(far_down)], 2).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(level), elevation_trend(std), path_error(far_up)], 14).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(level), elevation_trend(std), path_error(in_front)], 49).
flight:r_offered(el_c, [bank_level(level), elevation_trend(std), path_error(far_down)], [22]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(std), path_error(far_down)], 22, -2219.7990820240507, 907).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_down)], 22, [bank_level(banked), elevation_trend(inc), path_error(down)], 2).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_down)], 22, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 24).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_down)], 22, [bank_level(banked), elevation_trend(std), path_error(far_down)], 4).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_down)], 22, [bank_level(level), elevation_trend(dec), path_error(far_down)], 216).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_down)], 22, [bank_level(level), elevation_trend(inc), path_error(down)], 14).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_down)], 22, [bank_level(level), elevation_trend(inc), path_error(far_down)], 407).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_down)], 22, [bank_level(level), elevation_trend(std), path_error(far_down)], 240).
flight:r_offered(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], [10]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, -24881.49116132071, 11440).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 47).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [bank_level(banked), elevation_trend(dec), path_error(up)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [bank_level(banked), elevation_trend(std), path_error(far_up)], 28).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [bank_level(level), elevation_trend(dec), path_error(far_up)], 2903).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [bank_level(level), elevation_trend(dec), path_error(up)], 621).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [bank_level(level), elevation_trend(inc), path_error(far_up)], 3775).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [bank_level(level), elevation_trend(std), path_error(far_down)], 57).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [bank_level(level), elevation_trend(std), path_error(far_up)], 3887).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [bank_level(level), elevation_trend(std), path_error(up)], 83).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [terminal(end)], 21).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [terminal(trace_end)], 4).
flight:r_offered(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], [5]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, -23306.08632132803, 18240).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(banked), elevation_trend(dec), path_error(down)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 7).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 11).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(banked), elevation_trend(inc), path_error(up)], 6).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(banked), elevation_trend(std), path_error(in_front)], 7).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(level), elevation_trend(dec), path_error(down)], 296).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4356).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(level), elevation_trend(inc), path_error(in_front)], 5601).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(level), elevation_trend(inc), path_error(up)], 1760).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(level), elevation_trend(std), path_error(down)], 54).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(level), elevation_trend(std), path_error(far_down)], 9).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(level), elevation_trend(std), path_error(far_up)], 12).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(level), elevation_trend(std), path_error(in_front)], 5958).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(level), elevation_trend(std), path_error(up)], 162).
flight:r_offered(el_c, [bank_level(level), elevation_trend(std), path_error(up)], [1]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, -39631.38778194813, 22985).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(banked), elevation_trend(dec), path_error(up)], 8).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(banked), elevation_trend(inc), path_error(up)], 24).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(banked), elevation_trend(std), path_error(up)], 23).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(level), elevation_trend(dec), path_error(in_front)], 2130).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(level), elevation_trend(dec), path_error(up)], 6179).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(level), elevation_trend(inc), path_error(far_up)], 740).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(level), elevation_trend(inc), path_error(up)], 6118).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(level), elevation_trend(std), path_error(far_down)], 14).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(level), elevation_trend(std), path_error(far_up)], 86).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(level), elevation_trend(std), path_error(in_front)], 183).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(level), elevation_trend(std), path_error(up)], 7479).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], [29]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, -2353.6069960027007, 1387).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(banked), elevation_trend(dec), path_error(down)], 28).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(banked), elevation_trend(inc), path_error(down)], 5).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(banked), elevation_trend(std), path_error(down)], 21).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(steep), elevation_trend(dec), path_error(down)], 323).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 8).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(steep), elevation_trend(inc), path_error(down)], 213).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 69).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(steep), elevation_trend(std), path_error(down)], 678).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(steep), elevation_trend(std), path_error(far_down)], 3).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(steep), elevation_trend(std), path_error(in_front)], 37).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_down)], [45]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 45, -46.232022425666734, 22).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 45, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 45, [bank_level(steep), elevation_trend(inc), path_error(down)], 4).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 45, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 45, [bank_level(steep), elevation_trend(std), path_error(down)], 5).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 45, [bank_level(steep), elevation_trend(std), path_error(far_down)], 9).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], [15]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, -4075.23028140766, 1814).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 15).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, [bank_level(banked), elevation_trend(dec), path_error(up)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 15).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, [bank_level(banked), elevation_trend(std), path_error(far_up)], 26).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 708).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, [bank_level(steep), elevation_trend(dec), path_error(up)], 125).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 237).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, [bank_level(steep), elevation_trend(std), path_error(far_up)], 678).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, [bank_level(steep), elevation_trend(std), path_error(up)], 9).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], [33]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, -4305.282213457426, 3309).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(banked), elevation_trend(dec), path_error(down)], 12).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 30).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 6).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(banked), elevation_trend(std), path_error(in_front)], 48).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(banked), elevation_trend(std), path_error(up)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(steep), elevation_trend(dec), path_error(down)], 221).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 867).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 442).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(steep), elevation_trend(inc), path_error(up)], 37).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(steep), elevation_trend(std), path_error(down)], 43).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(steep), elevation_trend(std), path_error(in_front)], 1582).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(steep), elevation_trend(std), path_error(up)], 20).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], [37]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, -6075.096470638818, 3419).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 3).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(banked), elevation_trend(dec), path_error(up)], 34).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(banked), elevation_trend(inc), path_error(up)], 5).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(banked), elevation_trend(std), path_error(up)], 33).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 129).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(steep), elevation_trend(dec), path_error(up)], 1420).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 19).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(steep), elevation_trend(inc), path_error(up)], 407).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(steep), elevation_trend(std), path_error(far_up)], 7).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(steep), elevation_trend(std), path_error(in_front)], 15).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(steep), elevation_trend(std), path_error(up)], 1347).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], [28]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, -3753.4942020682192, 2153).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(banked), elevation_trend(dec), path_error(down)], 9).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(banked), elevation_trend(inc), path_error(down)], 16).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(banked), elevation_trend(std), path_error(down)], 24).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(steep), elevation_trend(dec), path_error(down)], 168).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(steep), elevation_trend(inc), path_error(down)], 867).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 208).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(steep), elevation_trend(std), path_error(down)], 841).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(steep), elevation_trend(std), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(steep), elevation_trend(std), path_error(in_front)], 16).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_down)], [41]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 41, -483.9313188937399, 227).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 41, [bank_level(banked), elevation_trend(inc), path_error(down)], 7).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 41, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 3).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 41, [bank_level(banked), elevation_trend(std), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 41, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 41, [bank_level(steep), elevation_trend(inc), path_error(down)], 61).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 41, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 112).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 41, [bank_level(steep), elevation_trend(std), path_error(down)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 41, [bank_level(steep), elevation_trend(std), path_error(far_down)], 40).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], [43]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, -4136.922844034821, 1822).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 20).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, [bank_level(banked), elevation_trend(dec), path_error(up)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 8).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 286).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, [bank_level(steep), elevation_trend(dec), path_error(up)], 19).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 576).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, [bank_level(steep), elevation_trend(std), path_error(far_up)], 889).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, [bank_level(steep), elevation_trend(std), path_error(up)], 9).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], [32]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, -4679.542907409387, 3669).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(banked), elevation_trend(dec), path_error(down)], 3).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 9).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 10).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(banked), elevation_trend(std), path_error(in_front)], 10).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(banked), elevation_trend(std), path_error(up)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(steep), elevation_trend(dec), path_error(down)], 30).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 580).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 1115).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(steep), elevation_trend(inc), path_error(up)], 127).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(steep), elevation_trend(std), path_error(down)], 17).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(steep), elevation_trend(std), path_error(in_front)], 1737).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(steep), elevation_trend(std), path_error(up)], 30).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], [39]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, -5601.8823964643825, 3133).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(banked), elevation_trend(dec), path_error(up)], 7).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(banked), elevation_trend(inc), path_error(up)], 18).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(banked), elevation_trend(std), path_error(far_up)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(banked), elevation_trend(std), path_error(up)], 24).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 61).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(steep), elevation_trend(dec), path_error(up)], 432).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 55).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(steep), elevation_trend(inc), path_error(up)], 983).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(steep), elevation_trend(std), path_error(far_up)], 12).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(steep), elevation_trend(std), path_error(in_front)], 24).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(steep), elevation_trend(std), path_error(up)], 1515).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], [30]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, -5278.346944325898, 3068).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(banked), elevation_trend(dec), path_error(down)], 21).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(banked), elevation_trend(inc), path_error(down)], 18).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(banked), elevation_trend(std), path_error(down)], 43).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(steep), elevation_trend(dec), path_error(down)], 416).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 7).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(steep), elevation_trend(inc), path_error(down)], 854).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 297).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(steep), elevation_trend(std), path_error(down)], 1344).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(steep), elevation_trend(std), path_error(far_down)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(steep), elevation_trend(std), path_error(in_front)], 64).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(std), path_error(far_down)], [42]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(std), path_error(far_down)], 42, -209.10933444723906, 98).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_down)], 42, [bank_level(banked), elevation_trend(dec), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_down)], 42, [bank_level(banked), elevation_trend(inc), path_error(down)], 4).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_down)], 42, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_down)], 42, [bank_level(banked), elevation_trend(std), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_down)], 42, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_down)], 42, [bank_level(steep), elevation_trend(inc), path_error(down)], 27).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_down)], 42, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 35).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_down)], 42, [bank_level(steep), elevation_trend(std), path_error(down)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_down)], 42, [bank_level(steep), elevation_trend(std), path_error(far_down)], 24).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], [36]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], 36, -6779.862269730453, 2995).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], 36, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 30).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], 36, [bank_level(banked), elevation_trend(dec), path_error(up)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], 36, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 25).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], 36, [bank_level(banked), elevation_trend(std), path_error(far_up)], 39).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], 36, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 708).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], 36, [bank_level(steep), elevation_trend(dec), path_error(up)], 85).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], 36, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 803).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], 36, [bank_level(steep), elevation_trend(std), path_error(far_up)], 1282).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], 36, [bank_level(steep), elevation_trend(std), path_error(up)], 22).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], [31]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, -8946.314993314161, 6954).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(banked), elevation_trend(dec), path_error(down)], 8).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 35).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 15).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(banked), elevation_trend(inc), path_error(up)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(banked), elevation_trend(std), path_error(in_front)], 50).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(steep), elevation_trend(dec), path_error(down)], 210).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 1505).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 1487).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(steep), elevation_trend(inc), path_error(up)], 174).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(steep), elevation_trend(std), path_error(down)], 52).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(steep), elevation_trend(std), path_error(in_front)], 3377).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(steep), elevation_trend(std), path_error(up)], 40).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], [38]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, -10176.689184157307, 5724).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(banked), elevation_trend(dec), path_error(up)], 14).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(banked), elevation_trend(inc), path_error(up)], 22).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(banked), elevation_trend(std), path_error(up)], 41).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 159).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(steep), elevation_trend(dec), path_error(up)], 1311).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 89).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(steep), elevation_trend(inc), path_error(up)], 1338).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(steep), elevation_trend(std), path_error(far_up)], 14).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(steep), elevation_trend(std), path_error(in_front)], 59).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(steep), elevation_trend(std), path_error(up)], 2674).
