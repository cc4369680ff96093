"""The experts' traces as the pipeline's demonstrations: cloning frames and seeding episodes.

A run records one trace per ``[demonstrations] pilots`` entry into ``OUT/traces/`` (named
``NN_<pilot>.jsonl``, the provenance of the clauses cloned from them) and reads the recorded
``files``; every trace gives its frames (state term, the stick as a ``move_stick`` label per
kind) and one seeding episode with the environment's rewards.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from pyrelrl.flight.env import Rewards
from pyrelrl.flight.mission import Mission
from pyrelrl.flight.terms import StateBuilder, stick_action, uses_path_error
from pyrelrl.flight.traces import Trace, read_trace, record_flight, write_trace
from pyrelrl.learn import Frame, Transition
from pyrelrl.learn.seeding import Demonstrations
from pyrelrl.progress import Progress

if TYPE_CHECKING:
    from pyrelrl.flight.sections import Environment

TRACES = "traces"


def trace_frames(trace: Trace, kinds: Sequence[str], source: str = "") -> list[Frame]:
    """Cloning frames: state term and the expert's stick as a ``move_stick`` label per kind."""
    builder = StateBuilder(uses_path_error(kinds))
    expert = trace.header.pilot
    frames = []
    for fr in trace.frames:
        state = builder(fr.features)
        stick = (fr.stick_x, fr.stick_y)
        actions = {k: stick_action(k, stick) for k in kinds}
        frames.append(Frame(state, actions, source, fr.step, expert))
    return frames


def trace_transitions(
    trace: Trace, kinds: Sequence[str], rewards: Rewards | None = None
) -> list[Transition]:
    """Seeding transitions of a trace with the environment's rewards."""
    rewards = rewards or Rewards()
    frames = trace_frames(trace, kinds)
    feats = [fr.features for fr in trace.frames]
    by_step = {g.step: g for g in trace.goals}
    out = []
    for i, fr in enumerate(frames):
        last = i == len(frames) - 1
        if last and trace.crashed:
            reward = dict.fromkeys(kinds, rewards.crash)
        else:
            g = by_step.get(i + 1)
            after = feats[i + 1] if not last else feats[i]
            reward = {k: rewards.for_goal(k, g) + rewards.shaped(k, after) for k in kinds}
        nxt = frames[i + 1].state if not last else fr.state
        out.append(Transition(fr.state, fr.actions, reward, nxt, last))
    return out


def record_traces(
    mission: Mission,
    pilots: Sequence[str],
    *,
    turbulence: int,
    seed: int,
    environment: Environment,
    out: Path,
    progress: bool = False,
) -> list[tuple[str, Trace]]:
    """One flight per pilot (turbulence seeds ``seed``, ``seed + 1``, ...), written to
    ``out/traces/NN_<pilot>.jsonl``; returns (name relative to ``out``, trace) pairs."""
    found = []
    bar = Progress(len(pilots), "recording expert traces", enabled=progress)
    for i, pilot in enumerate(pilots):
        trace = record_flight(mission, pilot, turbulence, seed + i, sim=environment.sim())
        name = f"{TRACES}/{i:02d}_{pilot}.jsonl"
        write_trace(out / name, trace)
        found.append((name, trace))
        bar.update(1)
    bar.close()
    return found


def demonstrations(
    traces: Sequence[tuple[str, Trace]], kinds: Sequence[str], rewards: Rewards
) -> Demonstrations:
    """Frames (in trace order) and one seeding episode per trace."""
    demos = Demonstrations(sources=[name for name, _ in traces])
    for name, trace in traces:
        demos.frames.extend(trace_frames(trace, kinds, name))
        demos.episodes.append(trace_transitions(trace, kinds, rewards))
    return demos


def read_traces(paths: Sequence[Path]) -> list[tuple[str, Trace]]:
    """Recorded trace files, each named by its path."""
    return [(str(p), read_trace(p)) for p in paths]
