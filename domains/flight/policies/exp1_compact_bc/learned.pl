%  r-actions induced by pyrelrl for domain module flight.
%  Consult after the domain's rules.pl; each clause is an ordinary r-action.
:- multifile flight:r_action/4, flight:r_action/5.
:- dynamic flight:r_action/4, flight:r_action/5.

% r-action 1, kind al_c, from traces/00_discrete.jsonl frame 0
flight:(r_action(1, al_c, A, move_stick(nil)):-bank_error(A, level), plane_rol_trend(A, std)).

% r-action 1, kind el_c, from traces/00_discrete.jsonl frame 0
flight:(r_action(1, el_c, A, move_stick(up)):-bank_level(A, level), elevation_trend(A, std), path_error(A, up)).

% r-action 2, kind el_c, from traces/00_discrete.jsonl frame 1
flight:(r_action(2, el_c, A, move_stick(nil)):-bank_level(A, level), elevation_trend(A, dec), path_error(A, up)).

% r-action 3, kind el_c, from traces/00_discrete.jsonl frame 3
flight:(r_action(3, el_c, A, move_stick(farup)):-bank_level(A, level), elevation_trend(A, inc), path_error(A, up)).

% r-action 2, kind al_c, from traces/00_discrete.jsonl frame 5
flight:(r_action(2, al_c, A, move_stick(right)):-bank_error(A, level), plane_rol_trend(A, std)).

% r-action 4, kind el_c, from traces/00_discrete.jsonl frame 21
flight:(r_action(4, el_c, A, move_stick(down)):-bank_level(A, level), elevation_trend(A, dec), path_error(A, in_front)).

% r-action 5, kind el_c, from traces/00_discrete.jsonl frame 30
flight:(r_action(5, el_c, A, move_stick(nil)):-bank_level(A, level), elevation_trend(A, std), path_error(A, in_front)).

% r-action 6, kind el_c, from traces/00_discrete.jsonl frame 44
flight:(r_action(6, el_c, A, move_stick(fardown)):-bank_level(A, level), elevation_trend(A, dec), path_error(A, down)).

% r-action 7, kind el_c, from traces/00_discrete.jsonl frame 45
flight:(r_action(7, el_c, A, move_stick(up)):-bank_level(A, level), elevation_trend(A, inc), path_error(A, in_front)).

% r-action 8, kind el_c, from traces/00_discrete.jsonl frame 130
flight:(r_action(8, el_c, A, move_stick(down)):-bank_level(A, level), elevation_trend(A, std), path_error(A, down)).

% r-action 3, kind al_c, from traces/00_discrete.jsonl frame 269
flight:(r_action(3, al_c, A, move_stick(left)):-bank_error(A, right), plane_rol_trend(A, std)).

% r-action 4, kind al_c, from traces/00_discrete.jsonl frame 272
flight:(r_action(4, al_c, A, move_stick(nil)):-bank_error(A, right), plane_rol_trend(A, dec)).

% r-action 5, kind al_c, from traces/00_discrete.jsonl frame 273
flight:(r_action(5, al_c, A, move_stick(nil)):-bank_error(A, level), plane_rol_trend(A, dec)).

% r-action 9, kind el_c, from traces/00_discrete.jsonl frame 287
flight:(r_action(9, el_c, A, move_stick(farup)):-bank_level(A, level), elevation_trend(A, inc), path_error(A, far_up)).

% r-action 6, kind al_c, from traces/00_discrete.jsonl frame 288
flight:(r_action(6, al_c, A, move_stick(farright)):-bank_error(A, far_left), plane_rol_trend(A, std)).

% r-action 10, kind el_c, from traces/00_discrete.jsonl frame 288
flight:(r_action(10, el_c, A, move_stick(farup)):-bank_level(A, level), elevation_trend(A, std), path_error(A, far_up)).

% r-action 7, kind al_c, from traces/00_discrete.jsonl frame 290
flight:(r_action(7, al_c, A, move_stick(farright)):-bank_error(A, far_left), plane_rol_trend(A, inc)).

% r-action 11, kind el_c, from traces/00_discrete.jsonl frame 290
flight:(r_action(11, el_c, A, move_stick(up)):-bank_level(A, level), elevation_trend(A, dec), path_error(A, far_up)).

