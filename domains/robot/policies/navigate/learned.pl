%  r-actions induced by pyrelrl for domain module robot.
%  Consult after the domain's rules.pl; each clause is an ordinary r-action.
:- multifile robot:r_action/4, robot:r_action/5.
:- dynamic robot:r_action/4, robot:r_action/5.

% r-action 1, kind navigate, from trace planner task 0 seed 0 frame 0
robot:(r_action(1, navigate, A, turn_right):-free_ahead(A, open), goal_reached(A, false), route_heading(A, off), route_position(A, pos(right, close)), side_clearance(A, ok)).

% r-action 2, kind navigate, from trace planner task 0 seed 0 frame 1
robot:(r_action(2, navigate, A, turn_right):-free_ahead(A, open), goal_reached(A, false), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, ok)).

% r-action 3, kind navigate, from trace planner task 0 seed 0 frame 4
robot:(r_action(3, navigate, A, go_forward):-free_ahead(A, open), goal_reached(A, false), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, ok)).

% r-action 4, kind navigate, from trace planner task 0 seed 0 frame 16
robot:(r_action(4, navigate, A, go_forward):-free_ahead(A, open), goal_reached(A, false), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 5, kind navigate, from trace planner task 0 seed 0 frame 23
robot:(r_action(5, navigate, A, go_forward):-free_ahead(A, open), goal_reached(A, false), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 6, kind navigate, from trace planner_slow task 1 seed 1 frame 0
robot:(r_action(6, navigate, A, turn_left):-free_ahead(A, open), goal_reached(A, false), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, ok)).

% r-action 7, kind navigate, from trace planner_slow task 1 seed 1 frame 8
robot:(r_action(7, navigate, A, go_forward):-free_ahead(A, open), goal_reached(A, false), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, ok)).

% r-action 8, kind navigate, from trace planner_slow task 1 seed 1 frame 25
robot:(r_action(8, navigate, A, go_forward):-free_ahead(A, open), goal_reached(A, false), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 9, kind navigate, from trace planner_fast task 2 seed 2 frame 35
robot:(r_action(9, navigate, A, go_forward):-free_ahead(A, open), goal_reached(A, false), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, left_tight)).

% r-action 10, kind navigate, from trace planner_noisy task 3 seed 3 frame 7
robot:(r_action(10, navigate, A, turn_left):-free_ahead(A, open), goal_reached(A, false), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, ok)).

