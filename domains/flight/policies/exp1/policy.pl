%  Policy learned by pyrelrl for domain module flight: q(RState, Id, Q),
%  q_default(Kind, Q) for pairs never learned, best_r_action(RState, Id).
%  Consult load.pl, then ask relrl:best_action(Module, Kind, State, Id, Moves).
:- dynamic flight:q/3, flight:q_default/2, flight:best_r_action/2.
:- multifile flight:q/3, flight:q_default/2, flight:best_r_action/2.

flight:q_default(al, -1.0).
flight:q_default(el, -1.0).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 247, 0.1285103611847062).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 165, 0.20189146836813895).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 230, -0.11646791062180747).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166, 0.2016435105796701).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 205, -0.11666875643046726).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 27, -9.92942340660895).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 28, -9.72948887684487).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 126, -9.387197006896848).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 127, -9.892396254343561).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 184, -9.669768035749948).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 128, -9.875188370597836).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 129, -9.929817099565184).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 186, -9.9613627373242).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 206, -9.929746953567673).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 207, -9.932074263088534).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 29, -9.946087553999446).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 30, -9.94635614167172).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 55, -9.947783165260631).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 185, -9.914713275251678).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 208, -9.947063928992778).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 124, -9.827596393544699).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 196, -9.925260371703052).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 122, -9.96933992786367).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 123, -9.89052087959326).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 216, -9.958258342447625).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 183, -9.86058220442287).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 6, -9.737308787786663).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 47, -9.859367349658108).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 180, -9.962423042648098).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 241, -9.911009290444364).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 242, -9.920837261312162).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 5, -8.608964332116201).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 240, -9.817399918966752).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 24, -9.815916413247388).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 25, -9.869627516965677).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 26, -9.914321571424049).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 130, -9.826954638804327).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 252, -9.940572360954468).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 131, -9.776752471323578).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 125, -9.806373122432605).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 197, -9.877919928426016).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 181, -9.957226082230271).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 182, -9.88685960237262).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 251, -9.973080483960292).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 229, -9.925598005167895).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(dec)], 269, -9.777752736362272).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(inc)], 271, -9.52534818058165).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(std)], 270, -9.718879107175246).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 260, -9.826275826875786).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 258, -9.007738318156198).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 259, -8.855305220782512).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 264, -9.762080498973754).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 256, -9.545367560175906).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 265, -9.596212014418514).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 266, -9.758802422824097).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 255, -9.31944243487449).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 267, -9.614374050996329).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 261, -9.835577434955667).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 257, -9.192973977909764).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 262, -9.772273071910323).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 81, -9.99526169437471).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 188, -9.992148224097384).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 88, -9.992842183616112).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 82, -9.991103870176515).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 89, -9.932733502571105).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84, -9.951803670272401).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 85, -9.938041775494291).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 63, -9.986430396727144).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 67, -9.780220695170573).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 74, -9.986830542353484).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 146, -9.98609143879683).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 64, -9.985761211667212).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 65, -9.985839246763955).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 66, -9.978713484215373).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 70, -9.985834330523637).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 144, -9.984592730137187).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, -9.986266741710907).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 43, -9.980964073769535).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 44, -9.984123902279451).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 62, -9.983568155041011).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 221, -9.975244790250562).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 68, -9.990758005720407).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, -9.990507795313137).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 79, -9.991052392593929).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 80, -9.990858141315622).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 145, -9.990517961336018).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 76, -9.990343002098534).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 143, -9.98532470994169).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 219, -9.990247490378957).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 220, -9.990217328778819).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 18, -9.991688793971914).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 50, -9.991697070044244).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 51, -9.991713955664009).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 69, -9.991251325561986).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 73, -9.851663101250928).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 71, -9.986755891510631).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 77, -9.975265407357881).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 78, -9.986392233759734).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 83, -9.986688810354845).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 93, -9.96587014751456).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 72, -9.97959092647884).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 173, -9.982791267400852).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, -9.986864683902759).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 10, -9.985922558216437).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 11, -9.986232235659234).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 132, -9.985935479630195).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 133, -9.986281241941008).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 139, -9.992111861762531).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 15, -9.978080520291236).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 49, -9.978757559706395).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 56, -9.991040869843266).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 135, -9.983844013647264).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 136, -9.97872997419423).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 12, -9.992192782046157).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 13, -9.987846459266898).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 14, -9.987570243153149).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 134, -9.986703836447932).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 217, -9.988099197419453).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 170, -9.983215416342862).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 168, -9.976474618419667).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 169, -9.984557512473362).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 48, -9.934391386912157).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 238, -9.966316326931805).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 141, -9.649250591234756).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 142, -9.96360656188678).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 172, -9.87031007301605).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 52, -9.954368898455323).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 209, -9.922370042769261).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 210, -9.51864745270231).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 231, -9.972563435060648).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 232, -9.53130963437732).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 7, -9.968820189165896).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 8, -9.952368339921714).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 9, -9.9486540878695).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 35, -9.989946306532854).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 39, -9.900951857185937).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 40, -9.970429711095091).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 41, -9.970021484842656).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 60, -9.940646999493605).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 137, -9.961641860052083).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 140, -9.814151800702259).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 16, -9.969601068146803).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 17, -9.957789670977444).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 53, -9.954011263116469).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 138, -9.97235159984117).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 218, -9.862134518567856).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 171, -9.974296226227331).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 167, -9.988252107540928).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 187, -10.001784540897631).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 211, -9.983897890081607).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 86, -9.982132621606684).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 91, -9.961125184534328).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 87, -9.97542975080769).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 103, -9.985500897816024).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 102, -9.948834422066572).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 213, -9.98734148942123).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 94, -9.985405864065179).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 99, -9.984786419006252).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 104, -9.984189153577345).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 198, -9.971979509565058).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 100, -9.745501513497775).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 254, -9.884536450340148).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 90, -9.96715491862772).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 95, -9.983149025371581).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 96, -9.951869079995397).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 212, -9.983942287007636).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 92, -9.85012973961234).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 189, -9.939720591347136).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 97, -9.980933973819761).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 98, -9.851852918919104).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 101, -9.85073194428623).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 263, -9.959118079489317).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 195, -9.630946546602777).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 214, -9.54533354160037).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 121, -9.824425666139952).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 193, -9.676096142928408).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 194, -9.55759569506554).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 276, -5.2399797416474545).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 274, -7.387374860961438).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 277, -3.7321243929024024).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 275, -3.426337066463756).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 273, -2.287551649352433).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 272, -2.377720391866307).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 119, -9.074056581794729).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 120, -9.064174362219807).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 215, -8.826947496289014).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 158, -5.897040126696974).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 159, -5.920612017570099).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 174, -6.018288827058228).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 175, -6.074711041360356).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 150, -7.172736054403045).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 151, -7.048716607087706).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 222, -7.034781398881606).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 236, -7.032204342867447).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2, -5.823194877649156).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, -5.4589155343487095).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 45, -5.672428354880813).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 243, -5.6334735616538145).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 147, -7.304709048622353).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 176, -7.1351853121824504).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 149, -8.471122926817728).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 31, -7.6453519839949635).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 57, -7.7003443880151865).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 148, -7.727597570625229).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 157, -7.117459016051715).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 201, -6.959315263148018).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 152, -7.5903820837932505).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 153, -7.571977146536483).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 154, -7.5629983094915305).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 155, -7.737295275038567).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 200, -7.9228288701265335).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 156, -7.2958405293543205).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 225, -7.407389141204149).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 244, -7.38277378173262).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 42, -7.229366884741539).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 34, -9.88201005711595).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 32, -10.305769225807849).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 33, -10.276409418075351).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 278, -7.600080162984492).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 268, -8.21643603411047).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 279, -8.372009445140465).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 107, -8.28761143732825).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 105, -8.817711656712543).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 106, -7.744139452482886).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 114, -8.622864078708007).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 115, -8.618246283709325).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 192, -8.726387506396646).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 116, -6.97278435426571).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 109, -6.870425322808605).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 163, -7.987791786613206).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 190, -8.445600897924882).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 112, -7.730588651804169).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 226, -7.6527897010289525).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 248, -8.587326633765404).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 110, -8.126219884769013).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 111, -7.907654070148636).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 199, -7.879525317463411).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 108, -7.5341525541919605).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 117, -8.471094280034764).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 118, -8.469794926888916).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 161, -7.582495553841256).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 162, -8.458381483720233).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 113, -8.928155414014693).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 191, -8.968839686027007).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 202, -8.189381779012995).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 203, -8.58044012296969).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 160, -8.299416077292843).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 227, -8.38722771731087).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 247).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 165).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 230).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 205).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 126).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 128).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 185).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 124).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 123).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 183).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 6).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 47).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 5).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 24).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 130).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 131).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 125).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 182).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 229).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(dec)], 269).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(inc)], 271).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(std)], 270).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 260).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 258).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 259).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 264).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 256).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 265).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 266).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 255).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 267).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 261).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 257).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 262).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 188).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 88).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 82).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 89).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 85).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 67).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 66).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 221).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 143).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 69).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 73).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 93).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 72).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 10).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 15).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 134).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 170).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 168).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 169).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 48).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 141).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 210).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 39).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 140).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 218).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 171).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 167).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 211).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 86).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 91).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 87).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 103).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 102).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 213).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 198).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 100).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 254).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 96).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 92).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 189).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 97).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 101).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 263).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 214).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 193).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 194).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 276).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 274).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 277).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 275).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 273).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 272).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 119).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 120).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 215).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 158).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 236).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 176).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 149).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 31).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 201).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 154).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 156).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 42).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 34).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 33).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 278).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 268).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 279).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 107).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 106).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 116).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 109).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 112).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 226).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 110).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 111).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 199).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 108).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 202).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 160).
flight:q([distance_goal(close), elevation_goal(far_up)], 25, 1.125800215492519).
flight:q([distance_goal(close), elevation_goal(up)], 11, 0.11937422837718697).
flight:q([distance_goal(far), elevation_goal(down)], 21, -9.997049448997485).
flight:q([distance_goal(far), elevation_goal(down)], 22, -9.997081690151981).
flight:q([distance_goal(far), elevation_goal(down)], 26, -9.99707984005382).
flight:q([distance_goal(far), elevation_goal(down)], 27, -9.997008002558106).
flight:q([distance_goal(far), elevation_goal(down)], 32, -9.997222129274155).
flight:q([distance_goal(far), elevation_goal(far_down)], 38, -9.97490604982148).
flight:q([distance_goal(far), elevation_goal(far_up)], 37, -9.099998608407041).
flight:q([distance_goal(far), elevation_goal(in_front)], 1, -9.999773671249976).
flight:q([distance_goal(far), elevation_goal(in_front)], 2, -9.999832658551176).
flight:q([distance_goal(far), elevation_goal(in_front)], 3, -9.999781680812836).
flight:q([distance_goal(far), elevation_goal(in_front)], 7, -9.999872992261027).
flight:q([distance_goal(far), elevation_goal(in_front)], 12, -9.999851069223874).
flight:q([distance_goal(far), elevation_goal(up)], 15, -9.897315665014103).
flight:q([distance_goal(far), elevation_goal(up)], 16, -9.976210728095293).
flight:q([distance_goal(far), elevation_goal(up)], 30, -9.99975210312752).
flight:q([distance_goal(far), elevation_goal(up)], 31, -9.963941742960378).
flight:q([distance_goal(far), elevation_goal(up)], 35, -9.999885905788686).
flight:q([distance_goal(near), elevation_goal(far_up)], 36, -9.094364629083149).
flight:q([distance_goal(near), elevation_goal(in_front)], 4, -7.511124481969214).
flight:q([distance_goal(near), elevation_goal(in_front)], 5, -7.2252750461483).
flight:q([distance_goal(near), elevation_goal(in_front)], 8, -7.513012980214898).
flight:q([distance_goal(near), elevation_goal(in_front)], 14, -5.656344351456075).
flight:q([distance_goal(near), elevation_goal(in_front)], 18, -6.369322284173487).
flight:q([distance_goal(near), elevation_goal(up)], 20, -8.388217335741249).
flight:best_r_action([distance_goal(close), elevation_goal(far_up)], 25).
flight:best_r_action([distance_goal(close), elevation_goal(up)], 11).
flight:best_r_action([distance_goal(far), elevation_goal(down)], 27).
flight:best_r_action([distance_goal(far), elevation_goal(far_down)], 38).
flight:best_r_action([distance_goal(far), elevation_goal(far_up)], 37).
flight:best_r_action([distance_goal(far), elevation_goal(in_front)], 1).
flight:best_r_action([distance_goal(far), elevation_goal(up)], 15).
flight:best_r_action([distance_goal(near), elevation_goal(far_up)], 36).
flight:best_r_action([distance_goal(near), elevation_goal(in_front)], 14).
flight:best_r_action([distance_goal(near), elevation_goal(up)], 20).
