"""Readable policies: a policy folder as a decision list, and where its r-states alias.

One entry per r-state, most visited first: its relations, the r-action the greedy rule
chooses (its clause pretty-printed by Prolog, and where it was induced: the trace and frame
of its ``% r-action N, kind K, from ...`` comment in ``learned.pl``, or the file of a
hand-written one), the Q-values and visit counts of the alternatives on offer, and, from the
folder's ``model.pl``, the r-states the chosen r-action leads to with their probabilities.

The aliasing report needs only what every domain has, the model: per r-state, how often the
greedy r-action's instances lead to different r-states (``mixing``: one minus the most
probable successor's probability) and how far apart the returns they lead to are
(``spread``: the standard deviation of ``r + gamma V(s')`` over the successors, V by the
greedy rule on the policy's Q). A large spread in a much visited r-state says its instances
want different treatment: a relation that tells them apart is missing.
"""

from __future__ import annotations

import math
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pyrelrl.engine import Term, Var, qualified, show, t
from pyrelrl.learn.config import CONFIG_FILE, LearningConfig
from pyrelrl.learn.domain import RState
from pyrelrl.learn.learned import entries_of
from pyrelrl.learn.loop import offered
from pyrelrl.learn.model import KindModel, RModel, is_terminal
from pyrelrl.learn.modelfile import MODEL_FILE, read_model
from pyrelrl.learn.policy import LEARNED_FILE, Policy, greedy
from pyrelrl.learn.qtable import QTable

_HEAD = re.compile(r"% r-action (-?\d+), kind ([^,\s]+)(?:, (.*))?")


@dataclass
class Entry:
    """One r-state of the decision list."""

    kind: str
    rstate: RState
    chosen: int | None
    q: dict[int, float]
    visits: dict[int, int]
    expected: list[tuple[RState, float]] = field(default_factory=list)
    reward: float | None = None
    clause: str = ""
    source: str = ""

    @property
    def total(self) -> int:
        return sum(self.visits.values())


def provenance(folder: Path, learned: str = LEARNED_FILE) -> dict[tuple[str, int], str]:
    """(kind, id) -> where ``learned.pl`` says the r-action came from."""
    path = folder / learned
    out: dict[tuple[str, int], str] = {}
    if not path.is_file():
        return out
    for entry in entries_of(path):
        m = _HEAD.match(entry.splitlines()[0])
        if m:
            out[m.group(2), int(m.group(1))] = m.group(3) or "learned.pl"
    return out


def load_model(policy: Policy) -> RModel:
    """The policy folder's ``model.pl`` (an empty model when it has none)."""
    assert policy.folder is not None
    path = policy.folder / MODEL_FILE
    return read_model(policy.domain.prolog, path) if path.is_file() else RModel()


def gamma_of(folder: Path, kind: str) -> float:
    """The discount the policy was trained with (``config.toml``, read without a schema so
    that a policy of an unregistered domain explains too; the default one when unknown)."""
    default = LearningConfig().gamma
    path = folder / CONFIG_FILE
    if not path.is_file():
        return default
    data = tomllib.loads(path.read_text(encoding="utf-8"))
    learning = {**data.get("learning", {}), **data.get("agents", {}).get(kind, {})}
    return float(learning.get("gamma", default))


