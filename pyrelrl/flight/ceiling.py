"""The ceiling of a rule set: the best deterministic table policy over its r-states.

Any learner over the chapter's r-states ends with a table r-state -> stick label per
controller, so the best such table bounds what BC, exploration and rQ-learning can reach on
this simulator. The search is the cross-entropy method over those tables: a categorical
distribution over the five labels of every r-state of both kinds; each generation samples
``population`` tables, flies each on ``flights`` turbulence seeds (the same seeds for every
table of a generation), keeps the best ``elite`` share and moves the distributions towards
the elite's labels, but only in the r-states the elite visited (elsewhere the labels were
never flown, so they carry no information).

Score of a flight, per mission goal (a goal never reached scores 0)::

    0.5 [within 100 ft] + 0.25 [within 200 ft] + 0.25 exp(-miss / 1000 ft)

so the search sees progress long before a goal is passed within 100 ft. The result is the
most likely table of the last distribution (labels of never-visited r-states: ``nil``),
flown once more on fresh turbulence seeds (its reported figures) and written as an ordinary
policy folder (every possible r-action, Q 1 for the table's choice) that ``pyrelrl flight
tables`` and ``eval`` score like any learned policy. Two diagnostic forms write only
``ceiling.json``: ``within`` a learned policy's r-actions (what its learner could have
chosen), and with a ``helper`` pilot flying one axis (which controller limits).
"""

from __future__ import annotations

import json
import math
import tempfile
import time
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.experiments.sweep import check_backend, run_sweep
from pyrelrl.fileio import atomic_write_text
from pyrelrl.flight.evaluation import mission_data
from pyrelrl.flight.mission import mission_named, parse_mission
from pyrelrl.flight.sections import MISSION_COPY
from pyrelrl.flight.sim import AILERON_GAIN, ELEVATOR_GAIN
from pyrelrl.flight.tablepolicy import (
    KEEP,
    TableFlyer,
    export_table,
    labels_of,
    policy_tables,
)
from pyrelrl.flight.terms import rule_set
from pyrelrl.progress import Progress

RESULT_FILE = "ceiling.json"


@dataclass(frozen=True)
class CeilingSettings:
    """What is searched and how (every field is recorded in ``ceiling.json``)."""

    rules: str = "chapter"
    mission: str = "eight_goals"
    """A shipped mission's stem or a mission file."""
    turbulence: int = 10
    aircraft: str = "t6texan2"
    control_hz: int = 10
    aileron_gain: float = AILERON_GAIN
    elevator_gain: float = ELEVATOR_GAIN
    """Stick -> surface scaling (:mod:`pyrelrl.flight.sim`), recorded in the policy folder's
    ``[environment]`` like the control rate."""
    helper: str = ""
    """A scripted pilot (e.g. ``pid``) that flies the ``helped`` kind's axis, so that only
    the other controller is searched (which of the two limits the rule set)."""
    helped: str = ""
    population: int = 48
    elite: int = 6
    generations: int = 30
    flights: int = 2
    """Flights per table and generation (turbulence seeds shared by the generation)."""
    step_size: float = 0.3
    """Weight of the elite's label frequencies in the new distribution."""
    floor: float = 0.02
    """Least probability of any label, so that no label is ruled out for good."""
    final_flights: int = 20
    """Flights of the final table on fresh seeds (its reported figures)."""
    seed: int = 0
    within: str | None = None
    """A policy folder: only the labels of its r-actions are searched in each r-state, and
    an r-state where it has none keeps the previous label (as its evaluation does)."""
    start_from: str | None = None
    """A policy folder whose greedy table gets half the initial distribution's mass."""


def flight_score(info: Mapping[str, Any], goals: int) -> float:
    """The search's score of one flight (see the module docstring)."""
    total = 0.0
    for lateral, vertical in info["miss_ft"]:
        total += 0.5 * (lateral <= 100 and vertical <= 100)
        total += 0.25 * (lateral <= 200 and vertical <= 200)
        total += 0.25 * math.exp(-math.hypot(lateral, vertical) / 1000.0)
    return total / goals


