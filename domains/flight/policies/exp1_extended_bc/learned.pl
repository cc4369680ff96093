%  r-actions induced by pyrelrl for domain module flight.
%  Consult after the domain's rules.pl; each clause is an ordinary r-action.
:- multifile flight:r_action/4, flight:r_action/5.
:- dynamic flight:r_action/4, flight:r_action/5.

% r-action 1, kind al_x, from traces/00_pid.jsonl frame 0
flight:(r_action(1, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 1, kind el_x, from traces/00_pid.jsonl frame 0
flight:(r_action(1, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, std), plane_bank(A, level)).

% r-action 2, kind el_x, from traces/00_pid.jsonl frame 1
flight:(r_action(2, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 3, kind el_x, from traces/00_pid.jsonl frame 2
flight:(r_action(3, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, std), plane_bank(A, level)).

% r-action 4, kind el_x, from traces/00_pid.jsonl frame 7
flight:(r_action(4, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 5, kind el_x, from traces/00_pid.jsonl frame 8
flight:(r_action(5, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 6, kind el_x, from traces/00_pid.jsonl frame 9
flight:(r_action(6, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, std), plane_bank(A, level)).

% r-action 7, kind el_x, from traces/00_pid.jsonl frame 12
flight:(r_action(7, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 8, kind el_x, from traces/00_pid.jsonl frame 13
flight:(r_action(8, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, std), plane_bank(A, level)).

% r-action 9, kind el_x, from traces/00_pid.jsonl frame 17
flight:(r_action(9, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 10, kind el_x, from traces/00_pid.jsonl frame 38
flight:(r_action(10, el_x, A, move_stick(down)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 2, kind al_x, from traces/00_pid.jsonl frame 253
flight:(r_action(2, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 11, kind el_x, from traces/00_pid.jsonl frame 253
flight:(r_action(11, el_x, A, move_stick(nil)):-distance_goal(A, near), elevation_error(A, in_front), elevation_trend(A, std), plane_bank(A, level)).

% r-action 12, kind el_x, from traces/00_pid.jsonl frame 254
flight:(r_action(12, el_x, A, move_stick(up)):-distance_goal(A, near), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 13, kind el_x, from traces/00_pid.jsonl frame 255
flight:(r_action(13, el_x, A, move_stick(nil)):-distance_goal(A, near), elevation_error(A, in_front), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 14, kind el_x, from traces/00_pid.jsonl frame 257
flight:(r_action(14, el_x, A, move_stick(nil)):-distance_goal(A, near), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 15, kind el_x, from traces/00_pid.jsonl frame 258
flight:(r_action(15, el_x, A, move_stick(up)):-distance_goal(A, near), elevation_error(A, in_front), elevation_trend(A, std), plane_bank(A, level)).

% r-action 16, kind el_x, from traces/00_pid.jsonl frame 274
flight:(r_action(16, el_x, A, move_stick(up)):-distance_goal(A, near), elevation_error(A, in_front), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 3, kind al_x, from traces/00_pid.jsonl frame 282
flight:(r_action(3, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, close), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 17, kind el_x, from traces/00_pid.jsonl frame 282
flight:(r_action(17, el_x, A, move_stick(nil)):-distance_goal(A, close), elevation_error(A, in_front), elevation_trend(A, std), plane_bank(A, level)).

% r-action 18, kind el_x, from traces/00_pid.jsonl frame 283
flight:(r_action(18, el_x, A, move_stick(nil)):-distance_goal(A, close), elevation_error(A, in_front), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 4, kind al_x, from traces/00_pid.jsonl frame 284
flight:(r_action(4, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, close), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 5, kind al_x, from traces/00_pid.jsonl frame 285
flight:(r_action(5, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 6, kind al_x, from traces/00_pid.jsonl frame 286
flight:(r_action(6, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 7, kind al_x, from traces/00_pid.jsonl frame 289
flight:(r_action(7, al_x, A, move_stick(right)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 19, kind el_x, from traces/00_pid.jsonl frame 289
flight:(r_action(19, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, inc), plane_bank(A, banked)).

% r-action 20, kind el_x, from traces/00_pid.jsonl frame 290
flight:(r_action(20, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 8, kind al_x, from traces/00_pid.jsonl frame 291
flight:(r_action(8, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 21, kind el_x, from traces/00_pid.jsonl frame 291
flight:(r_action(21, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 9, kind al_x, from traces/00_pid.jsonl frame 294
flight:(r_action(9, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 22, kind el_x, from traces/00_pid.jsonl frame 294
flight:(r_action(22, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 10, kind al_x, from traces/00_pid.jsonl frame 295
flight:(r_action(10, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 23, kind el_x, from traces/00_pid.jsonl frame 298
flight:(r_action(23, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, inc), plane_bank(A, banked)).

% r-action 11, kind al_x, from traces/00_pid.jsonl frame 304
flight:(r_action(11, al_x, A, move_stick(right)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 24, kind el_x, from traces/00_pid.jsonl frame 305
flight:(r_action(24, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 25, kind el_x, from traces/00_pid.jsonl frame 306
flight:(r_action(25, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 12, kind al_x, from traces/00_pid.jsonl frame 308
flight:(r_action(12, al_x, A, move_stick(right)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 13, kind al_x, from traces/00_pid.jsonl frame 309
flight:(r_action(13, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 26, kind el_x, from traces/00_pid.jsonl frame 309
flight:(r_action(26, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, inc), plane_bank(A, banked)).

% r-action 14, kind al_x, from traces/00_pid.jsonl frame 324
flight:(r_action(14, al_x, A, move_stick(nil)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 15, kind al_x, from traces/00_pid.jsonl frame 326
flight:(r_action(15, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 16, kind al_x, from traces/00_pid.jsonl frame 330
flight:(r_action(16, al_x, A, move_stick(nil)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 17, kind al_x, from traces/00_pid.jsonl frame 333
flight:(r_action(17, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 27, kind el_x, from traces/00_pid.jsonl frame 351
flight:(r_action(27, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, inc), plane_bank(A, banked)).

% r-action 28, kind el_x, from traces/00_pid.jsonl frame 360
flight:(r_action(28, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 29, kind el_x, from traces/00_pid.jsonl frame 362
flight:(r_action(29, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, std), plane_bank(A, level)).

% r-action 30, kind el_x, from traces/00_pid.jsonl frame 363
flight:(r_action(30, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 31, kind el_x, from traces/00_pid.jsonl frame 364
flight:(r_action(31, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 32, kind el_x, from traces/00_pid.jsonl frame 376
flight:(r_action(32, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 33, kind el_x, from traces/00_pid.jsonl frame 377
flight:(r_action(33, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, std), plane_bank(A, level)).

% r-action 34, kind el_x, from traces/00_pid.jsonl frame 394
flight:(r_action(34, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 35, kind el_x, from traces/00_pid.jsonl frame 491
flight:(r_action(35, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 36, kind el_x, from traces/00_pid.jsonl frame 559
flight:(r_action(36, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 37, kind el_x, from traces/00_pid.jsonl frame 560
flight:(r_action(37, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, in_front), elevation_trend(A, std), plane_bank(A, level)).

% r-action 38, kind el_x, from traces/00_pid.jsonl frame 572
flight:(r_action(38, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, in_front), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 39, kind el_x, from traces/00_pid.jsonl frame 589
flight:(r_action(39, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, up), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 18, kind al_x, from traces/00_pid.jsonl frame 591
flight:(r_action(18, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 19, kind al_x, from traces/00_pid.jsonl frame 592
flight:(r_action(19, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, close), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 40, kind el_x, from traces/00_pid.jsonl frame 592
flight:(r_action(40, el_x, A, move_stick(farup)):-distance_goal(A, close), elevation_error(A, up), elevation_trend(A, std), plane_bank(A, level)).

% r-action 41, kind el_x, from traces/00_pid.jsonl frame 593
flight:(r_action(41, el_x, A, move_stick(farup)):-distance_goal(A, close), elevation_error(A, up), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 20, kind al_x, from traces/00_pid.jsonl frame 594
flight:(r_action(20, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, close), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 21, kind al_x, from traces/00_pid.jsonl frame 595
flight:(r_action(21, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, close), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 42, kind el_x, from traces/00_pid.jsonl frame 595
flight:(r_action(42, el_x, A, move_stick(farup)):-distance_goal(A, close), elevation_error(A, far_up), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 22, kind al_x, from traces/00_pid.jsonl frame 596
flight:(r_action(22, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 43, kind el_x, from traces/00_pid.jsonl frame 596
flight:(r_action(43, el_x, A, move_stick(fardown)):-distance_goal(A, far), elevation_error(A, far_down), elevation_trend(A, std), plane_bank(A, level)).

% r-action 44, kind el_x, from traces/00_pid.jsonl frame 597
flight:(r_action(44, el_x, A, move_stick(down)):-distance_goal(A, far), elevation_error(A, far_down), elevation_trend(A, std), plane_bank(A, level)).

% r-action 23, kind al_x, from traces/00_pid.jsonl frame 598
flight:(r_action(23, al_x, A, move_stick(right)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 45, kind el_x, from traces/00_pid.jsonl frame 598
flight:(r_action(45, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, far_down), elevation_trend(A, std), plane_bank(A, level)).

% r-action 24, kind al_x, from traces/00_pid.jsonl frame 599
flight:(r_action(24, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 46, kind el_x, from traces/00_pid.jsonl frame 599
flight:(r_action(46, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, far_down), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 25, kind al_x, from traces/00_pid.jsonl frame 600
flight:(r_action(25, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 47, kind el_x, from traces/00_pid.jsonl frame 600
flight:(r_action(47, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, far_down), elevation_trend(A, inc), plane_bank(A, banked)).

% r-action 48, kind el_x, from traces/00_pid.jsonl frame 601
flight:(r_action(48, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, inc), plane_bank(A, banked)).

% r-action 26, kind al_x, from traces/00_pid.jsonl frame 603
flight:(r_action(26, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 49, kind el_x, from traces/00_pid.jsonl frame 609
flight:(r_action(49, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 50, kind el_x, from traces/00_pid.jsonl frame 610
flight:(r_action(50, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, inc), plane_bank(A, banked)).

% r-action 51, kind el_x, from traces/00_pid.jsonl frame 641
flight:(r_action(51, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 52, kind el_x, from traces/00_pid.jsonl frame 642
flight:(r_action(52, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 53, kind el_x, from traces/00_pid.jsonl frame 643
flight:(r_action(53, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, std), plane_bank(A, level)).

% r-action 54, kind el_x, from traces/00_pid.jsonl frame 937
flight:(r_action(54, el_x, A, move_stick(down)):-distance_goal(A, close), elevation_error(A, down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 27, kind al_x, from traces/00_pid.jsonl frame 938
flight:(r_action(27, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, close), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 28, kind al_x, from traces/00_pid.jsonl frame 939
flight:(r_action(28, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, std)).

% r-action 29, kind al_x, from traces/00_pid.jsonl frame 940
flight:(r_action(29, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 30, kind al_x, from traces/00_pid.jsonl frame 943
flight:(r_action(30, al_x, A, move_stick(left)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 31, kind al_x, from traces/00_pid.jsonl frame 944
flight:(r_action(31, al_x, A, move_stick(nil)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 32, kind al_x, from traces/00_pid.jsonl frame 946
flight:(r_action(32, al_x, A, move_stick(right)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 33, kind al_x, from traces/00_pid.jsonl frame 947
flight:(r_action(33, al_x, A, move_stick(right)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 34, kind al_x, from traces/00_pid.jsonl frame 948
flight:(r_action(34, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 35, kind al_x, from traces/00_pid.jsonl frame 949
flight:(r_action(35, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, std)).

% r-action 36, kind al_x, from traces/00_pid.jsonl frame 960
flight:(r_action(36, al_x, A, move_stick(left)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, std)).

% r-action 37, kind al_x, from traces/00_pid.jsonl frame 985
flight:(r_action(37, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, std)).

% r-action 38, kind al_x, from traces/00_pid.jsonl frame 1008
flight:(r_action(38, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, std)).

% r-action 39, kind al_x, from traces/00_pid.jsonl frame 1009
flight:(r_action(39, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, std)).

% r-action 40, kind al_x, from traces/00_pid.jsonl frame 1014
flight:(r_action(40, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, inc)).

% r-action 55, kind el_x, from traces/00_pid.jsonl frame 1029
flight:(r_action(55, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 56, kind el_x, from traces/00_pid.jsonl frame 1030
flight:(r_action(56, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 57, kind el_x, from traces/00_pid.jsonl frame 1035
flight:(r_action(57, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, inc), plane_bank(A, banked)).

% r-action 58, kind el_x, from traces/00_pid.jsonl frame 1041
flight:(r_action(58, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 59, kind el_x, from traces/00_pid.jsonl frame 1044
flight:(r_action(59, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 60, kind el_x, from traces/00_pid.jsonl frame 1049
flight:(r_action(60, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, std), plane_bank(A, level)).

% r-action 61, kind el_x, from traces/00_pid.jsonl frame 1052
flight:(r_action(61, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 62, kind el_x, from traces/00_pid.jsonl frame 1059
flight:(r_action(62, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 63, kind el_x, from traces/00_pid.jsonl frame 1217
flight:(r_action(63, el_x, A, move_stick(down)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, std), plane_bank(A, level)).

% r-action 64, kind el_x, from traces/00_pid.jsonl frame 1231
flight:(r_action(64, el_x, A, move_stick(down)):-distance_goal(A, near), elevation_error(A, in_front), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 65, kind el_x, from traces/00_pid.jsonl frame 1239
flight:(r_action(65, el_x, A, move_stick(down)):-distance_goal(A, near), elevation_error(A, in_front), elevation_trend(A, std), plane_bank(A, level)).

% r-action 41, kind al_x, from traces/00_pid.jsonl frame 1250
flight:(r_action(41, al_x, A, move_stick(nil)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, left), plane_rol_trend(A, std)).

% r-action 42, kind al_x, from traces/00_pid.jsonl frame 1251
flight:(r_action(42, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, left), plane_rol_trend(A, std)).

% r-action 43, kind al_x, from traces/00_pid.jsonl frame 1253
flight:(r_action(43, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, left), plane_rol_trend(A, dec)).

% r-action 44, kind al_x, from traces/00_pid.jsonl frame 1255
flight:(r_action(44, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, close), orientation_goal(A, left), plane_rol_trend(A, dec)).

% r-action 66, kind el_x, from traces/00_pid.jsonl frame 1255
flight:(r_action(66, el_x, A, move_stick(down)):-distance_goal(A, close), elevation_error(A, in_front), elevation_trend(A, std), plane_bank(A, level)).

% r-action 67, kind el_x, from traces/00_pid.jsonl frame 1256
flight:(r_action(67, el_x, A, move_stick(down)):-distance_goal(A, close), elevation_error(A, in_front), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 68, kind el_x, from traces/00_pid.jsonl frame 1257
flight:(r_action(68, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, far_up), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 69, kind el_x, from traces/00_pid.jsonl frame 1258
flight:(r_action(69, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, far_up), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 70, kind el_x, from traces/00_pid.jsonl frame 1361
flight:(r_action(70, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 45, kind al_x, from traces/00_pid.jsonl frame 1595
flight:(r_action(45, al_x, A, move_stick(nil)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 46, kind al_x, from traces/00_pid.jsonl frame 1596
flight:(r_action(46, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 71, kind el_x, from traces/00_pid.jsonl frame 1597
flight:(r_action(71, el_x, A, move_stick(up)):-distance_goal(A, near), elevation_error(A, up), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 47, kind al_x, from traces/00_pid.jsonl frame 1598
flight:(r_action(47, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, close), orientation_goal(A, left), plane_rol_trend(A, std)).

% r-action 48, kind al_x, from traces/00_pid.jsonl frame 1601
flight:(r_action(48, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, dec)).

% r-action 72, kind el_x, from traces/00_pid.jsonl frame 1602
flight:(r_action(72, el_x, A, move_stick(down)):-distance_goal(A, far), elevation_error(A, far_down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 73, kind el_x, from traces/00_pid.jsonl frame 1605
flight:(r_action(73, el_x, A, move_stick(down)):-distance_goal(A, far), elevation_error(A, far_down), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 74, kind el_x, from traces/00_pid.jsonl frame 1608
flight:(r_action(74, el_x, A, move_stick(down)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, inc), plane_bank(A, banked)).

% r-action 49, kind al_x, from traces/00_pid.jsonl frame 1609
flight:(r_action(49, al_x, A, move_stick(nil)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 50, kind al_x, from traces/00_pid.jsonl frame 1611
flight:(r_action(50, al_x, A, move_stick(left)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 51, kind al_x, from traces/00_pid.jsonl frame 1612
flight:(r_action(51, al_x, A, move_stick(left)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 52, kind al_x, from traces/00_pid.jsonl frame 1627
flight:(r_action(52, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 53, kind al_x, from traces/00_pid.jsonl frame 1681
flight:(r_action(53, al_x, A, move_stick(left)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 75, kind el_x, from traces/00_pid.jsonl frame 1706
flight:(r_action(75, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 76, kind el_x, from traces/00_pid.jsonl frame 1717
flight:(r_action(76, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, std), plane_bank(A, level)).

% r-action 77, kind el_x, from traces/00_pid.jsonl frame 1719
flight:(r_action(77, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 78, kind el_x, from traces/00_pid.jsonl frame 1960
flight:(r_action(78, el_x, A, move_stick(nil)):-distance_goal(A, close), elevation_error(A, down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 79, kind el_x, from traces/00_pid.jsonl frame 1962
flight:(r_action(79, el_x, A, move_stick(fardown)):-distance_goal(A, close), elevation_error(A, far_down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 80, kind el_x, from traces/00_pid.jsonl frame 1964
flight:(r_action(80, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 81, kind el_x, from traces/00_pid.jsonl frame 1965
flight:(r_action(81, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, inc), plane_bank(A, banked)).

% r-action 54, kind al_x, from traces/00_pid.jsonl frame 2279
flight:(r_action(54, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 55, kind al_x, from traces/00_pid.jsonl frame 2280
flight:(r_action(55, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 56, kind al_x, from traces/00_pid.jsonl frame 2282
flight:(r_action(56, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 57, kind al_x, from traces/00_pid.jsonl frame 2283
flight:(r_action(57, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 58, kind al_x, from traces/00_pid.jsonl frame 2284
flight:(r_action(58, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, close), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 82, kind el_x, from traces/00_pid.jsonl frame 2285
flight:(r_action(82, el_x, A, move_stick(nil)):-distance_goal(A, close), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 59, kind al_x, from traces/00_pid.jsonl frame 2286
flight:(r_action(59, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, inc)).

% r-action 60, kind al_x, from traces/00_pid.jsonl frame 2291
flight:(r_action(60, al_x, A, move_stick(nil)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 61, kind al_x, from traces/00_pid.jsonl frame 2484
flight:(r_action(61, al_x, A, move_stick(right)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, std)).

% r-action 62, kind al_x, from traces/00_pid.jsonl frame 2732
flight:(r_action(62, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, close), orientation_goal(A, left), plane_rol_trend(A, dec)).

% r-action 83, kind el_x, from traces/00_pid.jsonl frame 2732
flight:(r_action(83, el_x, A, move_stick(up)):-distance_goal(A, close), elevation_error(A, in_front), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 63, kind al_x, from traces/01_pid-noisy.jsonl frame 3
flight:(r_action(63, al_x, A, move_stick(right)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 64, kind al_x, from traces/01_pid-noisy.jsonl frame 6
flight:(r_action(64, al_x, A, move_stick(left)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 65, kind al_x, from traces/01_pid-noisy.jsonl frame 263
flight:(r_action(65, al_x, A, move_stick(right)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 66, kind al_x, from traces/01_pid-noisy.jsonl frame 264
flight:(r_action(66, al_x, A, move_stick(left)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 84, kind el_x, from traces/01_pid-noisy.jsonl frame 280
flight:(r_action(84, el_x, A, move_stick(nil)):-distance_goal(A, near), elevation_error(A, up), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 85, kind el_x, from traces/01_pid-noisy.jsonl frame 282
flight:(r_action(85, el_x, A, move_stick(up)):-distance_goal(A, close), elevation_error(A, up), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 67, kind al_x, from traces/01_pid-noisy.jsonl frame 289
flight:(r_action(67, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 68, kind al_x, from traces/01_pid-noisy.jsonl frame 329
flight:(r_action(68, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 69, kind al_x, from traces/01_pid-noisy.jsonl frame 336
flight:(r_action(69, al_x, A, move_stick(right)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 86, kind el_x, from traces/01_pid-noisy.jsonl frame 585
flight:(r_action(86, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, up), elevation_trend(A, std), plane_bank(A, level)).

% r-action 87, kind el_x, from traces/01_pid-noisy.jsonl frame 594
flight:(r_action(87, el_x, A, move_stick(fardown)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, std), plane_bank(A, level)).

% r-action 88, kind el_x, from traces/01_pid-noisy.jsonl frame 595
flight:(r_action(88, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, far_down), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 89, kind el_x, from traces/01_pid-noisy.jsonl frame 596
flight:(r_action(89, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, far_down), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 90, kind el_x, from traces/01_pid-noisy.jsonl frame 597
flight:(r_action(90, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, far_down), elevation_trend(A, inc), plane_bank(A, banked)).

% r-action 91, kind el_x, from traces/01_pid-noisy.jsonl frame 598
flight:(r_action(91, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, far_down), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 70, kind al_x, from traces/01_pid-noisy.jsonl frame 599
flight:(r_action(70, al_x, A, move_stick(left)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 71, kind al_x, from traces/01_pid-noisy.jsonl frame 930
flight:(r_action(71, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 92, kind el_x, from traces/01_pid-noisy.jsonl frame 933
flight:(r_action(92, el_x, A, move_stick(up)):-distance_goal(A, close), elevation_error(A, in_front), elevation_trend(A, std), plane_bank(A, level)).

% r-action 72, kind al_x, from traces/01_pid-noisy.jsonl frame 947
flight:(r_action(72, al_x, A, move_stick(right)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, std)).

% r-action 73, kind al_x, from traces/01_pid-noisy.jsonl frame 992
flight:(r_action(73, al_x, A, move_stick(left)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, std)).

% r-action 74, kind al_x, from traces/01_pid-noisy.jsonl frame 1013
flight:(r_action(74, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, inc)).

% r-action 93, kind el_x, from traces/01_pid-noisy.jsonl frame 1162
flight:(r_action(93, el_x, A, move_stick(down)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 94, kind el_x, from traces/01_pid-noisy.jsonl frame 1247
flight:(r_action(94, el_x, A, move_stick(down)):-distance_goal(A, near), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 75, kind al_x, from traces/01_pid-noisy.jsonl frame 1255
flight:(r_action(75, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, close), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 95, kind el_x, from traces/01_pid-noisy.jsonl frame 1258
flight:(r_action(95, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, far_up), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 96, kind el_x, from traces/01_pid-noisy.jsonl frame 1260
flight:(r_action(96, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, far_up), elevation_trend(A, inc), plane_bank(A, banked)).

% r-action 76, kind al_x, from traces/01_pid-noisy.jsonl frame 1334
flight:(r_action(76, al_x, A, move_stick(right)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, inc)).

% r-action 77, kind al_x, from traces/01_pid-noisy.jsonl frame 1335
flight:(r_action(77, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, inc)).

% r-action 78, kind al_x, from traces/01_pid-noisy.jsonl frame 1599
flight:(r_action(78, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, close), orientation_goal(A, left), plane_rol_trend(A, std)).

% r-action 97, kind el_x, from traces/01_pid-noisy.jsonl frame 1603
flight:(r_action(97, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, far_down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 98, kind el_x, from traces/01_pid-noisy.jsonl frame 1607
flight:(r_action(98, el_x, A, move_stick(down)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 79, kind al_x, from traces/01_pid-noisy.jsonl frame 1619
flight:(r_action(79, al_x, A, move_stick(left)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 80, kind al_x, from traces/01_pid-noisy.jsonl frame 1633
flight:(r_action(80, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 81, kind al_x, from traces/01_pid-noisy.jsonl frame 1690
flight:(r_action(81, al_x, A, move_stick(right)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 99, kind el_x, from traces/01_pid-noisy.jsonl frame 1716
flight:(r_action(99, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 100, kind el_x, from traces/01_pid-noisy.jsonl frame 1962
flight:(r_action(100, el_x, A, move_stick(fardown)):-distance_goal(A, close), elevation_error(A, down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 101, kind el_x, from traces/01_pid-noisy.jsonl frame 1965
flight:(r_action(101, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 102, kind el_x, from traces/01_pid-noisy.jsonl frame 2175
flight:(r_action(102, el_x, A, move_stick(fardown)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 82, kind al_x, from traces/01_pid-noisy.jsonl frame 2273
flight:(r_action(82, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 83, kind al_x, from traces/01_pid-noisy.jsonl frame 2274
flight:(r_action(83, al_x, A, move_stick(right)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 84, kind al_x, from traces/01_pid-noisy.jsonl frame 2282
flight:(r_action(84, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 103, kind el_x, from traces/01_pid-noisy.jsonl frame 2282
flight:(r_action(103, el_x, A, move_stick(nil)):-distance_goal(A, near), elevation_error(A, down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 104, kind el_x, from traces/01_pid-noisy.jsonl frame 2283
flight:(r_action(104, el_x, A, move_stick(fardown)):-distance_goal(A, close), elevation_error(A, in_front), elevation_trend(A, std), plane_bank(A, level)).

% r-action 105, kind el_x, from traces/01_pid-noisy.jsonl frame 2284
flight:(r_action(105, el_x, A, move_stick(down)):-distance_goal(A, close), elevation_error(A, down), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 85, kind al_x, from traces/01_pid-noisy.jsonl frame 2291
flight:(r_action(85, al_x, A, move_stick(right)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 86, kind al_x, from traces/01_pid-noisy.jsonl frame 2306
flight:(r_action(86, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, std)).

% r-action 87, kind al_x, from traces/01_pid-noisy.jsonl frame 2308
flight:(r_action(87, al_x, A, move_stick(nil)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, std)).

% r-action 88, kind al_x, from traces/01_pid-noisy.jsonl frame 2454
flight:(r_action(88, al_x, A, move_stick(farleft)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, std)).

% r-action 89, kind al_x, from traces/01_pid-noisy.jsonl frame 2522
flight:(r_action(89, al_x, A, move_stick(left)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, std)).

% r-action 106, kind el_x, from traces/01_pid-noisy.jsonl frame 2735
flight:(r_action(106, el_x, A, move_stick(up)):-distance_goal(A, close), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 107, kind el_x, from traces/02_pid-laggy.jsonl frame 6
flight:(r_action(107, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 90, kind al_x, from traces/02_pid-laggy.jsonl frame 63
flight:(r_action(90, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 91, kind al_x, from traces/02_pid-laggy.jsonl frame 65
flight:(r_action(91, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 92, kind al_x, from traces/02_pid-laggy.jsonl frame 66
flight:(r_action(92, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 108, kind el_x, from traces/02_pid-laggy.jsonl frame 69
flight:(r_action(108, el_x, A, move_stick(fardown)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 93, kind al_x, from traces/02_pid-laggy.jsonl frame 70
flight:(r_action(93, al_x, A, move_stick(right)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 94, kind al_x, from traces/02_pid-laggy.jsonl frame 72
flight:(r_action(94, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 95, kind al_x, from traces/02_pid-laggy.jsonl frame 73
flight:(r_action(95, al_x, A, move_stick(nil)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 96, kind al_x, from traces/02_pid-laggy.jsonl frame 74
flight:(r_action(96, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 97, kind al_x, from traces/02_pid-laggy.jsonl frame 75
flight:(r_action(97, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 98, kind al_x, from traces/02_pid-laggy.jsonl frame 77
flight:(r_action(98, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 99, kind al_x, from traces/02_pid-laggy.jsonl frame 78
flight:(r_action(99, al_x, A, move_stick(left)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 109, kind el_x, from traces/02_pid-laggy.jsonl frame 79
flight:(r_action(109, el_x, A, move_stick(fardown)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, std), plane_bank(A, level)).

% r-action 100, kind al_x, from traces/02_pid-laggy.jsonl frame 81
flight:(r_action(100, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 101, kind al_x, from traces/02_pid-laggy.jsonl frame 83
flight:(r_action(101, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 102, kind al_x, from traces/02_pid-laggy.jsonl frame 85
flight:(r_action(102, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 103, kind al_x, from traces/02_pid-laggy.jsonl frame 91
flight:(r_action(103, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 104, kind al_x, from traces/02_pid-laggy.jsonl frame 92
flight:(r_action(104, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 105, kind al_x, from traces/02_pid-laggy.jsonl frame 93
flight:(r_action(105, al_x, A, move_stick(farleft)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 106, kind al_x, from traces/02_pid-laggy.jsonl frame 97
flight:(r_action(106, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 107, kind al_x, from traces/02_pid-laggy.jsonl frame 99
flight:(r_action(107, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 108, kind al_x, from traces/02_pid-laggy.jsonl frame 102
flight:(r_action(108, al_x, A, move_stick(farright)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 109, kind al_x, from traces/02_pid-laggy.jsonl frame 103
flight:(r_action(109, al_x, A, move_stick(right)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 110, kind al_x, from traces/02_pid-laggy.jsonl frame 105
flight:(r_action(110, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 111, kind al_x, from traces/02_pid-laggy.jsonl frame 107
flight:(r_action(111, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 112, kind al_x, from traces/02_pid-laggy.jsonl frame 115
flight:(r_action(112, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 110, kind el_x, from traces/02_pid-laggy.jsonl frame 121
flight:(r_action(110, el_x, A, move_stick(down)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 113, kind al_x, from traces/02_pid-laggy.jsonl frame 123
flight:(r_action(113, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 114, kind al_x, from traces/02_pid-laggy.jsonl frame 126
flight:(r_action(114, al_x, A, move_stick(farleft)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 115, kind al_x, from traces/02_pid-laggy.jsonl frame 127
flight:(r_action(115, al_x, A, move_stick(right)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 111, kind el_x, from traces/02_pid-laggy.jsonl frame 130
flight:(r_action(111, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 116, kind al_x, from traces/02_pid-laggy.jsonl frame 134
flight:(r_action(116, al_x, A, move_stick(farright)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 117, kind al_x, from traces/02_pid-laggy.jsonl frame 135
flight:(r_action(117, al_x, A, move_stick(nil)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 112, kind el_x, from traces/02_pid-laggy.jsonl frame 137
flight:(r_action(112, el_x, A, move_stick(down)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 118, kind al_x, from traces/02_pid-laggy.jsonl frame 142
flight:(r_action(118, al_x, A, move_stick(farleft)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 119, kind al_x, from traces/02_pid-laggy.jsonl frame 144
flight:(r_action(119, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 120, kind al_x, from traces/02_pid-laggy.jsonl frame 146
flight:(r_action(120, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 121, kind al_x, from traces/02_pid-laggy.jsonl frame 160
flight:(r_action(121, al_x, A, move_stick(right)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 122, kind al_x, from traces/02_pid-laggy.jsonl frame 170
flight:(r_action(122, al_x, A, move_stick(left)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 123, kind al_x, from traces/02_pid-laggy.jsonl frame 176
flight:(r_action(123, al_x, A, move_stick(farleft)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 124, kind al_x, from traces/02_pid-laggy.jsonl frame 177
flight:(r_action(124, al_x, A, move_stick(nil)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 125, kind al_x, from traces/02_pid-laggy.jsonl frame 193
flight:(r_action(125, al_x, A, move_stick(farleft)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 126, kind al_x, from traces/02_pid-laggy.jsonl frame 194
flight:(r_action(126, al_x, A, move_stick(farleft)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 127, kind al_x, from traces/02_pid-laggy.jsonl frame 220
flight:(r_action(127, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 128, kind al_x, from traces/02_pid-laggy.jsonl frame 227
flight:(r_action(128, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 129, kind al_x, from traces/02_pid-laggy.jsonl frame 229
flight:(r_action(129, al_x, A, move_stick(left)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 130, kind al_x, from traces/02_pid-laggy.jsonl frame 238
flight:(r_action(130, al_x, A, move_stick(farright)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 131, kind al_x, from traces/02_pid-laggy.jsonl frame 239
flight:(r_action(131, al_x, A, move_stick(right)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 132, kind al_x, from traces/02_pid-laggy.jsonl frame 242
flight:(r_action(132, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 133, kind al_x, from traces/02_pid-laggy.jsonl frame 243
flight:(r_action(133, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 134, kind al_x, from traces/02_pid-laggy.jsonl frame 256
flight:(r_action(134, al_x, A, move_stick(farright)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 135, kind al_x, from traces/02_pid-laggy.jsonl frame 257
flight:(r_action(135, al_x, A, move_stick(nil)):-bank_error(A, far_right), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 113, kind el_x, from traces/02_pid-laggy.jsonl frame 257
flight:(r_action(113, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, in_front), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 136, kind al_x, from traces/02_pid-laggy.jsonl frame 258
flight:(r_action(136, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 114, kind el_x, from traces/02_pid-laggy.jsonl frame 258
flight:(r_action(114, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, in_front), elevation_trend(A, inc), plane_bank(A, banked)).

% r-action 115, kind el_x, from traces/02_pid-laggy.jsonl frame 259
flight:(r_action(115, el_x, A, move_stick(up)):-distance_goal(A, near), elevation_error(A, in_front), elevation_trend(A, inc), plane_bank(A, banked)).

% r-action 137, kind al_x, from traces/02_pid-laggy.jsonl frame 261
flight:(r_action(137, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 138, kind al_x, from traces/02_pid-laggy.jsonl frame 263
flight:(r_action(138, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 116, kind el_x, from traces/02_pid-laggy.jsonl frame 263
flight:(r_action(116, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, up), elevation_trend(A, inc), plane_bank(A, banked)).

% r-action 139, kind al_x, from traces/02_pid-laggy.jsonl frame 264
flight:(r_action(139, al_x, A, move_stick(farleft)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 140, kind al_x, from traces/02_pid-laggy.jsonl frame 265
flight:(r_action(140, al_x, A, move_stick(right)):-bank_error(A, far_left), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 141, kind al_x, from traces/02_pid-laggy.jsonl frame 266
flight:(r_action(141, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 117, kind el_x, from traces/02_pid-laggy.jsonl frame 266
flight:(r_action(117, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, up), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 118, kind el_x, from traces/02_pid-laggy.jsonl frame 273
flight:(r_action(118, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 142, kind al_x, from traces/02_pid-laggy.jsonl frame 274
flight:(r_action(142, al_x, A, move_stick(right)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 143, kind al_x, from traces/02_pid-laggy.jsonl frame 275
flight:(r_action(143, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 144, kind al_x, from traces/02_pid-laggy.jsonl frame 278
flight:(r_action(144, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 145, kind al_x, from traces/02_pid-laggy.jsonl frame 280
flight:(r_action(145, al_x, A, move_stick(farleft)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 119, kind el_x, from traces/02_pid-laggy.jsonl frame 281
flight:(r_action(119, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, up), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 146, kind al_x, from traces/02_pid-laggy.jsonl frame 282
flight:(r_action(146, al_x, A, move_stick(nil)):-bank_error(A, far_left), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 147, kind al_x, from traces/02_pid-laggy.jsonl frame 284
flight:(r_action(147, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, near), orientation_goal(A, far_right), plane_rol_trend(A, dec)).

% r-action 148, kind al_x, from traces/02_pid-laggy.jsonl frame 286
flight:(r_action(148, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, near), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 149, kind al_x, from traces/02_pid-laggy.jsonl frame 289
flight:(r_action(149, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 150, kind al_x, from traces/02_pid-laggy.jsonl frame 292
flight:(r_action(150, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 151, kind al_x, from traces/02_pid-laggy.jsonl frame 295
flight:(r_action(151, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 152, kind al_x, from traces/02_pid-laggy.jsonl frame 299
flight:(r_action(152, al_x, A, move_stick(left)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 153, kind al_x, from traces/02_pid-laggy.jsonl frame 308
flight:(r_action(153, al_x, A, move_stick(nil)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 154, kind al_x, from traces/02_pid-laggy.jsonl frame 317
flight:(r_action(154, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 155, kind al_x, from traces/02_pid-laggy.jsonl frame 422
flight:(r_action(155, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 156, kind al_x, from traces/02_pid-laggy.jsonl frame 440
flight:(r_action(156, al_x, A, move_stick(nil)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 157, kind al_x, from traces/02_pid-laggy.jsonl frame 512
flight:(r_action(157, al_x, A, move_stick(left)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 158, kind al_x, from traces/02_pid-laggy.jsonl frame 532
flight:(r_action(158, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 159, kind al_x, from traces/02_pid-laggy.jsonl frame 543
flight:(r_action(159, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 160, kind al_x, from traces/02_pid-laggy.jsonl frame 589
flight:(r_action(160, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 161, kind al_x, from traces/02_pid-laggy.jsonl frame 591
flight:(r_action(161, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 162, kind al_x, from traces/02_pid-laggy.jsonl frame 593
flight:(r_action(162, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 163, kind al_x, from traces/02_pid-laggy.jsonl frame 596
flight:(r_action(163, al_x, A, move_stick(right)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 164, kind al_x, from traces/02_pid-laggy.jsonl frame 597
flight:(r_action(164, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 165, kind al_x, from traces/02_pid-laggy.jsonl frame 598
flight:(r_action(165, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 166, kind al_x, from traces/02_pid-laggy.jsonl frame 600
flight:(r_action(166, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 167, kind al_x, from traces/02_pid-laggy.jsonl frame 601
flight:(r_action(167, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 168, kind al_x, from traces/02_pid-laggy.jsonl frame 603
flight:(r_action(168, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 169, kind al_x, from traces/02_pid-laggy.jsonl frame 604
flight:(r_action(169, al_x, A, move_stick(farleft)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 170, kind al_x, from traces/02_pid-laggy.jsonl frame 605
flight:(r_action(170, al_x, A, move_stick(left)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 171, kind al_x, from traces/02_pid-laggy.jsonl frame 606
flight:(r_action(171, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 172, kind al_x, from traces/02_pid-laggy.jsonl frame 607
flight:(r_action(172, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 173, kind al_x, from traces/02_pid-laggy.jsonl frame 611
flight:(r_action(173, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 174, kind al_x, from traces/02_pid-laggy.jsonl frame 616
flight:(r_action(174, al_x, A, move_stick(right)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 175, kind al_x, from traces/02_pid-laggy.jsonl frame 617
flight:(r_action(175, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 176, kind al_x, from traces/02_pid-laggy.jsonl frame 618
flight:(r_action(176, al_x, A, move_stick(left)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 177, kind al_x, from traces/02_pid-laggy.jsonl frame 620
flight:(r_action(177, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 178, kind al_x, from traces/02_pid-laggy.jsonl frame 621
flight:(r_action(178, al_x, A, move_stick(left)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 179, kind al_x, from traces/02_pid-laggy.jsonl frame 623
flight:(r_action(179, al_x, A, move_stick(left)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 180, kind al_x, from traces/02_pid-laggy.jsonl frame 624
flight:(r_action(180, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 181, kind al_x, from traces/02_pid-laggy.jsonl frame 626
flight:(r_action(181, al_x, A, move_stick(right)):-bank_error(A, far_left), distance_goal(A, close), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 182, kind al_x, from traces/02_pid-laggy.jsonl frame 628
flight:(r_action(182, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, close), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 120, kind el_x, from traces/02_pid-laggy.jsonl frame 636
flight:(r_action(120, el_x, A, move_stick(down)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 121, kind el_x, from traces/02_pid-laggy.jsonl frame 638
flight:(r_action(121, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, inc), plane_bank(A, banked)).

% r-action 183, kind al_x, from traces/02_pid-laggy.jsonl frame 643
flight:(r_action(183, al_x, A, move_stick(left)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 184, kind al_x, from traces/02_pid-laggy.jsonl frame 645
flight:(r_action(184, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 185, kind al_x, from traces/02_pid-laggy.jsonl frame 653
flight:(r_action(185, al_x, A, move_stick(right)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 186, kind al_x, from traces/02_pid-laggy.jsonl frame 655
flight:(r_action(186, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 187, kind al_x, from traces/02_pid-laggy.jsonl frame 668
flight:(r_action(187, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 188, kind al_x, from traces/02_pid-laggy.jsonl frame 676
flight:(r_action(188, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 189, kind al_x, from traces/02_pid-laggy.jsonl frame 969
flight:(r_action(189, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 190, kind al_x, from traces/02_pid-laggy.jsonl frame 970
flight:(r_action(190, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 191, kind al_x, from traces/02_pid-laggy.jsonl frame 971
flight:(r_action(191, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 192, kind al_x, from traces/02_pid-laggy.jsonl frame 974
flight:(r_action(192, al_x, A, move_stick(farright)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 193, kind al_x, from traces/02_pid-laggy.jsonl frame 975
flight:(r_action(193, al_x, A, move_stick(right)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 194, kind al_x, from traces/02_pid-laggy.jsonl frame 977
flight:(r_action(194, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 122, kind el_x, from traces/02_pid-laggy.jsonl frame 978
flight:(r_action(122, el_x, A, move_stick(up)):-distance_goal(A, near), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 195, kind al_x, from traces/02_pid-laggy.jsonl frame 979
flight:(r_action(195, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 196, kind al_x, from traces/02_pid-laggy.jsonl frame 987
flight:(r_action(196, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 197, kind al_x, from traces/02_pid-laggy.jsonl frame 992
flight:(r_action(197, al_x, A, move_stick(nil)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 123, kind el_x, from traces/02_pid-laggy.jsonl frame 994
flight:(r_action(123, el_x, A, move_stick(up)):-distance_goal(A, near), elevation_error(A, in_front), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 198, kind al_x, from traces/02_pid-laggy.jsonl frame 999
flight:(r_action(198, al_x, A, move_stick(left)):-bank_error(A, far_left), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 199, kind al_x, from traces/02_pid-laggy.jsonl frame 1001
flight:(r_action(199, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, close), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 124, kind el_x, from traces/02_pid-laggy.jsonl frame 1001
flight:(r_action(124, el_x, A, move_stick(farup)):-distance_goal(A, close), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 200, kind al_x, from traces/02_pid-laggy.jsonl frame 1002
flight:(r_action(200, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, close), orientation_goal(A, far_right), plane_rol_trend(A, dec)).

% r-action 201, kind al_x, from traces/02_pid-laggy.jsonl frame 1004
flight:(r_action(201, al_x, A, move_stick(farright)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, inc)).

% r-action 202, kind al_x, from traces/02_pid-laggy.jsonl frame 1014
flight:(r_action(202, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 203, kind al_x, from traces/02_pid-laggy.jsonl frame 1015
flight:(r_action(203, al_x, A, move_stick(farleft)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 204, kind al_x, from traces/02_pid-laggy.jsonl frame 1016
flight:(r_action(204, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 205, kind al_x, from traces/02_pid-laggy.jsonl frame 1020
flight:(r_action(205, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, inc)).

% r-action 206, kind al_x, from traces/02_pid-laggy.jsonl frame 1023
flight:(r_action(206, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, inc)).

% r-action 207, kind al_x, from traces/02_pid-laggy.jsonl frame 1024
flight:(r_action(207, al_x, A, move_stick(farright)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, inc)).

% r-action 208, kind al_x, from traces/02_pid-laggy.jsonl frame 1025
flight:(r_action(208, al_x, A, move_stick(nil)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, inc)).

% r-action 209, kind al_x, from traces/02_pid-laggy.jsonl frame 1033
flight:(r_action(209, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 210, kind al_x, from traces/02_pid-laggy.jsonl frame 1040
flight:(r_action(210, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, inc)).

% r-action 211, kind al_x, from traces/02_pid-laggy.jsonl frame 1041
flight:(r_action(211, al_x, A, move_stick(right)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, inc)).

% r-action 212, kind al_x, from traces/02_pid-laggy.jsonl frame 1042
flight:(r_action(212, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, inc)).

% r-action 213, kind al_x, from traces/02_pid-laggy.jsonl frame 1043
flight:(r_action(213, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, inc)).

% r-action 214, kind al_x, from traces/02_pid-laggy.jsonl frame 1045
flight:(r_action(214, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, std)).

% r-action 215, kind al_x, from traces/02_pid-laggy.jsonl frame 1046
flight:(r_action(215, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, dec)).

% r-action 216, kind al_x, from traces/02_pid-laggy.jsonl frame 1047
flight:(r_action(216, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, dec)).

% r-action 217, kind al_x, from traces/02_pid-laggy.jsonl frame 1048
flight:(r_action(217, al_x, A, move_stick(farleft)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, dec)).

% r-action 218, kind al_x, from traces/02_pid-laggy.jsonl frame 1049
flight:(r_action(218, al_x, A, move_stick(left)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, dec)).

% r-action 219, kind al_x, from traces/02_pid-laggy.jsonl frame 1050
flight:(r_action(219, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, dec)).

% r-action 220, kind al_x, from traces/02_pid-laggy.jsonl frame 1053
flight:(r_action(220, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, std)).

% r-action 221, kind al_x, from traces/02_pid-laggy.jsonl frame 1054
flight:(r_action(221, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, inc)).

% r-action 222, kind al_x, from traces/02_pid-laggy.jsonl frame 1060
flight:(r_action(222, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, inc)).

% r-action 223, kind al_x, from traces/02_pid-laggy.jsonl frame 1062
flight:(r_action(223, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, std)).

% r-action 224, kind al_x, from traces/02_pid-laggy.jsonl frame 1066
flight:(r_action(224, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, dec)).

% r-action 225, kind al_x, from traces/02_pid-laggy.jsonl frame 1099
flight:(r_action(225, al_x, A, move_stick(farleft)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, dec)).

% r-action 226, kind al_x, from traces/02_pid-laggy.jsonl frame 1100
flight:(r_action(226, al_x, A, move_stick(nil)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, dec)).

% r-action 227, kind al_x, from traces/02_pid-laggy.jsonl frame 1109
flight:(r_action(227, al_x, A, move_stick(left)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, inc)).

% r-action 228, kind al_x, from traces/02_pid-laggy.jsonl frame 1116
flight:(r_action(228, al_x, A, move_stick(left)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 229, kind al_x, from traces/02_pid-laggy.jsonl frame 1126
flight:(r_action(229, al_x, A, move_stick(nil)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, inc)).

% r-action 125, kind el_x, from traces/02_pid-laggy.jsonl frame 1248
flight:(r_action(125, el_x, A, move_stick(fardown)):-distance_goal(A, far), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 126, kind el_x, from traces/02_pid-laggy.jsonl frame 1317
flight:(r_action(126, el_x, A, move_stick(nil)):-distance_goal(A, near), elevation_error(A, in_front), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 127, kind el_x, from traces/02_pid-laggy.jsonl frame 1318
flight:(r_action(127, el_x, A, move_stick(nil)):-distance_goal(A, near), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 128, kind el_x, from traces/02_pid-laggy.jsonl frame 1328
flight:(r_action(128, el_x, A, move_stick(up)):-distance_goal(A, near), elevation_error(A, down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 129, kind el_x, from traces/02_pid-laggy.jsonl frame 1332
flight:(r_action(129, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, down), elevation_trend(A, std), plane_bank(A, level)).

% r-action 230, kind al_x, from traces/02_pid-laggy.jsonl frame 1333
flight:(r_action(230, al_x, A, move_stick(farright)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 130, kind el_x, from traces/02_pid-laggy.jsonl frame 1333
flight:(r_action(130, el_x, A, move_stick(up)):-distance_goal(A, near), elevation_error(A, down), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 231, kind al_x, from traces/02_pid-laggy.jsonl frame 1334
flight:(r_action(231, al_x, A, move_stick(left)):-bank_error(A, far_right), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 232, kind al_x, from traces/02_pid-laggy.jsonl frame 1344
flight:(r_action(232, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, near), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 131, kind el_x, from traces/02_pid-laggy.jsonl frame 1347
flight:(r_action(131, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, down), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 233, kind al_x, from traces/02_pid-laggy.jsonl frame 1349
flight:(r_action(233, al_x, A, move_stick(farright)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 234, kind al_x, from traces/02_pid-laggy.jsonl frame 1350
flight:(r_action(234, al_x, A, move_stick(nil)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, inc)).

% r-action 132, kind el_x, from traces/02_pid-laggy.jsonl frame 1358
flight:(r_action(132, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, far_up), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 235, kind al_x, from traces/02_pid-laggy.jsonl frame 1362
flight:(r_action(235, al_x, A, move_stick(left)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 236, kind al_x, from traces/02_pid-laggy.jsonl frame 1366
flight:(r_action(236, al_x, A, move_stick(farright)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, std)).

% r-action 237, kind al_x, from traces/02_pid-laggy.jsonl frame 1379
flight:(r_action(237, al_x, A, move_stick(right)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 238, kind al_x, from traces/02_pid-laggy.jsonl frame 1387
flight:(r_action(238, al_x, A, move_stick(right)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, inc)).

% r-action 239, kind al_x, from traces/02_pid-laggy.jsonl frame 1388
flight:(r_action(239, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, inc)).

% r-action 240, kind al_x, from traces/02_pid-laggy.jsonl frame 1406
flight:(r_action(240, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, inc)).

% r-action 241, kind al_x, from traces/02_pid-laggy.jsonl frame 1412
flight:(r_action(241, al_x, A, move_stick(farleft)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 242, kind al_x, from traces/02_pid-laggy.jsonl frame 1413
flight:(r_action(242, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 243, kind al_x, from traces/02_pid-laggy.jsonl frame 1426
flight:(r_action(243, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, std)).

% r-action 244, kind al_x, from traces/02_pid-laggy.jsonl frame 1430
flight:(r_action(244, al_x, A, move_stick(left)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, dec)).

% r-action 245, kind al_x, from traces/02_pid-laggy.jsonl frame 1431
flight:(r_action(245, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, dec)).

% r-action 246, kind al_x, from traces/02_pid-laggy.jsonl frame 1432
flight:(r_action(246, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, dec)).

% r-action 247, kind al_x, from traces/02_pid-laggy.jsonl frame 1458
flight:(r_action(247, al_x, A, move_stick(left)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, inc)).

% r-action 248, kind al_x, from traces/02_pid-laggy.jsonl frame 1468
flight:(r_action(248, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, std)).

% r-action 249, kind al_x, from traces/02_pid-laggy.jsonl frame 1479
flight:(r_action(249, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, std)).

% r-action 250, kind al_x, from traces/02_pid-laggy.jsonl frame 1483
flight:(r_action(250, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, dec)).

% r-action 251, kind al_x, from traces/02_pid-laggy.jsonl frame 1499
flight:(r_action(251, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, dec)).

% r-action 252, kind al_x, from traces/02_pid-laggy.jsonl frame 1509
flight:(r_action(252, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 253, kind al_x, from traces/02_pid-laggy.jsonl frame 1776
flight:(r_action(253, al_x, A, move_stick(nil)):-bank_error(A, right), distance_goal(A, close), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 254, kind al_x, from traces/02_pid-laggy.jsonl frame 1777
flight:(r_action(254, al_x, A, move_stick(nil)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 133, kind el_x, from traces/02_pid-laggy.jsonl frame 1777
flight:(r_action(133, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, far_down), elevation_trend(A, std), plane_bank(A, level)).

% r-action 255, kind al_x, from traces/02_pid-laggy.jsonl frame 1779
flight:(r_action(255, al_x, A, move_stick(left)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 134, kind el_x, from traces/02_pid-laggy.jsonl frame 1779
flight:(r_action(134, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, far_down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 135, kind el_x, from traces/02_pid-laggy.jsonl frame 1784
flight:(r_action(135, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, far_down), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 256, kind al_x, from traces/02_pid-laggy.jsonl frame 1787
flight:(r_action(256, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 136, kind el_x, from traces/02_pid-laggy.jsonl frame 1787
flight:(r_action(136, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, far_down), elevation_trend(A, inc), plane_bank(A, banked)).

% r-action 257, kind al_x, from traces/02_pid-laggy.jsonl frame 1788
flight:(r_action(257, al_x, A, move_stick(right)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 258, kind al_x, from traces/02_pid-laggy.jsonl frame 1789
flight:(r_action(258, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 259, kind al_x, from traces/02_pid-laggy.jsonl frame 1790
flight:(r_action(259, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 260, kind al_x, from traces/02_pid-laggy.jsonl frame 1791
flight:(r_action(260, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 261, kind al_x, from traces/02_pid-laggy.jsonl frame 1793
flight:(r_action(261, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 262, kind al_x, from traces/02_pid-laggy.jsonl frame 1794
flight:(r_action(262, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, dec)).

% r-action 263, kind al_x, from traces/02_pid-laggy.jsonl frame 1795
flight:(r_action(263, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, dec)).

% r-action 264, kind al_x, from traces/02_pid-laggy.jsonl frame 1797
flight:(r_action(264, al_x, A, move_stick(farleft)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, dec)).

% r-action 265, kind al_x, from traces/02_pid-laggy.jsonl frame 1798
flight:(r_action(265, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, dec)).

% r-action 266, kind al_x, from traces/02_pid-laggy.jsonl frame 1799
flight:(r_action(266, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, dec)).

% r-action 267, kind al_x, from traces/02_pid-laggy.jsonl frame 1800
flight:(r_action(267, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, dec)).

% r-action 268, kind al_x, from traces/02_pid-laggy.jsonl frame 1814
flight:(r_action(268, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 269, kind al_x, from traces/02_pid-laggy.jsonl frame 1816
flight:(r_action(269, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, dec)).

% r-action 270, kind al_x, from traces/02_pid-laggy.jsonl frame 1817
flight:(r_action(270, al_x, A, move_stick(left)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, dec)).

% r-action 271, kind al_x, from traces/02_pid-laggy.jsonl frame 1819
flight:(r_action(271, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, dec)).

% r-action 272, kind al_x, from traces/02_pid-laggy.jsonl frame 1824
flight:(r_action(272, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 273, kind al_x, from traces/02_pid-laggy.jsonl frame 1858
flight:(r_action(273, al_x, A, move_stick(right)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, dec)).

% r-action 274, kind al_x, from traces/02_pid-laggy.jsonl frame 1877
flight:(r_action(274, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 275, kind al_x, from traces/02_pid-laggy.jsonl frame 1903
flight:(r_action(275, al_x, A, move_stick(nil)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 276, kind al_x, from traces/02_pid-laggy.jsonl frame 2095
flight:(r_action(276, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 277, kind al_x, from traces/02_pid-laggy.jsonl frame 2158
flight:(r_action(277, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 278, kind al_x, from traces/02_pid-laggy.jsonl frame 2161
flight:(r_action(278, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 279, kind al_x, from traces/02_pid-laggy.jsonl frame 2167
flight:(r_action(279, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 137, kind el_x, from traces/02_pid-laggy.jsonl frame 2186
flight:(r_action(137, el_x, A, move_stick(up)):-distance_goal(A, near), elevation_error(A, down), elevation_trend(A, std), plane_bank(A, level)).

% r-action 280, kind al_x, from traces/02_pid-laggy.jsonl frame 2187
flight:(r_action(280, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, close), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 138, kind el_x, from traces/02_pid-laggy.jsonl frame 2187
flight:(r_action(138, el_x, A, move_stick(up)):-distance_goal(A, close), elevation_error(A, down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 281, kind al_x, from traces/02_pid-laggy.jsonl frame 2188
flight:(r_action(281, al_x, A, move_stick(left)):-bank_error(A, level), distance_goal(A, close), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 282, kind al_x, from traces/02_pid-laggy.jsonl frame 2189
flight:(r_action(282, al_x, A, move_stick(left)):-bank_error(A, left), distance_goal(A, close), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 139, kind el_x, from traces/02_pid-laggy.jsonl frame 2189
flight:(r_action(139, el_x, A, move_stick(nil)):-distance_goal(A, close), elevation_error(A, far_down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 140, kind el_x, from traces/02_pid-laggy.jsonl frame 2190
flight:(r_action(140, el_x, A, move_stick(down)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, std), plane_bank(A, level)).

% r-action 141, kind el_x, from traces/02_pid-laggy.jsonl frame 2191
flight:(r_action(141, el_x, A, move_stick(down)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 142, kind el_x, from traces/02_pid-laggy.jsonl frame 2192
flight:(r_action(142, el_x, A, move_stick(fardown)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, std), plane_bank(A, level)).

% r-action 283, kind al_x, from traces/02_pid-laggy.jsonl frame 2199
flight:(r_action(283, al_x, A, move_stick(right)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 284, kind al_x, from traces/02_pid-laggy.jsonl frame 2215
flight:(r_action(284, al_x, A, move_stick(farright)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 285, kind al_x, from traces/02_pid-laggy.jsonl frame 2216
flight:(r_action(285, al_x, A, move_stick(nil)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 286, kind al_x, from traces/02_pid-laggy.jsonl frame 2223
flight:(r_action(286, al_x, A, move_stick(farleft)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, dec)).

% r-action 287, kind al_x, from traces/02_pid-laggy.jsonl frame 2240
flight:(r_action(287, al_x, A, move_stick(left)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, dec)).

% r-action 288, kind al_x, from traces/02_pid-laggy.jsonl frame 2316
flight:(r_action(288, al_x, A, move_stick(left)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 143, kind el_x, from traces/02_pid-laggy.jsonl frame 2547
flight:(r_action(143, el_x, A, move_stick(up)):-distance_goal(A, near), elevation_error(A, up), elevation_trend(A, std), plane_bank(A, level)).

% r-action 144, kind el_x, from traces/02_pid-laggy.jsonl frame 2548
flight:(r_action(144, el_x, A, move_stick(up)):-distance_goal(A, near), elevation_error(A, up), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 289, kind al_x, from traces/02_pid-laggy.jsonl frame 2575
flight:(r_action(289, al_x, A, move_stick(left)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, inc)).

% r-action 145, kind el_x, from traces/02_pid-laggy.jsonl frame 2593
flight:(r_action(145, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 290, kind al_x, from traces/02_pid-laggy.jsonl frame 2625
flight:(r_action(290, al_x, A, move_stick(right)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, inc)).

% r-action 291, kind al_x, from traces/02_pid-laggy.jsonl frame 2633
flight:(r_action(291, al_x, A, move_stick(left)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 292, kind al_x, from traces/02_pid-laggy.jsonl frame 2636
flight:(r_action(292, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 293, kind al_x, from traces/02_pid-laggy.jsonl frame 2638
flight:(r_action(293, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, std)).

% r-action 294, kind al_x, from traces/02_pid-laggy.jsonl frame 2660
flight:(r_action(294, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, inc)).

% r-action 295, kind al_x, from traces/02_pid-laggy.jsonl frame 2667
flight:(r_action(295, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 296, kind al_x, from traces/02_pid-laggy.jsonl frame 2672
flight:(r_action(296, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, std)).

% r-action 297, kind al_x, from traces/02_pid-laggy.jsonl frame 3056
flight:(r_action(297, al_x, A, move_stick(left)):-bank_error(A, far_right), distance_goal(A, close), orientation_goal(A, far_left), plane_rol_trend(A, std)).

% r-action 298, kind al_x, from traces/03_novice.jsonl frame 106
flight:(r_action(298, al_x, A, move_stick(right)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 299, kind al_x, from traces/03_novice.jsonl frame 143
flight:(r_action(299, al_x, A, move_stick(right)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 300, kind al_x, from traces/03_novice.jsonl frame 161
flight:(r_action(300, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 301, kind al_x, from traces/03_novice.jsonl frame 212
flight:(r_action(301, al_x, A, move_stick(nil)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 302, kind al_x, from traces/03_novice.jsonl frame 219
flight:(r_action(302, al_x, A, move_stick(left)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 146, kind el_x, from traces/03_novice.jsonl frame 233
flight:(r_action(146, el_x, A, move_stick(fardown)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 147, kind el_x, from traces/03_novice.jsonl frame 253
flight:(r_action(147, el_x, A, move_stick(fardown)):-distance_goal(A, near), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 148, kind el_x, from traces/03_novice.jsonl frame 270
flight:(r_action(148, el_x, A, move_stick(nil)):-distance_goal(A, near), elevation_error(A, up), elevation_trend(A, std), plane_bank(A, level)).

% r-action 149, kind el_x, from traces/03_novice.jsonl frame 280
flight:(r_action(149, el_x, A, move_stick(down)):-distance_goal(A, near), elevation_error(A, up), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 303, kind al_x, from traces/03_novice.jsonl frame 282
flight:(r_action(303, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, close), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 150, kind el_x, from traces/03_novice.jsonl frame 282
flight:(r_action(150, el_x, A, move_stick(fardown)):-distance_goal(A, close), elevation_error(A, up), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 304, kind al_x, from traces/03_novice.jsonl frame 283
flight:(r_action(304, al_x, A, move_stick(nil)):-bank_error(A, far_left), distance_goal(A, close), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 151, kind el_x, from traces/03_novice.jsonl frame 283
flight:(r_action(151, el_x, A, move_stick(down)):-distance_goal(A, close), elevation_error(A, up), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 152, kind el_x, from traces/03_novice.jsonl frame 284
flight:(r_action(152, el_x, A, move_stick(up)):-distance_goal(A, close), elevation_error(A, far_up), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 153, kind el_x, from traces/03_novice.jsonl frame 290
flight:(r_action(153, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 154, kind el_x, from traces/03_novice.jsonl frame 291
flight:(r_action(154, el_x, A, move_stick(fardown)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 155, kind el_x, from traces/03_novice.jsonl frame 301
flight:(r_action(155, el_x, A, move_stick(down)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 156, kind el_x, from traces/03_novice.jsonl frame 304
flight:(r_action(156, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 305, kind al_x, from traces/03_novice.jsonl frame 310
flight:(r_action(305, al_x, A, move_stick(right)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 157, kind el_x, from traces/03_novice.jsonl frame 375
flight:(r_action(157, el_x, A, move_stick(down)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 306, kind al_x, from traces/03_novice.jsonl frame 382
flight:(r_action(306, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 158, kind el_x, from traces/03_novice.jsonl frame 395
flight:(r_action(158, el_x, A, move_stick(down)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, std), plane_bank(A, level)).

% r-action 307, kind al_x, from traces/03_novice.jsonl frame 504
flight:(r_action(307, al_x, A, move_stick(left)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 308, kind al_x, from traces/03_novice.jsonl frame 595
flight:(r_action(308, al_x, A, move_stick(left)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 309, kind al_x, from traces/03_novice.jsonl frame 599
flight:(r_action(309, al_x, A, move_stick(right)):-bank_error(A, far_left), distance_goal(A, close), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 159, kind el_x, from traces/03_novice.jsonl frame 607
flight:(r_action(159, el_x, A, move_stick(down)):-distance_goal(A, far), elevation_error(A, far_down), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 160, kind el_x, from traces/03_novice.jsonl frame 943
flight:(r_action(160, el_x, A, move_stick(nil)):-distance_goal(A, near), elevation_error(A, down), elevation_trend(A, std), plane_bank(A, level)).

% r-action 310, kind al_x, from traces/03_novice.jsonl frame 954
flight:(r_action(310, al_x, A, move_stick(right)):-bank_error(A, far_left), distance_goal(A, close), orientation_goal(A, right), plane_rol_trend(A, inc)).

% r-action 161, kind el_x, from traces/03_novice.jsonl frame 955
flight:(r_action(161, el_x, A, move_stick(up)):-distance_goal(A, close), elevation_error(A, far_down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 311, kind al_x, from traces/03_novice.jsonl frame 956
flight:(r_action(311, al_x, A, move_stick(right)):-bank_error(A, far_left), distance_goal(A, close), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 312, kind al_x, from traces/03_novice.jsonl frame 957
flight:(r_action(312, al_x, A, move_stick(right)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, inc)).

% r-action 162, kind el_x, from traces/03_novice.jsonl frame 958
flight:(r_action(162, el_x, A, move_stick(fardown)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 313, kind al_x, from traces/03_novice.jsonl frame 968
flight:(r_action(313, al_x, A, move_stick(nil)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 163, kind el_x, from traces/03_novice.jsonl frame 976
flight:(r_action(163, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, far_up), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 314, kind al_x, from traces/03_novice.jsonl frame 983
flight:(r_action(314, al_x, A, move_stick(left)):-bank_error(A, far_right), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, std)).

% r-action 315, kind al_x, from traces/03_novice.jsonl frame 995
flight:(r_action(315, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, inc)).

% r-action 316, kind al_x, from traces/03_novice.jsonl frame 998
flight:(r_action(316, al_x, A, move_stick(left)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, inc)).

% r-action 317, kind al_x, from traces/03_novice.jsonl frame 1005
flight:(r_action(317, al_x, A, move_stick(nil)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, left), plane_rol_trend(A, std)).

% r-action 164, kind el_x, from traces/03_novice.jsonl frame 1046
flight:(r_action(164, el_x, A, move_stick(fardown)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 165, kind el_x, from traces/03_novice.jsonl frame 1127
flight:(r_action(165, el_x, A, move_stick(fardown)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 166, kind el_x, from traces/03_novice.jsonl frame 1260
flight:(r_action(166, el_x, A, move_stick(fardown)):-distance_goal(A, near), elevation_error(A, down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 167, kind el_x, from traces/03_novice.jsonl frame 1261
flight:(r_action(167, el_x, A, move_stick(down)):-distance_goal(A, near), elevation_error(A, down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 168, kind el_x, from traces/03_novice.jsonl frame 1263
flight:(r_action(168, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, down), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 318, kind al_x, from traces/03_novice.jsonl frame 1266
flight:(r_action(318, al_x, A, move_stick(right)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 319, kind al_x, from traces/03_novice.jsonl frame 1271
flight:(r_action(319, al_x, A, move_stick(farleft)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 169, kind el_x, from traces/03_novice.jsonl frame 1271
flight:(r_action(169, el_x, A, move_stick(down)):-distance_goal(A, near), elevation_error(A, down), elevation_trend(A, std), plane_bank(A, level)).

% r-action 170, kind el_x, from traces/03_novice.jsonl frame 1273
flight:(r_action(170, el_x, A, move_stick(up)):-distance_goal(A, near), elevation_error(A, down), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 320, kind al_x, from traces/03_novice.jsonl frame 1282
flight:(r_action(320, al_x, A, move_stick(right)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, left), plane_rol_trend(A, inc)).

% r-action 321, kind al_x, from traces/03_novice.jsonl frame 1283
flight:(r_action(321, al_x, A, move_stick(nil)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, left), plane_rol_trend(A, inc)).

% r-action 171, kind el_x, from traces/03_novice.jsonl frame 1283
flight:(r_action(171, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, far_down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 322, kind al_x, from traces/03_novice.jsonl frame 1284
flight:(r_action(322, al_x, A, move_stick(nil)):-bank_error(A, far_right), distance_goal(A, close), orientation_goal(A, left), plane_rol_trend(A, inc)).

% r-action 172, kind el_x, from traces/03_novice.jsonl frame 1284
flight:(r_action(172, el_x, A, move_stick(farup)):-distance_goal(A, close), elevation_error(A, far_down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 323, kind al_x, from traces/03_novice.jsonl frame 1285
flight:(r_action(323, al_x, A, move_stick(left)):-bank_error(A, far_right), distance_goal(A, close), orientation_goal(A, left), plane_rol_trend(A, inc)).

% r-action 173, kind el_x, from traces/03_novice.jsonl frame 1286
flight:(r_action(173, el_x, A, move_stick(fardown)):-distance_goal(A, far), elevation_error(A, far_up), elevation_trend(A, std), plane_bank(A, level)).

% r-action 174, kind el_x, from traces/03_novice.jsonl frame 1288
flight:(r_action(174, el_x, A, move_stick(fardown)):-distance_goal(A, far), elevation_error(A, far_up), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 175, kind el_x, from traces/03_novice.jsonl frame 1289
flight:(r_action(175, el_x, A, move_stick(down)):-distance_goal(A, far), elevation_error(A, far_up), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 176, kind el_x, from traces/03_novice.jsonl frame 1290
flight:(r_action(176, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, far_up), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 177, kind el_x, from traces/03_novice.jsonl frame 1297
flight:(r_action(177, el_x, A, move_stick(down)):-distance_goal(A, far), elevation_error(A, far_up), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 178, kind el_x, from traces/03_novice.jsonl frame 1298
flight:(r_action(178, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, far_up), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 179, kind el_x, from traces/03_novice.jsonl frame 1305
flight:(r_action(179, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, far_up), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 180, kind el_x, from traces/03_novice.jsonl frame 1375
flight:(r_action(180, el_x, A, move_stick(down)):-distance_goal(A, far), elevation_error(A, down), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 324, kind al_x, from traces/03_novice.jsonl frame 1651
flight:(r_action(324, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, close), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 325, kind al_x, from traces/03_novice.jsonl frame 1653
flight:(r_action(325, al_x, A, move_stick(nil)):-bank_error(A, right), distance_goal(A, close), orientation_goal(A, left), plane_rol_trend(A, std)).

% r-action 326, kind al_x, from traces/03_novice.jsonl frame 1654
flight:(r_action(326, al_x, A, move_stick(right)):-bank_error(A, far_right), distance_goal(A, close), orientation_goal(A, far_left), plane_rol_trend(A, std)).

% r-action 327, kind al_x, from traces/03_novice.jsonl frame 1656
flight:(r_action(327, al_x, A, move_stick(farleft)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 181, kind el_x, from traces/03_novice.jsonl frame 1658
flight:(r_action(181, el_x, A, move_stick(fardown)):-distance_goal(A, far), elevation_error(A, far_down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 182, kind el_x, from traces/03_novice.jsonl frame 1663
flight:(r_action(182, el_x, A, move_stick(up)):-distance_goal(A, far), elevation_error(A, far_down), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 183, kind el_x, from traces/03_novice.jsonl frame 1664
flight:(r_action(183, el_x, A, move_stick(farup)):-distance_goal(A, far), elevation_error(A, far_down), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 328, kind al_x, from traces/03_novice.jsonl frame 1683
flight:(r_action(328, al_x, A, move_stick(right)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, dec)).

% r-action 329, kind al_x, from traces/03_novice.jsonl frame 1700
flight:(r_action(329, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 330, kind al_x, from traces/03_novice.jsonl frame 1701
flight:(r_action(330, al_x, A, move_stick(nil)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 331, kind al_x, from traces/03_novice.jsonl frame 1709
flight:(r_action(331, al_x, A, move_stick(nil)):-bank_error(A, right), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, dec)).

% r-action 332, kind al_x, from traces/03_novice.jsonl frame 1714
flight:(r_action(332, al_x, A, move_stick(right)):-bank_error(A, level), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, dec)).

% r-action 333, kind al_x, from traces/03_novice.jsonl frame 1716
flight:(r_action(333, al_x, A, move_stick(left)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 334, kind al_x, from traces/03_novice.jsonl frame 2039
flight:(r_action(334, al_x, A, move_stick(right)):-bank_error(A, far_left), distance_goal(A, far), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 335, kind al_x, from traces/03_novice.jsonl frame 2198
flight:(r_action(335, al_x, A, move_stick(left)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 336, kind al_x, from traces/03_novice.jsonl frame 2356
flight:(r_action(336, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, inc)).

% r-action 337, kind al_x, from traces/03_novice.jsonl frame 2368
flight:(r_action(337, al_x, A, move_stick(left)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, right), plane_rol_trend(A, std)).

% r-action 184, kind el_x, from traces/03_novice.jsonl frame 2371
flight:(r_action(184, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, down), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 185, kind el_x, from traces/03_novice.jsonl frame 2378
flight:(r_action(185, el_x, A, move_stick(down)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 186, kind el_x, from traces/03_novice.jsonl frame 2383
flight:(r_action(186, el_x, A, move_stick(nil)):-distance_goal(A, far), elevation_error(A, far_up), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 187, kind el_x, from traces/03_novice.jsonl frame 2384
flight:(r_action(187, el_x, A, move_stick(fardown)):-distance_goal(A, far), elevation_error(A, up), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 338, kind al_x, from traces/03_novice.jsonl frame 2412
flight:(r_action(338, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, inc)).

% r-action 339, kind al_x, from traces/03_novice.jsonl frame 2433
flight:(r_action(339, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, std)).

% r-action 340, kind al_x, from traces/03_novice.jsonl frame 2453
flight:(r_action(340, al_x, A, move_stick(left)):-bank_error(A, left), distance_goal(A, far), orientation_goal(A, far_left), plane_rol_trend(A, std)).

% r-action 341, kind al_x, from traces/03_novice.jsonl frame 2825
flight:(r_action(341, al_x, A, move_stick(nil)):-bank_error(A, left), distance_goal(A, close), orientation_goal(A, in_front), plane_rol_trend(A, std)).

% r-action 188, kind el_x, from traces/04_pid.jsonl frame 282
flight:(r_action(188, el_x, A, move_stick(farup)):-distance_goal(A, close), elevation_error(A, in_front), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 342, kind al_x, from traces/04_pid.jsonl frame 1246
flight:(r_action(342, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, left), plane_rol_trend(A, std)).

% r-action 343, kind al_x, from traces/04_pid.jsonl frame 1251
flight:(r_action(343, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, left), plane_rol_trend(A, dec)).

% r-action 189, kind el_x, from traces/04_pid.jsonl frame 1254
flight:(r_action(189, el_x, A, move_stick(up)):-distance_goal(A, close), elevation_error(A, up), elevation_trend(A, inc), plane_bank(A, banked)).

% r-action 190, kind el_x, from traces/04_pid.jsonl frame 1597
flight:(r_action(190, el_x, A, move_stick(farup)):-distance_goal(A, close), elevation_error(A, in_front), elevation_trend(A, std), plane_bank(A, level)).

% r-action 191, kind el_x, from traces/04_pid.jsonl frame 1960
flight:(r_action(191, el_x, A, move_stick(down)):-distance_goal(A, close), elevation_error(A, in_front), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 192, kind el_x, from exploration episode 0 step 252
flight:(r_action(192, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, far_up), elevation_trend(A, inc), plane_bank(A, level)).

% r-action 193, kind el_x, from exploration episode 0 step 261
flight:(r_action(193, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, far_up), elevation_trend(A, inc), plane_bank(A, banked)).

% r-action 344, kind al_x, from exploration episode 0 step 275
flight:(r_action(344, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 345, kind al_x, from exploration episode 0 step 560
flight:(r_action(345, al_x, A, move_stick(farleft)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, far_right), plane_rol_trend(A, inc)).

% r-action 346, kind al_x, from exploration episode 0 step 562
flight:(r_action(346, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 347, kind al_x, from exploration episode 1 step 1245
flight:(r_action(347, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 348, kind al_x, from exploration episode 1 step 1258
flight:(r_action(348, al_x, A, move_stick(left)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, far_right), plane_rol_trend(A, dec)).

% r-action 194, kind el_x, from exploration episode 1 step 1259
flight:(r_action(194, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, far_up), elevation_trend(A, dec), plane_bank(A, banked)).

% r-action 349, kind al_x, from exploration episode 1 step 1261
flight:(r_action(349, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, far_right), plane_rol_trend(A, dec)).

% r-action 195, kind el_x, from exploration episode 3 step 259
flight:(r_action(195, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, far_up), elevation_trend(A, std), plane_bank(A, level)).

% r-action 350, kind al_x, from exploration episode 4 step 277
flight:(r_action(350, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, far_right), plane_rol_trend(A, dec)).

% r-action 196, kind el_x, from exploration episode 5 step 254
flight:(r_action(196, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, far_up), elevation_trend(A, dec), plane_bank(A, level)).

% r-action 351, kind al_x, from exploration episode 6 step 1226
flight:(r_action(351, al_x, A, move_stick(nil)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, left), plane_rol_trend(A, dec)).

% r-action 352, kind al_x, from exploration episode 6 step 1241
flight:(r_action(352, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, near), orientation_goal(A, left), plane_rol_trend(A, std)).

% r-action 353, kind al_x, from exploration episode 6 step 1242
flight:(r_action(353, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, near), orientation_goal(A, left), plane_rol_trend(A, dec)).

% r-action 354, kind al_x, from exploration episode 6 step 1243
flight:(r_action(354, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, near), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 197, kind el_x, from exploration episode 9 step 256
flight:(r_action(197, el_x, A, move_stick(farup)):-distance_goal(A, near), elevation_error(A, far_up), elevation_trend(A, std), plane_bank(A, banked)).

% r-action 355, kind al_x, from exploration episode 12 step 1233
flight:(r_action(355, al_x, A, move_stick(farright)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, left), plane_rol_trend(A, std)).

% r-action 356, kind al_x, from exploration episode 12 step 1234
flight:(r_action(356, al_x, A, move_stick(right)):-bank_error(A, left), distance_goal(A, near), orientation_goal(A, left), plane_rol_trend(A, inc)).

% r-action 357, kind al_x, from exploration episode 12 step 1236
flight:(r_action(357, al_x, A, move_stick(left)):-bank_error(A, level), distance_goal(A, near), orientation_goal(A, left), plane_rol_trend(A, inc)).

% r-action 358, kind al_x, from exploration episode 16 step 1264
flight:(r_action(358, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, near), orientation_goal(A, left), plane_rol_trend(A, inc)).

% r-action 359, kind al_x, from exploration episode 36 step 1223
flight:(r_action(359, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, near), orientation_goal(A, in_front), plane_rol_trend(A, dec)).

% r-action 360, kind al_x, from exploration episode 45 step 272
flight:(r_action(360, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, near), orientation_goal(A, far_right), plane_rol_trend(A, std)).

% r-action 361, kind al_x, from exploration episode 45 step 273
flight:(r_action(361, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, near), orientation_goal(A, far_right), plane_rol_trend(A, dec)).

% r-action 362, kind al_x, from exploration episode 50 step 1238
flight:(r_action(362, al_x, A, move_stick(nil)):-bank_error(A, right), distance_goal(A, near), orientation_goal(A, far_left), plane_rol_trend(A, dec)).

% r-action 363, kind al_x, from exploration episode 70 step 1203
flight:(r_action(363, al_x, A, move_stick(farleft)):-bank_error(A, far_right), distance_goal(A, near), orientation_goal(A, far_left), plane_rol_trend(A, inc)).
