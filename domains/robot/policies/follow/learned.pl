%  r-actions induced by pyrelrl for domain module robot.
%  Consult after the domain's rules.pl; each clause is an ordinary r-action.
:- multifile robot:r_action/4, robot:r_action/5.
:- dynamic robot:r_action/4, robot:r_action/5.

% r-action 1, kind follow, from trace planner task 10 seed 0 frame 0
robot:(r_action(1, follow, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, ok), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 2, kind follow, from trace planner task 10 seed 0 frame 5
robot:(r_action(2, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 3, kind follow, from trace planner task 10 seed 0 frame 45
robot:(r_action(3, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 4, kind follow, from trace planner task 10 seed 0 frame 63
robot:(r_action(4, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, far), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 5, kind follow, from trace planner task 10 seed 0 frame 73
robot:(r_action(5, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, far), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, ok)).

% r-action 6, kind follow, from trace planner task 10 seed 0 frame 99
robot:(r_action(6, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, far), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 7, kind follow, from trace planner task 10 seed 0 frame 155
robot:(r_action(7, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, true), leader_gap(A, far), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, ok)).

% r-action 8, kind follow, from trace planner_slow task 11 seed 1 frame 55
robot:(r_action(8, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 9, kind follow, from trace planner_slow task 11 seed 1 frame 64
robot:(r_action(9, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, far), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 10, kind follow, from trace planner_slow task 11 seed 1 frame 69
robot:(r_action(10, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, far), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, ok)).

% r-action 11, kind follow, from trace planner_fast task 12 seed 2 frame 66
robot:(r_action(11, follow, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, ok), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 12, kind follow, from trace planner_fast task 12 seed 2 frame 94
robot:(r_action(12, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, right_tight)).

% r-action 13, kind follow, from trace planner_fast task 12 seed 2 frame 258
robot:(r_action(13, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, true), leader_gap(A, far), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 14, kind follow, from trace planner_noisy task 13 seed 3 frame 1
robot:(r_action(14, follow, A, turn_right):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, ok), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 15, kind follow, from trace planner_noisy task 13 seed 3 frame 4
robot:(r_action(15, follow, A, go_back):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, ok), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 16, kind follow, from trace planner_noisy task 13 seed 3 frame 5
robot:(r_action(16, follow, A, turn_left):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, ok), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 17, kind follow, from trace planner_noisy task 13 seed 3 frame 11
robot:(r_action(17, follow, A, turn_left):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 18, kind follow, from trace planner_noisy task 13 seed 3 frame 20
robot:(r_action(18, follow, A, turn_right):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 19, kind follow, from trace planner_noisy task 13 seed 3 frame 57
robot:(r_action(19, follow, A, turn_right):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, far), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, ok)).

% r-action 20, kind follow, from trace planner_noisy task 13 seed 3 frame 61
robot:(r_action(20, follow, A, turn_right):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, far), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 21, kind follow, from trace planner_noisy task 13 seed 3 frame 157
robot:(r_action(21, follow, A, turn_right):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 22, kind follow, from trace planner_noisy task 13 seed 3 frame 181
robot:(r_action(22, follow, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, far), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, ok)).

% r-action 23, kind follow, from trace planner_noisy task 13 seed 3 frame 183
robot:(r_action(23, follow, A, turn_right):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, far), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, ok)).

% r-action 24, kind follow, from trace planner_noisy task 13 seed 3 frame 186
robot:(r_action(24, follow, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, far), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 25, kind follow, from trace planner_noisy task 13 seed 3 frame 199
robot:(r_action(25, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, far), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, left_tight)).

% r-action 26, kind follow, from trace planner_noisy task 13 seed 3 frame 272
robot:(r_action(26, follow, A, turn_left):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 27, kind follow, from trace planner_noisy task 13 seed 3 frame 275
robot:(r_action(27, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, true), leader_gap(A, ok), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 28, kind follow, from trace planner task 14 seed 4 frame 238
robot:(r_action(28, follow, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, far), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, ok)).

% r-action 29, kind follow, from trace planner task 14 seed 4 frame 245
robot:(r_action(29, follow, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, far), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 30, kind follow, from trace planner task 14 seed 4 frame 257
robot:(r_action(30, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, far), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, right_tight)).

% r-action 31, kind follow, from trace planner task 14 seed 4 frame 260
robot:(r_action(31, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, far), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, right_tight)).

% r-action 32, kind follow, from trace planner_fast task 16 seed 6 frame 406
robot:(r_action(32, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, true), leader_gap(A, far), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 33, kind follow, from trace planner_noisy task 17 seed 7 frame 83
robot:(r_action(33, follow, A, turn_left):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, far), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 34, kind follow, from trace planner_noisy task 17 seed 7 frame 99
robot:(r_action(34, follow, A, turn_left):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, right_tight)).

% r-action 35, kind follow, from trace planner_noisy task 17 seed 7 frame 103
robot:(r_action(35, follow, A, turn_right):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, right_tight)).

% r-action 36, kind follow, from trace planner_noisy task 17 seed 7 frame 120
robot:(r_action(36, follow, A, turn_left):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, far), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, ok)).

% r-action 37, kind follow, from trace planner_noisy task 17 seed 7 frame 145
robot:(r_action(37, follow, A, turn_left):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, far), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 38, kind follow, from trace planner_noisy task 17 seed 7 frame 393
robot:(r_action(38, follow, A, turn_right):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 39, kind follow, from trace planner task 18 seed 8 frame 117
robot:(r_action(39, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, left_tight)).

% r-action 40, kind follow, from trace planner_noisy task 11 seed 11 frame 121
robot:(r_action(40, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, true), leader_gap(A, far), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 41, kind follow, from trace planner_slow task 13 seed 13 frame 240
robot:(r_action(41, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, far), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, left_tight)).

% r-action 42, kind follow, from training episode 0 step 50
robot:(r_action(42, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, ok)).

% r-action 43, kind follow, from training episode 0 step 66
robot:(r_action(43, follow, A, turn_left):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, off), route_position(A, pos(left, close)), side_clearance(A, ok)).

% r-action 44, kind follow, from training episode 1 step 51
robot:(r_action(44, follow, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, ok), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 45, kind follow, from training episode 2 step 38
robot:(r_action(45, follow, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, ok), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, ok)).

% r-action 46, kind follow, from training episode 2 step 40
robot:(r_action(46, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, ok)).

% r-action 47, kind follow, from training episode 2 step 59
robot:(r_action(47, follow, A, turn_right):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, off), route_position(A, pos(right, close)), side_clearance(A, ok)).

% r-action 48, kind follow, from training episode 2 step 66
robot:(r_action(48, follow, A, turn_right):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, ok), route_heading(A, off), route_position(A, pos(right, close)), side_clearance(A, ok)).

% r-action 49, kind follow, from training episode 2 step 84
robot:(r_action(49, follow, A, turn_right):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, far), route_heading(A, off), route_position(A, pos(right, close)), side_clearance(A, ok)).

% r-action 50, kind follow, from training episode 2 step 227
robot:(r_action(50, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, far), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, right_tight)).

