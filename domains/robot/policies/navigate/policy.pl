%  Policy learned by pyrelrl for domain module robot: q(RState, Id, Q),
%  q_default(Kind, Q) for pairs never learned, best_r_action(RState, Id).
%  Consult load.pl, then ask relrl:best_action(Module, Kind, State, Id, Moves).
:- dynamic robot:q/3, robot:q_default/2, robot:best_r_action/2.
:- multifile robot:q/3, robot:q_default/2, robot:best_r_action/2.

robot:q_default(navigate, -1.0).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(left_tight)], 62, -0.7449760026502479).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 58, -0.6598529431362847).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(back_left, close)), side_clearance(ok)], 59, -0.2591188446356061).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 39, 1.9928543122304176).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 49, 6.518170396951743).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 55, -0.062486452502455936).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 36, 1.2894137267728527).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 34, 1.6459903363886266).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(right_tight)], 61, -0.48741200239228044).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 35, -0.6620662206913798).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 40, 1.1602630824746354).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 42, 0.11608249170473131).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 38, 0.9279579790585577).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 37, 0.8345794380020971).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(right_tight)], 60, -0.9352415111496726).
robot:q([free_ahead(open), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(left_tight)], 9, 1.9651047219898332).
robot:q([free_ahead(open), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 5, 11.870921852562823).
robot:q([free_ahead(open), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 14, 1.8960229525191064).
robot:q([free_ahead(open), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 15, 2.032077887489713).
robot:q([free_ahead(open), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 30, 3.1772307479071973).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(back_left, close)), side_clearance(ok)], 22, 1.7893714819007107).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(back_right, close)), side_clearance(ok)], 57, 2.972051513204813).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(left_tight)], 48, 1.2236825558090434).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 6, 2.4071618205134326).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 7, 1.8506813329843481).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 26, 3.1089220028690296).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 43, 4.335470664772495).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 2, 4.143659622670795).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 3, 4.1752002902121665).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 10, 4.141927944972995).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(right_tight)], 53, -0.7520701209171158).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 21, 1.5228623442337244).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(right_tight)], 54, 0.8743304015231547).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(left_tight)], 44, 0.7173855945150223).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 1, 4.948752141234642).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 31, 3.3136814241244865).
robot:q([free_ahead(open), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(left_tight)], 45, 1.5032763831667872).
robot:q([free_ahead(open), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 8, 2.360240508027584).
robot:q([free_ahead(open), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 28, 2.357908878084686).
robot:q([free_ahead(open), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 27, 4.390849482402259).
robot:q([free_ahead(open), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 18, 2.867413026324554).
robot:q([free_ahead(open), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 19, 2.296878363681947).
robot:q([free_ahead(open), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 4, 3.9070871835458387).
robot:q([free_ahead(open), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 13, 2.036203643688151).
robot:q([free_ahead(open), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(right_tight)], 41, 2.4908754522801226).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(back_left, close)), side_clearance(ok)], 33, -0.21429198594155954).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(left_tight)], 47, 0.4139622652900574).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 25, 1.8050863611195629).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 50, 6.605755603952488).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 56, 0.06939375251667577).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 16, 7.607359101121713).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 17, 1.7889900774012024).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(right_tight)], 52, -0.31402317537898966).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 23, 1.6195256292675178).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 24, 0.18535581109583207).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 20, 4.0441748544760205).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 32, 0.920109420995434).
robot:q([free_ahead(tight), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(left_tight)], 46, -0.9700000000000001).
robot:q([free_ahead(tight), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 29, 1.8289072437370475).
robot:q([free_ahead(tight), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 11, 2.652881374846432).
robot:q([free_ahead(tight), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 12, 2.921199289062385).
robot:q([free_ahead(tight), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(right_tight)], 51, -0.3232672566959325).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(left_tight)], 62).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 58).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(back_left, close)), side_clearance(ok)], 59).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 39).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 49).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 55).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 36).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 34).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(right_tight)], 61).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 35).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 40).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 42).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 38).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 37).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(right_tight)], 60).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(left_tight)], 9).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 5).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 30).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(back_left, close)), side_clearance(ok)], 22).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(back_right, close)), side_clearance(ok)], 57).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(left_tight)], 48).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 6).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 26).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 43).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 3).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(right_tight)], 53).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 21).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(right_tight)], 54).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(left_tight)], 44).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 1).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(left_tight)], 45).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 8).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 27).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 18).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 4).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(right_tight)], 41).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(back_left, close)), side_clearance(ok)], 33).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(left_tight)], 47).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 25).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 50).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 56).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 16).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(right_tight)], 52).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 23).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 20).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(left_tight)], 46).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 29).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 12).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(right_tight)], 51).