% r-action 12, kind el_c, from traces/00_discrete.jsonl frame 295
flight:(r_action(12, el_c, A, move_stick(farup)):-bank_level(A, banked), elevation_trend(A, dec), path_error(A, far_up)).

% r-action 8, kind al_c, from traces/00_discrete.jsonl frame 296
flight:(r_action(8, al_c, A, move_stick(right)):-bank_error(A, far_left), plane_rol_trend(A, inc)).

% r-action 13, kind el_c, from traces/00_discrete.jsonl frame 296
flight:(r_action(13, el_c, A, move_stick(farup)):-bank_level(A, banked), elevation_trend(A, inc), path_error(A, far_up)).

% r-action 9, kind al_c, from traces/00_discrete.jsonl frame 297
flight:(r_action(9, al_c, A, move_stick(nil)):-bank_error(A, left), plane_rol_trend(A, inc)).

% r-action 14, kind el_c, from traces/00_discrete.jsonl frame 297
flight:(r_action(14, el_c, A, move_stick(farup)):-bank_level(A, banked), elevation_trend(A, std), path_error(A, far_up)).

% r-action 10, kind al_c, from traces/00_discrete.jsonl frame 301
flight:(r_action(10, al_c, A, move_stick(nil)):-bank_error(A, level), plane_rol_trend(A, inc)).

% r-action 15, kind el_c, from traces/00_discrete.jsonl frame 304
flight:(r_action(15, el_c, A, move_stick(farup)):-bank_level(A, steep), elevation_trend(A, dec), path_error(A, far_up)).

% r-action 11, kind al_c, from traces/00_discrete.jsonl frame 309
flight:(r_action(11, al_c, A, move_stick(right)):-bank_error(A, left), plane_rol_trend(A, std)).

% r-action 16, kind el_c, from traces/00_discrete.jsonl frame 317
flight:(r_action(16, el_c, A, move_stick(farup)):-bank_level(A, banked), elevation_trend(A, std), path_error(A, up)).

% r-action 17, kind el_c, from traces/00_discrete.jsonl frame 318
flight:(r_action(17, el_c, A, move_stick(up)):-bank_level(A, banked), elevation_trend(A, dec), path_error(A, up)).

% r-action 18, kind el_c, from traces/00_discrete.jsonl frame 322
flight:(r_action(18, el_c, A, move_stick(farup)):-bank_level(A, banked), elevation_trend(A, inc), path_error(A, up)).

% r-action 19, kind el_c, from traces/00_discrete.jsonl frame 394
flight:(r_action(19, el_c, A, move_stick(nil)):-bank_level(A, banked), elevation_trend(A, dec), path_error(A, in_front)).

% r-action 20, kind el_c, from traces/00_discrete.jsonl frame 405
flight:(r_action(20, el_c, A, move_stick(up)):-bank_level(A, banked), elevation_trend(A, std), path_error(A, in_front)).

% r-action 21, kind el_c, from traces/00_discrete.jsonl frame 415
flight:(r_action(21, el_c, A, move_stick(farup)):-bank_level(A, banked), elevation_trend(A, inc), path_error(A, in_front)).

% r-action 12, kind al_c, from traces/00_discrete.jsonl frame 585
flight:(r_action(12, al_c, A, move_stick(farleft)):-bank_error(A, right), plane_rol_trend(A, std)).

% r-action 13, kind al_c, from traces/00_discrete.jsonl frame 587
flight:(r_action(13, al_c, A, move_stick(left)):-bank_error(A, right), plane_rol_trend(A, dec)).

% r-action 14, kind al_c, from traces/00_discrete.jsonl frame 606
flight:(r_action(14, al_c, A, move_stick(farright)):-bank_error(A, left), plane_rol_trend(A, std)).

% r-action 22, kind el_c, from traces/00_discrete.jsonl frame 606
flight:(r_action(22, el_c, A, move_stick(fardown)):-bank_level(A, level), elevation_trend(A, std), path_error(A, far_down)).

