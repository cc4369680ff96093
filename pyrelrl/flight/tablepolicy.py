"""Deterministic table policies over a rule set's r-states: one stick label per r-state.

The ceiling search (:mod:`pyrelrl.flight.ceiling`) asks what the best policy over the
chapter's r-states can do, whatever a learner would find. A table lists every r-state of a
kind (the product of its features' values, read from ``rules.pl``) and gives each a label; a
flight asks Prolog for the r-state and the applicable r-actions at every step (all possible
r-actions are asserted, so each label has exactly one) and executes the table's label.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.engine import Term, Var, to_key
from pyrelrl.errors import ConfigError
from pyrelrl.flight.env import FlightEnv, Rewards
from pyrelrl.flight.mission import Mission
from pyrelrl.flight.pilots import make_pilot
from pyrelrl.flight.sim import AILERON_GAIN, ELEVATOR_GAIN, FlightSim
from pyrelrl.flight.terms import AXIS, X_LABELS, Y_LABELS, action_label
from pyrelrl.learn.domain import Domain
from pyrelrl.learn.qtable import QTable
from pyrelrl.learn.rstates import RState, canonical_rstate

KEEP = -1
"""A table entry that keeps the kind's previous label (``nil`` at the start): what a policy
does in an r-state where none of its r-actions applies."""


def labels_of(kind: str) -> tuple[str, ...]:
    """The five stick labels of a kind's axis, in the rules' order."""
    return X_LABELS if AXIS[kind] == "x" else Y_LABELS


@dataclass(frozen=True)
class RStateSpace:
    """Every r-state of one kind, numbered: the product of its features' values."""

    kind: str
    features: tuple[str, ...]
    values: tuple[tuple[str, ...], ...]

    @classmethod
    def read(cls, domain: Domain, kind: str) -> RStateSpace:
        """The kind's features and their values as ``rules.pl`` declares them."""
        features = tuple(domain.features(kind))
        values = []
        for name in features:
            rows = domain.prolog.query_all(
                Term(":", domain.module, Term("feature_value", name, Var("V")))
            )
            values.append(tuple(str(r["V"]) for r in rows))
        return cls(kind, features, tuple(values))

    def __len__(self) -> int:
        return int(np.prod([len(v) for v in self.values]))

    def rstates(self) -> list[RState]:
        """Every r-state in index order (the last feature varies fastest)."""
        return [
            canonical_rstate(
                sorted(
                    (Term(f, v) for f, v in zip(self.features, combo, strict=True)),
                    key=lambda t: t.name,  # Prolog's standard order of Name(Value) terms
                )
            )
            for combo in itertools.product(*self.values)
        ]

    def index(self, rstate: RState) -> int:
        """The number of an r-state (its relations in any order)."""
        given = {t.name: str(t.args[0]) for t in rstate}
        i = 0
        for name, vals in zip(self.features, self.values, strict=True):
            i = i * len(vals) + vals.index(given[name])
        return i


class _HelpedEnv(FlightEnv):
    """A :class:`FlightEnv` one of whose stick axes a scripted pilot may fly instead."""

    helper_stick: tuple[float, float] | None = None
    helped_axis = -1

    def stick(self, actions: Mapping[str, Any]) -> tuple[float, float]:
        x, y = super().stick(actions)
        if self.helper_stick is not None:
            if self.helped_axis == 0:
                x = self.helper_stick[0]
            else:
                y = self.helper_stick[1]
        return x, y


class TableFlyer:
    """Flies table policies of the two kinds of a rule set in one environment.

    With ``helper`` (a scripted pilot's name) and ``helped`` (one of the kinds) that pilot
    flies the helped kind's axis with its own continuous stick, so the search measures the
    other controller alone.
    """

    def __init__(
        self,
        domain: Domain,
        mission: Mission,
        kinds: tuple[str, str],
        *,
        turbulence: int,
        aircraft: str = "t6texan2",
        control_hz: int = 10,
        aileron_gain: float = AILERON_GAIN,
        elevator_gain: float = ELEVATOR_GAIN,
        helper: str = "",
        helped: str = "",
    ) -> None:
        if bool(helper) != bool(helped) or (helped and helped not in kinds):
            raise ConfigError(f"a helper pilot needs one of the kinds {kinds}, not '{helped}'")
        self.domain = domain
        self.kinds = kinds
        self.spaces = {k: RStateSpace.read(domain, k) for k in kinds}
        sim = FlightSim(
            aircraft, control_hz, aileron_gain=aileron_gain, elevator_gain=elevator_gain
        )
        self.env = _HelpedEnv(mission, kinds, turbulence=turbulence, rewards=Rewards(), sim=sim)
        self.helper = helper
        self.helped = helped
        self.env.helped_axis = kinds.index(helped) if helped else -1
        self._index: dict[RState, int] = {}
        self._label: dict[int, int] = {}

    def _rstate_index(self, kind: str, rstate: RState) -> int:
        hit = self._index.get(rstate)
        if hit is None:
            hit = self._index[rstate] = self.spaces[kind].index(rstate)
        return hit

    def _label_index(self, kind: str, rid: int, action: Any) -> int:
        hit = self._label.get(rid)
        if hit is None:
            hit = self._label[rid] = labels_of(kind).index(action_label(action))
        return hit

    def fly(
        self, tables: Mapping[str, Sequence[int]], seed: int
    ) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
        """One flight; returns the end-of-flight figures (with ``miss_ft`` per goal passed)
        and the visit counts of each kind's r-states."""
        visits = {k: np.zeros(len(self.spaces[k]), dtype=np.int64) for k in self.kinds}
        state, _ = self.env.reset(seed=seed)
        pilot = make_pilot(self.helper, seed) if self.helper else None
        last = {k: labels_of(k).index("nil") for k in self.kinds}
        info: dict[str, Any] = {}
        while True:
            if pilot is not None:
                self.env.helper_stick = pilot(self.env.features)
            views = self.domain.rstates_and_actions(self.kinds, state)
            actions = {}
            for k in self.kinds:
                rstate, offered = views[k]
                i = self._rstate_index(k, rstate)
                visits[k][i] += 1
                if k == self.helped:  # the pilot's stick replaces this axis
                    actions[k] = next(iter(offered.values()))[0]
                    continue
                want = tables[k][i]
                if want == KEEP:
                    want = last[k]
                last[k] = want
                for rid, instances in offered.items():
                    if self._label_index(k, rid, instances[0]) == want:
                        actions[k] = instances[0]
                        break
                else:
                    raise LookupError(f"no r-action of {k} with label {want} in {rstate}")
            state, _, done, truncated, info = self.env.step(actions)
            if done or truncated or info.get("crashed"):
                break
        info = dict(info)
        info["miss_ft"] = [[abs(g.lateral_ft), abs(g.vertical_ft)] for g in self.env.nav.results]
        info["steps"] = self.env.steps
        return info, visits