% r-action 51, kind follow, from training episode 3 step 70
robot:(r_action(51, follow, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, ok), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, ok)).

% r-action 52, kind follow, from training episode 3 step 80
robot:(r_action(52, follow, A, turn_left):-free_ahead(A, blocked), goal_reached(A, false), leader_gap(A, ok), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, ok)).

% r-action 53, kind follow, from training episode 3 step 85
robot:(r_action(53, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, right_tight)).

% r-action 54, kind follow, from training episode 3 step 97
robot:(r_action(54, follow, A, turn_left):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, off), route_position(A, pos(left, close)), side_clearance(A, right_tight)).

% r-action 55, kind follow, from training episode 4 step 99
robot:(r_action(55, follow, A, turn_right):-free_ahead(A, blocked), goal_reached(A, false), leader_gap(A, ok), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, ok)).

% r-action 56, kind follow, from training episode 4 step 109
robot:(r_action(56, follow, A, turn_right):-free_ahead(A, blocked), goal_reached(A, false), leader_gap(A, ok), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 57, kind follow, from training episode 4 step 110
robot:(r_action(57, follow, A, turn_right):-free_ahead(A, blocked), goal_reached(A, false), leader_gap(A, ok), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, left_tight)).

% r-action 58, kind follow, from training episode 4 step 111
robot:(r_action(58, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, left_tight)).

% r-action 59, kind follow, from training episode 4 step 123
robot:(r_action(59, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, left_tight)).

% r-action 60, kind follow, from training episode 4 step 145
robot:(r_action(60, follow, A, turn_left):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, far), route_heading(A, off), route_position(A, pos(left, close)), side_clearance(A, ok)).

% r-action 61, kind follow, from training episode 5 step 210
robot:(r_action(61, follow, A, turn_right):-free_ahead(A, blocked), goal_reached(A, false), leader_gap(A, far), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, ok)).

% r-action 62, kind follow, from training episode 5 step 218
robot:(r_action(62, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, far), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, left_tight)).

% r-action 63, kind follow, from training episode 6 step 134
robot:(r_action(63, follow, A, turn_right):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, far), route_heading(A, off), route_position(A, pos(right, close)), side_clearance(A, ok)).

% r-action 64, kind follow, from training episode 6 step 151
robot:(r_action(64, follow, A, turn_right):-free_ahead(A, blocked), goal_reached(A, false), leader_gap(A, far), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, left_tight)).

% r-action 65, kind follow, from training episode 6 step 153
robot:(r_action(65, follow, A, turn_right):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, far), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, left_tight)).

