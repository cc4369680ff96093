%  Policy learned by pyrelrl for domain module blocks: q(RState, Id, Q),
%  q_default(Kind, Q) for pairs never learned, best_r_action(RState, Id).
%  Consult load.pl, then ask relrl:best_action(Module, Kind, State, Id, Moves).
:- dynamic blocks:q/3, blocks:q_default/2, blocks:best_r_action/2.
:- multifile blocks:q/3, blocks:q_default/2, blocks:best_r_action/2.

blocks:q_default(stack, -1.0).
blocks:q([next(clear), target(clear), tower(empty)], 9, 4.772691535180795).
blocks:q([next(clear), target(clear), tower(empty)], 14, 1.1271292784121707).
blocks:q([next(clear), target(clear), tower(empty)], 17, 2.932063754473319).
blocks:q([next(clear), target(clear), tower(started)], 1, 6.426861427536364).
blocks:q([next(clear), target(clear), tower(started)], 2, 4.02680277959547).
blocks:q([next(clear), target(clear), tower(started)], 3, 4.610490191296375).
blocks:q([next(clear), target(clear), tower(started)], 4, 2.9443803381291533).
blocks:q([next(clear), target(clear), tower(started)], 8, 4.783765902132882).
blocks:q([next(clear), target(clear), tower(started)], 10, 4.684511937113383).
blocks:q([next(clear), target(clear), tower(started)], 19, 3.3366291861999753).
blocks:q([next(clear), target(covered), tower(started)], 5, 4.430514708834094).
blocks:q([next(clear), target(covered), tower(started)], 6, 2.1286875380686103).
blocks:q([next(clear), target(covered), tower(started)], 11, 1.6502116481487294).
blocks:q([next(covered), target(clear), tower(empty)], 15, 2.6583063878951974).
blocks:q([next(covered), target(clear), tower(empty)], 20, 0.7322982176241518).
blocks:q([next(covered), target(clear), tower(started)], 12, 4.745933969186077).
blocks:q([next(covered), target(clear), tower(started)], 13, 3.1174940303579715).
blocks:q([next(covered), target(clear), tower(started)], 16, 1.6616917503847266).
blocks:q([next(covered), target(clear), tower(started)], 18, 3.412409242280582).
blocks:q([next(covered), target(covered), tower(started)], 7, 2.7935075877149234).
blocks:best_r_action([next(clear), target(clear), tower(empty)], 9).
blocks:best_r_action([next(clear), target(clear), tower(started)], 1).
blocks:best_r_action([next(clear), target(covered), tower(started)], 5).
blocks:best_r_action([next(covered), target(clear), tower(empty)], 15).
blocks:best_r_action([next(covered), target(clear), tower(started)], 12).
blocks:best_r_action([next(covered), target(covered), tower(started)], 7).
