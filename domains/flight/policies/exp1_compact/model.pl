%  The estimated r-MDP of domain module flight (al_c: 15 r-states, 29 pairs, 294593 steps, el_c: 45 r-states, 45 pairs, 294593 steps), counted by pyrelrl from:
%    5 demonstration episodes: traces/00_discrete.jsonl, traces/01_discrete.jsonl, traces/02_discrete.jsonl, traces/03_discrete.jsonl, traces/04_discrete.jsonl
%    100 greedy episodes of the policy (evaluation seed 0), in its training environment (config.toml)
%  r_transition(Kind, RState, Id, NextRState, Count), r_reward(Kind, RState, Id, Sum,
%  Count), r_offered(Kind, RState, Ids); [terminal(Outcome)] is how an episode ended.
%  After load.pl: relrl:r_transition_probability(Module, Kind, RState, Id, Next, P),
%  relrl:explain(Module, Kind, State, Why).
:- dynamic flight:r_transition/5, flight:r_reward/5, flight:r_offered/3.
:- multifile flight:r_transition/5, flight:r_reward/5, flight:r_offered/3.

flight:r_offered(al_c, [bank_error(far_left), plane_rol_trend(dec)], [29]).
flight:r_reward(al_c, [bank_error(far_left), plane_rol_trend(dec)], 29, -165.0, 55).
flight:r_transition(al_c, [bank_error(far_left), plane_rol_trend(dec)], 29, [bank_error(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al_c, [bank_error(far_left), plane_rol_trend(dec)], 29, [bank_error(far_left), plane_rol_trend(std)], 51).
flight:r_offered(al_c, [bank_error(far_left), plane_rol_trend(inc)], [7, 8]).
flight:r_reward(al_c, [bank_error(far_left), plane_rol_trend(inc)], 7, -213.5705461541468, 81).
flight:r_transition(al_c, [bank_error(far_left), plane_rol_trend(inc)], 7, [bank_error(far_left), plane_rol_trend(inc)], 81).
flight:r_reward(al_c, [bank_error(far_left), plane_rol_trend(inc)], 8, -9990.570355852104, 3919).
flight:r_transition(al_c, [bank_error(far_left), plane_rol_trend(inc)], 8, [bank_error(far_left), plane_rol_trend(inc)], 3593).
flight:r_transition(al_c, [bank_error(far_left), plane_rol_trend(inc)], 8, [bank_error(far_left), plane_rol_trend(std)], 8).
flight:r_transition(al_c, [bank_error(far_left), plane_rol_trend(inc)], 8, [bank_error(left), plane_rol_trend(inc)], 317).
flight:r_transition(al_c, [bank_error(far_left), plane_rol_trend(inc)], 8, [bank_error(left), plane_rol_trend(std)], 1).
flight:r_offered(al_c, [bank_error(far_left), plane_rol_trend(std)], [6]).
flight:r_reward(al_c, [bank_error(far_left), plane_rol_trend(std)], 6, -1547.0720171228984, 516).
flight:r_transition(al_c, [bank_error(far_left), plane_rol_trend(std)], 6, [bank_error(far_left), plane_rol_trend(inc)], 274).
flight:r_transition(al_c, [bank_error(far_left), plane_rol_trend(std)], 6, [bank_error(far_left), plane_rol_trend(std)], 242).
flight:r_offered(al_c, [bank_error(far_right), plane_rol_trend(dec)], [18, 19, 22]).
flight:r_reward(al_c, [bank_error(far_right), plane_rol_trend(dec)], 18, -4424.6677853536885, 1737).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(dec)], 18, [bank_error(far_right), plane_rol_trend(dec)], 1437).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(dec)], 18, [bank_error(right), plane_rol_trend(dec)], 300).
flight:r_reward(al_c, [bank_error(far_right), plane_rol_trend(dec)], 19, -23.995388041500973, 13).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(dec)], 19, [bank_error(far_right), plane_rol_trend(dec)], 2).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(dec)], 19, [bank_error(right), plane_rol_trend(dec)], 11).
flight:r_reward(al_c, [bank_error(far_right), plane_rol_trend(dec)], 22, -6.808526789524235, 4).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(dec)], 22, [bank_error(right), plane_rol_trend(dec)], 4).
flight:r_offered(al_c, [bank_error(far_right), plane_rol_trend(inc)], [28]).
flight:r_reward(al_c, [bank_error(far_right), plane_rol_trend(inc)], 28, -225.0, 75).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(inc)], 28, [bank_error(far_right), plane_rol_trend(dec)], 5).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(inc)], 28, [bank_error(far_right), plane_rol_trend(inc)], 11).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(inc)], 28, [bank_error(far_right), plane_rol_trend(std)], 59).
flight:r_offered(al_c, [bank_error(far_right), plane_rol_trend(std)], [17]).
flight:r_reward(al_c, [bank_error(far_right), plane_rol_trend(std)], 17, -1001.8221605047472, 335).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(std)], 17, [bank_error(far_right), plane_rol_trend(dec)], 257).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(std)], 17, [bank_error(far_right), plane_rol_trend(std)], 76).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(std)], 17, [bank_error(right), plane_rol_trend(dec)], 1).
flight:r_transition(al_c, [bank_error(far_right), plane_rol_trend(std)], 17, [bank_error(right), plane_rol_trend(std)], 1).
flight:r_offered(al_c, [bank_error(left), plane_rol_trend(dec)], [26]).
flight:r_reward(al_c, [bank_error(left), plane_rol_trend(dec)], 26, -20756.88571474194, 16205).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(dec)], 26, [bank_error(far_left), plane_rol_trend(dec)], 3).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(dec)], 26, [bank_error(far_left), plane_rol_trend(std)], 16).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(dec)], 26, [bank_error(far_right), plane_rol_trend(dec)], 5).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(dec)], 26, [bank_error(far_right), plane_rol_trend(std)], 8).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(dec)], 26, [bank_error(left), plane_rol_trend(dec)], 4080).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(dec)], 26, [bank_error(left), plane_rol_trend(std)], 11937).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(dec)], 26, [bank_error(level), plane_rol_trend(dec)], 15).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(dec)], 26, [bank_error(level), plane_rol_trend(std)], 110).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(dec)], 26, [bank_error(right), plane_rol_trend(dec)], 8).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(dec)], 26, [bank_error(right), plane_rol_trend(std)], 20).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(dec)], 26, [terminal(end)], 3).
flight:r_offered(al_c, [bank_error(left), plane_rol_trend(inc)], [9, 15]).
flight:r_reward(al_c, [bank_error(left), plane_rol_trend(inc)], 9, -10820.93964625675, 8917).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(inc)], 9, [bank_error(far_left), plane_rol_trend(inc)], 8).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(inc)], 9, [bank_error(far_right), plane_rol_trend(inc)], 1).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(inc)], 9, [bank_error(left), plane_rol_trend(inc)], 2082).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(inc)], 9, [bank_error(left), plane_rol_trend(std)], 902).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(inc)], 9, [bank_error(level), plane_rol_trend(inc)], 5655).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(inc)], 9, [bank_error(level), plane_rol_trend(std)], 245).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(inc)], 9, [bank_error(right), plane_rol_trend(inc)], 20).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(inc)], 9, [bank_error(right), plane_rol_trend(std)], 2).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(inc)], 9, [terminal(end)], 2).
flight:r_reward(al_c, [bank_error(left), plane_rol_trend(inc)], 15, -37.719509403112816, 25).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(inc)], 15, [bank_error(left), plane_rol_trend(inc)], 24).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(inc)], 15, [bank_error(left), plane_rol_trend(std)], 1).
flight:r_offered(al_c, [bank_error(left), plane_rol_trend(std)], [11, 14, 16]).
flight:r_reward(al_c, [bank_error(left), plane_rol_trend(std)], 11, -555.6098175474456, 456).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 11, [bank_error(left), plane_rol_trend(inc)], 1).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 11, [bank_error(left), plane_rol_trend(std)], 272).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 11, [bank_error(level), plane_rol_trend(std)], 177).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 11, [bank_error(right), plane_rol_trend(std)], 6).
flight:r_reward(al_c, [bank_error(left), plane_rol_trend(std)], 14, -58694.8542666359, 49311).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 14, [bank_error(far_left), plane_rol_trend(inc)], 17).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 14, [bank_error(far_left), plane_rol_trend(std)], 30).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 14, [bank_error(far_right), plane_rol_trend(inc)], 14).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 14, [bank_error(far_right), plane_rol_trend(std)], 14).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 14, [bank_error(left), plane_rol_trend(dec)], 3).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 14, [bank_error(left), plane_rol_trend(inc)], 6485).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 14, [bank_error(left), plane_rol_trend(std)], 23929).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 14, [bank_error(level), plane_rol_trend(inc)], 14062).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 14, [bank_error(level), plane_rol_trend(std)], 4655).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 14, [bank_error(right), plane_rol_trend(inc)], 38).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 14, [bank_error(right), plane_rol_trend(std)], 43).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 14, [terminal(end)], 21).
flight:r_reward(al_c, [bank_error(left), plane_rol_trend(std)], 16, -283.4666549216597, 236).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 16, [bank_error(left), plane_rol_trend(std)], 92).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 16, [bank_error(level), plane_rol_trend(std)], 138).
flight:r_transition(al_c, [bank_error(left), plane_rol_trend(std)], 16, [bank_error(right), plane_rol_trend(std)], 6).
flight:r_offered(al_c, [bank_error(level), plane_rol_trend(dec)], [5, 20]).
flight:r_reward(al_c, [bank_error(level), plane_rol_trend(dec)], 5, -67.45377515581151, 64).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(dec)], 5, [bank_error(level), plane_rol_trend(dec)], 33).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(dec)], 5, [bank_error(level), plane_rol_trend(std)], 31).
flight:r_reward(al_c, [bank_error(level), plane_rol_trend(dec)], 20, -35108.43476241915, 32291).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(dec)], 20, [bank_error(far_left), plane_rol_trend(dec)], 10).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(dec)], 20, [bank_error(far_left), plane_rol_trend(std)], 17).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(dec)], 20, [bank_error(far_right), plane_rol_trend(dec)], 13).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(dec)], 20, [bank_error(far_right), plane_rol_trend(std)], 35).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(dec)], 20, [bank_error(left), plane_rol_trend(dec)], 4614).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(dec)], 20, [bank_error(left), plane_rol_trend(std)], 4459).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(dec)], 20, [bank_error(level), plane_rol_trend(dec)], 11934).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(dec)], 20, [bank_error(level), plane_rol_trend(std)], 11180).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(dec)], 20, [bank_error(right), plane_rol_trend(dec)], 10).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(dec)], 20, [bank_error(right), plane_rol_trend(std)], 11).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(dec)], 20, [terminal(end)], 8).
flight:r_offered(al_c, [bank_error(level), plane_rol_trend(inc)], [10, 25]).
flight:r_reward(al_c, [bank_error(level), plane_rol_trend(inc)], 10, -54327.49826499959, 52103).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 10, [bank_error(far_left), plane_rol_trend(inc)], 26).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 10, [bank_error(far_left), plane_rol_trend(std)], 15).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 10, [bank_error(far_right), plane_rol_trend(inc)], 49).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 10, [bank_error(far_right), plane_rol_trend(std)], 18).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 10, [bank_error(left), plane_rol_trend(inc)], 22).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 10, [bank_error(left), plane_rol_trend(std)], 28).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 10, [bank_error(level), plane_rol_trend(inc)], 30363).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 10, [bank_error(level), plane_rol_trend(std)], 16459).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 10, [bank_error(right), plane_rol_trend(inc)], 2174).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 10, [bank_error(right), plane_rol_trend(std)], 2934).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 10, [terminal(end)], 15).
flight:r_reward(al_c, [bank_error(level), plane_rol_trend(inc)], 25, -2.0900484809450073, 2).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 25, [bank_error(level), plane_rol_trend(inc)], 1).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(inc)], 25, [bank_error(level), plane_rol_trend(std)], 1).
flight:r_offered(al_c, [bank_error(level), plane_rol_trend(std)], [1, 2, 21]).
flight:r_reward(al_c, [bank_error(level), plane_rol_trend(std)], 1, -10826.545542412254, 10376).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 1, [bank_error(far_left), plane_rol_trend(std)], 15).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 1, [bank_error(far_right), plane_rol_trend(std)], 13).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 1, [bank_error(left), plane_rol_trend(std)], 189).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 1, [bank_error(level), plane_rol_trend(std)], 10148).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 1, [bank_error(right), plane_rol_trend(std)], 7).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 1, [terminal(trace_end)], 4).
flight:r_reward(al_c, [bank_error(level), plane_rol_trend(std)], 2, -2554.859841206129, 2272).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 2, [bank_error(far_right), plane_rol_trend(std)], 2).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 2, [bank_error(left), plane_rol_trend(std)], 140).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 2, [bank_error(level), plane_rol_trend(std)], 2123).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 2, [bank_error(right), plane_rol_trend(std)], 6).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 2, [terminal(trace_end)], 1).
flight:r_reward(al_c, [bank_error(level), plane_rol_trend(std)], 21, -104267.29529191554, 99608).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 21, [bank_error(far_left), plane_rol_trend(dec)], 34).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 21, [bank_error(far_left), plane_rol_trend(inc)], 1).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 21, [bank_error(far_left), plane_rol_trend(std)], 111).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 21, [bank_error(far_right), plane_rol_trend(dec)], 31).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 21, [bank_error(far_right), plane_rol_trend(std)], 94).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 21, [bank_error(left), plane_rol_trend(dec)], 7500).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 21, [bank_error(left), plane_rol_trend(inc)], 11).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 21, [bank_error(left), plane_rol_trend(std)], 8045).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 21, [bank_error(level), plane_rol_trend(dec)], 15109).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 21, [bank_error(level), plane_rol_trend(inc)], 2024).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 21, [bank_error(level), plane_rol_trend(std)], 64830).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 21, [bank_error(right), plane_rol_trend(dec)], 39).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 21, [bank_error(right), plane_rol_trend(std)], 1728).
flight:r_transition(al_c, [bank_error(level), plane_rol_trend(std)], 21, [terminal(end)], 51).
flight:r_offered(al_c, [bank_error(right), plane_rol_trend(dec)], [4, 13, 24]).
flight:r_reward(al_c, [bank_error(right), plane_rol_trend(dec)], 4, -116.63537534694696, 92).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(dec)], 4, [bank_error(level), plane_rol_trend(dec)], 34).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(dec)], 4, [bank_error(level), plane_rol_trend(std)], 1).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(dec)], 4, [bank_error(right), plane_rol_trend(dec)], 57).
flight:r_reward(al_c, [bank_error(right), plane_rol_trend(dec)], 13, -2506.6230006051674, 2049).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(dec)], 13, [bank_error(level), plane_rol_trend(dec)], 1079).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(dec)], 13, [bank_error(right), plane_rol_trend(dec)], 955).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(dec)], 13, [bank_error(right), plane_rol_trend(std)], 15).
flight:r_reward(al_c, [bank_error(right), plane_rol_trend(dec)], 24, -1.0947082827803565, 1).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(dec)], 24, [bank_error(level), plane_rol_trend(dec)], 1).
flight:r_offered(al_c, [bank_error(right), plane_rol_trend(inc)], [27]).
flight:r_reward(al_c, [bank_error(right), plane_rol_trend(inc)], 27, -3080.4615362389472, 2458).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(inc)], 27, [bank_error(far_left), plane_rol_trend(std)], 4).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(inc)], 27, [bank_error(far_right), plane_rol_trend(std)], 5).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(inc)], 27, [bank_error(left), plane_rol_trend(std)], 2).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(inc)], 27, [bank_error(level), plane_rol_trend(std)], 38).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(inc)], 27, [bank_error(right), plane_rol_trend(inc)], 226).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(inc)], 27, [bank_error(right), plane_rol_trend(std)], 2183).
flight:r_offered(al_c, [bank_error(right), plane_rol_trend(std)], [3, 12, 23]).
flight:r_reward(al_c, [bank_error(right), plane_rol_trend(std)], 3, -56.080640596466395, 40).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 3, [bank_error(right), plane_rol_trend(dec)], 16).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 3, [bank_error(right), plane_rol_trend(std)], 24).
flight:r_reward(al_c, [bank_error(right), plane_rol_trend(std)], 12, -12986.473325993731, 11348).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 12, [bank_error(far_left), plane_rol_trend(dec)], 4).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 12, [bank_error(far_left), plane_rol_trend(std)], 7).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 12, [bank_error(far_right), plane_rol_trend(dec)], 4).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 12, [bank_error(far_right), plane_rol_trend(std)], 11).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 12, [bank_error(left), plane_rol_trend(dec)], 8).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 12, [bank_error(left), plane_rol_trend(std)], 6).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 12, [bank_error(level), plane_rol_trend(dec)], 4147).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 12, [bank_error(level), plane_rol_trend(std)], 2014).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 12, [bank_error(right), plane_rol_trend(dec)], 741).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 12, [bank_error(right), plane_rol_trend(std)], 4406).
flight:r_reward(al_c, [bank_error(right), plane_rol_trend(std)], 23, -4.712805611761036, 4).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 23, [bank_error(level), plane_rol_trend(dec)], 3).
flight:r_transition(al_c, [bank_error(right), plane_rol_trend(std)], 23, [bank_error(level), plane_rol_trend(std)], 1).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], [34]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, -6859.203823851165, 4283).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(banked), elevation_trend(dec), path_error(down)], 1515).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(banked), elevation_trend(dec), path_error(far_down)], 2).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(banked), elevation_trend(inc), path_error(down)], 728).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 279).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(banked), elevation_trend(std), path_error(down)], 1428).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(banked), elevation_trend(std), path_error(in_front)], 62).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(level), elevation_trend(dec), path_error(down)], 116).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(level), elevation_trend(inc), path_error(down)], 32).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(level), elevation_trend(inc), path_error(in_front)], 4).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(level), elevation_trend(std), path_error(down)], 70).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(steep), elevation_trend(dec), path_error(down)], 4).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(steep), elevation_trend(inc), path_error(down)], 20).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 3).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(down)], 34, [bank_level(steep), elevation_trend(std), path_error(down)], 20).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_down)], [44]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_down)], 44, -26.407479758653906, 12).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_down)], 44, [bank_level(banked), elevation_trend(inc), path_error(down)], 2).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_down)], 44, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 6).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_down)], 44, [bank_level(banked), elevation_trend(std), path_error(far_down)], 3).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_down)], 44, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 1).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], [12]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, -8543.434841428614, 3821).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 1292).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(banked), elevation_trend(dec), path_error(up)], 242).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 547).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(banked), elevation_trend(std), path_error(far_up)], 1495).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(banked), elevation_trend(std), path_error(up)], 26).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(level), elevation_trend(dec), path_error(far_up)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(level), elevation_trend(dec), path_error(up)], 4).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(level), elevation_trend(std), path_error(far_up)], 2).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 99).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(steep), elevation_trend(dec), path_error(up)], 10).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 26).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(steep), elevation_trend(std), path_error(far_up)], 75).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, [bank_level(steep), elevation_trend(std), path_error(up)], 2).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], [19]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, -12330.832901846734, 9388).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(banked), elevation_trend(dec), path_error(down)], 1159).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 3295).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 1174).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(banked), elevation_trend(inc), path_error(up)], 119).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(banked), elevation_trend(std), path_error(down)], 92).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(banked), elevation_trend(std), path_error(in_front)], 3115).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(banked), elevation_trend(std), path_error(up)], 29).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(level), elevation_trend(dec), path_error(down)], 74).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(level), elevation_trend(dec), path_error(in_front)], 147).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(level), elevation_trend(inc), path_error(in_front)], 26).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(level), elevation_trend(inc), path_error(up)], 4).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(level), elevation_trend(std), path_error(down)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(level), elevation_trend(std), path_error(in_front)], 82).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(level), elevation_trend(std), path_error(up)], 3).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(steep), elevation_trend(dec), path_error(down)], 3).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 15).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 15).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(steep), elevation_trend(inc), path_error(up)], 3).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, [bank_level(steep), elevation_trend(std), path_error(up)], 1).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], [17]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, -15634.41016654832, 8774).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 479).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(banked), elevation_trend(dec), path_error(up)], 3096).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 91).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(banked), elevation_trend(inc), path_error(up)], 1277).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(banked), elevation_trend(std), path_error(far_up)], 24).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(banked), elevation_trend(std), path_error(in_front)], 36).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(banked), elevation_trend(std), path_error(up)], 3222).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(level), elevation_trend(dec), path_error(in_front)], 45).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(level), elevation_trend(dec), path_error(up)], 165).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(level), elevation_trend(inc), path_error(up)], 45).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(level), elevation_trend(std), path_error(in_front)], 5).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(level), elevation_trend(std), path_error(up)], 117).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 2).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(steep), elevation_trend(dec), path_error(up)], 60).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 6).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(steep), elevation_trend(inc), path_error(up)], 21).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(dec), path_error(up)], 17, [bank_level(steep), elevation_trend(std), path_error(up)], 83).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], [27]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, -5755.732960202086, 3563).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(banked), elevation_trend(dec), path_error(down)], 203).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(banked), elevation_trend(dec), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(banked), elevation_trend(inc), path_error(down)], 1346).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 816).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(banked), elevation_trend(std), path_error(down)], 850).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(banked), elevation_trend(std), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(banked), elevation_trend(std), path_error(in_front)], 49).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(level), elevation_trend(dec), path_error(down)], 7).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(level), elevation_trend(inc), path_error(down)], 10).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(level), elevation_trend(inc), path_error(in_front)], 16).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(level), elevation_trend(std), path_error(down)], 19).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(level), elevation_trend(std), path_error(in_front)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(steep), elevation_trend(dec), path_error(down)], 12).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(steep), elevation_trend(inc), path_error(down)], 132).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 17).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(steep), elevation_trend(std), path_error(down)], 81).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(down)], 27, [bank_level(steep), elevation_trend(std), path_error(in_front)], 2).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], [26]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, -1968.7137580087356, 889).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, [bank_level(banked), elevation_trend(dec), path_error(far_down)], 6).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, [bank_level(banked), elevation_trend(inc), path_error(down)], 116).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 594).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, [bank_level(banked), elevation_trend(std), path_error(down)], 4).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, [bank_level(banked), elevation_trend(std), path_error(far_down)], 96).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, [bank_level(steep), elevation_trend(inc), path_error(down)], 10).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 58).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, [bank_level(steep), elevation_trend(std), path_error(far_down)], 5).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], [13]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, -5923.233178221709, 2638).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 641).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(banked), elevation_trend(dec), path_error(up)], 111).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 612).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(banked), elevation_trend(std), path_error(far_up)], 1087).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(banked), elevation_trend(std), path_error(up)], 20).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(level), elevation_trend(dec), path_error(far_up)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(level), elevation_trend(inc), path_error(far_up)], 5).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(level), elevation_trend(std), path_error(far_up)], 2).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 33).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(steep), elevation_trend(dec), path_error(up)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 52).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(steep), elevation_trend(std), path_error(far_up)], 71).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, [bank_level(steep), elevation_trend(std), path_error(up)], 2).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], [21]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, -12285.460631230315, 9485).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(banked), elevation_trend(dec), path_error(down)], 118).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 1422).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 3457).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(banked), elevation_trend(inc), path_error(up)], 744).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(banked), elevation_trend(std), path_error(down)], 30).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(banked), elevation_trend(std), path_error(in_front)], 3248).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(banked), elevation_trend(std), path_error(up)], 95).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(level), elevation_trend(dec), path_error(down)], 8).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(level), elevation_trend(dec), path_error(in_front)], 38).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(level), elevation_trend(inc), path_error(in_front)], 35).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(level), elevation_trend(inc), path_error(up)], 17).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(level), elevation_trend(std), path_error(in_front)], 58).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(level), elevation_trend(std), path_error(up)], 3).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(steep), elevation_trend(dec), path_error(down)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 11).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 98).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(steep), elevation_trend(inc), path_error(up)], 26).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(steep), elevation_trend(std), path_error(in_front)], 74).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, [bank_level(steep), elevation_trend(std), path_error(up)], 2).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], [18]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, -14039.649302206082, 7918).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 282).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(banked), elevation_trend(dec), path_error(up)], 1488).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 139).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(banked), elevation_trend(inc), path_error(up)], 2416).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(banked), elevation_trend(std), path_error(far_up)], 20).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(banked), elevation_trend(std), path_error(in_front)], 60).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(banked), elevation_trend(std), path_error(up)], 3026).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(level), elevation_trend(dec), path_error(in_front)], 16).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(level), elevation_trend(dec), path_error(up)], 77).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(level), elevation_trend(inc), path_error(far_up)], 6).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(level), elevation_trend(inc), path_error(up)], 95).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(level), elevation_trend(std), path_error(far_up)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(level), elevation_trend(std), path_error(in_front)], 3).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(level), elevation_trend(std), path_error(up)], 106).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 2).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(steep), elevation_trend(dec), path_error(up)], 19).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 7).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(steep), elevation_trend(inc), path_error(up)], 80).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(steep), elevation_trend(std), path_error(far_up)], 3).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(steep), elevation_trend(std), path_error(in_front)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(inc), path_error(up)], 18, [bank_level(steep), elevation_trend(std), path_error(up)], 71).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], [35]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, -6119.763676604372, 3863).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(banked), elevation_trend(dec), path_error(down)], 519).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(banked), elevation_trend(inc), path_error(down)], 1140).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 692).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(banked), elevation_trend(std), path_error(down)], 1186).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(banked), elevation_trend(std), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(banked), elevation_trend(std), path_error(in_front)], 84).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(level), elevation_trend(dec), path_error(down)], 22).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(level), elevation_trend(inc), path_error(down)], 23).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(level), elevation_trend(inc), path_error(in_front)], 18).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(level), elevation_trend(std), path_error(down)], 22).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(level), elevation_trend(std), path_error(in_front)], 3).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(steep), elevation_trend(dec), path_error(down)], 11).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(steep), elevation_trend(inc), path_error(down)], 68).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 13).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(steep), elevation_trend(std), path_error(down)], 59).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(down)], 35, [bank_level(steep), elevation_trend(std), path_error(in_front)], 2).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(std), path_error(far_down)], [40]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(std), path_error(far_down)], 40, -352.8995089299637, 161).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_down)], 40, [bank_level(banked), elevation_trend(dec), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_down)], 40, [bank_level(banked), elevation_trend(inc), path_error(down)], 18).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_down)], 40, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 99).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_down)], 40, [bank_level(banked), elevation_trend(std), path_error(down)], 2).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_down)], 40, [bank_level(banked), elevation_trend(std), path_error(far_down)], 37).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_down)], 40, [bank_level(steep), elevation_trend(inc), path_error(down)], 2).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_down)], 40, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_down)], 40, [bank_level(steep), elevation_trend(std), path_error(far_down)], 1).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], [14]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, -11322.081087858849, 5060).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 1538).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(banked), elevation_trend(dec), path_error(up)], 306).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 892).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(banked), elevation_trend(std), path_error(far_up)], 2000).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(banked), elevation_trend(std), path_error(up)], 33).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(level), elevation_trend(dec), path_error(far_up)], 3).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(level), elevation_trend(dec), path_error(up)], 1).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(level), elevation_trend(inc), path_error(far_up)], 3).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(level), elevation_trend(std), path_error(far_up)], 4).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 71).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(steep), elevation_trend(dec), path_error(up)], 10).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 76).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(steep), elevation_trend(std), path_error(far_up)], 121).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(far_up)], 14, [bank_level(steep), elevation_trend(std), path_error(up)], 2).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], [20]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, -14586.640745970219, 11277).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(banked), elevation_trend(dec), path_error(down)], 622).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 2999).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 2622).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(banked), elevation_trend(inc), path_error(up)], 359).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(banked), elevation_trend(std), path_error(down)], 88).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(banked), elevation_trend(std), path_error(in_front)], 4134).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(banked), elevation_trend(std), path_error(up)], 55).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(level), elevation_trend(dec), path_error(down)], 23).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(level), elevation_trend(dec), path_error(in_front)], 84).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(level), elevation_trend(inc), path_error(in_front)], 38).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(level), elevation_trend(inc), path_error(up)], 10).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(level), elevation_trend(std), path_error(in_front)], 55).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(level), elevation_trend(std), path_error(up)], 3).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(steep), elevation_trend(dec), path_error(down)], 3).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 25).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 73).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(steep), elevation_trend(inc), path_error(up)], 12).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(steep), elevation_trend(std), path_error(in_front)], 69).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(in_front)], 20, [bank_level(steep), elevation_trend(std), path_error(up)], 3).
flight:r_offered(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], [16]).
flight:r_reward(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, -19992.165634058376, 11215).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 587).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(banked), elevation_trend(dec), path_error(up)], 3172).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 144).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(banked), elevation_trend(inc), path_error(up)], 2418).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(banked), elevation_trend(std), path_error(far_up)], 38).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(banked), elevation_trend(std), path_error(in_front)], 68).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(banked), elevation_trend(std), path_error(up)], 4147).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(level), elevation_trend(dec), path_error(in_front)], 30).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(level), elevation_trend(dec), path_error(up)], 139).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(level), elevation_trend(inc), path_error(up)], 77).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(level), elevation_trend(std), path_error(in_front)], 3).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(level), elevation_trend(std), path_error(up)], 128).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 3).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(steep), elevation_trend(dec), path_error(up)], 57).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 7).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(steep), elevation_trend(inc), path_error(up)], 81).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(steep), elevation_trend(std), path_error(far_up)], 2).
flight:r_transition(el_c, [bank_level(banked), elevation_trend(std), path_error(up)], 16, [bank_level(steep), elevation_trend(std), path_error(up)], 114).
flight:r_offered(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], [6]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, -2967.6205071722407, 3363).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(banked), elevation_trend(dec), path_error(down)], 5).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(banked), elevation_trend(inc), path_error(down)], 17).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 3).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(banked), elevation_trend(std), path_error(down)], 25).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(banked), elevation_trend(std), path_error(in_front)], 2).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(level), elevation_trend(dec), path_error(down)], 1047).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(level), elevation_trend(dec), path_error(far_down)], 30).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(level), elevation_trend(inc), path_error(down)], 504).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(level), elevation_trend(inc), path_error(in_front)], 577).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(level), elevation_trend(std), path_error(down)], 962).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(level), elevation_trend(std), path_error(far_down)], 53).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(level), elevation_trend(std), path_error(far_up)], 60).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(down)], 6, [bank_level(level), elevation_trend(std), path_error(in_front)], 78).
flight:r_offered(el_c, [bank_level(level), elevation_trend(dec), path_error(far_down)], [24]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(dec), path_error(far_down)], 24, -367.4556698877272, 394).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_down)], 24, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 3).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_down)], 24, [bank_level(level), elevation_trend(dec), path_error(far_down)], 103).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_down)], 24, [bank_level(level), elevation_trend(inc), path_error(down)], 2).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_down)], 24, [bank_level(level), elevation_trend(inc), path_error(far_down)], 130).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_down)], 24, [bank_level(level), elevation_trend(std), path_error(down)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_down)], 24, [bank_level(level), elevation_trend(std), path_error(far_down)], 136).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_down)], 24, [bank_level(level), elevation_trend(std), path_error(far_up)], 19).
flight:r_offered(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], [11]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, -17178.391123895486, 8182).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 119).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [bank_level(banked), elevation_trend(dec), path_error(up)], 5).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 13).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [bank_level(banked), elevation_trend(std), path_error(far_up)], 54).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [bank_level(level), elevation_trend(dec), path_error(far_up)], 2641).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [bank_level(level), elevation_trend(dec), path_error(up)], 711).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [bank_level(level), elevation_trend(inc), path_error(far_up)], 1790).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [bank_level(level), elevation_trend(std), path_error(far_down)], 51).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [bank_level(level), elevation_trend(std), path_error(far_up)], 2706).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [bank_level(level), elevation_trend(std), path_error(up)], 65).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(far_up)], 11, [terminal(end)], 27).
flight:r_offered(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], [4]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, -26646.542412387706, 21773).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(banked), elevation_trend(dec), path_error(down)], 6).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 21).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 19).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(banked), elevation_trend(inc), path_error(up)], 4).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(banked), elevation_trend(std), path_error(in_front)], 29).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(level), elevation_trend(dec), path_error(down)], 1551).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(level), elevation_trend(dec), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(level), elevation_trend(dec), path_error(in_front)], 9091).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(level), elevation_trend(inc), path_error(in_front)], 3599).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(level), elevation_trend(inc), path_error(up)], 475).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(level), elevation_trend(std), path_error(down)], 101).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(level), elevation_trend(std), path_error(far_down)], 34).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(level), elevation_trend(std), path_error(far_up)], 38).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(level), elevation_trend(std), path_error(in_front)], 6678).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [bank_level(level), elevation_trend(std), path_error(up)], 125).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4, [terminal(end)], 1).
flight:r_offered(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], [2]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, -32375.12338288167, 19405).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 6).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(banked), elevation_trend(dec), path_error(up)], 40).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(banked), elevation_trend(inc), path_error(up)], 33).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(banked), elevation_trend(std), path_error(in_front)], 2).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(banked), elevation_trend(std), path_error(up)], 44).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(level), elevation_trend(dec), path_error(in_front)], 3070).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(level), elevation_trend(dec), path_error(up)], 6603).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(level), elevation_trend(inc), path_error(far_up)], 322).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(level), elevation_trend(inc), path_error(up)], 3147).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(level), elevation_trend(std), path_error(far_down)], 28).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(level), elevation_trend(std), path_error(far_up)], 82).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(level), elevation_trend(std), path_error(in_front)], 144).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [bank_level(level), elevation_trend(std), path_error(up)], 5881).
flight:r_transition(el_c, [bank_level(level), elevation_trend(dec), path_error(up)], 2, [terminal(end)], 3).
flight:r_offered(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], [25]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, -3111.206404130111, 2157).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(banked), elevation_trend(dec), path_error(down)], 4).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(banked), elevation_trend(inc), path_error(down)], 72).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 69).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(banked), elevation_trend(std), path_error(down)], 32).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(banked), elevation_trend(std), path_error(in_front)], 2).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(level), elevation_trend(dec), path_error(down)], 50).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(level), elevation_trend(dec), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(level), elevation_trend(inc), path_error(down)], 866).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(level), elevation_trend(inc), path_error(in_front)], 693).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(level), elevation_trend(std), path_error(down)], 323).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(level), elevation_trend(std), path_error(far_down)], 2).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(level), elevation_trend(std), path_error(far_up)], 11).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(down)], 25, [bank_level(level), elevation_trend(std), path_error(in_front)], 32).
flight:r_offered(el_c, [bank_level(level), elevation_trend(inc), path_error(far_down)], [23]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(inc), path_error(far_down)], 23, -4222.004012135263, 1784).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_down)], 23, [bank_level(banked), elevation_trend(inc), path_error(down)], 11).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_down)], 23, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 166).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_down)], 23, [bank_level(banked), elevation_trend(std), path_error(far_down)], 16).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_down)], 23, [bank_level(level), elevation_trend(dec), path_error(far_down)], 19).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_down)], 23, [bank_level(level), elevation_trend(inc), path_error(down)], 177).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_down)], 23, [bank_level(level), elevation_trend(inc), path_error(far_down)], 1272).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_down)], 23, [bank_level(level), elevation_trend(std), path_error(down)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_down)], 23, [bank_level(level), elevation_trend(std), path_error(far_down)], 122).
flight:r_offered(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], [9]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, -30092.079846740227, 14257).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 14).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 6).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [bank_level(banked), elevation_trend(std), path_error(far_up)], 19).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [bank_level(level), elevation_trend(dec), path_error(far_up)], 2496).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [bank_level(level), elevation_trend(dec), path_error(up)], 336).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [bank_level(level), elevation_trend(inc), path_error(far_up)], 6629).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [bank_level(level), elevation_trend(std), path_error(far_down)], 99).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [bank_level(level), elevation_trend(std), path_error(far_up)], 4532).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [bank_level(level), elevation_trend(std), path_error(up)], 71).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [terminal(end)], 54).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(far_up)], 9, [terminal(trace_end)], 1).
flight:r_offered(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], [7]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, -23334.040000492798, 17904).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(banked), elevation_trend(dec), path_error(down)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 25).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 189).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(banked), elevation_trend(inc), path_error(up)], 53).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(banked), elevation_trend(std), path_error(in_front)], 59).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(banked), elevation_trend(std), path_error(up)], 7).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(level), elevation_trend(dec), path_error(down)], 28).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(level), elevation_trend(dec), path_error(in_front)], 1922).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(level), elevation_trend(inc), path_error(in_front)], 6664).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(level), elevation_trend(inc), path_error(up)], 4146).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(level), elevation_trend(std), path_error(down)], 19).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(level), elevation_trend(std), path_error(far_down)], 4).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(level), elevation_trend(std), path_error(far_up)], 30).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(level), elevation_trend(std), path_error(in_front)], 4535).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(in_front)], 7, [bank_level(level), elevation_trend(std), path_error(up)], 222).
flight:r_offered(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], [3]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, -42322.505164209055, 25502).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 4).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(banked), elevation_trend(dec), path_error(up)], 48).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 4).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(banked), elevation_trend(inc), path_error(up)], 198).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(banked), elevation_trend(std), path_error(in_front)], 3).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(banked), elevation_trend(std), path_error(up)], 119).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(level), elevation_trend(dec), path_error(in_front)], 953).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(level), elevation_trend(dec), path_error(up)], 4580).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(level), elevation_trend(inc), path_error(far_up)], 938).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(level), elevation_trend(inc), path_error(up)], 10001).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(level), elevation_trend(std), path_error(down)], 5).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(level), elevation_trend(std), path_error(far_down)], 39).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(level), elevation_trend(std), path_error(far_up)], 140).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(level), elevation_trend(std), path_error(in_front)], 188).
flight:r_transition(el_c, [bank_level(level), elevation_trend(inc), path_error(up)], 3, [bank_level(level), elevation_trend(std), path_error(up)], 8282).
flight:r_offered(el_c, [bank_level(level), elevation_trend(std), path_error(down)], [8]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, -2704.1390702643675, 1944).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(banked), elevation_trend(dec), path_error(down)], 11).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(banked), elevation_trend(inc), path_error(down)], 38).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 18).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(banked), elevation_trend(std), path_error(down)], 21).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(level), elevation_trend(dec), path_error(down)], 154).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(level), elevation_trend(dec), path_error(far_down)], 3).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(level), elevation_trend(inc), path_error(down)], 529).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(level), elevation_trend(inc), path_error(in_front)], 729).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(level), elevation_trend(std), path_error(down)], 379).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(level), elevation_trend(std), path_error(far_down)], 2).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(level), elevation_trend(std), path_error(far_up)], 9).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(down)], 8, [bank_level(level), elevation_trend(std), path_error(in_front)], 51).
flight:r_offered(el_c, [bank_level(level), elevation_trend(std), path_error(far_down)], [22]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(std), path_error(far_down)], 22, -2151.559745320778, 879).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_down)], 22, [bank_level(banked), elevation_trend(dec), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_down)], 22, [bank_level(banked), elevation_trend(inc), path_error(far_down)], 21).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_down)], 22, [bank_level(banked), elevation_trend(std), path_error(far_down)], 5).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_down)], 22, [bank_level(level), elevation_trend(dec), path_error(far_down)], 237).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_down)], 22, [bank_level(level), elevation_trend(inc), path_error(down)], 14).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_down)], 22, [bank_level(level), elevation_trend(inc), path_error(far_down)], 382).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_down)], 22, [bank_level(level), elevation_trend(std), path_error(down)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_down)], 22, [bank_level(level), elevation_trend(std), path_error(far_down)], 218).
flight:r_offered(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], [10]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, -25369.51802114679, 11676).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 40).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [bank_level(banked), elevation_trend(dec), path_error(up)], 4).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 15).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [bank_level(banked), elevation_trend(std), path_error(far_up)], 24).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [bank_level(level), elevation_trend(dec), path_error(far_up)], 3040).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [bank_level(level), elevation_trend(dec), path_error(up)], 607).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [bank_level(level), elevation_trend(inc), path_error(far_up)], 3845).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [bank_level(level), elevation_trend(std), path_error(far_down)], 68).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [bank_level(level), elevation_trend(std), path_error(far_up)], 3943).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [bank_level(level), elevation_trend(std), path_error(up)], 71).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [terminal(end)], 15).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(far_up)], 10, [terminal(trace_end)], 4).
flight:r_offered(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], [5]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, -22582.32474359553, 17696).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(banked), elevation_trend(dec), path_error(down)], 4).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 23).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 49).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(banked), elevation_trend(inc), path_error(up)], 18).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(banked), elevation_trend(std), path_error(down)], 1).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(banked), elevation_trend(std), path_error(in_front)], 42).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(banked), elevation_trend(std), path_error(up)], 6).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(level), elevation_trend(dec), path_error(down)], 283).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(level), elevation_trend(dec), path_error(in_front)], 4219).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(level), elevation_trend(inc), path_error(in_front)], 5505).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(level), elevation_trend(inc), path_error(up)], 1721).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(level), elevation_trend(std), path_error(down)], 40).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(level), elevation_trend(std), path_error(far_down)], 12).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(level), elevation_trend(std), path_error(far_up)], 10).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(level), elevation_trend(std), path_error(in_front)], 5603).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(in_front)], 5, [bank_level(level), elevation_trend(std), path_error(up)], 160).
flight:r_offered(el_c, [bank_level(level), elevation_trend(std), path_error(up)], [1]).
flight:r_reward(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, -38595.70206559242, 22425).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 14).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(banked), elevation_trend(dec), path_error(up)], 40).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(banked), elevation_trend(inc), path_error(up)], 101).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(banked), elevation_trend(std), path_error(up)], 89).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(level), elevation_trend(dec), path_error(in_front)], 2158).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(level), elevation_trend(dec), path_error(up)], 6182).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(level), elevation_trend(inc), path_error(far_up)], 719).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(level), elevation_trend(inc), path_error(up)], 5764).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(level), elevation_trend(std), path_error(far_down)], 11).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(level), elevation_trend(std), path_error(far_up)], 87).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(level), elevation_trend(std), path_error(in_front)], 177).
flight:r_transition(el_c, [bank_level(level), elevation_trend(std), path_error(up)], 1, [bank_level(level), elevation_trend(std), path_error(up)], 7083).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], [29]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, -2339.4190975470297, 1387).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(banked), elevation_trend(dec), path_error(down)], 43).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(banked), elevation_trend(inc), path_error(down)], 9).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(banked), elevation_trend(std), path_error(down)], 33).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(banked), elevation_trend(std), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(banked), elevation_trend(std), path_error(in_front)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(steep), elevation_trend(dec), path_error(down)], 333).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 11).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(steep), elevation_trend(inc), path_error(down)], 206).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 75).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(steep), elevation_trend(std), path_error(down)], 647).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(steep), elevation_trend(std), path_error(far_down)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(down)], 29, [bank_level(steep), elevation_trend(std), path_error(in_front)], 24).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_down)], [45]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 45, -46.418026946125806, 22).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 45, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 45, [bank_level(steep), elevation_trend(inc), path_error(down)], 4).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 45, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 45, [bank_level(steep), elevation_trend(std), path_error(down)], 3).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 45, [bank_level(steep), elevation_trend(std), path_error(far_down)], 11).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], [15]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, -3960.852516583897, 1778).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 62).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, [bank_level(banked), elevation_trend(dec), path_error(up)], 9).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 28).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, [bank_level(banked), elevation_trend(std), path_error(far_up)], 67).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, [bank_level(banked), elevation_trend(std), path_error(up)], 3).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 560).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, [bank_level(steep), elevation_trend(dec), path_error(up)], 116).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 250).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, [bank_level(steep), elevation_trend(std), path_error(far_up)], 670).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, [bank_level(steep), elevation_trend(std), path_error(up)], 13).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], [33]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, -4140.711979955621, 3180).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(banked), elevation_trend(dec), path_error(down)], 13).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 76).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 16).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(banked), elevation_trend(inc), path_error(up)], 4).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(banked), elevation_trend(std), path_error(in_front)], 94).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(banked), elevation_trend(std), path_error(up)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(steep), elevation_trend(dec), path_error(down)], 203).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 826).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 418).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(steep), elevation_trend(inc), path_error(up)], 38).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(steep), elevation_trend(std), path_error(down)], 38).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(steep), elevation_trend(std), path_error(in_front)], 1433).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, [bank_level(steep), elevation_trend(std), path_error(up)], 20).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], [37]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, -6748.613665103068, 3780).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 11).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(banked), elevation_trend(dec), path_error(up)], 86).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 3).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(banked), elevation_trend(inc), path_error(up)], 19).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(banked), elevation_trend(std), path_error(far_up)], 3).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(banked), elevation_trend(std), path_error(in_front)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(banked), elevation_trend(std), path_error(up)], 71).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 108).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(steep), elevation_trend(dec), path_error(up)], 1363).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 32).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(steep), elevation_trend(inc), path_error(up)], 473).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(steep), elevation_trend(std), path_error(far_up)], 7).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(steep), elevation_trend(std), path_error(in_front)], 28).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(dec), path_error(up)], 37, [bank_level(steep), elevation_trend(std), path_error(up)], 1575).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], [28]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, -4020.5187146351495, 2365).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(banked), elevation_trend(dec), path_error(down)], 11).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(banked), elevation_trend(inc), path_error(down)], 30).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 8).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(banked), elevation_trend(std), path_error(down)], 26).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(banked), elevation_trend(std), path_error(in_front)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(steep), elevation_trend(dec), path_error(down)], 167).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(steep), elevation_trend(inc), path_error(down)], 972).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 258).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(steep), elevation_trend(std), path_error(down)], 863).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(steep), elevation_trend(std), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(down)], 28, [bank_level(steep), elevation_trend(std), path_error(in_front)], 27).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_down)], [41]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 41, -363.4041178669978, 171).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 41, [bank_level(banked), elevation_trend(inc), path_error(down)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 41, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 41, [bank_level(steep), elevation_trend(inc), path_error(down)], 57).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 41, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 91).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 41, [bank_level(steep), elevation_trend(std), path_error(down)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 41, [bank_level(steep), elevation_trend(std), path_error(far_down)], 18).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], [43]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, -4666.547163288348, 2080).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 42).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, [bank_level(banked), elevation_trend(dec), path_error(up)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 40).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, [bank_level(banked), elevation_trend(std), path_error(far_up)], 85).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, [bank_level(banked), elevation_trend(std), path_error(up)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 313).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, [bank_level(steep), elevation_trend(dec), path_error(up)], 31).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 612).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, [bank_level(steep), elevation_trend(std), path_error(far_up)], 938).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, [bank_level(steep), elevation_trend(std), path_error(up)], 16).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], [32]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, -5193.1778052073405, 4049).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(banked), elevation_trend(dec), path_error(down)], 3).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 34).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 30).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(banked), elevation_trend(inc), path_error(up)], 7).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(banked), elevation_trend(std), path_error(in_front)], 60).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(banked), elevation_trend(std), path_error(up)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(steep), elevation_trend(dec), path_error(down)], 37).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 511).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 1361).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(steep), elevation_trend(inc), path_error(up)], 222).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(steep), elevation_trend(std), path_error(down)], 22).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(steep), elevation_trend(std), path_error(in_front)], 1728).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, [bank_level(steep), elevation_trend(std), path_error(up)], 32).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], [39]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, -7407.196364889484, 4123).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 8).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(banked), elevation_trend(dec), path_error(up)], 37).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 5).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(banked), elevation_trend(inc), path_error(up)], 64).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(banked), elevation_trend(std), path_error(far_up)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(banked), elevation_trend(std), path_error(in_front)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(banked), elevation_trend(std), path_error(up)], 79).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 88).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(steep), elevation_trend(dec), path_error(up)], 535).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 91).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(steep), elevation_trend(inc), path_error(up)], 1300).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(steep), elevation_trend(std), path_error(far_up)], 23).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(steep), elevation_trend(std), path_error(in_front)], 18).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(inc), path_error(up)], 39, [bank_level(steep), elevation_trend(std), path_error(up)], 1872).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], [30]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, -5155.332533665799, 3033).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(banked), elevation_trend(dec), path_error(down)], 35).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(banked), elevation_trend(inc), path_error(down)], 35).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 7).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(banked), elevation_trend(std), path_error(down)], 45).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(banked), elevation_trend(std), path_error(in_front)], 3).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(steep), elevation_trend(dec), path_error(down)], 423).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 3).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(steep), elevation_trend(inc), path_error(down)], 881).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 291).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(steep), elevation_trend(std), path_error(down)], 1255).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(steep), elevation_trend(std), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(down)], 30, [bank_level(steep), elevation_trend(std), path_error(in_front)], 54).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(std), path_error(far_down)], [42]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(std), path_error(far_down)], 42, -103.7317118408827, 49).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_down)], 42, [bank_level(banked), elevation_trend(dec), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_down)], 42, [bank_level(banked), elevation_trend(std), path_error(far_down)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_down)], 42, [bank_level(steep), elevation_trend(dec), path_error(far_down)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_down)], 42, [bank_level(steep), elevation_trend(inc), path_error(down)], 13).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_down)], 42, [bank_level(steep), elevation_trend(inc), path_error(far_down)], 19).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_down)], 42, [bank_level(steep), elevation_trend(std), path_error(down)], 3).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_down)], 42, [bank_level(steep), elevation_trend(std), path_error(far_down)], 10).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], [36]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], 36, -7460.88257589033, 3337).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], 36, [bank_level(banked), elevation_trend(dec), path_error(far_up)], 73).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], 36, [bank_level(banked), elevation_trend(dec), path_error(up)], 7).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], 36, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 87).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], 36, [bank_level(banked), elevation_trend(std), path_error(far_up)], 142).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], 36, [bank_level(steep), elevation_trend(dec), path_error(far_up)], 702).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], 36, [bank_level(steep), elevation_trend(dec), path_error(up)], 92).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], 36, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 806).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], 36, [bank_level(steep), elevation_trend(std), path_error(far_up)], 1401).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(far_up)], 36, [bank_level(steep), elevation_trend(std), path_error(up)], 27).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], [31]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, -8445.734814819629, 6562).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(banked), elevation_trend(dec), path_error(down)], 11).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 86).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(banked), elevation_trend(inc), path_error(in_front)], 35).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(banked), elevation_trend(inc), path_error(up)], 7).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(banked), elevation_trend(std), path_error(in_front)], 116).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(banked), elevation_trend(std), path_error(up)], 2).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(steep), elevation_trend(dec), path_error(down)], 190).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 1381).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(steep), elevation_trend(inc), path_error(in_front)], 1427).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(steep), elevation_trend(inc), path_error(up)], 201).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(steep), elevation_trend(std), path_error(down)], 40).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(steep), elevation_trend(std), path_error(in_front)], 3018).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(in_front)], 31, [bank_level(steep), elevation_trend(std), path_error(up)], 48).
flight:r_offered(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], [38]).
flight:r_reward(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, -12504.84009354051, 6989).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(banked), elevation_trend(dec), path_error(in_front)], 16).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(banked), elevation_trend(dec), path_error(up)], 82).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(banked), elevation_trend(inc), path_error(far_up)], 12).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(banked), elevation_trend(inc), path_error(up)], 77).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(banked), elevation_trend(std), path_error(far_up)], 1).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(banked), elevation_trend(std), path_error(in_front)], 4).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(banked), elevation_trend(std), path_error(up)], 137).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(steep), elevation_trend(dec), path_error(in_front)], 208).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(steep), elevation_trend(dec), path_error(up)], 1486).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(steep), elevation_trend(inc), path_error(far_up)], 115).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(steep), elevation_trend(inc), path_error(up)], 1666).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(steep), elevation_trend(std), path_error(far_up)], 26).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(steep), elevation_trend(std), path_error(in_front)], 53).
flight:r_transition(el_c, [bank_level(steep), elevation_trend(std), path_error(up)], 38, [bank_level(steep), elevation_trend(std), path_error(up)], 3106).
