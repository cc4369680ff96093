:- module(flight, []).

/** <module> Learning to fly: the chapter's relations and stick r-actions

State term, built in Python from the navigation features (plain numbers, degrees and feet):

    flight(Dist, Elev, Orient, Roll, RollTrend, BankErr, ElevTrend)

  - Dist: 3-D distance to the current goal (ft);
  - Elev: line of sight to the goal minus the flight-path angle (deg, positive = goal above);
  - Orient: bearing to the goal minus heading (deg, negative = goal on the left);
  - Roll: bank (deg, negative = left wing down); RollTrend: change of bank since the previous
    control step (deg per step);
  - BankErr: bank minus the bank a heading-error law commands (extended rule set only);
  - ElevTrend: change of Elev since the previous step (deg per step, extended rule set only).

  For the compact rule set (al_c, el_c) Python fills two slots differently: Elev is the
  flight-path error against the PID pilot's commanded path (line of sight clipped to
  +-12 deg, minus the flight path) and BankErr uses the heading-error law limited to
  +-40 deg and 0 within 600 ft of the goal (wings level through the window); see
  pyrelrl/flight/pilots.py (DiscretePilot) and pyrelrl/flight/relational.py.

Kinds (learning problems):

  - el: the chapter's elevation controller (Exhibit 4): distance_goal + elevation_goal,
    3 x 5 x 5 = 75 possible r-actions;
  - al: the chapter's aileron controller (Exhibit 5): distance_goal + orientation_goal +
    plane_rol + plane_rol_trend, 3 x 5 x 5 x 3 x 5 = 1,125 possible r-actions;
  - al_x, el_x: an extended rule set (not the chapter's): al_x replaces plane_rol by
    bank_error (finer bands: level within 3 deg, far beyond 15 deg), el_x replaces
    elevation_goal by the finer elevation_error and adds elevation_trend and plane_bank.
  - al_c, el_c: the compact rule set (not the chapter's): only what an inner control loop
    needs, so every r-state is visited often and the experts' votes are well supported.
    al_c = bank_error + plane_rol_trend (15 r-states; the goal enters only through the
    commanded bank); el_c = path_error (flight-path error against the commanded path, the
    line of sight to the goal; bands 0.5/3 deg) + elevation_trend + bank_level (level /
    banked / steep: how much back pressure a turn needs), 45 r-states.

The action of both controllers is move_stick(Label); the label is a band of stick X (al,
al_x) or stick Y (el, el_x). Python turns a continuous stick into a label with the bands
below (stick_x_band/2, stick_y_band/2) and executes a label at stick_x_value/2 or
stick_y_value/2 (the chapter's values).

Band edges: a value exactly on an edge belongs to the inner (smaller magnitude) band, e.g.
an elevation of exactly 5 deg is in_front and of exactly 30 deg is up.
*/

:- dynamic r_action/4, r_action/5.
:- multifile r_action/4, r_action/5.

%   The chapter's features (Exhibits 4 and 5), then the extended set.
feature(el, distance_goal).
feature(el, elevation_goal).
feature(al, distance_goal).
feature(al, orientation_goal).
feature(al, plane_rol).
feature(al, plane_rol_trend).
feature(al_x, distance_goal).
feature(al_x, orientation_goal).
feature(al_x, bank_error).
feature(al_x, plane_rol_trend).
feature(el_x, distance_goal).
feature(el_x, elevation_error).
feature(el_x, elevation_trend).
feature(el_x, plane_bank).
feature(al_c, bank_error).
feature(al_c, plane_rol_trend).
feature(el_c, path_error).
feature(el_c, elevation_trend).
feature(el_c, bank_level).

