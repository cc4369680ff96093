%  Policy learned by pyrelrl for domain module flight: q(RState, Id, Q),
%  q_default(Kind, Q) for pairs never learned, best_r_action(RState, Id).
%  Consult load.pl, then ask relrl:best_action(Module, Kind, State, Id, Moves).
:- dynamic flight:q/3, flight:q_default/2, flight:best_r_action/2.
:- multifile flight:q/3, flight:q_default/2, flight:best_r_action/2.

flight:q_default(al_c, -30.0).
flight:q_default(el_c, -30.0).
flight:q([bank_error(far_left), plane_rol_trend(inc)], 7, -13.125).
flight:q([bank_error(far_left), plane_rol_trend(inc)], 8, -26.875).
flight:q([bank_error(far_left), plane_rol_trend(std)], 6, -10.0).
flight:q([bank_error(far_right), plane_rol_trend(dec)], 18, -14.594594594594595).
flight:q([bank_error(far_right), plane_rol_trend(dec)], 19, -26.486486486486488).
flight:q([bank_error(far_right), plane_rol_trend(dec)], 22, -28.91891891891892).
flight:q([bank_error(far_right), plane_rol_trend(std)], 17, -10.0).
flight:q([bank_error(left), plane_rol_trend(inc)], 9, -15.681818181818182).
flight:q([bank_error(left), plane_rol_trend(inc)], 15, -24.31818181818182).
flight:q([bank_error(left), plane_rol_trend(std)], 11, -17.00854700854701).
flight:q([bank_error(left), plane_rol_trend(std)], 14, -29.715099715099715).
flight:q([bank_error(left), plane_rol_trend(std)], 16, -23.276353276353277).
flight:q([bank_error(level), plane_rol_trend(dec)], 5, -13.589743589743591).
flight:q([bank_error(level), plane_rol_trend(dec)], 20, -26.41025641025641).
flight:q([bank_error(level), plane_rol_trend(inc)], 10, -12.105263157894736).
flight:q([bank_error(level), plane_rol_trend(inc)], 25, -27.894736842105264).
flight:q([bank_error(level), plane_rol_trend(std)], 1, -13.6353599873827).
flight:q([bank_error(level), plane_rol_trend(std)], 2, -26.416686381200222).
flight:q([bank_error(level), plane_rol_trend(std)], 21, -29.947953631417082).
flight:q([bank_error(right), plane_rol_trend(dec)], 4, -13.859649122807017).
flight:q([bank_error(right), plane_rol_trend(dec)], 13, -26.315789473684212).
flight:q([bank_error(right), plane_rol_trend(dec)], 24, -29.82456140350877).
flight:q([bank_error(right), plane_rol_trend(std)], 3, -17.692307692307693).
flight:q([bank_error(right), plane_rol_trend(std)], 12, -23.53846153846154).
flight:q([bank_error(right), plane_rol_trend(std)], 23, -28.76923076923077).
flight:best_r_action([bank_error(far_left), plane_rol_trend(inc)], 7).
flight:best_r_action([bank_error(far_left), plane_rol_trend(std)], 6).
flight:best_r_action([bank_error(far_right), plane_rol_trend(dec)], 18).
flight:best_r_action([bank_error(far_right), plane_rol_trend(std)], 17).
flight:best_r_action([bank_error(left), plane_rol_trend(inc)], 9).
flight:best_r_action([bank_error(left), plane_rol_trend(std)], 11).
flight:best_r_action([bank_error(level), plane_rol_trend(dec)], 5).
flight:best_r_action([bank_error(level), plane_rol_trend(inc)], 10).
flight:best_r_action([bank_error(level), plane_rol_trend(std)], 1).
flight:best_r_action([bank_error(right), plane_rol_trend(dec)], 4).
flight:best_r_action([bank_error(right), plane_rol_trend(std)], 3).
flight:q([bank_level(banked), elevation_trend(dec), path_error(down)], 34, -10.0).
flight:q([bank_level(banked), elevation_trend(dec), path_error(far_down)], 44, -10.0).
flight:q([bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, -10.0).
flight:q([bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, -10.0).
flight:q([bank_level(banked), elevation_trend(dec), path_error(up)], 17, -10.0).
flight:q([bank_level(banked), elevation_trend(inc), path_error(down)], 27, -10.0).
flight:q([bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, -10.0).
flight:q([bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, -10.0).
flight:q([bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, -10.0).
flight:q([bank_level(banked), elevation_trend(inc), path_error(up)], 18, -10.0).
flight:q([bank_level(banked), elevation_trend(std), path_error(down)], 35, -10.0).
flight:q([bank_level(banked), elevation_trend(std), path_error(far_down)], 40, -10.0).
flight:q([bank_level(banked), elevation_trend(std), path_error(far_up)], 14, -10.0).
flight:q([bank_level(banked), elevation_trend(std), path_error(in_front)], 20, -10.0).
flight:q([bank_level(banked), elevation_trend(std), path_error(up)], 16, -10.0).
flight:q([bank_level(level), elevation_trend(dec), path_error(down)], 6, -10.0).
flight:q([bank_level(level), elevation_trend(dec), path_error(far_down)], 24, -10.0).
flight:q([bank_level(level), elevation_trend(dec), path_error(far_up)], 11, -10.0).
flight:q([bank_level(level), elevation_trend(dec), path_error(in_front)], 4, -10.0).
flight:q([bank_level(level), elevation_trend(dec), path_error(up)], 2, -10.0).
flight:q([bank_level(level), elevation_trend(inc), path_error(down)], 25, -10.0).
flight:q([bank_level(level), elevation_trend(inc), path_error(far_down)], 23, -10.0).
flight:q([bank_level(level), elevation_trend(inc), path_error(far_up)], 9, -10.0).
flight:q([bank_level(level), elevation_trend(inc), path_error(in_front)], 7, -10.0).
flight:q([bank_level(level), elevation_trend(inc), path_error(up)], 3, -10.0).
flight:q([bank_level(level), elevation_trend(std), path_error(down)], 8, -10.0).
flight:q([bank_level(level), elevation_trend(std), path_error(far_down)], 22, -10.0).
flight:q([bank_level(level), elevation_trend(std), path_error(far_up)], 10, -10.0).
flight:q([bank_level(level), elevation_trend(std), path_error(in_front)], 5, -10.0).
flight:q([bank_level(level), elevation_trend(std), path_error(up)], 1, -10.0).
flight:q([bank_level(steep), elevation_trend(dec), path_error(down)], 29, -10.0).
flight:q([bank_level(steep), elevation_trend(dec), path_error(far_down)], 45, -10.0).
flight:q([bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, -10.0).
flight:q([bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, -10.0).
flight:q([bank_level(steep), elevation_trend(dec), path_error(up)], 37, -10.0).
flight:q([bank_level(steep), elevation_trend(inc), path_error(down)], 28, -10.0).
flight:q([bank_level(steep), elevation_trend(inc), path_error(far_down)], 41, -10.0).
flight:q([bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, -10.0).
flight:q([bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, -10.0).
flight:q([bank_level(steep), elevation_trend(inc), path_error(up)], 39, -10.0).
flight:q([bank_level(steep), elevation_trend(std), path_error(down)], 30, -10.0).
flight:q([bank_level(steep), elevation_trend(std), path_error(far_down)], 42, -10.0).
flight:q([bank_level(steep), elevation_trend(std), path_error(far_up)], 36, -10.0).
flight:q([bank_level(steep), elevation_trend(std), path_error(in_front)], 31, -10.0).
flight:q([bank_level(steep), elevation_trend(std), path_error(up)], 38, -10.0).
flight:best_r_action([bank_level(banked), elevation_trend(dec), path_error(down)], 34).
flight:best_r_action([bank_level(banked), elevation_trend(dec), path_error(far_down)], 44).
flight:best_r_action([bank_level(banked), elevation_trend(dec), path_error(far_up)], 12).
flight:best_r_action([bank_level(banked), elevation_trend(dec), path_error(in_front)], 19).
flight:best_r_action([bank_level(banked), elevation_trend(dec), path_error(up)], 17).
flight:best_r_action([bank_level(banked), elevation_trend(inc), path_error(down)], 27).
flight:best_r_action([bank_level(banked), elevation_trend(inc), path_error(far_down)], 26).
flight:best_r_action([bank_level(banked), elevation_trend(inc), path_error(far_up)], 13).
flight:best_r_action([bank_level(banked), elevation_trend(inc), path_error(in_front)], 21).
flight:best_r_action([bank_level(banked), elevation_trend(inc), path_error(up)], 18).
flight:best_r_action([bank_level(banked), elevation_trend(std), path_error(down)], 35).
flight:best_r_action([bank_level(banked), elevation_trend(std), path_error(far_down)], 40).
flight:best_r_action([bank_level(banked), elevation_trend(std), path_error(far_up)], 14).
flight:best_r_action([bank_level(banked), elevation_trend(std), path_error(in_front)], 20).
flight:best_r_action([bank_level(banked), elevation_trend(std), path_error(up)], 16).
flight:best_r_action([bank_level(level), elevation_trend(dec), path_error(down)], 6).
flight:best_r_action([bank_level(level), elevation_trend(dec), path_error(far_down)], 24).
flight:best_r_action([bank_level(level), elevation_trend(dec), path_error(far_up)], 11).
flight:best_r_action([bank_level(level), elevation_trend(dec), path_error(in_front)], 4).
flight:best_r_action([bank_level(level), elevation_trend(dec), path_error(up)], 2).
flight:best_r_action([bank_level(level), elevation_trend(inc), path_error(down)], 25).
flight:best_r_action([bank_level(level), elevation_trend(inc), path_error(far_down)], 23).
flight:best_r_action([bank_level(level), elevation_trend(inc), path_error(far_up)], 9).
flight:best_r_action([bank_level(level), elevation_trend(inc), path_error(in_front)], 7).
flight:best_r_action([bank_level(level), elevation_trend(inc), path_error(up)], 3).
flight:best_r_action([bank_level(level), elevation_trend(std), path_error(down)], 8).
flight:best_r_action([bank_level(level), elevation_trend(std), path_error(far_down)], 22).
flight:best_r_action([bank_level(level), elevation_trend(std), path_error(far_up)], 10).
flight:best_r_action([bank_level(level), elevation_trend(std), path_error(in_front)], 5).
flight:best_r_action([bank_level(level), elevation_trend(std), path_error(up)], 1).
flight:best_r_action([bank_level(steep), elevation_trend(dec), path_error(down)], 29).
flight:best_r_action([bank_level(steep), elevation_trend(dec), path_error(far_down)], 45).
flight:best_r_action([bank_level(steep), elevation_trend(dec), path_error(far_up)], 15).
flight:best_r_action([bank_level(steep), elevation_trend(dec), path_error(in_front)], 33).
flight:best_r_action([bank_level(steep), elevation_trend(dec), path_error(up)], 37).
flight:best_r_action([bank_level(steep), elevation_trend(inc), path_error(down)], 28).
flight:best_r_action([bank_level(steep), elevation_trend(inc), path_error(far_down)], 41).
flight:best_r_action([bank_level(steep), elevation_trend(inc), path_error(far_up)], 43).
flight:best_r_action([bank_level(steep), elevation_trend(inc), path_error(in_front)], 32).
flight:best_r_action([bank_level(steep), elevation_trend(inc), path_error(up)], 39).
flight:best_r_action([bank_level(steep), elevation_trend(std), path_error(down)], 30).
flight:best_r_action([bank_level(steep), elevation_trend(std), path_error(far_down)], 42).
flight:best_r_action([bank_level(steep), elevation_trend(std), path_error(far_up)], 36).
flight:best_r_action([bank_level(steep), elevation_trend(std), path_error(in_front)], 31).
flight:best_r_action([bank_level(steep), elevation_trend(std), path_error(up)], 38).
