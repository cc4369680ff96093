%  Policy learned by pyrelrl for domain module flight.
%  q(RState, Id, Q) and best_r_action(RState, Id); consult after rules.pl and
%  learned.pl, then ask relrl:best_action(Domain, Kind, State, Id, Moves).
:- dynamic flight:q/3, flight:best_r_action/2.
:- multifile flight:q/3, flight:best_r_action/2.

flight:q([bank_error(far_left), plane_rol_trend(dec)], 27, -22.247802301067434).
flight:q([bank_error(far_left), plane_rol_trend(inc)], 6, -17.754448444022454).
flight:q([bank_error(far_left), plane_rol_trend(inc)], 7, -17.376578697196766).
flight:q([bank_error(far_left), plane_rol_trend(std)], 5, -21.441013216225603).
flight:q([bank_error(far_right), plane_rol_trend(dec)], 16, -16.069797637055323).
flight:q([bank_error(far_right), plane_rol_trend(dec)], 17, -16.808429400733505).
flight:q([bank_error(far_right), plane_rol_trend(dec)], 24, -17.18198650370686).
flight:q([bank_error(far_right), plane_rol_trend(inc)], 28, -20.460169855366036).
flight:q([bank_error(far_right), plane_rol_trend(std)], 15, -19.732769918650412).
flight:q([bank_error(left), plane_rol_trend(dec)], 25, -10.625456534815637).
flight:q([bank_error(left), plane_rol_trend(inc)], 8, -11.288432011165744).
flight:q([bank_error(left), plane_rol_trend(inc)], 9, -11.576242405733625).
flight:q([bank_error(left), plane_rol_trend(std)], 11, -11.742240222753937).
flight:q([bank_error(left), plane_rol_trend(std)], 13, -11.606361359756683).
flight:q([bank_error(level), plane_rol_trend(dec)], 18, -11.289267046682175).
flight:q([bank_error(level), plane_rol_trend(dec)], 19, -11.169914834758007).
flight:q([bank_error(level), plane_rol_trend(inc)], 10, -11.313659326185139).
flight:q([bank_error(level), plane_rol_trend(inc)], 12, -11.31045231527298).
flight:q([bank_error(level), plane_rol_trend(std)], 1, -8.143832775752148).
flight:q([bank_error(level), plane_rol_trend(std)], 2, -9.922282682527133).
flight:q([bank_error(level), plane_rol_trend(std)], 20, -11.303571635940086).
flight:q([bank_error(right), plane_rol_trend(dec)], 14, -10.930252532089487).
flight:q([bank_error(right), plane_rol_trend(dec)], 21, -11.226109421179236).
flight:q([bank_error(right), plane_rol_trend(dec)], 23, -11.276057057066938).
flight:q([bank_error(right), plane_rol_trend(inc)], 26, -11.458633343284214).
flight:q([bank_error(right), plane_rol_trend(std)], 3, -11.207140081282345).
flight:q([bank_error(right), plane_rol_trend(std)], 4, -11.227093319937223).
flight:q([bank_error(right), plane_rol_trend(std)], 22, -11.278411526275544).
flight:best_r_action([bank_error(far_left), plane_rol_trend(dec)], 27).
flight:best_r_action([bank_error(far_left), plane_rol_trend(inc)], 7).
flight:best_r_action([bank_error(far_left), plane_rol_trend(std)], 5).
flight:best_r_action([bank_error(far_right), plane_rol_trend(dec)], 16).
flight:best_r_action([bank_error(far_right), plane_rol_trend(inc)], 28).
flight:best_r_action([bank_error(far_right), plane_rol_trend(std)], 15).
flight:best_r_action([bank_error(left), plane_rol_trend(dec)], 25).
flight:best_r_action([bank_error(left), plane_rol_trend(inc)], 8).
flight:best_r_action([bank_error(left), plane_rol_trend(std)], 13).
flight:best_r_action([bank_error(level), plane_rol_trend(dec)], 19).
flight:best_r_action([bank_error(level), plane_rol_trend(inc)], 12).
flight:best_r_action([bank_error(level), plane_rol_trend(std)], 1).
flight:best_r_action([bank_error(right), plane_rol_trend(dec)], 14).
flight:best_r_action([bank_error(right), plane_rol_trend(inc)], 26).
flight:best_r_action([bank_error(right), plane_rol_trend(std)], 3).
flight:q([bank_level(banked), elevation_trend(dec), path_error(down)], 35, -14.585741435467725).
flight:q([bank_level(banked), elevation_trend(dec), path_error(far_down)], 44, -26.618935663610486).
flight:q([bank_level(banked), elevation_trend(dec), path_error(far_up)], 36, -21.684729726700088).
flight:q([bank_level(banked), elevation_trend(dec), path_error(in_front)], 10, -14.113542146337402).
flight:q([bank_level(banked), elevation_trend(dec), path_error(up)], 20, -16.457288787629285).
flight:q([bank_level(banked), elevation_trend(inc), path_error(down)], 27, -15.716550175322208).
flight:q([bank_level(banked), elevation_trend(inc), path_error(far_down)], 26, -17.843101242154066).
flight:q([bank_level(banked), elevation_trend(inc), path_error(far_up)], 42, -20.900928252103217).
flight:q([bank_level(banked), elevation_trend(inc), path_error(in_front)], 12, -14.29121974913008).
flight:q([bank_level(banked), elevation_trend(inc), path_error(up)], 13, -16.13457098236291).
flight:q([bank_level(banked), elevation_trend(std), path_error(down)], 28, -15.185670603452042).
flight:q([bank_level(banked), elevation_trend(std), path_error(far_down)], 30, -18.392468582891006).
flight:q([bank_level(banked), elevation_trend(std), path_error(far_up)], 41, -21.37384247141743).
flight:q([bank_level(banked), elevation_trend(std), path_error(in_front)], 11, -13.962915335751754).
flight:q([bank_level(banked), elevation_trend(std), path_error(up)], 19, -16.431014429324243).
flight:q([bank_level(level), elevation_trend(dec), path_error(down)], 7, -13.288046241235987).
flight:q([bank_level(level), elevation_trend(dec), path_error(far_down)], 29, -17.640348981929357).
flight:q([bank_level(level), elevation_trend(dec), path_error(far_up)], 23, -18.926635206278455).
flight:q([bank_level(level), elevation_trend(dec), path_error(in_front)], 4, -13.6407804401566).
flight:q([bank_level(level), elevation_trend(dec), path_error(up)], 2, -17.405442592587814).
flight:q([bank_level(level), elevation_trend(inc), path_error(down)], 9, -12.621530855573118).
flight:q([bank_level(level), elevation_trend(inc), path_error(far_down)], 25, -19.59919973724594).
flight:q([bank_level(level), elevation_trend(inc), path_error(far_up)], 21, -17.857777542130332).
flight:q([bank_level(level), elevation_trend(inc), path_error(in_front)], 5, -12.489050122413973).
flight:q([bank_level(level), elevation_trend(inc), path_error(up)], 3, -16.97681138487447).
flight:q([bank_level(level), elevation_trend(std), path_error(down)], 8, -13.153547953443447).
flight:q([bank_level(level), elevation_trend(std), path_error(far_down)], 24, -20.58683497982485).
flight:q([bank_level(level), elevation_trend(std), path_error(far_up)], 22, -17.125254561802187).
flight:q([bank_level(level), elevation_trend(std), path_error(in_front)], 6, -13.647734111045748).
flight:q([bank_level(level), elevation_trend(std), path_error(up)], 1, -17.798937612090487).
flight:q([bank_level(steep), elevation_trend(dec), path_error(down)], 33, -14.780936011088695).
flight:q([bank_level(steep), elevation_trend(dec), path_error(far_down)], 45, -24.39992281057157).
flight:q([bank_level(steep), elevation_trend(dec), path_error(far_up)], 37, -22.607542472190747).
flight:q([bank_level(steep), elevation_trend(dec), path_error(in_front)], 17, -13.912051780828387).
flight:q([bank_level(steep), elevation_trend(dec), path_error(up)], 16, -16.814305674369177).
flight:q([bank_level(steep), elevation_trend(inc), path_error(down)], 31, -14.786716853727734).
flight:q([bank_level(steep), elevation_trend(inc), path_error(far_down)], 39, -17.615169757993403).
flight:q([bank_level(steep), elevation_trend(inc), path_error(far_up)], 40, -23.5593604763537).
flight:q([bank_level(steep), elevation_trend(inc), path_error(in_front)], 34, -13.874310525989259).
flight:q([bank_level(steep), elevation_trend(inc), path_error(up)], 15, -17.010848441789875).
flight:q([bank_level(steep), elevation_trend(std), path_error(down)], 32, -14.878061793741884).
flight:q([bank_level(steep), elevation_trend(std), path_error(far_down)], 43, -17.82095144495563).
flight:q([bank_level(steep), elevation_trend(std), path_error(far_up)], 38, -22.988962068047925).
flight:q([bank_level(steep), elevation_trend(std), path_error(in_front)], 18, -13.784054706072673).
flight:q([bank_level(steep), elevation_trend(std), path_error(up)], 14, -17.02360631891476).
flight:best_r_action([bank_level(banked), elevation_trend(dec), path_error(down)], 35).
flight:best_r_action([bank_level(banked), elevation_trend(dec), path_error(far_down)], 44).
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
flight:best_r_action([bank_level(steep), elevation_trend(dec), path_error(far_down)], 45).
flight:best_r_action([bank_level(steep), elevation_trend(dec), path_error(far_up)], 37).
flight:best_r_action([bank_level(steep), elevation_trend(dec), path_error(in_front)], 17).
flight:best_r_action([bank_level(steep), elevation_trend(dec), path_error(up)], 16).
flight:best_r_action([bank_level(steep), elevation_trend(inc), path_error(down)], 31).
flight:best_r_action([bank_level(steep), elevation_trend(inc), path_error(far_down)], 39).
flight:best_r_action([bank_level(steep), elevation_trend(inc), path_error(far_up)], 40).
flight:best_r_action([bank_level(steep), elevation_trend(inc), path_error(in_front)], 34).
flight:best_r_action([bank_level(steep), elevation_trend(inc), path_error(up)], 15).
flight:best_r_action([bank_level(steep), elevation_trend(std), path_error(down)], 32).
flight:best_r_action([bank_level(steep), elevation_trend(std), path_error(far_down)], 43).
flight:best_r_action([bank_level(steep), elevation_trend(std), path_error(far_up)], 38).
flight:best_r_action([bank_level(steep), elevation_trend(std), path_error(in_front)], 18).
flight:best_r_action([bank_level(steep), elevation_trend(std), path_error(up)], 14).