% r-action 66, kind follow, from training episode 6 step 214
robot:(r_action(66, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, left_tight)).

% r-action 67, kind follow, from training episode 6 step 222
robot:(r_action(67, follow, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, ok), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, left_tight)).

% r-action 68, kind follow, from training episode 6 step 242
robot:(r_action(68, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, left_tight)).

% r-action 69, kind follow, from training episode 6 step 258
robot:(r_action(69, follow, A, turn_left):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, ok), route_heading(A, off), route_position(A, pos(left, close)), side_clearance(A, ok)).

% r-action 70, kind follow, from training episode 6 step 260
robot:(r_action(70, follow, A, turn_left):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, far), route_heading(A, off), route_position(A, pos(left, close)), side_clearance(A, ok)).

% r-action 71, kind follow, from training episode 6 step 274
robot:(r_action(71, follow, A, turn_left):-free_ahead(A, blocked), goal_reached(A, false), leader_gap(A, far), route_heading(A, off), route_position(A, pos(left, close)), side_clearance(A, ok)).

% r-action 72, kind follow, from training episode 6 step 275
robot:(r_action(72, follow, A, turn_left):-free_ahead(A, blocked), goal_reached(A, false), leader_gap(A, far), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, ok)).

% r-action 73, kind follow, from training episode 6 step 283
robot:(r_action(73, follow, A, turn_left):-free_ahead(A, blocked), goal_reached(A, false), leader_gap(A, far), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, right_tight)).

% r-action 74, kind follow, from training episode 6 step 284
robot:(r_action(74, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, far), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, right_tight)).

% r-action 75, kind follow, from training episode 7 step 112
robot:(r_action(75, follow, A, turn_left):-free_ahead(A, blocked), goal_reached(A, false), leader_gap(A, far), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, right_tight)).

% r-action 76, kind follow, from training episode 7 step 473
robot:(r_action(76, follow, A, turn_left):-free_ahead(A, blocked), goal_reached(A, false), leader_gap(A, far), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 77, kind follow, from training episode 9 step 57
robot:(r_action(77, follow, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, ok), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, right_tight)).

% r-action 78, kind follow, from training episode 9 step 64
robot:(r_action(78, follow, A, turn_left):-free_ahead(A, blocked), goal_reached(A, false), leader_gap(A, ok), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, right_tight)).

% r-action 79, kind follow, from training episode 9 step 66
robot:(r_action(79, follow, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, ok), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, right_tight)).

% r-action 80, kind follow, from training episode 12 step 275
robot:(r_action(80, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, far), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, left_tight)).

% r-action 81, kind follow, from training episode 17 step 77
robot:(r_action(81, follow, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, ok), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, left_tight)).

% r-action 82, kind follow, from training episode 18 step 58
robot:(r_action(82, follow, A, turn_left):-free_ahead(A, blocked), goal_reached(A, false), leader_gap(A, ok), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, right_tight)).

% r-action 83, kind follow, from training episode 21 step 35
robot:(r_action(83, follow, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, ok), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, right_tight)).

% r-action 84, kind follow, from training episode 25 step 99
robot:(r_action(84, follow, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, ok), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, left_tight)).

% r-action 85, kind follow, from training episode 30 step 79
robot:(r_action(85, follow, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), leader_gap(A, ok), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, left_tight)).

% r-action 86, kind follow, from training episode 32 step 206
robot:(r_action(86, follow, A, turn_right):-free_ahead(A, blocked), goal_reached(A, false), leader_gap(A, ok), route_heading(A, off), route_position(A, pos(right, close)), side_clearance(A, ok)).

% r-action 87, kind follow, from training episode 32 step 212
robot:(r_action(87, follow, A, turn_right):-free_ahead(A, blocked), goal_reached(A, false), leader_gap(A, ok), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, left_tight)).

% r-action 88, kind follow, from training episode 46 step 72
robot:(r_action(88, follow, A, turn_left):-free_ahead(A, blocked), goal_reached(A, false), leader_gap(A, ok), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 89, kind follow, from training episode 46 step 74
robot:(r_action(89, follow, A, turn_left):-free_ahead(A, blocked), goal_reached(A, false), leader_gap(A, ok), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 90, kind follow, from training episode 49 step 131
robot:(r_action(90, follow, A, turn_right):-free_ahead(A, blocked), goal_reached(A, false), leader_gap(A, far), route_heading(A, off), route_position(A, pos(right, close)), side_clearance(A, ok)).

% r-action 91, kind follow, from training episode 66 step 75
robot:(r_action(91, follow, A, go_forward):-free_ahead(A, open), goal_reached(A, false), leader_gap(A, ok), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, right_tight)).

% r-action 92, kind follow, from training episode 85 step 218
robot:(r_action(92, follow, A, turn_right):-free_ahead(A, blocked), goal_reached(A, false), leader_gap(A, far), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, left_tight)).