_FLYERS: dict[str, TableFlyer] = {}


SETUP_KEYS = (
    "rules",
    "mission",
    "turbulence",
    "aircraft",
    "control_hz",
    "aileron_gain",
    "elevator_gain",
    "helper",
    "helped",
)
"""What a worker's flyer is made of (a job carries them beside its tables and seeds)."""
ENVIRONMENT_KEYS = SETUP_KEYS[:-2]
"""The settings a policy folder's ``[environment]`` records (no helper pilot there)."""


def _key(job: Mapping[str, Any]) -> str:
    return json.dumps({k: job[k] for k in SETUP_KEYS}, sort_keys=True)


def _release(job: Mapping[str, Any]) -> None:
    """Close this process's flyer of a set-up (its Domain holds the flight module)."""
    flyer = _FLYERS.pop(_key(job), None)
    if flyer is not None:
        flyer.domain.close()


def _flyer(job: Mapping[str, Any]) -> TableFlyer:
    """This process's flyer of a job's set-up (a Domain with every r-action asserted)."""
    key = _key(job)
    hit = _FLYERS.get(key)
    if hit is None:
        from pyrelrl import registry

        domain = registry.get("flight").make_domain()
        kinds = rule_set(job["rules"])
        for kind in kinds:
            domain.all_r_actions(kind)
        mission = parse_mission(job["mission"], "<mission>")
        hit = _FLYERS[key] = TableFlyer(
            domain,
            mission,
            kinds,
            turbulence=job["turbulence"],
            aircraft=job["aircraft"],
            control_hz=job["control_hz"],
            aileron_gain=job["aileron_gain"],
            elevator_gain=job["elevator_gain"],
            helper=job["helper"],
            helped=job["helped"],
        )
    return hit


def score_tables(job: dict[str, Any]) -> list[dict[str, Any]]:
    """Sweep worker: fly each table of ``job["tables"]`` on every seed of ``job["seeds"]``."""
    flyer = _flyer(job)
    goals = len(flyer.env.mission.waypoints)
    out = []
    for tables in job["tables"]:
        scores, w100, w200, crashes = [], [], [], 0
        visits = {k: np.zeros(len(s), dtype=np.int64) for k, s in flyer.spaces.items()}
        for seed in job["seeds"]:
            info, seen = flyer.fly(tables, seed)
            scores.append(flight_score(info, goals))
            w100.append(info["w100"])
            w200.append(info["w200"])
            crashes += bool(info.get("crashed"))
            for k in visits:
                visits[k] += seen[k]
        out.append(
            {
                "score": float(np.mean(scores)),
                "w100": float(np.mean(w100)),
                "w200": float(np.mean(w200)),
                "crashes": crashes,
                "visits": {k: v.tolist() for k, v in visits.items()},
            }
        )
    return out


def _initial(
    sizes: Mapping[str, int],
    start: Mapping[str, Sequence[int]] | None,
    allowed: Mapping[str, np.ndarray] | None = None,
) -> dict[str, np.ndarray]:
    """Uniform over each r-state's allowed labels (all five without ``allowed``; none: the
    row is zero and the r-state keeps the previous label), half the mass on ``start``."""
    probs = {}
    for k, n in sizes.items():
        mask = allowed[k] if allowed else np.ones((n, 5), dtype=bool)
        p = mask.astype(float)
        probs[k] = p / np.maximum(p.sum(axis=1, keepdims=True), 1.0)
    for k, labels in (start or {}).items():
        p = probs[k]
        rows = np.flatnonzero(p.sum(axis=1) > 0)
        chosen = np.asarray(labels, dtype=int)[rows]
        ok = chosen != KEEP
        ok[ok] = p[rows[ok], chosen[ok]] > 0
        p[rows[ok]] *= 0.5
        p[rows[ok], chosen[ok]] += 0.5
    return probs


