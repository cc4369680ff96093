:- module(pyrelrl_bridge,
          [ run/5,                      % +Goal, +Bindings, +Mode, +TimeLimit, -Result
            run_encoded/4,              % +EncGoal, +Mode, +TimeLimit, -EncResult
            views_encoded/4,            % +EncState, +Domain, +Kinds, -Views
            load_checked/2,             % +File, -Result
            encode/2,                   % +Term, -Encoded
            decode/3                    % +Encoded, -Term, -Bindings
          ]).

/** <module> The Prolog end of the pyrelrl bridge

Python never builds query text from data. It hands over a goal *term* (built with the C
interface by the pyswip backend, or in the encoded form below by the janus backend) and
this module runs it, catches every exception and returns one ground result term:

  - ok(Bindings)          for mode once; Bindings is a list of Name=Value
  - ok(ListOfBindings)    for mode all (every solution, in order)
  - fail                  for mode once when the goal has no solution
  - exception(E, Text)    E is the exception term, Text the message SWI-Prolog would print

The janus encoding (janus cannot hand compound terms to Python) uses only what janus maps
natively: numbers, lists, strings and tuples (`-/N` terms):

  | Prolog term      | encoded form              |
  |------------------|---------------------------|
  | number           | the number                |
  | atom             | string (Python str -> atom)|
  | string           | -("$s", String)           |
  | f(A1, ..., An)   | -("$t", "f", [E1,...,En]) |
  | variable         | -("$v", Name)             |
  | list             | list of encoded elements  |
*/

:- use_module(library(time), [call_with_time_limit/2]).
:- use_module(library(apply), [foldl/4, maplist/3]).
:- use_module(library(assoc)).

%!  run(:Goal, +Bindings, +Mode, +TimeLimit, -Result) is det.
%
%   Run Goal once (Mode = once) or collect all its solutions (Mode = all). Bindings is a list
%   of Name=Var for the variables the caller wants back. TimeLimit is a number of seconds;
%   0 means no limit.

run(Goal, Bindings, Mode, TimeLimit, Result) :-
    catch(run_(Mode, Goal, Bindings, TimeLimit, Result0), E, exception_result(E, Result0)),
    Result = Result0.

run_(once, Goal, Bindings, Limit, Result) :-
    (   limited(Limit, once(user:Goal))
    ->  copy_term(Bindings, Result0),
        Result = ok(Result0)
    ;   Result = fail
    ).
run_(all, Goal, Bindings, Limit, ok(All)) :-
    limited(Limit, findall(Bindings, user:Goal, All)).

limited(Limit, Goal) :-
    (   Limit =< 0
    ->  call(Goal)
    ;   call_with_time_limit(Limit, Goal)
    ).

exception_result(E, exception(E1, Text)) :-
    copy_term(E, E1),
    message_text(E1, Text).

message_text(E, Text) :-
    catch(( '$messages':translate_message(E, Lines, []),
            with_output_to(string(Text), print_message_lines(current_output, '', Lines))
          ),
          _,
          format(string(Text), "~q", [E])).

%!  run_encoded(+EncGoal, +Mode, +TimeLimit, -EncResult) is det.
%
%   The janus entry point: decode the goal, run it with run/5 and encode the result.

run_encoded(EncGoal, Mode, TimeLimit, EncResult) :-
    decode(EncGoal, Goal, Bindings),
    atom_string(ModeA, Mode),
    run(Goal, Bindings, ModeA, TimeLimit, Result),
    number_variables(Result),
    encode(Result, EncResult).

%!  views_encoded(+EncState, +Domain, +Kinds, -Views) is det.
%
%   The learner's per-step call through janus: relrl:views/4 on the decoded ground state.
%   Python calls it with janus's apply_once/3, which hands over the arguments and takes Views
%   back without a query text to parse (about a fifth of the cost of a query_once/2 call).
%   Views holds only integers and lists, which janus converts natively.

views_encoded(EncState, M, Ks, Views) :-
    empty_assoc(A0),
    decode(EncState, S, A0, _),
    relrl:views(M, Ks, S, Views).