% r-action 15, kind al_c, from traces/00_discrete.jsonl frame 608
flight:(r_action(15, al_c, A, move_stick(right)):-bank_error(A, left), plane_rol_trend(A, inc)).

% r-action 23, kind el_c, from traces/00_discrete.jsonl frame 608
flight:(r_action(23, el_c, A, move_stick(down)):-bank_level(A, level), elevation_trend(A, inc), path_error(A, far_down)).

% r-action 24, kind el_c, from traces/00_discrete.jsonl frame 609
flight:(r_action(24, el_c, A, move_stick(fardown)):-bank_level(A, level), elevation_trend(A, dec), path_error(A, far_down)).

% r-action 25, kind el_c, from traces/00_discrete.jsonl frame 614
flight:(r_action(25, el_c, A, move_stick(nil)):-bank_level(A, level), elevation_trend(A, inc), path_error(A, down)).

% r-action 16, kind al_c, from traces/00_discrete.jsonl frame 627
flight:(r_action(16, al_c, A, move_stick(nil)):-bank_error(A, left), plane_rol_trend(A, std)).

% r-action 17, kind al_c, from traces/00_discrete.jsonl frame 940
flight:(r_action(17, al_c, A, move_stick(farleft)):-bank_error(A, far_right), plane_rol_trend(A, std)).

% r-action 18, kind al_c, from traces/00_discrete.jsonl frame 942
flight:(r_action(18, al_c, A, move_stick(farleft)):-bank_error(A, far_right), plane_rol_trend(A, dec)).

% r-action 26, kind el_c, from traces/00_discrete.jsonl frame 945
flight:(r_action(26, el_c, A, move_stick(nil)):-bank_level(A, banked), elevation_trend(A, inc), path_error(A, far_down)).

% r-action 19, kind al_c, from traces/00_discrete.jsonl frame 946
flight:(r_action(19, al_c, A, move_stick(left)):-bank_error(A, far_right), plane_rol_trend(A, dec)).

% r-action 27, kind el_c, from traces/00_discrete.jsonl frame 948
flight:(r_action(27, el_c, A, move_stick(up)):-bank_level(A, banked), elevation_trend(A, inc), path_error(A, down)).

% r-action 28, kind el_c, from traces/00_discrete.jsonl frame 950
flight:(r_action(28, el_c, A, move_stick(farup)):-bank_level(A, steep), elevation_trend(A, inc), path_error(A, down)).

% r-action 20, kind al_c, from traces/00_discrete.jsonl frame 952
flight:(r_action(20, al_c, A, move_stick(right)):-bank_error(A, level), plane_rol_trend(A, dec)).

% r-action 29, kind el_c, from traces/00_discrete.jsonl frame 954
flight:(r_action(29, el_c, A, move_stick(nil)):-bank_level(A, steep), elevation_trend(A, dec), path_error(A, down)).

% r-action 30, kind el_c, from traces/00_discrete.jsonl frame 956
flight:(r_action(30, el_c, A, move_stick(up)):-bank_level(A, steep), elevation_trend(A, std), path_error(A, down)).

% r-action 21, kind al_c, from traces/00_discrete.jsonl frame 963
flight:(r_action(21, al_c, A, move_stick(left)):-bank_error(A, level), plane_rol_trend(A, std)).

% r-action 31, kind el_c, from traces/00_discrete.jsonl frame 987
flight:(r_action(31, el_c, A, move_stick(farup)):-bank_level(A, steep), elevation_trend(A, std), path_error(A, in_front)).

% r-action 32, kind el_c, from traces/00_discrete.jsonl frame 988
flight:(r_action(32, el_c, A, move_stick(farup)):-bank_level(A, steep), elevation_trend(A, inc), path_error(A, in_front)).

% r-action 33, kind el_c, from traces/00_discrete.jsonl frame 991
flight:(r_action(33, el_c, A, move_stick(up)):-bank_level(A, steep), elevation_trend(A, dec), path_error(A, in_front)).

% r-action 34, kind el_c, from traces/00_discrete.jsonl frame 1031
flight:(r_action(34, el_c, A, move_stick(down)):-bank_level(A, banked), elevation_trend(A, dec), path_error(A, down)).