def _update(
    probs: dict[str, np.ndarray],
    elite: Sequence[Mapping[str, np.ndarray]],
    visits: Sequence[Mapping[str, Sequence[int]]],
    step: float,
    floor: float,
) -> None:
    """Move each visited r-state's distribution towards the labels the elite chose there
    (labels outside an r-state's allowed ones keep probability 0)."""
    for k, p in probs.items():
        counts = np.zeros_like(p)
        seen = np.zeros(len(p), dtype=bool)
        for tables, v in zip(elite, visits, strict=True):
            visited = (np.asarray(v[k]) > 0) & (tables[k] != KEEP)
            counts[np.arange(len(p))[visited], tables[k][visited]] += 1
            seen |= visited
        allowed = p > 0
        freq = counts[seen] / counts[seen].sum(axis=1, keepdims=True)
        p[seen] = (1 - step) * p[seen] + step * freq
        p[:] = np.where(allowed, np.maximum(p, floor), 0.0)
        p /= np.maximum(p.sum(axis=1, keepdims=True), 1e-300)


def search(
    settings: CeilingSettings,
    out: str | Path,
    *,
    workers: int = 1,
    backend: str = "processes",
    address: str | None = None,
    progress: bool = True,
) -> dict[str, Any]:
    """Run the cross-entropy search, write ``out/ceiling.json`` and (without a helper pilot)
    the best table's policy folder ``out``; return the result."""
    check_backend(backend, address)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    mission = mission_named(settings.mission)
    kinds = rule_set(settings.rules)
    fields = asdict(settings)
    base = {k: fields[k] for k in SETUP_KEYS} | {"mission": mission_data(mission)}
    # Read before this process's flyer opens the flight module (one Domain at a time).
    start = policy_tables(settings.start_from, kinds)[0] if settings.start_from else None
    allowed = policy_tables(settings.within, kinds)[1] if settings.within else None
    local = _flyer(base)
    sizes = {k: len(local.spaces[k]) for k in kinds}
    probs = _initial(sizes, start, allowed)
    rng = np.random.default_rng([settings.seed, 41])
    ever = {k: np.zeros(n, dtype=np.int64) for k, n in sizes.items()}
    history: list[dict[str, Any]] = []
    best: dict[str, Any] = {"score": -1.0}
    bar = Progress(settings.generations, "ceiling search", enabled=progress)
    t0 = time.monotonic()
    for gen in range(settings.generations):
        seeds = [int(s) for s in rng.integers(0, 2**31, settings.flights)]
        pop = [{k: _sample(rng, probs[k]) for k in kinds} for _ in range(settings.population)]
        results = _score(pop, seeds, base, workers, backend, address)
        order = np.argsort([-r["score"] for r in results], kind="stable")
        elite = [pop[i] for i in order[: settings.elite]]
        visits = [results[i]["visits"] for i in order[: settings.elite]]
        _update(probs, elite, visits, settings.step_size, settings.floor)
        for r in results:
            for k in kinds:
                ever[k] += np.asarray(r["visits"][k])
        top = results[order[0]]
        if top["score"] > best["score"]:
            best = {
                "score": top["score"],
                "generation": gen,
                "tables": {k: v.tolist() for k, v in pop[order[0]].items()},
            }
        row = {
            "generation": gen,
            "best_score": round(top["score"], 4),
            "elite_score": round(
                float(np.mean([results[i]["score"] for i in order[: settings.elite]])), 4
            ),
            "mean_score": round(float(np.mean([r["score"] for r in results])), 4),
            "best_w100": round(top["w100"], 4),
            "best_w200": round(top["w200"], 4),
            "crash_share": round(
                sum(r["crashes"] for r in results) / (settings.population * settings.flights), 4
            ),
            "entropy": {k: round(float(_entropy(p)), 3) for k, p in probs.items()},
        }
        history.append(row)
        # The history so far, so that a long search can be watched (and is not all lost).
        partial = {"settings": asdict(settings), "complete": False, "history": history}
        atomic_write_text(out / RESULT_FILE, json.dumps(partial, indent=1))
        bar.update(1, best=row["best_score"], w100=row["best_w100"])
    bar.close()
    final = {k: _final(probs[k], ever[k] > 0, labels_of(k).index("nil")) for k in kinds}
    # Fresh seeds: the search's own flights flatter the tables it selected on them.
    check_seeds = [int(s) for s in rng.integers(0, 2**31, settings.final_flights)]
    [check] = _score([final], check_seeds, base, workers, backend, address)
    final_figures = {key: check[key] for key in ("score", "w100", "w200", "crashes")}
    final_figures["flights"] = settings.final_flights
    spaces = local.spaces
    result = {
        "settings": asdict(settings),
        "complete": True,
        "kinds": list(kinds),
        "rstates": sizes,
        "rstates_visited": {k: int((ever[k] > 0).sum()) for k in kinds},
        "flights": settings.generations * settings.population * settings.flights,
        "seconds": round(time.monotonic() - t0, 1),
        "history": history,
        "best_sampled": best,
        "final": final_figures,
        "table": {
            k: [
                {
                    "rstate": [str(t) for t in rs],
                    "label": "keep" if final[k][i] == KEEP else labels_of(k)[int(final[k][i])],
                    "visits": int(ever[k][i]),
                }
                for i, rs in enumerate(spaces[k].rstates())
            ]
            for k in kinds
        },
    }
    _release(base)
    if not (settings.helper or settings.within):  # a whole table over every r-action
        environment = {k: fields[k] for k in ENVIRONMENT_KEYS}
        if settings.mission.endswith(".toml") and mission.path is not None:  # travels along
            atomic_write_text(out / MISSION_COPY, Path(mission.path).read_text(encoding="utf-8"))
            environment["mission"] = MISSION_COPY
        export_table(
            spaces,
            {k: final[k].tolist() for k in kinds},
            out,
            environment=environment,
            seed=settings.seed,
            meta={"ceiling": RESULT_FILE},
        )
    atomic_write_text(out / RESULT_FILE, json.dumps(result, indent=1))
    return result