class Explainer:
    """Builds the decision list and the aliasing report of one loaded policy."""

    def __init__(self, policy: Policy, model: RModel | None = None) -> None:
        self.policy = policy
        self.model = model if model is not None else load_model(policy)
        assert policy.folder is not None
        self.folder = policy.folder
        self.sources = provenance(self.folder, policy.meta.get("learned", LEARNED_FILE))
        self._texts: dict[tuple[str, int], tuple[str, str]] = {}
        self._ids: dict[str, dict[RState, list[int]]] = {}
        for kind, q in policy.tables.items():
            ids = self._ids[kind] = {}
            for s, a in q.values:
                ids.setdefault(s, []).append(a)
            for row in ids.values():
                row.sort()

    def offered(self, kind: str, s: RState) -> list[int]:
        """The ids on offer in ``s`` by the model, else those the Q-table has for ``s``, with
        the last-resort rule applied."""
        m = self.model.kinds.get(kind)
        ids = m.offered_in(s) if m is not None else []
        if not ids:
            ids = self._ids[kind].get(s, [])
        rule = offered({i: [i] for i in ids}, self.policy.domain.last_resorts())
        return sorted(rule)

    def clause(self, kind: str, rid: int) -> tuple[str, str]:
        """(pretty-printed clause, where it came from) of r-action ``rid``."""
        key = (kind, rid)
        if key not in self._texts:
            domain = self.policy.domain
            goal = qualified("relrl", t("r_action_text", domain.module, kind, rid, Var("T")))
            res = domain.prolog.query_once(goal)
            text = str(res["T"]) if res else ""
            source = self.sources.get(key)
            if source is None:
                files = domain.prolog.query_once(
                    qualified("relrl", t("r_action_files", domain.module, kind, rid, Var("F")))
                )
                names = [Path(str(f)).name for f in files["F"]] if files else []
                source = "hand-written in " + ", ".join(names) if names else "asserted at run time"
            self._texts[key] = (text, source)
        return self._texts[key]

    def entries(self, kind: str, *, top: int | None = None) -> list[Entry]:
        """The decision list of ``kind``, most visited r-states first."""
        q = self.policy.tables[kind]
        m = self.model.kinds.get(kind, KindModel())
        rstates = {s: None for s in m.decision_states()}
        rstates.update({s: None for s in q.rstates()})
        out = []
        for s in rstates:
            ids = self.offered(kind, s)
            if not ids:
                continue
            chosen = greedy(q, s, ids)
            e = Entry(kind, s, chosen, {i: q[s, i] for i in ids}, {i: m.visits(s, i) for i in ids})
            e.expected = m.successors(s, chosen)
            e.reward = m.mean_reward(s, chosen)
            out.append(e)
        out.sort(key=lambda e: (-e.total, repr(e.rstate)))
        out = out[:top] if top is not None else out
        for e in out:
            assert e.chosen is not None
            e.clause, e.source = self.clause(kind, e.chosen)
        return out

    def aliasing(self, kind: str, *, top: int = 20) -> list[dict[str, Any]]:
        """Per r-state with a modelled greedy pair: visits, mixing, spread (see the module
        docstring), sorted by visits x spread."""
        q = self.policy.tables[kind]
        m = self.model.kinds.get(kind)
        if m is None:
            return []
        gamma = gamma_of(self.folder, kind)
        rows: list[dict[str, Any]] = []
        for s in m.decision_states():
            ids = self.offered(kind, s)
            if not ids:
                continue
            a = greedy(q, s, ids)
            succ = m.successors(s, a)
            if not succ:
                continue
            r = m.mean_reward(s, a) or 0.0
            returns = [(r + gamma * self.value(q, m, s2), p) for s2, p in succ]
            mean = sum(v * p for v, p in returns)
            spread = math.sqrt(max(0.0, sum(p * (v - mean) ** 2 for v, p in returns)))
            n = m.visits(s, a)
            rows.append(
                {
                    "rstate": ", ".join(show(x) for x in s),
                    "chosen": a,
                    "visits": n,
                    "successors": len(succ),
                    "mixing": round(1.0 - succ[0][1], 4),
                    "spread": round(spread, 4),
                    "expected_return": round(mean, 4),
                    "cost": round(n * spread, 4),
                }
            )
        rows.sort(key=lambda row: (-float(row["cost"]), str(row["rstate"])))
        return rows[:top]

    def value(self, q: QTable, m: KindModel, s: RState) -> float:
        """V(s) by the greedy rule (0 for an outcome)."""
        if is_terminal(s):
            return 0.0
        ids = m.offered_in(s)
        return max((q[s, i] for i in ids), default=q.initial)


