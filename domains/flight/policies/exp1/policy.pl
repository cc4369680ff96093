%  Policy learned by pyrelrl for domain module flight: q(RState, Id, Q),
%  q_default(Kind, Q) for pairs never learned, best_r_action(RState, Id).
%  Consult load.pl, then ask relrl:best_action(Module, Kind, State, Id, Moves).
:- dynamic flight:q/3, flight:q_default/2, flight:best_r_action/2.
:- multifile flight:q/3, flight:q_default/2, flight:best_r_action/2.

flight:q_default(al, -1.0).
flight:q_default(el, -1.0).
flight:q([distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 329, 2.2637396821034055).
flight:q([distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 102, 6.668901199910658).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 31, -2.0).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 310, 8.626099524826168).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 198, 6.804045987442328).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 299, -0.9761729659954569).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 328, -2.0).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 61, 2.6848712101182577).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 104, -1.1441804490382752).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 42, 0.02669689189460375).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 307, -0.7592256756726623).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 75, -2.0).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 308, -0.2518592525587453).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 30, -0.06764566237956503).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 303, -0.3437582462452027).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 47, -9.91077839005019).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 48, -9.915775167428516).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 220, -9.935712012735681).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 221, -9.933505730304804).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 254, -9.953410622701671).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 222, -9.803366697718085).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 223, -9.947818381850055).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 256, -9.94519316658512).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 257, -9.942249701853985).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 259, -9.920883528151437).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 49, -9.940185008021245).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 50, -9.944937624194349).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 94, -9.870692360586823).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 111, -9.927950308304933).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 255, -9.934354018449385).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 253, -9.913904272168107).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 251, -9.944986845299596).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 252, -9.939148748038217).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 296, -9.949664417886538).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 297, -9.938865538985679).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 44, -9.834677026362266).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 219, -9.95081701412995).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 43, -7.054099540499905).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 325, -8.532520763471995).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 45, -9.794997310092619).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 46, -9.945675076314233).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 78, -9.7977072903201).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 110, -9.921309242171073).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 218, -9.320085123910719).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 224, -9.013121748234008).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 298, -9.936377522703006).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 258, -9.776054432953014).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 314, -9.541373817788942).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 77, -9.884427018827704).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 76, -9.945610405895838).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 311, -9.943493692645685).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 312, -9.944679292196554).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 93, -9.924442830913714).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(dec)], 360, -9.59734122699437).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(inc)], 345, -9.429149745720448).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(std)], 344, -9.528163654882393).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 278, -9.807514528297348).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 279, -9.810539317219824).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 280, -9.805225086464874).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 281, -9.8100826657992).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 284, -9.815596081892648).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 15, -9.852661875567348).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 68, -9.852651542048092).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 83, -9.846463853621582).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 275, -9.84573306732589).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 276, -9.848148221013334).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 17, -9.857677340903868).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 18, -9.852594751736712).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 106, -9.851448063927984).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 277, -9.85859503238432).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 285, -9.849727915030188).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 353, -9.534709081004742).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 12, -9.268415711854507).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 11, -9.431001313410833).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 272, -9.44220574751915).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 274, -9.4382486302347).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 331, -9.436523148216061).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 65, -9.223367964502023).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 66, -8.739988367573448).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 105, -9.217772630212234).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 282, -9.873111456211397).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 332, -9.8651419910526).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 13, -9.87616937976159).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 14, -9.874830167722203).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 67, -9.881733984094591).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 283, -9.89009909467051).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 294, -9.890338661270823).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 333, -9.886887789758628).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 130, -9.9501316754557).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 137, -9.949846636824962).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 131, -9.924396668433593).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 138, -9.91894955770934).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 133, -9.927186716996928).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 134, -9.930534308741018).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 112, -9.954659348629502).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 116, -9.949488482967055).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 123, -9.95339194219793).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 177, -9.955695979897373).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 205, -9.953890682094398).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 113, -9.95693435042645).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 114, -9.926018305944593).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 115, -9.956666597339607).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 119, -9.957132831575102).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, -9.958462379319089).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 80, -9.95825706587731).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 81, -9.957557548502294).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 206, -9.958210420822528).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 271, -9.951023696748907).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 117, -9.95833173001542).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 124, -9.956995956080277).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 128, -9.957429918182408).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 129, -9.95248397400266).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 245, -9.957602646577849).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 125, -9.959692948801317).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 268, -9.959941144085187).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 269, -9.940378481777811).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 270, -9.960880262216813).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 55, -9.965755547550277).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 99, -9.965005910910207).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 100, -9.965543127414875).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 118, -9.965663239846027).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 122, -9.954404723039902).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 203, -9.954752043546096).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 204, -9.943082651466304).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 120, -9.956561532403988).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 126, -9.957340031317356).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 127, -9.953822092519124).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 132, -9.957606665118155).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 142, -9.95750691444853).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 24, -9.955921884154645).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 86, -9.96076043297849).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 87, -9.958663528171288).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 121, -9.952614456719989).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 230, -9.927470541872859).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 231, -9.929759754221926).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 232, -9.927397652187494).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 234, -9.927323583946727).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 260, -9.931066905225586).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 53, -9.929850873697129).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 96, -9.92970242844292).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 225, -9.93029811963202).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 226, -9.9250233188783).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 261, -9.927740619101654).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 51, -9.929478782642311).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 52, -9.928066706353176).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 95, -9.930954196155431).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 233, -9.932264353892375).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 262, -9.933002325506942).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 352, -9.805600227975372).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 358, -9.869692514758249).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 351, -9.83802626997771).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 239, -9.820098779810285).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 238, -9.860227266438331).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 241, -9.889042601668892).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 246, -9.861372853495698).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 335, -9.878541753694977).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 229, -9.901802291313587).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 240, -9.906656462185053).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 264, -9.905917309783534).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 265, -9.905810613827592).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 266, -9.905457910938246).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 227, -9.895957686171153).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 235, -9.895343297164338).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 236, -9.89853756547937).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 237, -9.899042801442144).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 263, -9.898880357340609).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 54, -9.905709965993312).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 97, -9.902302324307279).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 98, -9.902869521930599).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 228, -9.906824685485017).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 267, -9.900299402564166).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 244, -9.714517393355047).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 242, -9.770680039090609).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 243, -9.800923291190431).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 135, -9.894918498511524).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 140, -9.889354920215082).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 136, -9.8826910648434).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 22, -9.873256149323945).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 84, -9.894039683222573).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 107, -9.90389102117948).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 150, -9.872867180600377).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 295, -9.908495670354172).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 39, -9.908600098972883).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 91, -9.905461948429359).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 92, -9.9066904315827).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 149, -9.907954802486456).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 171, -9.909106252736736).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 19, -9.907010636653647).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 20, -9.910909691102994).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 21, -9.909169728877576).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 168, -9.907993964345067).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 305, -9.911103844675107).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 143, -9.9035551909354).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 147, -9.911275898135127).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 151, -9.845264240896912).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 173, -9.90888394041387).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 176, -9.832538331572483).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 148, -9.889023117996516).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 202, -9.857784673528291).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 139, -9.93163535497435).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 144, -9.924290515756434).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 145, -9.856271561079312).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 141, -9.891188781179931).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 175, -9.846356293426295).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 108, -9.907916267810368).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 146, -9.873116220868882).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 169, -9.904905119792504).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 172, -9.884779801461365).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 174, -9.879204058923785).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 33, -9.917894502177061).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 36, -9.91243433380345).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 38, -9.911873625496373).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 199, -9.912791368771137).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 200, -9.91327504774005).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 23, -9.919476768012446).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 40, -9.915566114685614).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 85, -9.918835825570316).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 170, -9.926146199511159).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 201, -9.901650102259659).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 372, 7.40906676463778).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 371, 6.9155349063476725).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 343, 8.78246542336396).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 362, 8.6148057159894).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 354, -3.4721343585505107).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 350, 8.583533384104129).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 359, 7.23559865679387).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 367, 2.397001869967696).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 363, 4.761872012415402).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 167, -6.94415274913667).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 347, 1.3741314727387777).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 249, 1.1996373308699055).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 349, 1.1028984575789447).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 250, 1.4112842468822067).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 356, 1.3924613571501703).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 357, 2.8386111081177527).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 355, 1.817340381878109).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 165, 0.7835817737494958).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166, -6.130318800177301).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 348, -0.9867221057933341).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 368, -9.454893591812521).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 369, -9.959592891955245).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 370, -3.402153788548237).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 188, -7.2633853911350545).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 189, -7.502969706736095).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 190, -6.801302748839874).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 209, -7.538367857381946).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 286, -7.607122257650746).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 180, -7.0064814841016565).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 181, -7.155320682210633).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 287, -6.978657400251911).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 288, -7.543627373637807).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 5, -7.165547221359937).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 26, -7.321330460394606).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 82, -7.401451759906283).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 191, -7.172009376031108).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 315, -7.097661390971222).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 178, -8.191965246074359).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 210, -5.288056822358478).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 316, -7.715625553683898).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 207, -6.844605730623361).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 317, -6.715870446249094).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 57, -7.799226042687779).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 63, -7.135765055905179).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 101, -7.959213069854615).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 179, -5.15572680065473).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 186, -7.353539430448573).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 187, -6.045321490295301).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 182, -7.8502337791130445).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 183, -6.920156683201154).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 184, -6.996285925854225).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 208, -7.185453330642564).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 212, -6.985558115047376).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 70, -6.9554467093716745).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 88, -6.786397607894363).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 185, -6.759831248744644).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 289, -7.157121214368598).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 340, -2.2181880396530365).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 342, -1.6977190633282038).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 341, -0.8501536028415229).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 338, -1.322781835417918).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 319, -4.442719257497423).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 337, -4.694907323997928).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 60, -5.973620330425419).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 334, -1.8258166302277292).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 318, -8.134725599476631).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 58, -3.932968298719649).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 59, -1.6185904084840494).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 366, -1.2030033706487506).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 364, -4.067392074199731).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 365, -2.909246280642452).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 154, -4.280116711725465).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 152, -4.218494958445517).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 153, -5.195177652806246).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 160, -4.970156145548958).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 161, -3.767885001304656).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 247, -5.295251751101981).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 162, -3.1584590801582193).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 156, -7.137247478993132).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 213, -5.922426547581525).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 214, -5.5190507483020665).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 159, -4.526873103927707).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 192, -5.086327172181036).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 302, -5.925846780258974).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 306, -6.479450431125449).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 157, -6.158006283426125).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 158, -4.5212989750193415).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 211, -4.333233867243254).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 155, -4.245241053127687).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 163, -5.221954747976721).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 164, -5.560844403112272).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 196, -4.194689846892715).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 248, -5.13054160202367).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 73, -5.673758048560902).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 74, -5.509073352755791).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 193, -5.609466308544823).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 194, -5.944374418648014).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 71, -6.212966266533518).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 72, -6.007025165822132).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 195, -5.97287634658198).
flight:best_r_action([distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 329).
flight:best_r_action([distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 102).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 310).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 198).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 299).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 61).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 104).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 42).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 308).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 30).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 47).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 222).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 94).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 253).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 252).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 297).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 44).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 219).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 43).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 45).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 224).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 314).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 77).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 311).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 93).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(dec)], 360).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(inc)], 345).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(std)], 344).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 280).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 275).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 285).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 353).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 12).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 11).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 65).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 66).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 105).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 332).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 14).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 333).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 130).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 137).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 131).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 138).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 133).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 134).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 116).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 114).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 271).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 129).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 269).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 99).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 204).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 127).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 121).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 234).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 226).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 52).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 352).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 358).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 351).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 239).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 238).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 335).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 229).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 235).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 267).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 244).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 242).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 243).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 135).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 140).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 136).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 150).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 91).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 19).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 176).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 148).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 202).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 145).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 141).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 175).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 146).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 38).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 201).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 372).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 371).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 343).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 362).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 354).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 350).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 359).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 367).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 363).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 167).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 347).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 249).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 349).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 250).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 356).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 357).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 355).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 165).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 348).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 368).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 369).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 370).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 190).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 287).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 315).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 210).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 317).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 179).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 187).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 183).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 185).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 340).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 342).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 341).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 338).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 319).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 337).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 334).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 318).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 59).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 366).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 364).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 365).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 154).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 161).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 162).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 214).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 159).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 192).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 157).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 158).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 211).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 196).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 74).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 195).
flight:q([distance_goal(close), elevation_goal(down)], 69, 0.200198490646281).
flight:q([distance_goal(close), elevation_goal(down)], 322, -1.0).
flight:q([distance_goal(close), elevation_goal(far_up)], 330, 8.097383782742401).
flight:q([distance_goal(close), elevation_goal(in_front)], 41, -1.0).
flight:q([distance_goal(close), elevation_goal(up)], 32, 5.114533109264845).
flight:q([distance_goal(close), elevation_goal(up)], 304, -0.08997609558458598).
flight:q([distance_goal(far), elevation_goal(down)], 34, -9.67317315120857).
flight:q([distance_goal(far), elevation_goal(down)], 35, -9.897983323697451).
flight:q([distance_goal(far), elevation_goal(down)], 37, -9.508753455309563).
flight:q([distance_goal(far), elevation_goal(down)], 90, -9.851581996619489).
flight:q([distance_goal(far), elevation_goal(down)], 273, -9.987185455756507).
flight:q([distance_goal(far), elevation_goal(far_down)], 361, -9.969047573741538).
flight:q([distance_goal(far), elevation_goal(far_up)], 346, -9.998631058389789).
flight:q([distance_goal(far), elevation_goal(in_front)], 2, -9.962898873321913).
flight:q([distance_goal(far), elevation_goal(in_front)], 3, -9.23728646339437).
flight:q([distance_goal(far), elevation_goal(in_front)], 4, -9.966007535910203).
flight:q([distance_goal(far), elevation_goal(in_front)], 16, -9.06657401172849).
flight:q([distance_goal(far), elevation_goal(in_front)], 89, -9.963507510004446).
flight:q([distance_goal(far), elevation_goal(up)], 62, -9.999678613933375).
flight:q([distance_goal(far), elevation_goal(up)], 103, -9.999680155578423).
flight:q([distance_goal(far), elevation_goal(up)], 313, -9.999682724907421).
flight:q([distance_goal(far), elevation_goal(up)], 324, -9.999676030454328).
flight:q([distance_goal(far), elevation_goal(up)], 326, -9.99967181587578).
flight:q([distance_goal(near), elevation_goal(down)], 320, -7.933330517258836).
flight:q([distance_goal(near), elevation_goal(far_up)], 339, -9.934690800890783).
flight:q([distance_goal(near), elevation_goal(in_front)], 6, -8.611336644543783).
flight:q([distance_goal(near), elevation_goal(in_front)], 7, -8.769349845605866).
flight:q([distance_goal(near), elevation_goal(in_front)], 25, -8.805104825887124).
flight:q([distance_goal(near), elevation_goal(in_front)], 56, -8.891853260419825).
flight:q([distance_goal(near), elevation_goal(in_front)], 301, -8.597993651602467).
flight:q([distance_goal(near), elevation_goal(up)], 336, -5.98634052500024).
flight:best_r_action([distance_goal(close), elevation_goal(down)], 69).
flight:best_r_action([distance_goal(close), elevation_goal(far_up)], 330).
flight:best_r_action([distance_goal(close), elevation_goal(in_front)], 41).
flight:best_r_action([distance_goal(close), elevation_goal(up)], 32).
flight:best_r_action([distance_goal(far), elevation_goal(down)], 37).
flight:best_r_action([distance_goal(far), elevation_goal(far_down)], 361).
flight:best_r_action([distance_goal(far), elevation_goal(far_up)], 346).
flight:best_r_action([distance_goal(far), elevation_goal(in_front)], 16).
flight:best_r_action([distance_goal(far), elevation_goal(up)], 326).
flight:best_r_action([distance_goal(near), elevation_goal(down)], 320).
flight:best_r_action([distance_goal(near), elevation_goal(far_up)], 339).
flight:best_r_action([distance_goal(near), elevation_goal(in_front)], 301).
flight:best_r_action([distance_goal(near), elevation_goal(up)], 336).