% r-action 35, kind el_c, from traces/00_discrete.jsonl frame 1032
flight:(r_action(35, el_c, A, move_stick(nil)):-bank_level(A, banked), elevation_trend(A, std), path_error(A, down)).

% r-action 22, kind al_c, from traces/00_discrete.jsonl frame 1275
flight:(r_action(22, al_c, A, move_stick(nil)):-bank_error(A, far_right), plane_rol_trend(A, dec)).

% r-action 36, kind el_c, from traces/00_discrete.jsonl frame 1280
flight:(r_action(36, el_c, A, move_stick(farup)):-bank_level(A, steep), elevation_trend(A, std), path_error(A, far_up)).

% r-action 37, kind el_c, from traces/00_discrete.jsonl frame 1288
flight:(r_action(37, el_c, A, move_stick(farup)):-bank_level(A, steep), elevation_trend(A, dec), path_error(A, up)).

% r-action 38, kind el_c, from traces/00_discrete.jsonl frame 1291
flight:(r_action(38, el_c, A, move_stick(farup)):-bank_level(A, steep), elevation_trend(A, std), path_error(A, up)).

% r-action 39, kind el_c, from traces/00_discrete.jsonl frame 1294
flight:(r_action(39, el_c, A, move_stick(farup)):-bank_level(A, steep), elevation_trend(A, inc), path_error(A, up)).

% r-action 40, kind el_c, from traces/00_discrete.jsonl frame 1636
flight:(r_action(40, el_c, A, move_stick(down)):-bank_level(A, banked), elevation_trend(A, std), path_error(A, far_down)).

% r-action 41, kind el_c, from traces/00_discrete.jsonl frame 1639
flight:(r_action(41, el_c, A, move_stick(up)):-bank_level(A, steep), elevation_trend(A, inc), path_error(A, far_down)).

% r-action 42, kind el_c, from traces/00_discrete.jsonl frame 1642
flight:(r_action(42, el_c, A, move_stick(nil)):-bank_level(A, steep), elevation_trend(A, std), path_error(A, far_down)).

% r-action 43, kind el_c, from traces/00_discrete.jsonl frame 2503
flight:(r_action(43, el_c, A, move_stick(farup)):-bank_level(A, steep), elevation_trend(A, inc), path_error(A, far_up)).

% r-action 23, kind al_c, from traces/01_discrete.jsonl frame 270
flight:(r_action(23, al_c, A, move_stick(nil)):-bank_error(A, right), plane_rol_trend(A, std)).

% r-action 24, kind al_c, from traces/01_discrete.jsonl frame 946
flight:(r_action(24, al_c, A, move_stick(right)):-bank_error(A, right), plane_rol_trend(A, dec)).

% r-action 25, kind al_c, from traces/01_discrete.jsonl frame 1637
flight:(r_action(25, al_c, A, move_stick(left)):-bank_error(A, level), plane_rol_trend(A, inc)).

% r-action 44, kind el_c, from traces/02_discrete.jsonl frame 1642
flight:(r_action(44, el_c, A, move_stick(fardown)):-bank_level(A, banked), elevation_trend(A, dec), path_error(A, far_down)).

% r-action 45, kind el_c, from traces/03_discrete.jsonl frame 1649
flight:(r_action(45, el_c, A, move_stick(down)):-bank_level(A, steep), elevation_trend(A, dec), path_error(A, far_down)).

% r-action 26, kind al_c, from exploration episode 0 step 27
flight:(r_action(26, al_c, A, move_stick(right)):-bank_error(A, left), plane_rol_trend(A, dec)).

% r-action 27, kind al_c, from exploration episode 0 step 327
flight:(r_action(27, al_c, A, move_stick(left)):-bank_error(A, right), plane_rol_trend(A, inc)).

% r-action 28, kind al_c, from exploration episode 2 step 2335
flight:(r_action(28, al_c, A, move_stick(farleft)):-bank_error(A, far_right), plane_rol_trend(A, inc)).

% r-action 29, kind al_c, from exploration episode 7 step 1627
flight:(r_action(29, al_c, A, move_stick(farright)):-bank_error(A, far_left), plane_rol_trend(A, dec)).
