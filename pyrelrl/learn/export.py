"""Writing a trained policy: Q-table JSON and Prolog facts a user can consult in swipl."""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path

from pyrelrl.engine import Term
from pyrelrl.fileio import atomic_write_text
from pyrelrl.learn.domain import Domain
from pyrelrl.learn.qtable import QTable

POLICY_FILE = "policy.pl"
QTABLE_FILE = "qtable.json"
LEARNED_FILE = "learned.pl"


def policy_entries(tables: Mapping[str, QTable]) -> list[Term]:
    """``q(RState, Id, Value)`` and ``best_r_action(RState, Id)`` terms for every kind."""
    entries: list[Term] = []
    owner: dict[object, str] = {}
    for kind, q in tables.items():
        for s in q.rstates():
            if owner.setdefault(s, kind) != kind:
                raise ValueError(
                    f"kinds {owner[s]} and {kind} share r-state {list(s)}: their "
                    "q/3 facts would be ambiguous; export them to separate folders"
                )
    for kind in sorted(tables):
        q = tables[kind]
        for (s, a), v in sorted(q.values.items(), key=lambda kv: (repr(kv[0][0]), kv[0][1])):
            entries.append(Term("q", list(s), a, v))
        for s, a in sorted(q.policy().items(), key=lambda kv: repr(kv[0])):
            entries.append(Term("best_r_action", list(s), a))
    return entries


def export_policy(domain: Domain, tables: Mapping[str, QTable], folder: str | Path) -> None:
    """Write ``policy.pl`` and ``qtable.json`` into ``folder`` (each atomically)."""
    folder = Path(folder)
    text = domain.policy_facts_text(policy_entries(tables))
    header = (
        f"%  Policy learned by pyrelrl for domain module {domain.module}.\n"
        f"%  q(RState, Id, Q) and best_r_action(RState, Id); consult after rules.pl and\n"
        f"%  {LEARNED_FILE}, then ask relrl:best_action(Domain, Kind, State, Id, Moves).\n"
    )
    atomic_write_text(folder / POLICY_FILE, header + text)
    atomic_write_text(
        folder / QTABLE_FILE,
        json.dumps({k: q.to_json() for k, q in sorted(tables.items())}, indent=1),
    )


def load_tables(folder: str | Path) -> dict[str, QTable]:
    """The Q-tables saved by :func:`export_policy`."""
    data = json.loads((Path(folder) / QTABLE_FILE).read_text(encoding="utf-8"))
    return {k: QTable.from_json(v) for k, v in data.items()}