def rstate_ids(domain: Domain, kind: str) -> dict[RState, dict[str, int]]:
    """r-state -> stick label -> id of the r-actions whose precondition is one whole r-state
    (``relrl:r_action_rstate/5``)."""
    goal = Term(
        ":", "relrl", Term("r_action_rstate", domain.module, kind, Var("Id"), Var("R"), Var("A"))
    )
    out: dict[RState, dict[str, int]] = {}
    for row in domain.prolog.query_all(goal):
        rstate = canonical_rstate(to_key(row["R"]))
        out.setdefault(rstate, {}).setdefault(action_label(row["A"]), int(row["Id"]))
    return out


def table_qtables(
    domain: Domain, spaces: Mapping[str, RStateSpace], tables: Mapping[str, Sequence[int]]
) -> dict[str, QTable]:
    """Q-tables whose greedy policy is the table: Q 1 for the chosen r-action of every
    r-state, 0 (the tables' initial value) for the others. Needs every r-action asserted."""
    out: dict[str, QTable] = {}
    for kind, space in spaces.items():
        q = QTable(0.0)
        labels = labels_of(kind)
        ids = rstate_ids(domain, kind)
        for rstate, want in zip(space.rstates(), tables[kind], strict=True):
            q[(rstate, ids[rstate][labels[int(want)]])] = 1.0
        out[kind] = q
    return out


def policy_tables(
    folder: str | Path, kinds: Sequence[str]
) -> tuple[dict[str, list[int]], dict[str, np.ndarray]]:
    """A learned policy folder over ``kinds`` as tables: its greedy label in every r-state
    (:data:`KEEP` where none of its r-actions applies), and which labels its r-actions offer
    there (a boolean array r-states x 5 per kind), e.g. to start or bound a search."""
    from pyrelrl.learn import Policy

    tables: dict[str, list[int]] = {}
    masks: dict[str, np.ndarray] = {}
    with Policy.load(folder) as policy:
        for kind in kinds:
            space = RStateSpace.read(policy.domain, kind)
            ids = rstate_ids(policy.domain, kind)
            labels = labels_of(kind)
            mask = np.zeros((len(space), len(labels)), dtype=bool)
            row = []
            for i, rstate in enumerate(space.rstates()):
                label_of = {rid: label for label, rid in ids.get(rstate, {}).items()}
                for label in label_of.values():
                    mask[i, labels.index(label)] = True
                best = policy.choose(kind, rstate, sorted(label_of)) if label_of else None
                row.append(KEEP if best is None else labels.index(label_of[best]))
            tables[kind] = row
            masks[kind] = mask
    return tables, masks


def export_table(
    spaces: Mapping[str, RStateSpace],
    tables: Mapping[str, Sequence[int]],
    out: Path,
    *,
    environment: Mapping[str, Any],
    seed: int,
    meta: Mapping[str, Any] | None = None,
) -> None:
    """A table as a policy folder of the flight domain: every possible r-action in
    ``learned.pl``, Q 1 for the table's label, and a ``config.toml`` with ``environment``
    as its ``[environment]`` and no learning."""
    from pyrelrl import registry
    from pyrelrl.learn.config import CONFIG_FILE, config_from_table
    from pyrelrl.learn.export import export_policy

    spec = registry.get("flight")
    learned = out / "learned.pl"
    learned.unlink(missing_ok=True)  # a rerun writes the r-actions afresh
    with spec.make_domain(learned=learned) as domain:
        for kind in spaces:
            domain.all_r_actions(kind)
        q = table_qtables(domain, spaces, tables)
        config = config_from_table(
            {
                "domain": "flight",
                "name": "ceiling",
                "description": "the best table policy of the cross-entropy search (no learning)",
                "seed": seed,
                "environment": dict(environment),
                "r_actions": {"source": "all", "exploration": False},
                "learning": {"q_init": 0.0},
                "training": {"episodes": 0},
            },
            spec.schema(),
            out / CONFIG_FILE,
        )
        export_policy(domain, q, out, config=config, meta=meta)
