"""Figures 3 and 6: an expert's trace beside the learned policy's flight (plan view and
altitude)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from pyrelrl.fileio import atomic_savefig
from pyrelrl.flight.evaluation import fly_policy
from pyrelrl.flight.mission import Mission
from pyrelrl.flight.sections import environment
from pyrelrl.flight.traces import record_flight
from pyrelrl.learn import Policy, RunConfig


def plot_flights(
    policy: Policy,
    config: RunConfig,
    mission: Mission,
    path: str | Path,
    *,
    turbulence: int = 10,
    seed: int = 0,
    pilot: str = "pid",
) -> dict[str, Any]:
    """Figure 3/6-like PNG: expert trace and learned policy, plan view and altitude."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    expert = record_flight(mission, pilot, turbulence, seed, environment(config).aircraft)
    ex = [
        (f.raw["north_ft"], f.raw["east_ft"], f.raw["alt_ft"], f.raw["t_s"]) for f in expert.frames
    ]
    learned, _ = fly_policy(policy, config, mission, turbulence, seed)
    dt = 1.0 / 10
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 5))
    a1.plot(
        [p[1] for p in ex], [p[0] for p in ex], "-", color="tab:blue", label=f"expert ({pilot})"
    )
    a1.plot(
        [p[1] for p in learned.trajectory],
        [p[0] for p in learned.trajectory],
        "--",
        color="tab:red",
        label="learned policy",
    )
    a1.plot(
        [w.east_ft for w in mission.waypoints],
        [w.north_ft for w in mission.waypoints],
        "ks",
        label="waypoints",
    )
    a1.set_xlabel("east (ft)")
    a1.set_ylabel("north (ft)")
    a1.set_aspect("equal", adjustable="datalim")
    a1.legend()
    a2.plot([p[3] for p in ex], [p[2] for p in ex], "-", color="tab:blue", label="expert")
    a2.plot(
        [i * dt for i in range(len(learned.trajectory))],
        [p[2] for p in learned.trajectory],
        "--",
        color="tab:red",
        label="learned policy",
    )
    for g in expert.goals:
        a2.plot(g.step * dt, mission.waypoints[g.index].altitude_ft, "bs", ms=5)
    for g in learned.goals:
        a2.plot(g.step * dt, mission.waypoints[g.index].altitude_ft, "rs", ms=5)
    a2.set_xlabel("time (s)")
    a2.set_ylabel("altitude (ft)")
    a2.legend()
    fig.suptitle(
        f"{mission.name}, turbulence {turbulence}: learned "
        f"{100 * learned.within_100_rate:.0f}% within 100 ft, expert "
        f"{100 * sum(g.within_100 for g in expert.goals) / len(mission.waypoints):.0f}%"
    )
    fig.tight_layout()
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    atomic_savefig(fig, path, dpi=90)
    plt.close(fig)
    return {
        "png": str(path),
        "learned_pct_within_100ft": 100 * learned.within_100_rate,
        "learned_crashed": learned.crashed,
    }
