"""The robot environment's observations and state terms stay bit-identical to a golden
fingerprint recorded before the environment was optimised (issue 24).

Each scenario drives :class:`RobotEnv` with the route teacher and, every fifth decision, a
seeded random action (so that the robot also brushes walls, re-plans and sees odd scans);
every step's laser and sonar bytes, landmarks, place, snapshot, state term, reward and info
go into one SHA-256 per scenario. Floats enter through ``repr``, so any change of a single
bit shows. Regenerate (only when a change of behaviour is intended) with

    scripts/run python tests/robot/test_env_identity.py --write
"""

from __future__ import annotations

import hashlib
import json
import sys
from pathlib import Path

import numpy as np
import pytest

from pyrelrl.robot import landmarks
from pyrelrl.robot.env import RobotEnv
from pyrelrl.robot.maps import PLACES, load_map
from pyrelrl.robot.places import default_classifier, place_features
from pyrelrl.robot.route import route_action
from pyrelrl.robot.state import sample_states
from pyrelrl.robot.world import ACTIONS, World

GOLDEN = Path(__file__).resolve().parent / "data" / "env_fingerprint.json"
STEPS = 300
# (map, kind, task index, noise seed)
SCENARIOS = [
    ("map1", "navigate", 0, 0),
    ("map1", "follow", 12, 3),
    ("map2", "navigate", 4, 1),
    ("map2", "follow", 15, 2),
    ("map3", "navigate", 7, 5),
    ("map3", "follow", 18, 4),
]


def scenario_digest(map_name: str, kind: str, task: int, seed: int, steps: int = STEPS) -> str:
    """SHA-256 over everything the environment shows in ``steps`` decisions."""
    env = RobotEnv(load_map(map_name), kind, end_on_hit=False)
    rng = np.random.default_rng(seed)
    h = hashlib.sha256()
    term, _ = env.reset(seed=seed, options={"start": task})
    for i in range(steps):
        obs, snap = env.obs, env.snap
        assert obs is not None and snap is not None
        h.update(obs.laser.tobytes())
        h.update(obs.sonar.tobytes())
        h.update(repr((obs.pose, obs.place, obs.landmarks.to_list(), snap, term)).encode())
        if i % 5 == 4:
            action = ACTIONS[int(rng.integers(len(ACTIONS)))]
        else:
            action = route_action(snap)
        term, reward, te, tr, info = env.step({kind: action})
        h.update(repr((action, reward, te, tr, sorted(info.items()))).encode())
        if te or tr:
            term, _ = env.reset(seed=seed + i, options={"start": task})
    return h.hexdigest()


def sample_digest(kind: str, n: int = 150, seed: int = 0) -> str:
    """SHA-256 of :func:`sample_states` (random poses: many more scan shapes than a route)."""
    return hashlib.sha256(repr(sample_states(kind, n, seed)).encode()).hexdigest()


def fingerprint() -> dict[str, str]:
    out = {f"{m}/{k}/{t}/{s}": scenario_digest(m, k, t, s) for m, k, t, s in SCENARIOS}
    out |= {f"sample/{k}": sample_digest(k) for k in ("navigate", "follow")}
    return out


@pytest.mark.parametrize(("map_name", "kind", "task", "seed"), SCENARIOS)
def test_env_matches_golden(map_name: str, kind: str, task: int, seed: int) -> None:
    golden = json.loads(GOLDEN.read_text())
    key = f"{map_name}/{kind}/{task}/{seed}"
    assert scenario_digest(map_name, kind, task, seed) == golden[key]


@pytest.mark.parametrize("kind", ["navigate", "follow"])
def test_sample_states_match_golden(kind: str) -> None:
    assert sample_digest(kind) == json.loads(GOLDEN.read_text())[f"sample/{kind}"]


def _readings(n: int = 120) -> list[tuple[np.ndarray, np.ndarray]]:
    """Laser and sonar readings along a drive through map2 (turning, so scans vary)."""
    world = World(load_map("map2"))
    world.reset(load_map("map2").tasks[0], seed=0)
    out = []
    for i in range(n):
        rd = world.sense()
        out.append((rd.laser, rd.sonar))
        world.step(0.3, 0.8 if i % 40 < 20 else -0.3)
    return out


def test_split_paths_agree(monkeypatch: pytest.MonkeyPatch) -> None:
    """Split-and-merge gives the same landmarks whether the chords are checked in plain
    Python or with numpy (each path alone, every chord)."""
    readings = _readings()
    want = [landmarks.extract(la, so).to_list() for la, so in readings]
    for limit in (0, 10**6):
        monkeypatch.setattr(landmarks, "_PYTHON_SPLIT_MAX", limit)
        assert [landmarks.extract(la, so).to_list() for la, so in readings] == want


def test_place_vote_matches_predict_index() -> None:
    """``predict``'s plain-Python vote equals ``predict_index``'s numpy vote."""
    clf = default_classifier()
    readings = _readings()
    feats = np.array([place_features(la, so) for la, so in readings])
    batch = clf.predict_index(feats)
    assert [clf.predict(la, so) for la, so in readings] == [PLACES[i] for i in batch]


if __name__ == "__main__":
    if "--write" in sys.argv:
        GOLDEN.parent.mkdir(exist_ok=True)
        GOLDEN.write_text(json.dumps(fingerprint(), indent=1) + "\n")
    print(json.dumps(fingerprint(), indent=1))
