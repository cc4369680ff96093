"""The chapter's Exhibit 1 (domains/krk/exhibit1.pl): it applies exactly where Figure 1's
manoeuvre does, and ``pyrelrl krk exhibit1`` writes its counts."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from pyrelrl.engine import Term, Var, qualified
from pyrelrl.krk.board import Board, Move, Position
from pyrelrl.krk.exhibit1 import exhibit1_path, exhibit1_report, figure1_moves
from pyrelrl.krk.relational import position_term, rules_path, term_move
from pyrelrl.learn import Domain

ROOT = Path(__file__).resolve().parents[2]


def test_figure1_the_rook_checks_along_the_black_kings_rank(prolog):
    # Kings in opposition on the e-file (e3, e5), the rook on a4 between them: Ra5+ is the
    # manoeuvre (the rook far from the black king, so not threatened).
    pos = Position((4, 2), (0, 3), (4, 4), "w")
    with Domain(rules_path(), prolog=prolog) as d:
        d.consult_extra(exhibit1_path())
        goal = Term("r_action", 0, "krk", position_term(pos, 8), Var("M"), Var("_S2"))
        moves = {term_move(r["M"]) for r in d.prolog.query_all(qualified(d.module, goal))}
    assert moves == {Move("rook", (0, 3), (0, 4))} == figure1_moves(Board.of(8), pos)


def test_no_instance_when_the_check_square_is_next_to_the_black_king(prolog):
    # The rook on d4 would go to d5, beside the black king on e5, unguarded from e3.
    pos = Position((4, 2), (3, 3), (4, 4), "w")
    with Domain(rules_path(), prolog=prolog) as d:
        d.consult_extra(exhibit1_path())
        goal = Term("r_action", 0, "krk", position_term(pos, 8), Var("M"), Var("_S2"))
        assert d.prolog.query_all(qualified(d.module, goal)) == []
    assert figure1_moves(Board.of(8), pos) == set()


def test_counts_agree_with_the_manoeuvre_on_small_boards(prolog):
    for n, extension, applies in ((4, 96, 48), (5, 240, 144)):
        rep = exhibit1_report(n, prolog=prolog)
        assert rep["figure1_disagreements"] == []
        assert (rep["rstate_extension"], rep["applies_positions"]) == (extension, applies)
        assert rep["instances"] == applies


def test_the_command_writes_the_keys(tmp_path: Path):
    out = tmp_path / "e1.json"
    subprocess.run(
        [sys.executable, "-m", "pyrelrl", "krk", "exhibit1", "--size", "5", "--json", str(out)],
        check=True,
        cwd=ROOT,
        capture_output=True,
    )
    rep = json.loads(out.read_text())
    assert rep["rstate_extension"] == 240 and rep["applies_positions"] == 144


def test_the_shipped_rules_hold_no_exhibit1():
    """In a fresh swipl (this process's engine may have consulted exhibit1.pl already)."""
    goal = (
        "( clause(krk:r_action(0, _, _, _, _), _) ; current_predicate(krk:l_shape/2) )"
        " -> halt(1) ; halt(0)"
    )
    rules = ROOT / "domains" / "krk" / "rules.pl"
    done = subprocess.run(["swipl", "-g", goal, "-t", "halt(2)", str(rules)], cwd=ROOT)
    assert done.returncode == 0