%!  action_value(?Kind, ?Action) is nondet.
%   The generalized actions of each kind (for the all-r-actions generator).
action_value(al, move_stick(V)) :- stick_x_label(V).
action_value(el, move_stick(V)) :- stick_y_label(V).
action_value(al_x, move_stick(V)) :- stick_x_label(V).
action_value(el_x, move_stick(V)) :- stick_y_label(V).
action_value(al_c, move_stick(V)) :- stick_x_label(V).
action_value(el_c, move_stick(V)) :- stick_y_label(V).

%!  feature_value(?Name, ?Value) is nondet.
%   Every value a feature can take (for the all-r-actions generator).
feature_value(distance_goal, V) :- member(V, [close, near, far]).
feature_value(elevation_goal, V) :- member(V, [far_up, up, in_front, down, far_down]).
feature_value(orientation_goal, V) :- member(V, [far_left, left, in_front, right, far_right]).
feature_value(plane_rol, V) :- member(V, [far_left, left, horizontal, right, far_right]).
feature_value(plane_rol_trend, V) :- member(V, [inc, std, dec]).
feature_value(bank_error, V) :- member(V, [far_left, left, level, right, far_right]).
feature_value(elevation_error, V) :- member(V, [far_up, up, in_front, down, far_down]).
feature_value(elevation_trend, V) :- member(V, [inc, std, dec]).
feature_value(plane_bank, V) :- member(V, [level, banked]).
feature_value(path_error, V) :- member(V, [far_up, up, in_front, down, far_down]).
feature_value(bank_level, V) :- member(V, [level, banked, steep]).

%!  stick_x_label(?Label) is nondet.
stick_x_label(V) :- member(V, [farleft, left, nil, right, farright]).

%!  stick_y_label(?Label) is nondet.
stick_y_label(V) :- member(V, [fardown, down, nil, up, farup]).

%!  move_stick(?Label) is nondet.
%   A stick label of either axis (the predicate_action of Exhibits 4 and 5).
move_stick(V) :- stick_x_label(V).
move_stick(V) :- stick_y_label(V), \+ stick_x_label(V).

% -- the chapter's relations ------------------------------------------------------------------

%!  distance_goal(+State, -Dist) is det.
%   close (< 100 ft), near (100-1,000 ft), far (> 1,000 ft).
distance_goal(flight(D, _, _, _, _, _, _), V) :-
    (   D < 100 -> V = close
    ;   D =< 1000 -> V = near
    ;   V = far
    ).

%!  elevation_goal(+State, -Elev) is det.
%   Goal elevation seen from the flight path: far_up (> 30 deg), up (5-30), in_front
%   (-5..5), down (-30..-5), far_down (< -30).
elevation_goal(flight(_, E, _, _, _, _, _), V) :-
    band5(E, 5, 30, far_down, down, in_front, up, far_up, V).

%!  orientation_goal(+State, -Orient) is det.
%   far_left (< -30 deg), left (-30..-5), in_front (-5..5), right (5..30), far_right (> 30).
orientation_goal(flight(_, _, O, _, _, _, _), V) :-
    band5(O, 5, 30, far_left, left, in_front, right, far_right, V).

%!  plane_rol(+State, -Roll) is det.
%   far_left (< -30 deg), left (-30..-5), horizontal (-5..5), right (5..30), far_right (> 30).
plane_rol(flight(_, _, _, R, _, _, _), V) :-
    band5(R, 5, 30, far_left, left, horizontal, right, far_right, V).

%!  plane_rol_trend(+State, -Trend) is det.
%   inc (bank grew by more than 1 deg this step), std (-1..1), dec (fell by more than 1).
plane_rol_trend(flight(_, _, _, _, T, _, _), V) :-
    band3(T, 1, dec, std, inc, V).

% -- the extended relations (not in the chapter) -----------------------------------------------

%!  bank_error(+State, -Err) is det.
%   Bank minus commanded bank: far_left (< -15 deg), left (-15..-3), level (-3..3), right
%   (3..15), far_right (> 15).
bank_error(flight(_, _, _, _, _, B, _), V) :-
    band5(B, 3, 15, far_left, left, level, right, far_right, V).

