:- module(robot, []).

/** <module> Mobile robot: relations over natural landmarks for navigating and following

The state term is built in Python (pyrelrl.robot.state.state_term) from one laser scan,
the rear sonars, the extracted landmarks and the task:

    robot(Place, Goal, Route, Leader, Free, Doors, Walls, Corners, Obstacles)

  - Place: in_room, in_door, in_corridor, in_intersection (the place classifier's answer);
  - Goal = goal(Angle, Dist): the task's goal (navigate) or the leader robot (follow);
  - Route = route(Angle, Dist): the next point of the global route, 0.6 m ahead along it
    (navigate: the planner's route on the map; follow: the leader's trail);
  - Leader = leader(Angle, Dist, Finished) or the atom none (navigate);
  - Free = free(Ahead, Left, Right): free range in metres from the robot's centre along a
    0.56 m wide lane straight ahead, and the nearest laser range on the left (45..90 deg)
    and right (-90..-45 deg);
  - Doors = [door(Angle, Dist)], Walls = [wall(Angle, Dist, Length)],
    Corners = [corner(Angle, Dist)], Obstacles = [obstacle(Angle, Dist)].

Angles are degrees in the robot frame (0 = ahead, positive = left), distances metres.

Two sets of features (kinds):

  - navigate, follow: the features learned with by default. route_position,
    route_heading, free_ahead, side_clearance, goal_reached (+ leader_gap for follow). They
    are the remedies of docs/calibration.md "Robot probe": a free-range-ahead feature, a
    finer heading inside the front sector, no nearest-wall-only view of the world.
  - chapter_navigate, chapter_follow: the chapter's relations exactly: place,
    doors_detected, walls_detected, corners_detected, obstacles_detected, goal_position,
    goal_reached.

Orientation sectors of 45 degrees: front [-22.5, 22.5), front_left [22.5, 67.5),
left [67.5, 112.5), back_left [112.5, 157.5), back [157.5, 202.5), back_right
[-157.5, -112.5), right [-112.5, -67.5), front_right [-67.5, -22.5) (lower edge inclusive,
counter-clockwise). Distance bands: hit [0, 0.3), close [0.3, 1.5), near [1.5, 4), far >= 4.
Wall sizes: small < 1.5 (the extractor drops walls under 0.15 m), medium [1.5, 4), large >= 4.
Every detected-landmark feature reports the *nearest* landmark of its type, or none.

Actions: go_forward, go_back, turn_right, turn_left.
*/

:- dynamic r_action/4, r_action/5.
:- multifile r_action/4, r_action/5.

:- use_module(library(lists), [member/2]).

%!  feature(?Kind, ?Name) is nondet.
%   The features of each kind (learning problem).
feature(navigate, route_position).
feature(navigate, route_heading).
feature(navigate, free_ahead).
feature(navigate, side_clearance).
feature(navigate, goal_reached).
feature(follow, route_position).
feature(follow, route_heading).
feature(follow, free_ahead).
feature(follow, side_clearance).
feature(follow, leader_gap).
feature(follow, goal_reached).
feature(chapter_navigate, F) :- chapter_feature(F).
feature(chapter_follow, F) :- chapter_feature(F).

%!  chapter_feature(?Name) is nondet.
%   The chapter's relations for the robot.
chapter_feature(place).
chapter_feature(doors_detected).
chapter_feature(walls_detected).
chapter_feature(corners_detected).
chapter_feature(obstacles_detected).
chapter_feature(goal_position).
chapter_feature(goal_reached).

%!  action(?Action) is nondet.
%   The primitive (discrete) actions.
action(go_forward).
action(go_back).
action(turn_right).
action(turn_left).

%!  action_value(?Kind, ?Action) is nondet.
%   Generalized actions per kind, for the all-r-actions generator.
action_value(K, A) :- feature(K, goal_reached), action(A).

%!  feature_value(?Name, ?Value) is nondet.
%   The possible values of every feature (for the all-r-actions generator).
feature_value(route_position, pos(O, D)) :- sector(O), band(D).
feature_value(route_heading, V) :- member(V, [ahead, slight_left, slight_right, off]).
feature_value(free_ahead, V) :- member(V, [blocked, tight, open]).
feature_value(side_clearance, V) :- member(V, [ok, left_tight, right_tight, both_tight]).
feature_value(leader_gap, V) :- member(V, [too_close, ok, far]).
feature_value(goal_reached, V) :- member(V, [true, false]).
feature_value(place, V) :- member(V, [in_room, in_door, in_corridor, in_intersection]).
feature_value(goal_position, pos(O, D)) :- sector(O), band(D).
feature_value(doors_detected, V) :- landmark_value(V).
feature_value(corners_detected, V) :- landmark_value(V).
feature_value(obstacles_detected, V) :- landmark_value(V).
feature_value(walls_detected, none).
feature_value(walls_detected, wall(O, D, S)) :- sector(O), band(D), size(S).

