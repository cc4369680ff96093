%  Policy learned by pyrelrl for domain module flight.
%  q(RState, Id, Q) and best_r_action(RState, Id); consult after rules.pl and
%  learned.pl, then ask relrl:best_action(Domain, Kind, State, Id, Moves).
:- dynamic flight:q/3, flight:best_r_action/2.
:- multifile flight:q/3, flight:best_r_action/2.

flight:q([bank_error(far_left), plane_rol_trend(inc)], 6, -12.158273381294965).
flight:q([bank_error(far_left), plane_rol_trend(inc)], 7, -27.841726618705035).
flight:q([bank_error(far_left), plane_rol_trend(std)], 5, -10.0).
flight:q([bank_error(far_right), plane_rol_trend(dec)], 16, -14.8).
flight:q([bank_error(far_right), plane_rol_trend(dec)], 17, -25.733333333333334).
flight:q([bank_error(far_right), plane_rol_trend(dec)], 24, -29.466666666666665).
flight:q([bank_error(far_right), plane_rol_trend(std)], 15, -10.0).
flight:q([bank_error(left), plane_rol_trend(inc)], 8, -25.714285714285715).
flight:q([bank_error(left), plane_rol_trend(inc)], 9, -14.285714285714286).
flight:q([bank_error(left), plane_rol_trend(std)], 11, -20.921985815602838).
flight:q([bank_error(left), plane_rol_trend(std)], 13, -19.078014184397162).
flight:q([bank_error(level), plane_rol_trend(dec)], 18, -14.313725490196079).
flight:q([bank_error(level), plane_rol_trend(dec)], 19, -25.686274509803923).
flight:q([bank_error(level), plane_rol_trend(inc)], 10, -11.93548387096774).
flight:q([bank_error(level), plane_rol_trend(inc)], 12, -28.064516129032256).
flight:q([bank_error(level), plane_rol_trend(std)], 1, -13.668515392653322).
flight:q([bank_error(level), plane_rol_trend(std)], 2, -26.395788119926053).
flight:q([bank_error(level), plane_rol_trend(std)], 20, -29.935696487420625).
flight:q([bank_error(right), plane_rol_trend(dec)], 14, -12.954545454545453).
flight:q([bank_error(right), plane_rol_trend(dec)], 21, -27.272727272727273).
flight:q([bank_error(right), plane_rol_trend(dec)], 23, -29.772727272727273).
flight:q([bank_error(right), plane_rol_trend(std)], 3, -20.41095890410959).
flight:q([bank_error(right), plane_rol_trend(std)], 4, -20.228310502283104).
flight:q([bank_error(right), plane_rol_trend(std)], 22, -29.360730593607308).
flight:best_r_action([bank_error(far_left), plane_rol_trend(inc)], 6).
flight:best_r_action([bank_error(far_left), plane_rol_trend(std)], 5).
flight:best_r_action([bank_error(far_right), plane_rol_trend(dec)], 16).
flight:best_r_action([bank_error(far_right), plane_rol_trend(std)], 15).
flight:best_r_action([bank_error(left), plane_rol_trend(inc)], 9).
flight:best_r_action([bank_error(left), plane_rol_trend(std)], 13).
flight:best_r_action([bank_error(level), plane_rol_trend(dec)], 18).
flight:best_r_action([bank_error(level), plane_rol_trend(inc)], 10).
flight:best_r_action([bank_error(level), plane_rol_trend(std)], 1).
flight:best_r_action([bank_error(right), plane_rol_trend(dec)], 14).
flight:best_r_action([bank_error(right), plane_rol_trend(std)], 4).
flight:q([bank_level(banked), elevation_trend(dec), path_error(down)], 35, -10.0).
flight:q([bank_level(banked), elevation_trend(dec), path_error(far_up)], 36, -10.0).
flight:q([bank_level(banked), elevation_trend(dec), path_error(in_front)], 10, -10.0).
flight:q([bank_level(banked), elevation_trend(dec), path_error(up)], 20, -10.0).
flight:q([bank_level(banked), elevation_trend(inc), path_error(down)], 27, -10.0).
flight:q([bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, -10.0).
flight:q([bank_level(banked), elevation_trend(inc), path_error(far_up)], 42, -10.0).
flight:q([bank_level(banked), elevation_trend(inc), path_error(in_front)], 12, -10.0).
flight:q([bank_level(banked), elevation_trend(inc), path_error(up)], 13, -10.0).
flight:q([bank_level(banked), elevation_trend(std), path_error(down)], 28, -10.0).
flight:q([bank_level(banked), elevation_trend(std), path_error(far_down)], 30, -10.0).
flight:q([bank_level(banked), elevation_trend(std), path_error(far_up)], 41, -10.0).
flight:q([bank_level(banked), elevation_trend(std), path_error(in_front)], 11, -10.0).
flight:q([bank_level(banked), elevation_trend(std), path_error(up)], 19, -10.0).
flight:q([bank_level(level), elevation_trend(dec), path_error(down)], 7, -10.0).
flight:q([bank_level(level), elevation_trend(dec), path_error(far_down)], 29, -10.0).
flight:q([bank_level(level), elevation_trend(dec), path_error(far_up)], 23, -10.0).
flight:q([bank_level(level), elevation_trend(dec), path_error(in_front)], 4, -10.0).
flight:q([bank_level(level), elevation_trend(dec), path_error(up)], 2, -10.0).
flight:q([bank_level(level), elevation_trend(inc), path_error(down)], 9, -10.0).
flight:q([bank_level(level), elevation_trend(inc), path_error(far_down)], 25, -10.0).
flight:q([bank_level(level), elevation_trend(inc), path_error(far_up)], 21, -10.0).
flight:q([bank_level(level), elevation_trend(inc), path_error(in_front)], 5, -10.0).
flight:q([bank_level(level), elevation_trend(inc), path_error(up)], 3, -10.0).
flight:q([bank_level(level), elevation_trend(std), path_error(down)], 8, -10.0).
flight:q([bank_level(level), elevation_trend(std), path_error(far_down)], 24, -10.0).
flight:q([bank_level(level), elevation_trend(std), path_error(far_up)], 22, -10.0).
flight:q([bank_level(level), elevation_trend(std), path_error(in_front)], 6, -10.0).
flight:q([bank_level(level), elevation_trend(std), path_error(up)], 1, -10.0).
flight:q([bank_level(steep), elevation_trend(dec), path_error(down)], 33, -10.0).
flight:q([bank_level(steep), elevation_trend(dec), path_error(far_up)], 37, -10.0).
flight:q([bank_level(steep), elevation_trend(dec), path_error(in_front)], 17, -10.0).
flight:q([bank_level(steep), elevation_trend(dec), path_error(up)], 16, -10.0).
flight:q([bank_level(steep), elevation_trend(inc), path_error(down)], 31, -10.0).
flight:q([bank_level(steep), elevation_trend(inc), path_error(far_down)], 39, -10.0).
flight:q([bank_level(steep), elevation_trend(inc), path_error(far_up)], 40, -10.0).
flight:q([bank_level(steep), elevation_trend(inc), path_error(in_front)], 34, -10.0).
flight:q([bank_level(steep), elevation_trend(inc), path_error(up)], 15, -10.0).
flight:q([bank_level(steep), elevation_trend(std), path_error(down)], 32, -10.0).
flight:q([bank_level(steep), elevation_trend(std), path_error(far_up)], 38, -10.0).
flight:q([bank_level(steep), elevation_trend(std), path_error(in_front)], 18, -10.0).
flight:q([bank_level(steep), elevation_trend(std), path_error(up)], 14, -10.0).
flight:best_r_action([bank_level(banked), elevation_trend(dec), path_error(down)], 35).
flight:best_r_action([bank_level(banked), elevation_trend(dec), path_error(far_up)], 36).
flight:best_r_action([bank_level(banked), elevation_trend(dec), path_error(in_front)], 10).
flight:best_r_action([bank_level(banked), elevation_trend(dec), path_error(up)], 20).
flight:best_r_action([bank_level(banked), elevation_trend(inc), path_error(down)], 27).
flight:best_r_action([bank_level(banked), elevation_trend(inc), path_error(far_down)], 26).
flight:best_r_action([bank_level(banked), elevation_trend(inc), path_error(far_up)], 42).
flight:best_r_action([bank_level(banked), elevation_trend(inc), path_error(in_front)], 12).
flight:best_r_action([bank_level(banked), elevation_trend(inc), path_error(up)], 13).
flight:best_r_action([bank_level(banked), elevation_trend(std), path_error(down)], 28).
flight:best_r_action([bank_level(banked), elevation_trend(std), path_error(far_down)], 30).
flight:best_r_action([bank_level(banked), elevation_trend(std), path_error(far_up)], 41).
flight:best_r_action([bank_level(banked), elevation_trend(std), path_error(in_front)], 11).
flight:best_r_action([bank_level(banked), elevation_trend(std), path_error(up)], 19).
flight:best_r_action([bank_level(level), elevation_trend(dec), path_error(down)], 7).
flight:best_r_action([bank_level(level), elevation_trend(dec), path_error(far_down)], 29).
flight:best_r_action([bank_level(level), elevation_trend(dec), path_error(far_up)], 23).
flight:best_r_action([bank_level(level), elevation_trend(dec), path_error(in_front)], 4).
flight:best_r_action([bank_level(level), elevation_trend(dec), path_error(up)], 2).
flight:best_r_action([bank_level(level), elevation_trend(inc), path_error(down)], 9).
flight:best_r_action([bank_level(level), elevation_trend(inc), path_error(far_down)], 25).
flight:best_r_action([bank_level(level), elevation_trend(inc), path_error(far_up)], 21).
flight:best_r_action([bank_level(level), elevation_trend(inc), path_error(in_front)], 5).
flight:best_r_action([bank_level(level), elevation_trend(inc), path_error(up)], 3).
flight:best_r_action([bank_level(level), elevation_trend(std), path_error(down)], 8).
flight:best_r_action([bank_level(level), elevation_trend(std), path_error(far_down)], 24).
flight:best_r_action([bank_level(level), elevation_trend(std), path_error(far_up)], 22).
flight:best_r_action([bank_level(level), elevation_trend(std), path_error(in_front)], 6).
flight:best_r_action([bank_level(level), elevation_trend(std), path_error(up)], 1).
flight:best_r_action([bank_level(steep), elevation_trend(dec), path_error(down)], 33).
flight:best_r_action([bank_level(steep), elevation_trend(dec), path_error(far_up)], 37).
flight:best_r_action([bank_level(steep), elevation_trend(dec), path_error(in_front)], 17).
flight:best_r_action([bank_level(steep), elevation_trend(dec), path_error(up)], 16).
flight:best_r_action([bank_level(steep), elevation_trend(inc), path_error(down)], 31).
flight:best_r_action([bank_level(steep), elevation_trend(inc), path_error(far_down)], 39).
flight:best_r_action([bank_level(steep), elevation_trend(inc), path_error(far_up)], 40).
flight:best_r_action([bank_level(steep), elevation_trend(inc), path_error(in_front)], 34).
flight:best_r_action([bank_level(steep), elevation_trend(inc), path_error(up)], 15).
flight:best_r_action([bank_level(steep), elevation_trend(std), path_error(down)], 32).
flight:best_r_action([bank_level(steep), elevation_trend(std), path_error(far_up)], 38).
flight:best_r_action([bank_level(steep), elevation_trend(std), path_error(in_front)], 18).
flight:best_r_action([bank_level(steep), elevation_trend(std), path_error(up)], 14).