%!  number_variables(?Term) is det.
%
%   Bind the variables of Term to '$pyrelrl_var'(0), '$pyrelrl_var'(1), ... (encode/2 names
%   them _V0, _V1, ...). A variable's printed name is its address, which a garbage collection
%   while a large result is encoded can change, so the same variable would come back under
%   two names (and a clause text built from it would be wrong). The result is not used after.

number_variables(Term) :-
    term_variables(Term, Vars),
    foldl(number_variable, Vars, 0, _).

number_variable('$pyrelrl_var'(N), N, N1) :-
    N1 is N + 1.

%!  decode(+Encoded, -Term, -Bindings) is det.
%
%   Decode the janus form; Bindings lists Name=Var for every variable met, in order.

decode(Enc, Term, Bindings) :-
    empty_assoc(A0),
    decode(Enc, Term, A0, A),
    assoc_to_list(A, Pairs),
    maplist(pair_binding, Pairs, Bindings).

pair_binding(Name-Var, Name=Var).

decode(X, X, A, A) :- number(X), !.
decode(X, X, A, A) :- atom(X), !.
decode([], [], A, A) :- !.
decode(S, Atom, A, A) :- string(S), !, atom_string(Atom, S).
decode([H|T], [H1|T1], A0, A) :- !, decode(H, H1, A0, A1), decode(T, T1, A1, A).
decode(-(Tag, S), S1, A, A) :- Tag == '$s', !, text_to_string(S, S1).
decode(-(Tag, Name), _, A, A) :- Tag == '$v', Name == '_', !.
decode(-(Tag, Name), Var, A0, A) :- Tag == '$v', !,
    (   get_assoc(Name, A0, Var)
    ->  A = A0
    ;   put_assoc(Name, A0, Var, A)
    ).
decode(-(Tag, Name, Args), Term, A0, A) :- Tag == '$t', !,
    decode(Args, Args1, A0, A),
    compound_name_arguments(Term, Name, Args1).
decode(X, _, _, _) :-
    type_error(pyrelrl_encoded_term, X).

%!  encode(+Term, -Encoded) is det.

encode(X, X) :- number(X), !.
encode(X, -("$v", Name)) :- var(X), !, format(string(Name), "_~w", [X]).
encode('$pyrelrl_var'(N), -("$v", Name)) :- integer(N), !, format(string(Name), "_V~d", [N]).
encode([], []) :- !.
encode(X, S) :- atom(X), !, atom_string(X, S).
encode(X, -("$s", X)) :- string(X), !.
encode([H|T], [H1|T1]) :- !, encode(H, H1), encode(T, T1).
encode(X, -("$t", Name, Args1)) :- compound(X), !,
    compound_name_arguments(X, F, Args),
    atom_string(F, Name),
    maplist(encode, Args, Args1).
encode(X, -("$s", S)) :-                % blobs such as streams and clause references
    format(string(S), "~p", [X]).

:- thread_local collecting/0, collected/3.

:- multifile user:message_hook/3.
:- dynamic user:message_hook/3.
user:message_hook(Msg, Kind, Lines) :-
    collecting,
    load_problem(Kind, Msg),
    with_output_to(string(Text), print_message_lines(current_output, '', Lines)),
    (   source_location(File, Line)
    ->  Loc = File:Line
    ;   Loc = unknown
    ),
    assertz(collected(Msg, Text, Loc)).

% Errors, and directives that fail, make a file unusable; other warnings do not.
load_problem(error, _).
load_problem(warning, goal_failed(directive, _)).

%!  load_checked(+File, -Result) is det.
%
%   Load File (again if it was loaded before), recording the problems that loading prints
%   (syntax errors do not raise: they are printed and loading goes on). Result is ok, or
%   errors(List) with one error(Message, Text, File:Line) term per problem, in order.

load_checked(File, Result) :-
    retractall(collected(_, _, _)),
    setup_call_cleanup(
        assertz(collecting),
        catch(load_files(user:File, [if(true), imports([]), redefine_module(true)]),
              E, record_exception(E)),
        retractall(collecting)),
    findall(error(M, T, L), retract(collected(M, T, L)), Errors),
    (   Errors == []
    ->  Result = ok
    ;   Result = errors(Errors)
    ).

record_exception(E) :-
    message_text(E, Text),
    assertz(collected(E, Text, unknown)).