landmark_value(none).
landmark_value(pos(O, D)) :- sector(O), band(D).

%!  sector(?Sector) is nondet.
%   The eight orientation sectors, counter-clockwise from front.
sector(front).
sector(front_left).
sector(left).
sector(back_left).
sector(back).
sector(back_right).
sector(right).
sector(front_right).

%!  band(?Band) is nondet.
%   The distance bands.
band(hit).
band(close).
band(near).
band(far).

%!  size(?Size) is nondet.
%   The wall size bands.
size(small).
size(medium).
size(large).

% ---------------------------------------------------------------------------------------
% Discretisation

%!  orientation(+AngleDeg, -Sector) is det.
%   The 45-degree sector of an angle (any real number of degrees).
orientation(A, S) :-
    I is floor((A + 22.5) / 45.0) mod 8,
    nth_sector(I, S).

nth_sector(0, front).
nth_sector(1, front_left).
nth_sector(2, left).
nth_sector(3, back_left).
nth_sector(4, back).
nth_sector(5, back_right).
nth_sector(6, right).
nth_sector(7, front_right).

%!  distance_band(+Dist, -Band) is det.
%   hit below 0.3 m, close below 1.5 m, near below 4 m, far beyond.
distance_band(D, B) :-
    (   D < 0.3 -> B = hit
    ;   D < 1.5 -> B = close
    ;   D < 4.0 -> B = near
    ;   B = far
    ).

%!  wall_size(+Length, -Size) is det.
%   small below 1.5 m, medium below 4 m, large beyond.
wall_size(L, S) :-
    (   L < 1.5 -> S = small
    ;   L < 4.0 -> S = medium
    ;   S = large
    ).

%!  position(+Angle, +Dist, -Pos) is det.
%   pos(Sector, Band) of a point seen at Angle and Dist.
position(A, D, pos(O, B)) :-
    orientation(A, O),
    distance_band(D, B).

% ---------------------------------------------------------------------------------------
% The chapter's relations

%!  place(+State, -Place) is det.
%   Where the robot is: in_room, in_door, in_corridor or in_intersection.
place(robot(P, _, _, _, _, _, _, _, _), P).

%!  doors_detected(+State, -Door) is det.
%   pos(Sector, Band) of the nearest door, or none.
doors_detected(robot(_, _, _, _, _, Ds, _, _, _), V) :-
    nearest(Ds, V).

%!  corners_detected(+State, -Corner) is det.
%   pos(Sector, Band) of the nearest corner, or none.
corners_detected(robot(_, _, _, _, _, _, _, Cs, _), V) :-
    nearest(Cs, V).

%!  obstacles_detected(+State, -Obstacle) is det.
%   pos(Sector, Band) of the nearest obstacle (laser cluster or sonar echo), or none.
obstacles_detected(robot(_, _, _, _, _, _, _, _, Os), V) :-
    nearest(Os, V).

%!  walls_detected(+State, -Wall) is det.
%   wall(Sector, Band, Size) of the nearest wall, or none.
walls_detected(robot(_, _, _, _, _, _, Ws, _, _), V) :-
    (   Ws == []
    ->  V = none
    ;   findall(D-w(A, L), member(wall(A, D, L), Ws), Ps),
        keysort(Ps, [D-w(A, L)|_]),
        orientation(A, O),
        distance_band(D, B),
        wall_size(L, S),
        V = wall(O, B, S)
    ).

%!  nearest(+Landmarks, -Value) is det.
%   pos(Sector, Band) of the landmark with the smallest distance (2nd argument), or none.
nearest([], none) :- !.
nearest(Ls, V) :-
    findall(D-A, (member(L, Ls), arg(1, L, A), arg(2, L, D)), Ps),
    keysort(Ps, [D-A|_]),
    position(A, D, V).