% r-action 11, kind navigate, from trace planner_noisy task 3 seed 3 frame 33
robot:(r_action(11, navigate, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 12, kind navigate, from trace planner_noisy task 3 seed 3 frame 35
robot:(r_action(12, navigate, A, turn_right):-free_ahead(A, tight), goal_reached(A, false), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 13, kind navigate, from trace planner_noisy task 3 seed 3 frame 100
robot:(r_action(13, navigate, A, turn_right):-free_ahead(A, open), goal_reached(A, false), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 14, kind navigate, from trace planner_noisy task 3 seed 3 frame 167
robot:(r_action(14, navigate, A, turn_left):-free_ahead(A, open), goal_reached(A, false), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 15, kind navigate, from trace planner_noisy task 3 seed 3 frame 171
robot:(r_action(15, navigate, A, turn_right):-free_ahead(A, open), goal_reached(A, false), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 16, kind navigate, from trace planner_noisy task 3 seed 3 frame 293
robot:(r_action(16, navigate, A, turn_right):-free_ahead(A, tight), goal_reached(A, false), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, ok)).

% r-action 17, kind navigate, from trace planner_noisy task 3 seed 3 frame 294
robot:(r_action(17, navigate, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, ok)).

% r-action 18, kind navigate, from trace planner_noisy task 3 seed 3 frame 311
robot:(r_action(18, navigate, A, go_forward):-free_ahead(A, open), goal_reached(A, false), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, left_tight)).

% r-action 19, kind navigate, from trace planner_noisy task 3 seed 3 frame 314
robot:(r_action(19, navigate, A, turn_right):-free_ahead(A, open), goal_reached(A, false), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, left_tight)).

% r-action 20, kind navigate, from trace planner task 4 seed 4 frame 0
robot:(r_action(20, navigate, A, turn_right):-free_ahead(A, tight), goal_reached(A, false), route_heading(A, off), route_position(A, pos(right, close)), side_clearance(A, ok)).

% r-action 21, kind navigate, from trace planner_slow task 5 seed 5 frame 0
robot:(r_action(21, navigate, A, turn_left):-free_ahead(A, open), goal_reached(A, false), route_heading(A, off), route_position(A, pos(left, close)), side_clearance(A, ok)).

% r-action 22, kind navigate, from trace planner_fast task 6 seed 6 frame 0
robot:(r_action(22, navigate, A, turn_left):-free_ahead(A, open), goal_reached(A, false), route_heading(A, off), route_position(A, pos(back_left, close)), side_clearance(A, ok)).

% r-action 23, kind navigate, from trace planner_fast task 6 seed 6 frame 5
robot:(r_action(23, navigate, A, turn_left):-free_ahead(A, tight), goal_reached(A, false), route_heading(A, off), route_position(A, pos(left, close)), side_clearance(A, ok)).

% r-action 24, kind navigate, from trace planner_fast task 6 seed 6 frame 7
robot:(r_action(24, navigate, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), route_heading(A, off), route_position(A, pos(left, close)), side_clearance(A, ok)).

% r-action 25, kind navigate, from trace planner_fast task 6 seed 6 frame 10
robot:(r_action(25, navigate, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, ok)).

% r-action 26, kind navigate, from trace planner_fast task 6 seed 6 frame 21
robot:(r_action(26, navigate, A, go_forward):-free_ahead(A, open), goal_reached(A, false), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, right_tight)).

% r-action 27, kind navigate, from trace planner_fast task 6 seed 6 frame 25
robot:(r_action(27, navigate, A, go_forward):-free_ahead(A, open), goal_reached(A, false), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, right_tight)).

% r-action 28, kind navigate, from trace planner_noisy task 7 seed 7 frame 51
robot:(r_action(28, navigate, A, turn_left):-free_ahead(A, open), goal_reached(A, false), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 29, kind navigate, from trace planner_noisy task 7 seed 7 frame 57
robot:(r_action(29, navigate, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 30, kind navigate, from trace planner_noisy task 7 seed 7 frame 79
robot:(r_action(30, navigate, A, go_forward):-free_ahead(A, open), goal_reached(A, false), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, right_tight)).

% r-action 31, kind navigate, from trace planner_fast task 0 seed 10 frame 0
robot:(r_action(31, navigate, A, go_forward):-free_ahead(A, open), goal_reached(A, false), route_heading(A, off), route_position(A, pos(right, close)), side_clearance(A, ok)).

% r-action 32, kind navigate, from trace planner_fast task 4 seed 14 frame 2
robot:(r_action(32, navigate, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), route_heading(A, off), route_position(A, pos(right, close)), side_clearance(A, ok)).

% r-action 33, kind navigate, from training episode 1 step 16
robot:(r_action(33, navigate, A, turn_left):-free_ahead(A, tight), goal_reached(A, false), route_heading(A, off), route_position(A, pos(back_left, close)), side_clearance(A, ok)).

% r-action 34, kind navigate, from training episode 1 step 27
robot:(r_action(34, navigate, A, turn_left):-free_ahead(A, blocked), goal_reached(A, false), route_heading(A, off), route_position(A, pos(left, close)), side_clearance(A, ok)).

% r-action 35, kind navigate, from training episode 1 step 484
robot:(r_action(35, navigate, A, turn_right):-free_ahead(A, blocked), goal_reached(A, false), route_heading(A, off), route_position(A, pos(right, close)), side_clearance(A, ok)).

% r-action 36, kind navigate, from training episode 1 step 492
robot:(r_action(36, navigate, A, turn_right):-free_ahead(A, blocked), goal_reached(A, false), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, ok)).

% r-action 37, kind navigate, from training episode 1 step 501
robot:(r_action(37, navigate, A, turn_right):-free_ahead(A, blocked), goal_reached(A, false), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 38, kind navigate, from training episode 1 step 502
robot:(r_action(38, navigate, A, turn_right):-free_ahead(A, blocked), goal_reached(A, false), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, left_tight)).

% r-action 39, kind navigate, from training episode 4 step 146
robot:(r_action(39, navigate, A, turn_left):-free_ahead(A, blocked), goal_reached(A, false), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, ok)).

% r-action 40, kind navigate, from training episode 4 step 156
robot:(r_action(40, navigate, A, turn_left):-free_ahead(A, blocked), goal_reached(A, false), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, ok)).

% r-action 41, kind navigate, from training episode 4 step 171
robot:(r_action(41, navigate, A, go_forward):-free_ahead(A, open), goal_reached(A, false), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, right_tight)).

