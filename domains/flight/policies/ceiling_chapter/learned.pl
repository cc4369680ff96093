%  r-actions induced by pyrelrl for domain module flight.
%  Consult after the domain's rules.pl; each clause is an ordinary r-action.
:- multifile flight:r_action/4, flight:r_action/5.
:- dynamic flight:r_action/4, flight:r_action/5.

% r-action 1, kind al, generated (all r-actions)
flight:(r_action(1, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 2, kind al, generated (all r-actions)
flight:(r_action(2, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 3, kind al, generated (all r-actions)
flight:(r_action(3, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 4, kind al, generated (all r-actions)
flight:(r_action(4, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 5, kind al, generated (all r-actions)
flight:(r_action(5, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 6, kind al, generated (all r-actions)
flight:(r_action(6, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 7, kind al, generated (all r-actions)
flight:(r_action(7, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 8, kind al, generated (all r-actions)
flight:(r_action(8, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 9, kind al, generated (all r-actions)
flight:(r_action(9, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 10, kind al, generated (all r-actions)
flight:(r_action(10, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 11, kind al, generated (all r-actions)
flight:(r_action(11, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 12, kind al, generated (all r-actions)
flight:(r_action(12, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 13, kind al, generated (all r-actions)
flight:(r_action(13, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 14, kind al, generated (all r-actions)
flight:(r_action(14, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 15, kind al, generated (all r-actions)
flight:(r_action(15, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 16, kind al, generated (all r-actions)
flight:(r_action(16, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 17, kind al, generated (all r-actions)
flight:(r_action(17, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 18, kind al, generated (all r-actions)
flight:(r_action(18, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 19, kind al, generated (all r-actions)
flight:(r_action(19, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 20, kind al, generated (all r-actions)
flight:(r_action(20, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 21, kind al, generated (all r-actions)
flight:(r_action(21, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 22, kind al, generated (all r-actions)
flight:(r_action(22, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 23, kind al, generated (all r-actions)
flight:(r_action(23, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 24, kind al, generated (all r-actions)
flight:(r_action(24, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 25, kind al, generated (all r-actions)
flight:(r_action(25, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 26, kind al, generated (all r-actions)
flight:(r_action(26, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 27, kind al, generated (all r-actions)
flight:(r_action(27, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 28, kind al, generated (all r-actions)
flight:(r_action(28, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 29, kind al, generated (all r-actions)
flight:(r_action(29, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 30, kind al, generated (all r-actions)
flight:(r_action(30, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 31, kind al, generated (all r-actions)
flight:(r_action(31, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 32, kind al, generated (all r-actions)
flight:(r_action(32, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 33, kind al, generated (all r-actions)
flight:(r_action(33, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 34, kind al, generated (all r-actions)
flight:(r_action(34, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 35, kind al, generated (all r-actions)
flight:(r_action(35, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 36, kind al, generated (all r-actions)
flight:(r_action(36, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 37, kind al, generated (all r-actions)
flight:(r_action(37, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 38, kind al, generated (all r-actions)
flight:(r_action(38, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 39, kind al, generated (all r-actions)
flight:(r_action(39, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 40, kind al, generated (all r-actions)
flight:(r_action(40, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 41, kind al, generated (all r-actions)
flight:(r_action(41, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 42, kind al, generated (all r-actions)
flight:(r_action(42, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 43, kind al, generated (all r-actions)
flight:(r_action(43, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 44, kind al, generated (all r-actions)
flight:(r_action(44, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 45, kind al, generated (all r-actions)
flight:(r_action(45, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 46, kind al, generated (all r-actions)
flight:(r_action(46, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 47, kind al, generated (all r-actions)
flight:(r_action(47, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 48, kind al, generated (all r-actions)
flight:(r_action(48, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 49, kind al, generated (all r-actions)
flight:(r_action(49, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 50, kind al, generated (all r-actions)
flight:(r_action(50, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 51, kind al, generated (all r-actions)
flight:(r_action(51, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 52, kind al, generated (all r-actions)
flight:(r_action(52, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 53, kind al, generated (all r-actions)
flight:(r_action(53, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 54, kind al, generated (all r-actions)
flight:(r_action(54, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 55, kind al, generated (all r-actions)
flight:(r_action(55, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 56, kind al, generated (all r-actions)
flight:(r_action(56, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 57, kind al, generated (all r-actions)
flight:(r_action(57, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 58, kind al, generated (all r-actions)
flight:(r_action(58, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 59, kind al, generated (all r-actions)
flight:(r_action(59, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 60, kind al, generated (all r-actions)
flight:(r_action(60, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 61, kind al, generated (all r-actions)
flight:(r_action(61, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 62, kind al, generated (all r-actions)
flight:(r_action(62, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 63, kind al, generated (all r-actions)
flight:(r_action(63, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 64, kind al, generated (all r-actions)
flight:(r_action(64, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 65, kind al, generated (all r-actions)
flight:(r_action(65, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 66, kind al, generated (all r-actions)
flight:(r_action(66, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 67, kind al, generated (all r-actions)
flight:(r_action(67, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 68, kind al, generated (all r-actions)
flight:(r_action(68, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 69, kind al, generated (all r-actions)
flight:(r_action(69, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 70, kind al, generated (all r-actions)
flight:(r_action(70, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 71, kind al, generated (all r-actions)
flight:(r_action(71, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 72, kind al, generated (all r-actions)
flight:(r_action(72, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 73, kind al, generated (all r-actions)
flight:(r_action(73, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 74, kind al, generated (all r-actions)
flight:(r_action(74, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 75, kind al, generated (all r-actions)
flight:(r_action(75, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 76, kind al, generated (all r-actions)
flight:(r_action(76, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 77, kind al, generated (all r-actions)
flight:(r_action(77, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 78, kind al, generated (all r-actions)
flight:(r_action(78, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 79, kind al, generated (all r-actions)
flight:(r_action(79, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 80, kind al, generated (all r-actions)
flight:(r_action(80, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 81, kind al, generated (all r-actions)
flight:(r_action(81, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 82, kind al, generated (all r-actions)
flight:(r_action(82, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 83, kind al, generated (all r-actions)
flight:(r_action(83, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 84, kind al, generated (all r-actions)
flight:(r_action(84, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 85, kind al, generated (all r-actions)
flight:(r_action(85, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 86, kind al, generated (all r-actions)
flight:(r_action(86, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 87, kind al, generated (all r-actions)
flight:(r_action(87, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 88, kind al, generated (all r-actions)
flight:(r_action(88, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 89, kind al, generated (all r-actions)
flight:(r_action(89, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 90, kind al, generated (all r-actions)
flight:(r_action(90, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 91, kind al, generated (all r-actions)
flight:(r_action(91, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 92, kind al, generated (all r-actions)
flight:(r_action(92, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 93, kind al, generated (all r-actions)
flight:(r_action(93, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 94, kind al, generated (all r-actions)
flight:(r_action(94, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 95, kind al, generated (all r-actions)
flight:(r_action(95, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 96, kind al, generated (all r-actions)
flight:(r_action(96, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 97, kind al, generated (all r-actions)
flight:(r_action(97, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 98, kind al, generated (all r-actions)
flight:(r_action(98, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 99, kind al, generated (all r-actions)
flight:(r_action(99, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 100, kind al, generated (all r-actions)
flight:(r_action(100, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 101, kind al, generated (all r-actions)
flight:(r_action(101, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 102, kind al, generated (all r-actions)
flight:(r_action(102, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 103, kind al, generated (all r-actions)
flight:(r_action(103, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 104, kind al, generated (all r-actions)
flight:(r_action(104, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 105, kind al, generated (all r-actions)
flight:(r_action(105, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 106, kind al, generated (all r-actions)
flight:(r_action(106, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 107, kind al, generated (all r-actions)
flight:(r_action(107, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 108, kind al, generated (all r-actions)
flight:(r_action(108, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 109, kind al, generated (all r-actions)
flight:(r_action(109, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 110, kind al, generated (all r-actions)
flight:(r_action(110, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 111, kind al, generated (all r-actions)
flight:(r_action(111, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 112, kind al, generated (all r-actions)
flight:(r_action(112, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 113, kind al, generated (all r-actions)
flight:(r_action(113, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 114, kind al, generated (all r-actions)
flight:(r_action(114, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 115, kind al, generated (all r-actions)
flight:(r_action(115, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 116, kind al, generated (all r-actions)
flight:(r_action(116, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 117, kind al, generated (all r-actions)
flight:(r_action(117, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 118, kind al, generated (all r-actions)
flight:(r_action(118, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 119, kind al, generated (all r-actions)
flight:(r_action(119, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 120, kind al, generated (all r-actions)
flight:(r_action(120, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 121, kind al, generated (all r-actions)
flight:(r_action(121, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 122, kind al, generated (all r-actions)
flight:(r_action(122, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 123, kind al, generated (all r-actions)
flight:(r_action(123, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 124, kind al, generated (all r-actions)
flight:(r_action(124, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 125, kind al, generated (all r-actions)
flight:(r_action(125, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 126, kind al, generated (all r-actions)
flight:(r_action(126, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 127, kind al, generated (all r-actions)
flight:(r_action(127, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 128, kind al, generated (all r-actions)
flight:(r_action(128, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 129, kind al, generated (all r-actions)
flight:(r_action(129, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 130, kind al, generated (all r-actions)
flight:(r_action(130, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 131, kind al, generated (all r-actions)
flight:(r_action(131, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 132, kind al, generated (all r-actions)
flight:(r_action(132, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 133, kind al, generated (all r-actions)
flight:(r_action(133, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 134, kind al, generated (all r-actions)
flight:(r_action(134, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 135, kind al, generated (all r-actions)
flight:(r_action(135, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 136, kind al, generated (all r-actions)
flight:(r_action(136, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 137, kind al, generated (all r-actions)
flight:(r_action(137, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 138, kind al, generated (all r-actions)
flight:(r_action(138, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 139, kind al, generated (all r-actions)
flight:(r_action(139, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 140, kind al, generated (all r-actions)
flight:(r_action(140, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 141, kind al, generated (all r-actions)
flight:(r_action(141, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 142, kind al, generated (all r-actions)
flight:(r_action(142, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 143, kind al, generated (all r-actions)
flight:(r_action(143, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 144, kind al, generated (all r-actions)
flight:(r_action(144, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 145, kind al, generated (all r-actions)
flight:(r_action(145, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 146, kind al, generated (all r-actions)
flight:(r_action(146, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 147, kind al, generated (all r-actions)
flight:(r_action(147, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 148, kind al, generated (all r-actions)
flight:(r_action(148, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 149, kind al, generated (all r-actions)
flight:(r_action(149, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 150, kind al, generated (all r-actions)
flight:(r_action(150, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 151, kind al, generated (all r-actions)
flight:(r_action(151, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 152, kind al, generated (all r-actions)
flight:(r_action(152, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 153, kind al, generated (all r-actions)
flight:(r_action(153, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 154, kind al, generated (all r-actions)
flight:(r_action(154, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 155, kind al, generated (all r-actions)
flight:(r_action(155, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 156, kind al, generated (all r-actions)
flight:(r_action(156, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 157, kind al, generated (all r-actions)
flight:(r_action(157, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 158, kind al, generated (all r-actions)
flight:(r_action(158, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 159, kind al, generated (all r-actions)
flight:(r_action(159, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 160, kind al, generated (all r-actions)
flight:(r_action(160, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 161, kind al, generated (all r-actions)
flight:(r_action(161, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 162, kind al, generated (all r-actions)
flight:(r_action(162, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 163, kind al, generated (all r-actions)
flight:(r_action(163, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 164, kind al, generated (all r-actions)
flight:(r_action(164, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 165, kind al, generated (all r-actions)
flight:(r_action(165, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 166, kind al, generated (all r-actions)
flight:(r_action(166, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 167, kind al, generated (all r-actions)
flight:(r_action(167, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 168, kind al, generated (all r-actions)
flight:(r_action(168, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 169, kind al, generated (all r-actions)
flight:(r_action(169, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 170, kind al, generated (all r-actions)
flight:(r_action(170, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 171, kind al, generated (all r-actions)
flight:(r_action(171, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 172, kind al, generated (all r-actions)
flight:(r_action(172, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 173, kind al, generated (all r-actions)
flight:(r_action(173, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 174, kind al, generated (all r-actions)
flight:(r_action(174, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 175, kind al, generated (all r-actions)
flight:(r_action(175, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 176, kind al, generated (all r-actions)
flight:(r_action(176, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 177, kind al, generated (all r-actions)
flight:(r_action(177, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 178, kind al, generated (all r-actions)
flight:(r_action(178, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 179, kind al, generated (all r-actions)
flight:(r_action(179, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 180, kind al, generated (all r-actions)
flight:(r_action(180, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 181, kind al, generated (all r-actions)
flight:(r_action(181, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 182, kind al, generated (all r-actions)
flight:(r_action(182, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 183, kind al, generated (all r-actions)
flight:(r_action(183, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 184, kind al, generated (all r-actions)
flight:(r_action(184, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 185, kind al, generated (all r-actions)
flight:(r_action(185, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 186, kind al, generated (all r-actions)
flight:(r_action(186, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 187, kind al, generated (all r-actions)
flight:(r_action(187, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 188, kind al, generated (all r-actions)
flight:(r_action(188, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 189, kind al, generated (all r-actions)
flight:(r_action(189, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 190, kind al, generated (all r-actions)
flight:(r_action(190, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 191, kind al, generated (all r-actions)
flight:(r_action(191, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 192, kind al, generated (all r-actions)
flight:(r_action(192, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 193, kind al, generated (all r-actions)
flight:(r_action(193, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 194, kind al, generated (all r-actions)
flight:(r_action(194, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 195, kind al, generated (all r-actions)
flight:(r_action(195, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 196, kind al, generated (all r-actions)
flight:(r_action(196, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 197, kind al, generated (all r-actions)
flight:(r_action(197, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 198, kind al, generated (all r-actions)
flight:(r_action(198, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 199, kind al, generated (all r-actions)
flight:(r_action(199, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 200, kind al, generated (all r-actions)
flight:(r_action(200, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 201, kind al, generated (all r-actions)
flight:(r_action(201, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 202, kind al, generated (all r-actions)
flight:(r_action(202, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 203, kind al, generated (all r-actions)
flight:(r_action(203, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 204, kind al, generated (all r-actions)
flight:(r_action(204, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 205, kind al, generated (all r-actions)
flight:(r_action(205, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 206, kind al, generated (all r-actions)
flight:(r_action(206, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 207, kind al, generated (all r-actions)
flight:(r_action(207, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 208, kind al, generated (all r-actions)
flight:(r_action(208, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 209, kind al, generated (all r-actions)
flight:(r_action(209, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 210, kind al, generated (all r-actions)
flight:(r_action(210, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 211, kind al, generated (all r-actions)
flight:(r_action(211, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 212, kind al, generated (all r-actions)
flight:(r_action(212, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 213, kind al, generated (all r-actions)
flight:(r_action(213, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 214, kind al, generated (all r-actions)
flight:(r_action(214, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 215, kind al, generated (all r-actions)
flight:(r_action(215, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 216, kind al, generated (all r-actions)
flight:(r_action(216, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 217, kind al, generated (all r-actions)
flight:(r_action(217, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 218, kind al, generated (all r-actions)
flight:(r_action(218, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 219, kind al, generated (all r-actions)
flight:(r_action(219, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 220, kind al, generated (all r-actions)
flight:(r_action(220, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 221, kind al, generated (all r-actions)
flight:(r_action(221, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 222, kind al, generated (all r-actions)
flight:(r_action(222, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 223, kind al, generated (all r-actions)
flight:(r_action(223, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 224, kind al, generated (all r-actions)
flight:(r_action(224, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 225, kind al, generated (all r-actions)
flight:(r_action(225, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 226, kind al, generated (all r-actions)
flight:(r_action(226, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 227, kind al, generated (all r-actions)
flight:(r_action(227, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 228, kind al, generated (all r-actions)
flight:(r_action(228, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 229, kind al, generated (all r-actions)
flight:(r_action(229, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 230, kind al, generated (all r-actions)
flight:(r_action(230, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 231, kind al, generated (all r-actions)
flight:(r_action(231, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 232, kind al, generated (all r-actions)
flight:(r_action(232, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 233, kind al, generated (all r-actions)
flight:(r_action(233, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 234, kind al, generated (all r-actions)
flight:(r_action(234, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 235, kind al, generated (all r-actions)
flight:(r_action(235, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 236, kind al, generated (all r-actions)
flight:(r_action(236, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 237, kind al, generated (all r-actions)
flight:(r_action(237, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 238, kind al, generated (all r-actions)
flight:(r_action(238, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 239, kind al, generated (all r-actions)
flight:(r_action(239, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 240, kind al, generated (all r-actions)
flight:(r_action(240, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 241, kind al, generated (all r-actions)
flight:(r_action(241, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 242, kind al, generated (all r-actions)
flight:(r_action(242, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 243, kind al, generated (all r-actions)
flight:(r_action(243, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 244, kind al, generated (all r-actions)
flight:(r_action(244, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 245, kind al, generated (all r-actions)
flight:(r_action(245, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 246, kind al, generated (all r-actions)
flight:(r_action(246, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 247, kind al, generated (all r-actions)
flight:(r_action(247, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 248, kind al, generated (all r-actions)
flight:(r_action(248, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 249, kind al, generated (all r-actions)
flight:(r_action(249, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 250, kind al, generated (all r-actions)
flight:(r_action(250, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 251, kind al, generated (all r-actions)
flight:(r_action(251, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 252, kind al, generated (all r-actions)
flight:(r_action(252, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 253, kind al, generated (all r-actions)
flight:(r_action(253, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 254, kind al, generated (all r-actions)
flight:(r_action(254, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 255, kind al, generated (all r-actions)
flight:(r_action(255, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 256, kind al, generated (all r-actions)
flight:(r_action(256, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 257, kind al, generated (all r-actions)
flight:(r_action(257, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 258, kind al, generated (all r-actions)
flight:(r_action(258, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 259, kind al, generated (all r-actions)
flight:(r_action(259, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 260, kind al, generated (all r-actions)
flight:(r_action(260, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 261, kind al, generated (all r-actions)
flight:(r_action(261, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 262, kind al, generated (all r-actions)
flight:(r_action(262, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 263, kind al, generated (all r-actions)
flight:(r_action(263, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 264, kind al, generated (all r-actions)
flight:(r_action(264, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 265, kind al, generated (all r-actions)
flight:(r_action(265, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 266, kind al, generated (all r-actions)
flight:(r_action(266, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 267, kind al, generated (all r-actions)
flight:(r_action(267, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 268, kind al, generated (all r-actions)
flight:(r_action(268, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 269, kind al, generated (all r-actions)
flight:(r_action(269, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 270, kind al, generated (all r-actions)
flight:(r_action(270, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 271, kind al, generated (all r-actions)
flight:(r_action(271, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 272, kind al, generated (all r-actions)
flight:(r_action(272, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 273, kind al, generated (all r-actions)
flight:(r_action(273, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 274, kind al, generated (all r-actions)
flight:(r_action(274, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 275, kind al, generated (all r-actions)
flight:(r_action(275, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 276, kind al, generated (all r-actions)
flight:(r_action(276, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 277, kind al, generated (all r-actions)
flight:(r_action(277, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 278, kind al, generated (all r-actions)
flight:(r_action(278, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 279, kind al, generated (all r-actions)
flight:(r_action(279, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 280, kind al, generated (all r-actions)
flight:(r_action(280, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 281, kind al, generated (all r-actions)
flight:(r_action(281, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 282, kind al, generated (all r-actions)
flight:(r_action(282, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 283, kind al, generated (all r-actions)
flight:(r_action(283, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 284, kind al, generated (all r-actions)
flight:(r_action(284, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 285, kind al, generated (all r-actions)
flight:(r_action(285, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 286, kind al, generated (all r-actions)
flight:(r_action(286, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 287, kind al, generated (all r-actions)
flight:(r_action(287, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 288, kind al, generated (all r-actions)
flight:(r_action(288, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 289, kind al, generated (all r-actions)
flight:(r_action(289, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 290, kind al, generated (all r-actions)
flight:(r_action(290, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 291, kind al, generated (all r-actions)
flight:(r_action(291, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 292, kind al, generated (all r-actions)
flight:(r_action(292, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 293, kind al, generated (all r-actions)
flight:(r_action(293, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 294, kind al, generated (all r-actions)
flight:(r_action(294, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 295, kind al, generated (all r-actions)
flight:(r_action(295, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 296, kind al, generated (all r-actions)
flight:(r_action(296, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 297, kind al, generated (all r-actions)
flight:(r_action(297, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 298, kind al, generated (all r-actions)
flight:(r_action(298, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 299, kind al, generated (all r-actions)
flight:(r_action(299, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 300, kind al, generated (all r-actions)
flight:(r_action(300, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 301, kind al, generated (all r-actions)
flight:(r_action(301, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 302, kind al, generated (all r-actions)
flight:(r_action(302, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 303, kind al, generated (all r-actions)
flight:(r_action(303, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 304, kind al, generated (all r-actions)
flight:(r_action(304, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 305, kind al, generated (all r-actions)
flight:(r_action(305, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 306, kind al, generated (all r-actions)
flight:(r_action(306, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 307, kind al, generated (all r-actions)
flight:(r_action(307, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 308, kind al, generated (all r-actions)
flight:(r_action(308, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 309, kind al, generated (all r-actions)
flight:(r_action(309, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 310, kind al, generated (all r-actions)
flight:(r_action(310, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 311, kind al, generated (all r-actions)
flight:(r_action(311, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 312, kind al, generated (all r-actions)
flight:(r_action(312, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 313, kind al, generated (all r-actions)
flight:(r_action(313, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 314, kind al, generated (all r-actions)
flight:(r_action(314, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 315, kind al, generated (all r-actions)
flight:(r_action(315, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 316, kind al, generated (all r-actions)
flight:(r_action(316, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 317, kind al, generated (all r-actions)
flight:(r_action(317, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 318, kind al, generated (all r-actions)
flight:(r_action(318, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 319, kind al, generated (all r-actions)
flight:(r_action(319, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 320, kind al, generated (all r-actions)
flight:(r_action(320, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 321, kind al, generated (all r-actions)
flight:(r_action(321, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 322, kind al, generated (all r-actions)
flight:(r_action(322, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 323, kind al, generated (all r-actions)
flight:(r_action(323, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 324, kind al, generated (all r-actions)
flight:(r_action(324, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 325, kind al, generated (all r-actions)
flight:(r_action(325, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 326, kind al, generated (all r-actions)
flight:(r_action(326, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 327, kind al, generated (all r-actions)
flight:(r_action(327, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 328, kind al, generated (all r-actions)
flight:(r_action(328, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 329, kind al, generated (all r-actions)
flight:(r_action(329, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 330, kind al, generated (all r-actions)
flight:(r_action(330, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 331, kind al, generated (all r-actions)
flight:(r_action(331, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 332, kind al, generated (all r-actions)
flight:(r_action(332, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 333, kind al, generated (all r-actions)
flight:(r_action(333, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 334, kind al, generated (all r-actions)
flight:(r_action(334, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 335, kind al, generated (all r-actions)
flight:(r_action(335, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 336, kind al, generated (all r-actions)
flight:(r_action(336, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 337, kind al, generated (all r-actions)
flight:(r_action(337, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 338, kind al, generated (all r-actions)
flight:(r_action(338, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 339, kind al, generated (all r-actions)
flight:(r_action(339, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 340, kind al, generated (all r-actions)
flight:(r_action(340, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 341, kind al, generated (all r-actions)
flight:(r_action(341, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 342, kind al, generated (all r-actions)
flight:(r_action(342, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 343, kind al, generated (all r-actions)
flight:(r_action(343, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 344, kind al, generated (all r-actions)
flight:(r_action(344, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 345, kind al, generated (all r-actions)
flight:(r_action(345, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 346, kind al, generated (all r-actions)
flight:(r_action(346, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 347, kind al, generated (all r-actions)
flight:(r_action(347, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 348, kind al, generated (all r-actions)
flight:(r_action(348, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 349, kind al, generated (all r-actions)
flight:(r_action(349, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 350, kind al, generated (all r-actions)
flight:(r_action(350, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 351, kind al, generated (all r-actions)
flight:(r_action(351, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 352, kind al, generated (all r-actions)
flight:(r_action(352, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 353, kind al, generated (all r-actions)
flight:(r_action(353, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 354, kind al, generated (all r-actions)
flight:(r_action(354, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 355, kind al, generated (all r-actions)
flight:(r_action(355, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 356, kind al, generated (all r-actions)
flight:(r_action(356, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 357, kind al, generated (all r-actions)
flight:(r_action(357, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 358, kind al, generated (all r-actions)
flight:(r_action(358, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 359, kind al, generated (all r-actions)
flight:(r_action(359, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 360, kind al, generated (all r-actions)
flight:(r_action(360, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 361, kind al, generated (all r-actions)
flight:(r_action(361, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 362, kind al, generated (all r-actions)
flight:(r_action(362, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 363, kind al, generated (all r-actions)
flight:(r_action(363, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 364, kind al, generated (all r-actions)
flight:(r_action(364, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 365, kind al, generated (all r-actions)
flight:(r_action(365, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 366, kind al, generated (all r-actions)
flight:(r_action(366, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 367, kind al, generated (all r-actions)
flight:(r_action(367, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 368, kind al, generated (all r-actions)
flight:(r_action(368, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 369, kind al, generated (all r-actions)
flight:(r_action(369, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 370, kind al, generated (all r-actions)
flight:(r_action(370, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 371, kind al, generated (all r-actions)
flight:(r_action(371, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 372, kind al, generated (all r-actions)
flight:(r_action(372, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 373, kind al, generated (all r-actions)
flight:(r_action(373, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 374, kind al, generated (all r-actions)
flight:(r_action(374, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 375, kind al, generated (all r-actions)
flight:(r_action(375, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 376, kind al, generated (all r-actions)
flight:(r_action(376, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 377, kind al, generated (all r-actions)
flight:(r_action(377, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 378, kind al, generated (all r-actions)
flight:(r_action(378, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 379, kind al, generated (all r-actions)
flight:(r_action(379, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 380, kind al, generated (all r-actions)
flight:(r_action(380, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 381, kind al, generated (all r-actions)
flight:(r_action(381, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 382, kind al, generated (all r-actions)
flight:(r_action(382, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 383, kind al, generated (all r-actions)
flight:(r_action(383, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 384, kind al, generated (all r-actions)
flight:(r_action(384, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 385, kind al, generated (all r-actions)
flight:(r_action(385, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 386, kind al, generated (all r-actions)
flight:(r_action(386, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 387, kind al, generated (all r-actions)
flight:(r_action(387, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 388, kind al, generated (all r-actions)
flight:(r_action(388, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 389, kind al, generated (all r-actions)
flight:(r_action(389, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 390, kind al, generated (all r-actions)
flight:(r_action(390, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 391, kind al, generated (all r-actions)
flight:(r_action(391, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 392, kind al, generated (all r-actions)
flight:(r_action(392, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 393, kind al, generated (all r-actions)
flight:(r_action(393, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 394, kind al, generated (all r-actions)
flight:(r_action(394, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 395, kind al, generated (all r-actions)
flight:(r_action(395, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 396, kind al, generated (all r-actions)
flight:(r_action(396, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 397, kind al, generated (all r-actions)
flight:(r_action(397, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 398, kind al, generated (all r-actions)
flight:(r_action(398, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 399, kind al, generated (all r-actions)
flight:(r_action(399, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 400, kind al, generated (all r-actions)
flight:(r_action(400, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 401, kind al, generated (all r-actions)
flight:(r_action(401, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 402, kind al, generated (all r-actions)
flight:(r_action(402, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 403, kind al, generated (all r-actions)
flight:(r_action(403, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 404, kind al, generated (all r-actions)
flight:(r_action(404, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 405, kind al, generated (all r-actions)
flight:(r_action(405, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 406, kind al, generated (all r-actions)
flight:(r_action(406, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 407, kind al, generated (all r-actions)
flight:(r_action(407, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 408, kind al, generated (all r-actions)
flight:(r_action(408, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 409, kind al, generated (all r-actions)
flight:(r_action(409, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 410, kind al, generated (all r-actions)
flight:(r_action(410, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 411, kind al, generated (all r-actions)
flight:(r_action(411, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 412, kind al, generated (all r-actions)
flight:(r_action(412, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 413, kind al, generated (all r-actions)
flight:(r_action(413, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 414, kind al, generated (all r-actions)
flight:(r_action(414, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 415, kind al, generated (all r-actions)
flight:(r_action(415, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 416, kind al, generated (all r-actions)
flight:(r_action(416, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 417, kind al, generated (all r-actions)
flight:(r_action(417, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 418, kind al, generated (all r-actions)
flight:(r_action(418, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 419, kind al, generated (all r-actions)
flight:(r_action(419, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 420, kind al, generated (all r-actions)
flight:(r_action(420, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 421, kind al, generated (all r-actions)
flight:(r_action(421, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 422, kind al, generated (all r-actions)
flight:(r_action(422, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 423, kind al, generated (all r-actions)
flight:(r_action(423, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 424, kind al, generated (all r-actions)
flight:(r_action(424, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 425, kind al, generated (all r-actions)
flight:(r_action(425, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 426, kind al, generated (all r-actions)
flight:(r_action(426, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 427, kind al, generated (all r-actions)
flight:(r_action(427, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 428, kind al, generated (all r-actions)
flight:(r_action(428, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 429, kind al, generated (all r-actions)
flight:(r_action(429, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 430, kind al, generated (all r-actions)
flight:(r_action(430, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 431, kind al, generated (all r-actions)
flight:(r_action(431, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 432, kind al, generated (all r-actions)
flight:(r_action(432, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 433, kind al, generated (all r-actions)
flight:(r_action(433, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 434, kind al, generated (all r-actions)
flight:(r_action(434, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 435, kind al, generated (all r-actions)
flight:(r_action(435, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 436, kind al, generated (all r-actions)
flight:(r_action(436, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 437, kind al, generated (all r-actions)
flight:(r_action(437, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 438, kind al, generated (all r-actions)
flight:(r_action(438, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 439, kind al, generated (all r-actions)
flight:(r_action(439, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 440, kind al, generated (all r-actions)
flight:(r_action(440, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 441, kind al, generated (all r-actions)
flight:(r_action(441, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 442, kind al, generated (all r-actions)
flight:(r_action(442, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 443, kind al, generated (all r-actions)
flight:(r_action(443, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 444, kind al, generated (all r-actions)
flight:(r_action(444, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 445, kind al, generated (all r-actions)
flight:(r_action(445, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 446, kind al, generated (all r-actions)
flight:(r_action(446, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 447, kind al, generated (all r-actions)
flight:(r_action(447, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 448, kind al, generated (all r-actions)
flight:(r_action(448, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 449, kind al, generated (all r-actions)
flight:(r_action(449, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 450, kind al, generated (all r-actions)
flight:(r_action(450, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 451, kind al, generated (all r-actions)
flight:(r_action(451, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 452, kind al, generated (all r-actions)
flight:(r_action(452, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 453, kind al, generated (all r-actions)
flight:(r_action(453, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 454, kind al, generated (all r-actions)
flight:(r_action(454, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 455, kind al, generated (all r-actions)
flight:(r_action(455, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 456, kind al, generated (all r-actions)
flight:(r_action(456, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 457, kind al, generated (all r-actions)
flight:(r_action(457, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 458, kind al, generated (all r-actions)
flight:(r_action(458, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 459, kind al, generated (all r-actions)
flight:(r_action(459, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 460, kind al, generated (all r-actions)
flight:(r_action(460, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 461, kind al, generated (all r-actions)
flight:(r_action(461, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 462, kind al, generated (all r-actions)
flight:(r_action(462, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 463, kind al, generated (all r-actions)
flight:(r_action(463, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 464, kind al, generated (all r-actions)
flight:(r_action(464, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 465, kind al, generated (all r-actions)
flight:(r_action(465, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 466, kind al, generated (all r-actions)
flight:(r_action(466, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 467, kind al, generated (all r-actions)
flight:(r_action(467, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 468, kind al, generated (all r-actions)
flight:(r_action(468, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 469, kind al, generated (all r-actions)
flight:(r_action(469, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 470, kind al, generated (all r-actions)
flight:(r_action(470, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 471, kind al, generated (all r-actions)
flight:(r_action(471, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 472, kind al, generated (all r-actions)
flight:(r_action(472, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 473, kind al, generated (all r-actions)
flight:(r_action(473, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 474, kind al, generated (all r-actions)
flight:(r_action(474, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 475, kind al, generated (all r-actions)
flight:(r_action(475, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 476, kind al, generated (all r-actions)
flight:(r_action(476, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 477, kind al, generated (all r-actions)
flight:(r_action(477, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 478, kind al, generated (all r-actions)
flight:(r_action(478, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 479, kind al, generated (all r-actions)
flight:(r_action(479, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 480, kind al, generated (all r-actions)
flight:(r_action(480, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 481, kind al, generated (all r-actions)
flight:(r_action(481, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 482, kind al, generated (all r-actions)
flight:(r_action(482, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 483, kind al, generated (all r-actions)
flight:(r_action(483, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 484, kind al, generated (all r-actions)
flight:(r_action(484, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 485, kind al, generated (all r-actions)
flight:(r_action(485, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 486, kind al, generated (all r-actions)
flight:(r_action(486, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 487, kind al, generated (all r-actions)
flight:(r_action(487, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 488, kind al, generated (all r-actions)
flight:(r_action(488, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 489, kind al, generated (all r-actions)
flight:(r_action(489, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 490, kind al, generated (all r-actions)
flight:(r_action(490, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 491, kind al, generated (all r-actions)
flight:(r_action(491, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 492, kind al, generated (all r-actions)
flight:(r_action(492, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 493, kind al, generated (all r-actions)
flight:(r_action(493, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 494, kind al, generated (all r-actions)
flight:(r_action(494, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 495, kind al, generated (all r-actions)
flight:(r_action(495, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 496, kind al, generated (all r-actions)
flight:(r_action(496, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 497, kind al, generated (all r-actions)
flight:(r_action(497, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 498, kind al, generated (all r-actions)
flight:(r_action(498, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 499, kind al, generated (all r-actions)
flight:(r_action(499, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 500, kind al, generated (all r-actions)
flight:(r_action(500, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 501, kind al, generated (all r-actions)
flight:(r_action(501, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 502, kind al, generated (all r-actions)
flight:(r_action(502, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 503, kind al, generated (all r-actions)
flight:(r_action(503, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 504, kind al, generated (all r-actions)
flight:(r_action(504, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 505, kind al, generated (all r-actions)
flight:(r_action(505, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 506, kind al, generated (all r-actions)
flight:(r_action(506, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 507, kind al, generated (all r-actions)
flight:(r_action(507, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 508, kind al, generated (all r-actions)
flight:(r_action(508, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 509, kind al, generated (all r-actions)
flight:(r_action(509, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 510, kind al, generated (all r-actions)
flight:(r_action(510, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 511, kind al, generated (all r-actions)
flight:(r_action(511, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 512, kind al, generated (all r-actions)
flight:(r_action(512, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 513, kind al, generated (all r-actions)
flight:(r_action(513, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 514, kind al, generated (all r-actions)
flight:(r_action(514, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 515, kind al, generated (all r-actions)
flight:(r_action(515, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 516, kind al, generated (all r-actions)
flight:(r_action(516, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 517, kind al, generated (all r-actions)
flight:(r_action(517, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 518, kind al, generated (all r-actions)
flight:(r_action(518, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 519, kind al, generated (all r-actions)
flight:(r_action(519, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 520, kind al, generated (all r-actions)
flight:(r_action(520, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 521, kind al, generated (all r-actions)
flight:(r_action(521, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 522, kind al, generated (all r-actions)
flight:(r_action(522, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 523, kind al, generated (all r-actions)
flight:(r_action(523, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 524, kind al, generated (all r-actions)
flight:(r_action(524, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 525, kind al, generated (all r-actions)
flight:(r_action(525, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 526, kind al, generated (all r-actions)
flight:(r_action(526, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 527, kind al, generated (all r-actions)
flight:(r_action(527, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 528, kind al, generated (all r-actions)
flight:(r_action(528, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 529, kind al, generated (all r-actions)
flight:(r_action(529, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 530, kind al, generated (all r-actions)
flight:(r_action(530, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 531, kind al, generated (all r-actions)
flight:(r_action(531, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 532, kind al, generated (all r-actions)
flight:(r_action(532, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 533, kind al, generated (all r-actions)
flight:(r_action(533, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 534, kind al, generated (all r-actions)
flight:(r_action(534, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 535, kind al, generated (all r-actions)
flight:(r_action(535, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 536, kind al, generated (all r-actions)
flight:(r_action(536, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 537, kind al, generated (all r-actions)
flight:(r_action(537, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 538, kind al, generated (all r-actions)
flight:(r_action(538, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 539, kind al, generated (all r-actions)
flight:(r_action(539, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 540, kind al, generated (all r-actions)
flight:(r_action(540, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 541, kind al, generated (all r-actions)
flight:(r_action(541, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 542, kind al, generated (all r-actions)
flight:(r_action(542, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 543, kind al, generated (all r-actions)
flight:(r_action(543, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 544, kind al, generated (all r-actions)
flight:(r_action(544, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 545, kind al, generated (all r-actions)
flight:(r_action(545, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 546, kind al, generated (all r-actions)
flight:(r_action(546, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 547, kind al, generated (all r-actions)
flight:(r_action(547, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 548, kind al, generated (all r-actions)
flight:(r_action(548, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 549, kind al, generated (all r-actions)
flight:(r_action(549, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 550, kind al, generated (all r-actions)
flight:(r_action(550, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 551, kind al, generated (all r-actions)
flight:(r_action(551, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 552, kind al, generated (all r-actions)
flight:(r_action(552, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 553, kind al, generated (all r-actions)
flight:(r_action(553, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 554, kind al, generated (all r-actions)
flight:(r_action(554, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 555, kind al, generated (all r-actions)
flight:(r_action(555, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 556, kind al, generated (all r-actions)
flight:(r_action(556, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 557, kind al, generated (all r-actions)
flight:(r_action(557, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 558, kind al, generated (all r-actions)
flight:(r_action(558, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 559, kind al, generated (all r-actions)
flight:(r_action(559, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 560, kind al, generated (all r-actions)
flight:(r_action(560, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 561, kind al, generated (all r-actions)
flight:(r_action(561, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 562, kind al, generated (all r-actions)
flight:(r_action(562, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 563, kind al, generated (all r-actions)
flight:(r_action(563, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 564, kind al, generated (all r-actions)
flight:(r_action(564, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 565, kind al, generated (all r-actions)
flight:(r_action(565, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 566, kind al, generated (all r-actions)
flight:(r_action(566, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 567, kind al, generated (all r-actions)
flight:(r_action(567, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 568, kind al, generated (all r-actions)
flight:(r_action(568, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 569, kind al, generated (all r-actions)
flight:(r_action(569, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 570, kind al, generated (all r-actions)
flight:(r_action(570, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 571, kind al, generated (all r-actions)
flight:(r_action(571, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 572, kind al, generated (all r-actions)
flight:(r_action(572, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 573, kind al, generated (all r-actions)
flight:(r_action(573, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 574, kind al, generated (all r-actions)
flight:(r_action(574, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 575, kind al, generated (all r-actions)
flight:(r_action(575, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 576, kind al, generated (all r-actions)
flight:(r_action(576, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 577, kind al, generated (all r-actions)
flight:(r_action(577, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 578, kind al, generated (all r-actions)
flight:(r_action(578, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 579, kind al, generated (all r-actions)
flight:(r_action(579, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 580, kind al, generated (all r-actions)
flight:(r_action(580, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 581, kind al, generated (all r-actions)
flight:(r_action(581, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 582, kind al, generated (all r-actions)
flight:(r_action(582, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 583, kind al, generated (all r-actions)
flight:(r_action(583, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 584, kind al, generated (all r-actions)
flight:(r_action(584, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 585, kind al, generated (all r-actions)
flight:(r_action(585, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 586, kind al, generated (all r-actions)
flight:(r_action(586, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 587, kind al, generated (all r-actions)
flight:(r_action(587, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 588, kind al, generated (all r-actions)
flight:(r_action(588, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 589, kind al, generated (all r-actions)
flight:(r_action(589, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 590, kind al, generated (all r-actions)
flight:(r_action(590, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 591, kind al, generated (all r-actions)
flight:(r_action(591, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 592, kind al, generated (all r-actions)
flight:(r_action(592, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 593, kind al, generated (all r-actions)
flight:(r_action(593, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 594, kind al, generated (all r-actions)
flight:(r_action(594, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 595, kind al, generated (all r-actions)
flight:(r_action(595, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 596, kind al, generated (all r-actions)
flight:(r_action(596, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 597, kind al, generated (all r-actions)
flight:(r_action(597, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 598, kind al, generated (all r-actions)
flight:(r_action(598, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 599, kind al, generated (all r-actions)
flight:(r_action(599, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 600, kind al, generated (all r-actions)
flight:(r_action(600, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 601, kind al, generated (all r-actions)
flight:(r_action(601, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 602, kind al, generated (all r-actions)
flight:(r_action(602, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 603, kind al, generated (all r-actions)
flight:(r_action(603, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 604, kind al, generated (all r-actions)
flight:(r_action(604, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 605, kind al, generated (all r-actions)
flight:(r_action(605, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 606, kind al, generated (all r-actions)
flight:(r_action(606, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 607, kind al, generated (all r-actions)
flight:(r_action(607, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 608, kind al, generated (all r-actions)
flight:(r_action(608, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 609, kind al, generated (all r-actions)
flight:(r_action(609, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 610, kind al, generated (all r-actions)
flight:(r_action(610, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 611, kind al, generated (all r-actions)
flight:(r_action(611, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 612, kind al, generated (all r-actions)
flight:(r_action(612, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 613, kind al, generated (all r-actions)
flight:(r_action(613, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 614, kind al, generated (all r-actions)
flight:(r_action(614, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 615, kind al, generated (all r-actions)
flight:(r_action(615, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 616, kind al, generated (all r-actions)
flight:(r_action(616, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 617, kind al, generated (all r-actions)
flight:(r_action(617, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 618, kind al, generated (all r-actions)
flight:(r_action(618, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 619, kind al, generated (all r-actions)
flight:(r_action(619, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 620, kind al, generated (all r-actions)
flight:(r_action(620, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 621, kind al, generated (all r-actions)
flight:(r_action(621, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 622, kind al, generated (all r-actions)
flight:(r_action(622, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 623, kind al, generated (all r-actions)
flight:(r_action(623, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 624, kind al, generated (all r-actions)
flight:(r_action(624, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 625, kind al, generated (all r-actions)
flight:(r_action(625, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 626, kind al, generated (all r-actions)
flight:(r_action(626, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 627, kind al, generated (all r-actions)
flight:(r_action(627, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 628, kind al, generated (all r-actions)
flight:(r_action(628, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 629, kind al, generated (all r-actions)
flight:(r_action(629, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 630, kind al, generated (all r-actions)
flight:(r_action(630, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 631, kind al, generated (all r-actions)
flight:(r_action(631, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 632, kind al, generated (all r-actions)
flight:(r_action(632, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 633, kind al, generated (all r-actions)
flight:(r_action(633, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 634, kind al, generated (all r-actions)
flight:(r_action(634, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 635, kind al, generated (all r-actions)
flight:(r_action(635, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 636, kind al, generated (all r-actions)
flight:(r_action(636, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 637, kind al, generated (all r-actions)
flight:(r_action(637, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 638, kind al, generated (all r-actions)
flight:(r_action(638, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 639, kind al, generated (all r-actions)
flight:(r_action(639, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 640, kind al, generated (all r-actions)
flight:(r_action(640, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 641, kind al, generated (all r-actions)
flight:(r_action(641, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 642, kind al, generated (all r-actions)
flight:(r_action(642, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 643, kind al, generated (all r-actions)
flight:(r_action(643, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 644, kind al, generated (all r-actions)
flight:(r_action(644, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 645, kind al, generated (all r-actions)
flight:(r_action(645, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 646, kind al, generated (all r-actions)
flight:(r_action(646, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 647, kind al, generated (all r-actions)
flight:(r_action(647, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 648, kind al, generated (all r-actions)
flight:(r_action(648, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 649, kind al, generated (all r-actions)
flight:(r_action(649, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 650, kind al, generated (all r-actions)
flight:(r_action(650, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 651, kind al, generated (all r-actions)
flight:(r_action(651, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 652, kind al, generated (all r-actions)
flight:(r_action(652, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 653, kind al, generated (all r-actions)
flight:(r_action(653, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 654, kind al, generated (all r-actions)
flight:(r_action(654, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 655, kind al, generated (all r-actions)
flight:(r_action(655, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 656, kind al, generated (all r-actions)
flight:(r_action(656, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 657, kind al, generated (all r-actions)
flight:(r_action(657, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 658, kind al, generated (all r-actions)
flight:(r_action(658, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 659, kind al, generated (all r-actions)
flight:(r_action(659, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 660, kind al, generated (all r-actions)
flight:(r_action(660, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 661, kind al, generated (all r-actions)
flight:(r_action(661, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 662, kind al, generated (all r-actions)
flight:(r_action(662, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 663, kind al, generated (all r-actions)
flight:(r_action(663, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 664, kind al, generated (all r-actions)
flight:(r_action(664, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 665, kind al, generated (all r-actions)
flight:(r_action(665, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 666, kind al, generated (all r-actions)
flight:(r_action(666, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 667, kind al, generated (all r-actions)
flight:(r_action(667, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 668, kind al, generated (all r-actions)
flight:(r_action(668, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 669, kind al, generated (all r-actions)
flight:(r_action(669, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 670, kind al, generated (all r-actions)
flight:(r_action(670, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 671, kind al, generated (all r-actions)
flight:(r_action(671, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 672, kind al, generated (all r-actions)
flight:(r_action(672, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 673, kind al, generated (all r-actions)
flight:(r_action(673, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 674, kind al, generated (all r-actions)
flight:(r_action(674, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 675, kind al, generated (all r-actions)
flight:(r_action(675, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 676, kind al, generated (all r-actions)
flight:(r_action(676, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 677, kind al, generated (all r-actions)
flight:(r_action(677, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 678, kind al, generated (all r-actions)
flight:(r_action(678, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 679, kind al, generated (all r-actions)
flight:(r_action(679, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 680, kind al, generated (all r-actions)
flight:(r_action(680, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 681, kind al, generated (all r-actions)
flight:(r_action(681, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 682, kind al, generated (all r-actions)
flight:(r_action(682, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 683, kind al, generated (all r-actions)
flight:(r_action(683, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 684, kind al, generated (all r-actions)
flight:(r_action(684, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 685, kind al, generated (all r-actions)
flight:(r_action(685, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 686, kind al, generated (all r-actions)
flight:(r_action(686, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 687, kind al, generated (all r-actions)
flight:(r_action(687, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 688, kind al, generated (all r-actions)
flight:(r_action(688, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 689, kind al, generated (all r-actions)
flight:(r_action(689, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 690, kind al, generated (all r-actions)
flight:(r_action(690, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 691, kind al, generated (all r-actions)
flight:(r_action(691, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 692, kind al, generated (all r-actions)
flight:(r_action(692, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 693, kind al, generated (all r-actions)
flight:(r_action(693, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 694, kind al, generated (all r-actions)
flight:(r_action(694, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 695, kind al, generated (all r-actions)
flight:(r_action(695, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 696, kind al, generated (all r-actions)
flight:(r_action(696, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 697, kind al, generated (all r-actions)
flight:(r_action(697, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 698, kind al, generated (all r-actions)
flight:(r_action(698, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 699, kind al, generated (all r-actions)
flight:(r_action(699, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 700, kind al, generated (all r-actions)
flight:(r_action(700, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 701, kind al, generated (all r-actions)
flight:(r_action(701, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 702, kind al, generated (all r-actions)
flight:(r_action(702, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 703, kind al, generated (all r-actions)
flight:(r_action(703, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 704, kind al, generated (all r-actions)
flight:(r_action(704, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 705, kind al, generated (all r-actions)
flight:(r_action(705, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 706, kind al, generated (all r-actions)
flight:(r_action(706, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 707, kind al, generated (all r-actions)
flight:(r_action(707, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 708, kind al, generated (all r-actions)
flight:(r_action(708, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 709, kind al, generated (all r-actions)
flight:(r_action(709, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 710, kind al, generated (all r-actions)
flight:(r_action(710, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 711, kind al, generated (all r-actions)
flight:(r_action(711, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 712, kind al, generated (all r-actions)
flight:(r_action(712, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 713, kind al, generated (all r-actions)
flight:(r_action(713, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 714, kind al, generated (all r-actions)
flight:(r_action(714, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 715, kind al, generated (all r-actions)
flight:(r_action(715, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 716, kind al, generated (all r-actions)
flight:(r_action(716, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 717, kind al, generated (all r-actions)
flight:(r_action(717, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 718, kind al, generated (all r-actions)
flight:(r_action(718, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 719, kind al, generated (all r-actions)
flight:(r_action(719, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 720, kind al, generated (all r-actions)
flight:(r_action(720, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 721, kind al, generated (all r-actions)
flight:(r_action(721, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 722, kind al, generated (all r-actions)
flight:(r_action(722, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 723, kind al, generated (all r-actions)
flight:(r_action(723, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 724, kind al, generated (all r-actions)
flight:(r_action(724, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 725, kind al, generated (all r-actions)
flight:(r_action(725, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 726, kind al, generated (all r-actions)
flight:(r_action(726, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 727, kind al, generated (all r-actions)
flight:(r_action(727, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 728, kind al, generated (all r-actions)
flight:(r_action(728, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 729, kind al, generated (all r-actions)
flight:(r_action(729, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 730, kind al, generated (all r-actions)
flight:(r_action(730, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 731, kind al, generated (all r-actions)
flight:(r_action(731, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 732, kind al, generated (all r-actions)
flight:(r_action(732, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 733, kind al, generated (all r-actions)
flight:(r_action(733, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 734, kind al, generated (all r-actions)
flight:(r_action(734, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 735, kind al, generated (all r-actions)
flight:(r_action(735, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 736, kind al, generated (all r-actions)
flight:(r_action(736, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 737, kind al, generated (all r-actions)
flight:(r_action(737, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 738, kind al, generated (all r-actions)
flight:(r_action(738, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 739, kind al, generated (all r-actions)
flight:(r_action(739, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 740, kind al, generated (all r-actions)
flight:(r_action(740, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 741, kind al, generated (all r-actions)
flight:(r_action(741, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 742, kind al, generated (all r-actions)
flight:(r_action(742, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 743, kind al, generated (all r-actions)
flight:(r_action(743, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 744, kind al, generated (all r-actions)
flight:(r_action(744, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 745, kind al, generated (all r-actions)
flight:(r_action(745, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 746, kind al, generated (all r-actions)
flight:(r_action(746, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 747, kind al, generated (all r-actions)
flight:(r_action(747, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 748, kind al, generated (all r-actions)
flight:(r_action(748, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 749, kind al, generated (all r-actions)
flight:(r_action(749, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 750, kind al, generated (all r-actions)
flight:(r_action(750, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 751, kind al, generated (all r-actions)
flight:(r_action(751, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 752, kind al, generated (all r-actions)
flight:(r_action(752, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 753, kind al, generated (all r-actions)
flight:(r_action(753, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 754, kind al, generated (all r-actions)
flight:(r_action(754, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 755, kind al, generated (all r-actions)
flight:(r_action(755, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 756, kind al, generated (all r-actions)
flight:(r_action(756, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 757, kind al, generated (all r-actions)
flight:(r_action(757, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 758, kind al, generated (all r-actions)
flight:(r_action(758, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 759, kind al, generated (all r-actions)
flight:(r_action(759, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 760, kind al, generated (all r-actions)
flight:(r_action(760, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 761, kind al, generated (all r-actions)
flight:(r_action(761, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 762, kind al, generated (all r-actions)
flight:(r_action(762, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 763, kind al, generated (all r-actions)
flight:(r_action(763, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 764, kind al, generated (all r-actions)
flight:(r_action(764, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 765, kind al, generated (all r-actions)
flight:(r_action(765, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 766, kind al, generated (all r-actions)
flight:(r_action(766, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 767, kind al, generated (all r-actions)
flight:(r_action(767, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 768, kind al, generated (all r-actions)
flight:(r_action(768, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 769, kind al, generated (all r-actions)
flight:(r_action(769, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 770, kind al, generated (all r-actions)
flight:(r_action(770, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 771, kind al, generated (all r-actions)
flight:(r_action(771, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 772, kind al, generated (all r-actions)
flight:(r_action(772, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 773, kind al, generated (all r-actions)
flight:(r_action(773, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 774, kind al, generated (all r-actions)
flight:(r_action(774, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 775, kind al, generated (all r-actions)
flight:(r_action(775, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 776, kind al, generated (all r-actions)
flight:(r_action(776, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 777, kind al, generated (all r-actions)
flight:(r_action(777, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 778, kind al, generated (all r-actions)
flight:(r_action(778, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 779, kind al, generated (all r-actions)
flight:(r_action(779, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 780, kind al, generated (all r-actions)
flight:(r_action(780, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 781, kind al, generated (all r-actions)
flight:(r_action(781, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 782, kind al, generated (all r-actions)
flight:(r_action(782, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 783, kind al, generated (all r-actions)
flight:(r_action(783, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 784, kind al, generated (all r-actions)
flight:(r_action(784, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 785, kind al, generated (all r-actions)
flight:(r_action(785, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 786, kind al, generated (all r-actions)
flight:(r_action(786, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 787, kind al, generated (all r-actions)
flight:(r_action(787, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 788, kind al, generated (all r-actions)
flight:(r_action(788, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 789, kind al, generated (all r-actions)
flight:(r_action(789, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 790, kind al, generated (all r-actions)
flight:(r_action(790, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 791, kind al, generated (all r-actions)
flight:(r_action(791, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 792, kind al, generated (all r-actions)
flight:(r_action(792, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 793, kind al, generated (all r-actions)
flight:(r_action(793, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 794, kind al, generated (all r-actions)
flight:(r_action(794, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 795, kind al, generated (all r-actions)
flight:(r_action(795, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 796, kind al, generated (all r-actions)
flight:(r_action(796, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 797, kind al, generated (all r-actions)
flight:(r_action(797, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 798, kind al, generated (all r-actions)
flight:(r_action(798, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 799, kind al, generated (all r-actions)
flight:(r_action(799, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 800, kind al, generated (all r-actions)
flight:(r_action(800, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 801, kind al, generated (all r-actions)
flight:(r_action(801, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 802, kind al, generated (all r-actions)
flight:(r_action(802, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 803, kind al, generated (all r-actions)
flight:(r_action(803, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 804, kind al, generated (all r-actions)
flight:(r_action(804, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 805, kind al, generated (all r-actions)
flight:(r_action(805, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 806, kind al, generated (all r-actions)
flight:(r_action(806, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 807, kind al, generated (all r-actions)
flight:(r_action(807, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 808, kind al, generated (all r-actions)
flight:(r_action(808, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 809, kind al, generated (all r-actions)
flight:(r_action(809, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 810, kind al, generated (all r-actions)
flight:(r_action(810, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 811, kind al, generated (all r-actions)
flight:(r_action(811, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 812, kind al, generated (all r-actions)
flight:(r_action(812, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 813, kind al, generated (all r-actions)
flight:(r_action(813, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 814, kind al, generated (all r-actions)
flight:(r_action(814, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 815, kind al, generated (all r-actions)
flight:(r_action(815, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 816, kind al, generated (all r-actions)
flight:(r_action(816, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 817, kind al, generated (all r-actions)
flight:(r_action(817, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 818, kind al, generated (all r-actions)
flight:(r_action(818, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 819, kind al, generated (all r-actions)
flight:(r_action(819, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 820, kind al, generated (all r-actions)
flight:(r_action(820, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 821, kind al, generated (all r-actions)
flight:(r_action(821, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 822, kind al, generated (all r-actions)
flight:(r_action(822, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 823, kind al, generated (all r-actions)
flight:(r_action(823, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 824, kind al, generated (all r-actions)
flight:(r_action(824, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 825, kind al, generated (all r-actions)
flight:(r_action(825, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 826, kind al, generated (all r-actions)
flight:(r_action(826, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 827, kind al, generated (all r-actions)
flight:(r_action(827, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 828, kind al, generated (all r-actions)
flight:(r_action(828, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 829, kind al, generated (all r-actions)
flight:(r_action(829, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 830, kind al, generated (all r-actions)
flight:(r_action(830, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 831, kind al, generated (all r-actions)
flight:(r_action(831, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 832, kind al, generated (all r-actions)
flight:(r_action(832, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 833, kind al, generated (all r-actions)
flight:(r_action(833, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 834, kind al, generated (all r-actions)
flight:(r_action(834, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 835, kind al, generated (all r-actions)
flight:(r_action(835, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 836, kind al, generated (all r-actions)
flight:(r_action(836, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 837, kind al, generated (all r-actions)
flight:(r_action(837, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 838, kind al, generated (all r-actions)
flight:(r_action(838, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 839, kind al, generated (all r-actions)
flight:(r_action(839, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 840, kind al, generated (all r-actions)
flight:(r_action(840, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 841, kind al, generated (all r-actions)
flight:(r_action(841, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 842, kind al, generated (all r-actions)
flight:(r_action(842, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 843, kind al, generated (all r-actions)
flight:(r_action(843, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 844, kind al, generated (all r-actions)
flight:(r_action(844, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 845, kind al, generated (all r-actions)
flight:(r_action(845, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 846, kind al, generated (all r-actions)
flight:(r_action(846, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 847, kind al, generated (all r-actions)
flight:(r_action(847, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 848, kind al, generated (all r-actions)
flight:(r_action(848, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 849, kind al, generated (all r-actions)
flight:(r_action(849, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 850, kind al, generated (all r-actions)
flight:(r_action(850, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 851, kind al, generated (all r-actions)
flight:(r_action(851, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 852, kind al, generated (all r-actions)
flight:(r_action(852, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 853, kind al, generated (all r-actions)
flight:(r_action(853, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 854, kind al, generated (all r-actions)
flight:(r_action(854, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 855, kind al, generated (all r-actions)
flight:(r_action(855, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 856, kind al, generated (all r-actions)
flight:(r_action(856, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 857, kind al, generated (all r-actions)
flight:(r_action(857, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 858, kind al, generated (all r-actions)
flight:(r_action(858, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 859, kind al, generated (all r-actions)
flight:(r_action(859, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 860, kind al, generated (all r-actions)
flight:(r_action(860, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 861, kind al, generated (all r-actions)
flight:(r_action(861, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 862, kind al, generated (all r-actions)
flight:(r_action(862, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 863, kind al, generated (all r-actions)
flight:(r_action(863, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 864, kind al, generated (all r-actions)
flight:(r_action(864, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 865, kind al, generated (all r-actions)
flight:(r_action(865, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 866, kind al, generated (all r-actions)
flight:(r_action(866, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 867, kind al, generated (all r-actions)
flight:(r_action(867, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 868, kind al, generated (all r-actions)
flight:(r_action(868, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 869, kind al, generated (all r-actions)
flight:(r_action(869, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 870, kind al, generated (all r-actions)
flight:(r_action(870, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 871, kind al, generated (all r-actions)
flight:(r_action(871, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 872, kind al, generated (all r-actions)
flight:(r_action(872, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 873, kind al, generated (all r-actions)
flight:(r_action(873, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 874, kind al, generated (all r-actions)
flight:(r_action(874, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 875, kind al, generated (all r-actions)
flight:(r_action(875, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 876, kind al, generated (all r-actions)
flight:(r_action(876, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 877, kind al, generated (all r-actions)
flight:(r_action(877, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 878, kind al, generated (all r-actions)
flight:(r_action(878, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 879, kind al, generated (all r-actions)
flight:(r_action(879, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 880, kind al, generated (all r-actions)
flight:(r_action(880, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 881, kind al, generated (all r-actions)
flight:(r_action(881, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 882, kind al, generated (all r-actions)
flight:(r_action(882, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 883, kind al, generated (all r-actions)
flight:(r_action(883, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 884, kind al, generated (all r-actions)
flight:(r_action(884, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 885, kind al, generated (all r-actions)
flight:(r_action(885, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 886, kind al, generated (all r-actions)
flight:(r_action(886, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 887, kind al, generated (all r-actions)
flight:(r_action(887, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 888, kind al, generated (all r-actions)
flight:(r_action(888, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 889, kind al, generated (all r-actions)
flight:(r_action(889, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 890, kind al, generated (all r-actions)
flight:(r_action(890, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 891, kind al, generated (all r-actions)
flight:(r_action(891, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 892, kind al, generated (all r-actions)
flight:(r_action(892, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 893, kind al, generated (all r-actions)
flight:(r_action(893, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 894, kind al, generated (all r-actions)
flight:(r_action(894, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 895, kind al, generated (all r-actions)
flight:(r_action(895, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 896, kind al, generated (all r-actions)
flight:(r_action(896, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 897, kind al, generated (all r-actions)
flight:(r_action(897, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 898, kind al, generated (all r-actions)
flight:(r_action(898, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 899, kind al, generated (all r-actions)
flight:(r_action(899, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 900, kind al, generated (all r-actions)
flight:(r_action(900, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 901, kind al, generated (all r-actions)
flight:(r_action(901, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 902, kind al, generated (all r-actions)
flight:(r_action(902, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 903, kind al, generated (all r-actions)
flight:(r_action(903, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 904, kind al, generated (all r-actions)
flight:(r_action(904, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 905, kind al, generated (all r-actions)
flight:(r_action(905, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 906, kind al, generated (all r-actions)
flight:(r_action(906, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 907, kind al, generated (all r-actions)
flight:(r_action(907, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 908, kind al, generated (all r-actions)
flight:(r_action(908, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 909, kind al, generated (all r-actions)
flight:(r_action(909, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 910, kind al, generated (all r-actions)
flight:(r_action(910, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 911, kind al, generated (all r-actions)
flight:(r_action(911, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 912, kind al, generated (all r-actions)
flight:(r_action(912, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 913, kind al, generated (all r-actions)
flight:(r_action(913, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 914, kind al, generated (all r-actions)
flight:(r_action(914, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 915, kind al, generated (all r-actions)
flight:(r_action(915, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 916, kind al, generated (all r-actions)
flight:(r_action(916, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 917, kind al, generated (all r-actions)
flight:(r_action(917, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 918, kind al, generated (all r-actions)
flight:(r_action(918, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 919, kind al, generated (all r-actions)
flight:(r_action(919, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 920, kind al, generated (all r-actions)
flight:(r_action(920, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 921, kind al, generated (all r-actions)
flight:(r_action(921, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 922, kind al, generated (all r-actions)
flight:(r_action(922, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 923, kind al, generated (all r-actions)
flight:(r_action(923, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 924, kind al, generated (all r-actions)
flight:(r_action(924, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 925, kind al, generated (all r-actions)
flight:(r_action(925, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 926, kind al, generated (all r-actions)
flight:(r_action(926, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 927, kind al, generated (all r-actions)
flight:(r_action(927, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 928, kind al, generated (all r-actions)
flight:(r_action(928, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 929, kind al, generated (all r-actions)
flight:(r_action(929, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 930, kind al, generated (all r-actions)
flight:(r_action(930, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 931, kind al, generated (all r-actions)
flight:(r_action(931, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 932, kind al, generated (all r-actions)
flight:(r_action(932, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 933, kind al, generated (all r-actions)
flight:(r_action(933, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 934, kind al, generated (all r-actions)
flight:(r_action(934, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 935, kind al, generated (all r-actions)
flight:(r_action(935, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 936, kind al, generated (all r-actions)
flight:(r_action(936, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 937, kind al, generated (all r-actions)
flight:(r_action(937, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 938, kind al, generated (all r-actions)
flight:(r_action(938, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 939, kind al, generated (all r-actions)
flight:(r_action(939, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 940, kind al, generated (all r-actions)
flight:(r_action(940, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 941, kind al, generated (all r-actions)
flight:(r_action(941, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 942, kind al, generated (all r-actions)
flight:(r_action(942, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 943, kind al, generated (all r-actions)
flight:(r_action(943, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 944, kind al, generated (all r-actions)
flight:(r_action(944, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 945, kind al, generated (all r-actions)
flight:(r_action(945, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 946, kind al, generated (all r-actions)
flight:(r_action(946, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 947, kind al, generated (all r-actions)
flight:(r_action(947, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 948, kind al, generated (all r-actions)
flight:(r_action(948, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 949, kind al, generated (all r-actions)
flight:(r_action(949, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 950, kind al, generated (all r-actions)
flight:(r_action(950, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 951, kind al, generated (all r-actions)
flight:(r_action(951, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 952, kind al, generated (all r-actions)
flight:(r_action(952, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 953, kind al, generated (all r-actions)
flight:(r_action(953, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 954, kind al, generated (all r-actions)
flight:(r_action(954, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 955, kind al, generated (all r-actions)
flight:(r_action(955, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 956, kind al, generated (all r-actions)
flight:(r_action(956, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 957, kind al, generated (all r-actions)
flight:(r_action(957, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 958, kind al, generated (all r-actions)
flight:(r_action(958, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 959, kind al, generated (all r-actions)
flight:(r_action(959, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 960, kind al, generated (all r-actions)
flight:(r_action(960, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 961, kind al, generated (all r-actions)
flight:(r_action(961, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 962, kind al, generated (all r-actions)
flight:(r_action(962, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 963, kind al, generated (all r-actions)
flight:(r_action(963, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 964, kind al, generated (all r-actions)
flight:(r_action(964, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 965, kind al, generated (all r-actions)
flight:(r_action(965, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 966, kind al, generated (all r-actions)
flight:(r_action(966, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 967, kind al, generated (all r-actions)
flight:(r_action(967, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 968, kind al, generated (all r-actions)
flight:(r_action(968, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 969, kind al, generated (all r-actions)
flight:(r_action(969, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 970, kind al, generated (all r-actions)
flight:(r_action(970, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 971, kind al, generated (all r-actions)
flight:(r_action(971, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 972, kind al, generated (all r-actions)
flight:(r_action(972, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 973, kind al, generated (all r-actions)
flight:(r_action(973, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 974, kind al, generated (all r-actions)
flight:(r_action(974, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 975, kind al, generated (all r-actions)
flight:(r_action(975, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 976, kind al, generated (all r-actions)
flight:(r_action(976, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 977, kind al, generated (all r-actions)
flight:(r_action(977, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 978, kind al, generated (all r-actions)
flight:(r_action(978, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 979, kind al, generated (all r-actions)
flight:(r_action(979, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 980, kind al, generated (all r-actions)
flight:(r_action(980, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 981, kind al, generated (all r-actions)
flight:(r_action(981, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 982, kind al, generated (all r-actions)
flight:(r_action(982, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 983, kind al, generated (all r-actions)
flight:(r_action(983, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 984, kind al, generated (all r-actions)
flight:(r_action(984, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 985, kind al, generated (all r-actions)
flight:(r_action(985, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 986, kind al, generated (all r-actions)
flight:(r_action(986, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 987, kind al, generated (all r-actions)
flight:(r_action(987, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 988, kind al, generated (all r-actions)
flight:(r_action(988, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 989, kind al, generated (all r-actions)
flight:(r_action(989, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 990, kind al, generated (all r-actions)
flight:(r_action(990, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 991, kind al, generated (all r-actions)
flight:(r_action(991, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 992, kind al, generated (all r-actions)
flight:(r_action(992, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 993, kind al, generated (all r-actions)
flight:(r_action(993, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 994, kind al, generated (all r-actions)
flight:(r_action(994, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 995, kind al, generated (all r-actions)
flight:(r_action(995, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 996, kind al, generated (all r-actions)
flight:(r_action(996, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 997, kind al, generated (all r-actions)
flight:(r_action(997, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 998, kind al, generated (all r-actions)
flight:(r_action(998, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 999, kind al, generated (all r-actions)
flight:(r_action(999, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 1000, kind al, generated (all r-actions)
flight:(r_action(1000, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 1001, kind al, generated (all r-actions)
flight:(r_action(1001, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 1002, kind al, generated (all r-actions)
flight:(r_action(1002, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 1003, kind al, generated (all r-actions)
flight:(r_action(1003, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 1004, kind al, generated (all r-actions)
flight:(r_action(1004, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 1005, kind al, generated (all r-actions)
flight:(r_action(1005, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 1006, kind al, generated (all r-actions)
flight:(r_action(1006, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 1007, kind al, generated (all r-actions)
flight:(r_action(1007, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 1008, kind al, generated (all r-actions)
flight:(r_action(1008, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 1009, kind al, generated (all r-actions)
flight:(r_action(1009, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 1010, kind al, generated (all r-actions)
flight:(r_action(1010, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 1011, kind al, generated (all r-actions)
flight:(r_action(1011, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 1012, kind al, generated (all r-actions)
flight:(r_action(1012, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 1013, kind al, generated (all r-actions)
flight:(r_action(1013, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 1014, kind al, generated (all r-actions)
flight:(r_action(1014, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 1015, kind al, generated (all r-actions)
flight:(r_action(1015, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 1016, kind al, generated (all r-actions)
flight:(r_action(1016, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 1017, kind al, generated (all r-actions)
flight:(r_action(1017, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 1018, kind al, generated (all r-actions)
flight:(r_action(1018, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 1019, kind al, generated (all r-actions)
flight:(r_action(1019, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 1020, kind al, generated (all r-actions)
flight:(r_action(1020, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 1021, kind al, generated (all r-actions)
flight:(r_action(1021, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 1022, kind al, generated (all r-actions)
flight:(r_action(1022, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 1023, kind al, generated (all r-actions)
flight:(r_action(1023, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 1024, kind al, generated (all r-actions)
flight:(r_action(1024, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 1025, kind al, generated (all r-actions)
flight:(r_action(1025, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 1026, kind al, generated (all r-actions)
flight:(r_action(1026, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 1027, kind al, generated (all r-actions)
flight:(r_action(1027, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 1028, kind al, generated (all r-actions)
flight:(r_action(1028, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 1029, kind al, generated (all r-actions)
flight:(r_action(1029, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 1030, kind al, generated (all r-actions)
flight:(r_action(1030, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 1031, kind al, generated (all r-actions)
flight:(r_action(1031, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 1032, kind al, generated (all r-actions)
flight:(r_action(1032, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 1033, kind al, generated (all r-actions)
flight:(r_action(1033, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 1034, kind al, generated (all r-actions)
flight:(r_action(1034, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 1035, kind al, generated (all r-actions)
flight:(r_action(1035, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 1036, kind al, generated (all r-actions)
flight:(r_action(1036, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 1037, kind al, generated (all r-actions)
flight:(r_action(1037, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 1038, kind al, generated (all r-actions)
flight:(r_action(1038, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 1039, kind al, generated (all r-actions)
flight:(r_action(1039, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 1040, kind al, generated (all r-actions)
flight:(r_action(1040, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 1041, kind al, generated (all r-actions)
flight:(r_action(1041, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 1042, kind al, generated (all r-actions)
flight:(r_action(1042, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 1043, kind al, generated (all r-actions)
flight:(r_action(1043, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 1044, kind al, generated (all r-actions)
flight:(r_action(1044, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 1045, kind al, generated (all r-actions)
flight:(r_action(1045, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 1046, kind al, generated (all r-actions)
flight:(r_action(1046, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 1047, kind al, generated (all r-actions)
flight:(r_action(1047, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 1048, kind al, generated (all r-actions)
flight:(r_action(1048, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 1049, kind al, generated (all r-actions)
flight:(r_action(1049, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 1050, kind al, generated (all r-actions)
flight:(r_action(1050, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 1051, kind al, generated (all r-actions)
flight:(r_action(1051, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 1052, kind al, generated (all r-actions)
flight:(r_action(1052, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 1053, kind al, generated (all r-actions)
flight:(r_action(1053, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 1054, kind al, generated (all r-actions)
flight:(r_action(1054, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 1055, kind al, generated (all r-actions)
flight:(r_action(1055, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 1056, kind al, generated (all r-actions)
flight:(r_action(1056, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 1057, kind al, generated (all r-actions)
flight:(r_action(1057, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 1058, kind al, generated (all r-actions)
flight:(r_action(1058, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 1059, kind al, generated (all r-actions)
flight:(r_action(1059, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 1060, kind al, generated (all r-actions)
flight:(r_action(1060, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 1061, kind al, generated (all r-actions)
flight:(r_action(1061, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 1062, kind al, generated (all r-actions)
flight:(r_action(1062, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 1063, kind al, generated (all r-actions)
flight:(r_action(1063, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 1064, kind al, generated (all r-actions)
flight:(r_action(1064, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 1065, kind al, generated (all r-actions)
flight:(r_action(1065, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 1066, kind al, generated (all r-actions)
flight:(r_action(1066, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 1067, kind al, generated (all r-actions)
flight:(r_action(1067, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 1068, kind al, generated (all r-actions)
flight:(r_action(1068, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 1069, kind al, generated (all r-actions)
flight:(r_action(1069, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 1070, kind al, generated (all r-actions)
flight:(r_action(1070, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 1071, kind al, generated (all r-actions)
flight:(r_action(1071, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 1072, kind al, generated (all r-actions)
flight:(r_action(1072, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 1073, kind al, generated (all r-actions)
flight:(r_action(1073, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 1074, kind al, generated (all r-actions)
flight:(r_action(1074, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 1075, kind al, generated (all r-actions)
flight:(r_action(1075, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 1076, kind al, generated (all r-actions)
flight:(r_action(1076, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 1077, kind al, generated (all r-actions)
flight:(r_action(1077, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 1078, kind al, generated (all r-actions)
flight:(r_action(1078, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 1079, kind al, generated (all r-actions)
flight:(r_action(1079, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 1080, kind al, generated (all r-actions)
flight:(r_action(1080, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 1081, kind al, generated (all r-actions)
flight:(r_action(1081, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 1082, kind al, generated (all r-actions)
flight:(r_action(1082, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 1083, kind al, generated (all r-actions)
flight:(r_action(1083, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 1084, kind al, generated (all r-actions)
flight:(r_action(1084, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 1085, kind al, generated (all r-actions)
flight:(r_action(1085, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 1086, kind al, generated (all r-actions)
flight:(r_action(1086, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 1087, kind al, generated (all r-actions)
flight:(r_action(1087, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 1088, kind al, generated (all r-actions)
flight:(r_action(1088, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 1089, kind al, generated (all r-actions)
flight:(r_action(1089, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 1090, kind al, generated (all r-actions)
flight:(r_action(1090, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 1091, kind al, generated (all r-actions)
flight:(r_action(1091, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 1092, kind al, generated (all r-actions)
flight:(r_action(1092, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 1093, kind al, generated (all r-actions)
flight:(r_action(1093, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 1094, kind al, generated (all r-actions)
flight:(r_action(1094, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 1095, kind al, generated (all r-actions)
flight:(r_action(1095, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 1096, kind al, generated (all r-actions)
flight:(r_action(1096, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 1097, kind al, generated (all r-actions)
flight:(r_action(1097, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 1098, kind al, generated (all r-actions)
flight:(r_action(1098, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 1099, kind al, generated (all r-actions)
flight:(r_action(1099, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 1100, kind al, generated (all r-actions)
flight:(r_action(1100, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 1101, kind al, generated (all r-actions)
flight:(r_action(1101, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 1102, kind al, generated (all r-actions)
flight:(r_action(1102, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 1103, kind al, generated (all r-actions)
flight:(r_action(1103, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 1104, kind al, generated (all r-actions)
flight:(r_action(1104, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 1105, kind al, generated (all r-actions)
flight:(r_action(1105, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 1106, kind al, generated (all r-actions)
flight:(r_action(1106, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 1107, kind al, generated (all r-actions)
flight:(r_action(1107, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 1108, kind al, generated (all r-actions)
flight:(r_action(1108, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 1109, kind al, generated (all r-actions)
flight:(r_action(1109, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 1110, kind al, generated (all r-actions)
flight:(r_action(1110, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 1111, kind al, generated (all r-actions)
flight:(r_action(1111, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 1112, kind al, generated (all r-actions)
flight:(r_action(1112, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 1113, kind al, generated (all r-actions)
flight:(r_action(1113, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 1114, kind al, generated (all r-actions)
flight:(r_action(1114, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 1115, kind al, generated (all r-actions)
flight:(r_action(1115, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 1116, kind al, generated (all r-actions)
flight:(r_action(1116, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 1117, kind al, generated (all r-actions)
flight:(r_action(1117, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 1118, kind al, generated (all r-actions)
flight:(r_action(1118, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 1119, kind al, generated (all r-actions)
flight:(r_action(1119, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 1120, kind al, generated (all r-actions)
flight:(r_action(1120, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 1121, kind al, generated (all r-actions)
flight:(r_action(1121, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 1122, kind al, generated (all r-actions)
flight:(r_action(1122, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 1123, kind al, generated (all r-actions)
flight:(r_action(1123, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 1124, kind al, generated (all r-actions)
flight:(r_action(1124, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 1125, kind al, generated (all r-actions)
flight:(r_action(1125, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 1, kind el, generated (all r-actions)
flight:(r_action(1, el, A, move_stick(fardown)):-distance_goal(A, close), elevation_goal(A, far_up)).

% r-action 2, kind el, generated (all r-actions)
flight:(r_action(2, el, A, move_stick(down)):-distance_goal(A, close), elevation_goal(A, far_up)).

% r-action 3, kind el, generated (all r-actions)
flight:(r_action(3, el, A, move_stick(nil)):-distance_goal(A, close), elevation_goal(A, far_up)).

% r-action 4, kind el, generated (all r-actions)
flight:(r_action(4, el, A, move_stick(up)):-distance_goal(A, close), elevation_goal(A, far_up)).

% r-action 5, kind el, generated (all r-actions)
flight:(r_action(5, el, A, move_stick(farup)):-distance_goal(A, close), elevation_goal(A, far_up)).

% r-action 6, kind el, generated (all r-actions)
flight:(r_action(6, el, A, move_stick(fardown)):-distance_goal(A, close), elevation_goal(A, up)).

% r-action 7, kind el, generated (all r-actions)
flight:(r_action(7, el, A, move_stick(down)):-distance_goal(A, close), elevation_goal(A, up)).

% r-action 8, kind el, generated (all r-actions)
flight:(r_action(8, el, A, move_stick(nil)):-distance_goal(A, close), elevation_goal(A, up)).

% r-action 9, kind el, generated (all r-actions)
flight:(r_action(9, el, A, move_stick(up)):-distance_goal(A, close), elevation_goal(A, up)).

% r-action 10, kind el, generated (all r-actions)
flight:(r_action(10, el, A, move_stick(farup)):-distance_goal(A, close), elevation_goal(A, up)).

% r-action 11, kind el, generated (all r-actions)
flight:(r_action(11, el, A, move_stick(fardown)):-distance_goal(A, close), elevation_goal(A, in_front)).

% r-action 12, kind el, generated (all r-actions)
flight:(r_action(12, el, A, move_stick(down)):-distance_goal(A, close), elevation_goal(A, in_front)).

% r-action 13, kind el, generated (all r-actions)
flight:(r_action(13, el, A, move_stick(nil)):-distance_goal(A, close), elevation_goal(A, in_front)).

% r-action 14, kind el, generated (all r-actions)
flight:(r_action(14, el, A, move_stick(up)):-distance_goal(A, close), elevation_goal(A, in_front)).

% r-action 15, kind el, generated (all r-actions)
flight:(r_action(15, el, A, move_stick(farup)):-distance_goal(A, close), elevation_goal(A, in_front)).

% r-action 16, kind el, generated (all r-actions)
flight:(r_action(16, el, A, move_stick(fardown)):-distance_goal(A, close), elevation_goal(A, down)).

% r-action 17, kind el, generated (all r-actions)
flight:(r_action(17, el, A, move_stick(down)):-distance_goal(A, close), elevation_goal(A, down)).

% r-action 18, kind el, generated (all r-actions)
flight:(r_action(18, el, A, move_stick(nil)):-distance_goal(A, close), elevation_goal(A, down)).

% r-action 19, kind el, generated (all r-actions)
flight:(r_action(19, el, A, move_stick(up)):-distance_goal(A, close), elevation_goal(A, down)).

% r-action 20, kind el, generated (all r-actions)
flight:(r_action(20, el, A, move_stick(farup)):-distance_goal(A, close), elevation_goal(A, down)).

% r-action 21, kind el, generated (all r-actions)
flight:(r_action(21, el, A, move_stick(fardown)):-distance_goal(A, close), elevation_goal(A, far_down)).

% r-action 22, kind el, generated (all r-actions)
flight:(r_action(22, el, A, move_stick(down)):-distance_goal(A, close), elevation_goal(A, far_down)).

% r-action 23, kind el, generated (all r-actions)
flight:(r_action(23, el, A, move_stick(nil)):-distance_goal(A, close), elevation_goal(A, far_down)).

% r-action 24, kind el, generated (all r-actions)
flight:(r_action(24, el, A, move_stick(up)):-distance_goal(A, close), elevation_goal(A, far_down)).

% r-action 25, kind el, generated (all r-actions)
flight:(r_action(25, el, A, move_stick(farup)):-distance_goal(A, close), elevation_goal(A, far_down)).

% r-action 26, kind el, generated (all r-actions)
flight:(r_action(26, el, A, move_stick(fardown)):-distance_goal(A, near), elevation_goal(A, far_up)).

% r-action 27, kind el, generated (all r-actions)
flight:(r_action(27, el, A, move_stick(down)):-distance_goal(A, near), elevation_goal(A, far_up)).

% r-action 28, kind el, generated (all r-actions)
flight:(r_action(28, el, A, move_stick(nil)):-distance_goal(A, near), elevation_goal(A, far_up)).

% r-action 29, kind el, generated (all r-actions)
flight:(r_action(29, el, A, move_stick(up)):-distance_goal(A, near), elevation_goal(A, far_up)).

% r-action 30, kind el, generated (all r-actions)
flight:(r_action(30, el, A, move_stick(farup)):-distance_goal(A, near), elevation_goal(A, far_up)).

% r-action 31, kind el, generated (all r-actions)
flight:(r_action(31, el, A, move_stick(fardown)):-distance_goal(A, near), elevation_goal(A, up)).

% r-action 32, kind el, generated (all r-actions)
flight:(r_action(32, el, A, move_stick(down)):-distance_goal(A, near), elevation_goal(A, up)).

% r-action 33, kind el, generated (all r-actions)
flight:(r_action(33, el, A, move_stick(nil)):-distance_goal(A, near), elevation_goal(A, up)).

% r-action 34, kind el, generated (all r-actions)
flight:(r_action(34, el, A, move_stick(up)):-distance_goal(A, near), elevation_goal(A, up)).

% r-action 35, kind el, generated (all r-actions)
flight:(r_action(35, el, A, move_stick(farup)):-distance_goal(A, near), elevation_goal(A, up)).

% r-action 36, kind el, generated (all r-actions)
flight:(r_action(36, el, A, move_stick(fardown)):-distance_goal(A, near), elevation_goal(A, in_front)).

% r-action 37, kind el, generated (all r-actions)
flight:(r_action(37, el, A, move_stick(down)):-distance_goal(A, near), elevation_goal(A, in_front)).

% r-action 38, kind el, generated (all r-actions)
flight:(r_action(38, el, A, move_stick(nil)):-distance_goal(A, near), elevation_goal(A, in_front)).

% r-action 39, kind el, generated (all r-actions)
flight:(r_action(39, el, A, move_stick(up)):-distance_goal(A, near), elevation_goal(A, in_front)).

% r-action 40, kind el, generated (all r-actions)
flight:(r_action(40, el, A, move_stick(farup)):-distance_goal(A, near), elevation_goal(A, in_front)).

% r-action 41, kind el, generated (all r-actions)
flight:(r_action(41, el, A, move_stick(fardown)):-distance_goal(A, near), elevation_goal(A, down)).

% r-action 42, kind el, generated (all r-actions)
flight:(r_action(42, el, A, move_stick(down)):-distance_goal(A, near), elevation_goal(A, down)).

% r-action 43, kind el, generated (all r-actions)
flight:(r_action(43, el, A, move_stick(nil)):-distance_goal(A, near), elevation_goal(A, down)).

% r-action 44, kind el, generated (all r-actions)
flight:(r_action(44, el, A, move_stick(up)):-distance_goal(A, near), elevation_goal(A, down)).

% r-action 45, kind el, generated (all r-actions)
flight:(r_action(45, el, A, move_stick(farup)):-distance_goal(A, near), elevation_goal(A, down)).

% r-action 46, kind el, generated (all r-actions)
flight:(r_action(46, el, A, move_stick(fardown)):-distance_goal(A, near), elevation_goal(A, far_down)).

% r-action 47, kind el, generated (all r-actions)
flight:(r_action(47, el, A, move_stick(down)):-distance_goal(A, near), elevation_goal(A, far_down)).

% r-action 48, kind el, generated (all r-actions)
flight:(r_action(48, el, A, move_stick(nil)):-distance_goal(A, near), elevation_goal(A, far_down)).

% r-action 49, kind el, generated (all r-actions)
flight:(r_action(49, el, A, move_stick(up)):-distance_goal(A, near), elevation_goal(A, far_down)).

% r-action 50, kind el, generated (all r-actions)
flight:(r_action(50, el, A, move_stick(farup)):-distance_goal(A, near), elevation_goal(A, far_down)).

% r-action 51, kind el, generated (all r-actions)
flight:(r_action(51, el, A, move_stick(fardown)):-distance_goal(A, far), elevation_goal(A, far_up)).

% r-action 52, kind el, generated (all r-actions)
flight:(r_action(52, el, A, move_stick(down)):-distance_goal(A, far), elevation_goal(A, far_up)).

% r-action 53, kind el, generated (all r-actions)
flight:(r_action(53, el, A, move_stick(nil)):-distance_goal(A, far), elevation_goal(A, far_up)).

% r-action 54, kind el, generated (all r-actions)
flight:(r_action(54, el, A, move_stick(up)):-distance_goal(A, far), elevation_goal(A, far_up)).

% r-action 55, kind el, generated (all r-actions)
flight:(r_action(55, el, A, move_stick(farup)):-distance_goal(A, far), elevation_goal(A, far_up)).

% r-action 56, kind el, generated (all r-actions)
flight:(r_action(56, el, A, move_stick(fardown)):-distance_goal(A, far), elevation_goal(A, up)).

% r-action 57, kind el, generated (all r-actions)
flight:(r_action(57, el, A, move_stick(down)):-distance_goal(A, far), elevation_goal(A, up)).

% r-action 58, kind el, generated (all r-actions)
flight:(r_action(58, el, A, move_stick(nil)):-distance_goal(A, far), elevation_goal(A, up)).

% r-action 59, kind el, generated (all r-actions)
flight:(r_action(59, el, A, move_stick(up)):-distance_goal(A, far), elevation_goal(A, up)).

% r-action 60, kind el, generated (all r-actions)
flight:(r_action(60, el, A, move_stick(farup)):-distance_goal(A, far), elevation_goal(A, up)).

% r-action 61, kind el, generated (all r-actions)
flight:(r_action(61, el, A, move_stick(fardown)):-distance_goal(A, far), elevation_goal(A, in_front)).

% r-action 62, kind el, generated (all r-actions)
flight:(r_action(62, el, A, move_stick(down)):-distance_goal(A, far), elevation_goal(A, in_front)).

% r-action 63, kind el, generated (all r-actions)
flight:(r_action(63, el, A, move_stick(nil)):-distance_goal(A, far), elevation_goal(A, in_front)).

% r-action 64, kind el, generated (all r-actions)
flight:(r_action(64, el, A, move_stick(up)):-distance_goal(A, far), elevation_goal(A, in_front)).

% r-action 65, kind el, generated (all r-actions)
flight:(r_action(65, el, A, move_stick(farup)):-distance_goal(A, far), elevation_goal(A, in_front)).

% r-action 66, kind el, generated (all r-actions)
flight:(r_action(66, el, A, move_stick(fardown)):-distance_goal(A, far), elevation_goal(A, down)).

% r-action 67, kind el, generated (all r-actions)
flight:(r_action(67, el, A, move_stick(down)):-distance_goal(A, far), elevation_goal(A, down)).

% r-action 68, kind el, generated (all r-actions)
flight:(r_action(68, el, A, move_stick(nil)):-distance_goal(A, far), elevation_goal(A, down)).

% r-action 69, kind el, generated (all r-actions)
flight:(r_action(69, el, A, move_stick(up)):-distance_goal(A, far), elevation_goal(A, down)).

% r-action 70, kind el, generated (all r-actions)
flight:(r_action(70, el, A, move_stick(farup)):-distance_goal(A, far), elevation_goal(A, down)).

% r-action 71, kind el, generated (all r-actions)
flight:(r_action(71, el, A, move_stick(fardown)):-distance_goal(A, far), elevation_goal(A, far_down)).

% r-action 72, kind el, generated (all r-actions)
flight:(r_action(72, el, A, move_stick(down)):-distance_goal(A, far), elevation_goal(A, far_down)).

% r-action 73, kind el, generated (all r-actions)
flight:(r_action(73, el, A, move_stick(nil)):-distance_goal(A, far), elevation_goal(A, far_down)).

% r-action 74, kind el, generated (all r-actions)
flight:(r_action(74, el, A, move_stick(up)):-distance_goal(A, far), elevation_goal(A, far_down)).

% r-action 75, kind el, generated (all r-actions)
flight:(r_action(75, el, A, move_stick(farup)):-distance_goal(A, far), elevation_goal(A, far_down)).
