%  Policy learned by pyrelrl for domain module flight: q(RState, Id, Q),
%  q_default(Kind, Q) for pairs never learned, best_r_action(RState, Id).
%  Consult load.pl, then ask relrl:best_action(Module, Kind, State, Id, Moves).
:- dynamic flight:q/3, flight:q_default/2, flight:best_r_action/2.
:- multifile flight:q/3, flight:q_default/2, flight:best_r_action/2.

flight:q_default(al_c, -30.0).
flight:q_default(el_c, -30.0).
flight:q([bank_error(far_left), plane_rol_trend(dec)], 29, -21.71326517505344).
flight:q([bank_error(far_left), plane_rol_trend(inc)], 7, -16.938027049740725).
flight:q([bank_error(far_left), plane_rol_trend(inc)], 8, -16.638910606584552).
flight:q([bank_error(far_left), plane_rol_trend(std)], 6, -19.919552707744785).
flight:q([bank_error(far_right), plane_rol_trend(dec)], 18, -16.252677784380552).
flight:q([bank_error(far_right), plane_rol_trend(dec)], 19, -17.027499068053466).
flight:q([bank_error(far_right), plane_rol_trend(dec)], 22, -17.105768344708782).
flight:q([bank_error(far_right), plane_rol_trend(inc)], 28, -19.539738342632713).
flight:q([bank_error(far_right), plane_rol_trend(std)], 17, -18.83108096041499).
flight:q([bank_error(left), plane_rol_trend(dec)], 26, -11.289291162177996).
flight:q([bank_error(left), plane_rol_trend(inc)], 9, -11.175045341517123).
flight:q([bank_error(left), plane_rol_trend(inc)], 15, -11.419368386685443).
flight:q([bank_error(left), plane_rol_trend(std)], 11, -11.3726116057478).
flight:q([bank_error(left), plane_rol_trend(std)], 14, -11.19264247350153).
flight:q([bank_error(left), plane_rol_trend(std)], 16, -11.5670105040733).
flight:q([bank_error(level), plane_rol_trend(dec)], 5, -11.292000022825757).
flight:q([bank_error(level), plane_rol_trend(dec)], 20, -11.082633058610881).
flight:q([bank_error(level), plane_rol_trend(inc)], 10, -11.08965150358628).
flight:q([bank_error(level), plane_rol_trend(inc)], 25, -11.113779817421495).
flight:q([bank_error(level), plane_rol_trend(std)], 1, -11.212561324588949).
flight:q([bank_error(level), plane_rol_trend(std)], 2, -9.19044787205015).
flight:q([bank_error(level), plane_rol_trend(std)], 21, -8.095056855793924).
flight:q([bank_error(right), plane_rol_trend(dec)], 4, -11.307691614903266).
flight:q([bank_error(right), plane_rol_trend(dec)], 13, -11.07570208557141).
flight:q([bank_error(right), plane_rol_trend(dec)], 24, -11.292528704675686).
flight:q([bank_error(right), plane_rol_trend(inc)], 27, -11.245418133916692).
flight:q([bank_error(right), plane_rol_trend(std)], 3, -11.260729134755154).
flight:q([bank_error(right), plane_rol_trend(std)], 12, -11.145416888932523).
flight:q([bank_error(right), plane_rol_trend(std)], 23, -11.295668702131438).
flight:best_r_action([bank_error(far_left), plane_rol_trend(dec)], 29).
flight:best_r_action([bank_error(far_left), plane_rol_trend(inc)], 8).
flight:best_r_action([bank_error(far_left), plane_rol_trend(std)], 6).
flight:best_r_action([bank_error(far_right), plane_rol_trend(dec)], 18).
flight:best_r_action([bank_error(far_right), plane_rol_trend(inc)], 28).
flight:best_r_action([bank_error(far_right), plane_rol_trend(std)], 17).
flight:best_r_action([bank_error(left), plane_rol_trend(dec)], 26).
flight:best_r_action([bank_error(left), plane_rol_trend(inc)], 9).
flight:best_r_action([bank_error(left), plane_rol_trend(std)], 14).
flight:best_r_action([bank_error(level), plane_rol_trend(dec)], 20).
flight:best_r_action([bank_error(level), plane_rol_trend(inc)], 10).
flight:best_r_action([bank_error(level), plane_rol_trend(std)], 21).
flight:best_r_action([bank_error(right), plane_rol_trend(dec)], 13).
flight:best_r_action([bank_error(right), plane_rol_trend(inc)], 27).
flight:best_r_action([bank_error(right), plane_rol_trend(std)], 12).
flight:q([bank_level(banked), elevation_trend(dec), path_error(down)], 34, -14.539187176661253).
flight:q([bank_level(banked), elevation_trend(dec), path_error(far_down)], 44, -18.29396868451226).
flight:q([bank_level(banked), elevation_trend(dec), path_error(far_up)], 12, -21.115364996743004).
flight:q([bank_level(banked), elevation_trend(dec), path_error(in_front)], 19, -14.157454199199071).
flight:q([bank_level(banked), elevation_trend(dec), path_error(up)], 17, -17.607158226369332).
flight:q([bank_level(banked), elevation_trend(inc), path_error(down)], 27, -14.509286851374302).
flight:q([bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, -20.207714270861608).
flight:q([bank_level(banked), elevation_trend(inc), path_error(far_up)], 13, -21.006878855179753).
flight:q([bank_level(banked), elevation_trend(inc), path_error(in_front)], 21, -13.785698462628014).
flight:q([bank_level(banked), elevation_trend(inc), path_error(up)], 18, -17.73523943345821).
flight:q([bank_level(banked), elevation_trend(std), path_error(down)], 35, -14.622106537367825).
flight:q([bank_level(banked), elevation_trend(std), path_error(far_down)], 40, -18.894080576678583).
flight:q([bank_level(banked), elevation_trend(std), path_error(far_up)], 14, -20.947821958517363).
flight:q([bank_level(banked), elevation_trend(std), path_error(in_front)], 20, -14.02988051813558).
flight:q([bank_level(banked), elevation_trend(std), path_error(up)], 16, -17.457114885677587).
flight:q([bank_level(level), elevation_trend(dec), path_error(down)], 6, -13.054504660211345).
flight:q([bank_level(level), elevation_trend(dec), path_error(far_down)], 24, -20.35482000705269).
flight:q([bank_level(level), elevation_trend(dec), path_error(far_up)], 11, -20.319646680704558).
flight:q([bank_level(level), elevation_trend(dec), path_error(in_front)], 4, -12.916257085884698).
flight:q([bank_level(level), elevation_trend(dec), path_error(up)], 2, -17.708226096033595).
flight:q([bank_level(level), elevation_trend(inc), path_error(down)], 25, -14.07098387428709).
flight:q([bank_level(level), elevation_trend(inc), path_error(far_down)], 23, -19.977947375574804).
flight:q([bank_level(level), elevation_trend(inc), path_error(far_up)], 9, -16.735080252840376).
flight:q([bank_level(level), elevation_trend(inc), path_error(in_front)], 7, -12.492276177723463).
flight:q([bank_level(level), elevation_trend(inc), path_error(up)], 3, -16.28439333358145).
flight:q([bank_level(level), elevation_trend(std), path_error(down)], 8, -13.334195053955119).
flight:q([bank_level(level), elevation_trend(std), path_error(far_down)], 22, -20.698985845436304).
flight:q([bank_level(level), elevation_trend(std), path_error(far_up)], 10, -17.279241065354707).
flight:q([bank_level(level), elevation_trend(std), path_error(in_front)], 5, -13.337033094684971).
flight:q([bank_level(level), elevation_trend(std), path_error(up)], 1, -17.768252323844596).
flight:q([bank_level(steep), elevation_trend(dec), path_error(down)], 29, -15.343002457243882).
flight:q([bank_level(steep), elevation_trend(dec), path_error(far_down)], 45, -18.456500343986757).
flight:q([bank_level(steep), elevation_trend(dec), path_error(far_up)], 15, -21.302537694258152).
flight:q([bank_level(steep), elevation_trend(dec), path_error(in_front)], 33, -13.825807222944725).
flight:q([bank_level(steep), elevation_trend(dec), path_error(up)], 37, -17.894781042070786).
flight:q([bank_level(steep), elevation_trend(inc), path_error(down)], 28, -15.509302019268306).
flight:q([bank_level(steep), elevation_trend(inc), path_error(far_down)], 41, -18.677587306471416).
flight:q([bank_level(steep), elevation_trend(inc), path_error(far_up)], 43, -21.452815857064817).
flight:q([bank_level(steep), elevation_trend(inc), path_error(in_front)], 32, -13.94041920799542).
flight:q([bank_level(steep), elevation_trend(inc), path_error(up)], 39, -18.05067320380809).
flight:q([bank_level(steep), elevation_trend(std), path_error(down)], 30, -15.153655157000625).
flight:q([bank_level(steep), elevation_trend(std), path_error(far_down)], 42, -18.543984273534193).
flight:q([bank_level(steep), elevation_trend(std), path_error(far_up)], 36, -21.31397742841594).
flight:q([bank_level(steep), elevation_trend(std), path_error(in_front)], 31, -14.07749044977776).
flight:q([bank_level(steep), elevation_trend(std), path_error(up)], 38, -18.04675240638145).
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
