%  Policy learned by pyrelrl for domain module robot.
%  q(RState, Id, Q) and best_r_action(RState, Id); consult after rules.pl and
%  learned.pl, then ask relrl:best_action(Domain, Kind, State, Id, Moves).
:- dynamic robot:q/3, robot:best_r_action/2.
:- multifile robot:q/3, robot:best_r_action/2.

robot:q([free_ahead(blocked), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 50, -4.0503934544).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(back_left, close)), side_clearance(ok)], 56, -0.23338585212051763).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 39, -0.4166528049287833).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 40, 4.319702640078041).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 53, 0.030688791095099782).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 36, -0.20512764556206095).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 34, 1.0020639265130298).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(right_tight)], 44, -0.3518494101934031).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 35, -0.8655753712900438).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 41, -0.8042432349839115).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 38, -1.4856553363640865).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 37, -0.8993961343883705).
robot:q([free_ahead(blocked), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(right_tight)], 57, -0.7660190966506277).
robot:q([free_ahead(open), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(left_tight)], 9, 3.6257434507559325).
robot:q([free_ahead(open), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 5, 2.1150375978441827).
robot:q([free_ahead(open), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 14, 2.0786024817870876).
robot:q([free_ahead(open), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 15, 2.2195753761301664).
robot:q([free_ahead(open), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 30, 2.7840006571579923).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(back_left, close)), side_clearance(ok)], 22, 0.6933557638656359).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(back_right, close)), side_clearance(ok)], 46, 1.1854931463929956).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(left_tight)], 47, 1.208791690447437).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 6, 1.1887823535057327).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 7, 1.3432583028667677).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 26, 10.542719230828785).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 42, 3.0715227505095974).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 2, 4.802604358545382).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 3, 2.4772788922329187).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 10, 2.4351149537689096).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 21, 1.2736305019503107).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(right_tight)], 54, 5.773330346517986).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(left_tight)], 49, 0.4892332106541458).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 1, 12.007644435851095).
robot:q([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 31, 1.9316186051862347).
robot:q([free_ahead(open), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(left_tight)], 43, 3.3291163957988688).
robot:q([free_ahead(open), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 8, 12.203224470938194).
robot:q([free_ahead(open), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 28, 2.3836482031236716).
robot:q([free_ahead(open), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 27, 3.1634810463594984).
robot:q([free_ahead(open), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 18, 3.0432843692638665).
robot:q([free_ahead(open), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 19, 1.5181561760240543).
robot:q([free_ahead(open), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 4, 2.6737690160427645).
robot:q([free_ahead(open), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 13, 2.626051539243324).
robot:q([free_ahead(open), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(right_tight)], 51, 1.1934702153682595).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(back_left, close)), side_clearance(ok)], 33, -0.20596252151306038).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(left_tight)], 48, -0.3609444855430718).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 25, 1.1692976281488254).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 45, 8.324831004729463).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 16, 5.313460049187316).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 17, 1.4803614378038508).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 23, -0.27316567262247954).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 24, 0.7013337341896533).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(left_tight)], 55, -0.787994952133433).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 20, 2.343687045409479).
robot:q([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 32, 0.5262491125509112).
robot:q([free_ahead(tight), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(left_tight)], 52, -0.8830850358900062).
robot:q([free_ahead(tight), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 29, 1.1577262615275088).
robot:q([free_ahead(tight), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 11, 2.762878779798868).
robot:q([free_ahead(tight), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 12, 1.6052707263866055).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 50).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(back_left, close)), side_clearance(ok)], 56).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 39).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 40).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 53).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 36).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 34).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(right_tight)], 44).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 35).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 41).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 38).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 37).
robot:best_r_action([free_ahead(blocked), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(right_tight)], 57).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(left_tight)], 9).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 15).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 30).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(back_left, close)), side_clearance(ok)], 22).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(back_right, close)), side_clearance(ok)], 46).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(left_tight)], 47).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 7).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 26).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 42).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 2).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 21).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(right_tight)], 54).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(left_tight)], 49).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 1).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(left_tight)], 43).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 8).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 27).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 18).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 4).
robot:best_r_action([free_ahead(open), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(right_tight)], 51).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(back_left, close)), side_clearance(ok)], 33).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(left_tight)], 48).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 25).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 45).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 16).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 24).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(left_tight)], 55).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 20).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(left_tight)], 52).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 29).
robot:best_r_action([free_ahead(tight), goal_reached(false), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 11).