% r-action 42, kind navigate, from training episode 7 step 87
robot:(r_action(42, navigate, A, turn_left):-free_ahead(A, blocked), goal_reached(A, false), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, right_tight)).

% r-action 43, kind navigate, from training episode 7 step 192
robot:(r_action(43, navigate, A, turn_right):-free_ahead(A, open), goal_reached(A, false), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, left_tight)).

% r-action 44, kind navigate, from training episode 9 step 283
robot:(r_action(44, navigate, A, turn_right):-free_ahead(A, open), goal_reached(A, false), route_heading(A, off), route_position(A, pos(right, close)), side_clearance(A, left_tight)).

% r-action 45, kind navigate, from training episode 10 step 72
robot:(r_action(45, navigate, A, go_forward):-free_ahead(A, open), goal_reached(A, false), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, left_tight)).

% r-action 46, kind navigate, from training episode 10 step 75
robot:(r_action(46, navigate, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), route_heading(A, slight_left), route_position(A, pos(front, close)), side_clearance(A, left_tight)).

% r-action 47, kind navigate, from training episode 10 step 77
robot:(r_action(47, navigate, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, left_tight)).

% r-action 48, kind navigate, from training episode 17 step 81
robot:(r_action(48, navigate, A, go_forward):-free_ahead(A, open), goal_reached(A, false), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, left_tight)).

% r-action 49, kind navigate, from training episode 18 step 749
robot:(r_action(49, navigate, A, turn_left):-free_ahead(A, blocked), goal_reached(A, false), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, right_tight)).

% r-action 50, kind navigate, from training episode 18 step 751
robot:(r_action(50, navigate, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), route_heading(A, off), route_position(A, pos(front_left, close)), side_clearance(A, right_tight)).

% r-action 51, kind navigate, from training episode 20 step 96
robot:(r_action(51, navigate, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, right_tight)).

% r-action 52, kind navigate, from training episode 20 step 99
robot:(r_action(52, navigate, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, right_tight)).

% r-action 53, kind navigate, from training episode 20 step 102
robot:(r_action(53, navigate, A, go_forward):-free_ahead(A, open), goal_reached(A, false), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, right_tight)).

% r-action 54, kind navigate, from training episode 23 step 499
robot:(r_action(54, navigate, A, turn_left):-free_ahead(A, open), goal_reached(A, false), route_heading(A, off), route_position(A, pos(left, close)), side_clearance(A, right_tight)).

% r-action 55, kind navigate, from training episode 24 step 95
robot:(r_action(55, navigate, A, turn_right):-free_ahead(A, blocked), goal_reached(A, false), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, left_tight)).

% r-action 56, kind navigate, from training episode 25 step 38
robot:(r_action(56, navigate, A, go_forward):-free_ahead(A, tight), goal_reached(A, false), route_heading(A, off), route_position(A, pos(front_right, close)), side_clearance(A, left_tight)).

% r-action 57, kind navigate, from training episode 26 step 42
robot:(r_action(57, navigate, A, turn_right):-free_ahead(A, open), goal_reached(A, false), route_heading(A, off), route_position(A, pos(back_right, close)), side_clearance(A, ok)).

% r-action 58, kind navigate, from training episode 28 step 95
robot:(r_action(58, navigate, A, turn_left):-free_ahead(A, blocked), goal_reached(A, false), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, right_tight)).

% r-action 59, kind navigate, from training episode 52 step 85
robot:(r_action(59, navigate, A, turn_left):-free_ahead(A, blocked), goal_reached(A, false), route_heading(A, off), route_position(A, pos(back_left, close)), side_clearance(A, ok)).

% r-action 60, kind navigate, from training episode 52 step 114
robot:(r_action(60, navigate, A, turn_left):-free_ahead(A, blocked), goal_reached(A, false), route_heading(A, slight_right), route_position(A, pos(front, close)), side_clearance(A, right_tight)).

% r-action 61, kind navigate, from training episode 62 step 39
robot:(r_action(61, navigate, A, turn_left):-free_ahead(A, blocked), goal_reached(A, false), route_heading(A, off), route_position(A, pos(left, close)), side_clearance(A, right_tight)).

% r-action 62, kind navigate, from training episode 73 step 470
robot:(r_action(62, navigate, A, turn_right):-free_ahead(A, blocked), goal_reached(A, false), route_heading(A, ahead), route_position(A, pos(front, close)), side_clearance(A, left_tight)).
