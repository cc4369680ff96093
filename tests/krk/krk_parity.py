"""Python's greedy choice against relrl's, in bulk: the helpers of the parity tests."""

from __future__ import annotations

import shutil
import subprocess
from collections.abc import Iterator, Sequence
from functools import partial
from pathlib import Path

import numpy as np
import pytest

from pyrelrl.engine import Prolog, Term, Var, t
from pyrelrl.krk.board import Board, Position
from pyrelrl.krk.relational import KIND, leads_back, position_term, term_move
from pyrelrl.krk.tablebase import Tablebase
from pyrelrl.learn import Policy
from pyrelrl.learn.policy import Decision
from pyrelrl.paths import domain_dir

POLICY = domain_dir("krk") / "policies" / "default"
CHUNK = 2000


def loaded(prolog: Prolog) -> Iterator[Policy]:
    """The shipped policy with its policy.pl facts consulted (unloaded afterwards: the
    engine outlives the caller)."""
    with Policy.load(POLICY, prolog=prolog) as p:
        prolog.consult(POLICY / "policy.pl")
        try:
            yield p
        finally:
            prolog.query_once(t("unload_file", str(POLICY / "policy.pl")))


def prolog_choices(policy: Policy, goals: Sequence[tuple[Term, list[Term] | None]]) -> list:
    """relrl's choice per (state, visited) pair: best_action/5 when visited is None, else
    best_fresh_action/6; ``None`` where it has none."""
    out: list = []
    for i in range(0, len(goals), CHUNK):
        pairs = [t("-", s, "plain" if v is None else v) for s, v in goals[i : i + CHUNK]]
        s, v, ident = Var("S"), Var("V"), Var("Id")
        choose = t(
            ";",
            t(
                "->",
                t("==", v, "plain"),
                t("best_action", "krk", KIND, s, ident, Var("_")),
            ),
            t("best_fresh_action", "krk", KIND, s, v, ident, Var("_")),
        )
        found = t(";", t("->", choose, "true"), t("=", ident, "none"))
        goal = t("findall", ident, t(",", t("member", t("-", s, v), pairs), found), Var("Ids"))
        res = policy.domain.prolog.query_once(goal, module="relrl")
        assert res is not None
        out.extend(None if x == "none" else int(x) for x in res["Ids"])
    return out


def visited_after(
    board: Board, pos: Position, plain: Decision, rng: np.random.Generator, j: int
) -> set[Position]:
    """Positions (black to move) the game is taken to have met: the successors of the plain
    choice's moves and of about a third of the others, and every successor in every tenth
    position (nothing fresh left: the rule falls back to the plain choice)."""
    moves = board.white_moves(pos)
    if j % 10 == 9:
        return {board.apply(pos, m) for m in moves}
    out = {board.apply(pos, m) for m in moves if rng.random() < 1 / 3}
    if plain.id is not None:
        out |= {board.apply(pos, term_move(a)) for a in plain.offered[plain.id]}
    return out


def compare(policy: Policy, n: int, positions: Sequence[Position], seed: int) -> dict[str, int]:
    """Python's and Prolog's choices, plain and avoiding revisits; the disagreements."""
    board = Board.of(n)
    rng = np.random.default_rng(seed)
    states = [position_term(p, n) for p in positions]
    plain = [policy.act(KIND, s, rng) for s in states]
    visited = [
        visited_after(board, p, d, rng, j)
        for j, (p, d) in enumerate(zip(positions, plain, strict=True))
    ]
    fresh = [
        policy.act(KIND, s, rng, revisits=partial(leads_back, board, p, visited=v)).id
        for s, p, v in zip(states, positions, visited, strict=True)
    ]
    goals: list[tuple[Term, list[Term] | None]] = [(s, None) for s in states]
    goals += [(s, [position_term(x, n) for x in v]) for s, v in zip(states, visited, strict=True)]
    theirs = prolog_choices(policy, goals)
    return {
        "positions": len(states),
        "plain_disagree": sum(d.id != b for d, b in zip(plain, theirs[: len(states)], strict=True)),
        "fresh_disagree": sum(a != b for a, b in zip(fresh, theirs[len(states) :], strict=True)),
        "fresh_changed_choice": sum(d.id != f for d, f in zip(plain, fresh, strict=True)),
    }


def sampled_won(tb: Tablebase, k: int, seed: int) -> list[Position]:
    rng = np.random.default_rng(seed)
    return [tb.sample_won_white(rng) for _ in range(k)]


def run_swipl(goal: str, files: list[Path]) -> subprocess.CompletedProcess[str]:
    """``swipl -g goal -t halt files...`` (skips the test when swipl is not on PATH)."""
    swipl = shutil.which("swipl")
    if swipl is None:
        pytest.skip("swipl not on PATH (run through scripts/run)")
    return subprocess.run(
        [swipl, "-g", goal, "-t", "halt", *map(str, files)],
        capture_output=True,
        text=True,
        timeout=120,
    )