def _sample(rng: np.random.Generator, p: np.ndarray) -> np.ndarray:
    u = rng.random((len(p), 1))
    c = p.cumsum(axis=1)
    picks = (c < u * c[:, -1:]).sum(axis=1).clip(0, 4)
    return np.where(c[:, -1] > 0, picks, KEEP)


def _entropy(p: np.ndarray) -> float:
    """Mean entropy of the r-states' label distributions, in units of log 5."""
    logs = np.log(np.where(p > 0, p, 1.0))
    return float(-(p * logs).sum(axis=1).mean() / math.log(5))


def _final(p: np.ndarray, visited: np.ndarray, nil: int) -> np.ndarray:
    """The most likely label of every visited r-state; elsewhere ``nil`` if allowed, the
    first allowed label otherwise, and KEEP where no label is."""
    allowed = p > 0
    default = np.where(allowed[:, nil], nil, allowed.argmax(axis=1))
    table = np.where(visited, p.argmax(axis=1), default)
    return np.where(allowed.any(axis=1), table, KEEP)


def _score(
    pop: list[dict[str, np.ndarray]],
    seeds: list[int],
    base: dict[str, Any],
    workers: int,
    backend: str,
    address: str | None,
) -> list[dict[str, Any]]:
    plain = [{k: v.tolist() for k, v in t.items()} for t in pop]
    if workers <= 1:
        return score_tables({**base, "tables": plain, "seeds": seeds})
    n = min(len(plain), workers * 4)  # small parts balance fast (crashing) and slow tables
    jobs = [{**base, "id": f"part{j}", "tables": plain[j::n], "seeds": seeds} for j in range(n)]
    with tempfile.TemporaryDirectory(prefix="pyrelrl-ceiling-") as tmp:
        done = run_sweep(
            f"{__name__}:score_tables",
            jobs,
            tmp,
            workers=workers,
            progress=False,
            backend=backend,
            address=address,
        )
    results: list[dict[str, Any]] = [{}] * len(plain)
    for j, job in enumerate(jobs):
        for i, r in zip(range(j, len(plain), n), done[job["id"]], strict=True):
            results[i] = r
    return results