%!  elevation_error(+State, -Elev) is det.
%   As elevation_goal with finer bands: in_front -1..1 deg, up/down to 5, far beyond 5.
elevation_error(flight(_, E, _, _, _, _, _), V) :-
    band5(E, 1, 5, far_down, down, in_front, up, far_up, V).

%!  elevation_trend(+State, -Trend) is det.
%   inc (the goal rose by more than 0.1 deg in the flight-path frame this step), std, dec.
elevation_trend(flight(_, _, _, _, _, _, T), V) :-
    band3(T, 0.1, dec, std, inc, V).

%!  plane_bank(+State, -Bank) is det.
%   level (|bank| =< 20 deg) or banked: a banked wing needs back pressure to hold the path.
plane_bank(flight(_, _, _, R, _, _, _), V) :-
    (   abs(R) =< 20 -> V = level
    ;   V = banked
    ).

%!  path_error(+State, -Err) is det.
%   Commanded flight path (the line of sight to the goal) minus the flight path: far_up
%   (> 3 deg: climb more), up (0.5-3), in_front (-0.5..0.5), down, far_down (< -3).
path_error(flight(_, E, _, _, _, _, _), V) :-
    band5(E, 0.5, 3, far_down, down, in_front, up, far_up, V).

%!  bank_level(+State, -Bank) is det.
%   level (|bank| =< 15 deg), banked (15-35 deg) or steep (> 35 deg).
bank_level(flight(_, _, _, R, _, _, _), V) :-
    A is abs(R),
    (   A =< 15 -> V = level
    ;   A =< 35 -> V = banked
    ;   V = steep
    ).

% -- stick bands (continuous stick -> label) and execution values -----------------------------

%!  stick_x_band(+X, -Label) is det.
%   farleft (< -0.1), left (-0.1..-0.03), nil (-0.03..0.03), right (0.03..0.1), farright (> 0.1).
stick_x_band(X, V) :-
    band5(X, 0.03, 0.1, farleft, left, nil, right, farright, V).

%!  stick_y_band(+Y, -Label) is det.
%   fardown (> 0.4), down (0.3-0.4), nil (0.2-0.3), up (0.1-0.2), farup (< 0.1); larger Y
%   pushes the nose down. Edges belong to the band nearer 0.25 (nil).
stick_y_band(Y, V) :-
    D is Y - 0.25,
    band5(D, 0.05, 0.15, farup, up, nil, down, fardown, V).

%!  stick_x_value(?Label, ?X) is nondet.
%   The stick X at which a label is executed (the chapter's values).
stick_x_value(farleft, -0.15).
stick_x_value(left, -0.05).
stick_x_value(nil, -0.01).
stick_x_value(right, 0.05).
stick_x_value(farright, 0.15).

%!  stick_y_value(?Label, ?Y) is nondet.
stick_y_value(fardown, 0.45).
stick_y_value(down, 0.35).
stick_y_value(nil, 0.25).
stick_y_value(up, 0.15).
stick_y_value(farup, 0.05).

% -- helpers ------------------------------------------------------------------------------------

%!  band5(+X, +Inner, +Outer, -FarNeg, -Neg, -Mid, -Pos, -FarPos, -V) is det.
%   Five symmetric bands: |X| =< Inner is Mid, up to Outer Neg/Pos, beyond FarNeg/FarPos.
band5(X, In, Out, FN, N, M, P, FP, V) :-
    (   X > Out -> V = FP
    ;   X > In -> V = P
    ;   X >= -In -> V = M
    ;   X >= -Out -> V = N
    ;   V = FN
    ).

%!  band3(+X, +Edge, -Neg, -Mid, -Pos, -V) is det.
band3(X, E, N, M, P, V) :-
    (   X > E -> V = P
    ;   X >= -E -> V = M
    ;   V = N
    ).
