%  Policy learned by pyrelrl for domain module krk.
%  q(RState, Id, Q) and best_r_action(RState, Id); consult after rules.pl and
%  learned.pl, then ask relrl:best_action(Domain, Kind, State, Id, Moves).
:- dynamic krk:q/3, krk:best_r_action/2.
:- multifile krk:q/3, krk:best_r_action/2.

krk:q([bk_edge(centre), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1445, -22.5).
krk:q([bk_edge(centre), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 372, -16.25).
krk:q([bk_edge(centre), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1117, -28.75).
krk:q([bk_edge(centre), box(box(4, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1528, -41.25).
krk:q([bk_edge(centre), box(box(4, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1797, -53.75).
krk:q([bk_edge(centre), box(box(4, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2128, -53.75).
krk:q([bk_edge(centre), box(box(4, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1193, -18.333333333333336).
krk:q([bk_edge(centre), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4334, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4480, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 304, -48.425925925925924).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 305, -44.67741935483871).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 306, -41.04838709677419).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 356, -42.14285714285714).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 358, -49.583333333333336).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 677, -54.84126984126984).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 991, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1014, -55.33898305084746).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1304, -58.828125).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1588, -53.75).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2091, -55.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2337, -59.285714285714285).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2583, -59.56140350877193).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2722, -58.529411764705884).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2953, -58.91304347826087).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3490, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3650, -57.916666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3676, -59.074074074074076).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3726, -57.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4043, -56.875).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4049, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 199, -50.625).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 492, -36.785714285714285).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 853, -53.75).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 949, -49.285714285714285).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1490, -46.53846153846154).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1614, -41.25).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2020, -55.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2066, -56.42857142857143).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2259, -56.42857142857143).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2495, -58.07692307692308).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2544, -55.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2939, -58.214285714285715).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3248, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3651, -56.875).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3858, -56.875).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3869, -56.42857142857143).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3947, -56.875).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 911, -15.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 3868, -55.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 4459, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 905, -22.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2065, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2220, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3023, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3533, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4044, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1042, -22.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4379, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 380, -16.25).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 834, -53.75).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 989, -52.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1003, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1189, -35.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1571, -39.16666666666667).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1652, -49.285714285714285).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1905, -57.72727272727273).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2015, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2212, -57.72727272727273).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2237, -56.42857142857143).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3162, -55.833333333333336).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3164, -53.75).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3814, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3927, -53.75).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 906, -16.25).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 4460, -53.75).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1586, -22.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2092, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2239, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3719, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3875, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1298, -28.75).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1387, -22.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1966, -53.75).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2488, -53.75).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2956, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3249, -53.75).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3323, -53.75).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3943, -53.75).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1148, -35.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1563, -35.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3055, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3288, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3647, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4096, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 836, -22.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2261, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3828, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3944, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 303, -54.53125).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 403, -37.34375).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 625, -53.75).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 923, -54.354838709677416).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 924, -53.75).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1207, -44.09090909090909).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1552, -55.833333333333336).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1598, -56.09375).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2655, -55.833333333333336).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3099, -53.75).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3419, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4109, -58.333333333333336).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4112, -55.833333333333336).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4113, -55.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4176, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4181, -58.333333333333336).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4248, -59.074074074074076).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4642, -58.86363636363637).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4689, -53.75).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 355, -35.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 402, -39.16666666666667).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1428, -35.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2727, -56.42857142857143).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2954, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3117, -56.42857142857143).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3163, -55.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3381, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3382, -57.22222222222222).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4101, -55.833333333333336).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4634, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 319, -18.333333333333336).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 4663, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 712, -22.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 3420, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 4543, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1587, -22.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3296, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3379, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 393, -42.14285714285714).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 747, -52.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 814, -35.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1309, -22.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1346, -35.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1427, -22.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1962, -57.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2126, -56.875).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2336, -57.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3096, -53.75).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3161, -57.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3294, -57.22222222222222).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3548, -55.833333333333336).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4377, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1692, -22.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2617, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1303, -22.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1310, -22.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1582, -22.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2229, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2262, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2316, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4378, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 990, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1308, -52.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1337, -37.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1596, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1633, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1774, -57.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2187, -53.75).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2311, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3809, -57.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4009, -56.42857142857143).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 302, -35.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1051, -35.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3377, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3926, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4197, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4199, -51.666666666666664).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1638, -22.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 4576, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1195, -22.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 948, -22.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1038, -41.25).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1041, -35.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1396, -50.625).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2189, -55.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2940, -57.22222222222222).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4102, -56.42857142857143).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4108, -56.875).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4259, -57.22222222222222).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1522, -22.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4310, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 846, -22.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2887, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1271, -22.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1385, -35.0).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3951, -47.5).
krk:q([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 36, -10.167785234899327).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1821, -59.83221476510067).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2111, -59.83221476510067).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2434, -59.83221476510067).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2791, -59.83221476510067).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2844, -59.83221476510067).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3319, -59.83221476510067).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3713, -59.83221476510067).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3815, -59.83221476510067).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 45, -46.458333333333336).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 147, -42.29166666666667).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1141, -40.20833333333333).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 2059, -58.958333333333336).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3618, -58.958333333333336).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 957, -37.5).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1249, -49.285714285714285).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1382, -47.5).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1481, -42.14285714285714).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2425, -57.5).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2990, -56.42857142857143).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3472, -56.42857142857143).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3689, -57.5).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3760, -57.5).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 99, -12.777777777777779).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2027, -57.22222222222222).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2097, -57.22222222222222).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2623, -57.22222222222222).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 52, -38.62903225806451).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 255, -31.370967741935484).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1900, -59.596774193548384).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2077, -59.596774193548384).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2431, -59.596774193548384).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2432, -59.596774193548384).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2491, -59.596774193548384).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2771, -59.596774193548384).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2860, -59.596774193548384).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3558, -59.596774193548384).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3685, -59.596774193548384).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3866, -59.596774193548384).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 495, -22.5).
krk:q([bk_edge(corner), box(box(1, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 18, -11.0).
krk:q([bk_edge(corner), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1769, -59.0).
krk:q([bk_edge(corner), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2173, -59.0).
krk:q([bk_edge(corner), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2517, -59.0).
krk:q([bk_edge(corner), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2563, -59.0).
krk:q([bk_edge(corner), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3411, -59.0).
krk:q([bk_edge(corner), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1180, -22.5).
krk:q([bk_edge(corner), box(box(1, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1617, -22.5).
krk:q([bk_edge(corner), box(box(1, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4345, -47.5).
krk:q([bk_edge(corner), box(box(1, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1537, -22.5).
krk:q([bk_edge(corner), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1016, -35.0).
krk:q([bk_edge(corner), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1720, -35.0).
krk:q([bk_edge(corner), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2562, -47.5).
krk:q([bk_edge(corner), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3283, -51.666666666666664).
krk:q([bk_edge(corner), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4408, -51.666666666666664).
krk:q([bk_edge(corner), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 177, -10.454545454545453).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1739, -59.54545454545455).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2331, -59.54545454545455).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2778, -59.54545454545455).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2885, -59.54545454545455).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3037, -59.54545454545455).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3126, -59.54545454545455).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3627, -59.54545454545455).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3998, -59.54545454545455).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1288, -22.5).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 118, -10.78125).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2145, -59.21875).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2419, -59.21875).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2423, -59.21875).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3793, -59.21875).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3993, -59.21875).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 4714, -59.21875).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1718, -22.5).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3255, -47.5).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 762, -28.75).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1124, -41.25).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3125, -53.75).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 270, -24.583333333333336).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1169, -45.416666666666664).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2108, -57.916666666666664).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2882, -57.916666666666664).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 917, -23.888888888888886).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1027, -39.16666666666667).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1112, -35.0).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1455, -46.53846153846154).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1837, -51.666666666666664).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3131, -57.22222222222222).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3562, -57.22222222222222).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4407, -57.916666666666664).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 453, -18.333333333333336).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 274, -51.666666666666664).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 461, -46.111111111111114).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 656, -16.25).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1126, -51.666666666666664).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1321, -51.666666666666664).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1585, -49.583333333333336).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1590, -51.666666666666664).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4077, -57.916666666666664).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4533, -57.916666666666664).
krk:q([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 81, -10.088652482269502).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1747, -59.9113475177305).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1779, -59.9113475177305).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1819, -59.803149606299215).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1864, -59.9113475177305).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1876, -59.9113475177305).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1887, -59.9113475177305).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2010, -59.885844748858446).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2360, -59.9113475177305).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2506, -59.9113475177305).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2608, -59.9113475177305).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2692, -59.9113475177305).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3029, -59.9113475177305).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1301, -22.5).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4, -10.555555555555557).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2463, -59.44444444444444).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3412, -59.44444444444444).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3414, -59.44444444444444).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3554, -58.91304347826087).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3702, -59.44444444444444).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3904, -59.44444444444444).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1664, -22.5).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 745, -41.25).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 859, -35.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1409, -22.5).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4492, -53.75).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 194, -10.735294117647058).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2357, -59.193548387096776).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2358, -58.611111111111114).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2839, -59.26470588235294).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3521, -58.214285714285715).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1123, -18.333333333333336).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2185, -51.666666666666664).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3284, -51.666666666666664).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 301, -22.5).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1468, -35.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1469, -35.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2, -13.57142857142857).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 561, -22.5).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1365, -35.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1442, -35.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1804, -51.666666666666664).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 126, -27.045454545454547).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 810, -53.26923076923077).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 922, -25.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1098, -22.5).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1218, -51.666666666666664).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1239, -55.588235294117645).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1355, -53.18181818181818).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1505, -54.23076923076923).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3130, -59.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4346, -59.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1095, -22.5).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 365, -18.333333333333336).
krk:q([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 107, -12.272727272727273).
krk:q([bk_edge(corner), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1953, -57.72727272727273).
krk:q([bk_edge(corner), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3572, -57.72727272727273).
krk:q([bk_edge(corner), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4143, -57.72727272727273).
krk:q([bk_edge(corner), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 438, -12.5).
krk:q([bk_edge(corner), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1054, -35.0).
krk:q([bk_edge(corner), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1248, -35.0).
krk:q([bk_edge(corner), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3834, -55.0).
krk:q([bk_edge(corner), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1245, -22.5).
krk:q([bk_edge(corner), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2673, -47.5).
krk:q([bk_edge(corner), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4384, -47.5).
krk:q([bk_edge(corner), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4399, -47.5).
krk:q([bk_edge(corner), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1370, -22.5).
krk:q([bk_edge(corner), box(box(2, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1213, -35.0).
krk:q([bk_edge(corner), box(box(2, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1475, -22.5).
krk:q([bk_edge(corner), box(box(2, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 20, -10.657894736842103).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2110, -59.3421052631579).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2529, -59.3421052631579).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2773, -59.3421052631579).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3005, -59.3421052631579).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 4267, -59.3421052631579).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 64, -11.92307692307692).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2821, -58.07692307692308).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 78, -11.92307692307692).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3059, -58.07692307692308).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 236, -39.6875).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 347, -45.9375).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1009, -42.8125).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1753, -58.4375).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2492, -58.4375).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 591, -22.5).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4272, -47.5).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 685, -35.0).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1364, -35.0).
krk:q([bk_edge(corner), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 120, -10.543478260869563).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2772, -59.45652173913044).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3175, -59.45652173913044).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3781, -59.45652173913044).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4266, -59.45652173913044).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 389, -11.388888888888886).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2846, -58.611111111111114).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3176, -58.611111111111114).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3222, -58.611111111111114).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4061, -58.611111111111114).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 794, -11.785714285714285).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3514, -58.214285714285715).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 34, -43.035714285714285).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 76, -41.25).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 529, -44.82142857142857).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2030, -59.107142857142854).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2524, -59.107142857142854).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3223, -59.107142857142854).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3933, -59.107142857142854).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1395, -22.5).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 417, -35.0).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1422, -35.0).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1353, -18.333333333333336).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3668, -51.666666666666664).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1679, -22.5).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3745, -47.5).
krk:q([bk_edge(corner), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 6, -10.235849056603776).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1877, -59.764150943396224).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1907, -59.61538461538461).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2307, -59.764150943396224).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2916, -59.764150943396224).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3440, -59.666666666666664).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3555, -59.764150943396224).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3725, -59.764150943396224).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3766, -59.764150943396224).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3910, -59.764150943396224).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3914, -59.764150943396224).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4270, -59.764150943396224).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 91, -10.423728813559322).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1935, -59.57627118644068).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2451, -59.57627118644068).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2453, -59.390243902439025).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3825, -59.57627118644068).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4233, -59.57627118644068).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 447, -10.833333333333336).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2344, -58.958333333333336).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2871, -59.166666666666664).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3335, -59.166666666666664).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3881, -59.166666666666664).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 105, -41.875).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 123, -46.041666666666664).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 436, -41.875).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1944, -59.666666666666664).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1973, -59.791666666666664).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2271, -59.791666666666664).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2272, -59.791666666666664).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2402, -59.791666666666664).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2573, -59.791666666666664).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2581, -59.791666666666664).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2605, -59.791666666666664).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2704, -59.791666666666664).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2862, -59.791666666666664).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3140, -59.791666666666664).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 759, -22.5).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1485, -22.5).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1130, -35.0).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1343, -35.0).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1002, -22.5).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4520, -47.5).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 772, -47.5).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1025, -22.5).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 886, -22.5).
krk:q([bk_edge(corner), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1553, -15.0).
krk:q([bk_edge(corner), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 508, -22.5).
krk:q([bk_edge(corner), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(3, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1561, -22.5).
krk:q([bk_edge(corner), box(box(3, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1175, -18.333333333333336).
krk:q([bk_edge(corner), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2505, -51.666666666666664).
krk:q([bk_edge(corner), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4167, -51.666666666666664).
krk:q([bk_edge(corner), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1623, -22.5).
krk:q([bk_edge(corner), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1029, -22.5).
krk:q([bk_edge(corner), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1275, -22.5).
krk:q([bk_edge(corner), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 777, -22.5).
krk:q([bk_edge(corner), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 673, -25.0).
krk:q([bk_edge(corner), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 795, -22.5).
krk:q([bk_edge(corner), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1107, -47.5).
krk:q([bk_edge(corner), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 609, -12.272727272727273).
krk:q([bk_edge(corner), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2161, -57.72727272727273).
krk:q([bk_edge(corner), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 657, -22.5).
krk:q([bk_edge(corner), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1727, -22.5).
krk:q([bk_edge(corner), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1631, -22.5).
krk:q([bk_edge(corner), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 337, -35.0).
krk:q([bk_edge(corner), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1560, -35.0).
krk:q([bk_edge(corner), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4164, -51.666666666666664).
krk:q([bk_edge(corner), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 485, -18.333333333333336).
krk:q([bk_edge(corner), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 410, -14.166666666666664).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3206, -55.833333333333336).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4082, -55.833333333333336).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 276, -18.333333333333336).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1902, -51.666666666666664).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1040, -16.25).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 534, -18.333333333333336).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1949, -51.666666666666664).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2802, -51.666666666666664).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1322, -22.5).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1060, -15.0).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4397, -53.75).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 803, -41.25).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 953, -35.0).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 983, -35.0).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1805, -53.75).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 124, -35.0).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1121, -18.333333333333336).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1236, -39.16666666666667).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1487, -45.0).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3515, -56.42857142857143).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4560, -47.5).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 499, -22.5).
krk:q([bk_edge(corner), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 148, -38.84615384615385).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 809, -50.38461538461539).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 958, -50.38461538461539).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1241, -46.53846153846154).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4298, -58.07692307692308).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 53, -10.543478260869563).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1844, -59.45652173913044).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2442, -59.45652173913044).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2622, -59.45652173913044).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2697, -59.45652173913044).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2926, -59.45652173913044).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3930, -59.45652173913044).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 136, -10.657894736842103).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 1845, -59.3421052631579).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 1959, -59.3421052631579).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 2433, -59.3421052631579).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 4569, -59.3421052631579).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 35, -10.43103448275862).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1055, -18.333333333333336).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1866, -59.56140350877193).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2380, -59.56140350877193).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2854, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3436, -59.56896551724138).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3483, -59.57627118644068).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3573, -59.56896551724138).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3588, -59.583333333333336).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3610, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3741, -59.56140350877193).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4226, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 858, -47.5).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1026, -53.18181818181818).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1232, -23.888888888888886).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1371, -35.0).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4347, -57.72727272727273).
krk:q([bk_edge(edge), box(box(1, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 340, -16.25).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1767, -53.75).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2078, -53.75).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2406, -53.75).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1182, -22.5).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1768, -47.5).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2561, -47.5).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4288, -47.5).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4297, -47.5).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 533, -49.285714285714285).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 789, -49.285714285714285).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1001, -42.14285714285714).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1319, -42.14285714285714).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3156, -56.42857142857143).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3437, -56.42857142857143).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 812, -18.333333333333336).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2205, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2503, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2777, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3200, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4022, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 141, -45.49382716049383).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 324, -54.135802469135804).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 399, -54.135802469135804).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 513, -55.37037037037037).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 608, -49.81481481481482).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 642, -54.135802469135804).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 788, -56.60493827160494).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1264, -58.45679012345679).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1829, -59.69135802469136).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2502, -59.69135802469136).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2865, -59.69135802469136).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3938, -59.69135802469136).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4031, -59.69135802469136).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1181, -22.5).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 532, -22.5).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2359, -47.5).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 1000, -15.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 3638, -55.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 140, -10.324675324675326).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 339, -57.756410256410255).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1111, -59.03846153846154).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1776, -59.69135802469136).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1974, -59.675324675324674).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2393, -59.666666666666664).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2837, -59.666666666666664).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3094, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3626, -59.675324675324674).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4419, -55.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 17, -11.041666666666664).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2049, -58.958333333333336).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3104, -58.958333333333336).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3229, -58.958333333333336).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3899, -58.958333333333336).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 262, -52.1875).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 776, -39.6875).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 811, -52.1875).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 999, -49.0625).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1628, -22.5).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1683, -52.1875).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1770, -58.529411764705884).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2670, -58.4375).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4021, -58.529411764705884).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1616, -22.5).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 338, -28.75).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1276, -22.5).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4354, -47.5).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1406, -35.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1460, -22.5).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1524, -41.25).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4358, -53.75).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1538, -22.5).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4708, -47.5).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1459, -28.75).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1562, -35.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 363, -41.25).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 739, -22.5).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4301, -53.75).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4320, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 175, -10.714285714285715).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1856, -59.285714285714285).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1870, -59.285714285714285).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2046, -59.285714285714285).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3585, -59.285714285714285).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4039, -59.285714285714285).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4447, -59.285714285714285).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 176, -10.641025641025642).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 845, -18.333333333333336).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1838, -59.390243902439025).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3124, -59.35897435897436).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3254, -59.35897435897436).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3256, -59.35897435897436).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3316, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4006, -59.35897435897436).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 178, -10.454545454545453).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1915, -59.54545454545455).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2927, -59.54545454545455).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4033, -59.54545454545455).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 131, -27.045454545454547).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 159, -45.22727272727273).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1284, -18.333333333333336).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1544, -56.59090909090909).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1885, -58.958333333333336).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2482, -58.86363636363637).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2932, -58.86363636363637).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4349, -58.958333333333336).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 409, -42.8125).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 484, -52.1875).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 617, -45.9375).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1067, -52.1875).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1653, -55.3125).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1709, -55.3125).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2554, -58.4375).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2577, -58.4375).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2579, -58.4375).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2848, -58.4375).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3341, -58.4375).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4287, -58.4375).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 223, -25.909090909090907).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 881, -28.75).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1274, -41.25).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2880, -56.875).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4579, -57.72727272727273).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4591, -57.72727272727273).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 186, -24.743589743589745).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 408, -45.256410256410255).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1976, -59.35897435897436).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2329, -59.35897435897436).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2606, -59.35897435897436).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3109, -59.35897435897436).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3371, -59.35897435897436).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3589, -59.35897435897436).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4580, -59.35897435897436).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 117, -10.833333333333336).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3183, -59.166666666666664).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3691, -59.166666666666664).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3794, -59.166666666666664).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3795, -59.166666666666664).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4296, -59.166666666666664).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 675, -15.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1154, -49.285714285714285).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1672, -49.285714285714285).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 2009, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3318, -56.42857142857143).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 746, -30.454545454545453).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 779, -30.833333333333332).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1155, -39.16666666666667).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1289, -54.23076923076923).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2552, -56.42857142857143).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3784, -58.07692307692308).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4235, -57.916666666666664).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4712, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 483, -15.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 1977, -55.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 4364, -55.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 185, -13.289473684210527).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 370, -21.363636363636367).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 687, -58.25581395348837).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2153, -59.26470588235294).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2330, -59.30555555555556).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2740, -59.26470588235294).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3351, -53.75).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3639, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3715, -56.42857142857143).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4359, -56.875).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 116, -11.785714285714285).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 462, -39.16666666666667).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 761, -47.5).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 786, -47.5).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1717, -47.5).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2686, -58.214285714285715).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3154, -55.833333333333336).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3616, -55.833333333333336).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4237, -55.833333333333336).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4365, -55.833333333333336).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 168, -52.26190476190476).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 283, -52.26190476190476).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 369, -52.26190476190476).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 482, -53.45238095238095).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 520, -52.61363636363636).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 661, -18.333333333333336).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 760, -53.45238095238095).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 947, -51.07142857142857).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1941, -59.43181818181818).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2936, -59.43181818181818).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2958, -59.404761904761905).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4201, -59.43181818181818).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 844, -18.333333333333336).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1835, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 184, -12.777777777777779).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 556, -21.363636363636367).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 674, -50.38461538461539).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2647, -47.5).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2959, -58.68421052631579).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4075, -47.5).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4510, -47.5).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 1220, -22.5).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 47, -28.75).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 286, -22.5).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1978, -47.5).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 269, -12.083333333333336).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2723, -57.916666666666664).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3306, -57.916666666666664).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4074, -57.916666666666664).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4581, -57.916666666666664).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 889, -18.333333333333336).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1871, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4042, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4254, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 796, -35.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1028, -35.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1403, -22.5).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4694, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 125, -40.35714285714286).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 451, -36.785714285714285).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 452, -35.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1647, -53.18181818181818).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1694, -54.23076923076923).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1725, -41.25).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2618, -58.4375).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3768, -58.333333333333336).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3845, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4302, -58.07692307692308).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 557, -18.333333333333336).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1279, -35.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1454, -35.0).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2858, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1179, -22.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2551, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 1665, -22.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 80, -10.202702702702702).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 963, -22.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1746, -59.932432432432435).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1778, -59.71264367816092).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1780, -59.91438356164384).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1827, -59.932432432432435).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1886, -59.89224137931034).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2090, -59.932432432432435).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2343, -59.932432432432435).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2350, -59.92977528089887).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2441, -59.932432432432435).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2539, -59.80769230769231).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2656, -59.77272727272727).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2669, -59.8046875).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2855, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3233, -59.89224137931034).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3442, -59.89224137931034).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3849, -59.907407407407405).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4034, -58.333333333333336).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4160, -59.71264367816092).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4171, -59.81884057971015).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4236, -59.8046875).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4497, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 51, -10.735294117647058).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2103, -59.26470588235294).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2192, -59.26470588235294).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2412, -59.26470588235294).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3405, -59.26470588235294).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 611, -11.785714285714285).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1816, -58.214285714285715).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2408, -58.214285714285715).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2409, -58.214285714285715).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3157, -58.214285714285715).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4535, -57.916666666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 253, -10.641025641025642).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1636, -22.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1848, -59.35897435897436).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1891, -59.35897435897436).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2457, -59.35897435897436).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2700, -57.72727272727273).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3232, -59.35897435897436).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3353, -59.35897435897436).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4023, -59.166666666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4175, -59.35897435897436).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1533, -22.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2146, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3778, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4223, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4528, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1447, -22.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3567, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 648, -22.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1516, -18.333333333333336).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3958, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 82, -10.088652482269502).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1875, -59.9113475177305).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2225, -59.9113475177305).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2332, -59.9113475177305).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2443, -59.9113475177305).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2549, -59.9113475177305).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2553, -59.9113475177305).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2699, -59.9113475177305).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3155, -59.9113475177305).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3239, -59.9113475177305).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3337, -59.803149606299215).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3652, -59.885844748858446).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 598, -22.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3006, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 174, -44.09090909090909).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 285, -39.16666666666667).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 473, -35.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 500, -36.785714285714285).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1151, -50.625).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1426, -57.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1484, -53.75).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1820, -59.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2074, -59.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2193, -59.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2560, -58.214285714285715).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2746, -59.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2775, -59.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3127, -57.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3860, -59.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4173, -56.42857142857143).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1656, -18.333333333333336).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4418, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4685, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 577, -49.0625).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 862, -41.66666666666667).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1228, -39.6875).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1359, -55.3125).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1808, -58.4375).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1809, -58.4375).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1817, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 289, -14.464285714285715).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1654, -18.333333333333336).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2401, -59.107142857142854).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3913, -59.107142857142854).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4091, -56.42857142857143).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4386, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1659, -41.25).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1660, -41.25).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1729, -35.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4678, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 1655, -22.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3, -10.833333333333336).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3722, -59.166666666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3846, -59.166666666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3847, -59.166666666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 538, -11.785714285714285).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3235, -58.214285714285715).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3279, -58.214285714285715).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4376, -57.72727272727273).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 689, -18.333333333333336).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1408, -35.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1574, -45.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3716, -55.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 50, -19.87179487179487).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 173, -53.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 252, -49.285714285714285).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 311, -55.023148148148145).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 423, -58.67424242424242).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 610, -35.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 667, -59.054054054054056).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 740, -55.258620689655174).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 758, -59.50657894736842).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1225, -57.41379310344828).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1287, -56.951219512195124).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1728, -22.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1777, -59.883720930232556).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1781, -55.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1849, -59.88425925925926).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2104, -59.871134020618555).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2159, -59.88425925925926).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2410, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3074, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3338, -58.68421052631579).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3339, -58.68421052631579).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3373, -59.48979591836735).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3422, -53.75).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3686, -59.13793103448276).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3772, -59.871134020618555).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4562, -58.611111111111114).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 343, -45.81081081081081).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 558, -55.39473684210526).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 576, -38.67647058823529).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 658, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 822, -31.153846153846153).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1815, -55.833333333333336).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2244, -59.21875).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2340, -59.32432432432432).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2370, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2749, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2803, -55.833333333333336).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3520, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4344, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 537, -16.25).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 888, -22.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 964, -35.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2550, -53.75).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3236, -53.75).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 649, -15.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1573, -35.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1608, -35.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2411, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2856, -56.42857142857143).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3654, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3848, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4089, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4295, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1063, -35.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1733, -35.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2461, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 536, -22.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 851, -35.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 961, -41.25).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1532, -41.25).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3189, -53.75).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 655, -22.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 867, -35.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1330, -35.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3408, -53.75).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 449, -21.25).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 524, -42.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1407, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1979, -57.916666666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 2349, -58.75).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3129, -58.75).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4599, -58.4375).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 49, -16.540697674418603).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 422, -49.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 637, -57.050561797752806).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 688, -51.964285714285715).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 720, -27.857142857142854).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1064, -59.35897435897436).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1415, -59.49324324324324).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1836, -59.72826086956522).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1980, -59.76190476190476).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2093, -59.854651162790695).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2348, -57.22222222222222).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2509, -59.76635514018692).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2532, -59.854651162790695).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2540, -59.85294117647059).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3421, -57.916666666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3967, -59.8502994011976).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4507, -58.91304347826087).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4553, -59.32432432432432).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 636, -16.25).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 4303, -53.75).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 48, -21.363636363636367).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 183, -45.22727272727273).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 251, -39.76190476190476).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 666, -49.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1255, -45.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1803, -56.42857142857143).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1863, -59.13793103448276).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2541, -55.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3282, -58.07692307692308).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4214, -58.80952380952381).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 721, -16.25).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 722, -22.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1096, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2649, -53.75).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2919, -56.875).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4597, -53.75).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 275, -12.777777777777779).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1622, -22.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2696, -57.22222222222222).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3278, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3352, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3911, -55.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 719, -18.333333333333336).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 802, -41.25).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 4654, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 288, -18.333333333333336).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 287, -25.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 954, -45.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 181, -45.15625).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 182, -28.333333333333332).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 364, -35.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 744, -57.093023255813954).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1254, -51.07142857142857).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1256, -54.565217391304344).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4461, -59.107142857142854).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4502, -59.404761904761905).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 180, -55.37037037037037).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 191, -55.921052631578945).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 192, -23.578680203045685).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 298, -55.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 299, -41.97674418604652).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 522, -22.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 540, -55.588235294117645).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 773, -55.40816326530612).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 921, -59.55621301775148).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1094, -18.333333333333336).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1237, -59.257425742574256).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1621, -41.25).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1862, -59.63768115942029).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1898, -59.85549132947977).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2877, -59.861111111111114).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3397, -59.8502994011976).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3785, -59.87244897959184).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4398, -59.479166666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4486, -58.214285714285715).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4706, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 818, -16.25).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 1049, -45.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 4453, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 193, -47.06896551724138).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 297, -26.25).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 594, -45.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 861, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 908, -53.75).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 916, -57.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1048, -38.125).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1253, -50.625).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1402, -45.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1744, -51.666666666666664).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2948, -58.958333333333336).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1, -16.25).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 523, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 562, -16.25).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 887, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1099, -45.0).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1122, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1456, -47.5).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2399, -56.42857142857143).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3561, -57.22222222222222).
krk:q([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 44, -35.0).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 242, -35.0).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1883, -59.46808510638298).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1914, -59.46808510638298).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3403, -59.46808510638298).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3559, -59.46808510638298).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 98, -31.666666666666668).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 956, -38.33333333333333).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1901, -58.333333333333336).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2917, -58.333333333333336).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2972, -58.333333333333336).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3349, -58.333333333333336).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3711, -58.333333333333336).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 939, -12.777777777777779).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3159, -57.22222222222222).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3788, -57.22222222222222).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1053, -30.833333333333332).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1214, -39.16666666666667).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1569, -41.25).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1606, -28.75).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2548, -53.75).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2621, -53.75).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2853, -53.75).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3500, -53.75).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3851, -53.75).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1476, -22.5).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1305, -45.0).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1306, -35.0).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1605, -41.25).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1716, -22.5).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2096, -55.0).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2674, -51.666666666666664).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 943, -35.0).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1100, -35.0).
krk:q([bk_edge(edge), box(box(2, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1010, -39.16666666666667).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1338, -39.16666666666667).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1413, -47.5).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1861, -55.833333333333336).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 63, -11.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 334, -39.16666666666667).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 791, -30.833333333333332).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2527, -55.833333333333336).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2996, -55.833333333333336).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2999, -55.833333333333336).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3792, -59.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3879, -59.166666666666664).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3902, -55.833333333333336).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4137, -59.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4142, -59.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4210, -59.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4234, -55.833333333333336).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 96, -33.484848484848484).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 261, -36.515151515151516).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2056, -59.24242424242424).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2057, -59.24242424242424).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2671, -59.24242424242424).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2967, -59.24242424242424).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3327, -59.24242424242424).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3508, -59.24242424242424).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3782, -59.24242424242424).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4003, -59.24242424242424).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 65, -11.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3091, -59.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3571, -59.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4291, -59.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 348, -45.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 852, -45.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1106, -35.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 250, -12.083333333333336).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1755, -57.916666666666664).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 16, -11.136363636363633).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2449, -58.86363636363637).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3215, -58.86363636363637).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3449, -58.86363636363637).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3989, -58.86363636363637).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1707, -22.5).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3981, -47.5).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 322, -33.4375).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 470, -35.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 729, -45.9375).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1080, -29.444444444444443).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1261, -47.5).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1335, -48.333333333333336).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2155, -58.333333333333336).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2568, -58.958333333333336).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2788, -58.333333333333336).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3001, -51.666666666666664).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3258, -58.611111111111114).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3660, -58.4375).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4216, -57.72727272727273).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4710, -47.5).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 14, -11.041666666666664).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 32, -39.861111111111114).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 294, -30.13888888888889).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1832, -59.57627118644068).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2106, -58.958333333333336).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2207, -59.57627118644068).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2708, -59.30555555555556).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3003, -59.30555555555556).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3028, -59.57627118644068).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3035, -58.958333333333336).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3334, -59.30555555555556).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3773, -58.958333333333336).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3806, -59.30555555555556).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3898, -58.958333333333336).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3972, -58.958333333333336).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4156, -58.958333333333336).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4205, -59.57627118644068).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4370, -59.30555555555556).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1332, -22.5).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 2678, -47.5).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3273, -47.5).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 765, -42.14285714285714).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 998, -45.416666666666664).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1177, -22.5).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1230, -38.125).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1244, -47.5).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1438, -49.285714285714285).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1833, -56.42857142857143).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1859, -57.916666666666664).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3181, -57.22222222222222).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3476, -57.916666666666664).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3679, -47.5).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3936, -53.75).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3987, -47.5).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1008, -22.5).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4394, -47.5).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 93, -19.375).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 764, -50.625).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3362, -47.5).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4356, -55.833333333333336).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4631, -51.666666666666664).
krk:q([bk_edge(edge), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 77, -53.18181818181818).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 992, -44.09090909090909).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1128, -53.18181818181818).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1362, -35.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 249, -52.1875).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 919, -31.153846153846153).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1068, -38.84615384615385).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1278, -41.25).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1740, -58.4375).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3142, -58.4375).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3172, -58.4375).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4147, -58.07692307692308).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 388, -10.925925925925924).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2223, -59.074074074074076).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2396, -59.074074074074076).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2850, -59.074074074074076).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3221, -59.074074074074076).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3322, -59.074074074074076).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3372, -59.074074074074076).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 4146, -59.074074074074076).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 4238, -59.074074074074076).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 4265, -59.074074074074076).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 130, -35.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 229, -35.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 248, -35.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3197, -56.42857142857143).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3543, -56.42857142857143).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3764, -56.42857142857143).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 167, -10.625).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2732, -59.375).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2934, -59.375).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3112, -59.375).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3120, -59.375).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3179, -59.375).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3751, -59.375).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 530, -39.54545454545455).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 895, -47.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1149, -47.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1423, -22.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1684, -52.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2031, -47.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2421, -47.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2424, -47.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3816, -57.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 390, -11.25).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 467, -12.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1952, -58.75).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2921, -58.75).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3010, -58.75).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4209, -57.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 115, -12.272727272727273).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2711, -57.72727272727273).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3631, -57.72727272727273).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 864, -41.25).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 894, -28.75).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3137, -57.916666666666664).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3758, -57.916666666666664).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3797, -57.916666666666664).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1384, -22.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 61, -37.173913043478265).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 129, -45.869565217391305).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 386, -45.869565217391305).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2033, -58.91304347826087).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2034, -58.91304347826087).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3757, -58.91304347826087).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4157, -58.91304347826087).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4383, -58.91304347826087).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 619, -16.25).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 465, -16.25).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1018, -35.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1283, -39.16666666666667).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1391, -22.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1521, -41.25).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2468, -57.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3044, -57.72727272727273).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3599, -57.22222222222222).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3787, -56.875).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4417, -47.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4532, -53.75).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 222, -12.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 631, -32.05882352941177).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 873, -37.94117647058823).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1798, -58.529411764705884).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1800, -58.529411764705884).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1813, -59.03846153846154).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1824, -59.03846153846154).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1968, -59.03846153846154).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2305, -59.03846153846154).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2598, -58.529411764705884).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2767, -59.03846153846154).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2797, -57.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1680, -22.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1219, -22.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 2576, -47.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 228, -28.75).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 771, -41.25).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2497, -47.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3241, -53.75).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3734, -53.75).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 273, -32.05882352941177).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 696, -37.94117647058823).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2590, -58.529411764705884).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2644, -58.529411764705884).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3305, -58.529411764705884).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4202, -58.529411764705884).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1579, -22.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 2417, -47.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 212, -50.27777777777778).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 890, -43.75).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 944, -35.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1082, -35.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1153, -56.25).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1519, -55.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1540, -50.38461538461539).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1580, -22.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3769, -58.611111111111114).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4438, -47.5).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 416, -30.833333333333332).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 891, -44.375).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 982, -39.16666666666667).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2645, -56.875).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4424, -56.875).
krk:q([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 90, -10.154320987654323).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 437, -53.75).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 446, -54.75806451612903).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 457, -48.06818181818182).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 548, -54.88636363636364).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 550, -55.34313725490196).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 793, -49.20454545454545).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1906, -59.77064220183486).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2345, -59.8780487804878).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2387, -59.8780487804878).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2523, -59.77064220183486).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3471, -59.84567901234568).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3530, -59.734042553191486).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3709, -59.8780487804878).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3753, -59.84567901234568).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3878, -59.77064220183486).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3978, -59.57627118644068).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4083, -59.43181818181818).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 198, -40.28846153846154).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 210, -29.71153846153846).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 727, -29.642857142857142).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 752, -47.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1087, -58.10606060606061).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1471, -53.18181818181818).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1698, -22.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1874, -59.62686567164179).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2386, -59.44444444444444).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2526, -59.54545454545455).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2736, -59.51923076923077).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2822, -59.54545454545455).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2836, -59.3421052631579).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3435, -57.72727272727273).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3485, -59.528301886792455).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3620, -57.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3754, -59.528301886792455).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3767, -58.214285714285715).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 209, -12.272727272727273).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 464, -57.72727272727273).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2144, -53.75).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2729, -59.24242424242424).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2961, -59.13793103448276).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3149, -59.24242424242424).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3656, -59.24242424242424).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 4151, -59.24242424242424).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 4257, -59.03846153846154).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 425, -54.04761904761905).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 429, -20.714285714285715).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1529, -51.666666666666664).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1592, -41.25).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2162, -55.833333333333336).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3122, -58.611111111111114).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3957, -58.611111111111114).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4025, -58.80952380952381).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4402, -58.07692307692308).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1607, -22.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 106, -51.47727272727273).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 353, -52.073170731707314).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 384, -45.3448275862069).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 542, -32.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 698, -52.61363636363636).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 717, -53.75).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 804, -53.75).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 832, -52.61363636363636).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 927, -14.166666666666664).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1017, -22.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1486, -48.333333333333336).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1954, -59.43181818181818).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2450, -58.333333333333336).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3517, -59.43181818181818).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3765, -58.333333333333336).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3905, -56.875).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4099, -55.833333333333336).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4515, -55.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 92, -10.384615384615387).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1882, -59.61538461538461).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2231, -59.285714285714285).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2508, -59.61538461538461).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2525, -59.61538461538461).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3975, -59.57627118644068).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 88, -39.779411764705884).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 151, -47.22222222222222).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 234, -42.720588235294116).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 850, -37.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1062, -51.666666666666664).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1997, -59.44444444444444).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2274, -58.333333333333336).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2651, -59.45652173913044).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2652, -59.57627118644068).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2706, -59.63235294117647).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3358, -59.57627118644068).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3720, -59.26470588235294).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3920, -59.44444444444444).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4026, -59.45652173913044).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4051, -57.916666666666664).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 156, -37.94117647058823).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 351, -46.76470588235294).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 647, -43.82352941176471).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3655, -58.4375).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4208, -58.529411764705884).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 104, -41.06060606060606).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 327, -47.121212121212125).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 589, -41.06060606060606).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3736, -59.24242424242424).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 4052, -59.24242424242424).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 382, -46.111111111111114).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 444, -23.888888888888886).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2751, -57.22222222222222).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2947, -57.22222222222222).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3547, -57.22222222222222).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1515, -22.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 2226, -47.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4464, -47.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 426, -16.25).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 597, -22.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1344, -28.75).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1641, -22.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1695, -41.25).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2876, -55.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3597, -53.75).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4139, -47.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4446, -53.75).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4470, -53.75).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 448, -22.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1103, -22.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1235, -22.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1491, -22.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2668, -47.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3528, -51.666666666666664).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 893, -35.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1071, -39.16666666666667).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1687, -47.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1761, -56.42857142857143).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4050, -56.42857142857143).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4087, -47.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 521, -18.333333333333336).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 618, -41.25).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 962, -22.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1517, -35.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 86, -49.285714285714285).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 122, -20.714285714285715).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 4127, -56.42857142857143).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 4369, -55.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 726, -35.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1369, -35.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3046, -51.666666666666664).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3048, -51.666666666666664).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 573, -22.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4616, -47.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 472, -25.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 654, -49.77272727272727).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1052, -37.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1434, -54.31818181818182).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1464, -54.23076923076923).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1736, -55.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2287, -56.42857142857143).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3505, -51.666666666666664).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4388, -58.333333333333336).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 985, -35.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1467, -22.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4711, -51.666666666666664).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 605, -22.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1105, -22.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4670, -47.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 606, -18.333333333333336).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1466, -35.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1575, -35.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 704, -41.25).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 996, -41.25).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1416, -18.333333333333336).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1483, -47.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 2053, -55.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4342, -55.833333333333336).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 67, -55.270270270270274).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 179, -23.888888888888886).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 350, -42.14285714285714).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 633, -28.75).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 742, -48.020833333333336).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 884, -56.62162162162162).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 885, -35.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 938, -57.22222222222222).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 942, -49.285714285714285).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 994, -55.3125).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1034, -57.32142857142857).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1286, -55.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1583, -57.72727272727273).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1796, -59.404761904761905).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2158, -55.833333333333336).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2963, -59.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2981, -58.91304347826087).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3277, -51.666666666666664).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3317, -59.13793103448276).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3443, -53.75).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3687, -58.529411764705884).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3770, -58.07692307692308).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4391, -51.666666666666664).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4648, -47.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1368, -22.5).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 724, -45.0).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1342, -16.25).
krk:q([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 967, -18.333333333333336).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3791, -51.666666666666664).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 509, -12.272727272727273).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2124, -57.72727272727273).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2528, -57.72727272727273).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2809, -57.72727272727273).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4268, -57.72727272727273).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 643, -16.25).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1627, -22.5).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 260, -38.125).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1174, -44.375).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1405, -35.0).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3393, -56.875).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1333, -22.5).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 362, -22.5).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4695, -47.5).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 504, -41.25).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1006, -25.625).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1007, -22.5).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4319, -51.666666666666664).
krk:q([bk_edge(edge), box(box(3, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 400, -14.166666666666664).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 901, -22.5).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1183, -22.5).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2698, -56.875).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 160, -13.57142857142857).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 531, -22.5).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 701, -12.272727272727273).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1024, -16.25).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1741, -57.22222222222222).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2629, -58.214285714285715).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3320, -57.916666666666664).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3364, -55.833333333333336).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4290, -57.72727272727273).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4292, -57.22222222222222).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 638, -22.5).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 660, -35.0).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1133, -22.5).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3888, -51.666666666666664).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 566, -22.5).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 162, -35.0).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 695, -47.5).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 769, -41.25).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 843, -22.5).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2756, -53.75).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3079, -55.0).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3870, -47.5).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3886, -56.42857142857143).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4300, -47.5).
krk:q([bk_edge(edge), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 21, -50.38461538461539).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 487, -37.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 621, -15.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 700, -28.75).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 828, -32.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1307, -22.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1410, -35.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1669, -50.625).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1756, -57.72727272727273).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1757, -57.916666666666664).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1839, -58.529411764705884).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2230, -56.875).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3008, -47.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3257, -57.22222222222222).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3688, -56.875).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4211, -57.72727272727273).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1626, -22.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1358, -22.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 22, -10.56818181818182).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 902, -18.333333333333336).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1078, -14.166666666666664).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2683, -59.13793103448276).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2738, -59.48979591836735).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3574, -59.32432432432432).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3721, -51.666666666666664).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3850, -59.45652173913044).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3895, -59.26470588235294).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3903, -59.3421052631579).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3960, -58.80952380952381).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4000, -59.13793103448276).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4029, -58.91304347826087).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4178, -58.91304347826087).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 46, -22.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 699, -16.25).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1462, -45.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2501, -55.833333333333336).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4598, -55.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 644, -22.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 728, -22.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1091, -22.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4726, -47.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 681, -18.333333333333336).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1461, -47.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2589, -51.666666666666664).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1327, -22.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2838, -47.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1632, -22.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 595, -28.75).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1015, -22.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1251, -41.25).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1650, -22.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2208, -53.75).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2574, -55.833333333333336).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 590, -22.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1224, -22.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 694, -18.333333333333336).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2895, -51.666666666666664).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4512, -51.666666666666664).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1673, -22.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 488, -18.333333333333336).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4231, -47.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4696, -47.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1334, -22.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 920, -18.333333333333336).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1555, -35.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3071, -53.75).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3361, -51.666666666666664).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 207, -28.75).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 539, -20.416666666666664).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1031, -22.5).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1047, -45.0).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1097, -46.111111111111114).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1165, -48.333333333333336).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1250, -52.04545454545455).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1513, -56.73913043478261).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1530, -56.05263157894737).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2029, -58.4375).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2894, -51.666666666666664).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3038, -58.80952380952381).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3922, -57.22222222222222).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3977, -58.07692307692308).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4281, -51.666666666666664).
krk:q([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 494, -22.5).
krk:q([bk_edge(edge), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1545, -22.5).
krk:q([bk_edge(edge), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1855, -51.666666666666664).
krk:q([bk_edge(edge), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 486, -16.25).
krk:q([bk_edge(edge), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 128, -22.5).
krk:q([bk_edge(edge), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4698, -47.5).
krk:q([bk_edge(edge), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1383, -22.5).
krk:q([bk_edge(edge), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1057, -35.0).
krk:q([bk_edge(edge), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1202, -22.5).
krk:q([bk_edge(edge), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1547, -35.0).
krk:q([bk_edge(edge), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2133, -53.75).
krk:q([bk_edge(edge), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2194, -47.5).
krk:q([bk_edge(edge), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3817, -51.666666666666664).
krk:q([bk_edge(edge), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4606, -53.75).
krk:q([bk_edge(edge), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 132, -13.57142857142857).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 134, -30.833333333333332).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 401, -29.444444444444443).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 780, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 848, -48.75).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1377, -27.857142857142854).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1531, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1658, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1691, -41.25).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1903, -55.833333333333336).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1916, -56.42857142857143).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1955, -55.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2444, -51.666666666666664).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2452, -57.916666666666664).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2588, -59.375).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2630, -59.32432432432432).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2739, -59.074074074074076).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2804, -51.666666666666664).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2922, -59.30555555555556).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3030, -59.24242424242424).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3128, -57.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3336, -47.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3836, -58.958333333333336).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3861, -51.666666666666664).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3992, -58.07692307692308).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4166, -59.074074074074076).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4561, -51.666666666666664).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 381, -18.333333333333336).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1302, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1356, -41.25).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2100, -53.75).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3210, -47.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1474, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 133, -10.3125).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1110, -35.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1661, -50.625).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1857, -59.6875).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2580, -59.657534246575345).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2794, -59.3421052631579).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2805, -59.675324675324674).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2874, -59.69512195121951).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3209, -59.69135802469136).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3230, -59.647887323943664).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3406, -59.657534246575345).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3991, -59.621212121212125).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4293, -57.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 907, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1366, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 127, -35.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 391, -45.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 565, -28.75).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1030, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1113, -15.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1268, -28.75).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1782, -57.22222222222222).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2665, -53.75).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3064, -56.875).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3704, -58.4375).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4141, -58.68421052631579).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4314, -51.666666666666664).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4604, -51.666666666666664).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4709, -57.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 941, -35.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1065, -18.333333333333336).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1629, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3423, -55.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4703, -51.666666666666664).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4717, -47.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1714, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 965, -41.25).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1635, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1651, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4008, -53.75).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 79, -38.125).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 300, -16.25).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 718, -16.25).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 849, -52.1875).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 868, -52.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1242, -49.583333333333336).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1411, -55.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1509, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1625, -53.421052631578945).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1956, -57.916666666666664).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2806, -58.68421052631579).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2875, -57.72727272727273).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1137, -28.75).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1197, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1320, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1399, -38.125).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3050, -47.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4647, -56.42857142857143).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1378, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2783, -47.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1392, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 686, -16.25).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1206, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1363, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1572, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1878, -53.75).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1958, -55.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2531, -56.42857142857143).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4675, -47.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4729, -53.75).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 341, -42.14285714285714).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 526, -35.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 563, -45.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 682, -53.75).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 821, -35.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 934, -18.333333333333336).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1688, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2181, -58.529411764705884).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3617, -58.75).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3724, -58.75).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 284, -23.888888888888886).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 374, -35.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 933, -42.89473684210526).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 959, -28.75).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1329, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1494, -35.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1637, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1960, -55.833333333333336).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3158, -58.07692307692308).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3579, -58.07692307692308).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4245, -55.833333333333336).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4638, -47.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4657, -58.07692307692308).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 527, -35.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1069, -18.333333333333336).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 559, -18.333333333333336).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 808, -49.285714285714285).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1127, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1424, -45.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1436, -41.25).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4549, -55.833333333333336).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4664, -47.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 237, -47.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 349, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 366, -35.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 743, -25.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1379, -45.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3884, -47.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4212, -55.833333333333336).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 37, -51.07142857142857).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 190, -24.473684210526315).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 271, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 450, -35.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 478, -54.166666666666664).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 560, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 583, -57.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 869, -44.09090909090909).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1129, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1265, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1292, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1350, -49.583333333333336).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2299, -47.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2798, -59.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3143, -59.193548387096776).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3365, -51.666666666666664).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 641, -22.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1066, -15.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3366, -55.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3995, -55.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 296, -35.0).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1114, -42.14285714285714).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1184, -47.5).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3901, -55.833333333333336).
krk:q([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(edge), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 5, -10.543478260869563).
krk:q([bk_edge(edge), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 119, -10.78125).
krk:q([bk_edge(edge), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 819, -16.25).
krk:q([bk_edge(edge), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2099, -59.675324675324674).
krk:q([bk_edge(edge), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2824, -59.675324675324674).
krk:q([bk_edge(edge), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2962, -59.675324675324674).
krk:q([bk_edge(edge), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2997, -59.26470588235294).
krk:q([bk_edge(edge), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3007, -59.45652173913044).
krk:q([bk_edge(edge), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3790, -59.46808510638298).
krk:q([bk_edge(edge), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4165, -59.675324675324674).
krk:q([bk_edge(edge), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 19, -11.0).
krk:q([bk_edge(edge), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2122, -59.0).
krk:q([bk_edge(edge), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2504, -59.0).
krk:q([bk_edge(edge), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3061, -59.0).
krk:q([bk_edge(edge), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3185, -59.0).
krk:q([bk_edge(edge), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(open), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1285, -22.5).
krk:q([bk_edge(edge), box(open), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(edge), box(open), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1164, -22.5).
krk:q([bk_edge(edge), box(open), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1711, -22.5).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4274, -47.5).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 102, -26.07142857142857).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 640, -43.92857142857143).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4188, -58.214285714285715).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 506, -12.777777777777779).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2069, -57.22222222222222).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2367, -57.22222222222222).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2949, -57.22222222222222).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3332, -57.22222222222222).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3468, -57.22222222222222).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 360, -11.666666666666664).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 629, -35.0).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1222, -52.1875).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1246, -35.0).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3606, -58.214285714285715).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3613, -58.4375).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4130, -58.611111111111114).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 1270, -18.333333333333336).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 2044, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 4222, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 4619, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1526, -18.333333333333336).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2534, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2758, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3746, -47.5).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4730, -47.5).
krk:q([bk_edge(mid), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 865, -22.5).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 476, -16.25).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 669, -53.75).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3247, -57.916666666666664).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3387, -57.916666666666664).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3662, -57.72727272727273).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3830, -57.916666666666664).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1677, -22.5).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 2800, -47.5).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 930, -18.333333333333336).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 2726, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 708, -22.5).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4329, -47.5).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 785, -12.272727272727273).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3330, -57.72727272727273).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1600, -35.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1719, -35.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 3658, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 246, -11.666666666666664).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2017, -58.333333333333336).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3475, -58.333333333333336).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3526, -58.333333333333336).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3872, -58.333333333333336).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4218, -58.333333333333336).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 317, -52.708333333333336).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 329, -35.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 456, -22.5).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 691, -47.5).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1830, -58.611111111111114).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1996, -56.42857142857143).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2000, -56.42857142857143).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2766, -56.42857142857143).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3388, -58.958333333333336).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4215, -58.611111111111114).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 280, -13.57142857142857).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1273, -56.42857142857143).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1921, -58.68421052631579).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2023, -58.68421052631579).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2324, -58.68421052631579).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3016, -58.80952380952381).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3427, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3700, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4123, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4577, -58.80952380952381).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 12, -11.5625).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2180, -58.4375).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2320, -58.4375).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2475, -58.4375).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2547, -58.4375).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3370, -58.4375).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3426, -58.4375).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3908, -58.4375).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1172, -22.5).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 4326, -47.5).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 586, -13.125).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1843, -56.875).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2197, -56.875).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3039, -56.875).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3570, -55.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3673, -56.875).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4488, -53.75).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 241, -13.125).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 460, -28.75).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1217, -22.5).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1657, -50.625).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1793, -57.916666666666664).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2405, -55.833333333333336).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3756, -55.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3906, -56.875).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 164, -13.57142857142857).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2385, -56.42857142857143).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2660, -56.42857142857143).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3820, -56.42857142857143).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 971, -18.333333333333336).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4513, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 258, -44.375).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 579, -22.5).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 753, -52.5).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1109, -47.5).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3121, -55.833333333333336).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4070, -53.75).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4213, -56.42857142857143).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 840, -18.333333333333336).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1021, -22.5).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1186, -45.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3622, -47.5).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4434, -47.5).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 554, -22.5).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 807, -16.25).
krk:q([bk_edge(mid), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 56, -40.376344086021504).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 70, -49.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 72, -45.15625).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 110, -54.53125).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 266, -43.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 331, -43.08823529411765).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 463, -58.91304347826087).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 709, -47.85714285714286).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1712, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1904, -59.734042553191486).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1937, -59.67948717948718).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3169, -59.66216216216216).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3293, -59.26470588235294).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3759, -58.4375).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4073, -58.75).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 197, -28.75).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 442, -40.35714285714286).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 838, -13.125).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1601, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1926, -57.916666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1931, -53.75).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1932, -56.875).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1945, -57.22222222222222).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2038, -58.333333333333336).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2085, -56.42857142857143).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2952, -56.875).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3111, -53.75).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3264, -55.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3398, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3527, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4002, -56.875).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4194, -58.214285714285715).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 84, -18.333333333333336).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 820, -30.833333333333332).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 2522, -53.75).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 2615, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 3196, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 3744, -55.833333333333336).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 1539, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 2483, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1023, -14.166666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2472, -55.833333333333336).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3956, -55.833333333333336).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 143, -32.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1430, -15.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1831, -57.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2039, -57.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2710, -57.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2852, -57.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2906, -56.875).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3178, -55.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3392, -53.75).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3641, -57.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3643, -56.42857142857143).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3750, -56.42857142857143).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1209, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1477, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4646, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 10, -41.25).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 497, -35.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1433, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 496, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 502, -45.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 775, -18.333333333333336).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 856, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2909, -55.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3118, -55.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3146, -55.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 204, -27.10526315789474).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 336, -27.857142857142854).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 713, -36.785714285714285).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 737, -39.16666666666667).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 935, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 988, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1699, -54.23076923076923).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1731, -57.11538461538461).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1772, -58.333333333333336).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1773, -59.56140350877193).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1912, -59.375).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2616, -58.529411764705884).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3228, -59.193548387096776).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3315, -59.166666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3478, -59.285714285714285).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3695, -58.529411764705884).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4330, -56.42857142857143).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1204, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 4501, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 414, -17.352941176470587).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 950, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1267, -45.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2254, -58.529411764705884).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2545, -58.529411764705884).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2898, -58.4375).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3395, -58.529411764705884).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 4592, -57.916666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 973, -28.75).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1281, -41.25).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2604, -53.75).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2639, -53.75).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3672, -53.75).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 28, -32.91666666666667).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 751, -39.54545454545455).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1139, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2062, -57.72727272727273).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2138, -57.916666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2321, -55.833333333333336).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2362, -57.72727272727273).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2365, -57.72727272727273).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2484, -57.916666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2664, -57.916666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3581, -57.916666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3582, -57.916666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3684, -57.916666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 11, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 545, -16.25).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1927, -53.75).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2902, -55.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3329, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3540, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4011, -55.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4124, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 899, -13.125).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1766, -56.42857142857143).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1985, -56.875).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2177, -56.875).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2214, -56.42857142857143).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2222, -56.875).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2369, -56.875).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2414, -56.875).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3020, -55.833333333333336).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3394, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3644, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3859, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1388, -18.333333333333336).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3503, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4191, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4524, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1589, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2063, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2473, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2486, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2907, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3106, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 108, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 264, -40.26315789473684).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 738, -29.11764705882353).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1759, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1928, -56.42857142857143).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2427, -56.875).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2603, -55.833333333333336).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2719, -58.68421052631579).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3837, -58.214285714285715).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3950, -58.68421052631579).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4328, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4563, -57.22222222222222).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1420, -18.333333333333336).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2642, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 265, -27.857142857142854).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1398, -41.25).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1726, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 2391, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 2470, -56.42857142857143).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 3174, -53.75).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 4220, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 4294, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 4718, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1558, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1429, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3107, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3536, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 27, -21.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 454, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 774, -49.285714285714285).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 928, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 969, -35.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1036, -53.421052631578945).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1037, -18.333333333333336).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1611, -55.3125).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1618, -56.42857142857143).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1751, -59.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1920, -59.285714285714285).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1986, -59.26470588235294).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2363, -55.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2515, -59.107142857142854).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3019, -55.833333333333336).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3102, -55.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3199, -55.833333333333336).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3263, -59.285714285714285).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3502, -55.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3538, -56.42857142857143).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3925, -59.13793103448276).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4012, -59.03846153846154).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 9, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 2448, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 55, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1349, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1404, -41.25).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2011, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2811, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3369, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4427, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4493, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4547, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 799, -18.333333333333336).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3312, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4621, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 784, -18.333333333333336).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 898, -35.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1924, -55.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2900, -55.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3041, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 109, -15.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1961, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3628, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 379, -18.333333333333336).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 981, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 4505, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1565, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 855, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1198, -35.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3082, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3971, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4252, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4404, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 26, -15.952380952380949).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 441, -18.333333333333336).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 544, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 622, -49.285714285714285).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1923, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1964, -53.75).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2036, -55.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2381, -56.42857142857143).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3145, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3213, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3465, -58.91304347826087).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3707, -58.91304347826087).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3826, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4028, -58.529411764705884).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4584, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1223, -16.25).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2763, -51.666666666666664).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3078, -53.75).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1039, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2717, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1493, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1724, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3970, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 25, -19.615384615384613).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 703, -47.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1187, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1559, -35.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1723, -35.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1970, -58.333333333333336).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4403, -57.72727272727273).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4518, -56.875).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1603, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1549, -22.5).
krk:q([bk_edge(mid), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1498, -22.5).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2014, -47.5).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4382, -47.5).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 202, -24.583333333333336).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 651, -53.75).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 929, -18.333333333333336).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2018, -57.22222222222222).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2019, -57.916666666666664).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4637, -57.916666666666664).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 616, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1058, -23.888888888888886).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1294, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2171, -57.22222222222222).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2270, -57.22222222222222).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2913, -57.22222222222222).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4133, -57.22222222222222).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4332, -57.22222222222222).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1508, -22.5).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2131, -47.5).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1115, -22.5).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4575, -47.5).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 397, -15.0).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3267, -55.0).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1295, -16.25).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2991, -53.75).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3822, -53.75).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3929, -53.75).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1418, -22.5).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3066, -47.5).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 671, -22.5).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3418, -47.5).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4472, -47.5).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 371, -18.333333333333336).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1258, -22.5).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 2817, -47.5).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1116, -18.333333333333336).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1444, -41.25).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1448, -22.5).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1548, -35.0).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1645, -35.0).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2429, -56.42857142857143).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4331, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4450, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1194, -14.166666666666664).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3432, -55.833333333333336).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3457, -55.833333333333336).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 733, -41.25).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1190, -28.75).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1947, -53.75).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2008, -53.75).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2130, -53.75).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3298, -53.75).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3803, -53.75).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4263, -53.75).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1507, -22.5).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 614, -22.5).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2127, -47.5).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2132, -47.5).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2714, -47.5).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1192, -22.5).
krk:q([bk_edge(mid), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 39, -42.8125).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 83, -11.5625).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 321, -50.06024096385542).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 396, -49.81481481481482).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 672, -56.30681818181818).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 750, -57.47191011235955).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 937, -35.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 968, -38.125).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1043, -53.05555555555556).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1157, -56.42857142857143).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1162, -46.25).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1208, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1231, -45.416666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1347, -49.285714285714285).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1790, -59.107142857142854).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1823, -59.647887323943664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1842, -59.35897435897436).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1897, -59.63235294117647).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2013, -58.611111111111114).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2219, -58.07692307692308).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2238, -57.22222222222222).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2586, -58.529411764705884).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2825, -56.875).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3040, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3378, -57.72727272727273).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3401, -55.833333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3518, -58.333333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3532, -57.22222222222222).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3648, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3801, -55.833333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4084, -56.875).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4095, -53.75).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4448, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 243, -41.25).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 244, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 711, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 715, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 815, -50.625).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 816, -44.375).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1077, -20.714285714285715).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1272, -39.16666666666667).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1750, -57.72727272727273).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1967, -58.07692307692308).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1972, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1991, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2139, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2169, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2257, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2721, -56.875).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2910, -55.833333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2987, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3108, -57.22222222222222).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3266, -58.214285714285715).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3699, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 404, -35.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1013, -35.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 2269, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 2373, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 3025, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1313, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2064, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2087, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2116, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2478, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3165, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3802, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 4440, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 240, -14.166666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2297, -55.833333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3083, -55.833333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3219, -55.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3416, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3854, -53.75).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 394, -35.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 986, -18.333333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2813, -53.75).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3308, -55.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 40, -12.083333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 307, -10.641025641025642).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 312, -35.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 551, -53.25396825396825).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 925, -16.25).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1143, -54.86301369863014).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1156, -57.72727272727273).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1312, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1686, -58.026315789473685).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1811, -57.72727272727273).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1895, -59.45652173913044).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1918, -57.916666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1919, -59.65277777777778).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2118, -59.528301886792455).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2152, -58.529411764705884).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2537, -57.916666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3268, -59.13793103448276).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3488, -58.4375).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3646, -53.75).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3893, -59.13793103448276).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3942, -58.529411764705884).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4135, -59.166666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4471, -55.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 359, -12.083333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1373, -54.23076923076923).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2119, -58.07692307692308).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2514, -58.07692307692308).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2868, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2912, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3462, -58.07692307692308).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 678, -41.25).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 817, -18.333333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 3800, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 3824, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1163, -16.25).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2170, -53.75).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 4121, -53.75).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 670, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2911, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 918, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1615, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2494, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3633, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3857, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4277, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 282, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 200, -41.41891891891892).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 320, -50.104166666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 335, -29.791666666666668).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 419, -44.523809523809526).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 501, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 676, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 731, -58.263888888888886).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 837, -31.153846153846153).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 912, -58.01587301587301).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1144, -55.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1666, -41.25).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1735, -58.986486486486484).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1787, -59.647887323943664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2080, -59.43181818181818).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2114, -58.333333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2319, -57.22222222222222).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2327, -57.916666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2413, -59.61538461538461).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2592, -56.42857142857143).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2654, -57.72727272727273).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2829, -59.285714285714285).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2945, -59.03846153846154).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3086, -59.35897435897436).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3147, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3529, -59.59016393442623).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3549, -58.68421052631579).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3594, -58.07692307692308).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3605, -58.86363636363637).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3698, -56.875).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3896, -58.07692307692308).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4541, -56.42857142857143).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 357, -37.08333333333333).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 405, -44.375).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 854, -18.333333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 871, -45.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1022, -49.285714285714285).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1311, -51.25).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1432, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1482, -53.18181818181818).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1591, -35.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1697, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1896, -58.333333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1965, -57.22222222222222).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2165, -58.333333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2183, -58.4375).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2267, -56.42857142857143).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2614, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3253, -58.333333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3272, -58.4375).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3623, -56.875).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3625, -57.916666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3919, -55.833333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4186, -58.68421052631579).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4224, -56.42857142857143).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 833, -39.16666666666667).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1012, -35.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1527, -45.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 3067, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 3841, -55.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 974, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1120, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1142, -35.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2977, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3593, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3649, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 142, -44.375).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 707, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 835, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 847, -35.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1076, -45.416666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1147, -35.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1381, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1386, -41.25).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1535, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1689, -35.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1690, -49.285714285714285).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1963, -58.333333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2325, -55.833333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2335, -57.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2536, -58.07692307692308).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2713, -53.75).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3024, -58.333333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3054, -57.72727272727273).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3115, -57.72727272727273).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3116, -58.214285714285715).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3595, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4572, -53.75).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4632, -53.75).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 914, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 313, -30.833333333333332).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1297, -50.625).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1318, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1326, -49.285714285714285).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1696, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2904, -56.875).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 153, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 582, -41.25).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 897, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1035, -31.875).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1489, -53.75).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1788, -57.22222222222222).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2148, -57.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2149, -57.916666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2188, -56.42857142857143).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2202, -57.72727272727273).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2333, -57.22222222222222).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3034, -55.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3057, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3446, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3454, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4309, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 277, -30.833333333333332).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 749, -31.875).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2634, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2761, -56.42857142857143).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3966, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4114, -56.42857142857143).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4304, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1339, -35.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1649, -35.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 4686, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1145, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3706, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 877, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2178, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4229, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 354, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 2135, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 2199, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 54, -40.88235294117647).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 491, -36.785714285714285).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 599, -16.25).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 626, -45.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 813, -57.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 913, -41.25).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1196, -55.3125).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1257, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1296, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1345, -51.07142857142857).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1501, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1693, -54.642857142857146).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1969, -58.75).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2446, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2814, -58.611111111111114).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3563, -53.75).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4065, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4110, -59.03846153846154).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4261, -55.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 195, -18.333333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 585, -39.16666666666667).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 782, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4251, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4656, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 239, -35.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 627, -35.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2314, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3133, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 23, -35.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1390, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1648, -39.16666666666667).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2282, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4004, -55.833333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4111, -55.833333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4170, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4182, -55.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4195, -53.75).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4258, -55.833333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1597, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2283, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2310, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3969, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1336, -35.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1634, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 3810, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1185, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 2233, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3493, -47.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 543, -49.583333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 702, -50.38461538461539).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 839, -35.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1050, -53.18181818181818).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1075, -48.63636363636364).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1325, -45.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1397, -25.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1492, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2312, -55.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2445, -58.07692307692308).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2753, -57.916666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3218, -51.666666666666664).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3578, -58.07692307692308).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4333, -55.833333333333336).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1722, -22.5).
krk:q([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(mid), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 344, -18.333333333333336).
krk:q([bk_edge(mid), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2086, -51.666666666666664).
krk:q([bk_edge(mid), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(mid), box(open), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1161, -22.5).
krk:q([bk_edge(mid), box(open), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4644, -47.5).
krk:q([bk_edge(mid), box(open), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 940, -30.454545454545453).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1200, -44.09090909090909).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1238, -53.18181818181818).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2403, -57.72727272727273).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2667, -57.72727272727273).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4079, -57.72727272727273).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1215, -39.16666666666667).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1570, -30.833333333333332).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3776, -55.833333333333336).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4057, -55.833333333333336).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4316, -55.833333333333336).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 97, -36.5625).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 1140, -33.4375).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 1858, -58.4375).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 2905, -58.4375).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1480, -22.5).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3789, -47.5).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1541, -41.25).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1577, -18.333333333333336).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4126, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1101, -41.25).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1414, -41.25).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1670, -41.25).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4357, -53.75).
krk:q([bk_edge(near), box(box(2, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 295, -11.136363636363633).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3516, -58.86363636363637).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1176, -22.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2499, -47.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2968, -47.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3002, -47.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3565, -47.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4119, -47.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 95, -15.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3509, -55.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1593, -22.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 33, -45.9375).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 471, -24.0625).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2273, -58.4375).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2585, -58.4375).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2966, -58.4375).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 730, -35.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1499, -35.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2374, -55.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2565, -55.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3835, -55.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1081, -38.125).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1440, -22.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1497, -44.375).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1542, -44.375).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2302, -56.875).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2500, -47.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4017, -56.875).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4206, -47.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4405, -57.22222222222222).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 346, -57.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 435, -20.833333333333336).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 528, -50.833333333333336).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1262, -28.75).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1479, -41.25).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2566, -59.166666666666664).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2570, -59.166666666666664).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3451, -59.24242424242424).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3524, -59.166666666666664).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3550, -59.166666666666664).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4080, -59.24242424242424).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 15, -10.337837837837839).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1763, -59.66216216216216).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2150, -59.48979591836735).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2203, -59.48979591836735).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2247, -59.03846153846154).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2346, -59.48979591836735).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2498, -59.66216216216216).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2635, -59.66216216216216).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3068, -59.48979591836735).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3348, -59.03846153846154).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 43, -35.35714285714286).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 323, -34.64285714285714).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1738, -59.642857142857146).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2379, -59.642857142857146).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2559, -59.642857142857146).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2677, -59.642857142857146).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2747, -59.642857142857146).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3469, -59.642857142857146).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3523, -59.642857142857146).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4230, -59.642857142857146).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1439, -22.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1737, -47.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 345, -10.862068965517238).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2083, -59.13793103448276).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2088, -59.13793103448276).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2253, -59.13793103448276).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2666, -59.13793103448276).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2745, -59.13793103448276).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3243, -59.13793103448276).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3935, -59.13793103448276).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3954, -59.13793103448276).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 42, -10.757575757575758).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1199, -53.38235294117647).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1450, -57.794117647058826).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1581, -47.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2241, -59.35897435897436).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2689, -59.166666666666664).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3103, -59.166666666666664).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4122, -47.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 31, -43.035714285714285).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 146, -26.964285714285715).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1911, -59.107142857142854).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2040, -59.107142857142854).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2290, -59.107142857142854).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2599, -59.107142857142854).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2636, -59.107142857142854).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2943, -59.107142857142854).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3380, -59.107142857142854).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3728, -59.107142857142854).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4016, -59.107142857142854).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1518, -22.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3665, -47.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3990, -47.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 94, -47.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 213, -13.57142857142857).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 254, -49.583333333333336).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1331, -22.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1762, -56.875).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2055, -57.916666666666664).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2950, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2993, -57.72727272727273).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3220, -56.42857142857143).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 468, -25.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 596, -47.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1401, -47.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3135, -53.75).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4048, -53.75).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 997, -28.75).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1152, -41.25).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2308, -53.75).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 68, -22.5).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 378, -18.333333333333336).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 510, -39.16666666666667).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2984, -55.0).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4442, -55.833333333333336).
krk:q([bk_edge(near), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 387, -11.785714285714285).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3415, -58.214285714285715).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3692, -58.214285714285715).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 768, -28.75).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1419, -41.25).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2725, -53.75).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3669, -53.75).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 230, -13.57142857142857).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2025, -56.42857142857143).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2752, -56.42857142857143).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3433, -56.42857142857143).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1046, -18.333333333333336).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1853, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2248, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2289, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2764, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2831, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3642, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 481, -14.166666666666664).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1889, -55.833333333333336).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3739, -55.833333333333336).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 62, -43.82352941176471).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 418, -26.176470588235297).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3798, -58.529411764705884).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 4158, -58.529411764705884).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 581, -46.53846153846154).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 697, -46.53846153846154).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 945, -46.53846153846154).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1435, -46.53846153846154).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2142, -58.07692307692308).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2733, -58.07692307692308).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 736, -47.5).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 874, -39.16666666666667).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1146, -39.16666666666667).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1315, -49.285714285714285).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2141, -55.833333333333336).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2595, -55.833333333333336).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3496, -55.833333333333336).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 114, -11.136363636363633).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1825, -58.86363636363637).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2496, -58.86363636363637).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3114, -58.86363636363637).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3153, -58.86363636363637).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3611, -58.86363636363637).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 825, -22.5).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1814, -47.5).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2439, -47.5).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2481, -47.5).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3090, -47.5).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4490, -47.5).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 735, -18.333333333333336).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1869, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2101, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2790, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 570, -35.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 1045, -35.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 1951, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 368, -40.55555555555556).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 519, -13.57142857142857).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 824, -35.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1868, -57.72727272727273).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2476, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2477, -47.5).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2768, -53.75).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2832, -47.5).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2969, -55.833333333333336).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 158, -36.785714285714285).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 166, -31.09375).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 466, -33.214285714285715).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1852, -59.21875).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1910, -58.68421052631579).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2467, -59.21875).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2575, -58.68421052631579).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2597, -58.68421052631579).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2765, -58.214285714285715).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3045, -58.214285714285715).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3204, -58.68421052631579).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3404, -58.68421052631579).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3615, -58.68421052631579).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4411, -58.68421052631579).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1566, -22.5).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 227, -50.625).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 665, -28.75).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 823, -38.125).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 870, -35.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1044, -22.5).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1102, -45.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1663, -45.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3637, -55.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4338, -55.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 979, -30.833333333333332).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1089, -22.5).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1393, -47.5).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2052, -53.75).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2084, -47.5).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3735, -55.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 580, -35.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1678, -35.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2869, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2903, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4626, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 272, -22.5).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4353, -47.5).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 221, -35.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 367, -42.8125).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 664, -52.1875).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1118, -16.25).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1584, -18.333333333333336).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3240, -56.42857142857143).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4389, -57.5).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1452, -35.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1534, -35.0).
krk:q([bk_edge(near), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 89, -25.104166666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 155, -16.25).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 233, -53.29268292682927).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 352, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 383, -52.142857142857146).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 646, -18.333333333333336).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 710, -45.22727272727273).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2032, -59.45652173913044).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2653, -59.56140350877193).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2872, -59.479166666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3424, -59.479166666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3862, -57.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4271, -59.56140350877193).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 87, -10.721153846153847).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1512, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1613, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1913, -59.75961538461539).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1993, -59.75961538461539).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2026, -59.404761904761905).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2094, -59.75961538461539).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3072, -59.6031746031746).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3269, -59.671052631578945).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3396, -59.6031746031746).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3864, -59.6031746031746).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3877, -59.75961538461539).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3892, -59.609375).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1662, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 430, -11.388888888888886).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1810, -58.611111111111114).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1934, -58.611111111111114).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3985, -58.611111111111114).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 145, -35.96153846153846).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 188, -49.42307692307692).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 293, -43.771929824561404).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 420, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 659, -46.53846153846154).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1568, -54.23076923076923).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2070, -59.67948717948718).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2176, -59.67948717948718).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2190, -59.596774193548384).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2292, -59.67948717948718).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2376, -55.833333333333336).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2611, -59.54545454545455).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2785, -58.611111111111114).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2830, -59.63768115942029).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3297, -59.56140350877193).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3473, -59.67948717948718).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3522, -57.22222222222222).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3980, -59.63235294117647).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4390, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 30, -13.125).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 684, -25.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 993, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1702, -45.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2249, -58.07692307692308).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3586, -56.875).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3907, -56.875).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 170, -39.16666666666667).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 512, -16.25).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3497, -55.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3551, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3717, -55.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3738, -55.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 171, -35.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1500, -35.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1801, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1851, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3498, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3507, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3525, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4120, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4559, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 60, -54.31818181818182).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 235, -50.21739130434783).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 328, -43.65384615384615).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 377, -49.77272727272727).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 412, -41.896551724137936).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 477, -50.21739130434783).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 607, -37.173913043478265).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 866, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1576, -58.369565217391305).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1624, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2388, -59.45652173913044).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2397, -59.45652173913044).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2627, -59.45652173913044).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2703, -59.44444444444444).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2971, -58.91304347826087).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3444, -58.68421052631579).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4100, -59.074074074074076).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4275, -58.68421052631579).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 157, -15.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 445, -31.666666666666668).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 951, -49.0625).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1880, -57.72727272727273).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2121, -57.72727272727273).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3601, -58.4375).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 4476, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 149, -35.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 978, -41.25).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1713, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 172, -21.25).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1340, -15.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2440, -58.75).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2558, -58.4375).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3777, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4227, -58.75).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 574, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1473, -35.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2227, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2650, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3237, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3577, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 480, -23.888888888888886).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1212, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1642, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2054, -57.22222222222222).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2105, -56.875).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2291, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2404, -57.22222222222222).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2612, -57.22222222222222).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3088, -57.22222222222222).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3123, -57.22222222222222).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3499, -57.22222222222222).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3510, -55.833333333333336).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3855, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 427, -45.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 831, -28.75).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1376, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3234, -53.75).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3774, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3852, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 601, -12.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1799, -57.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2924, -57.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3447, -57.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4150, -57.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4552, -57.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 706, -35.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1354, -35.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2471, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3400, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3718, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4311, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4727, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 58, -38.125).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 547, -50.625).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 693, -49.0625).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 766, -44.375).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1446, -53.18181818181818).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1567, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1760, -57.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2631, -58.958333333333336).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2793, -58.214285714285715).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2801, -55.833333333333336).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3031, -58.75).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3445, -58.958333333333336).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4688, -56.42857142857143).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4715, -57.916666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 112, -33.214285714285715).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 113, -49.285714285714285).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 150, -30.833333333333332).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 546, -40.35714285714286).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 624, -39.16666666666667).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1888, -58.214285714285715).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1933, -58.07692307692308).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1994, -53.75).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2465, -58.214285714285715).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2571, -58.214285714285715).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2986, -55.833333333333336).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 59, -39.16666666666667).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 767, -35.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 892, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1314, -16.25).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1496, -28.75).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1643, -35.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 2709, -53.75).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 3261, -57.72727272727273).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 4256, -57.22222222222222).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 4605, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 189, -11.470588235294116).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 1072, -16.25).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 2191, -58.75).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 4255, -58.75).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 29, -13.62903225806452).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 421, -14.166666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 479, -56.71052631578947).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1093, -58.79032258064516).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1375, -58.369565217391305).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1443, -58.91304347826087).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1504, -58.88059701492537).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1789, -59.63768115942029).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2102, -58.214285714285715).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2242, -59.6031746031746).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2288, -53.75).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2596, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2861, -59.6031746031746).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2964, -59.63768115942029).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3245, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3733, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4001, -55.833333333333336).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4153, -59.6031746031746).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4494, -55.833333333333336).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4615, -58.611111111111114).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 1449, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 3260, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 3988, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 552, -38.125).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 705, -44.375).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1240, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1374, -45.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1721, -45.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2295, -56.875).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2557, -57.22222222222222).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2613, -55.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4491, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 434, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 588, -13.57142857142857).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2377, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2923, -56.42857142857143).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4076, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4149, -56.42857142857143).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4352, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 428, -48.333333333333336).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 433, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 602, -21.666666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2675, -57.916666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3313, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3399, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3984, -58.4375).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4088, -58.4375).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4246, -58.4375).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 376, -12.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1995, -57.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2507, -57.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3194, -53.75).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3359, -56.42857142857143).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4204, -55.833333333333336).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 232, -25.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1511, -41.25).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1243, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1478, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 4531, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 1704, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 1706, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 4466, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 415, -35.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1132, -35.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 4610, -55.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 268, -18.333333333333336).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 411, -45.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1328, -41.25).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 220, -35.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 291, -32.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 572, -41.25).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1158, -53.18181818181818).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1234, -45.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 219, -46.111111111111114).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 292, -14.66101694915254).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 511, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 604, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 860, -52.1875).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1510, -35.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1795, -59.55357142857143).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1867, -58.91304347826087).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1987, -59.54545454545455).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2051, -59.41860465116279).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2182, -59.46808510638298).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2285, -57.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2840, -59.6031746031746).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2878, -57.916666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2982, -59.53703703703704).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3310, -59.509803921568626).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3345, -59.55357142857143).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3997, -56.875).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4038, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4595, -59.074074074074076).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4702, -55.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 1630, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 4340, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 593, -35.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 663, -46.111111111111114).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 763, -18.333333333333336).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 882, -46.111111111111114).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3477, -57.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4341, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 518, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 977, -28.75).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1011, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2750, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3276, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 375, -35.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1705, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1088, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 2960, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 1233, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 2416, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 634, -35.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 960, -28.75).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4035, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 515, -37.08333333333333).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 517, -22.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 995, -28.75).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1205, -39.16666666666667).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1453, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3531, -57.22222222222222).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4063, -57.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 66, -22.272727272727273).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 432, -39.16666666666667).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 516, -37.08333333333333).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 879, -57.88135593220339).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1079, -42.14285714285714).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1317, -54.04761904761905).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1425, -56.42857142857143).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1551, -54.642857142857146).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1671, -41.25).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1743, -59.26470588235294).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2076, -58.958333333333336).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2361, -59.43181818181818).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2555, -59.56896551724138).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2609, -57.22222222222222).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3056, -59.43181818181818).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3771, -58.75).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3885, -58.529411764705884).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4064, -58.214285714285715).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4159, -59.375).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4444, -47.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4517, -58.611111111111114).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 683, -13.57142857142857).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1125, -39.54545454545455).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1620, -45.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1899, -56.875).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2989, -56.875).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3309, -57.5).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4437, -55.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 4441, -55.833333333333336).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 725, -18.333333333333336).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3667, -51.666666666666664).
krk:q([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 827, -13.57142857142857).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2436, -56.42857142857143).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4429, -56.42857142857143).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 13, -11.041666666666664).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2042, -58.958333333333336).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2215, -58.958333333333336).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2456, -58.958333333333336).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2584, -58.958333333333336).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2694, -58.958333333333336).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2819, -58.958333333333336).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2965, -58.958333333333336).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2992, -58.958333333333336).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3804, -58.958333333333336).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1131, -22.5).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 333, -12.777777777777779).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1784, -57.22222222222222).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2569, -57.22222222222222).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2728, -57.22222222222222).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3375, -57.22222222222222).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3541, -57.22222222222222).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3937, -57.22222222222222).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3994, -57.22222222222222).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 361, -33.95833333333333).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 507, -36.04166666666667).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2995, -58.958333333333336).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3168, -58.958333333333336).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3328, -58.958333333333336).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3428, -58.958333333333336).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3467, -58.958333333333336).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4129, -58.958333333333336).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4185, -58.958333333333336).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1005, -41.25).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1417, -28.75).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3730, -53.75).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3915, -53.75).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4650, -53.75).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 639, -12.272727272727273).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1394, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2217, -47.5).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2354, -57.22222222222222).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3354, -57.72727272727273).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3842, -56.875).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4010, -47.5).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4221, -57.22222222222222).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 505, -39.54545454545455).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1247, -35.0).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1431, -25.0).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2216, -57.72727272727273).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2366, -57.72727272727273).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3583, -57.72727272727273).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 469, -35.0).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 830, -35.0).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1166, -35.0).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1523, -53.18181818181818).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2757, -57.72727272727273).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4415, -57.72727272727273).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 224, -47.5).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1221, -30.833333333333332).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1269, -35.0).
krk:q([bk_edge(near), box(box(3, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 757, -31.875).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1020, -38.125).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3321, -56.875).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4244, -56.875).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 778, -22.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 952, -35.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2735, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3203, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3460, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 876, -14.166666666666664).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2843, -55.833333333333336).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2883, -55.833333333333336).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3271, -55.833333333333336).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 398, -17.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1578, -22.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2073, -47.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2156, -57.22222222222222).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2512, -57.22222222222222).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2513, -57.22222222222222).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2682, -57.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2690, -57.22222222222222).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4098, -57.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4154, -57.22222222222222).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 165, -11.086956521739133).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1812, -58.91304347826087).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2021, -58.91304347826087).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2957, -58.91304347826087).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3012, -58.91304347826087).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3659, -58.91304347826087).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 3887, -58.91304347826087).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 4183, -58.91304347826087).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 75, -11.086956521739133).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2280, -58.91304347826087).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3224, -58.91304347826087).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 247, -11.5625).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 569, -46.60714285714286).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 826, -38.84615384615385).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2024, -58.4375).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2352, -59.107142857142854).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2681, -59.107142857142854).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2742, -58.07692307692308).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2743, -59.107142857142854).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2859, -58.07692307692308).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3244, -58.07692307692308).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3448, -58.4375).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3474, -59.107142857142854).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4603, -58.07692307692308).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 74, -12.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1775, -57.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2277, -57.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2543, -57.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3063, -57.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 4162, -57.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 568, -15.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1681, -22.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 318, -11.470588235294116).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2978, -58.529411764705884).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3148, -58.529411764705884).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3697, -58.529411764705884).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 73, -31.666666666666668).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 756, -38.33333333333333).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3661, -58.333333333333336).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3743, -58.333333333333336).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3749, -58.333333333333336).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3829, -58.333333333333336).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4163, -58.333333333333336).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1019, -22.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 555, -15.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3731, -55.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 316, -29.444444444444443).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 475, -15.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 755, -31.875).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2209, -53.75).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2687, -53.75).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3564, -56.875).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3916, -56.875).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4094, -47.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4506, -57.22222222222222).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1352, -22.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 259, -35.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 281, -43.92857142857143).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 498, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 567, -31.666666666666668).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 770, -35.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 857, -37.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2022, -59.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2068, -58.333333333333336).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2304, -57.72727272727273).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2546, -59.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2638, -58.214285714285715).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3043, -57.916666666666664).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3119, -59.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4241, -58.333333333333336).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 863, -22.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 2364, -47.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 2661, -47.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3495, -47.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4047, -47.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 279, -52.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 455, -35.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 668, -22.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 754, -55.833333333333336).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 872, -51.07142857142857).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1004, -18.333333333333336).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1260, -28.75).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1360, -54.23076923076923).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1752, -58.529411764705884).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4339, -56.875).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4414, -55.833333333333336).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1701, -22.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1873, -47.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3093, -47.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 612, -22.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4282, -47.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 161, -52.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 163, -39.16666666666667).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 225, -49.583333333333336).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 226, -37.5).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1351, -35.0).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1400, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2759, -57.22222222222222).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2933, -57.916666666666664).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3080, -57.72727272727273).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4005, -56.875).
krk:q([bk_edge(near), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 111, -58.03370786516854).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 135, -48.79310344827586).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 139, -30.934959349593495).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 308, -51.853932584269664).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 332, -51.34615384615385).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 489, -52.567567567567565).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 541, -16.25).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 692, -52.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 792, -55.32967032967033).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 987, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1783, -59.780701754385966).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1948, -59.796747967479675).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2081, -59.66216216216216).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2826, -59.107142857142854).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3014, -59.30555555555556).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3062, -59.30555555555556).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3195, -59.57627118644068).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3542, -59.78260869565217).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3805, -59.285714285714285).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4117, -59.509803921568626).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 309, -51.40625).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 373, -38.90625).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1211, -53.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1226, -45.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1227, -55.19230769230769).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1229, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1252, -56.09375).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1324, -48.63636363636364).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1595, -45.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1667, -47.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1786, -59.13793103448276).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2245, -56.42857142857143).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2347, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2378, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3242, -59.21875).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4115, -58.68421052631579).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4278, -55.833333333333336).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 926, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 2211, -47.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 3376, -47.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 41, -21.607142857142854).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 628, -48.39285714285714).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2510, -59.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2893, -59.107142857142854).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2946, -59.107142857142854).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3151, -58.611111111111114).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3479, -59.107142857142854).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3748, -53.75).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 4068, -57.72727272727273).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 4179, -59.107142857142854).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 4217, -58.611111111111114).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 315, -33.611111111111114).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 800, -37.94117647058823).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 801, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1802, -58.529411764705884).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1841, -47.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2265, -58.529411764705884).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 4410, -55.833333333333336).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 57, -11.016260162601625).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 103, -11.19047619047619).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 206, -52.205882352941174).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 325, -58.8013698630137).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1860, -59.82876712328767).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1975, -59.85207100591716).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2109, -59.69135802469136).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2210, -59.285714285714285).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2356, -59.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2389, -59.68354430379747).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2641, -59.63768115942029).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2657, -59.77477477477478).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2951, -59.75).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3466, -59.82394366197183).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3723, -59.68354430379747).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3831, -59.30555555555556).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3924, -59.3421052631579).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4030, -59.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 310, -33.611111111111114).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 443, -12.777777777777779).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1765, -58.529411764705884).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1807, -55.833333333333336).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2072, -57.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2167, -57.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2702, -57.22222222222222).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3098, -58.611111111111114).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3193, -55.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3357, -56.875).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3429, -55.833333333333336).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3705, -58.07692307692308).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 903, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1299, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 936, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4538, -47.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 71, -39.395604395604394).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 85, -51.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 154, -50.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 205, -38.53260869565217).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 932, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1700, -58.97260273972603).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1992, -58.529411764705884).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2037, -58.611111111111114).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2276, -59.390243902439025).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2920, -59.57627118644068).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3011, -59.32432432432432).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3170, -59.72826086956522).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3607, -59.72826086956522).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3645, -59.61538461538461).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4071, -59.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4145, -59.3421052631579).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 144, -28.75).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 267, -43.82352941176471).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 330, -37.94117647058823).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 970, -35.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1188, -46.76470588235294).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1925, -58.529411764705884).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1929, -53.75).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3546, -58.75).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4037, -58.68421052631579).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4250, -58.529411764705884).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4565, -58.07692307692308).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 101, -53.75).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 714, -41.25).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 716, -41.94444444444444).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 904, -49.285714285714285).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1168, -49.285714285714285).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1441, -47.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 842, -25.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1033, -41.25).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1715, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3356, -53.75).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3747, -53.75).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1502, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3918, -47.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4324, -47.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 196, -30.454545454545453).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 829, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1073, -42.69230769230769).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1138, -41.25).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1167, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1503, -48.63636363636364).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2213, -57.72727272727273).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2221, -56.42857142857143).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2474, -57.916666666666664).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2818, -58.4375).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2980, -58.333333333333336).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3182, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3324, -56.875).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3681, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4327, -47.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4401, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4620, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4641, -55.833333333333336).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4660, -56.875).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4704, -47.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 600, -37.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 972, -47.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1389, -42.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 2535, -57.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3450, -57.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3657, -57.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4103, -57.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4106, -57.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 564, -29.444444444444443).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1300, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1421, -45.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1564, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1758, -57.22222222222222).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1846, -55.833333333333336).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3355, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3545, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4093, -56.42857142857143).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4243, -57.22222222222222).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4617, -57.22222222222222).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 208, -18.333333333333336).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4232, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 69, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1291, -35.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1550, -35.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3275, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3302, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 783, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 431, -55.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 503, -32.826086956521735).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1150, -43.75).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1173, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1361, -57.11538461538461).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1668, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1794, -59.03846153846154).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1984, -57.916666666666664).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1988, -56.875).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2392, -58.958333333333336).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2780, -53.75).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2841, -58.958333333333336).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2994, -58.958333333333336).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3027, -59.074074074074076).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3299, -58.91304347826087).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3346, -47.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3535, -57.916666666666664).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3537, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3948, -59.03846153846154).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4013, -59.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4046, -55.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1108, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 2533, -47.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 314, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 798, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1557, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4665, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1730, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3211, -47.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1685, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 806, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 2061, -47.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1710, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 8, -45.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 514, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1556, -35.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3384, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 3494, -56.42857142857143).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4519, -56.42857142857143).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 7, -39.16666666666667).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 24, -56.42857142857143).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 440, -37.67857142857143).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 603, -41.52173913043478).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 623, -28.75).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 787, -51.07142857142857).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 878, -57.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1277, -41.25).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1525, -53.75).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1983, -58.91304347826087).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2201, -58.91304347826087).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2309, -58.75).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2754, -51.666666666666664).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2755, -59.074074074074076).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3132, -57.22222222222222).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3708, -58.529411764705884).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3996, -47.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4720, -55.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 278, -16.25).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 3343, -53.75).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1032, -35.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1495, -22.5).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 841, -41.25).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 976, -41.25).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1086, -41.25).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1749, -53.75).
krk:q([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 653, -39.16666666666667).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 680, -30.833333333333332).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3889, -55.833333333333336).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4240, -55.833333333333336).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 734, -35.0).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1348, -35.0).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3909, -51.666666666666664).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 875, -31.875).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1341, -38.125).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2160, -56.875).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2479, -56.875).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2734, -56.875).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2998, -56.875).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3434, -56.875).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1171, -22.5).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 245, -31.153846153846153).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 632, -22.5).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 652, -40.35714285714286).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2151, -58.07692307692308).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3171, -58.214285714285715).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3225, -58.214285714285715).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4155, -58.07692307692308).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4253, -58.214285714285715).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1203, -22.5).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1259, -22.5).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 257, -41.25).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1201, -41.25).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1520, -22.5).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1942, -53.75).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3226, -51.666666666666664).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 615, -18.333333333333336).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2136, -51.666666666666664).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 2842, -51.666666666666664).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 613, -22.5).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 256, -27.857142857142854).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1293, -22.5).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1380, -49.285714285714285).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1943, -51.666666666666664).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2134, -55.833333333333336).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2284, -51.666666666666664).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3818, -47.5).
krk:q([bk_edge(near), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 214, -53.59756097560975).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 215, -56.13095238095238).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 216, -45.75949367088607).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 407, -50.97938144329897).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 413, -16.25).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 535, -56.25).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 549, -13.125).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 575, -56.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 910, -48.04347826086956).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 931, -45.22727272727273).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1059, -44.375).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1084, -49.285714285714285).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1160, -51.40625).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1357, -58.07692307692308).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1451, -57.916666666666664).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1488, -35.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1674, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1850, -55.833333333333336).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1990, -59.193548387096776).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2071, -59.70238095238095).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2168, -59.03846153846154).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2256, -57.916666666666664).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2371, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2435, -56.42857142857143).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2490, -57.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3703, -58.4375).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3865, -51.666666666666664).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4007, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4131, -58.333333333333336).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4700, -56.42857142857143).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1090, -45.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1135, -35.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1280, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1536, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1604, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2602, -53.75).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2834, -51.666666666666664).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3853, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3873, -55.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1085, -41.25).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1599, -18.333333333333336).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1908, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 3262, -53.75).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 4286, -53.75).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 100, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 169, -35.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 3953, -51.666666666666664).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 406, -30.833333333333332).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 975, -42.14285714285714).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1178, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2342, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2789, -56.42857142857143).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3052, -56.42857142857143).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3576, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 915, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1732, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3053, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 966, -35.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1083, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3635, -51.666666666666664).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 138, -39.16666666666667).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 217, -31.26865671641791).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 326, -16.25).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 392, -13.57142857142857).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1323, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1470, -58.89705882352941).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1543, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1806, -59.57627118644068).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2243, -59.62686567164179).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2279, -59.59016393442623).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2339, -59.13793103448276).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2454, -59.107142857142854).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2835, -59.30555555555556).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2870, -57.22222222222222).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2896, -59.13793103448276).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3459, -59.21875).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3575, -51.666666666666664).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3680, -59.57627118644068).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3894, -59.26470588235294).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4054, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4529, -59.13793103448276).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 424, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1676, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 587, -15.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 4219, -55.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 137, -56.47435897435898).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 187, -53.75).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 203, -36.973684210526315).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 342, -29.029850746268657).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 748, -36.5625).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1070, -35.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1263, -57.65625).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1703, -35.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1822, -59.583333333333336).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2079, -59.671052631578945).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2117, -59.675324675324674).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2140, -59.41860465116279).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2164, -59.13793103448276).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2250, -59.67948717948718).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2296, -56.875).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2338, -59.54545454545455).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2430, -51.666666666666664).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2744, -59.404761904761905).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2784, -57.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3017, -58.333333333333336).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3049, -59.166666666666664).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3097, -55.833333333333336).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3604, -59.107142857142854).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4692, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 525, -41.25).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 645, -35.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 662, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1159, -35.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1266, -49.583333333333336).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1412, -18.333333333333336).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1612, -35.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1981, -58.214285714285715).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2275, -55.833333333333336).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3026, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3386, -51.666666666666664).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3580, -57.916666666666664).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3636, -57.72727272727273).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4193, -55.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4351, -55.833333333333336).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4409, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4439, -51.666666666666664).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4544, -57.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 201, -46.76470588235294).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 395, -36.388888888888886).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 679, -50.27777777777778).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 690, -52.64705882352941).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 2166, -58.611111111111114).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1210, -18.333333333333336).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3602, -51.666666666666664).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 880, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1316, -16.25).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1472, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2469, -55.833333333333336).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2601, -55.833333333333336).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2786, -55.833333333333336).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3307, -55.833333333333336).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3880, -53.75).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 1216, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 218, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 650, -35.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 121, -18.333333333333336).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 263, -41.25).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 493, -42.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 630, -39.6875).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1061, -16.25).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1104, -18.333333333333336).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1554, -35.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1610, -55.588235294117645).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2113, -58.958333333333336).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2428, -57.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2632, -58.611111111111114).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2720, -53.75).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2976, -55.833333333333336).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2983, -58.80952380952381).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3084, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3259, -59.13793103448276).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3374, -59.166666666666664).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3463, -55.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3670, -55.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3710, -58.86363636363637).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4590, -53.75).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4639, -57.72727272727273).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 38, -29.444444444444443).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 385, -35.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1546, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1640, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2701, -55.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3368, -56.42857142857143).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3609, -57.22222222222222).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 732, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 980, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1170, -35.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 2326, -53.75).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 2812, -53.75).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 3928, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1437, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 459, -28.75).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 592, -31.875).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1282, -28.75).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1372, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1514, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1644, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1734, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2112, -57.916666666666664).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2196, -57.22222222222222).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3430, -51.666666666666664).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 474, -25.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 571, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1092, -35.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1708, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 3227, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 4550, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 152, -49.285714285714285).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 805, -35.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 883, -37.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 896, -45.416666666666664).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 984, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2334, -57.916666666666664).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 2693, -57.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3000, -57.916666666666664).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 3441, -57.22222222222222).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4168, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4655, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 231, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 290, -18.333333333333336).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 635, -31.875).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 955, -46.53846153846154).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1290, -35.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1465, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2125, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3076, -51.666666666666664).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3325, -55.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4027, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4499, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1074, -41.25).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1594, -41.25).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1639, -41.25).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 2281, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 2633, -53.75).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 4701, -53.75).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1609, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 2610, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1119, -35.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1619, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 3265, -51.666666666666664).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1458, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 4622, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 211, -25.625).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 238, -52.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 439, -55.270270270270274).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 458, -51.34615384615385).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 553, -35.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 578, -50.38461538461539).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 584, -49.285714285714285).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 723, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 741, -38.90625).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 797, -28.75).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 946, -57.794117647058826).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1056, -56.21212121212121).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1191, -56.25).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1367, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1506, -35.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2147, -59.21875).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2200, -59.193548387096776).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2582, -59.074074074074076).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 2779, -59.375).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3217, -58.75).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 3367, -58.4375).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 490, -41.25).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1675, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1682, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 781, -41.25).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 909, -47.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1136, -35.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1463, -35.0).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1602, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1646, -22.5).
krk:q([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 900001, -61.0).
krk:q([bk_edge(near), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 620, -14.166666666666664).
krk:q([bk_edge(near), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2351, -55.833333333333336).
krk:q([bk_edge(near), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 2628, -55.833333333333336).
krk:q([bk_edge(near), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3675, -55.833333333333336).
krk:q([bk_edge(near), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(open), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1134, -35.0).
krk:q([bk_edge(near), box(open), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1457, -35.0).
krk:q([bk_edge(near), box(open), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1998, -47.5).
krk:q([bk_edge(near), box(open), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3060, -47.5).
krk:q([bk_edge(near), box(open), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 4174, -51.666666666666664).
krk:q([bk_edge(near), box(open), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:q([bk_edge(near), box(open), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 790, -22.5).
krk:q([bk_edge(near), box(open), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 3190, -47.5).
krk:q([bk_edge(near), box(open), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 900001, -61.0).
krk:best_r_action([bk_edge(centre), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1445).
krk:best_r_action([bk_edge(centre), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 372).
krk:best_r_action([bk_edge(centre), box(box(4, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1117).
krk:best_r_action([bk_edge(centre), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1193).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 306).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 492).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 911).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 905).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1042).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 380).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 906).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1586).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1387).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1148).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 836).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 403).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 355).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 319).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 712).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1587).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1309).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1692).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1303).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1310).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1337).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 302).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1638).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1195).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 948).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1522).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 846).
krk:best_r_action([bk_edge(centre), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1271).
krk:best_r_action([bk_edge(corner), box(box(1, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 36).
krk:best_r_action([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1141).
krk:best_r_action([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 957).
krk:best_r_action([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 99).
krk:best_r_action([bk_edge(corner), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 255).
krk:best_r_action([bk_edge(corner), box(box(1, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 495).
krk:best_r_action([bk_edge(corner), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 18).
krk:best_r_action([bk_edge(corner), box(box(1, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1180).
krk:best_r_action([bk_edge(corner), box(box(1, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1617).
krk:best_r_action([bk_edge(corner), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1537).
krk:best_r_action([bk_edge(corner), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1016).
krk:best_r_action([bk_edge(corner), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 177).
krk:best_r_action([bk_edge(corner), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1288).
krk:best_r_action([bk_edge(corner), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 118).
krk:best_r_action([bk_edge(corner), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1718).
krk:best_r_action([bk_edge(corner), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 762).
krk:best_r_action([bk_edge(corner), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 270).
krk:best_r_action([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 917).
krk:best_r_action([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 453).
krk:best_r_action([bk_edge(corner), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 656).
krk:best_r_action([bk_edge(corner), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 81).
krk:best_r_action([bk_edge(corner), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1301).
krk:best_r_action([bk_edge(corner), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 4).
krk:best_r_action([bk_edge(corner), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1664).
krk:best_r_action([bk_edge(corner), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1409).
krk:best_r_action([bk_edge(corner), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 194).
krk:best_r_action([bk_edge(corner), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1123).
krk:best_r_action([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 301).
krk:best_r_action([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1468).
krk:best_r_action([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 2).
krk:best_r_action([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 561).
krk:best_r_action([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1098).
krk:best_r_action([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1095).
krk:best_r_action([bk_edge(corner), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 365).
krk:best_r_action([bk_edge(corner), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 107).
krk:best_r_action([bk_edge(corner), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 438).
krk:best_r_action([bk_edge(corner), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1054).
krk:best_r_action([bk_edge(corner), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1245).
krk:best_r_action([bk_edge(corner), box(box(2, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1370).
krk:best_r_action([bk_edge(corner), box(box(2, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1475).
krk:best_r_action([bk_edge(corner), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 20).
krk:best_r_action([bk_edge(corner), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 64).
krk:best_r_action([bk_edge(corner), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 78).
krk:best_r_action([bk_edge(corner), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 236).
krk:best_r_action([bk_edge(corner), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 591).
krk:best_r_action([bk_edge(corner), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 685).
krk:best_r_action([bk_edge(corner), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 120).
krk:best_r_action([bk_edge(corner), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 389).
krk:best_r_action([bk_edge(corner), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 794).
krk:best_r_action([bk_edge(corner), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 76).
krk:best_r_action([bk_edge(corner), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1395).
krk:best_r_action([bk_edge(corner), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 417).
krk:best_r_action([bk_edge(corner), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1353).
krk:best_r_action([bk_edge(corner), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1679).
krk:best_r_action([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 6).
krk:best_r_action([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 91).
krk:best_r_action([bk_edge(corner), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 447).
krk:best_r_action([bk_edge(corner), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 105).
krk:best_r_action([bk_edge(corner), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 759).
krk:best_r_action([bk_edge(corner), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1485).
krk:best_r_action([bk_edge(corner), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1130).
krk:best_r_action([bk_edge(corner), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1002).
krk:best_r_action([bk_edge(corner), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1025).
krk:best_r_action([bk_edge(corner), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 886).
krk:best_r_action([bk_edge(corner), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1553).
krk:best_r_action([bk_edge(corner), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 508).
krk:best_r_action([bk_edge(corner), box(box(3, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1561).
krk:best_r_action([bk_edge(corner), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1175).
krk:best_r_action([bk_edge(corner), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1623).
krk:best_r_action([bk_edge(corner), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1029).
krk:best_r_action([bk_edge(corner), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1275).
krk:best_r_action([bk_edge(corner), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 777).
krk:best_r_action([bk_edge(corner), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 795).
krk:best_r_action([bk_edge(corner), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 609).
krk:best_r_action([bk_edge(corner), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 657).
krk:best_r_action([bk_edge(corner), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1727).
krk:best_r_action([bk_edge(corner), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1631).
krk:best_r_action([bk_edge(corner), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 337).
krk:best_r_action([bk_edge(corner), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 485).
krk:best_r_action([bk_edge(corner), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 410).
krk:best_r_action([bk_edge(corner), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 276).
krk:best_r_action([bk_edge(corner), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1040).
krk:best_r_action([bk_edge(corner), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 534).
krk:best_r_action([bk_edge(corner), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1322).
krk:best_r_action([bk_edge(corner), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1060).
krk:best_r_action([bk_edge(corner), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 953).
krk:best_r_action([bk_edge(corner), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1121).
krk:best_r_action([bk_edge(corner), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 499).
krk:best_r_action([bk_edge(edge), box(box(1, 2)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 148).
krk:best_r_action([bk_edge(edge), box(box(1, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 53).
krk:best_r_action([bk_edge(edge), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 136).
krk:best_r_action([bk_edge(edge), box(box(1, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 35).
krk:best_r_action([bk_edge(edge), box(box(1, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1232).
krk:best_r_action([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 340).
krk:best_r_action([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1182).
krk:best_r_action([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1001).
krk:best_r_action([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 812).
krk:best_r_action([bk_edge(edge), box(box(1, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 141).
krk:best_r_action([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1181).
krk:best_r_action([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 532).
krk:best_r_action([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 1000).
krk:best_r_action([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 140).
krk:best_r_action([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 17).
krk:best_r_action([bk_edge(edge), box(box(1, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1628).
krk:best_r_action([bk_edge(edge), box(box(1, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1616).
krk:best_r_action([bk_edge(edge), box(box(1, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1276).
krk:best_r_action([bk_edge(edge), box(box(1, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1460).
krk:best_r_action([bk_edge(edge), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1538).
krk:best_r_action([bk_edge(edge), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1459).
krk:best_r_action([bk_edge(edge), box(box(1, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 739).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 175).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 176).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 178).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1284).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 409).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 223).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 186).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 117).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 675).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 746).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 483).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 185).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 116).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 661).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 844).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 184).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 1220).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 286).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 269).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 889).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1403).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 452).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 557).
krk:best_r_action([bk_edge(edge), box(box(1, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1279).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1179).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 1665).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 80).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 51).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 611).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 253).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1533).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1447).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1516).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 82).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 598).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 473).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1656).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1228).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 289).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1729).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 1655).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 3).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 538).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 689).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 50).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 822).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 537).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 649).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1063).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 536).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 851).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 655).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 449).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 49).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 636).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 48).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 721).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 275).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 719).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 288).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 287).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 182).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1094).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 818).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 297).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1).
krk:best_r_action([bk_edge(edge), box(box(1, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 562).
krk:best_r_action([bk_edge(edge), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 44).
krk:best_r_action([bk_edge(edge), box(box(2, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 98).
krk:best_r_action([bk_edge(edge), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 939).
krk:best_r_action([bk_edge(edge), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1053).
krk:best_r_action([bk_edge(edge), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1606).
krk:best_r_action([bk_edge(edge), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1476).
krk:best_r_action([bk_edge(edge), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1716).
krk:best_r_action([bk_edge(edge), box(box(2, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 943).
krk:best_r_action([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1010).
krk:best_r_action([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 63).
krk:best_r_action([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 96).
krk:best_r_action([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 65).
krk:best_r_action([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1106).
krk:best_r_action([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 250).
krk:best_r_action([bk_edge(edge), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 16).
krk:best_r_action([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1707).
krk:best_r_action([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1080).
krk:best_r_action([bk_edge(edge), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 14).
krk:best_r_action([bk_edge(edge), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1332).
krk:best_r_action([bk_edge(edge), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1177).
krk:best_r_action([bk_edge(edge), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1008).
krk:best_r_action([bk_edge(edge), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 93).
krk:best_r_action([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1362).
krk:best_r_action([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 919).
krk:best_r_action([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 388).
krk:best_r_action([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 130).
krk:best_r_action([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 167).
krk:best_r_action([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1423).
krk:best_r_action([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 390).
krk:best_r_action([bk_edge(edge), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 115).
krk:best_r_action([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 894).
krk:best_r_action([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1384).
krk:best_r_action([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 61).
krk:best_r_action([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 619).
krk:best_r_action([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 465).
krk:best_r_action([bk_edge(edge), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 222).
krk:best_r_action([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1680).
krk:best_r_action([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1219).
krk:best_r_action([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 228).
krk:best_r_action([bk_edge(edge), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 273).
krk:best_r_action([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1579).
krk:best_r_action([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1580).
krk:best_r_action([bk_edge(edge), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 416).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 90).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1698).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 209).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 429).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1607).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 927).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 92).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 850).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 156).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 104).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 444).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1515).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 426).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 448).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1103).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 893).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 521).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 122).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 726).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 573).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 472).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1467).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 605).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 606).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1466).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1416).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 179).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1368).
krk:best_r_action([bk_edge(edge), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1342).
krk:best_r_action([bk_edge(edge), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 967).
krk:best_r_action([bk_edge(edge), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 509).
krk:best_r_action([bk_edge(edge), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 643).
krk:best_r_action([bk_edge(edge), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1627).
krk:best_r_action([bk_edge(edge), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1405).
krk:best_r_action([bk_edge(edge), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1333).
krk:best_r_action([bk_edge(edge), box(box(3, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 362).
krk:best_r_action([bk_edge(edge), box(box(3, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1007).
krk:best_r_action([bk_edge(edge), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 400).
krk:best_r_action([bk_edge(edge), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 160).
krk:best_r_action([bk_edge(edge), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 701).
krk:best_r_action([bk_edge(edge), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 638).
krk:best_r_action([bk_edge(edge), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1133).
krk:best_r_action([bk_edge(edge), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 566).
krk:best_r_action([bk_edge(edge), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 843).
krk:best_r_action([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 621).
krk:best_r_action([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1626).
krk:best_r_action([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1358).
krk:best_r_action([bk_edge(edge), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 22).
krk:best_r_action([bk_edge(edge), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 699).
krk:best_r_action([bk_edge(edge), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 644).
krk:best_r_action([bk_edge(edge), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 728).
krk:best_r_action([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 681).
krk:best_r_action([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1327).
krk:best_r_action([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1632).
krk:best_r_action([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1015).
krk:best_r_action([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 590).
krk:best_r_action([bk_edge(edge), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 694).
krk:best_r_action([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1673).
krk:best_r_action([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 488).
krk:best_r_action([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1334).
krk:best_r_action([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 920).
krk:best_r_action([bk_edge(edge), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 539).
krk:best_r_action([bk_edge(edge), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 494).
krk:best_r_action([bk_edge(edge), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 486).
krk:best_r_action([bk_edge(edge), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 128).
krk:best_r_action([bk_edge(edge), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1383).
krk:best_r_action([bk_edge(edge), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1202).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 132).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 381).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1474).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 133).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 907).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1366).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1113).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1065).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1714).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1635).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 300).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1197).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1378).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1392).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 686).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 934).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1329).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1069).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 559).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 349).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 271).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1066).
krk:best_r_action([bk_edge(edge), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 296).
krk:best_r_action([bk_edge(edge), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 5).
krk:best_r_action([bk_edge(edge), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 19).
krk:best_r_action([bk_edge(edge), box(open), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1285).
krk:best_r_action([bk_edge(edge), box(open), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1164).
krk:best_r_action([bk_edge(mid), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1711).
krk:best_r_action([bk_edge(mid), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 102).
krk:best_r_action([bk_edge(mid), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 506).
krk:best_r_action([bk_edge(mid), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 360).
krk:best_r_action([bk_edge(mid), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 1270).
krk:best_r_action([bk_edge(mid), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1526).
krk:best_r_action([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 865).
krk:best_r_action([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 476).
krk:best_r_action([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1677).
krk:best_r_action([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 930).
krk:best_r_action([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 708).
krk:best_r_action([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 785).
krk:best_r_action([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1600).
krk:best_r_action([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 246).
krk:best_r_action([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 456).
krk:best_r_action([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 280).
krk:best_r_action([bk_edge(mid), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 12).
krk:best_r_action([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1172).
krk:best_r_action([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 586).
krk:best_r_action([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 241).
krk:best_r_action([bk_edge(mid), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 164).
krk:best_r_action([bk_edge(mid), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 971).
krk:best_r_action([bk_edge(mid), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 579).
krk:best_r_action([bk_edge(mid), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 840).
krk:best_r_action([bk_edge(mid), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 554).
krk:best_r_action([bk_edge(mid), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 807).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1712).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 838).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 84).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 1539).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1023).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1430).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1209).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1433).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 775).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 935).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1204).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 414).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 973).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1139).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 545).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 899).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1388).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1589).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 738).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1420).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1726).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1558).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1429).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1037).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 9).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 55).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 799).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 784).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 109).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 379).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 981).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1565).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 855).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 26).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1223).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1039).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1493).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1724).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 25).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1603).
krk:best_r_action([bk_edge(mid), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1549).
krk:best_r_action([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1498).
krk:best_r_action([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 929).
krk:best_r_action([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1058).
krk:best_r_action([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1508).
krk:best_r_action([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1115).
krk:best_r_action([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 397).
krk:best_r_action([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1295).
krk:best_r_action([bk_edge(mid), box(box(4, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1418).
krk:best_r_action([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 671).
krk:best_r_action([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 371).
krk:best_r_action([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1258).
krk:best_r_action([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1116).
krk:best_r_action([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1194).
krk:best_r_action([bk_edge(mid), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1190).
krk:best_r_action([bk_edge(mid), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1507).
krk:best_r_action([bk_edge(mid), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 614).
krk:best_r_action([bk_edge(mid), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1192).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 83).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1077).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 404).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1313).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 240).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 986).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 307).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 359).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 817).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1163).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 670).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 900).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1615).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 282).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 501).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 854).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1012).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 974).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 707).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 914).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1318).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 153).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 277).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1339).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1145).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 877).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 354).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 599).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 195).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 239).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1390).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1597).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1634).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1185).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1492).
krk:best_r_action([bk_edge(mid), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1722).
krk:best_r_action([bk_edge(mid), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 344).
krk:best_r_action([bk_edge(mid), box(open), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1161).
krk:best_r_action([bk_edge(near), box(box(2, 2)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 940).
krk:best_r_action([bk_edge(near), box(box(2, 2)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1570).
krk:best_r_action([bk_edge(near), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 1140).
krk:best_r_action([bk_edge(near), box(box(2, 2)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1480).
krk:best_r_action([bk_edge(near), box(box(2, 2)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1577).
krk:best_r_action([bk_edge(near), box(box(2, 2)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1101).
krk:best_r_action([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 295).
krk:best_r_action([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1176).
krk:best_r_action([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 95).
krk:best_r_action([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1593).
krk:best_r_action([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 471).
krk:best_r_action([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 730).
krk:best_r_action([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1440).
krk:best_r_action([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 435).
krk:best_r_action([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 15).
krk:best_r_action([bk_edge(near), box(box(2, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 323).
krk:best_r_action([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1439).
krk:best_r_action([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 345).
krk:best_r_action([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 42).
krk:best_r_action([bk_edge(near), box(box(2, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 146).
krk:best_r_action([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1518).
krk:best_r_action([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 213).
krk:best_r_action([bk_edge(near), box(box(2, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 468).
krk:best_r_action([bk_edge(near), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 997).
krk:best_r_action([bk_edge(near), box(box(2, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 378).
krk:best_r_action([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 387).
krk:best_r_action([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 768).
krk:best_r_action([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 230).
krk:best_r_action([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1046).
krk:best_r_action([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 481).
krk:best_r_action([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 418).
krk:best_r_action([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 581).
krk:best_r_action([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 874).
krk:best_r_action([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 114).
krk:best_r_action([bk_edge(near), box(box(2, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 825).
krk:best_r_action([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 735).
krk:best_r_action([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 570).
krk:best_r_action([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 519).
krk:best_r_action([bk_edge(near), box(box(2, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 166).
krk:best_r_action([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1566).
krk:best_r_action([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1044).
krk:best_r_action([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1089).
krk:best_r_action([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 580).
krk:best_r_action([bk_edge(near), box(box(2, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 272).
krk:best_r_action([bk_edge(near), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1118).
krk:best_r_action([bk_edge(near), box(box(2, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1452).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 155).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 87).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1662).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 430).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 145).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 30).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 512).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 171).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 866).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 157).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1713).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1340).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 574).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1642).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1376).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 601).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 706).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 58).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 150).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1314).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 189).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 29).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 1449).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1240).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 588).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 602).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 376).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 232).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1243).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 1704).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 415).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 268).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 291).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 292).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 1630).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 763).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 518).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1011).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1705).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1088).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 1233).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 960).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 517).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 66).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 683).
krk:best_r_action([bk_edge(near), box(box(2, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 725).
krk:best_r_action([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 827).
krk:best_r_action([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 13).
krk:best_r_action([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1131).
krk:best_r_action([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 333).
krk:best_r_action([bk_edge(near), box(box(3, 3)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 361).
krk:best_r_action([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1417).
krk:best_r_action([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 639).
krk:best_r_action([bk_edge(near), box(box(3, 3)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1431).
krk:best_r_action([bk_edge(near), box(box(3, 3)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 469).
krk:best_r_action([bk_edge(near), box(box(3, 3)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1221).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 757).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 778).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 876).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 398).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 165).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 75).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 247).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 74).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 568).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1681).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 318).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 73).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1019).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 555).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 475).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1352).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 567).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 863).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1004).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1701).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 612).
krk:best_r_action([bk_edge(near), box(box(3, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1351).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 541).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1229).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 926).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 41).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 801).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 57).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 443).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 903).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1299).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 936).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 932).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 144).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 714).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1715).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1502).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 829).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 600).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1300).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 208).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 69).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1291).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 783).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1173).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 1108).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 314).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 798).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1730).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1685).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 806).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1710).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 514).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 623).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(outside)], 278).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1495).
krk:best_r_action([bk_edge(near), box(box(3, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 841).
krk:best_r_action([bk_edge(near), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 680).
krk:best_r_action([bk_edge(near), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 734).
krk:best_r_action([bk_edge(near), box(box(4, 4)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 875).
krk:best_r_action([bk_edge(near), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1171).
krk:best_r_action([bk_edge(near), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 632).
krk:best_r_action([bk_edge(near), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1203).
krk:best_r_action([bk_edge(near), box(box(4, 4)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1259).
krk:best_r_action([bk_edge(near), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1520).
krk:best_r_action([bk_edge(near), box(box(4, 4)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 615).
krk:best_r_action([bk_edge(near), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 613).
krk:best_r_action([bk_edge(near), box(box(4, 4)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1293).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 549).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1280).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1599).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(line)], 100).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1178).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 915).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1083).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 392).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 424).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1676).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d2), l_pattern(yes), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 587).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 342).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1412).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 395).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1210).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1316).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(yes), wk_box(line)], 1216).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d3), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 218).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 1061).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1640).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 732).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1437).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 1514).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 571).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(d4), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1708).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(inside)], 984).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 290).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(yes), wk_box(inside)], 1074).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(inside)], 1609).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(no), rook_protected(yes), rook_threatened(no), wk_box(line)], 1619).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(line)], 1458).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(no), rook_threatened(no), wk_box(outside)], 723).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(line)], 1675).
krk:best_r_action([bk_edge(near), box(box(4, 5)), king_dist(far), l_pattern(no), opposition(no), rook_divides(yes), rook_protected(yes), rook_threatened(no), wk_box(outside)], 1602).
krk:best_r_action([bk_edge(near), box(open), king_dist(d2), l_pattern(no), opposition(yes), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 620).
krk:best_r_action([bk_edge(near), box(open), king_dist(d3), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 1134).
krk:best_r_action([bk_edge(near), box(open), king_dist(d4), l_pattern(no), opposition(no), rook_divides(no), rook_protected(no), rook_threatened(no), wk_box(line)], 790).
