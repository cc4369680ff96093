%  r-actions induced by pyrelrl for domain module flight.
%  Consult after the domain's rules.pl; each clause is an ordinary r-action.
:- multifile flight:r_action/4, flight:r_action/5.
:- dynamic flight:r_action/4, flight:r_action/5.

% r-action 1, kind al, from traces/00_pid.jsonl frame 0
flight:(r_action(1, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 1, kind el, from traces/00_pid.jsonl frame 0
flight:(r_action(1, el, A, move_stick(up)):-distance_goal(A, far), elevation_goal(A, in_front)).

% r-action 2, kind el, from traces/00_pid.jsonl frame 2
flight:(r_action(2, el, A, move_stick(nil)):-distance_goal(A, far), elevation_goal(A, in_front)).

% r-action 3, kind el, from traces/00_pid.jsonl frame 38
flight:(r_action(3, el, A, move_stick(down)):-distance_goal(A, far), elevation_goal(A, in_front)).

% r-action 2, kind al, from traces/00_pid.jsonl frame 253
flight:(r_action(2, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 4, kind el, from traces/00_pid.jsonl frame 253
flight:(r_action(4, el, A, move_stick(nil)):-distance_goal(A, near), elevation_goal(A, in_front)).

% r-action 5, kind el, from traces/00_pid.jsonl frame 254
flight:(r_action(5, el, A, move_stick(up)):-distance_goal(A, near), elevation_goal(A, in_front)).

% r-action 3, kind al, from traces/00_pid.jsonl frame 282
flight:(r_action(3, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 6, kind el, from traces/00_pid.jsonl frame 282
flight:(r_action(6, el, A, move_stick(nil)):-distance_goal(A, close), elevation_goal(A, in_front)).

% r-action 4, kind al, from traces/00_pid.jsonl frame 284
flight:(r_action(4, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 5, kind al, from traces/00_pid.jsonl frame 285
flight:(r_action(5, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 6, kind al, from traces/00_pid.jsonl frame 286
flight:(r_action(6, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 7, kind al, from traces/00_pid.jsonl frame 287
flight:(r_action(7, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 8, kind al, from traces/00_pid.jsonl frame 288
flight:(r_action(8, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 9, kind al, from traces/00_pid.jsonl frame 289
flight:(r_action(9, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 10, kind al, from traces/00_pid.jsonl frame 290
flight:(r_action(10, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 11, kind al, from traces/00_pid.jsonl frame 291
flight:(r_action(11, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 7, kind el, from traces/00_pid.jsonl frame 291
flight:(r_action(7, el, A, move_stick(farup)):-distance_goal(A, far), elevation_goal(A, in_front)).

% r-action 12, kind al, from traces/00_pid.jsonl frame 295
flight:(r_action(12, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 13, kind al, from traces/00_pid.jsonl frame 304
flight:(r_action(13, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 14, kind al, from traces/00_pid.jsonl frame 315
flight:(r_action(14, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 15, kind al, from traces/00_pid.jsonl frame 320
flight:(r_action(15, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 16, kind al, from traces/00_pid.jsonl frame 331
flight:(r_action(16, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 17, kind al, from traces/00_pid.jsonl frame 332
flight:(r_action(17, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 18, kind al, from traces/00_pid.jsonl frame 380
flight:(r_action(18, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 8, kind el, from traces/00_pid.jsonl frame 574
flight:(r_action(8, el, A, move_stick(farup)):-distance_goal(A, near), elevation_goal(A, in_front)).

% r-action 19, kind al, from traces/00_pid.jsonl frame 604
flight:(r_action(19, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 9, kind el, from traces/00_pid.jsonl frame 604
flight:(r_action(9, el, A, move_stick(up)):-distance_goal(A, close), elevation_goal(A, in_front)).

% r-action 20, kind al, from traces/00_pid.jsonl frame 605
flight:(r_action(20, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 10, kind el, from traces/00_pid.jsonl frame 605
flight:(r_action(10, el, A, move_stick(farup)):-distance_goal(A, close), elevation_goal(A, in_front)).

% r-action 21, kind al, from traces/00_pid.jsonl frame 606
flight:(r_action(21, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 22, kind al, from traces/00_pid.jsonl frame 607
flight:(r_action(22, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 11, kind el, from traces/00_pid.jsonl frame 607
flight:(r_action(11, el, A, move_stick(farup)):-distance_goal(A, close), elevation_goal(A, up)).

% r-action 12, kind el, from traces/00_pid.jsonl frame 608
flight:(r_action(12, el, A, move_stick(fardown)):-distance_goal(A, far), elevation_goal(A, in_front)).

% r-action 23, kind al, from traces/00_pid.jsonl frame 913
flight:(r_action(23, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 13, kind el, from traces/00_pid.jsonl frame 913
flight:(r_action(13, el, A, move_stick(down)):-distance_goal(A, close), elevation_goal(A, in_front)).

% r-action 24, kind al, from traces/00_pid.jsonl frame 914
flight:(r_action(24, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 25, kind al, from traces/00_pid.jsonl frame 916
flight:(r_action(25, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 26, kind al, from traces/00_pid.jsonl frame 917
flight:(r_action(26, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 27, kind al, from traces/00_pid.jsonl frame 918
flight:(r_action(27, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 28, kind al, from traces/00_pid.jsonl frame 919
flight:(r_action(28, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 29, kind al, from traces/00_pid.jsonl frame 922
flight:(r_action(29, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 30, kind al, from traces/00_pid.jsonl frame 932
flight:(r_action(30, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 14, kind el, from traces/00_pid.jsonl frame 1207
flight:(r_action(14, el, A, move_stick(down)):-distance_goal(A, near), elevation_goal(A, in_front)).

% r-action 31, kind al, from traces/00_pid.jsonl frame 1222
flight:(r_action(31, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 32, kind al, from traces/00_pid.jsonl frame 1226
flight:(r_action(32, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 33, kind al, from traces/00_pid.jsonl frame 1227
flight:(r_action(33, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 34, kind al, from traces/00_pid.jsonl frame 1229
flight:(r_action(34, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 35, kind al, from traces/00_pid.jsonl frame 1233
flight:(r_action(35, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 15, kind el, from traces/00_pid.jsonl frame 1233
flight:(r_action(15, el, A, move_stick(farup)):-distance_goal(A, far), elevation_goal(A, up)).

% r-action 16, kind el, from traces/00_pid.jsonl frame 1235
flight:(r_action(16, el, A, move_stick(up)):-distance_goal(A, far), elevation_goal(A, up)).

% r-action 36, kind al, from traces/00_pid.jsonl frame 1523
flight:(r_action(36, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 37, kind al, from traces/00_pid.jsonl frame 1524
flight:(r_action(37, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 38, kind al, from traces/00_pid.jsonl frame 1888
flight:(r_action(38, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 39, kind al, from traces/00_pid.jsonl frame 1891
flight:(r_action(39, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 40, kind al, from traces/00_pid.jsonl frame 1895
flight:(r_action(40, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 41, kind al, from traces/00_pid.jsonl frame 1896
flight:(r_action(41, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 42, kind al, from traces/00_pid.jsonl frame 2156
flight:(r_action(42, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 43, kind al, from traces/01_pid-noisy.jsonl frame 3
flight:(r_action(43, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 44, kind al, from traces/01_pid-noisy.jsonl frame 6
flight:(r_action(44, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 45, kind al, from traces/01_pid-noisy.jsonl frame 263
flight:(r_action(45, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 46, kind al, from traces/01_pid-noisy.jsonl frame 283
flight:(r_action(46, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 47, kind al, from traces/01_pid-noisy.jsonl frame 284
flight:(r_action(47, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 48, kind al, from traces/01_pid-noisy.jsonl frame 286
flight:(r_action(48, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 49, kind al, from traces/01_pid-noisy.jsonl frame 320
flight:(r_action(49, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 50, kind al, from traces/01_pid-noisy.jsonl frame 385
flight:(r_action(50, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 51, kind al, from traces/01_pid-noisy.jsonl frame 395
flight:(r_action(51, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 52, kind al, from traces/01_pid-noisy.jsonl frame 607
flight:(r_action(52, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 53, kind al, from traces/01_pid-noisy.jsonl frame 639
flight:(r_action(53, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 54, kind al, from traces/01_pid-noisy.jsonl frame 914
flight:(r_action(54, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 17, kind el, from traces/01_pid-noisy.jsonl frame 914
flight:(r_action(17, el, A, move_stick(fardown)):-distance_goal(A, close), elevation_goal(A, down)).

% r-action 55, kind al, from traces/01_pid-noisy.jsonl frame 926
flight:(r_action(55, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 56, kind al, from traces/01_pid-noisy.jsonl frame 969
flight:(r_action(56, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 57, kind al, from traces/01_pid-noisy.jsonl frame 1229
flight:(r_action(57, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 58, kind al, from traces/01_pid-noisy.jsonl frame 1530
flight:(r_action(58, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 59, kind al, from traces/01_pid-noisy.jsonl frame 1897
flight:(r_action(59, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 60, kind al, from traces/01_pid-noisy.jsonl frame 1906
flight:(r_action(60, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 18, kind el, from traces/01_pid-noisy.jsonl frame 2154
flight:(r_action(18, el, A, move_stick(fardown)):-distance_goal(A, near), elevation_goal(A, in_front)).

% r-action 19, kind el, from traces/01_pid-noisy.jsonl frame 2165
flight:(r_action(19, el, A, move_stick(fardown)):-distance_goal(A, close), elevation_goal(A, in_front)).

% r-action 61, kind al, from traces/01_pid-noisy.jsonl frame 2167
flight:(r_action(61, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 62, kind al, from traces/01_pid-noisy.jsonl frame 2454
flight:(r_action(62, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 63, kind al, from traces/02_pid-laggy.jsonl frame 63
flight:(r_action(63, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 64, kind al, from traces/02_pid-laggy.jsonl frame 70
flight:(r_action(64, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 65, kind al, from traces/02_pid-laggy.jsonl frame 72
flight:(r_action(65, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 66, kind al, from traces/02_pid-laggy.jsonl frame 74
flight:(r_action(66, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 67, kind al, from traces/02_pid-laggy.jsonl frame 77
flight:(r_action(67, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 68, kind al, from traces/02_pid-laggy.jsonl frame 81
flight:(r_action(68, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 69, kind al, from traces/02_pid-laggy.jsonl frame 83
flight:(r_action(69, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 70, kind al, from traces/02_pid-laggy.jsonl frame 85
flight:(r_action(70, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 71, kind al, from traces/02_pid-laggy.jsonl frame 89
flight:(r_action(71, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 72, kind al, from traces/02_pid-laggy.jsonl frame 91
flight:(r_action(72, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 73, kind al, from traces/02_pid-laggy.jsonl frame 92
flight:(r_action(73, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 74, kind al, from traces/02_pid-laggy.jsonl frame 93
flight:(r_action(74, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 75, kind al, from traces/02_pid-laggy.jsonl frame 97
flight:(r_action(75, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 76, kind al, from traces/02_pid-laggy.jsonl frame 100
flight:(r_action(76, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 77, kind al, from traces/02_pid-laggy.jsonl frame 103
flight:(r_action(77, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 78, kind al, from traces/02_pid-laggy.jsonl frame 105
flight:(r_action(78, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 79, kind al, from traces/02_pid-laggy.jsonl frame 111
flight:(r_action(79, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 80, kind al, from traces/02_pid-laggy.jsonl frame 126
flight:(r_action(80, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 81, kind al, from traces/02_pid-laggy.jsonl frame 129
flight:(r_action(81, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 82, kind al, from traces/02_pid-laggy.jsonl frame 130
flight:(r_action(82, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 83, kind al, from traces/02_pid-laggy.jsonl frame 135
flight:(r_action(83, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 84, kind al, from traces/02_pid-laggy.jsonl frame 137
flight:(r_action(84, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 85, kind al, from traces/02_pid-laggy.jsonl frame 138
flight:(r_action(85, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 86, kind al, from traces/02_pid-laggy.jsonl frame 144
flight:(r_action(86, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 87, kind al, from traces/02_pid-laggy.jsonl frame 146
flight:(r_action(87, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 88, kind al, from traces/02_pid-laggy.jsonl frame 147
flight:(r_action(88, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 89, kind al, from traces/02_pid-laggy.jsonl frame 156
flight:(r_action(89, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 90, kind al, from traces/02_pid-laggy.jsonl frame 160
flight:(r_action(90, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 91, kind al, from traces/02_pid-laggy.jsonl frame 164
flight:(r_action(91, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 92, kind al, from traces/02_pid-laggy.jsonl frame 166
flight:(r_action(92, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 93, kind al, from traces/02_pid-laggy.jsonl frame 169
flight:(r_action(93, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 94, kind al, from traces/02_pid-laggy.jsonl frame 176
flight:(r_action(94, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 95, kind al, from traces/02_pid-laggy.jsonl frame 177
flight:(r_action(95, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 96, kind al, from traces/02_pid-laggy.jsonl frame 178
flight:(r_action(96, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 97, kind al, from traces/02_pid-laggy.jsonl frame 193
flight:(r_action(97, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 98, kind al, from traces/02_pid-laggy.jsonl frame 220
flight:(r_action(98, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 99, kind al, from traces/02_pid-laggy.jsonl frame 229
flight:(r_action(99, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 100, kind al, from traces/02_pid-laggy.jsonl frame 237
flight:(r_action(100, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 101, kind al, from traces/02_pid-laggy.jsonl frame 239
flight:(r_action(101, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 102, kind al, from traces/02_pid-laggy.jsonl frame 242
flight:(r_action(102, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 103, kind al, from traces/02_pid-laggy.jsonl frame 243
flight:(r_action(103, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 104, kind al, from traces/02_pid-laggy.jsonl frame 247
flight:(r_action(104, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 105, kind al, from traces/02_pid-laggy.jsonl frame 257
flight:(r_action(105, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 106, kind al, from traces/02_pid-laggy.jsonl frame 258
flight:(r_action(106, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 107, kind al, from traces/02_pid-laggy.jsonl frame 261
flight:(r_action(107, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 108, kind al, from traces/02_pid-laggy.jsonl frame 263
flight:(r_action(108, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 109, kind al, from traces/02_pid-laggy.jsonl frame 265
flight:(r_action(109, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 110, kind al, from traces/02_pid-laggy.jsonl frame 266
flight:(r_action(110, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 111, kind al, from traces/02_pid-laggy.jsonl frame 269
flight:(r_action(111, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 112, kind al, from traces/02_pid-laggy.jsonl frame 271
flight:(r_action(112, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 113, kind al, from traces/02_pid-laggy.jsonl frame 272
flight:(r_action(113, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 114, kind al, from traces/02_pid-laggy.jsonl frame 274
flight:(r_action(114, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 115, kind al, from traces/02_pid-laggy.jsonl frame 275
flight:(r_action(115, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 116, kind al, from traces/02_pid-laggy.jsonl frame 278
flight:(r_action(116, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 117, kind al, from traces/02_pid-laggy.jsonl frame 282
flight:(r_action(117, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 118, kind al, from traces/02_pid-laggy.jsonl frame 283
flight:(r_action(118, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 119, kind al, from traces/02_pid-laggy.jsonl frame 284
flight:(r_action(119, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 120, kind al, from traces/02_pid-laggy.jsonl frame 286
flight:(r_action(120, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 121, kind al, from traces/02_pid-laggy.jsonl frame 289
flight:(r_action(121, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 122, kind al, from traces/02_pid-laggy.jsonl frame 291
flight:(r_action(122, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 123, kind al, from traces/02_pid-laggy.jsonl frame 292
flight:(r_action(123, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 124, kind al, from traces/02_pid-laggy.jsonl frame 295
flight:(r_action(124, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 125, kind al, from traces/02_pid-laggy.jsonl frame 299
flight:(r_action(125, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 126, kind al, from traces/02_pid-laggy.jsonl frame 303
flight:(r_action(126, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 127, kind al, from traces/02_pid-laggy.jsonl frame 305
flight:(r_action(127, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 128, kind al, from traces/02_pid-laggy.jsonl frame 308
flight:(r_action(128, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 129, kind al, from traces/02_pid-laggy.jsonl frame 313
flight:(r_action(129, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 130, kind al, from traces/02_pid-laggy.jsonl frame 314
flight:(r_action(130, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 131, kind al, from traces/02_pid-laggy.jsonl frame 317
flight:(r_action(131, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 132, kind al, from traces/02_pid-laggy.jsonl frame 321
flight:(r_action(132, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 133, kind al, from traces/02_pid-laggy.jsonl frame 322
flight:(r_action(133, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 134, kind al, from traces/02_pid-laggy.jsonl frame 325
flight:(r_action(134, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 135, kind al, from traces/02_pid-laggy.jsonl frame 326
flight:(r_action(135, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 136, kind al, from traces/02_pid-laggy.jsonl frame 331
flight:(r_action(136, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 137, kind al, from traces/02_pid-laggy.jsonl frame 332
flight:(r_action(137, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 138, kind al, from traces/02_pid-laggy.jsonl frame 334
flight:(r_action(138, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 139, kind al, from traces/02_pid-laggy.jsonl frame 336
flight:(r_action(139, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 140, kind al, from traces/02_pid-laggy.jsonl frame 364
flight:(r_action(140, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 141, kind al, from traces/02_pid-laggy.jsonl frame 368
flight:(r_action(141, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 142, kind al, from traces/02_pid-laggy.jsonl frame 384
flight:(r_action(142, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 143, kind al, from traces/02_pid-laggy.jsonl frame 401
flight:(r_action(143, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 144, kind al, from traces/02_pid-laggy.jsonl frame 403
flight:(r_action(144, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 145, kind al, from traces/02_pid-laggy.jsonl frame 427
flight:(r_action(145, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 146, kind al, from traces/02_pid-laggy.jsonl frame 592
flight:(r_action(146, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 147, kind al, from traces/02_pid-laggy.jsonl frame 613
flight:(r_action(147, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 148, kind al, from traces/02_pid-laggy.jsonl frame 614
flight:(r_action(148, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 149, kind al, from traces/02_pid-laggy.jsonl frame 615
flight:(r_action(149, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 150, kind al, from traces/02_pid-laggy.jsonl frame 616
flight:(r_action(150, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 151, kind al, from traces/02_pid-laggy.jsonl frame 618
flight:(r_action(151, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 152, kind al, from traces/02_pid-laggy.jsonl frame 619
flight:(r_action(152, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 153, kind al, from traces/02_pid-laggy.jsonl frame 620
flight:(r_action(153, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 154, kind al, from traces/02_pid-laggy.jsonl frame 621
flight:(r_action(154, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 155, kind al, from traces/02_pid-laggy.jsonl frame 622
flight:(r_action(155, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 156, kind al, from traces/02_pid-laggy.jsonl frame 623
flight:(r_action(156, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 157, kind al, from traces/02_pid-laggy.jsonl frame 625
flight:(r_action(157, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 158, kind al, from traces/02_pid-laggy.jsonl frame 627
flight:(r_action(158, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 159, kind al, from traces/02_pid-laggy.jsonl frame 629
flight:(r_action(159, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 160, kind al, from traces/02_pid-laggy.jsonl frame 643
flight:(r_action(160, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 161, kind al, from traces/02_pid-laggy.jsonl frame 645
flight:(r_action(161, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 162, kind al, from traces/02_pid-laggy.jsonl frame 647
flight:(r_action(162, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 163, kind al, from traces/02_pid-laggy.jsonl frame 648
flight:(r_action(163, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 164, kind al, from traces/02_pid-laggy.jsonl frame 649
flight:(r_action(164, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 165, kind al, from traces/02_pid-laggy.jsonl frame 651
flight:(r_action(165, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 166, kind al, from traces/02_pid-laggy.jsonl frame 652
flight:(r_action(166, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 167, kind al, from traces/02_pid-laggy.jsonl frame 653
flight:(r_action(167, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 168, kind al, from traces/02_pid-laggy.jsonl frame 656
flight:(r_action(168, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 169, kind al, from traces/02_pid-laggy.jsonl frame 658
flight:(r_action(169, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 170, kind al, from traces/02_pid-laggy.jsonl frame 659
flight:(r_action(170, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 171, kind al, from traces/02_pid-laggy.jsonl frame 660
flight:(r_action(171, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 172, kind al, from traces/02_pid-laggy.jsonl frame 717
flight:(r_action(172, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 173, kind al, from traces/02_pid-laggy.jsonl frame 829
flight:(r_action(173, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 174, kind al, from traces/02_pid-laggy.jsonl frame 973
flight:(r_action(174, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 175, kind al, from traces/02_pid-laggy.jsonl frame 974
flight:(r_action(175, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 176, kind al, from traces/02_pid-laggy.jsonl frame 975
flight:(r_action(176, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 177, kind al, from traces/02_pid-laggy.jsonl frame 993
flight:(r_action(177, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 178, kind al, from traces/02_pid-laggy.jsonl frame 994
flight:(r_action(178, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 179, kind al, from traces/02_pid-laggy.jsonl frame 995
flight:(r_action(179, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 180, kind al, from traces/02_pid-laggy.jsonl frame 996
flight:(r_action(180, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 181, kind al, from traces/02_pid-laggy.jsonl frame 998
flight:(r_action(181, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 182, kind al, from traces/02_pid-laggy.jsonl frame 999
flight:(r_action(182, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 183, kind al, from traces/02_pid-laggy.jsonl frame 1001
flight:(r_action(183, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 184, kind al, from traces/02_pid-laggy.jsonl frame 1008
flight:(r_action(184, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 185, kind al, from traces/02_pid-laggy.jsonl frame 1012
flight:(r_action(185, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 186, kind al, from traces/02_pid-laggy.jsonl frame 1018
flight:(r_action(186, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 187, kind al, from traces/02_pid-laggy.jsonl frame 1087
flight:(r_action(187, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 188, kind al, from traces/02_pid-laggy.jsonl frame 1094
flight:(r_action(188, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 189, kind al, from traces/02_pid-laggy.jsonl frame 1304
flight:(r_action(189, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 190, kind al, from traces/02_pid-laggy.jsonl frame 1318
flight:(r_action(190, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 191, kind al, from traces/02_pid-laggy.jsonl frame 1327
flight:(r_action(191, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 192, kind al, from traces/02_pid-laggy.jsonl frame 1344
flight:(r_action(192, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 193, kind al, from traces/02_pid-laggy.jsonl frame 1346
flight:(r_action(193, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 194, kind al, from traces/02_pid-laggy.jsonl frame 1349
flight:(r_action(194, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 195, kind al, from traces/02_pid-laggy.jsonl frame 1350
flight:(r_action(195, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 20, kind el, from traces/02_pid-laggy.jsonl frame 1351
flight:(r_action(20, el, A, move_stick(farup)):-distance_goal(A, near), elevation_goal(A, up)).

% r-action 196, kind al, from traces/02_pid-laggy.jsonl frame 1353
flight:(r_action(196, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 197, kind al, from traces/02_pid-laggy.jsonl frame 1354
flight:(r_action(197, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 198, kind al, from traces/02_pid-laggy.jsonl frame 1664
flight:(r_action(198, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 199, kind al, from traces/02_pid-laggy.jsonl frame 1668
flight:(r_action(199, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 200, kind al, from traces/02_pid-laggy.jsonl frame 1673
flight:(r_action(200, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 201, kind al, from traces/02_pid-laggy.jsonl frame 1682
flight:(r_action(201, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 202, kind al, from traces/02_pid-laggy.jsonl frame 1693
flight:(r_action(202, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 203, kind al, from traces/02_pid-laggy.jsonl frame 1695
flight:(r_action(203, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 204, kind al, from traces/02_pid-laggy.jsonl frame 1703
flight:(r_action(204, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 205, kind al, from traces/02_pid-laggy.jsonl frame 1704
flight:(r_action(205, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 21, kind el, from traces/02_pid-laggy.jsonl frame 1708
flight:(r_action(21, el, A, move_stick(farup)):-distance_goal(A, far), elevation_goal(A, down)).

% r-action 22, kind el, from traces/02_pid-laggy.jsonl frame 1709
flight:(r_action(22, el, A, move_stick(nil)):-distance_goal(A, far), elevation_goal(A, down)).

% r-action 206, kind al, from traces/02_pid-laggy.jsonl frame 1732
flight:(r_action(206, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 207, kind al, from traces/02_pid-laggy.jsonl frame 1750
flight:(r_action(207, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 208, kind al, from traces/02_pid-laggy.jsonl frame 1754
flight:(r_action(208, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 23, kind el, from traces/02_pid-laggy.jsonl frame 2137
flight:(r_action(23, el, A, move_stick(nil)):-distance_goal(A, close), elevation_goal(A, down)).

% r-action 209, kind al, from traces/02_pid-laggy.jsonl frame 2138
flight:(r_action(209, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 210, kind al, from traces/02_pid-laggy.jsonl frame 2139
flight:(r_action(210, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 211, kind al, from traces/02_pid-laggy.jsonl frame 2176
flight:(r_action(211, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 212, kind al, from traces/02_pid-laggy.jsonl frame 2317
flight:(r_action(212, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 213, kind al, from traces/02_pid-laggy.jsonl frame 2399
flight:(r_action(213, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 214, kind al, from traces/02_pid-laggy.jsonl frame 2437
flight:(r_action(214, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 215, kind al, from traces/02_pid-laggy.jsonl frame 2441
flight:(r_action(215, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 216, kind al, from traces/02_pid-laggy.jsonl frame 2444
flight:(r_action(216, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 217, kind al, from traces/02_pid-laggy.jsonl frame 2555
flight:(r_action(217, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 218, kind al, from traces/02_pid-laggy.jsonl frame 2600
flight:(r_action(218, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 219, kind al, from traces/02_pid-laggy.jsonl frame 2624
flight:(r_action(219, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 220, kind al, from traces/02_pid-laggy.jsonl frame 2626
flight:(r_action(220, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 221, kind al, from traces/02_pid-laggy.jsonl frame 2766
flight:(r_action(221, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 222, kind al, from traces/02_pid-laggy.jsonl frame 2880
flight:(r_action(222, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 223, kind al, from traces/02_pid-laggy.jsonl frame 2913
flight:(r_action(223, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 224, kind al, from traces/03_novice.jsonl frame 145
flight:(r_action(224, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 225, kind al, from traces/03_novice.jsonl frame 263
flight:(r_action(225, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 226, kind al, from traces/03_novice.jsonl frame 280
flight:(r_action(226, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 227, kind al, from traces/03_novice.jsonl frame 281
flight:(r_action(227, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 228, kind al, from traces/03_novice.jsonl frame 282
flight:(r_action(228, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 24, kind el, from traces/03_novice.jsonl frame 284
flight:(r_action(24, el, A, move_stick(up)):-distance_goal(A, close), elevation_goal(A, up)).

% r-action 229, kind al, from traces/03_novice.jsonl frame 285
flight:(r_action(229, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 230, kind al, from traces/03_novice.jsonl frame 614
flight:(r_action(230, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 25, kind el, from traces/03_novice.jsonl frame 614
flight:(r_action(25, el, A, move_stick(farup)):-distance_goal(A, close), elevation_goal(A, far_up)).

% r-action 231, kind al, from traces/03_novice.jsonl frame 615
flight:(r_action(231, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 232, kind al, from traces/03_novice.jsonl frame 617
flight:(r_action(232, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 26, kind el, from traces/03_novice.jsonl frame 621
flight:(r_action(26, el, A, move_stick(down)):-distance_goal(A, far), elevation_goal(A, down)).

% r-action 27, kind el, from traces/03_novice.jsonl frame 623
flight:(r_action(27, el, A, move_stick(up)):-distance_goal(A, far), elevation_goal(A, down)).

% r-action 233, kind al, from traces/03_novice.jsonl frame 931
flight:(r_action(233, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 234, kind al, from traces/03_novice.jsonl frame 932
flight:(r_action(234, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 28, kind el, from traces/03_novice.jsonl frame 932
flight:(r_action(28, el, A, move_stick(up)):-distance_goal(A, close), elevation_goal(A, down)).

% r-action 235, kind al, from traces/03_novice.jsonl frame 933
flight:(r_action(235, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 236, kind al, from traces/03_novice.jsonl frame 1250
flight:(r_action(236, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 237, kind al, from traces/03_novice.jsonl frame 1264
flight:(r_action(237, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 29, kind el, from traces/03_novice.jsonl frame 1265
flight:(r_action(29, el, A, move_stick(farup)):-distance_goal(A, close), elevation_goal(A, down)).

% r-action 30, kind el, from traces/03_novice.jsonl frame 1267
flight:(r_action(30, el, A, move_stick(down)):-distance_goal(A, far), elevation_goal(A, up)).

% r-action 31, kind el, from traces/03_novice.jsonl frame 1278
flight:(r_action(31, el, A, move_stick(nil)):-distance_goal(A, far), elevation_goal(A, up)).

% r-action 238, kind al, from traces/03_novice.jsonl frame 1310
flight:(r_action(238, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 239, kind al, from traces/03_novice.jsonl frame 1576
flight:(r_action(239, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 240, kind al, from traces/03_novice.jsonl frame 1578
flight:(r_action(240, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 241, kind al, from traces/03_novice.jsonl frame 1579
flight:(r_action(241, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 242, kind al, from traces/03_novice.jsonl frame 1580
flight:(r_action(242, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 32, kind el, from traces/03_novice.jsonl frame 1581
flight:(r_action(32, el, A, move_stick(fardown)):-distance_goal(A, far), elevation_goal(A, down)).

% r-action 243, kind al, from traces/03_novice.jsonl frame 1949
flight:(r_action(243, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 244, kind al, from traces/03_novice.jsonl frame 1956
flight:(r_action(244, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 245, kind al, from traces/03_novice.jsonl frame 1961
flight:(r_action(245, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 246, kind al, from traces/03_novice.jsonl frame 1962
flight:(r_action(246, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 247, kind al, from traces/03_novice.jsonl frame 1963
flight:(r_action(247, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 33, kind el, from traces/03_novice.jsonl frame 1963
flight:(r_action(33, el, A, move_stick(nil)):-distance_goal(A, close), elevation_goal(A, far_down)).

% r-action 248, kind al, from traces/03_novice.jsonl frame 2241
flight:(r_action(248, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 249, kind al, from traces/03_novice.jsonl frame 2242
flight:(r_action(249, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 250, kind al, from traces/03_novice.jsonl frame 2243
flight:(r_action(250, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 34, kind el, from traces/03_novice.jsonl frame 2244
flight:(r_action(34, el, A, move_stick(down)):-distance_goal(A, close), elevation_goal(A, down)).

% r-action 251, kind al, from traces/03_novice.jsonl frame 2245
flight:(r_action(251, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 35, kind el, from traces/03_novice.jsonl frame 2264
flight:(r_action(35, el, A, move_stick(fardown)):-distance_goal(A, far), elevation_goal(A, up)).

% r-action 252, kind al, from traces/03_novice.jsonl frame 2266
flight:(r_action(252, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 253, kind al, from traces/03_novice.jsonl frame 2672
flight:(r_action(253, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 254, kind al, from exploration episode 0 step 81
flight:(r_action(254, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 255, kind al, from exploration episode 0 step 83
flight:(r_action(255, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 256, kind al, from exploration episode 0 step 174
flight:(r_action(256, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 257, kind al, from exploration episode 0 step 177
flight:(r_action(257, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 258, kind al, from exploration episode 0 step 181
flight:(r_action(258, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 259, kind al, from exploration episode 0 step 186
flight:(r_action(259, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 260, kind al, from exploration episode 0 step 192
flight:(r_action(260, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 261, kind al, from exploration episode 0 step 200
flight:(r_action(261, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 262, kind al, from exploration episode 0 step 204
flight:(r_action(262, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 36, kind el, from exploration episode 0 step 272
flight:(r_action(36, el, A, move_stick(fardown)):-distance_goal(A, far), elevation_goal(A, far_down)).

% r-action 263, kind al, from exploration episode 0 step 289
flight:(r_action(263, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 37, kind el, from exploration episode 0 step 289
flight:(r_action(37, el, A, move_stick(fardown)):-distance_goal(A, near), elevation_goal(A, far_down)).

% r-action 38, kind el, from exploration episode 0 step 313
flight:(r_action(38, el, A, move_stick(down)):-distance_goal(A, near), elevation_goal(A, far_down)).

% r-action 264, kind al, from exploration episode 0 step 316
flight:(r_action(264, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 265, kind al, from exploration episode 0 step 320
flight:(r_action(265, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 39, kind el, from exploration episode 0 step 320
flight:(r_action(39, el, A, move_stick(nil)):-distance_goal(A, near), elevation_goal(A, far_down)).

% r-action 266, kind al, from exploration episode 0 step 322
flight:(r_action(266, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 267, kind al, from exploration episode 0 step 323
flight:(r_action(267, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 268, kind al, from exploration episode 0 step 326
flight:(r_action(268, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 269, kind al, from exploration episode 0 step 328
flight:(r_action(269, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 270, kind al, from exploration episode 0 step 331
flight:(r_action(270, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 271, kind al, from exploration episode 0 step 334
flight:(r_action(271, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 272, kind al, from exploration episode 0 step 338
flight:(r_action(272, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 273, kind al, from exploration episode 0 step 339
flight:(r_action(273, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 274, kind al, from exploration episode 0 step 340
flight:(r_action(274, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 275, kind al, from exploration episode 0 step 345
flight:(r_action(275, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 40, kind el, from exploration episode 0 step 346
flight:(r_action(40, el, A, move_stick(farup)):-distance_goal(A, far), elevation_goal(A, far_up)).

% r-action 276, kind al, from exploration episode 0 step 350
flight:(r_action(276, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 277, kind al, from exploration episode 0 step 352
flight:(r_action(277, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 278, kind al, from exploration episode 0 step 361
flight:(r_action(278, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 279, kind al, from exploration episode 0 step 363
flight:(r_action(279, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 280, kind al, from exploration episode 0 step 390
flight:(r_action(280, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 281, kind al, from exploration episode 0 step 392
flight:(r_action(281, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 282, kind al, from exploration episode 0 step 393
flight:(r_action(282, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 283, kind al, from exploration episode 0 step 394
flight:(r_action(283, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 284, kind al, from exploration episode 0 step 396
flight:(r_action(284, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 285, kind al, from exploration episode 0 step 399
flight:(r_action(285, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 286, kind al, from exploration episode 0 step 404
flight:(r_action(286, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 287, kind al, from exploration episode 0 step 405
flight:(r_action(287, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 288, kind al, from exploration episode 0 step 413
flight:(r_action(288, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 289, kind al, from exploration episode 0 step 418
flight:(r_action(289, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 290, kind al, from exploration episode 0 step 423
flight:(r_action(290, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 291, kind al, from exploration episode 0 step 428
flight:(r_action(291, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 292, kind al, from exploration episode 0 step 432
flight:(r_action(292, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 293, kind al, from exploration episode 0 step 491
flight:(r_action(293, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 294, kind al, from exploration episode 0 step 522
flight:(r_action(294, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 295, kind al, from exploration episode 0 step 547
flight:(r_action(295, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 41, kind el, from exploration episode 0 step 568
flight:(r_action(41, el, A, move_stick(fardown)):-distance_goal(A, far), elevation_goal(A, far_up)).

% r-action 42, kind el, from exploration episode 0 step 572
flight:(r_action(42, el, A, move_stick(fardown)):-distance_goal(A, near), elevation_goal(A, far_up)).

% r-action 296, kind al, from exploration episode 0 step 574
flight:(r_action(296, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 297, kind al, from exploration episode 0 step 582
flight:(r_action(297, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 298, kind al, from exploration episode 0 step 605
flight:(r_action(298, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 299, kind al, from exploration episode 0 step 772
flight:(r_action(299, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 300, kind al, from exploration episode 0 step 881
flight:(r_action(300, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 301, kind al, from exploration episode 0 step 882
flight:(r_action(301, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 302, kind al, from exploration episode 0 step 896
flight:(r_action(302, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 303, kind al, from exploration episode 1 step 257
flight:(r_action(303, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 304, kind al, from exploration episode 1 step 260
flight:(r_action(304, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 305, kind al, from exploration episode 1 step 261
flight:(r_action(305, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 43, kind el, from exploration episode 1 step 263
flight:(r_action(43, el, A, move_stick(farup)):-distance_goal(A, near), elevation_goal(A, far_up)).

% r-action 306, kind al, from exploration episode 1 step 287
flight:(r_action(306, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 307, kind al, from exploration episode 1 step 295
flight:(r_action(307, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 308, kind al, from exploration episode 1 step 300
flight:(r_action(308, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 309, kind al, from exploration episode 1 step 304
flight:(r_action(309, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 310, kind al, from exploration episode 1 step 320
flight:(r_action(310, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 311, kind al, from exploration episode 1 step 343
flight:(r_action(311, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 312, kind al, from exploration episode 1 step 351
flight:(r_action(312, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 313, kind al, from exploration episode 1 step 477
flight:(r_action(313, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 314, kind al, from exploration episode 1 step 529
flight:(r_action(314, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 315, kind al, from exploration episode 1 step 530
flight:(r_action(315, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 316, kind al, from exploration episode 1 step 545
flight:(r_action(316, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 317, kind al, from exploration episode 2 step 149
flight:(r_action(317, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 318, kind al, from exploration episode 2 step 251
flight:(r_action(318, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 319, kind al, from exploration episode 2 step 252
flight:(r_action(319, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 320, kind al, from exploration episode 2 step 262
flight:(r_action(320, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 321, kind al, from exploration episode 2 step 281
flight:(r_action(321, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 322, kind al, from exploration episode 2 step 284
flight:(r_action(322, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 323, kind al, from exploration episode 2 step 302
flight:(r_action(323, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 324, kind al, from exploration episode 2 step 529
flight:(r_action(324, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 325, kind al, from exploration episode 2 step 636
flight:(r_action(325, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 326, kind al, from exploration episode 2 step 672
flight:(r_action(326, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 327, kind al, from exploration episode 2 step 694
flight:(r_action(327, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 328, kind al, from exploration episode 3 step 60
flight:(r_action(328, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 329, kind al, from exploration episode 3 step 212
flight:(r_action(329, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 330, kind al, from exploration episode 3 step 213
flight:(r_action(330, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 331, kind al, from exploration episode 3 step 263
flight:(r_action(331, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 44, kind el, from exploration episode 3 step 263
flight:(r_action(44, el, A, move_stick(fardown)):-distance_goal(A, near), elevation_goal(A, down)).

% r-action 332, kind al, from exploration episode 3 step 265
flight:(r_action(332, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 333, kind al, from exploration episode 3 step 266
flight:(r_action(333, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 334, kind al, from exploration episode 3 step 267
flight:(r_action(334, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 335, kind al, from exploration episode 3 step 286
flight:(r_action(335, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 336, kind al, from exploration episode 3 step 289
flight:(r_action(336, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 337, kind al, from exploration episode 3 step 292
flight:(r_action(337, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 338, kind al, from exploration episode 3 step 294
flight:(r_action(338, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 339, kind al, from exploration episode 3 step 573
flight:(r_action(339, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 340, kind al, from exploration episode 3 step 577
flight:(r_action(340, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 341, kind al, from exploration episode 3 step 639
flight:(r_action(341, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 342, kind al, from exploration episode 3 step 675
flight:(r_action(342, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 343, kind al, from exploration episode 3 step 677
flight:(r_action(343, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 344, kind al, from exploration episode 3 step 678
flight:(r_action(344, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 345, kind al, from exploration episode 3 step 696
flight:(r_action(345, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 346, kind al, from exploration episode 4 step 46
flight:(r_action(346, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 347, kind al, from exploration episode 4 step 262
flight:(r_action(347, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 45, kind el, from exploration episode 4 step 519
flight:(r_action(45, el, A, move_stick(down)):-distance_goal(A, far), elevation_goal(A, far_up)).

% r-action 46, kind el, from exploration episode 4 step 523
flight:(r_action(46, el, A, move_stick(nil)):-distance_goal(A, far), elevation_goal(A, far_up)).

% r-action 47, kind el, from exploration episode 4 step 524
flight:(r_action(47, el, A, move_stick(up)):-distance_goal(A, far), elevation_goal(A, far_up)).

% r-action 348, kind al, from exploration episode 5 step 270
flight:(r_action(348, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 349, kind al, from exploration episode 5 step 271
flight:(r_action(349, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 350, kind al, from exploration episode 5 step 274
flight:(r_action(350, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 351, kind al, from exploration episode 5 step 275
flight:(r_action(351, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 352, kind al, from exploration episode 5 step 277
flight:(r_action(352, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 353, kind al, from exploration episode 5 step 278
flight:(r_action(353, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 354, kind al, from exploration episode 5 step 287
flight:(r_action(354, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 355, kind al, from exploration episode 5 step 289
flight:(r_action(355, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 356, kind al, from exploration episode 5 step 290
flight:(r_action(356, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 357, kind al, from exploration episode 5 step 294
flight:(r_action(357, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 358, kind al, from exploration episode 5 step 299
flight:(r_action(358, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 359, kind al, from exploration episode 5 step 442
flight:(r_action(359, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 48, kind el, from exploration episode 7 step 235
flight:(r_action(48, el, A, move_stick(fardown)):-distance_goal(A, near), elevation_goal(A, up)).

% r-action 360, kind al, from exploration episode 7 step 915
flight:(r_action(360, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 49, kind el, from exploration episode 8 step 329
flight:(r_action(49, el, A, move_stick(down)):-distance_goal(A, near), elevation_goal(A, down)).

% r-action 50, kind el, from exploration episode 8 step 333
flight:(r_action(50, el, A, move_stick(nil)):-distance_goal(A, near), elevation_goal(A, down)).

% r-action 361, kind al, from exploration episode 8 step 334
flight:(r_action(361, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 51, kind el, from exploration episode 8 step 335
flight:(r_action(51, el, A, move_stick(up)):-distance_goal(A, near), elevation_goal(A, down)).

% r-action 362, kind al, from exploration episode 9 step 293
flight:(r_action(362, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 363, kind al, from exploration episode 9 step 299
flight:(r_action(363, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 364, kind al, from exploration episode 9 step 301
flight:(r_action(364, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 365, kind al, from exploration episode 11 step 226
flight:(r_action(365, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 366, kind al, from exploration episode 11 step 230
flight:(r_action(366, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 367, kind al, from exploration episode 12 step 249
flight:(r_action(367, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 368, kind al, from exploration episode 12 step 260
flight:(r_action(368, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 369, kind al, from exploration episode 15 step 277
flight:(r_action(369, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 370, kind al, from exploration episode 17 step 249
flight:(r_action(370, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 371, kind al, from exploration episode 17 step 251
flight:(r_action(371, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 372, kind al, from exploration episode 17 step 252
flight:(r_action(372, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 373, kind al, from exploration episode 17 step 267
flight:(r_action(373, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 374, kind al, from exploration episode 21 step 128
flight:(r_action(374, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 375, kind al, from exploration episode 22 step 253
flight:(r_action(375, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 376, kind al, from exploration episode 25 step 252
flight:(r_action(376, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 377, kind al, from exploration episode 25 step 271
flight:(r_action(377, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 378, kind al, from exploration episode 29 step 291
flight:(r_action(378, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 379, kind al, from exploration episode 29 step 323
flight:(r_action(379, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 380, kind al, from exploration episode 32 step 258
flight:(r_action(380, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 381, kind al, from exploration episode 34 step 274
flight:(r_action(381, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 382, kind al, from exploration episode 34 step 276
flight:(r_action(382, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 383, kind al, from exploration episode 34 step 278
flight:(r_action(383, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 52, kind el, from exploration episode 36 step 279
flight:(r_action(52, el, A, move_stick(down)):-distance_goal(A, near), elevation_goal(A, up)).

% r-action 53, kind el, from exploration episode 36 step 280
flight:(r_action(53, el, A, move_stick(nil)):-distance_goal(A, near), elevation_goal(A, up)).

% r-action 54, kind el, from exploration episode 36 step 286
flight:(r_action(54, el, A, move_stick(up)):-distance_goal(A, near), elevation_goal(A, up)).

% r-action 384, kind al, from exploration episode 36 step 301
flight:(r_action(384, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 385, kind al, from exploration episode 36 step 302
flight:(r_action(385, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 386, kind al, from exploration episode 36 step 303
flight:(r_action(386, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 387, kind al, from exploration episode 41 step 249
flight:(r_action(387, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 388, kind al, from exploration episode 41 step 250
flight:(r_action(388, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 389, kind al, from exploration episode 41 step 252
flight:(r_action(389, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 390, kind al, from exploration episode 41 step 263
flight:(r_action(390, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 391, kind al, from exploration episode 41 step 264
flight:(r_action(391, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 392, kind al, from exploration episode 42 step 314
flight:(r_action(392, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 393, kind al, from exploration episode 44 step 313
flight:(r_action(393, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 394, kind al, from exploration episode 44 step 333
flight:(r_action(394, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 395, kind al, from exploration episode 45 step 249
flight:(r_action(395, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 396, kind al, from exploration episode 45 step 251
flight:(r_action(396, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 397, kind al, from exploration episode 45 step 252
flight:(r_action(397, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 398, kind al, from exploration episode 45 step 262
flight:(r_action(398, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 399, kind al, from exploration episode 48 step 265
flight:(r_action(399, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 400, kind al, from exploration episode 48 step 266
flight:(r_action(400, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 401, kind al, from exploration episode 51 step 302
flight:(r_action(401, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 402, kind al, from exploration episode 51 step 303
flight:(r_action(402, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 403, kind al, from exploration episode 58 step 260
flight:(r_action(403, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 404, kind al, from exploration episode 58 step 263
flight:(r_action(404, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 405, kind al, from exploration episode 58 step 264
flight:(r_action(405, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 406, kind al, from exploration episode 58 step 265
flight:(r_action(406, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 407, kind al, from exploration episode 58 step 267
flight:(r_action(407, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 408, kind al, from exploration episode 58 step 268
flight:(r_action(408, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 409, kind al, from exploration episode 59 step 291
flight:(r_action(409, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 410, kind al, from exploration episode 60 step 199
flight:(r_action(410, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 411, kind al, from exploration episode 60 step 201
flight:(r_action(411, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 412, kind al, from exploration episode 63 step 270
flight:(r_action(412, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 413, kind al, from exploration episode 66 step 1315
flight:(r_action(413, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 414, kind al, from exploration episode 84 step 257
flight:(r_action(414, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 415, kind al, from exploration episode 84 step 281
flight:(r_action(415, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 416, kind al, from exploration episode 84 step 289
flight:(r_action(416, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 417, kind al, from exploration episode 86 step 602
flight:(r_action(417, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 418, kind al, from exploration episode 86 step 603
flight:(r_action(418, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 419, kind al, from exploration episode 86 step 611
flight:(r_action(419, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 420, kind al, from exploration episode 86 step 617
flight:(r_action(420, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 421, kind al, from exploration episode 96 step 279
flight:(r_action(421, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 422, kind al, from exploration episode 99 step 439
flight:(r_action(422, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 423, kind al, from exploration episode 107 step 91
flight:(r_action(423, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 424, kind al, from exploration episode 112 step 252
flight:(r_action(424, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 425, kind al, from exploration episode 112 step 266
flight:(r_action(425, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 426, kind al, from exploration episode 112 step 273
flight:(r_action(426, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 427, kind al, from exploration episode 119 step 269
flight:(r_action(427, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 428, kind al, from exploration episode 119 step 272
flight:(r_action(428, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 429, kind al, from exploration episode 121 step 288
flight:(r_action(429, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 55, kind el, from exploration episode 123 step 335
flight:(r_action(55, el, A, move_stick(up)):-distance_goal(A, near), elevation_goal(A, far_down)).

% r-action 430, kind al, from exploration episode 124 step 309
flight:(r_action(430, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 431, kind al, from exploration episode 131 step 270
flight:(r_action(431, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 432, kind al, from exploration episode 143 step 404
flight:(r_action(432, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 433, kind al, from exploration episode 147 step 275
flight:(r_action(433, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 434, kind al, from exploration episode 147 step 284
flight:(r_action(434, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 435, kind al, from exploration episode 152 step 291
flight:(r_action(435, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 436, kind al, from exploration episode 152 step 293
flight:(r_action(436, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 437, kind al, from exploration episode 152 step 294
flight:(r_action(437, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 438, kind al, from exploration episode 156 step 298
flight:(r_action(438, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 439, kind al, from exploration episode 160 step 283
flight:(r_action(439, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 440, kind al, from exploration episode 168 step 308
flight:(r_action(440, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 441, kind al, from exploration episode 168 step 309
flight:(r_action(441, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 442, kind al, from exploration episode 168 step 578
flight:(r_action(442, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 56, kind el, from exploration episode 170 step 313
flight:(r_action(56, el, A, move_stick(farup)):-distance_goal(A, near), elevation_goal(A, far_down)).

% r-action 443, kind al, from exploration episode 175 step 333
flight:(r_action(443, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 444, kind al, from exploration episode 175 step 335
flight:(r_action(444, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 445, kind al, from exploration episode 175 step 600
flight:(r_action(445, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 446, kind al, from exploration episode 176 step 335
flight:(r_action(446, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 447, kind al, from exploration episode 181 step 282
flight:(r_action(447, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 448, kind al, from exploration episode 191 step 441
flight:(r_action(448, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 449, kind al, from exploration episode 192 step 269
flight:(r_action(449, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 450, kind al, from exploration episode 192 step 271
flight:(r_action(450, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 451, kind al, from exploration episode 197 step 1013
flight:(r_action(451, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).
