%  Policy learned by pyrelrl for domain module flight: q(RState, Id, Q),
%  q_default(Kind, Q) for pairs never learned, best_r_action(RState, Id).
%  Consult load.pl, then ask relrl:best_action(Module, Kind, State, Id, Moves).
:- dynamic flight:q/3, flight:q_default/2, flight:best_r_action/2.
:- multifile flight:q/3, flight:q_default/2, flight:best_r_action/2.

flight:q_default(al, -1.0).
flight:q_default(el, -1.0).
flight:q([distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 61, 5.587255058354307).
flight:q([distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 22, 10.207649638816363).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 440, 8.526944624382296).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 441, 1.2911426878582413).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 247, 1.9287594974163924).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 165, 10.441365347533266).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 230, 9.609117731169361).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 179, 10.6042999631522).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166, 10.572701611212539).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 235, 8.914879291829973).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 205, 9.487772514723098).
flight:q([distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 245, 0.6312164904419816).
flight:q([distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 4, 3.8584563524902444).
flight:q([distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 19, 0.20202409010129702).
flight:q([distance_goal(close), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 58, 5.9279330540623745).
flight:q([distance_goal(close), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 443, -0.1951968108750869).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 54, 6.890896181805123).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 237, 3.0639244190845973).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 23, 2.395802575250403).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 38, 9.192153731553242).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 444, 1.5066579949226429).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 21, 2.3180557422612282).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 37, -3.7287335748050685).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 246, 1.3097373168343533).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 249, -0.0801390748446734).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 250, 8.493121424813099).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 46, 7.822839265282058).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 223, -0.1284182955337219).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 253, -0.2497611755194749).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 177, 1.9584900077018033).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 451, 8.672403317770295).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 178, 7.371569736874554).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 204, 1.6787235180748032).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 234, 8.28096062257891).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 228, 3.8036512283673387).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 233, 8.343484728985933).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 27, -9.434608228614804).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 28, -9.60444756739569).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 126, -10.770432164287465).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 127, -9.580693906037665).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 184, -9.734260492875809).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 128, -9.549184826658015).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 129, -9.689122738034873).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 186, -9.569469559944872).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 206, -9.617476921047167).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 207, -9.56491088430277).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 29, -9.37503191616966).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 30, -9.556030840422673).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 55, -9.565859023694934).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 185, -9.559799660466217).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 208, -9.556038566029063).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 124, -9.675969835436222).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 196, -9.668136411639473).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 122, -9.792410045888799).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 123, -9.738088249783264).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 216, -10.941455406223792).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 183, -9.667976382088455).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 6, -9.62720801532006).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 47, -9.296231237432783).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 180, -9.541528925848546).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 241, -9.550425518900358).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 242, -9.531015828778145).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 5, -8.756582552793768).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 240, -7.086664999946074).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 24, -9.593032738275115).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 25, -9.526401233323863).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 26, -9.561333669205963).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 130, -9.609208302716777).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 252, -9.547260696874746).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 131, -9.455116736371767).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 125, -9.617631234984783).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 197, -9.69820101447713).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 181, -9.72954364078787).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 182, -9.704322377148214).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 251, -9.739451614194406).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 229, -9.713181960095923).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 360, -9.673572731073673).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(dec)], 342, -2.933423350751373).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(inc)], 344, -4.349927610515617).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(std)], 343, -3.388477937517549).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 276, -7.733755653532118).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 309, -5.809349678948058).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 311, -7.2845919166123).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 365, 0.327282047916048).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 366, -7.741772176527156).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 273, -8.343420622631117).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 274, -7.52030606182075).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 307, -7.540944350851018).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 310, -7.160070289838557).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 345, -4.9873411279827256).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 275, -7.619558910198195).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 277, -7.506767672289256).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 308, -2.0784971875009752).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 312, -6.132722165795265).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 323, -5.587493921629293).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 347, -2.227983132833539).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 270, -5.463352950997774).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 341, -6.416966990900124).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 267, -3.5160682042814773).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 269, 3.954761209163808).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 268, -3.3010748705569135).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 314, -3.014475845335011).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 271, -5.796943500534966).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 272, -5.335686282003537).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 379, -8.066692635071743).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 448, -6.321549414536076).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 315, -3.9130506133638567).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 81, -9.126685590974397).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 188, -9.371634510627263).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 88, -9.011201098267613).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 413, -9.314711190971702).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 82, -9.095640854565739).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 89, -8.981140726439033).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 325, -7.7654941965155055).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 423, -9.030698260747215).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84, -7.673843037256663).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 85, -7.871093373440645).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 63, -9.16910894589569).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 67, -8.675474171618488).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 74, -8.948987800666067).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 146, -7.738967332704941).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 293, -9.221225931136642).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 64, -9.162467976989404).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 65, -8.783384878628459).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 66, -9.21393802927176).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 70, -8.94556679738954).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 144, -9.167820552710182).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1, -7.824736002340855).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 43, -8.756470753682569).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 44, -9.015084981095656).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 62, -9.10001582738859).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 221, -9.107980988709638).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 68, -9.1502509724616).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75, -8.409843169155213).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 79, -9.158296442512336).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 80, -9.168335708046166).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 145, -9.270634000638745).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 76, -8.90208456652559).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 143, -9.051488980070394).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 219, -9.169874637569732).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 220, -9.120146410862104).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 326, -9.174128416175469).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 18, -7.2945931996533675).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 50, -8.38281958938711).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 51, -9.12500385307331).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 69, -8.826780730413672).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 73, -9.107285464314954).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 254, -8.915099875166938).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 255, -8.270372573609862).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 294, -8.890051675629394).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 295, -6.9322483238170305).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 71, -8.9329641956167).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 77, -9.071403963823027).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 78, -8.483935370414558).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 83, -8.864526565799896).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 93, -8.899319481318848).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 72, -8.952530574337231).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 173, -8.24885012892767).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224, -7.275690636309053).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 313, -8.52281174418449).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 374, -9.186199945852959).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 10, -9.180247307623924).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 11, -9.536504129352071).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 132, -9.65369845035126).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 133, -9.43303858043896).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 139, -10.149620668469108).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 15, -9.433245732188029).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 49, -9.439067226088193).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 56, -8.920594824657256).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 135, -9.425152102281611).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 136, -9.439507751833471).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 12, -9.123503905486361).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 13, -9.461279875982996).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 14, -9.48479526876976).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 134, -9.431399229779993).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 217, -9.519142270530807).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 170, -8.508007951625201).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 168, -8.99720603983022).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 169, -8.390522251475998).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 48, -7.933046042563082).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 238, -8.209556079901565).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 317, -4.6422773733468485).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 359, -8.99661741042156).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 411, -8.293349443033655).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 141, -9.364520072211135).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 142, -7.970676864464994).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 172, -9.377832358423968).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 52, -8.406877966904759).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 209, -9.24014258155862).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 210, -9.225654999843464).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 231, -5.368814808038176).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 232, -9.069574991326439).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 7, -8.432754704562742).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 8, -9.178062494734036).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 9, -4.366606553501326).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 35, -8.906566334972712).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 39, -9.099604469733357).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 40, -9.34223498838305).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 41, -9.385095701297914).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 60, -7.712461869091177).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 137, -9.364270110389088).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 140, -9.38245226084549).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 16, -9.414762591591606).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 17, -4.515632183529915).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 53, -8.927781078356572).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 138, -9.228302520114912).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 218, -9.118425987238247).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 171, -6.450175320012688).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 346, -8.212039914821924).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 410, -8.519753757811678).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 422, -8.021460687294722).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 167, -9.33633056128125).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 187, -8.66994959067767).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 211, -6.69413953284286).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 86, -9.179560723496639).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 91, -9.20361338025541).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 87, -8.875865665411093).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 103, -8.715749327999804).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 284, -8.648828676369842).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 298, -8.756273220399986).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 302, -7.715003427893049).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 316, -6.578965411993122).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 102, -8.904438514270504).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 281, -7.797198286215521).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 282, -8.528702994300021).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 329, -8.982173978301722).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 330, -8.805922885506087).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 213, -8.44434461363299).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 278, -8.548137320691854).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 279, -7.393773177930441).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 280, -8.614730283482974).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 283, -8.188315406707146).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 94, -9.115908960636323).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 99, -9.116361852548437).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 104, -9.119380413993932).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 198, -9.081551050243867).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 291, -8.697077467271635).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 100, -8.357937810066542).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 256, -9.05727792411497).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 299, -9.123623996813775).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 324, -9.17579814774821).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 432, -9.24208803947655).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 292, -9.321244453329658).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 327, -9.23580369999187).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 328, -8.71643976707328).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 90, -9.164308661179527).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 95, -9.16647123377145).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 96, -9.08866180989719).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 212, -9.32394604880328).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 92, -9.045766126017188).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 300, -8.424611606009032).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 301, -8.981162098288518).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 189, -8.579482389292092).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 97, -8.746214008455576).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 262, -6.411474400125431).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 285, -8.907515984513052).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 288, -8.944118166975738).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 289, -8.777551378658183).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 98, -8.182061091856404).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 101, -8.873209793334906).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 257, -8.702551225941548).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 286, -9.09416994408603).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 287, -8.989881281150867).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 258, -8.141396234084517).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 259, -9.082804661256024).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 260, -9.018753602568182).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 261, -9.082580537606766).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 290, -8.944500610374355).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 373, -5.74759002886542).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 401, -6.753137904524586).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 402, -3.9231224220865144).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 420, -7.742205464745084).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 445, -7.3091618396012015).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 426, -7.530265045440154).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 447, -4.187615060222784).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 356, -6.165618355408325).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 357, -7.389990368373718).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 358, -7.472562834690317).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 428, -7.393093054139695).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 392, 6.581496832394274).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 434, 0.8599004220639992).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 416, 0.16639105982590457).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 266, -3.661041401832048).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 427, -5.244161771661574).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 446, 6.50336301690078).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 442, -2.1694559124992905).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 394, 5.159579551473426).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 430, 7.675906482402016).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 195, -4.164230758327432).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 214, -8.257006093094054).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 336, -6.695159938662996).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 337, -7.7474724104117065).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 363, -6.603069949994027).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 121, -8.733378309888328).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 193, -7.231205327005063).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 321, -7.674741666634292).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 322, -1.891232812010185).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 339, -8.573259739179976).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 194, -8.461288676210485).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 335, -0.9650662496332643).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 338, -8.711390219807827).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 340, -7.857855158711362).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 364, -7.117882377948311).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 380, -1.8688688388402133).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 306, 4.543491166079598).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 375, -3.457084748765782).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 449, -0.5483082000669957).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 412, 8.869977987148365).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 450, 2.952394809677719).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 119, -3.717509996201435).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 120, 1.3303852379636683).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 361, -4.227922532781788).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 215, 2.3530908300587914).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 395, -3.393457264451727).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 397, -3.0618818006749464).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 396, -2.1619405511275964).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 387, -3.700779441055322).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 418, -0.9007499565742918).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 384, -2.6504680044118447).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 417, -1.7363167079111497).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 158, -2.8994679161480814).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 159, -2.910930386672163).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 174, -3.1182499782943056).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 175, -2.3666912623738967).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 296, -2.8730801591889383).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 150, -2.9856154329694444).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 151, -3.3623366574656273).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 222, -3.238011519149164).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 236, -3.9500842040683066).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 367, -3.252383377075158).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 2, -3.5908982424575684).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36, -2.4295300786965135).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 45, -3.670497979412476).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 243, -3.3846686478233865).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 264, -3.1712036681130122).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 147, -3.3035243718839147).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 176, -1.5533744900547275).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 409, -3.0193354713974747).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 149, -3.4202583342513178).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 304, -2.950290962197641).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 305, -2.0472113843200748).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 376, -3.3751957896882447).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 398, -3.1865969500647973).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 31, 2.7204438916970464).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 57, -3.0666397152319966).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 148, -2.791764195096947).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 263, -3.0331345269180248).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 157, -3.1838227053098187).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 201, -3.6216977929864087).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 388, -2.217851519887974).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 389, -2.7334356716641217).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 152, -3.675790590250474).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 153, -3.5333558274592933).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 154, -3.684170007078002).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 155, -0.9348106410709964).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 200, -3.670865538032506).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 156, -2.8774380447766004).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 225, -2.8984372912411396).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 244, -2.704680941468893).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 421, -1.9760101338193699).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 352, -6.708318015641918).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 353, -5.495313413054895).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 354, -5.39414002292344).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 403, -5.335182472890404).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 425, -5.852682064505228).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 303, -3.5525270748251323).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 405, -5.1140408027042925).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 406, -4.77651763627205).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 407, -4.534920247565685).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 424, -4.564812357779104).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 355, -4.653740501584415).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 404, -5.49296950901428).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 408, -4.819893168743265).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 429, -4.700712931796288).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 438, -4.698271957336041).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 431, -3.5297174220355036).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 385, -3.1207794070495405).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 265, -2.8828374522470206).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 391, 1.4373990154147487).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 419, -3.1752764309832577).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 378, -4.968624022178042).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 415, -3.064143093319556).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 42, -4.473420112547091).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 390, -1.2475425468889716).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 34, -3.7753359019898727).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 349, -4.052296257973577).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 350, 1.8086555705839682).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 351, -3.347897636236152).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 393, -3.959682374451731).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 371, -0.9839260006924969).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 372, -4.831417321778681).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 377, -4.747452031145841).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 433, -5.174930290283476).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 32, 2.7002741431211534).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 33, -2.090786333911322).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 348, -3.826614607802741).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 370, -3.3921851295553216).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 414, -3.897756832317091).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 386, 1.156079443294026).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 399, -3.084877643867717).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 400, 0.4974855312525752).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 435, -3.6684306917976937).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 437, -3.701738755761316).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 436, -0.15962170292745448).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 107, -5.7970430867979434).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 333, -3.7692061722260917).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 381, -4.84264110306951).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 382, -5.537863789333021).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 383, -5.5361085911370855).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 105, -5.201014689478973).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 106, -2.5600261587393067).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 114, -5.922434112742576).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 115, -5.214099099643104).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 192, -4.793104567281122).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 116, -3.9241832986289698).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 331, -4.383609529383343).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 332, -2.82320371939201).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 334, -4.946610804170851).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 362, -4.460555666755921).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 109, -4.891052720714815).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 163, -4.694005561933152).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 190, -4.4943988442805045).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 112, -4.2790763263234455).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 368, -2.066598592042792).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 369, -3.983470426038275).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 226, -5.104827875711888).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 248, -4.3814617946607415).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 110, -2.8302830930870586).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 111, 0.5564451244604033).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 439, -2.354631185503403).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 199, 1.8318126422828627).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 108, -4.855853295760888).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 117, -4.646874422140531).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 118, -4.42894918507749).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 161, -4.356558229175669).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 162, -4.067043962819887).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 113, -4.095724838844749).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 191, -4.582581074632039).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 202, -5.274786685590513).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 203, -4.40441168192884).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 320, -3.6185854959286807).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 160, -4.155145440784496).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 227, -4.243462709621258).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 297, -4.521963893682707).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 318, -4.8612985580179044).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 319, -2.2308331190146453).
flight:best_r_action([distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 61).
flight:best_r_action([distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 22).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 440).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 247).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 165).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 230).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 179).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 166).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 205).
flight:best_r_action([distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 245).
flight:best_r_action([distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 4).
flight:best_r_action([distance_goal(close), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 58).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 54).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 237).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 38).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 444).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 21).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 246).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 250).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 46).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 177).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 451).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 178).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 204).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 234).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 233).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 27).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 128).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 29).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 196).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 123).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 183).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 6).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 47).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 240).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 25).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 252).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 131).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 125).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 182).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 360).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(dec)], 342).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(inc)], 344).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(std)], 343).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 365).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 345).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 308).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 347).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 270).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 341).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 267).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 269).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 268).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 314).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 272).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 315).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 81).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 88).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 82).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 325).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 84).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 85).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 146).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 65).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 1).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 75).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 76).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 18).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 295).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 78).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 224).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 10).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 56).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 12).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 170).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 168).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 169).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 317).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 142).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 231).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 9).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 60).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 17).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 171).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 187).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 211).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 86).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 91).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 87).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 316).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 281).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 279).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 291).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 100).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 328).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 96).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 300).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 189).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 262).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 98).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 258).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 402).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 447).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 356).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 392).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 434).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 416).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 446).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 442).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 394).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 430).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 195).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 322).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 335).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 380).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 306).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 375).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 449).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 412).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 450).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 119).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 120).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 215).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 395).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 397).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 396).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 418).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 384).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 417).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 175).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 150).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 36).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 176).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 305).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 31).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 388).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 155).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 421).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 403).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 303).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 355).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 431).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 385).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 391).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 415).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 390).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 350).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 371).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 32).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 386).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 399).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 400).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 435).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 437).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 436).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 333).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 106).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 332).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 190).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 368).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 248).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 110).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 111).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 199).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 162).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 320).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 319).
flight:q([distance_goal(close), elevation_goal(down)], 17, 10.033454149967318).
flight:q([distance_goal(close), elevation_goal(down)], 23, 12.610576189689453).
flight:q([distance_goal(close), elevation_goal(down)], 28, 10.373087980262895).
flight:q([distance_goal(close), elevation_goal(down)], 29, 15.098762760780444).
flight:q([distance_goal(close), elevation_goal(down)], 34, 12.171695139825937).
flight:q([distance_goal(close), elevation_goal(far_down)], 33, 17.060168287862815).
flight:q([distance_goal(close), elevation_goal(far_up)], 25, 15.820102185102396).
flight:q([distance_goal(close), elevation_goal(in_front)], 6, 8.947432800431487).
flight:q([distance_goal(close), elevation_goal(in_front)], 9, 4.589221266913544).
flight:q([distance_goal(close), elevation_goal(in_front)], 10, 14.900460650977955).
flight:q([distance_goal(close), elevation_goal(in_front)], 13, 9.2651887290572).
flight:q([distance_goal(close), elevation_goal(in_front)], 19, 4.527088554588363).
flight:q([distance_goal(close), elevation_goal(up)], 11, 16.279390046604735).
flight:q([distance_goal(close), elevation_goal(up)], 24, 13.150012919688072).
flight:q([distance_goal(far), elevation_goal(down)], 21, -4.735005841607877).
flight:q([distance_goal(far), elevation_goal(down)], 22, -2.8911989219626246).
flight:q([distance_goal(far), elevation_goal(down)], 26, -1.9583410577015474).
flight:q([distance_goal(far), elevation_goal(down)], 27, -1.7302040389893427).
flight:q([distance_goal(far), elevation_goal(down)], 32, -2.84991614659551).
flight:q([distance_goal(far), elevation_goal(far_down)], 36, -6.085295166089689).
flight:q([distance_goal(far), elevation_goal(far_up)], 40, -3.7285147428367065).
flight:q([distance_goal(far), elevation_goal(far_up)], 41, -8.173271665178262).
flight:q([distance_goal(far), elevation_goal(far_up)], 45, -6.4317541176112725).
flight:q([distance_goal(far), elevation_goal(far_up)], 46, -6.7151607318967725).
flight:q([distance_goal(far), elevation_goal(far_up)], 47, -6.074197891027015).
flight:q([distance_goal(far), elevation_goal(in_front)], 1, -2.0988422845778754).
flight:q([distance_goal(far), elevation_goal(in_front)], 2, -2.1520603361631836).
flight:q([distance_goal(far), elevation_goal(in_front)], 3, -3.940607754144487).
flight:q([distance_goal(far), elevation_goal(in_front)], 7, -3.2870487457290896).
flight:q([distance_goal(far), elevation_goal(in_front)], 12, -3.496959311719663).
flight:q([distance_goal(far), elevation_goal(up)], 15, -2.5124132788136624).
flight:q([distance_goal(far), elevation_goal(up)], 16, -4.378290570898278).
flight:q([distance_goal(far), elevation_goal(up)], 30, -5.302808144777378).
flight:q([distance_goal(far), elevation_goal(up)], 31, -5.0705331133993345).
flight:q([distance_goal(far), elevation_goal(up)], 35, -4.765604381516097).
flight:q([distance_goal(near), elevation_goal(down)], 44, 7.057889882153302).
flight:q([distance_goal(near), elevation_goal(down)], 49, 2.066426071555962).
flight:q([distance_goal(near), elevation_goal(down)], 50, 1.6953259764811694).
flight:q([distance_goal(near), elevation_goal(down)], 51, 2.23543461461636).
flight:q([distance_goal(near), elevation_goal(far_down)], 37, -4.771062808459887).
flight:q([distance_goal(near), elevation_goal(far_down)], 38, -2.7936630906422555).
flight:q([distance_goal(near), elevation_goal(far_down)], 39, 2.9059521360923677).
flight:q([distance_goal(near), elevation_goal(far_down)], 55, -4.706797342471329).
flight:q([distance_goal(near), elevation_goal(far_down)], 56, -4.871748064974011).
flight:q([distance_goal(near), elevation_goal(far_up)], 42, -1.3464015433619336).
flight:q([distance_goal(near), elevation_goal(far_up)], 43, -5.289417343958567).
flight:q([distance_goal(near), elevation_goal(in_front)], 4, 5.097333347994783).
flight:q([distance_goal(near), elevation_goal(in_front)], 5, 6.797035052801549).
flight:q([distance_goal(near), elevation_goal(in_front)], 8, 6.456248797021471).
flight:q([distance_goal(near), elevation_goal(in_front)], 14, 8.847723932578075).
flight:q([distance_goal(near), elevation_goal(in_front)], 18, 6.330099861169764).
flight:q([distance_goal(near), elevation_goal(up)], 20, 3.1653931315451573).
flight:q([distance_goal(near), elevation_goal(up)], 48, -1.9598929078504643).
flight:q([distance_goal(near), elevation_goal(up)], 52, -2.7939749406198633).
flight:q([distance_goal(near), elevation_goal(up)], 53, -3.0304572084542265).
flight:q([distance_goal(near), elevation_goal(up)], 54, -3.1007665863032123).
flight:best_r_action([distance_goal(close), elevation_goal(down)], 29).
flight:best_r_action([distance_goal(close), elevation_goal(far_down)], 33).
flight:best_r_action([distance_goal(close), elevation_goal(far_up)], 25).
flight:best_r_action([distance_goal(close), elevation_goal(in_front)], 10).
flight:best_r_action([distance_goal(close), elevation_goal(up)], 11).
flight:best_r_action([distance_goal(far), elevation_goal(down)], 27).
flight:best_r_action([distance_goal(far), elevation_goal(far_down)], 36).
flight:best_r_action([distance_goal(far), elevation_goal(far_up)], 40).
flight:best_r_action([distance_goal(far), elevation_goal(in_front)], 1).
flight:best_r_action([distance_goal(far), elevation_goal(up)], 15).
flight:best_r_action([distance_goal(near), elevation_goal(down)], 44).
flight:best_r_action([distance_goal(near), elevation_goal(far_down)], 39).
flight:best_r_action([distance_goal(near), elevation_goal(far_up)], 42).
flight:best_r_action([distance_goal(near), elevation_goal(in_front)], 14).
flight:best_r_action([distance_goal(near), elevation_goal(up)], 20).
