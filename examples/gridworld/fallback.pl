/*  Hand-written r-actions of the grid world, consulted after cloning when a configuration
    says [r_actions] extra = ["fallback.pl"], and by the load.pl of a policy trained so.
    Not a module: its clauses are added to module grid, so every head is qualified.

    r-action 100 moves towards the goal along an axis where it is not reached yet. It is
    declared

      - last_resort(100): offered only where no other r-action applies (an r-state the
        expert never showed), so it never competes with what was cloned or learned;
      - fallback(100): it never counts as covering an expert's move (covering_r_action/5),
        so cloning after this file was loaded still induces an r-action of its own where
        only 100 covers the move, and seeding credits the move to that r-action, not to 100.

    It applies wherever the goal is not reached, so while it is loaded a teacher asked only
    where no r-action applies (ExpertTeacher) is never asked.
*/

:- multifile grid:r_action/4, grid:last_resort/1, grid:fallback/1.
:- dynamic grid:r_action/4, grid:last_resort/1, grid:fallback/1.

%!  grid:r_action(?Id, ?Kind, +State, -Action) is nondet.
%
%   goal_x/2 and goal_y/2 name the goal's side by a direction (or here): move that way.

grid:(r_action(100, nav, S, move(D)) :-
        (   goal_x(S, D)
        ;   goal_y(S, D)
        ),
        D \== here).

grid:last_resort(100).
grid:fallback(100).
