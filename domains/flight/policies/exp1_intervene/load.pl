%  Loads this policy into a plain SWI-Prolog:  swipl load.pl
%  then e.g.  ?- relrl:best_action(flight, Kind, State, Id, Moves).
:- ensure_loaded('../../../../prolog/relrl.pl').
:- ensure_loaded('../../rules.pl').
:- ensure_loaded('learned.pl').
:- ensure_loaded('policy.pl').
:- prolog_load_context(directory, Dir), directory_file_path(Dir, 'model.pl', F),
   ( exists_file(F) -> ensure_loaded(F) ; true ).
