%  Policy learned by pyrelrl for domain module robot: q(RState, Id, Q),
%  q_default(Kind, Q) for pairs never learned, best_r_action(RState, Id).
%  Consult load.pl, then ask relrl:best_action(Module, Kind, State, Id, Moves).
:- dynamic robot:q/3, robot:q_default/2, robot:best_r_action/2.
:- multifile robot:q/3, robot:q_default/2, robot:best_r_action/2.

robot:q_default(follow, -1.0).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 72, 3.9110736899443124).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 73, -0.0703711894029036).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 64, -0.5711028330345261).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 61, 1.3260258303548604).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 71, -0.2964761965638578).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 90, -0.5826886369518385).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 76, 0.43186801143949727).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 75, -0.24015501764832548).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 92, -0.6369640158410131).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 89, -0.7320314173708209).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 52, 0.5161851230040337).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 78, -0.5939329465383965).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 87, -0.5531355908944111).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 55, 0.6015548502118098).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 86, -0.9672664486499709).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 88, -0.891478538420129).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 82, -0.8471673384375804).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 57, -0.9566802297808115).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 56, -0.4071276422269464).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(ahead), route_position(pos(front, close)), side_clearance(left_tight)], 41, 3.6415426966924107).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 6, 12.861705442583867).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 31, 2.8961775368019707).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 5, 5.853660874835791).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 36, 8.645880833144842).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 74, 4.367012208513499).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 62, 1.6774162396153078).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 10, 2.199179616800593).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 19, 2.894943776331777).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 60, 3.6553212126321455).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 49, 1.4559204062324849).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(left_tight)], 80, 3.801821729071079).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 4, 7.2274003505001545).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 37, 6.916819689494703).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 30, 3.5491794657665445).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 25, 2.7426385930708133).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 9, 2.8192586577014866).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 20, 2.83074487551471).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(right_tight)], 50, 3.1148815000723102).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(left_tight)], 39, 1.096020161702344).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 2, 3.0659927656337373).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 17, 3.3450800618248495).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 18, 2.772873784152741).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 12, 2.09476362942051).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 35, -0.1809071801111248).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(left_tight)], 68, 0.30980603217516933).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 42, 1.8580437829438752).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 53, 0.845365044950511).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 66, 1.1698653105508798).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 46, 1.8813674456588303).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 43, 1.8400749937309926).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(left, close)), side_clearance(right_tight)], 54, -0.9764464872271394).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 47, 1.7789737593700259).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(left_tight)], 59, -0.16378909813480574).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 3, 1.9454975992009547).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 26, 2.160489694018849).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 38, 1.5144219192720292).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 34, 0.8294762500219371).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 58, 0.9644653632400545).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 8, 2.782219767106767).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 21, 3.781568598674735).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(right_tight)], 91, 0.28280055801301657).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 28, 2.2028270610470244).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 65, 0.5519952895617241).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 22, 8.368741962211963).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 23, 7.227603598536914).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 70, 0.9651764862245805).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 63, 3.8634680495600944).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 29, 2.1045645642524793).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 33, 1.6363282253620985).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 24, 7.187046027128691).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(left_tight)], 85, 0.5110442015426098).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 1, 2.0219503242111516).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 14, 1.8812463953993546).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 15, 2.360396293700712).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 16, 2.0082555267339623).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 83, -0.5991967184441798).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 51, 1.0614597719011416).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 77, -0.2794593899156671).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 67, -0.2153543583115446).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 45, 1.6633488933537721).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 69, -0.40252264156832274).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 48, 0.4200348173583343).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(left_tight)], 81, -0.3849733549847285).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 11, 1.8311919765002949).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 79, 0.6418397944751985).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 84, -0.1153567318148091).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 44, 2.1761251498983074).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 72).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 73).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 64).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 61).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 71).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 90).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 76).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 75).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 92).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 89).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 52).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 78).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 87).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 55).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 86).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 88).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 82).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 57).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 56).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(ahead), route_position(pos(front, close)), side_clearance(left_tight)], 41).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 6).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 31).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 36).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 74).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 62).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 19).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 60).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 49).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(left_tight)], 80).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 4).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 30).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 25).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 20).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(right_tight)], 50).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(left_tight)], 39).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 17).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 12).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(left_tight)], 68).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 42).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 53).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 66).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 46).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 43).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(left, close)), side_clearance(right_tight)], 54).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 47).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(left_tight)], 59).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 26).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 34).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 58).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 21).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(right_tight)], 91).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 28).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 65).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 22).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 70).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 63).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 29).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 24).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(left_tight)], 85).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 15).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 83).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 51).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 77).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 67).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 45).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 69).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 48).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(left_tight)], 81).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 11).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 79).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 84).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 44).
