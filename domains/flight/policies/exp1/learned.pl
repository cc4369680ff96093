%  r-actions induced by pyrelrl for domain module flight.
%  Consult after the domain's rules.pl; each clause is an ordinary r-action.
:- multifile flight:r_action/4, flight:r_action/5.
:- dynamic flight:r_action/4, flight:r_action/5.

% r-action 1, kind al, from traces/00_pid.jsonl frame 0
flight:(r_action(1, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 2, kind el, from traces/00_pid.jsonl frame 0
flight:(r_action(2, el, A, move_stick(up)):-distance_goal(A, far), elevation_goal(A, in_front)).

% r-action 3, kind el, from traces/00_pid.jsonl frame 2
flight:(r_action(3, el, A, move_stick(nil)):-distance_goal(A, far), elevation_goal(A, in_front)).

% r-action 4, kind el, from traces/00_pid.jsonl frame 38
flight:(r_action(4, el, A, move_stick(down)):-distance_goal(A, far), elevation_goal(A, in_front)).

% r-action 5, kind al, from traces/00_pid.jsonl frame 253
flight:(r_action(5, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 6, kind el, from traces/00_pid.jsonl frame 253
flight:(r_action(6, el, A, move_stick(nil)):-distance_goal(A, near), elevation_goal(A, in_front)).

% r-action 7, kind el, from traces/00_pid.jsonl frame 254
flight:(r_action(7, el, A, move_stick(up)):-distance_goal(A, near), elevation_goal(A, in_front)).

% r-action 8, kind al, from traces/00_pid.jsonl frame 282
flight:(r_action(8, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 9, kind el, from traces/00_pid.jsonl frame 282
flight:(r_action(9, el, A, move_stick(nil)):-distance_goal(A, close), elevation_goal(A, in_front)).

% r-action 10, kind al, from traces/00_pid.jsonl frame 284
flight:(r_action(10, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 11, kind al, from traces/00_pid.jsonl frame 285
flight:(r_action(11, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 12, kind al, from traces/00_pid.jsonl frame 286
flight:(r_action(12, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 13, kind al, from traces/00_pid.jsonl frame 287
flight:(r_action(13, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 14, kind al, from traces/00_pid.jsonl frame 289
flight:(r_action(14, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 15, kind al, from traces/00_pid.jsonl frame 291
flight:(r_action(15, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 16, kind el, from traces/00_pid.jsonl frame 291
flight:(r_action(16, el, A, move_stick(farup)):-distance_goal(A, far), elevation_goal(A, in_front)).

% r-action 17, kind al, from traces/00_pid.jsonl frame 295
flight:(r_action(17, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 18, kind al, from traces/00_pid.jsonl frame 304
flight:(r_action(18, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 19, kind al, from traces/00_pid.jsonl frame 308
flight:(r_action(19, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 20, kind al, from traces/00_pid.jsonl frame 309
flight:(r_action(20, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 21, kind al, from traces/00_pid.jsonl frame 326
flight:(r_action(21, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 22, kind al, from traces/00_pid.jsonl frame 330
flight:(r_action(22, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 23, kind al, from traces/00_pid.jsonl frame 342
flight:(r_action(23, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 24, kind al, from traces/00_pid.jsonl frame 397
flight:(r_action(24, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 25, kind el, from traces/00_pid.jsonl frame 559
flight:(r_action(25, el, A, move_stick(farup)):-distance_goal(A, near), elevation_goal(A, in_front)).

% r-action 26, kind al, from traces/00_pid.jsonl frame 591
flight:(r_action(26, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 27, kind al, from traces/00_pid.jsonl frame 592
flight:(r_action(27, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 28, kind el, from traces/00_pid.jsonl frame 592
flight:(r_action(28, el, A, move_stick(farup)):-distance_goal(A, close), elevation_goal(A, in_front)).

% r-action 29, kind al, from traces/00_pid.jsonl frame 593
flight:(r_action(29, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 30, kind al, from traces/00_pid.jsonl frame 594
flight:(r_action(30, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 31, kind al, from traces/00_pid.jsonl frame 595
flight:(r_action(31, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 32, kind el, from traces/00_pid.jsonl frame 595
flight:(r_action(32, el, A, move_stick(farup)):-distance_goal(A, close), elevation_goal(A, up)).

% r-action 33, kind al, from traces/00_pid.jsonl frame 596
flight:(r_action(33, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 34, kind el, from traces/00_pid.jsonl frame 596
flight:(r_action(34, el, A, move_stick(fardown)):-distance_goal(A, far), elevation_goal(A, down)).

% r-action 35, kind el, from traces/00_pid.jsonl frame 597
flight:(r_action(35, el, A, move_stick(down)):-distance_goal(A, far), elevation_goal(A, down)).

% r-action 36, kind al, from traces/00_pid.jsonl frame 598
flight:(r_action(36, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 37, kind el, from traces/00_pid.jsonl frame 598
flight:(r_action(37, el, A, move_stick(nil)):-distance_goal(A, far), elevation_goal(A, down)).

% r-action 38, kind al, from traces/00_pid.jsonl frame 600
flight:(r_action(38, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 39, kind al, from traces/00_pid.jsonl frame 601
flight:(r_action(39, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 40, kind al, from traces/00_pid.jsonl frame 634
flight:(r_action(40, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 41, kind el, from traces/00_pid.jsonl frame 937
flight:(r_action(41, el, A, move_stick(down)):-distance_goal(A, close), elevation_goal(A, in_front)).

% r-action 42, kind al, from traces/00_pid.jsonl frame 938
flight:(r_action(42, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 43, kind al, from traces/00_pid.jsonl frame 939
flight:(r_action(43, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 44, kind al, from traces/00_pid.jsonl frame 940
flight:(r_action(44, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 45, kind al, from traces/00_pid.jsonl frame 942
flight:(r_action(45, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 46, kind al, from traces/00_pid.jsonl frame 943
flight:(r_action(46, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 47, kind al, from traces/00_pid.jsonl frame 944
flight:(r_action(47, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 48, kind al, from traces/00_pid.jsonl frame 946
flight:(r_action(48, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 49, kind al, from traces/00_pid.jsonl frame 949
flight:(r_action(49, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 50, kind al, from traces/00_pid.jsonl frame 960
flight:(r_action(50, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 51, kind al, from traces/00_pid.jsonl frame 985
flight:(r_action(51, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 52, kind al, from traces/00_pid.jsonl frame 1009
flight:(r_action(52, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 53, kind al, from traces/00_pid.jsonl frame 1014
flight:(r_action(53, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 54, kind al, from traces/00_pid.jsonl frame 1025
flight:(r_action(54, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 55, kind al, from traces/00_pid.jsonl frame 1090
flight:(r_action(55, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 56, kind el, from traces/00_pid.jsonl frame 1231
flight:(r_action(56, el, A, move_stick(down)):-distance_goal(A, near), elevation_goal(A, in_front)).

% r-action 57, kind al, from traces/00_pid.jsonl frame 1244
flight:(r_action(57, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 58, kind al, from traces/00_pid.jsonl frame 1250
flight:(r_action(58, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 59, kind al, from traces/00_pid.jsonl frame 1251
flight:(r_action(59, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 60, kind al, from traces/00_pid.jsonl frame 1253
flight:(r_action(60, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 61, kind al, from traces/00_pid.jsonl frame 1255
flight:(r_action(61, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 62, kind el, from traces/00_pid.jsonl frame 1257
flight:(r_action(62, el, A, move_stick(farup)):-distance_goal(A, far), elevation_goal(A, up)).

% r-action 63, kind al, from traces/00_pid.jsonl frame 1596
flight:(r_action(63, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 64, kind al, from traces/00_pid.jsonl frame 1598
flight:(r_action(64, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 65, kind al, from traces/00_pid.jsonl frame 1601
flight:(r_action(65, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 66, kind al, from traces/00_pid.jsonl frame 1603
flight:(r_action(66, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 67, kind al, from traces/00_pid.jsonl frame 1609
flight:(r_action(67, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 68, kind al, from traces/00_pid.jsonl frame 1611
flight:(r_action(68, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 69, kind el, from traces/00_pid.jsonl frame 1962
flight:(r_action(69, el, A, move_stick(fardown)):-distance_goal(A, close), elevation_goal(A, down)).

% r-action 70, kind al, from traces/00_pid.jsonl frame 2272
flight:(r_action(70, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 71, kind al, from traces/00_pid.jsonl frame 2279
flight:(r_action(71, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 72, kind al, from traces/00_pid.jsonl frame 2280
flight:(r_action(72, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 73, kind al, from traces/00_pid.jsonl frame 2282
flight:(r_action(73, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 74, kind al, from traces/00_pid.jsonl frame 2283
flight:(r_action(74, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 75, kind al, from traces/00_pid.jsonl frame 2284
flight:(r_action(75, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 76, kind al, from traces/00_pid.jsonl frame 2286
flight:(r_action(76, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 77, kind al, from traces/00_pid.jsonl frame 2288
flight:(r_action(77, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 78, kind al, from traces/00_pid.jsonl frame 2291
flight:(r_action(78, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 79, kind el, from traces/00_pid.jsonl frame 2732
flight:(r_action(79, el, A, move_stick(up)):-distance_goal(A, close), elevation_goal(A, in_front)).

% r-action 80, kind al, from traces/01_pid-noisy.jsonl frame 3
flight:(r_action(80, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 81, kind al, from traces/01_pid-noisy.jsonl frame 6
flight:(r_action(81, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 82, kind al, from traces/01_pid-noisy.jsonl frame 264
flight:(r_action(82, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 83, kind al, from traces/01_pid-noisy.jsonl frame 289
flight:(r_action(83, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 84, kind al, from traces/01_pid-noisy.jsonl frame 329
flight:(r_action(84, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 85, kind al, from traces/01_pid-noisy.jsonl frame 356
flight:(r_action(85, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 86, kind al, from traces/01_pid-noisy.jsonl frame 395
flight:(r_action(86, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 87, kind al, from traces/01_pid-noisy.jsonl frame 397
flight:(r_action(87, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 88, kind al, from traces/01_pid-noisy.jsonl frame 588
flight:(r_action(88, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 89, kind el, from traces/01_pid-noisy.jsonl frame 594
flight:(r_action(89, el, A, move_stick(fardown)):-distance_goal(A, far), elevation_goal(A, in_front)).

% r-action 90, kind el, from traces/01_pid-noisy.jsonl frame 596
flight:(r_action(90, el, A, move_stick(up)):-distance_goal(A, far), elevation_goal(A, down)).

% r-action 91, kind al, from traces/01_pid-noisy.jsonl frame 599
flight:(r_action(91, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 92, kind al, from traces/01_pid-noisy.jsonl frame 600
flight:(r_action(92, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 93, kind al, from traces/01_pid-noisy.jsonl frame 937
flight:(r_action(93, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 94, kind al, from traces/01_pid-noisy.jsonl frame 947
flight:(r_action(94, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 95, kind al, from traces/01_pid-noisy.jsonl frame 992
flight:(r_action(95, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 96, kind al, from traces/01_pid-noisy.jsonl frame 1013
flight:(r_action(96, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 97, kind al, from traces/01_pid-noisy.jsonl frame 1025
flight:(r_action(97, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 98, kind al, from traces/01_pid-noisy.jsonl frame 1031
flight:(r_action(98, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 99, kind al, from traces/01_pid-noisy.jsonl frame 1091
flight:(r_action(99, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 100, kind al, from traces/01_pid-noisy.jsonl frame 1112
flight:(r_action(100, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 101, kind al, from traces/01_pid-noisy.jsonl frame 1240
flight:(r_action(101, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 102, kind al, from traces/01_pid-noisy.jsonl frame 1255
flight:(r_action(102, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 103, kind el, from traces/01_pid-noisy.jsonl frame 1258
flight:(r_action(103, el, A, move_stick(up)):-distance_goal(A, far), elevation_goal(A, up)).

% r-action 104, kind al, from traces/01_pid-noisy.jsonl frame 1599
flight:(r_action(104, al, A, move_stick(farleft)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 105, kind al, from traces/01_pid-noisy.jsonl frame 1603
flight:(r_action(105, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 106, kind al, from traces/01_pid-noisy.jsonl frame 1619
flight:(r_action(106, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 107, kind al, from traces/01_pid-noisy.jsonl frame 1690
flight:(r_action(107, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 108, kind al, from traces/01_pid-noisy.jsonl frame 1700
flight:(r_action(108, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 109, kind el, from traces/01_pid-noisy.jsonl frame 1962
flight:(r_action(109, el, A, move_stick(fardown)):-distance_goal(A, close), elevation_goal(A, in_front)).

% r-action 110, kind al, from traces/01_pid-noisy.jsonl frame 2291
flight:(r_action(110, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 111, kind al, from traces/01_pid-noisy.jsonl frame 2454
flight:(r_action(111, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 112, kind al, from traces/02_pid-laggy.jsonl frame 63
flight:(r_action(112, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 113, kind al, from traces/02_pid-laggy.jsonl frame 70
flight:(r_action(113, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 114, kind al, from traces/02_pid-laggy.jsonl frame 72
flight:(r_action(114, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 115, kind al, from traces/02_pid-laggy.jsonl frame 74
flight:(r_action(115, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 116, kind al, from traces/02_pid-laggy.jsonl frame 77
flight:(r_action(116, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 117, kind al, from traces/02_pid-laggy.jsonl frame 81
flight:(r_action(117, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 118, kind al, from traces/02_pid-laggy.jsonl frame 83
flight:(r_action(118, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 119, kind al, from traces/02_pid-laggy.jsonl frame 85
flight:(r_action(119, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 120, kind al, from traces/02_pid-laggy.jsonl frame 89
flight:(r_action(120, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 121, kind al, from traces/02_pid-laggy.jsonl frame 91
flight:(r_action(121, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 122, kind al, from traces/02_pid-laggy.jsonl frame 92
flight:(r_action(122, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 123, kind al, from traces/02_pid-laggy.jsonl frame 93
flight:(r_action(123, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 124, kind al, from traces/02_pid-laggy.jsonl frame 97
flight:(r_action(124, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 125, kind al, from traces/02_pid-laggy.jsonl frame 100
flight:(r_action(125, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 126, kind al, from traces/02_pid-laggy.jsonl frame 103
flight:(r_action(126, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 127, kind al, from traces/02_pid-laggy.jsonl frame 105
flight:(r_action(127, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 128, kind al, from traces/02_pid-laggy.jsonl frame 111
flight:(r_action(128, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 129, kind al, from traces/02_pid-laggy.jsonl frame 126
flight:(r_action(129, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 130, kind al, from traces/02_pid-laggy.jsonl frame 129
flight:(r_action(130, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 131, kind al, from traces/02_pid-laggy.jsonl frame 130
flight:(r_action(131, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 132, kind al, from traces/02_pid-laggy.jsonl frame 135
flight:(r_action(132, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 133, kind al, from traces/02_pid-laggy.jsonl frame 137
flight:(r_action(133, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 134, kind al, from traces/02_pid-laggy.jsonl frame 138
flight:(r_action(134, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 135, kind al, from traces/02_pid-laggy.jsonl frame 144
flight:(r_action(135, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 136, kind al, from traces/02_pid-laggy.jsonl frame 146
flight:(r_action(136, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 137, kind al, from traces/02_pid-laggy.jsonl frame 147
flight:(r_action(137, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 138, kind al, from traces/02_pid-laggy.jsonl frame 156
flight:(r_action(138, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 139, kind al, from traces/02_pid-laggy.jsonl frame 160
flight:(r_action(139, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 140, kind al, from traces/02_pid-laggy.jsonl frame 164
flight:(r_action(140, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 141, kind al, from traces/02_pid-laggy.jsonl frame 166
flight:(r_action(141, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 142, kind al, from traces/02_pid-laggy.jsonl frame 169
flight:(r_action(142, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 143, kind al, from traces/02_pid-laggy.jsonl frame 176
flight:(r_action(143, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 144, kind al, from traces/02_pid-laggy.jsonl frame 177
flight:(r_action(144, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 145, kind al, from traces/02_pid-laggy.jsonl frame 178
flight:(r_action(145, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 146, kind al, from traces/02_pid-laggy.jsonl frame 193
flight:(r_action(146, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 147, kind al, from traces/02_pid-laggy.jsonl frame 229
flight:(r_action(147, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 148, kind al, from traces/02_pid-laggy.jsonl frame 237
flight:(r_action(148, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 149, kind al, from traces/02_pid-laggy.jsonl frame 242
flight:(r_action(149, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 150, kind al, from traces/02_pid-laggy.jsonl frame 243
flight:(r_action(150, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 151, kind al, from traces/02_pid-laggy.jsonl frame 247
flight:(r_action(151, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 152, kind al, from traces/02_pid-laggy.jsonl frame 257
flight:(r_action(152, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 153, kind al, from traces/02_pid-laggy.jsonl frame 258
flight:(r_action(153, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 154, kind al, from traces/02_pid-laggy.jsonl frame 261
flight:(r_action(154, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 155, kind al, from traces/02_pid-laggy.jsonl frame 263
flight:(r_action(155, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 156, kind al, from traces/02_pid-laggy.jsonl frame 265
flight:(r_action(156, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 157, kind al, from traces/02_pid-laggy.jsonl frame 266
flight:(r_action(157, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 158, kind al, from traces/02_pid-laggy.jsonl frame 269
flight:(r_action(158, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 159, kind al, from traces/02_pid-laggy.jsonl frame 271
flight:(r_action(159, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 160, kind al, from traces/02_pid-laggy.jsonl frame 274
flight:(r_action(160, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 161, kind al, from traces/02_pid-laggy.jsonl frame 275
flight:(r_action(161, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 162, kind al, from traces/02_pid-laggy.jsonl frame 278
flight:(r_action(162, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 163, kind al, from traces/02_pid-laggy.jsonl frame 282
flight:(r_action(163, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 164, kind al, from traces/02_pid-laggy.jsonl frame 283
flight:(r_action(164, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 165, kind al, from traces/02_pid-laggy.jsonl frame 284
flight:(r_action(165, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 166, kind al, from traces/02_pid-laggy.jsonl frame 286
flight:(r_action(166, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 167, kind al, from traces/02_pid-laggy.jsonl frame 289
flight:(r_action(167, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 168, kind al, from traces/02_pid-laggy.jsonl frame 295
flight:(r_action(168, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 169, kind al, from traces/02_pid-laggy.jsonl frame 300
flight:(r_action(169, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 170, kind al, from traces/02_pid-laggy.jsonl frame 303
flight:(r_action(170, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 171, kind al, from traces/02_pid-laggy.jsonl frame 306
flight:(r_action(171, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 172, kind al, from traces/02_pid-laggy.jsonl frame 317
flight:(r_action(172, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 173, kind al, from traces/02_pid-laggy.jsonl frame 319
flight:(r_action(173, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 174, kind al, from traces/02_pid-laggy.jsonl frame 333
flight:(r_action(174, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 175, kind al, from traces/02_pid-laggy.jsonl frame 337
flight:(r_action(175, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 176, kind al, from traces/02_pid-laggy.jsonl frame 351
flight:(r_action(176, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 177, kind al, from traces/02_pid-laggy.jsonl frame 550
flight:(r_action(177, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 178, kind al, from traces/02_pid-laggy.jsonl frame 589
flight:(r_action(178, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 179, kind al, from traces/02_pid-laggy.jsonl frame 591
flight:(r_action(179, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 180, kind al, from traces/02_pid-laggy.jsonl frame 593
flight:(r_action(180, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 181, kind al, from traces/02_pid-laggy.jsonl frame 596
flight:(r_action(181, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 182, kind al, from traces/02_pid-laggy.jsonl frame 597
flight:(r_action(182, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 183, kind al, from traces/02_pid-laggy.jsonl frame 598
flight:(r_action(183, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 184, kind al, from traces/02_pid-laggy.jsonl frame 600
flight:(r_action(184, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 185, kind al, from traces/02_pid-laggy.jsonl frame 601
flight:(r_action(185, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 186, kind al, from traces/02_pid-laggy.jsonl frame 603
flight:(r_action(186, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 187, kind al, from traces/02_pid-laggy.jsonl frame 605
flight:(r_action(187, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 188, kind al, from traces/02_pid-laggy.jsonl frame 606
flight:(r_action(188, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 189, kind al, from traces/02_pid-laggy.jsonl frame 607
flight:(r_action(189, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 190, kind al, from traces/02_pid-laggy.jsonl frame 608
flight:(r_action(190, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 191, kind al, from traces/02_pid-laggy.jsonl frame 610
flight:(r_action(191, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 192, kind al, from traces/02_pid-laggy.jsonl frame 611
flight:(r_action(192, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 193, kind al, from traces/02_pid-laggy.jsonl frame 617
flight:(r_action(193, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 194, kind al, from traces/02_pid-laggy.jsonl frame 618
flight:(r_action(194, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 195, kind al, from traces/02_pid-laggy.jsonl frame 620
flight:(r_action(195, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 196, kind al, from traces/02_pid-laggy.jsonl frame 623
flight:(r_action(196, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 197, kind al, from traces/02_pid-laggy.jsonl frame 626
flight:(r_action(197, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 198, kind al, from traces/02_pid-laggy.jsonl frame 628
flight:(r_action(198, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 199, kind al, from traces/02_pid-laggy.jsonl frame 674
flight:(r_action(199, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 200, kind al, from traces/02_pid-laggy.jsonl frame 675
flight:(r_action(200, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 201, kind al, from traces/02_pid-laggy.jsonl frame 676
flight:(r_action(201, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 202, kind al, from traces/02_pid-laggy.jsonl frame 686
flight:(r_action(202, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 203, kind al, from traces/02_pid-laggy.jsonl frame 699
flight:(r_action(203, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 204, kind al, from traces/02_pid-laggy.jsonl frame 719
flight:(r_action(204, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 205, kind al, from traces/02_pid-laggy.jsonl frame 722
flight:(r_action(205, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 206, kind al, from traces/02_pid-laggy.jsonl frame 723
flight:(r_action(206, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 207, kind al, from traces/02_pid-laggy.jsonl frame 971
flight:(r_action(207, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 208, kind al, from traces/02_pid-laggy.jsonl frame 975
flight:(r_action(208, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 209, kind al, from traces/02_pid-laggy.jsonl frame 982
flight:(r_action(209, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 210, kind al, from traces/02_pid-laggy.jsonl frame 983
flight:(r_action(210, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 211, kind al, from traces/02_pid-laggy.jsonl frame 987
flight:(r_action(211, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 212, kind al, from traces/02_pid-laggy.jsonl frame 991
flight:(r_action(212, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 213, kind al, from traces/02_pid-laggy.jsonl frame 999
flight:(r_action(213, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 214, kind al, from traces/02_pid-laggy.jsonl frame 1000
flight:(r_action(214, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 215, kind al, from traces/02_pid-laggy.jsonl frame 1001
flight:(r_action(215, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 216, kind al, from traces/02_pid-laggy.jsonl frame 1002
flight:(r_action(216, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 217, kind al, from traces/02_pid-laggy.jsonl frame 1003
flight:(r_action(217, al, A, move_stick(farright)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 218, kind al, from traces/02_pid-laggy.jsonl frame 1004
flight:(r_action(218, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 219, kind al, from traces/02_pid-laggy.jsonl frame 1006
flight:(r_action(219, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 220, kind al, from traces/02_pid-laggy.jsonl frame 1014
flight:(r_action(220, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 221, kind al, from traces/02_pid-laggy.jsonl frame 1016
flight:(r_action(221, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 222, kind al, from traces/02_pid-laggy.jsonl frame 1020
flight:(r_action(222, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 223, kind al, from traces/02_pid-laggy.jsonl frame 1025
flight:(r_action(223, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 224, kind al, from traces/02_pid-laggy.jsonl frame 1026
flight:(r_action(224, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 225, kind al, from traces/02_pid-laggy.jsonl frame 1040
flight:(r_action(225, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 226, kind al, from traces/02_pid-laggy.jsonl frame 1042
flight:(r_action(226, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 227, kind al, from traces/02_pid-laggy.jsonl frame 1043
flight:(r_action(227, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 228, kind al, from traces/02_pid-laggy.jsonl frame 1045
flight:(r_action(228, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 229, kind al, from traces/02_pid-laggy.jsonl frame 1046
flight:(r_action(229, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 230, kind al, from traces/02_pid-laggy.jsonl frame 1047
flight:(r_action(230, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 231, kind al, from traces/02_pid-laggy.jsonl frame 1049
flight:(r_action(231, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 232, kind al, from traces/02_pid-laggy.jsonl frame 1050
flight:(r_action(232, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 233, kind al, from traces/02_pid-laggy.jsonl frame 1053
flight:(r_action(233, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 234, kind al, from traces/02_pid-laggy.jsonl frame 1066
flight:(r_action(234, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 235, kind al, from traces/02_pid-laggy.jsonl frame 1074
flight:(r_action(235, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 236, kind al, from traces/02_pid-laggy.jsonl frame 1075
flight:(r_action(236, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 237, kind al, from traces/02_pid-laggy.jsonl frame 1076
flight:(r_action(237, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 238, kind al, from traces/02_pid-laggy.jsonl frame 1094
flight:(r_action(238, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 239, kind al, from traces/02_pid-laggy.jsonl frame 1096
flight:(r_action(239, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 240, kind al, from traces/02_pid-laggy.jsonl frame 1100
flight:(r_action(240, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 241, kind al, from traces/02_pid-laggy.jsonl frame 1109
flight:(r_action(241, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 242, kind al, from traces/02_pid-laggy.jsonl frame 1110
flight:(r_action(242, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 243, kind al, from traces/02_pid-laggy.jsonl frame 1112
flight:(r_action(243, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 244, kind al, from traces/02_pid-laggy.jsonl frame 1113
flight:(r_action(244, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 245, kind al, from traces/02_pid-laggy.jsonl frame 1116
flight:(r_action(245, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 246, kind al, from traces/02_pid-laggy.jsonl frame 1126
flight:(r_action(246, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 247, kind al, from traces/02_pid-laggy.jsonl frame 1333
flight:(r_action(247, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 248, kind al, from traces/02_pid-laggy.jsonl frame 1341
flight:(r_action(248, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 249, kind al, from traces/02_pid-laggy.jsonl frame 1343
flight:(r_action(249, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 250, kind al, from traces/02_pid-laggy.jsonl frame 1344
flight:(r_action(250, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 251, kind al, from traces/02_pid-laggy.jsonl frame 1350
flight:(r_action(251, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 252, kind al, from traces/02_pid-laggy.jsonl frame 1351
flight:(r_action(252, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 253, kind al, from traces/02_pid-laggy.jsonl frame 1354
flight:(r_action(253, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 254, kind al, from traces/02_pid-laggy.jsonl frame 1362
flight:(r_action(254, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 255, kind al, from traces/02_pid-laggy.jsonl frame 1366
flight:(r_action(255, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 256, kind al, from traces/02_pid-laggy.jsonl frame 1387
flight:(r_action(256, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 257, kind al, from traces/02_pid-laggy.jsonl frame 1388
flight:(r_action(257, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 258, kind al, from traces/02_pid-laggy.jsonl frame 1391
flight:(r_action(258, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 259, kind al, from traces/02_pid-laggy.jsonl frame 1406
flight:(r_action(259, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 260, kind al, from traces/02_pid-laggy.jsonl frame 1431
flight:(r_action(260, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 261, kind al, from traces/02_pid-laggy.jsonl frame 1442
flight:(r_action(261, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 262, kind al, from traces/02_pid-laggy.jsonl frame 1443
flight:(r_action(262, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 263, kind al, from traces/02_pid-laggy.jsonl frame 1457
flight:(r_action(263, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 264, kind al, from traces/02_pid-laggy.jsonl frame 1463
flight:(r_action(264, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 265, kind al, from traces/02_pid-laggy.jsonl frame 1466
flight:(r_action(265, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 266, kind al, from traces/02_pid-laggy.jsonl frame 1486
flight:(r_action(266, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 267, kind al, from traces/02_pid-laggy.jsonl frame 1487
flight:(r_action(267, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 268, kind al, from traces/02_pid-laggy.jsonl frame 1509
flight:(r_action(268, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 269, kind al, from traces/02_pid-laggy.jsonl frame 1511
flight:(r_action(269, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 270, kind al, from traces/02_pid-laggy.jsonl frame 1513
flight:(r_action(270, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 271, kind al, from traces/02_pid-laggy.jsonl frame 1534
flight:(r_action(271, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 272, kind al, from traces/02_pid-laggy.jsonl frame 1777
flight:(r_action(272, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 273, kind el, from traces/02_pid-laggy.jsonl frame 1777
flight:(r_action(273, el, A, move_stick(farup)):-distance_goal(A, far), elevation_goal(A, down)).

% r-action 274, kind al, from traces/02_pid-laggy.jsonl frame 1779
flight:(r_action(274, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 275, kind al, from traces/02_pid-laggy.jsonl frame 1787
flight:(r_action(275, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 276, kind al, from traces/02_pid-laggy.jsonl frame 1790
flight:(r_action(276, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 277, kind al, from traces/02_pid-laggy.jsonl frame 1793
flight:(r_action(277, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 278, kind al, from traces/02_pid-laggy.jsonl frame 1794
flight:(r_action(278, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 279, kind al, from traces/02_pid-laggy.jsonl frame 1798
flight:(r_action(279, al, A, move_stick(nil)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 280, kind al, from traces/02_pid-laggy.jsonl frame 1799
flight:(r_action(280, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 281, kind al, from traces/02_pid-laggy.jsonl frame 1800
flight:(r_action(281, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 282, kind al, from traces/02_pid-laggy.jsonl frame 1801
flight:(r_action(282, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 283, kind al, from traces/02_pid-laggy.jsonl frame 1803
flight:(r_action(283, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 284, kind al, from traces/02_pid-laggy.jsonl frame 1816
flight:(r_action(284, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 285, kind al, from traces/02_pid-laggy.jsonl frame 1824
flight:(r_action(285, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 286, kind al, from traces/02_pid-laggy.jsonl frame 2158
flight:(r_action(286, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 287, kind al, from traces/02_pid-laggy.jsonl frame 2169
flight:(r_action(287, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 288, kind al, from traces/02_pid-laggy.jsonl frame 2171
flight:(r_action(288, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 289, kind al, from traces/02_pid-laggy.jsonl frame 2172
flight:(r_action(289, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 290, kind al, from traces/02_pid-laggy.jsonl frame 2187
flight:(r_action(290, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 291, kind al, from traces/02_pid-laggy.jsonl frame 2188
flight:(r_action(291, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 292, kind al, from traces/02_pid-laggy.jsonl frame 2189
flight:(r_action(292, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 293, kind el, from traces/02_pid-laggy.jsonl frame 2189
flight:(r_action(293, el, A, move_stick(nil)):-distance_goal(A, close), elevation_goal(A, down)).

% r-action 294, kind al, from traces/02_pid-laggy.jsonl frame 2190
flight:(r_action(294, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 295, kind al, from traces/02_pid-laggy.jsonl frame 2258
flight:(r_action(295, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 296, kind al, from traces/02_pid-laggy.jsonl frame 2553
flight:(r_action(296, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 297, kind al, from traces/02_pid-laggy.jsonl frame 2557
flight:(r_action(297, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 298, kind al, from traces/02_pid-laggy.jsonl frame 2575
flight:(r_action(298, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 299, kind al, from traces/02_pid-laggy.jsonl frame 3055
flight:(r_action(299, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 300, kind al, from traces/02_pid-laggy.jsonl frame 3056
flight:(r_action(300, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 301, kind el, from traces/03_novice.jsonl frame 253
flight:(r_action(301, el, A, move_stick(fardown)):-distance_goal(A, near), elevation_goal(A, in_front)).

% r-action 302, kind al, from traces/03_novice.jsonl frame 280
flight:(r_action(302, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 303, kind al, from traces/03_novice.jsonl frame 282
flight:(r_action(303, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 304, kind el, from traces/03_novice.jsonl frame 284
flight:(r_action(304, el, A, move_stick(up)):-distance_goal(A, close), elevation_goal(A, up)).

% r-action 305, kind al, from traces/03_novice.jsonl frame 311
flight:(r_action(305, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 306, kind al, from traces/03_novice.jsonl frame 596
flight:(r_action(306, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 307, kind al, from traces/03_novice.jsonl frame 597
flight:(r_action(307, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 308, kind al, from traces/03_novice.jsonl frame 954
flight:(r_action(308, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 309, kind el, from traces/03_novice.jsonl frame 955
flight:(r_action(309, el, A, move_stick(up)):-distance_goal(A, close), elevation_goal(A, down)).

% r-action 310, kind al, from traces/03_novice.jsonl frame 956
flight:(r_action(310, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 311, kind al, from traces/03_novice.jsonl frame 957
flight:(r_action(311, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 312, kind al, from traces/03_novice.jsonl frame 958
flight:(r_action(312, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 313, kind el, from traces/03_novice.jsonl frame 976
flight:(r_action(313, el, A, move_stick(nil)):-distance_goal(A, far), elevation_goal(A, up)).

% r-action 314, kind al, from traces/03_novice.jsonl frame 983
flight:(r_action(314, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 315, kind al, from traces/03_novice.jsonl frame 1271
flight:(r_action(315, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 316, kind al, from traces/03_novice.jsonl frame 1274
flight:(r_action(316, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 317, kind al, from traces/03_novice.jsonl frame 1281
flight:(r_action(317, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 318, kind al, from traces/03_novice.jsonl frame 1282
flight:(r_action(318, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 319, kind al, from traces/03_novice.jsonl frame 1283
flight:(r_action(319, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 320, kind el, from traces/03_novice.jsonl frame 1283
flight:(r_action(320, el, A, move_stick(farup)):-distance_goal(A, near), elevation_goal(A, down)).

% r-action 321, kind al, from traces/03_novice.jsonl frame 1284
flight:(r_action(321, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 322, kind el, from traces/03_novice.jsonl frame 1284
flight:(r_action(322, el, A, move_stick(farup)):-distance_goal(A, close), elevation_goal(A, down)).

% r-action 323, kind al, from traces/03_novice.jsonl frame 1285
flight:(r_action(323, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 324, kind el, from traces/03_novice.jsonl frame 1286
flight:(r_action(324, el, A, move_stick(fardown)):-distance_goal(A, far), elevation_goal(A, up)).

% r-action 325, kind al, from traces/03_novice.jsonl frame 1287
flight:(r_action(325, al, A, move_stick(left)):-distance_goal(A, far), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 326, kind el, from traces/03_novice.jsonl frame 1289
flight:(r_action(326, el, A, move_stick(down)):-distance_goal(A, far), elevation_goal(A, up)).

% r-action 327, kind al, from traces/03_novice.jsonl frame 1651
flight:(r_action(327, al, A, move_stick(left)):-distance_goal(A, close), orientation_goal(A, in_front), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 328, kind al, from traces/03_novice.jsonl frame 1653
flight:(r_action(328, al, A, move_stick(nil)):-distance_goal(A, close), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 329, kind al, from traces/03_novice.jsonl frame 1654
flight:(r_action(329, al, A, move_stick(right)):-distance_goal(A, close), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 330, kind el, from traces/03_novice.jsonl frame 1654
flight:(r_action(330, el, A, move_stick(farup)):-distance_goal(A, close), elevation_goal(A, far_up)).

% r-action 331, kind al, from traces/03_novice.jsonl frame 1656
flight:(r_action(331, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 332, kind al, from traces/03_novice.jsonl frame 1683
flight:(r_action(332, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 333, kind al, from traces/03_novice.jsonl frame 2039
flight:(r_action(333, al, A, move_stick(right)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 334, kind al, from traces/04_pid.jsonl frame 1251
flight:(r_action(334, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 335, kind al, from exploration episode 0 step 216
flight:(r_action(335, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 336, kind el, from exploration episode 0 step 248
flight:(r_action(336, el, A, move_stick(farup)):-distance_goal(A, near), elevation_goal(A, up)).

% r-action 337, kind al, from exploration episode 0 step 256
flight:(r_action(337, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, std)).

% r-action 338, kind al, from exploration episode 0 step 257
flight:(r_action(338, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 339, kind el, from exploration episode 0 step 258
flight:(r_action(339, el, A, move_stick(farup)):-distance_goal(A, near), elevation_goal(A, far_up)).

% r-action 340, kind al, from exploration episode 0 step 268
flight:(r_action(340, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 341, kind al, from exploration episode 0 step 271
flight:(r_action(341, al, A, move_stick(right)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 342, kind al, from exploration episode 0 step 272
flight:(r_action(342, al, A, move_stick(nil)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 343, kind al, from exploration episode 0 step 275
flight:(r_action(343, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 344, kind al, from exploration episode 0 step 276
flight:(r_action(344, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 345, kind al, from exploration episode 0 step 278
flight:(r_action(345, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 346, kind el, from exploration episode 0 step 423
flight:(r_action(346, el, A, move_stick(farup)):-distance_goal(A, far), elevation_goal(A, far_up)).

% r-action 347, kind al, from exploration episode 0 step 899
flight:(r_action(347, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 348, kind al, from exploration episode 0 step 900
flight:(r_action(348, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 349, kind al, from exploration episode 1 step 535
flight:(r_action(349, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 350, kind al, from exploration episode 1 step 1277
flight:(r_action(350, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 351, kind al, from exploration episode 2 step 557
flight:(r_action(351, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, std)).

% r-action 352, kind al, from exploration episode 2 step 558
flight:(r_action(352, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 353, kind al, from exploration episode 3 step 473
flight:(r_action(353, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 354, kind al, from exploration episode 8 step 1241
flight:(r_action(354, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, inc)).

% r-action 355, kind al, from exploration episode 9 step 536
flight:(r_action(355, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 356, kind al, from exploration episode 18 step 279
flight:(r_action(356, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, dec)).

% r-action 357, kind al, from exploration episode 19 step 875
flight:(r_action(357, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, left), plane_rol_trend(A, inc)).

% r-action 358, kind al, from exploration episode 21 step 556
flight:(r_action(358, al, A, move_stick(farleft)):-distance_goal(A, far), orientation_goal(A, left), plane_rol(A, far_right), plane_rol_trend(A, inc)).

% r-action 359, kind al, from exploration episode 25 step 870
flight:(r_action(359, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, left), plane_rol_trend(A, std)).

% r-action 360, kind al, from exploration episode 27 step 279
flight:(r_action(360, al, A, move_stick(farright)):-distance_goal(A, far), orientation_goal(A, far_right), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 361, kind el, from exploration episode 30 step 1246
flight:(r_action(361, el, A, move_stick(fardown)):-distance_goal(A, far), elevation_goal(A, far_down)).

% r-action 362, kind al, from exploration episode 42 step 1251
flight:(r_action(362, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, horizontal), plane_rol_trend(A, dec)).

% r-action 363, kind al, from exploration episode 45 step 269
flight:(r_action(363, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, far_right), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 364, kind al, from exploration episode 64 step 1207
flight:(r_action(364, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, inc)).

% r-action 365, kind al, from exploration episode 73 step 1205
flight:(r_action(365, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, std)).

% r-action 366, kind al, from exploration episode 73 step 1206
flight:(r_action(366, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 367, kind al, from exploration episode 81 step 877
flight:(r_action(367, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, right), plane_rol_trend(A, dec)).

% r-action 368, kind al, from exploration episode 100 step 251
flight:(r_action(368, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, dec)).

% r-action 369, kind al, from exploration episode 100 step 252
flight:(r_action(369, al, A, move_stick(farright)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_left), plane_rol_trend(A, std)).

% r-action 370, kind al, from exploration episode 113 step 255
flight:(r_action(370, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, in_front), plane_rol(A, far_right), plane_rol_trend(A, dec)).

% r-action 371, kind al, from exploration episode 132 step 267
flight:(r_action(371, al, A, move_stick(farleft)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, inc)).

% r-action 372, kind al, from exploration episode 132 step 269
flight:(r_action(372, al, A, move_stick(left)):-distance_goal(A, near), orientation_goal(A, far_left), plane_rol(A, far_left), plane_rol_trend(A, dec)).
