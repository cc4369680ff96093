%  Policy learned by pyrelrl for domain module flight: q(RState, Id, Q),
%  q_default(Kind, Q) for pairs never learned, best_r_action(RState, Id).
%  Consult load.pl, then ask relrl:best_action(Module, Kind, State, Id, Moves).
:- dynamic flight:q/3, flight:q_default/2, flight:best_r_action/2.
:- multifile flight:q/3, flight:q_default/2, flight:best_r_action/2.

flight:q_default(al_x, -1.0).
flight:q_default(el_x, -1.0).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(dec)], 200, 5.524441485953899).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 21, 5.281862781762891).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 311, 5.776760954791619).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 182, 6.689553899637353).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 394, 0.4261752317697646).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 393, 1.3557494200314362).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 385, 2.566198496688397).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 181, 2.5857154034310486).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 199, 3.568055893911922).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 58, 3.1176758951961503).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 310, 3.7599952491435467).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 20, 3.78128820310524).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 304, 2.0739386271317555).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 309, 3.6130034462587814).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 204, -14.784487466552486).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 237, -14.798637644878653).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 313, -14.790690752210272).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 205, -14.763119766206042).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 236, -14.759752031705448).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 48, -14.579270379477101).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 328, -14.62635472979324).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 6, -13.27497674662376).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 7, -14.600979538176263).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 49, -14.611647896817109).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 5, -14.37312179816817).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 254, -14.531711012905285).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 255, -14.512255362789361).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 327, -14.61842801194999).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 334, -14.565039263647822).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 106, -10.430687827241108).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 115, -10.447547768506391).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 118, -10.45365030610225).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 156, -10.475749816087562).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 228, -10.509980779060829).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 112, -10.458983176258934).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 107, -10.42835438967735).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 219, -11.768549933653034).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 226, -12.060462794084819).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 221, -11.785953969717502).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 220, -11.720146413579023).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 119, -12.092083491303425).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 121, -12.141065072205365).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 124, -11.050954224209244).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 126, -12.099054728758698).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 129, -11.369266021563758).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22, -10.872316900997223).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 23, -12.06567892270654).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 120, -12.22348546286349).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 305, -10.358418788032415).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 147, 0.961739136169382).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 148, 4.664086345322357).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 232, 3.8093970096736895).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 189, -7.495707032325821).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 191, -7.282304819433277).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 190, -7.7076698880131715).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 379, -4.414127699751945).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 377, -3.9002861248601817).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 380, -4.578416287120958).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 140, -5.135980933969785).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, -3.3587234226737297).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 146, -5.879891631050925).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 198, -4.5450945723693374).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84, -1.8179076577406927).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 196, -2.143106450306432).
flight:q([bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 75, 5.848872616464247).
flight:q([bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(inc)], 410, 1.5843407033543089).
flight:q([bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 297, 6.947318352270229).
flight:q([bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 326, 2.6539374872772945).
flight:q([bank_error(far_right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 387, 1.7139522360905584).
flight:q([bank_error(far_right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 392, 0.06272808002657859).
flight:q([bank_error(far_right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 375, 2.3452954403037882).
flight:q([bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 44, 4.093950696210729).
flight:q([bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 322, 4.343560049740718).
flight:q([bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 323, 1.6796839777533608).
flight:q([bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 368, 4.358922928147518).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 29, -14.198712433168607).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 30, -14.336450275617).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 60, -11.430794919978975).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 85, -14.194997152905573).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 59, -14.494915610876175).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 201, -14.52190341994701).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 234, -14.477432582541264).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 289, -14.372764800799164).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 312, -14.477495343316226).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 28, -14.276750047188619).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 314, -14.325392183144857).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 262, -14.513333298648531).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 260, -14.671439221409305).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 261, -14.635412545654773).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 113, -10.323895880348488).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, -10.185372638345358).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 117, -10.372570395076567).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 122, -10.33640592654089).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 111, -10.306600859846967).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 215, -8.046199453280707).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 213, -11.179560037397337).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 227, -10.073820569393588).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 214, -9.66016658566488).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 133, -12.040113162055178).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 132, -12.064605704753111).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 288, -11.89305827322846).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 151, -12.055131093796982).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 354, 6.51162888970829).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(inc)], 363, 6.585326199141272).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 365, 7.226413282028781).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 361, -9.919553957956733).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 364, -7.301411404776546).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 360, -7.3254696287562355).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 359, -8.23896127646191).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 194, -8.475555781444976).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 195, -8.25401281314795).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 353, 2.457162611289924).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 358, 2.8432370954684516).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 352, 2.342567506972938).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 137, -8.030258218701329).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 135, -8.737041581023181).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 136, -9.135459737578346).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 231, -9.193210362445608).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 144, -7.84703051056564).
flight:q([bank_error(left), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 408, 3.9302017160692855).
flight:q([bank_error(left), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 416, -0.34225446934903314).
flight:q([bank_error(left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(dec)], 407, 0.38089282529020174).
flight:q([bank_error(left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 372, 4.903548366615294).
flight:q([bank_error(left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 402, 2.4149918567806936).
flight:q([bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 366, 3.1727049870683617).
flight:q([bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 390, 3.1064285839929293).
flight:q([bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 4, 3.440312557170247).
flight:q([bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 341, 0.4013672034057107).
flight:q([bank_error(left), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 406, 0.4935337548742209).
flight:q([bank_error(left), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 405, -0.6497333310668865).
flight:q([bank_error(left), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 382, 2.2430183570840265).
flight:q([bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 367, 3.523942683738631).
flight:q([bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 371, 2.7379635524839903).
flight:q([bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 19, 3.798406229123025).
flight:q([bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 27, 0.518328111318692).
flight:q([bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 282, 0.3758404486685764).
flight:q([bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 303, 1.2861007179144972).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 203, -14.705207950313534).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 209, -14.686616176610354).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 235, -14.703720167664887).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 242, -14.706736638441708).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 292, -14.685483425031702).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 206, -14.716916940797118).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 315, -14.663109419011628).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 338, -14.73524411748482).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 293, -14.65300137357542).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 296, -14.724124845784374).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 339, -14.64308864895418).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 340, -14.753466800181368).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 265, -14.486646458933196).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 266, -14.606928047426221).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 267, -14.608934986182781).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 286, -14.36942644311843).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 287, -14.609259931221995).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 8, -14.435118541322678).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 50, -14.282926696673767).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 67, -14.644793184244415).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 256, -14.216966426120734).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 52, -14.57197590088798).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 80, -14.568576874630784).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 272, -14.563539725136389).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 333, -14.499909822037006).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 91, -10.328895669812905).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, -10.280961798262641).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 114, -10.319310606030424).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 157, -10.334719461436661).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 158, -10.28387217876332).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 102, -10.37891931797655).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 252, -10.378727109139655).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 300, -10.440148541905257).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 92, -10.295783858585537).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, -10.252545523910065).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 276, -10.290862205930674).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 302, -10.296704213379915).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 218, -12.036997668455221).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 224, -12.16824932795583).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 225, -12.047976412375819).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245, -11.722872301226923).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 246, -12.04394585491724).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 40, -11.833059603221754).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 74, -11.882724723922943).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 210, -11.484979267937454).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 38, -12.141558095670247).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 39, -12.319156444343813).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 89, -12.215474587255507).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 248, -11.862315539889499).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 123, -11.704884030665319).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 152, -11.749951495075747).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 154, -11.683015700423178).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 155, -11.862484801255915).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 184, -11.498670882888309).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 24, -11.896917668505433).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25, -11.704829951151765).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 70, -11.96663273638244).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 127, -11.945215258382971).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 187, -11.656512216247839).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, -11.486332168352474).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 306, -11.709223437481791).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 335, -11.723877961415761).
flight:q([bank_error(left), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 381, 1.272988147404381).
flight:q([bank_error(left), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 399, -1.984592462245852).
flight:q([bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 350, -11.474902677477298).
flight:q([bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 149, -3.6765027490049182).
flight:q([bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 344, -9.497186493492856).
flight:q([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 160, -7.770439574789686).
flight:q([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 171, -7.69565130378114).
flight:q([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 172, -7.929794699025045).
flight:q([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 162, -7.81807030379005).
flight:q([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 279, -7.945985660795089).
flight:q([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 336, -7.919705509154025).
flight:q([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 18, -7.757311255665334).
flight:q([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 71, -7.85266133992751).
flight:q([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 161, -7.030663131173937).
flight:q([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 308, -7.828311226753846).
flight:q([bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 369, -2.485216579596602).
flight:q([bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 356, -5.1057349084492385).
flight:q([bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 355, -3.908501634081439).
flight:q([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 139, -6.448554222270057).
flight:q([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 179, -6.6580191820340735).
flight:q([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 180, -4.889284768599909).
flight:q([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 56, -8.063013280741853).
flight:q([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57, -6.2472203085563285).
flight:q([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 54, -6.302793888563218).
flight:q([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 55, -6.13269102242452).
flight:q([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 173, -6.587123875808913).
flight:q([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 337, -5.144452392216964).
flight:q([bank_error(level), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 403, 5.640635735427171).
flight:q([bank_error(level), distance_goal(close), orientation_goal(far_right), plane_rol_trend(dec)], 412, -0.22134945736195544).
flight:q([bank_error(level), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 384, 6.521600312486192).
flight:q([bank_error(level), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 411, 0.6982314227173203).
flight:q([bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 378, 3.15766279131326).
flight:q([bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 280, 3.313762653297041).
flight:q([bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 281, 1.2098198577131485).
flight:q([bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 3, 3.3574320572797123).
flight:q([bank_error(level), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 376, 3.093722873520881).
flight:q([bank_error(level), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 388, 2.7573489414659798).
flight:q([bank_error(level), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 398, 2.793369912311383).
flight:q([bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 389, 1.6604538175575927).
flight:q([bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 383, 2.077878195283581).
flight:q([bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 395, 3.4970775364521014).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 33, -14.520878205620171).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 34, -14.65864551282481).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 241, -14.657064548092665).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 291, -14.668633729311912).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 207, -14.640728058927227).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 290, -14.622080239290169).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 294, -14.604653671173596).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 316, -14.651636405877388).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 35, -14.621274301045883).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 36, -14.64912496887136).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 72, -14.679654937453913).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 88, -14.381187213233488).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 264, -14.626698974550369).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 270, -14.632438859292199).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 271, -14.627603854025805).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 332, -14.624481339828339).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 9, -14.503889439677687).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 51, -14.417515386211097).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 257, -14.598711541451209).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 284, -14.636166657017002).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 10, -14.608838475916889).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 11, -14.565937699473174).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 79, -14.581818353185636).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 90, -10.363430833565713).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 99, -10.311797939875262).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 105, -10.368589229927892).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 298, -10.36375311712541).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 93, -10.3281962273851).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, -10.321390966035786).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 108, -10.36916292023077).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 307, -10.333999944321441).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1, -10.353913238629612).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 63, -10.222292562149846).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, -10.20696934082537).
flight:q([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 217, -11.884943409968493).
flight:q([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 244, -11.678427261879346).
flight:q([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 250, -11.909405113766075).
flight:q([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 76, -11.106177278320061).
flight:q([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 77, -11.867015193355943).
flight:q([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 247, -11.695516257715086).
flight:q([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37, -11.915080989044295).
flight:q([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 61, -12.039198079104265).
flight:q([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 73, -12.162171732364579).
flight:q([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 17, -11.993924252513127).
flight:q([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 125, -11.634243967434626).
flight:q([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 183, -11.856561623059381).
flight:q([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 273, -11.787678897048766).
flight:q([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, -11.773478675489505).
flight:q([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 130, -11.854593206250806).
flight:q([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 185, -11.897629975178093).
flight:q([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, -11.707009687029322).
flight:q([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 13, -11.791702396708157).
flight:q([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 53, -11.959344724348568).
flight:q([bank_error(level), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 373, 2.2649813183591023).
flight:q([bank_error(level), distance_goal(near), orientation_goal(far_left), plane_rol_trend(inc)], 414, -1.6101694357575504).
flight:q([bank_error(level), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 404, -1.2790483759638334).
flight:q([bank_error(level), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 349, -13.143312050481414).
flight:q([bank_error(level), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 233, -5.258201699092667).
flight:q([bank_error(level), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 347, -11.269071937594834).
flight:q([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 169, -7.022826497966333).
flight:q([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 170, -6.980124812622523).
flight:q([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 278, -8.221241496839871).
flight:q([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 163, -7.7225545580347426).
flight:q([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 164, -7.7226290337630745).
flight:q([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 192, -7.70579923639045).
flight:q([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2, -7.919639464541336).
flight:q([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 65, -7.995546474654924).
flight:q([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 66, -8.422710654801564).
flight:q([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 319, -7.3016088876977205).
flight:q([bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 351, -3.5376592618058433).
flight:q([bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 357, -3.3881709015987767).
flight:q([bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 342, -3.82126236030718).
flight:q([bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 145, -5.412057183307147).
flight:q([bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 174, -8.644735307368338).
flight:q([bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 175, -8.7733079096797).
flight:q([bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 176, -7.189797497090483).
flight:q([bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 82, -6.67933586259814).
flight:q([bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 83, -8.19536315852525).
flight:q([bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 178, -7.655875066294717).
flight:q([bank_error(right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 370, 5.1224309040672695).
flight:q([bank_error(right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 417, 1.5239671940091002).
flight:q([bank_error(right), distance_goal(close), orientation_goal(far_right), plane_rol_trend(dec)], 413, 2.0634720772833823).
flight:q([bank_error(right), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 396, 5.9272296926441).
flight:q([bank_error(right), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 397, 3.6067716019422305).
flight:q([bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 400, 2.717245882662232).
flight:q([bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 374, 3.003859972214038).
flight:q([bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 253, 3.3216372716352853).
flight:q([bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 324, 1.0270101087234325).
flight:q([bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 62, 3.707785384832528).
flight:q([bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 386, 4.1545042874790346).
flight:q([bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 47, 3.7322128197712092).
flight:q([bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 78, 0.8268432110024013).
flight:q([bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 325, 0.19040131594454276).
flight:q([bank_error(right), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 391, 1.1944379304676582).
flight:q([bank_error(right), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 415, 1.6155816856900174).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 31, -14.637794214379817).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 32, -14.640515085566564).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 202, -14.64355461145897).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 295, -11.221723974883934).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 208, -14.654620094190513).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 238, -14.653991205163422).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 239, -14.654012592256022).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 240, -14.62070020155756).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 86, -14.545073871085677).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 87, -14.645282496811454).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 243, -14.610891553366953).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 263, -14.606302009258728).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 269, -14.658090834770423).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 331, -14.662288348943672).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 258, -14.610533152145143).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 259, -14.610744725835614).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 283, -14.614397389092543).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 285, -14.597267441460406).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 268, -14.626141784311505).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 329, -14.623734545363995).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 330, -14.628947981451327).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 98, -10.374656623729374).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 104, -10.344485587526535).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 301, -10.297287665620626).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 95, -10.352836826497436).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 96, -10.404648349479299).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 109, -10.308056081800348).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 116, -10.348924193371616).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 159, -10.370470880775727).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 97, -10.337306351874863).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, -10.285575207659864).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 275, -10.386233710270023).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 299, -10.357752217937813).
flight:q([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 216, -10.955828241992338).
flight:q([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 251, -11.867288867082296).
flight:q([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 211, -10.580843041943375).
flight:q([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 212, -11.58730616227856).
flight:q([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 222, -11.678406892637208).
flight:q([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 229, -11.62109665132751).
flight:q([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 223, -11.491843938145363).
flight:q([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 249, -11.72836738175044).
flight:q([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 317, -11.732528458578452).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 16, -12.061099924756913).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 68, -12.011760336926239).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 81, -11.99511820319198).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 128, -11.809508166217523).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 131, -11.948468058191057).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 134, -11.943460567565166).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 150, -11.837639382129536).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 153, -11.927827265848208).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 186, -11.888072639461102).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 14, -11.848769599404177).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 15, -11.700520802917309).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 69, -11.896279545262253).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 188, -12.001822363428857).
flight:q([bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 362, 5.000989141891913).
flight:q([bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(inc)], 401, -0.2564573182039).
flight:q([bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 409, -1.4040024594807505).
flight:q([bank_error(right), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 348, -13.183851303063976).
flight:q([bank_error(right), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 345, -6.571585819861613).
flight:q([bank_error(right), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 346, -11.901936758657211).
flight:q([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 168, -7.765135255592504).
flight:q([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 277, -8.388165175149012).
flight:q([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 165, -8.201868785094051).
flight:q([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 166, -7.809550237066463).
flight:q([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 193, -7.75606180811204).
flight:q([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197, -7.73458747998557).
flight:q([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 45, -8.329186748524387).
flight:q([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 46, -8.40551070763009).
flight:q([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 167, -7.6184483046156934).
flight:q([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 318, -8.248801076922947).
flight:q([bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 43, -1.0250843208964193).
flight:q([bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 343, -2.475490896626554).
flight:q([bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 320, -2.371675540731802).
flight:q([bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 321, -0.7669351724758354).
flight:q([bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 41, -4.897020254329879).
flight:q([bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 42, -2.3009104775862474).
flight:q([bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 138, -6.169664680398745).
flight:q([bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 142, -9.125218203220983).
flight:q([bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 143, -5.920826797932773).
flight:q([bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 230, -8.609373096286518).
flight:q([bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 177, -7.898226522679427).
flight:best_r_action([bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(dec)], 200).
flight:best_r_action([bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 311).
flight:best_r_action([bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 182).
flight:best_r_action([bank_error(far_left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 394).
flight:best_r_action([bank_error(far_left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 393).
flight:best_r_action([bank_error(far_left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 385).
flight:best_r_action([bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 199).
flight:best_r_action([bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 310).
flight:best_r_action([bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 20).
flight:best_r_action([bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 204).
flight:best_r_action([bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 205).
flight:best_r_action([bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 236).
flight:best_r_action([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 48).
flight:best_r_action([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 6).
flight:best_r_action([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 5).
flight:best_r_action([bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 106).
flight:best_r_action([bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 112).
flight:best_r_action([bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 107).
flight:best_r_action([bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 219).
flight:best_r_action([bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 221).
flight:best_r_action([bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 220).
flight:best_r_action([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 124).
flight:best_r_action([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22).
flight:best_r_action([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 305).
flight:best_r_action([bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 147).
flight:best_r_action([bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 148).
flight:best_r_action([bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 232).
flight:best_r_action([bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 189).
flight:best_r_action([bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 191).
flight:best_r_action([bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 190).
flight:best_r_action([bank_error(far_left), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 379).
flight:best_r_action([bank_error(far_left), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 377).
flight:best_r_action([bank_error(far_left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 380).
flight:best_r_action([bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141).
flight:best_r_action([bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84).
flight:best_r_action([bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 196).
flight:best_r_action([bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 75).
flight:best_r_action([bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(inc)], 410).
flight:best_r_action([bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 297).
flight:best_r_action([bank_error(far_right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 387).
flight:best_r_action([bank_error(far_right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 392).
flight:best_r_action([bank_error(far_right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 375).
flight:best_r_action([bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 44).
flight:best_r_action([bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 322).
flight:best_r_action([bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 368).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 60).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 289).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 28).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 262).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 260).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 261).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 113).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 111).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 215).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 227).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 214).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 133).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 288).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 151).
flight:best_r_action([bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 354).
flight:best_r_action([bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(inc)], 363).
flight:best_r_action([bank_error(far_right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 365).
flight:best_r_action([bank_error(far_right), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 361).
flight:best_r_action([bank_error(far_right), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 364).
flight:best_r_action([bank_error(far_right), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 360).
flight:best_r_action([bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 359).
flight:best_r_action([bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 194).
flight:best_r_action([bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 195).
flight:best_r_action([bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 353).
flight:best_r_action([bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 358).
flight:best_r_action([bank_error(far_right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 352).
flight:best_r_action([bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 137).
flight:best_r_action([bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 135).
flight:best_r_action([bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 144).
flight:best_r_action([bank_error(left), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 408).
flight:best_r_action([bank_error(left), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 416).
flight:best_r_action([bank_error(left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(dec)], 407).
flight:best_r_action([bank_error(left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 372).
flight:best_r_action([bank_error(left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 402).
flight:best_r_action([bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 366).
flight:best_r_action([bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 390).
flight:best_r_action([bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 4).
flight:best_r_action([bank_error(left), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 406).
flight:best_r_action([bank_error(left), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 405).
flight:best_r_action([bank_error(left), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 382).
flight:best_r_action([bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 367).
flight:best_r_action([bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 371).
flight:best_r_action([bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 19).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 292).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 315).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 339).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 286).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 256).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 333).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 252).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 210).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 248).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 184).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274).
flight:best_r_action([bank_error(left), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 381).
flight:best_r_action([bank_error(left), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 399).
flight:best_r_action([bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 350).
flight:best_r_action([bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 149).
flight:best_r_action([bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 344).
flight:best_r_action([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 171).
flight:best_r_action([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 162).
flight:best_r_action([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 161).
flight:best_r_action([bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 369).
flight:best_r_action([bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 356).
flight:best_r_action([bank_error(left), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 355).
flight:best_r_action([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 180).
flight:best_r_action([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57).
flight:best_r_action([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 337).
flight:best_r_action([bank_error(level), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 403).
flight:best_r_action([bank_error(level), distance_goal(close), orientation_goal(far_right), plane_rol_trend(dec)], 412).
flight:best_r_action([bank_error(level), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 384).
flight:best_r_action([bank_error(level), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 411).
flight:best_r_action([bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 378).
flight:best_r_action([bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 280).
flight:best_r_action([bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 3).
flight:best_r_action([bank_error(level), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 376).
flight:best_r_action([bank_error(level), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 388).
flight:best_r_action([bank_error(level), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 398).
flight:best_r_action([bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 389).
flight:best_r_action([bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 383).
flight:best_r_action([bank_error(level), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 395).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 33).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 294).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 88).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 332).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 51).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 11).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 99).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 244).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 76).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 125).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 373).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(far_left), plane_rol_trend(inc)], 414).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 404).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 349).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 233).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 347).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 170).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 192).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 319).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 351).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 357).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 342).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 145).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 176).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 82).
flight:best_r_action([bank_error(right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 370).
flight:best_r_action([bank_error(right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 417).
flight:best_r_action([bank_error(right), distance_goal(close), orientation_goal(far_right), plane_rol_trend(dec)], 413).
flight:best_r_action([bank_error(right), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 396).
flight:best_r_action([bank_error(right), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 397).
flight:best_r_action([bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(dec)], 400).
flight:best_r_action([bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 374).
flight:best_r_action([bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 253).
flight:best_r_action([bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 62).
flight:best_r_action([bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 386).
flight:best_r_action([bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 47).
flight:best_r_action([bank_error(right), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 391).
flight:best_r_action([bank_error(right), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 415).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 295).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 240).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 86).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 263).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 285).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 329).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 301).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 109).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 216).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 211).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 223).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 128).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 150).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 15).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(dec)], 362).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(inc)], 401).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(far_left), plane_rol_trend(std)], 409).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 348).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 345).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 346).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 168).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 167).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 43).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 321).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 42).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 138).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 143).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 177).
flight:q([distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 105, 6.6248308650424255).
flight:q([distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 54, 4.657651853062893).
flight:q([distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 78, 2.539237962221025).
flight:q([distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 100, 4.359938996444384).
flight:q([distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 138, 5.788788380410396).
flight:q([distance_goal(close), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 215, 5.4176471541279705).
flight:q([distance_goal(close), elevation_error(down), elevation_trend(inc), plane_bank(level)], 213, -0.17008858966365462).
flight:q([distance_goal(close), elevation_error(down), elevation_trend(std), plane_bank(banked)], 208, 4.828761775330023).
flight:q([distance_goal(close), elevation_error(down), elevation_trend(std), plane_bank(level)], 209, 1.9274823386319349).
flight:q([distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 199, 7.403322220357932).
flight:q([distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 79, 6.748159135294744).
flight:q([distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 139, 7.364644927664574).
flight:q([distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 161, 6.6796694844330355).
flight:q([distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 172, 6.078255686444735).
flight:q([distance_goal(close), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 220, -0.07861058254771615).
flight:q([distance_goal(close), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 207, 2.0617521316684004).
flight:q([distance_goal(close), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 212, 1.345918702878209).
flight:q([distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 198, 7.707594866576773).
flight:q([distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 42, 6.090806006652395).
flight:q([distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 152, 6.377716959755052).
flight:q([distance_goal(close), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 211, -0.3691322699714775).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 205, 5.845531084644126).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 82, 1.345599977373132).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 106, 0.8124219400471244).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 124, 5.515006104300473).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 191, -0.5714285714285714).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 210, 6.64479872790822).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 18, 2.389301318571559).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 67, 2.0949091538368365).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 83, 1.974676001565508).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 188, 4.981333699131842).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 204, 4.7553858872923875).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 17, 4.928528554526007).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 66, -0.4545454545454546).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 92, -0.4545454545454546).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 104, -0.7272727272727273).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 190, 0.8807195613077518).
flight:q([distance_goal(close), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 200, 4.940921072854355).
flight:q([distance_goal(close), elevation_error(up), elevation_trend(dec), plane_bank(level)], 218, 1.1894319021707551).
flight:q([distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 189, 7.082749100135092).
flight:q([distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41, 5.481452560494745).
flight:q([distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 85, 4.225767620015662).
flight:q([distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 150, 4.8341203269802016).
flight:q([distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 151, 2.273650303477414).
flight:q([distance_goal(close), elevation_error(up), elevation_trend(std), plane_bank(banked)], 219, 3.4798770120559444).
flight:q([distance_goal(close), elevation_error(up), elevation_trend(std), plane_bank(level)], 40, 3.766142406725288).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 56, -11.031007436754551).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 58, -11.016171503697487).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 145, -11.27321816104942).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 164, -10.743183594985927).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 180, -11.023594203748447).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 32, -10.723271264482813).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 34, -10.550167667906187).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 62, -10.563008589369378).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, -10.418175388202014).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 157, -10.606710712619627).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 48, -10.947649840666323).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 50, -10.959192125608256).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 74, -10.833677429207503).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 121, -10.967702733519829).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 61, -10.714853353144722).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 77, -10.665781901736986).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, -10.335604294344318).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, -10.648359346490757).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 165, -10.67071882266834).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 49, -11.022191795048801).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 59, -11.00029659061579).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 75, -11.122843682274423).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 120, -10.930345656284613).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33, -10.705805072609826).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 60, -10.613230250221232).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 76, -10.708439468532825).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, -10.436001592996979).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 158, -10.679855490455028).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 88, -12.956030202518884).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 89, -13.02143096844784).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 72, -12.964320687389653).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 97, -12.821790121976425).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 134, -13.200524942526352).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 181, -12.804287145292612).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 47, -12.708720286931941).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 90, -12.85704114022004).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 136, -12.850024120558645).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73, -12.557733808972523).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 135, -12.815671529438447).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 182, -12.79443353724656).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 183, -12.882941167042844).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 46, -13.039745534723238).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 91, -13.054635143956359).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 159, -12.833137550900224).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 43, -12.965087611176378).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 44, -12.764942254591489).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 45, -12.907321463812647).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 133, -12.953479238023842).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 69, -14.699764661886103).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 163, -14.693856837139181).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 177, -14.683225053836194).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 179, -14.695434926839837).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 132, -14.884165113388438).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 174, -14.887377893365064).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 175, -14.889756014578785).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 186, -14.882610351443208).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, -13.489518337279453).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, -14.176779110363015).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 68, -14.731383361457986).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 95, -14.742747146336397).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 178, -14.729672488412772).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 173, -14.868779907934504).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, -10.353479398799928).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 55, -10.546279097182468).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 111, -10.52935934140248).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 112, -10.448667024099255).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 125, -10.542736242961094).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, -10.383736200548462).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 9, -10.372003885121819).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, -10.292634520198712).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 93, -10.412483938178548).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 108, -10.41226950732029).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 26, -10.694704245871675).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, -10.531574734501348).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 57, -10.72661814907346).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 7, -10.417722470370741).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 10, -10.39984553191335).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 31, -10.388259194671258).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, -10.349937156314635).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 102, -10.444288651313949).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, -10.46073771263313).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 28, -10.663895864184932).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 70, -10.71801474974875).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 110, -10.669875393849953).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, -10.370300857624354).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 8, -10.41096950705635).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 29, -10.401344776864136).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 63, -10.415303462211437).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 109, -10.404427406244086).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 22, -11.945218472769161).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 153, -11.82957950463781).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 154, -11.975848850866392).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 155, -12.14422278109352).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 156, -11.924764179860636).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 2, -11.357009330665935).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 52, -11.189441121850264).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 107, -11.297025142190535).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 141, -11.29977977489946).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 187, -11.15473134554628).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 19, -11.95137158047961).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 23, -12.058828247550617).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 81, -12.150943898683897).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 4, -11.523411411731228).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, -11.38067438427436).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 80, -11.414397028070724).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 162, -11.446610175128104).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 185, -11.464224284875494).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, -11.751113000572325).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 21, -11.86517121777938).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 101, -11.985015486073465).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1, -11.324714113960408).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 3, -11.29839494538649).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, -11.297285036324702).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 140, -11.342320079543857).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 142, -11.405357099284629).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 201, -0.6966878595003683).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 103, -6.787934958843974).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 128, -6.761373311201676).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 166, -6.939972116970329).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 167, -7.232495386397759).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 184, -6.825374170761208).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 206, -4.03335384439804).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 168, -8.129675224247736).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 170, -8.172918819926931).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 130, -4.260230916781056).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 131, -2.6293353628333107).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 129, -7.551570030407037).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 137, -7.985197743305976).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 160, -7.8841261044719815).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 169, -8.011772400695069).
flight:q([distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 203, 1.3068472518826575).
flight:q([distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 171, -2.4235252818800315).
flight:q([distance_goal(near), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 216, -1.6320885113825485).
flight:q([distance_goal(near), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 217, -1.109509661312795).
flight:q([distance_goal(near), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 214, -4.41879927667551).
flight:q([distance_goal(near), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 194, -11.12071700221547).
flight:q([distance_goal(near), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 196, -13.084758234868444).
flight:q([distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 193, -11.90949132759972).
flight:q([distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 192, -12.58226421694169).
flight:q([distance_goal(near), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 197, -12.05078983060316).
flight:q([distance_goal(near), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 195, -13.048281829123114).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 118, -5.025387098866576).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 122, -7.0654687180808295).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 127, -6.344572087447189).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 12, -8.639487490621331).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, -7.880154583121388).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 36, -8.530974044033325).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 94, -7.9327338459533525).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 147, -8.881914075359957).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 114, -7.24837437155054).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 115, -6.0276775939392335).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13, -8.865909796720127).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 16, -9.068920299561901).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 38, -8.895280621487174).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 64, -8.91052926406053).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 113, -7.005418119415695).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 123, -5.658746092410935).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 126, -6.709995859879573).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 11, -8.83261741273718).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, -8.411141261824856).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 37, -8.456438498780713).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 65, -8.78291721822701).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 202, -8.43387168595869).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 117, -10.587507007953134).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 144, -10.140247327125467).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 116, -5.441861317084251).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, -9.4736564401865).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 71, -10.804507126159182).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 84, -10.72752336230278).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 149, -10.818000933087863).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 119, -7.166987576973599).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 86, -9.763952711491346).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 143, -10.746982159931164).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 148, -10.769445317468785).
flight:best_r_action([distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 105).
flight:best_r_action([distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 138).
flight:best_r_action([distance_goal(close), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 215).
flight:best_r_action([distance_goal(close), elevation_error(down), elevation_trend(inc), plane_bank(level)], 213).
flight:best_r_action([distance_goal(close), elevation_error(down), elevation_trend(std), plane_bank(banked)], 208).
flight:best_r_action([distance_goal(close), elevation_error(down), elevation_trend(std), plane_bank(level)], 209).
flight:best_r_action([distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 199).
flight:best_r_action([distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 139).
flight:best_r_action([distance_goal(close), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 220).
flight:best_r_action([distance_goal(close), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 207).
flight:best_r_action([distance_goal(close), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 212).
flight:best_r_action([distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 198).
flight:best_r_action([distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 152).
flight:best_r_action([distance_goal(close), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 211).
flight:best_r_action([distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 205).
flight:best_r_action([distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 124).
flight:best_r_action([distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 210).
flight:best_r_action([distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 188).
flight:best_r_action([distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 204).
flight:best_r_action([distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 17).
flight:best_r_action([distance_goal(close), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 200).
flight:best_r_action([distance_goal(close), elevation_error(up), elevation_trend(dec), plane_bank(level)], 218).
flight:best_r_action([distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 189).
flight:best_r_action([distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41).
flight:best_r_action([distance_goal(close), elevation_error(up), elevation_trend(std), plane_bank(banked)], 219).
flight:best_r_action([distance_goal(close), elevation_error(up), elevation_trend(std), plane_bank(level)], 40).
flight:best_r_action([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 164).
flight:best_r_action([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146).
flight:best_r_action([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 74).
flight:best_r_action([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98).
flight:best_r_action([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 120).
flight:best_r_action([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87).
flight:best_r_action([distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 88).
flight:best_r_action([distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 181).
flight:best_r_action([distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 47).
flight:best_r_action([distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73).
flight:best_r_action([distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 159).
flight:best_r_action([distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 44).
flight:best_r_action([distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 177).
flight:best_r_action([distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 186).
flight:best_r_action([distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96).
flight:best_r_action([distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176).
flight:best_r_action([distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 178).
flight:best_r_action([distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 173).
flight:best_r_action([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24).
flight:best_r_action([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30).
flight:best_r_action([distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27).
flight:best_r_action([distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35).
flight:best_r_action([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25).
flight:best_r_action([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6).
flight:best_r_action([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 153).
flight:best_r_action([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 187).
flight:best_r_action([distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 19).
flight:best_r_action([distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51).
flight:best_r_action([distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20).
flight:best_r_action([distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53).
flight:best_r_action([distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 201).
flight:best_r_action([distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 128).
flight:best_r_action([distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 206).
flight:best_r_action([distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 168).
flight:best_r_action([distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 131).
flight:best_r_action([distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 129).
flight:best_r_action([distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 203).
flight:best_r_action([distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 171).
flight:best_r_action([distance_goal(near), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 216).
flight:best_r_action([distance_goal(near), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 217).
flight:best_r_action([distance_goal(near), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 214).
flight:best_r_action([distance_goal(near), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 194).
flight:best_r_action([distance_goal(near), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 196).
flight:best_r_action([distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 193).
flight:best_r_action([distance_goal(near), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 192).
flight:best_r_action([distance_goal(near), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 197).
flight:best_r_action([distance_goal(near), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 195).
flight:best_r_action([distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 118).
flight:best_r_action([distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14).
flight:best_r_action([distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 115).
flight:best_r_action([distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13).
flight:best_r_action([distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 123).
flight:best_r_action([distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15).
flight:best_r_action([distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 202).
flight:best_r_action([distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 144).
flight:best_r_action([distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 116).
flight:best_r_action([distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39).
flight:best_r_action([distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 119).
flight:best_r_action([distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 86).