# -- formats -------------------------------------------------------------------------------


def markdown(ex: Explainer, kinds: list[str], *, top: int | None, aliasing: bool) -> str:
    """The decision list (and aliasing report) as Markdown."""
    lines = [f"# Policy {ex.folder}", ""]
    if ex.model.sources:
        lines += ["Model (`model.pl`) counted from: " + "; ".join(ex.model.sources) + ".", ""]
    else:
        lines += ["No `model.pl` in this folder: no visit counts or expected r-states.", ""]
    for kind in kinds:
        entries = ex.entries(kind, top=top)
        lines += [f"## Kind {kind}: {len(entries)} r-states", ""]
        for n, e in enumerate(entries, 1):
            lines += _entry_md(n, e)
        if aliasing:
            lines += _aliasing_md(ex.aliasing(kind, top=top or 20))
    return "\n".join(lines).rstrip() + "\n"


def _entry_md(n: int, e: Entry) -> list[str]:
    out = [f"### {n}. [{', '.join(show(a) for a in e.rstate)}]", ""]
    out.append(
        f"- **r-action {e.chosen}** (Q {e.q[e.chosen]:.4g}, taken {e.visits[e.chosen]} times), "  # type: ignore[index]
        f"{e.source}:"
    )
    out += ["", "  ```prolog", *("  " + x for x in e.clause.rstrip().splitlines()), "  ```", ""]
    others = [i for i in sorted(e.q, key=lambda i: (-e.q[i], i)) if i != e.chosen]
    if others:
        alts = ", ".join(f"{i} (Q {e.q[i]:.4g}, {e.visits[i]}x)" for i in others)
        out.append(f"- alternatives: {alts}")
    if e.expected:
        nxt = "; ".join(f"{p:.2f} [{', '.join(show(a) for a in s)}]" for s, p in e.expected[:5])
        more = f" (+{len(e.expected) - 5} more)" if len(e.expected) > 5 else ""
        out.append(f"- leads to: {nxt}{more}; mean reward {e.reward:.4g}")
    return [*out, ""]


def _aliasing_md(rows: list[dict[str, Any]]) -> list[str]:
    out = [
        "### Aliasing: r-states whose instances the greedy r-action takes to different returns",
        "",
        "| r-state | r-action | taken | successors | mixing | spread | expected return |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        out.append(
            f"| {r['rstate']} | {r['chosen']} | {r['visits']} | {r['successors']} | "
            f"{r['mixing']:.3f} | {r['spread']:.3g} | {r['expected_return']:.4g} |"
        )
    return [*out, ""]


def prolog_text(ex: Explainer, kinds: list[str], *, top: int | None) -> str:
    """The decision list as consultable facts ``decision(Kind, Rank, RState, Id, Q, Visits,
    Alternatives, Expected, Source)`` (Alternatives: ``alt(Id, Q, Visits)``, best first;
    Expected: ``P-NextRState``, most probable first)."""
    terms = []
    for kind in kinds:
        for n, e in enumerate(ex.entries(kind, top=top), 1):
            assert e.chosen is not None
            alts = [
                Term("alt", i, e.q[i], e.visits[i]) for i in sorted(e.q, key=lambda i: (-e.q[i], i))
            ]
            expected = [Term("-", p, list(s)) for s, p in e.expected]
            terms.append(
                Term(
                    "decision",
                    kind,
                    n,
                    list(e.rstate),
                    e.chosen,
                    e.q[e.chosen],
                    e.visits[e.chosen],
                    alts,
                    expected,
                    e.source,
                )
            )
    prolog = ex.policy.domain.prolog
    res = prolog.query_once(qualified("relrl", t("terms_text", terms, Var("T"))))
    assert res is not None
    header = (
        f"%  Decision list of the policy in {ex.folder} (pyrelrl explain --format pl):\n"
        "%  decision(Kind, Rank, RState, Id, Q, Visits, Alternatives, Expected, Source).\n"
    )
    return header + str(res["T"])
