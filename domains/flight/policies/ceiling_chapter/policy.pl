%  Policy learned by pyrelrl for domain module flight: q(RState, Id, Q),
%  q_default(Kind, Q) for pairs never learned, best_r_action(RState, Id).
%  Consult load.pl, then ask relrl:best_action(Module, Kind, State, Id, Moves).
:- dynamic flight:q/3, flight:q_default/2, flight:best_r_action/2.
:- multifile flight:q/3, flight:q_default/2, flight:best_r_action/2.

flight:q_default(al, 0.0).
flight:q_default(el, 0.0).
flight:q([distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 15, 1.0).
flight:q([distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 2, 1.0).
flight:q([distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 8, 1.0).
flight:q([distance_goal(close), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 71, 1.0).
flight:q([distance_goal(close), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 61, 1.0).
flight:q([distance_goal(close), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 69, 1.0).
flight:q([distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 45, 1.0).
flight:q([distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 34, 1.0).
flight:q([distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 39, 1.0).
flight:q([distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 30, 1.0).
flight:q([distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 19, 1.0).
flight:q([distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 25, 1.0).
flight:q([distance_goal(close), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 60, 1.0).
flight:q([distance_goal(close), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 50, 1.0).
flight:q([distance_goal(close), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 51, 1.0).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(dec)], 311, 1.0).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(inc)], 302, 1.0).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(std)], 309, 1.0).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 371, 1.0).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 363, 1.0).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 370, 1.0).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 343, 1.0).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 331, 1.0).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 337, 1.0).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 329, 1.0).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 316, 1.0).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 323, 1.0).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 359, 1.0).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 349, 1.0).
flight:q([distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 351, 1.0).
flight:q([distance_goal(close), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 161, 1.0).
flight:q([distance_goal(close), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 152, 1.0).
flight:q([distance_goal(close), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 158, 1.0).
flight:q([distance_goal(close), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 223, 1.0).
flight:q([distance_goal(close), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 211, 1.0).
flight:q([distance_goal(close), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 218, 1.0).
flight:q([distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 191, 1.0).
flight:q([distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 183, 1.0).
flight:q([distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 189, 1.0).
flight:q([distance_goal(close), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 180, 1.0).
flight:q([distance_goal(close), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 167, 1.0).
flight:q([distance_goal(close), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 173, 1.0).
flight:q([distance_goal(close), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 206, 1.0).
flight:q([distance_goal(close), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 199, 1.0).
flight:q([distance_goal(close), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 204, 1.0).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 87, 1.0).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 76, 1.0).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 85, 1.0).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 148, 1.0).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 140, 1.0).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 141, 1.0).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 120, 1.0).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 109, 1.0).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 113, 1.0).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 103, 1.0).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 95, 1.0).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 97, 1.0).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 131, 1.0).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 125, 1.0).
flight:q([distance_goal(close), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 130, 1.0).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 238, 1.0).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 226, 1.0).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 231, 1.0).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 300, 1.0).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 286, 1.0).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 291, 1.0).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 267, 1.0).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 260, 1.0).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 261, 1.0).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 253, 1.0).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 244, 1.0).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 250, 1.0).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 281, 1.0).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 275, 1.0).
flight:q([distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 277, 1.0).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 764, 1.0).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 752, 1.0).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 758, 1.0).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 822, 1.0).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 814, 1.0).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 818, 1.0).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 792, 1.0).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 783, 1.0).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 786, 1.0).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 780, 1.0).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 768, 1.0).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 773, 1.0).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 810, 1.0).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 797, 1.0).
flight:q([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 803, 1.0).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(dec)], 1065, 1.0).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(inc)], 1054, 1.0).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(std)], 1059, 1.0).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 1125, 1.0).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 1114, 1.0).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 1118, 1.0).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 1094, 1.0).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 1085, 1.0).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 1087, 1.0).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 1079, 1.0).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 1070, 1.0).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 1074, 1.0).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 1110, 1.0).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 1097, 1.0).
flight:q([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 1101, 1.0).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 914, 1.0).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 904, 1.0).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 910, 1.0).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 971, 1.0).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 961, 1.0).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 968, 1.0).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 944, 1.0).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 934, 1.0).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 939, 1.0).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 929, 1.0).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 920, 1.0).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 924, 1.0).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 958, 1.0).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 947, 1.0).
flight:q([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 953, 1.0).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 839, 1.0).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 828, 1.0).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 834, 1.0).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 897, 1.0).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 886, 1.0).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 892, 1.0).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 866, 1.0).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 857, 1.0).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 862, 1.0).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 853, 1.0).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 842, 1.0).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 848, 1.0).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 882, 1.0).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 872, 1.0).
flight:q([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 876, 1.0).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 988, 1.0).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 977, 1.0).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 985, 1.0).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 1049, 1.0).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1036, 1.0).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 1042, 1.0).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1017, 1.0).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 1010, 1.0).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1014, 1.0).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1004, 1.0).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 995, 1.0).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 1000, 1.0).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1035, 1.0).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1025, 1.0).
flight:q([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1030, 1.0).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 388, 1.0).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 378, 1.0).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 383, 1.0).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 446, 1.0).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 440, 1.0).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 444, 1.0).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 419, 1.0).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 410, 1.0).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 411, 1.0).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 404, 1.0).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 392, 1.0).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 396, 1.0).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 431, 1.0).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 425, 1.0).
flight:q([distance_goal(near), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 429, 1.0).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(dec)], 689, 1.0).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(inc)], 678, 1.0).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(std)], 681, 1.0).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 748, 1.0).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 737, 1.0).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 743, 1.0).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 716, 1.0).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 708, 1.0).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 713, 1.0).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 702, 1.0).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 691, 1.0).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 696, 1.0).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 733, 1.0).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 721, 1.0).
flight:q([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 728, 1.0).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 538, 1.0).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 528, 1.0).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 534, 1.0).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 597, 1.0).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 588, 1.0).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 591, 1.0).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 566, 1.0).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 557, 1.0).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 561, 1.0).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 554, 1.0).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 545, 1.0).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 549, 1.0).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 584, 1.0).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 571, 1.0).
flight:q([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 576, 1.0).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 465, 1.0).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 452, 1.0).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 459, 1.0).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 522, 1.0).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 511, 1.0).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 520, 1.0).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 492, 1.0).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 482, 1.0).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 486, 1.0).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 478, 1.0).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 467, 1.0).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472, 1.0).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 508, 1.0).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 496, 1.0).
flight:q([distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 502, 1.0).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 614, 1.0).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 603, 1.0).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 606, 1.0).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 675, 1.0).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 663, 1.0).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 666, 1.0).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 644, 1.0).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 634, 1.0).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 636, 1.0).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 627, 1.0).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 620, 1.0).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 622, 1.0).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 656, 1.0).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 648, 1.0).
flight:q([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 653, 1.0).
flight:best_r_action([distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 15).
flight:best_r_action([distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 2).
flight:best_r_action([distance_goal(close), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 8).
flight:best_r_action([distance_goal(close), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 71).
flight:best_r_action([distance_goal(close), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 61).
flight:best_r_action([distance_goal(close), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 69).
flight:best_r_action([distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 45).
flight:best_r_action([distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 34).
flight:best_r_action([distance_goal(close), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 39).
flight:best_r_action([distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 30).
flight:best_r_action([distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 19).
flight:best_r_action([distance_goal(close), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 25).
flight:best_r_action([distance_goal(close), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 60).
flight:best_r_action([distance_goal(close), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 50).
flight:best_r_action([distance_goal(close), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 51).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(dec)], 311).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(inc)], 302).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(std)], 309).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 371).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 363).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 370).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 343).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 331).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 337).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 329).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 316).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 323).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 359).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 349).
flight:best_r_action([distance_goal(close), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 351).
flight:best_r_action([distance_goal(close), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 161).
flight:best_r_action([distance_goal(close), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 152).
flight:best_r_action([distance_goal(close), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 158).
flight:best_r_action([distance_goal(close), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 223).
flight:best_r_action([distance_goal(close), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 211).
flight:best_r_action([distance_goal(close), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 218).
flight:best_r_action([distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 191).
flight:best_r_action([distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 183).
flight:best_r_action([distance_goal(close), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 189).
flight:best_r_action([distance_goal(close), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 180).
flight:best_r_action([distance_goal(close), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 167).
flight:best_r_action([distance_goal(close), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 173).
flight:best_r_action([distance_goal(close), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 206).
flight:best_r_action([distance_goal(close), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 199).
flight:best_r_action([distance_goal(close), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 204).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 87).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 76).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 85).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 148).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 140).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 141).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 120).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 109).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 113).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 103).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 95).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 97).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 131).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 125).
flight:best_r_action([distance_goal(close), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 130).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 238).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 226).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 231).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 300).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 286).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 291).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 267).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 260).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 261).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 253).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 244).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 250).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 281).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 275).
flight:best_r_action([distance_goal(close), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 277).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 764).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 752).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 758).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 822).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 814).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 818).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 792).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 783).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 786).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 780).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 768).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 773).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 810).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 797).
flight:best_r_action([distance_goal(far), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 803).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(dec)], 1065).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(inc)], 1054).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(std)], 1059).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 1125).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 1114).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 1118).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 1094).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 1085).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 1087).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 1079).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 1070).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 1074).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 1110).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 1097).
flight:best_r_action([distance_goal(far), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 1101).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 914).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 904).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 910).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 971).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 961).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 968).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 944).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 934).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 939).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 929).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 920).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 924).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 958).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 947).
flight:best_r_action([distance_goal(far), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 953).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 839).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 828).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 834).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 897).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 886).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 892).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 866).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 857).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 862).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 853).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 842).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 848).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 882).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 872).
flight:best_r_action([distance_goal(far), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 876).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 988).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 977).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 985).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 1049).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 1036).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 1042).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 1017).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 1010).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 1014).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 1004).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 995).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 1000).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 1035).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 1025).
flight:best_r_action([distance_goal(far), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 1030).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(dec)], 388).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(inc)], 378).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(far_left), plane_rol_trend(std)], 383).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(dec)], 446).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(inc)], 440).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(far_right), plane_rol_trend(std)], 444).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(dec)], 419).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(inc)], 410).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(horizontal), plane_rol_trend(std)], 411).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(dec)], 404).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(inc)], 392).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(left), plane_rol_trend(std)], 396).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(right), plane_rol_trend(dec)], 431).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(right), plane_rol_trend(inc)], 425).
flight:best_r_action([distance_goal(near), orientation_goal(far_left), plane_rol(right), plane_rol_trend(std)], 429).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(dec)], 689).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(inc)], 678).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(far_left), plane_rol_trend(std)], 681).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(dec)], 748).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(inc)], 737).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(far_right), plane_rol_trend(std)], 743).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(dec)], 716).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(inc)], 708).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(horizontal), plane_rol_trend(std)], 713).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(dec)], 702).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(inc)], 691).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(left), plane_rol_trend(std)], 696).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(dec)], 733).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(inc)], 721).
flight:best_r_action([distance_goal(near), orientation_goal(far_right), plane_rol(right), plane_rol_trend(std)], 728).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(dec)], 538).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(inc)], 528).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(far_left), plane_rol_trend(std)], 534).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(dec)], 597).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(inc)], 588).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(far_right), plane_rol_trend(std)], 591).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(dec)], 566).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(inc)], 557).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(horizontal), plane_rol_trend(std)], 561).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(dec)], 554).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(inc)], 545).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(left), plane_rol_trend(std)], 549).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(dec)], 584).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(inc)], 571).
flight:best_r_action([distance_goal(near), orientation_goal(in_front), plane_rol(right), plane_rol_trend(std)], 576).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(dec)], 465).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(inc)], 452).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(far_left), plane_rol_trend(std)], 459).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(far_right), plane_rol_trend(dec)], 522).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(far_right), plane_rol_trend(inc)], 511).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(far_right), plane_rol_trend(std)], 520).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(dec)], 492).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(inc)], 482).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(horizontal), plane_rol_trend(std)], 486).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(dec)], 478).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(inc)], 467).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(left), plane_rol_trend(std)], 472).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(dec)], 508).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(inc)], 496).
flight:best_r_action([distance_goal(near), orientation_goal(left), plane_rol(right), plane_rol_trend(std)], 502).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(far_left), plane_rol_trend(dec)], 614).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(far_left), plane_rol_trend(inc)], 603).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(far_left), plane_rol_trend(std)], 606).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(dec)], 675).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(inc)], 663).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(far_right), plane_rol_trend(std)], 666).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(dec)], 644).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(inc)], 634).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(horizontal), plane_rol_trend(std)], 636).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(dec)], 627).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(inc)], 620).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(left), plane_rol_trend(std)], 622).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(dec)], 656).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(inc)], 648).
flight:best_r_action([distance_goal(near), orientation_goal(right), plane_rol(right), plane_rol_trend(std)], 653).
flight:q([distance_goal(close), elevation_goal(down)], 20, 1.0).
flight:q([distance_goal(close), elevation_goal(far_down)], 25, 1.0).
flight:q([distance_goal(close), elevation_goal(far_up)], 2, 1.0).
flight:q([distance_goal(close), elevation_goal(in_front)], 11, 1.0).
flight:q([distance_goal(close), elevation_goal(up)], 10, 1.0).
flight:q([distance_goal(far), elevation_goal(down)], 66, 1.0).
flight:q([distance_goal(far), elevation_goal(far_down)], 73, 1.0).
flight:q([distance_goal(far), elevation_goal(far_up)], 52, 1.0).
flight:q([distance_goal(far), elevation_goal(in_front)], 64, 1.0).
flight:q([distance_goal(far), elevation_goal(up)], 60, 1.0).
flight:q([distance_goal(near), elevation_goal(down)], 43, 1.0).
flight:q([distance_goal(near), elevation_goal(far_down)], 47, 1.0).
flight:q([distance_goal(near), elevation_goal(far_up)], 27, 1.0).
flight:q([distance_goal(near), elevation_goal(in_front)], 40, 1.0).
flight:q([distance_goal(near), elevation_goal(up)], 35, 1.0).
flight:best_r_action([distance_goal(close), elevation_goal(down)], 20).
flight:best_r_action([distance_goal(close), elevation_goal(far_down)], 25).
flight:best_r_action([distance_goal(close), elevation_goal(far_up)], 2).
flight:best_r_action([distance_goal(close), elevation_goal(in_front)], 11).
flight:best_r_action([distance_goal(close), elevation_goal(up)], 10).
flight:best_r_action([distance_goal(far), elevation_goal(down)], 66).
flight:best_r_action([distance_goal(far), elevation_goal(far_down)], 73).
flight:best_r_action([distance_goal(far), elevation_goal(far_up)], 52).
flight:best_r_action([distance_goal(far), elevation_goal(in_front)], 64).
flight:best_r_action([distance_goal(far), elevation_goal(up)], 60).
flight:best_r_action([distance_goal(near), elevation_goal(down)], 43).
flight:best_r_action([distance_goal(near), elevation_goal(far_down)], 47).
flight:best_r_action([distance_goal(near), elevation_goal(far_up)], 27).
flight:best_r_action([distance_goal(near), elevation_goal(in_front)], 40).
flight:best_r_action([distance_goal(near), elevation_goal(up)], 35).
