"""Writing a policy folder that a plain ``swipl`` and :meth:`Policy.load` both read.

::

    policy.json   the one metadata file: domain, kinds, the files below, the greedy rule,
                  the configuration's digest, and whatever the run reports
    config.toml   the configuration it was trained from (when known)
    learned.pl    the induced r-actions
    policy.pl     q/3, q_default/2 and best_r_action/2 facts
    qtable.json   the Q-tables (exact values)
    load.pl       consults relrl, the rules, learned.pl, the extra rules and policy.pl in
                  order, then model.pl when the folder has one (the estimated r-MDP,
                  :mod:`pyrelrl.learn.modelfile`): ``swipl load.pl`` and then ask
                  ``relrl:best_action/5`` or ``relrl:explain/4``
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from pyrelrl.engine import Term
from pyrelrl.fileio import atomic_write_text
from pyrelrl.learn.config import CONFIG_FILE, RunConfig
from pyrelrl.learn.domain import Domain
from pyrelrl.learn.policy import (
    FORMAT,
    LEARNED_FILE,
    LOAD_FILE,
    META_FILE,
    POLICY_FILE,
    QTABLE_FILE,
    load_tables,
)
from pyrelrl.learn.qtable import QTable
from pyrelrl.paths import prolog_dir

GREEDY_RULE = (
    "highest Q among the offered r-actions (last resorts only when nothing else is); a pair "
    "never learned has its kind's q_default; equal values go to the lowest id; the instance "
    "is drawn uniformly"
)

MODEL_LINE = (
    ":- prolog_load_context(directory, Dir), directory_file_path(Dir, 'model.pl', F),\n"
    "   ( exists_file(F) -> ensure_loaded(F) ; true ).\n"
)
"""The last directive of ``load.pl``: the folder's ``model.pl``, when it has one."""

__all__ = [
    "GREEDY_RULE",
    "MODEL_LINE",
    "export_policy",
    "load_tables",
    "policy_entries",
    "relocated",
]


def policy_entries(tables: Mapping[str, QTable]) -> list[Term]:
    """``q_default(Kind, V)``, ``q(RState, Id, Value)`` and ``best_r_action(RState, Id)``
    terms for every kind (``q/3`` is keyed by r-state, so kinds must not share one)."""
    owner: dict[object, str] = {}
    for kind, q in tables.items():
        for s in q.rstates():
            if owner.setdefault(s, kind) != kind:
                raise ValueError(
                    f"kinds {owner[s]} and {kind} share r-state {list(s)}: their "
                    "q/3 facts would be ambiguous; export them to separate folders"
                )
    entries = [Term("q_default", k, tables[k].initial) for k in sorted(tables)]
    for kind in sorted(tables):
        q = tables[kind]
        for (s, a), v in sorted(q.values.items(), key=lambda kv: (repr(kv[0][0]), kv[0][1])):
            entries.append(Term("q", list(s), a, v))
        for s, a in sorted(q.policy().items(), key=lambda kv: repr(kv[0])):
            entries.append(Term("best_r_action", list(s), a))
    return entries


def _atom(path: str) -> str:
    """A file name as a quoted Prolog atom."""
    return "'" + path.replace("\\", "\\\\").replace("'", "\\'") + "'"


def _rel(path: Path, folder: Path) -> str:
    return os.path.relpath(path.resolve(), folder.resolve())


def export_policy(
    domain: Domain,
    tables: Mapping[str, QTable],
    folder: str | Path,
    *,
    config: RunConfig | None = None,
    meta: Mapping[str, Any] | None = None,
    domain_name: str | None = None,
) -> Path:
    """Write the policy folder (see the module docstring; every file atomically)."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    learned = folder / LEARNED_FILE
    if domain.learned is not None:
        if domain.learned.path.resolve() != learned.resolve():
            atomic_write_text(learned, domain.learned.text())
        else:
            domain.learned.save()
    elif not learned.exists():
        atomic_write_text(learned, f"%  No r-actions were induced for {domain.module}.\n")
    text = domain.policy_facts_text(policy_entries(tables))
    header = (
        f"%  Policy learned by pyrelrl for domain module {domain.module}: q(RState, Id, Q),\n"
        f"%  q_default(Kind, Q) for pairs never learned, best_r_action(RState, Id).\n"
        f"%  Consult {LOAD_FILE}, then ask relrl:best_action(Module, Kind, State, Id, Moves).\n"
    )
    atomic_write_text(folder / POLICY_FILE, header + text)
    atomic_write_text(
        folder / QTABLE_FILE,
        json.dumps({k: q.to_json() for k, q in sorted(tables.items())}, indent=1),
    )
    extras = [_rel(p, folder) for p in domain.extras]
    rules = _rel(domain.rules, folder)
    atomic_write_text(folder / LOAD_FILE, _load_text(domain.module, rules, extras, folder))
    if config is not None:
        atomic_write_text(folder / CONFIG_FILE, config.to_toml())
    name = domain_name or (config.domain if config is not None else domain.module)
    data: dict[str, Any] = {
        "format": FORMAT,
        "domain": name,
        "module": domain.module,
        "kinds": sorted(tables),
        "rules": rules,
        "learned": LEARNED_FILE,
        "extra_rules": extras,
        "greedy_rule": GREEDY_RULE,
        "config_sha256": config.digest() if config is not None else None,
        "r_actions": {k: len(domain.r_action_ids(k)) for k in sorted(tables)},
        "q_entries": {k: len(q) for k, q in sorted(tables.items())},
    }
    data.update(meta or {})
    atomic_write_text(folder / META_FILE, _meta_text(data))
    return folder


def _meta_text(data: Mapping[str, Any]) -> str:
    return json.dumps(data, indent=1, default=str) + "\n"


def _load_text(module: str, rules: str, extras: list[str], folder: Path) -> str:
    """``load.pl`` of a policy folder whose rules and extra rules are at these paths
    (relative to ``folder``)."""
    files = [_rel(prolog_dir() / "relrl.pl", folder), rules, LEARNED_FILE, *extras, POLICY_FILE]
    return (
        f"%  Loads this policy into a plain SWI-Prolog:  swipl {LOAD_FILE}\n"
        f"%  then e.g.  ?- relrl:best_action({module}, Kind, State, Id, Moves).\n"
        + "".join(f":- ensure_loaded({_atom(f)}).\n" for f in files)
        + MODEL_LINE
    )


def relocated(files: Mapping[str, str], origin: str | Path, folder: str | Path) -> dict[str, str]:
    """The text files of a policy folder written at ``origin`` (on another machine, say),
    as they must read at ``folder``: the rules and extra rules, which ``policy.json`` and
    ``load.pl`` name relative to the folder, are named relative to the new place (they are
    at the same absolute path: a checkout at the same place on every node)."""
    if META_FILE not in files:
        return dict(files)
    origin, folder = Path(origin), Path(folder)
    meta = json.loads(files[META_FILE])
    meta["rules"] = _rel(origin / meta["rules"], folder)
    meta["extra_rules"] = [_rel(origin / p, folder) for p in meta["extra_rules"]]
    out = dict(files)
    out[META_FILE] = _meta_text(meta)
    if LOAD_FILE in files:
        out[LOAD_FILE] = _load_text(meta["module"], meta["rules"], meta["extra_rules"], folder)
    return out
