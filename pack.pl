% SWI-Prolog pack metadata: installing this checkout as a pack gives :- use_module(library(relrl)).
%   ?- pack_install('/path/to/checkout', [interactive(false), link(true)]).
% (prolog/ is the pack's library; the Python package pyrelrl is not needed to use it.)
name(relrl).
version('0.1.0').
title('Relational reinforcement learning: r-states, r-actions, behavioural cloning, greedy policies').
keywords([reinforcement_learning, relational, behavioural_cloning, r_actions]).
