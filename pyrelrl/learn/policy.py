"""The one greedy policy: what Python evaluation plays, what ``policy.pl`` exports and what
``relrl:best_action/5`` answers in a plain ``swipl`` are the same choice.

The greedy rule: among the r-actions on offer (see :func:`pyrelrl.learn.loop.offered`), the
highest Q-value, where a pair that was never learned has the table's initial value (exported
as ``q_default(Kind, Value)``), and on equal values the lowest id. The instance of the chosen
r-action is then drawn uniformly (chapter Algorithm 1), from the caller's generator.
"""

from __future__ import annotations

import gzip
import json
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.engine import Prolog
from pyrelrl.errors import ConfigError
from pyrelrl.learn.domain import Domain, RState
from pyrelrl.learn.loop import choose_instance, offered
from pyrelrl.learn.qtable import QTable

META_FILE = "policy.json"
POLICY_FILE = "policy.pl"
QTABLE_FILE = "qtable.json"
LEARNED_FILE = "learned.pl"
LOAD_FILE = "load.pl"
FORMAT = 2


def greedy(q: QTable, s: RState, ids: Sequence[int]) -> int:
    """The greedy rule: highest ``q[s, id]`` (unlearned pairs: ``q.initial``), ties to the
    lowest id. ``ids`` must not be empty."""
    best_id = -1
    best_q = 0.0
    for a in ids:
        v = q[s, a]
        if best_id < 0 or v > best_q or (v == best_q and a < best_id):
            best_id, best_q = a, v
    if best_id < 0:
        raise ValueError("greedy choice among no r-actions")
    return best_id


@dataclass
class GreedyAgent:
    """A non-learning agent for :func:`pyrelrl.learn.loop.run_episode` that plays the greedy
    rule on ``q``; with ``record`` it keeps every (r-state, chosen id) in ``picks``."""

    q: QTable
    learning: bool = False
    record: bool = False
    picks: list[tuple[RState, int]] = field(default_factory=list)

    def start(self, s: RState, ids: Sequence[int], rng: np.random.Generator) -> int:
        return self._keep(s, greedy(self.q, s, ids))

    def step(
        self, r: float, s2: RState, ids2: Sequence[int], done: bool, rng: np.random.Generator
    ) -> int | None:
        if done or not ids2:
            return None
        return self._keep(s2, greedy(self.q, s2, ids2))

    def _keep(self, s: RState, a: int) -> int:
        if self.record:
            self.picks.append((s, a))
        return a


@dataclass(frozen=True)
class Decision:
    """One greedy decision: the r-state, what was on offer, the chosen id and instance
    (``id`` and ``action`` are None when nothing was on offer)."""

    rstate: RState
    offered: dict[int, list[Any]]
    id: int | None
    action: Any | None


