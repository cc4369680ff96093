%  Policy learned by pyrelrl for domain module flight: q(RState, Id, Q),
%  q_default(Kind, Q) for pairs never learned, best_r_action(RState, Id).
%  Consult load.pl, then ask relrl:best_action(Module, Kind, State, Id, Moves).
:- dynamic flight:q/3, flight:q_default/2, flight:best_r_action/2.
:- multifile flight:q/3, flight:q_default/2, flight:best_r_action/2.

flight:q_default(al_x, -1.0).
flight:q_default(el_x, -1.0).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(dec)], 200, 2.0).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 21, 1.7000000000000002).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 311, -0.7).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 182, 2.0).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 181, 0.5).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 199, 0.5).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 58, 1.4).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 310, -0.4).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 20, 0.0714285714285714).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 304, -0.3571428571428571).
flight:q([bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 309, 0.2857142857142858).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 204, 1.7142857142857144).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 237, -0.8571428571428572).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 313, -0.8571428571428572).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 205, 2.0).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 236, 2.0).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 48, 1.8695652173913042).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 328, -0.8695652173913043).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 6, 1.3684210526315788).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 7, -0.4473684210526315).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 49, -0.9210526315789473).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 5, 0.9199999999999999).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 254, -0.76).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 255, -0.52).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 327, -0.76).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 334, -0.88).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 106, 1.4).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 115, -0.7).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 118, -0.94).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 156, -0.94).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 228, -0.8200000000000001).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 112, 2.0).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 107, 2.0).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 219, 1.727272727272727).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 226, -0.7272727272727273).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 221, 2.0).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 220, 2.0).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 119, 1.5174825174825175).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 121, -0.7692307692307692).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 124, -0.8741258741258742).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 126, -0.9790209790209791).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 129, -0.8951048951048951).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22, 1.9482758620689653).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 23, -0.9482758620689655).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 120, 1.8888888888888888).
flight:q([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 305, -0.8888888888888888).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 147, 2.0).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 148, 2.0).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 232, 2.0).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 189, 2.0).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 191, 2.0).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 190, 2.0).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 140, -0.045454545454545414).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141, 0.7727272727272727).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 146, -0.8636363636363636).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 198, -0.8636363636363636).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84, 2.0).
flight:q([bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 196, 2.0).
flight:q([bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 75, 2.0).
flight:q([bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 297, 0.5).
flight:q([bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 326, 0.5).
flight:q([bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 44, 2.0).
flight:q([bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 322, 0.5).
flight:q([bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 323, 0.5).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 29, 1.391891891891892).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 30, -0.7162162162162162).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 60, -0.7162162162162162).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 85, -0.9594594594594594).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 59, 1.2641509433962264).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 201, -0.49056603773584906).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 234, -0.8867924528301887).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 289, -0.9433962264150944).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 312, -0.9433962264150944).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 28, 1.5714285714285716).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 314, -0.5714285714285714).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 262, 2.0).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 260, 2.0).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 261, 2.0).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 113, 2.0).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110, 1.3902439024390243).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 117, -0.8048780487804879).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 122, -0.5853658536585367).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 111, 2.0).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 215, 2.0).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 213, 1.75).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 227, -0.75).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 214, 2.0).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 133, 2.0).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 132, 1.8636363636363638).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 288, -0.8636363636363636).
flight:q([bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 151, 2.0).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 194, 2.0).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 195, 2.0).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 137, 2.0).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 135, -0.8235294117647058).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 136, 1.6470588235294117).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 231, -0.8235294117647058).
flight:q([bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 144, 2.0).
flight:q([bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 4, 1.5714285714285716).
flight:q([bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 341, -0.5714285714285714).
flight:q([bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 19, 0.26315789473684204).
flight:q([bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 27, -0.21052631578947367).
flight:q([bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 282, -0.8421052631578947).
flight:q([bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 303, -0.21052631578947367).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 203, -0.6470588235294117).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 209, 0.1470588235294117).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 235, -0.7352941176470589).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 242, -0.11764705882352944).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 292, -0.6470588235294117).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 206, 1.3333333333333335).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 315, -0.5).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 338, -0.8333333333333334).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 293, -0.16000000000000003).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 296, 0.32000000000000006).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 339, -0.28).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 340, -0.88).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 265, -0.08695652173913049).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 266, 0.4347826086956521).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 267, -0.6086956521739131).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 286, -0.8695652173913043).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 287, -0.8695652173913043).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 8, -0.03389830508474578).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 50, -0.5423728813559322).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 67, -0.4915254237288136).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 256, 0.06779661016949157).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 52, 1.302325581395349).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 80, -0.5813953488372092).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 272, -0.7906976744186046).
flight:q([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 333, -0.9302325581395349).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 91, 0.29600000000000004).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 100, -0.06399999999999995).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 114, -0.736).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 157, -0.832).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 158, -0.6639999999999999).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 102, 1.526315789473684).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 252, -0.5578947368421052).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 300, -0.968421052631579).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 92, 0.6125).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 101, -0.578125).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 276, -0.09062499999999996).
flight:q([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 302, -0.94375).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 218, -0.4444444444444444).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 224, -0.2222222222222222).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 225, -0.8888888888888888).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245, 0.11111111111111116).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 246, -0.5555555555555556).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 40, -0.025974025974025983).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 74, 0.09090909090909083).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 210, -0.06493506493506496).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 38, 0.8414634146341464).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 39, 0.012195121951219523).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 89, -0.9390243902439024).
flight:q([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 248, -0.9146341463414634).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 123, 0.13207547169811318).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 152, -0.7735849056603774).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 154, -0.3207547169811321).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 155, -0.5471698113207547).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 184, -0.49056603773584906).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 24, -0.6129032258064516).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 25, -0.5161290322580645).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 70, -0.9516129032258065).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 127, 1.0806451612903225).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 187, -0.41666666666666663).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274, 0.33333333333333326).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 306, 0.0).
flight:q([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 335, -0.9166666666666666).
flight:q([bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 149, 2.0).
flight:q([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 160, -0.2941176470588235).
flight:q([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 171, 0.41176470588235303).
flight:q([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 172, -0.11764705882352944).
flight:q([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 162, 1.1818181818181817).
flight:q([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 279, -0.4545454545454546).
flight:q([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 336, -0.7272727272727273).
flight:q([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 18, 0.6200000000000001).
flight:q([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 71, -0.21999999999999997).
flight:q([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 161, -0.52).
flight:q([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 308, -0.88).
flight:q([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 139, 0.75).
flight:q([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 179, -0.5).
flight:q([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 180, -0.25).
flight:q([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 56, 0.15384615384615374).
flight:q([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57, 0.8461538461538463).
flight:q([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 54, -0.21739130434782605).
flight:q([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 55, 0.9565217391304348).
flight:q([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 173, -0.8695652173913043).
flight:q([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 337, -0.8695652173913043).
flight:q([bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 280, 0.5).
flight:q([bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 281, 0.5).
flight:q([bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 3, 2.0).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 33, -0.7209302325581395).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 34, 0.6744186046511629).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 241, -0.5116279069767442).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 291, -0.4418604651162791).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 207, -0.71875).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 290, -0.0625).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 294, 0.40625).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 316, -0.625).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 35, 1.6052631578947367).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 36, -0.7344497607655502).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 72, -0.8744019138755981).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 88, -0.9964114832535885).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 264, -0.6).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 270, 0.19999999999999996).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 271, 0.19999999999999996).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 332, -0.8).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 9, 0.3999999999999999).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 51, -0.30000000000000004).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 257, -0.30000000000000004).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 284, -0.8).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 10, 1.3016393442622949).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 11, -0.39016393442622954).
flight:q([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 79, -0.9114754098360656).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 90, 0.3448275862068966).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 99, 0.26206896551724146).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 105, -0.7310344827586207).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 298, -0.8758620689655172).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 93, 0.13286713286713292).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94, 0.4055944055944056).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 108, -0.5804195804195804).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 307, -0.958041958041958).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1, 1.614470284237726).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 63, -0.7984496124031008).
flight:q([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 64, -0.8160206718346253).
flight:q([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 217, -0.368421052631579).
flight:q([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 244, 0.736842105263158).
flight:q([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 250, -0.368421052631579).
flight:q([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 76, -0.21999999999999997).
flight:q([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 77, 0.8600000000000001).
flight:q([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 247, -0.64).
flight:q([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37, 1.659477866061294).
flight:q([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 61, -0.8093076049943246).
flight:q([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 73, -0.8501702610669694).
flight:q([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 17, 0.48275862068965525).
flight:q([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 125, -0.4137931034482759).
flight:q([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 183, -0.3793103448275862).
flight:q([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 273, -0.6896551724137931).
flight:q([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26, 0.1785714285714286).
flight:q([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 130, 0.1785714285714286).
flight:q([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 185, -0.3571428571428571).
flight:q([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 12, -0.7654320987654322).
flight:q([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 13, 1.5648148148148149).
flight:q([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 53, -0.7993827160493827).
flight:q([bank_error(level), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 233, 2.0).
flight:q([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 169, -0.5384615384615384).
flight:q([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 170, 1.076923076923077).
flight:q([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 278, -0.5384615384615384).
flight:q([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 163, 0.0714285714285714).
flight:q([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 164, 0.5).
flight:q([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 192, -0.5714285714285714).
flight:q([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2, 1.6313993174061432).
flight:q([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 65, -0.78839590443686).
flight:q([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 66, -0.8464163822525597).
flight:q([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 319, -0.9965870307167235).
flight:q([bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 342, 2.0).
flight:q([bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 145, 2.0).
flight:q([bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 174, 0.0).
flight:q([bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 175, 0.0).
flight:q([bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 176, 0.0).
flight:q([bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 82, -0.4).
flight:q([bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 83, -0.4).
flight:q([bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 178, 0.8).
flight:q([bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 253, 1.4).
flight:q([bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 324, -0.4).
flight:q([bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 62, 2.0).
flight:q([bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 47, 1.25).
flight:q([bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 78, -0.625).
flight:q([bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 325, -0.625).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 31, 0.050000000000000044).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 32, -0.65).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 202, 0.3500000000000001).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 295, -0.75).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 208, -0.2727272727272727).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 238, -0.4545454545454546).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 239, 0.0).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 240, -0.2727272727272727).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 86, 0.3448275862068966).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 87, -0.1724137931034483).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 243, -0.1724137931034483).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 263, 1.0).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 269, -0.19999999999999996).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 331, -0.8).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 258, 0.375).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 259, -0.5).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 283, -0.75).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 285, -0.125).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 268, -0.11764705882352944).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 329, 0.41176470588235303).
flight:q([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 330, -0.2941176470588235).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 98, -0.7567567567567568).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 104, 1.7162162162162162).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 301, -0.9594594594594594).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 95, -0.1707317073170732).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 96, 0.07317073170731714).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 109, -0.7073170731707317).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 116, -0.5609756097560976).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 159, -0.6341463414634146).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 97, 0.6736842105263159).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 103, -0.4473684210526315).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 275, -0.2894736842105263).
flight:q([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 299, -0.9368421052631579).
flight:q([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 216, 1.7692307692307692).
flight:q([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 251, -0.7692307692307692).
flight:q([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 211, -0.368421052631579).
flight:q([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 212, 0.42105263157894735).
flight:q([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 222, -0.5263157894736843).
flight:q([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 229, -0.5263157894736843).
flight:q([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 223, -0.3076923076923077).
flight:q([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 249, 0.26923076923076916).
flight:q([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 317, 0.03846153846153855).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 16, -0.08163265306122447).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 68, -0.020408163265306145).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 81, -0.9693877551020408).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 128, 0.0714285714285714).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 131, -0.43243243243243246).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 134, -0.7567567567567568).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 150, -0.5135135135135135).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 153, 0.1351351351351351).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 186, -0.43243243243243246).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 14, 0.7350746268656716).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 15, 0.14179104477611948).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 69, -0.9552238805970149).
flight:q([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 188, -0.9216417910447761).
flight:q([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 168, 1.25).
flight:q([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 277, -0.25).
flight:q([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 165, 0.7142857142857142).
flight:q([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 166, -0.5714285714285714).
flight:q([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 193, -0.5714285714285714).
flight:q([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 197, -0.5714285714285714).
flight:q([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 45, 0.46341463414634143).
flight:q([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 46, 0.3170731707317074).
flight:q([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 167, -0.8536585365853658).
flight:q([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 318, -0.926829268292683).
flight:q([bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 43, 1.5714285714285716).
flight:q([bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 343, -0.5714285714285714).
flight:q([bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 320, 0.5).
flight:q([bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 321, 0.5).
flight:q([bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 41, -0.47058823529411764).
flight:q([bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 42, 1.4705882352941178).
flight:q([bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 138, 2.0).
flight:q([bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 142, -0.1428571428571429).
flight:q([bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 143, 0.2857142857142858).
flight:q([bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 230, -0.1428571428571429).
flight:q([bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 177, 2.0).
flight:best_r_action([bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(dec)], 200).
flight:best_r_action([bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(inc)], 21).
flight:best_r_action([bank_error(far_left), distance_goal(close), orientation_goal(far_right), plane_rol_trend(std)], 182).
flight:best_r_action([bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(dec)], 181).
flight:best_r_action([bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(inc)], 58).
flight:best_r_action([bank_error(far_left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 309).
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
flight:best_r_action([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 119).
flight:best_r_action([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 22).
flight:best_r_action([bank_error(far_left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 120).
flight:best_r_action([bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(dec)], 147).
flight:best_r_action([bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 148).
flight:best_r_action([bank_error(far_left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(std)], 232).
flight:best_r_action([bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 189).
flight:best_r_action([bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 191).
flight:best_r_action([bank_error(far_left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 190).
flight:best_r_action([bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 141).
flight:best_r_action([bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 84).
flight:best_r_action([bank_error(far_left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 196).
flight:best_r_action([bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(dec)], 75).
flight:best_r_action([bank_error(far_right), distance_goal(close), orientation_goal(far_left), plane_rol_trend(std)], 297).
flight:best_r_action([bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 44).
flight:best_r_action([bank_error(far_right), distance_goal(close), orientation_goal(left), plane_rol_trend(inc)], 322).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 29).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 59).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 28).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 262).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 260).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 261).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 113).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 110).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 111).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 215).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 213).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 214).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 133).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 132).
flight:best_r_action([bank_error(far_right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 151).
flight:best_r_action([bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 194).
flight:best_r_action([bank_error(far_right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 195).
flight:best_r_action([bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 137).
flight:best_r_action([bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 136).
flight:best_r_action([bank_error(far_right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 144).
flight:best_r_action([bank_error(left), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 4).
flight:best_r_action([bank_error(left), distance_goal(close), orientation_goal(right), plane_rol_trend(std)], 19).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 209).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 206).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 296).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 266).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 256).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 52).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 91).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 102).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 92).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 245).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 74).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 38).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 123).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 127).
flight:best_r_action([bank_error(left), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 274).
flight:best_r_action([bank_error(left), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 149).
flight:best_r_action([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 171).
flight:best_r_action([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 162).
flight:best_r_action([bank_error(left), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 18).
flight:best_r_action([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 139).
flight:best_r_action([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 57).
flight:best_r_action([bank_error(left), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 55).
flight:best_r_action([bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(inc)], 280).
flight:best_r_action([bank_error(level), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 3).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 34).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 294).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 35).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 270).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 9).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 10).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 90).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 94).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 1).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 244).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 77).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 37).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 17).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 26).
flight:best_r_action([bank_error(level), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 13).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(far_right), plane_rol_trend(inc)], 233).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 170).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 164).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 2).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 342).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 145).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 174).
flight:best_r_action([bank_error(level), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 178).
flight:best_r_action([bank_error(right), distance_goal(close), orientation_goal(in_front), plane_rol_trend(std)], 253).
flight:best_r_action([bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(dec)], 62).
flight:best_r_action([bank_error(right), distance_goal(close), orientation_goal(left), plane_rol_trend(std)], 47).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(dec)], 202).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(inc)], 239).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(far_left), plane_rol_trend(std)], 86).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(dec)], 263).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(inc)], 258).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(far_right), plane_rol_trend(std)], 329).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(dec)], 104).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(inc)], 96).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(in_front), plane_rol_trend(std)], 97).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(dec)], 216).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(inc)], 212).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(left), plane_rol_trend(std)], 249).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(dec)], 128).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(inc)], 153).
flight:best_r_action([bank_error(right), distance_goal(far), orientation_goal(right), plane_rol_trend(std)], 14).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(dec)], 168).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(inc)], 165).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(in_front), plane_rol_trend(std)], 45).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(dec)], 43).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(inc)], 320).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(left), plane_rol_trend(std)], 42).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(dec)], 138).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(inc)], 143).
flight:best_r_action([bank_error(right), distance_goal(near), orientation_goal(right), plane_rol_trend(std)], 177).
flight:q([distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 105, 2.0).
flight:q([distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 54, 0.4347826086956521).
flight:q([distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 78, -0.34782608695652173).
flight:q([distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 100, -0.4782608695652174).
flight:q([distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 138, -0.6086956521739131).
flight:q([distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 79, -0.33333333333333337).
flight:q([distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 139, 0.33333333333333326).
flight:q([distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 161, -0.33333333333333337).
flight:q([distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 172, -0.6666666666666667).
flight:q([distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 42, 1.7692307692307692).
flight:q([distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 152, -0.7692307692307692).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 82, 0.2857142857142858).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 106, -0.5714285714285714).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 124, -0.1428571428571429).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 191, -0.5714285714285714).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 18, -0.3076923076923077).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 67, -0.7692307692307692).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 83, -0.07692307692307687).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 188, 0.15384615384615374).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 17, 0.09090909090909083).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 66, -0.4545454545454546).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 92, -0.4545454545454546).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 104, -0.7272727272727273).
flight:q([distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 190, -0.4545454545454546).
flight:q([distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 189, 2.0).
flight:q([distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41, 1.6666666666666665).
flight:q([distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 85, -0.8333333333333334).
flight:q([distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 150, -0.9166666666666666).
flight:q([distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 151, -0.9166666666666666).
flight:q([distance_goal(close), elevation_error(up), elevation_trend(std), plane_bank(level)], 40, 2.0).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 56, 0.5).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 58, 0.09090909090909083).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 145, -0.7272727272727273).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 164, -0.9659090909090909).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 180, -0.8977272727272727).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 32, 0.003154574132492094).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 34, 0.050473186119873725).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 62, -0.41324921135646686).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 146, -0.8485804416403786).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 157, -0.7917981072555205).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 48, 0.19178082191780832).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 50, -0.5273972602739726).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 74, -0.8561643835616438).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 121, 0.19178082191780832).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 61, -0.2857142857142857).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 77, -0.13186813186813184).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 98, -0.8791208791208791).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99, 0.2857142857142858).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 165, -0.989010989010989).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 49, 0.15384615384615374).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 59, -0.43956043956043955).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 75, 0.25274725274725274).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 120, -0.967032967032967).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33, 0.2524271844660195).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 60, -0.33009708737864074).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 76, -0.01941747572815533).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 87, -0.970873786407767).
flight:q([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 158, -0.9320388349514563).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 88, 1.0).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 89, 0.0).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 72, -0.4).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 97, 0.19999999999999996).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 134, -0.19999999999999996).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 181, -0.6).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 47, -0.3076923076923077).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 90, 0.3846153846153846).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 136, -0.07692307692307687).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73, 0.5).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 135, -0.25).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 182, -0.625).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 183, -0.625).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 46, -0.25).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 91, -0.25).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 159, 0.5).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 43, -0.21052631578947367).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 44, -0.368421052631579).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 45, -0.21052631578947367).
flight:q([distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 133, -0.21052631578947367).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 69, 1.272727272727273).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 163, -0.7272727272727273).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 177, -0.7272727272727273).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 179, -0.8181818181818181).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 132, 0.19999999999999996).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 174, -0.4).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 175, -0.4).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 186, -0.4).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96, 2.0).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176, 2.0).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 68, 1.75).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 95, -0.8333333333333334).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 178, -0.9166666666666666).
flight:q([distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 173, 2.0).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24, 1.1703800786369594).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 55, -0.4888597640891219).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 111, -0.8191349934469201).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 112, -0.90956749672346).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 125, -0.9528178243774574).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5, 0.20052310374891014).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 9, -0.3251961639058413).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 30, 0.0017436791630340842).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 93, -0.9176111595466434).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 108, -0.9594594594594594).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 26, 0.8196022727272727).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 27, -0.02840909090909094).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 57, -0.7911931818181819).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 7, 0.0183486238532109).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 10, -0.7760633861551293).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 31, -0.09674728940783983).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 35, -0.14804003336113425).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 102, -0.9974979149291076).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25, 1.1130198915009042).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 28, -0.22423146473779387).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 70, -0.8996383363471971).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 110, -0.9891500904159132).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6, 0.18251366120218582).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 8, -0.10273224043715845).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 29, -0.1672131147540984).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 63, -0.9234972677595629).
flight:q([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 109, -0.9890710382513661).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 22, 1.3813559322033897).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 153, -0.7966101694915254).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 154, -0.8813559322033898).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 155, -0.8305084745762712).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 156, -0.8728813559322034).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 2, -0.5).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 52, 1.2916666666666665).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 107, -0.875).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 141, -0.9583333333333334).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 187, -0.9583333333333334).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 19, -0.6446280991735538).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 23, 1.6198347107438016).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 81, -0.9752066115702479).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 4, -0.6190476190476191).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51, 1.0476190476190474).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 80, -0.5714285714285714).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 162, -0.9047619047619048).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 185, -0.9523809523809523).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 20, -0.7612732095490716).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 21, 1.6816976127320955).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 101, -0.9204244031830239).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 1, -0.32352941176470584).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 3, -0.7058823529411764).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53, 0.8529411764705883).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 140, -0.9117647058823529).
flight:q([distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 142, -0.9117647058823529).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 103, 0.10526315789473695).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 128, -0.4473684210526315).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 166, -0.13157894736842102).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 167, -0.6052631578947368).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 184, -0.9210526315789473).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 168, 0.5).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 170, 0.5).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 130, 0.5).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 131, 0.5).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 129, -0.7272727272727273).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 137, 0.09090909090909083).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 160, 0.36363636363636354).
flight:q([distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 169, -0.7272727272727273).
flight:q([distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 171, 2.0).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 118, 0.19999999999999996).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 122, -0.4).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 127, 0.19999999999999996).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 12, -0.11711711711711714).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 14, -0.19819819819819817).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 36, 0.1351351351351351).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 94, -0.9189189189189189).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 147, -0.9009009009009009).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 114, 1.25).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 115, -0.25).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 13, -0.25236593059936907).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 16, -0.09148264984227128).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 38, -0.006309148264984188).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 64, -0.6498422712933754).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 113, 0.41176470588235303).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 123, 0.05882352941176472).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 126, -0.47058823529411764).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 11, -0.0643564356435643).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 15, -0.16089108910891092).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 37, 0.0024752475247524774).
flight:q([distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 65, -0.7772277227722773).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 117, 1.1428571428571428).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 144, -0.1428571428571429).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 116, 2.0).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39, 1.2702702702702702).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 71, -0.5135135135135135).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 84, -0.9189189189189189).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 149, -0.8378378378378378).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 119, 2.0).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 86, 1.1666666666666665).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 143, -0.33333333333333337).
flight:q([distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 148, -0.8333333333333334).
flight:best_r_action([distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 105).
flight:best_r_action([distance_goal(close), elevation_error(down), elevation_trend(dec), plane_bank(level)], 54).
flight:best_r_action([distance_goal(close), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 139).
flight:best_r_action([distance_goal(close), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 42).
flight:best_r_action([distance_goal(close), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 82).
flight:best_r_action([distance_goal(close), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 188).
flight:best_r_action([distance_goal(close), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 17).
flight:best_r_action([distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 189).
flight:best_r_action([distance_goal(close), elevation_error(up), elevation_trend(inc), plane_bank(level)], 41).
flight:best_r_action([distance_goal(close), elevation_error(up), elevation_trend(std), plane_bank(level)], 40).
flight:best_r_action([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(banked)], 56).
flight:best_r_action([distance_goal(far), elevation_error(down), elevation_trend(dec), plane_bank(level)], 34).
flight:best_r_action([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(banked)], 48).
flight:best_r_action([distance_goal(far), elevation_error(down), elevation_trend(inc), plane_bank(level)], 99).
flight:best_r_action([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(banked)], 75).
flight:best_r_action([distance_goal(far), elevation_error(down), elevation_trend(std), plane_bank(level)], 33).
flight:best_r_action([distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(banked)], 88).
flight:best_r_action([distance_goal(far), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 97).
flight:best_r_action([distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(banked)], 90).
flight:best_r_action([distance_goal(far), elevation_error(far_down), elevation_trend(inc), plane_bank(level)], 73).
flight:best_r_action([distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(banked)], 159).
flight:best_r_action([distance_goal(far), elevation_error(far_down), elevation_trend(std), plane_bank(level)], 43).
flight:best_r_action([distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(banked)], 69).
flight:best_r_action([distance_goal(far), elevation_error(far_up), elevation_trend(dec), plane_bank(level)], 132).
flight:best_r_action([distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(banked)], 96).
flight:best_r_action([distance_goal(far), elevation_error(far_up), elevation_trend(inc), plane_bank(level)], 176).
flight:best_r_action([distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(banked)], 68).
flight:best_r_action([distance_goal(far), elevation_error(far_up), elevation_trend(std), plane_bank(level)], 173).
flight:best_r_action([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 24).
flight:best_r_action([distance_goal(far), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 5).
flight:best_r_action([distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 26).
flight:best_r_action([distance_goal(far), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 7).
flight:best_r_action([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 25).
flight:best_r_action([distance_goal(far), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 6).
flight:best_r_action([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(banked)], 22).
flight:best_r_action([distance_goal(far), elevation_error(up), elevation_trend(dec), plane_bank(level)], 52).
flight:best_r_action([distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 23).
flight:best_r_action([distance_goal(far), elevation_error(up), elevation_trend(inc), plane_bank(level)], 51).
flight:best_r_action([distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(banked)], 21).
flight:best_r_action([distance_goal(far), elevation_error(up), elevation_trend(std), plane_bank(level)], 53).
flight:best_r_action([distance_goal(near), elevation_error(down), elevation_trend(dec), plane_bank(level)], 103).
flight:best_r_action([distance_goal(near), elevation_error(down), elevation_trend(inc), plane_bank(level)], 168).
flight:best_r_action([distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(banked)], 130).
flight:best_r_action([distance_goal(near), elevation_error(down), elevation_trend(std), plane_bank(level)], 160).
flight:best_r_action([distance_goal(near), elevation_error(far_down), elevation_trend(dec), plane_bank(level)], 171).
flight:best_r_action([distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(banked)], 118).
flight:best_r_action([distance_goal(near), elevation_error(in_front), elevation_trend(dec), plane_bank(level)], 36).
flight:best_r_action([distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(banked)], 114).
flight:best_r_action([distance_goal(near), elevation_error(in_front), elevation_trend(inc), plane_bank(level)], 38).
flight:best_r_action([distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(banked)], 113).
flight:best_r_action([distance_goal(near), elevation_error(in_front), elevation_trend(std), plane_bank(level)], 37).
flight:best_r_action([distance_goal(near), elevation_error(up), elevation_trend(dec), plane_bank(level)], 117).
flight:best_r_action([distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(banked)], 116).
flight:best_r_action([distance_goal(near), elevation_error(up), elevation_trend(inc), plane_bank(level)], 39).
flight:best_r_action([distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(banked)], 119).
flight:best_r_action([distance_goal(near), elevation_error(up), elevation_trend(std), plane_bank(level)], 86).