%!  landmarks_detected(+State, +Type, -All) is det.
%   Every landmark of Type (door, wall, corner, obstacle) as a list of
%   [Sector, Band, Angle, Dist] entries, as in the chapter's doors_detected([front, close,
%   -12.57, 1.27]); not a feature (several values), a query helper for users.
landmarks_detected(robot(_, _, _, _, _, Ds, Ws, Cs, Os), Type, All) :-
    type_list(Type, Ds, Ws, Cs, Os, Ls),
    findall([O, B, A, D],
            ( member(L, Ls), arg(1, L, A), arg(2, L, D),
              orientation(A, O), distance_band(D, B) ),
            All).

type_list(door, Ds, _, _, _, Ds).
type_list(wall, _, Ws, _, _, Ws).
type_list(corner, _, _, Cs, _, Cs).
type_list(obstacle, _, _, _, Os, Os).

%!  goal_position(+State, -Pos) is det.
%   pos(Sector, Band) of the goal (navigate) or of the leader robot (follow).
goal_position(robot(_, goal(A, D), _, _, _, _, _, _, _), V) :-
    position(A, D, V).

%!  goal_reached(+State, -Reached) is det.
%   true when the navigation goal is within 0.5 m, or when the leader has finished its
%   path and the follower is within 1.6 m of it; false otherwise.
goal_reached(robot(_, goal(_, D), _, Leader, _, _, _, _, _), V) :-
    (   Leader == none
    ->  ( D < 0.5 -> V = true ; V = false )
    ;   Leader = leader(_, LD, Finished),
        ( Finished == true, LD =< 1.6 -> V = true ; V = false )
    ).

% ---------------------------------------------------------------------------------------
% Extended relations (the remedies of docs/calibration.md, "Robot probe")

%!  route_position(+State, -Pos) is det.
%   pos(Sector, Band) of the next route point (0.6 m ahead along the route or trail).
route_position(robot(_, _, route(A, D), _, _, _, _, _, _), V) :-
    position(A, D, V).

%!  route_heading(+State, -Heading) is det.
%   A finer look inside the front sector: ahead within 8 degrees, slight_left or
%   slight_right up to the sector's 22.5 degrees, off outside the front sector.
route_heading(robot(_, _, route(A0, _), _, _, _, _, _, _), V) :-
    A is A0 - 360.0 * round(A0 / 360.0),
    (   A >= -8.0, A < 8.0 -> V = ahead
    ;   A >= 8.0, A < 22.5 -> V = slight_left
    ;   A >= -22.5, A < -8.0 -> V = slight_right
    ;   V = off
    ).

%!  free_ahead(+State, -Free) is det.
%   Free range straight ahead in a lane as wide as the robot plus 3 cm each side:
%   blocked below 0.45 m from the centre (0.2 m in front of the bumper), tight below 0.9 m,
%   open beyond.
free_ahead(robot(_, _, _, _, free(F, _, _), _, _, _, _), V) :-
    (   F < 0.45 -> V = blocked
    ;   F < 0.9 -> V = tight
    ;   V = open
    ).

%!  side_clearance(+State, -Side) is det.
%   Whether something is within 0.45 m of the centre on the left (45..90 deg), the right
%   (-90..-45 deg), both sides or neither (ok).
side_clearance(robot(_, _, _, _, free(_, L, R), _, _, _, _), V) :-
    (   L < 0.45, R < 0.45 -> V = both_tight
    ;   L < 0.45 -> V = left_tight
    ;   R < 0.45 -> V = right_tight
    ;   V = ok
    ).

%!  leader_gap(+State, -Gap) is det.
%   Distance to the leader: too_close below 0.7 m, ok below 1.4 m, far beyond (and ok
%   when there is no leader).
leader_gap(robot(_, _, _, Leader, _, _, _, _, _), V) :-
    (   Leader = leader(_, D, _)
    ->  (   D < 0.7 -> V = too_close
        ;   D < 1.4 -> V = ok
        ;   V = far
        )
    ;   V = ok
    ).

% ---------------------------------------------------------------------------------------
% r-actions: none are hand-written. Behavioural cloning induces them from the traces into a
% learned file (r_action(Id, Kind, State, Action) :- Feature(State, Value), ...), and the
% teacher is asked in r-states where none applies (for example when the lane ahead is
% blocked, which the experts never let happen). A hand-written r-action that applied when
% blocked hid those r-states from the teacher and made the robot rock back and forth.
% The teacher (pyrelrl.robot.route.route_action) turns in place when free_ahead is
% blocked, towards the route point outside the front sector, else away from the nearer
% side: answering go_forward there (pure pursuit alone) taught the policy to push into
% the wall end beside a door, the failures on map2 and map3 of issue 5.