class Policy:
    """Greedy r-action policy of a domain: one Q-table per kind over its r-actions."""

    def __init__(
        self,
        domain: Domain,
        tables: Mapping[str, QTable],
        *,
        folder: Path | None = None,
        meta: Mapping[str, Any] | None = None,
    ) -> None:
        self.domain = domain
        self.tables = dict(tables)
        self.folder = folder
        self.meta = dict(meta or {})

    @property
    def kinds(self) -> tuple[str, ...]:
        return tuple(self.tables)

    def choose(self, kind: str, rstate: RState, ids: Sequence[int]) -> int:
        """The greedy id among ``ids`` in ``rstate``."""
        return greedy(self.tables[kind], rstate, ids)

    def act(
        self,
        kind: str,
        state: Any,
        rng: np.random.Generator,
        *,
        revisits: Callable[[Any], bool] | None = None,
    ) -> Decision:
        """The greedy decision for ``kind`` in the ground ``state`` (``revisits``: the rule of
        ``avoid_revisits``, see :func:`~pyrelrl.learn.loop.offered`)."""
        s, app = self.domain.rstate_and_actions(kind, state)
        offer = offered(app, self.domain.last_resorts(), revisits)
        if not offer:
            return Decision(s, offer, None, None)
        rid = self.choose(kind, s, sorted(offer))
        return Decision(s, offer, rid, choose_instance(offer[rid], rng))

    def agents(self, *, record: bool = False) -> dict[str, GreedyAgent]:
        """One greedy agent per kind, for :func:`~pyrelrl.learn.loop.run_episode`."""
        return {k: GreedyAgent(q, record=record) for k, q in self.tables.items()}

    # -- files ----------------------------------------------------------------------------
    @classmethod
    def load(
        cls, folder: str | Path, *, prolog: Prolog | None = None, cache_size: int = 0
    ) -> Policy:
        """A policy folder written by :func:`pyrelrl.learn.export.export_policy`: the rules,
        learned r-actions and extra rules consulted in that order, and the Q-tables. A
        registered domain makes its Domain its own way (e.g. with an answer cache)."""
        folder = Path(folder)
        meta = read_meta(folder)
        domain = make_domain(meta, folder, prolog, cache_size)
        try:
            domain.consult_extra(folder / meta.get("learned", LEARNED_FILE))
            for extra in meta.get("extra_rules", []):
                domain.consult_extra(folder / extra)
            tables = load_tables(folder)
        except BaseException:
            domain.close()
            raise
        return cls(domain, tables, folder=folder, meta=meta)

    def close(self) -> None:
        """Release the domain module (another Domain may then be created on it)."""
        self.domain.close()

    def __enter__(self) -> Policy:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def read_meta(folder: Path) -> dict[str, Any]:
    """``policy.json`` of a policy folder; a clear error when it is not one."""
    path = folder / META_FILE
    if not path.is_file():
        raise ConfigError(f"not a policy folder (no {META_FILE})", folder)
    try:
        meta = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as e:
        raise ConfigError(f"invalid JSON ({e.msg})", path, e.lineno) from e
    if not isinstance(meta, dict) or meta.get("format") != FORMAT:
        raise ConfigError(
            f"a policy folder of another format (expected format {FORMAT}); retrain it", path
        )
    learned = meta.get("learned", LEARNED_FILE)
    if not (folder / learned).is_file():
        raise ConfigError(f"the policy folder lacks {learned}", folder)
    if _qtable_path(folder) is None:
        raise ConfigError(f"the policy folder lacks {QTABLE_FILE}", folder)
    return meta


def _qtable_path(folder: Path) -> Path | None:
    # A wheel carries large shipped tables gzipped (setup.py); the repository keeps them plain.
    for name in (QTABLE_FILE, QTABLE_FILE + ".gz"):
        if (folder / name).is_file():
            return folder / name
    return None


def make_domain(
    meta: Mapping[str, Any], folder: Path, prolog: Prolog | None, cache_size: int
) -> Domain:
    """The Domain of a policy: the registered domain's own (its rules, made its way), else
    one on the rules file the policy records."""
    from pyrelrl.registry import get, known

    name = meta.get("domain")
    if isinstance(name, str) and known(name):
        return get(name).make_domain(prolog=prolog, cache_size=cache_size)
    rel = meta.get("rules")
    if not isinstance(rel, str):
        raise ConfigError(f"{META_FILE} names no rules file and no known domain", folder)
    return Domain((folder / rel).resolve(), prolog=prolog, cache_size=cache_size)


def load_tables(folder: str | Path) -> dict[str, QTable]:
    """The Q-tables of a policy folder's ``qtable.json`` (or ``qtable.json.gz``)."""
    path = _qtable_path(Path(folder))
    if path is None:
        raise ConfigError(f"no {QTABLE_FILE}", folder)
    try:
        raw = path.read_bytes()
        text = (gzip.decompress(raw) if path.suffix == ".gz" else raw).decode("utf-8")
        data = json.loads(text)
        return {k: QTable.from_json(v) for k, v in data.items()}
    except (OSError, EOFError, KeyError, TypeError, ValueError) as e:  # gzip, UTF-8, JSON
        raise ConfigError(f"unreadable Q-table ({e})", path) from e
