%  Policy learned by pyrelrl for domain module robot.
%  q(RState, Id, Q) and best_r_action(RState, Id); consult after rules.pl and
%  learned.pl, then ask relrl:best_action(Domain, Kind, State, Id, Moves).
:- dynamic robot:q/3, robot:best_r_action/2.
:- multifile robot:q/3, robot:best_r_action/2.

robot:q([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 82, 0.3894948767531602).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 70, 2.1170832107414896).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 89, -0.3505410465833517).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 58, 9.598666665246434).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 57, -3.3776043069115222).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(right, close)), side_clearance(left_tight)], 66, -1.2717266649398475).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 65, -1.2813918255246288).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 80, -0.8411555545297205).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 81, 0.3509600030472771).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 87, -0.34991392579108876).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 86, -0.9162699999999968).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(left_tight)], 62, -0.44223732753568923).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 52, -4.262459277945322).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 53, -9.49056431533467).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 67, -0.843995135074499).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 59, -0.3855854137246414).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 84, -1.4121859657492812).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(left, close)), side_clearance(right_tight)], 54, -0.9524162995820269).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 85, -0.9603635288536785).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 61, -2.4754197454097264).
robot:q([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 60, -0.38013476144479463).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(ahead), route_position(pos(front, close)), side_clearance(left_tight)], 41, 2.6229609785404593).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 6, 12.819322444123838).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 31, 8.257880255424183).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 5, 2.280889044643744).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 36, 3.195831299632783).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 71, 3.1560237762996177).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 63, 1.7634453422527159).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 10, 2.0835252457495894).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 19, 2.1864987327412413).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 56, 0.1504188875622946).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(left, close)), side_clearance(right_tight)], 90, -0.6415390428094065).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 49, 1.3388653927510918).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(left_tight)], 76, 3.1189501790608425).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 4, 4.281531214092979).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 37, 4.1940621157783).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 30, 3.277511748520822).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 25, 8.528410180510319).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 9, 2.9956286933614313).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 20, 2.981865636518608).
robot:q([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(right_tight)], 50, 5.926923087344791).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(left_tight)], 39, 0.5530511964830037).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 2, 3.853844956704057).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 17, 3.75906736132547).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 18, 5.4381323161263495).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 12, 1.0188873192338535).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 35, -0.5956616435794656).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(left_tight)], 88, -0.4157204378799386).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 42, 1.1388917120664743).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 55, -0.8315106454617149).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 68, 0.8726222117668616).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 46, 1.3836517947968126).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 43, 0.3299753171810379).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 47, 0.8828405342307521).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(left_tight)], 73, 0.24892925618346956).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 3, 3.9432435222196847).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 26, 5.357402287916932).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 38, 3.7440437310399335).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 34, 0.19269015756303964).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 69, 0.7633561155705337).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 8, 1.9989677306122136).
robot:q([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 21, 2.390492728425019).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 28, 1.6125865102256445).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 22, 1.7637508135920386).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 23, 2.572660175581156).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 79, 0.73883463555893).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 64, 1.9902882251220426).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 29, 2.038108712367383).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 33, 1.1736844478960595).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 24, 2.9188024185556545).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 1, 2.545272475769385).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 14, 2.1086623268398266).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 15, 3.483979448441856).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 16, 2.0583778065004954).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 75, -0.6055273394881553).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 51, -1.033843005371861).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 78, -0.7041297259693399).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 45, 1.2554504170628755).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 83, -0.7573448558539673).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 48, -0.25379208729390706).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(left_tight)], 72, -0.43751420622259185).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 11, 2.5093045787353923).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 74, -0.6120889535435946).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 77, -0.7205800477176498).
robot:q([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 44, 1.7348779915310104).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 82).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 70).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 89).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 58).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 57).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(right, close)), side_clearance(left_tight)], 66).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 65).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 80).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 81).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 87).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 86).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(left_tight)], 62).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 52).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 53).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 67).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 59).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 84).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(left, close)), side_clearance(right_tight)], 54).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 85).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 61).
robot:best_r_action([free_ahead(blocked), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 60).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(ahead), route_position(pos(front, close)), side_clearance(left_tight)], 41).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 6).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 31).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 36).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 71).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 63).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 19).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 56).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(left, close)), side_clearance(right_tight)], 90).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 49).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(left_tight)], 76).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 4).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 30).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 25).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 9).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(right_tight)], 50).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(left_tight)], 39).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 18).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 12).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(left_tight)], 88).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 42).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 55).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(left_tight)], 68).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 46).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 43).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 47).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(left_tight)], 73).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 26).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 34).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 69).
robot:best_r_action([free_ahead(open), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 21).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 28).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 23).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 79).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 64).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 29).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(far), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 24).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(ok)], 15).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(ahead), route_position(pos(front, close)), side_clearance(right_tight)], 75).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(ok)], 51).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_left, close)), side_clearance(right_tight)], 78).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(front_right, close)), side_clearance(ok)], 45).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(left, close)), side_clearance(ok)], 83).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(off), route_position(pos(right, close)), side_clearance(ok)], 48).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(left_tight)], 72).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(ok)], 11).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(slight_left), route_position(pos(front, close)), side_clearance(right_tight)], 74).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(left_tight)], 77).
robot:best_r_action([free_ahead(tight), goal_reached(false), leader_gap(ok), route_heading(slight_right), route_position(pos(front, close)), side_clearance(ok)], 44).
