"""Deep-RL baselines: MaskablePPO runs on a relational view (when the ``baselines`` extra is
installed), and the comparison's arithmetic (levels, episodes to reach them) is right."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

import pyrelrl.envs  # noqa: E402, F401

ROOT = Path(__file__).resolve().parent.parent


def _baselines():
    spec = importlib.util.spec_from_file_location("baselines", ROOT / "benchmarks" / "baselines.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules["baselines"] = module  # dataclasses look their module up
    spec.loader.exec_module(module)
    return module


def test_maskable_ppo_trains_on_the_krk_view():
    sb3_contrib = pytest.importorskip(
        "sb3_contrib", reason="the baselines extra is not installed (pip install -e '.[baselines]')"
    )
    torch = pytest.importorskip("torch")
    torch.set_num_threads(1)
    env = gymnasium.make("pyrelrl/KRK-v0")
    model = sb3_contrib.MaskablePPO(
        "MlpPolicy", env, n_steps=128, batch_size=64, n_epochs=1, seed=0, device="cpu"
    )
    model.learn(256)
    assert model.num_timesteps >= 256
    obs, _ = env.reset(seed=1)
    mask = env.unwrapped.action_masks()
    action, _ = model.predict(obs, deterministic=True, action_masks=mask)
    assert mask[int(action)]  # the masked policy never picks an r-action not on offer
    env.close()


def _seed(points):
    return {"curve": [{"episodes": e, "success": {"A": s}, **extra} for e, s, extra in points]}


def test_levels_and_episodes_to_reach_them():
    b = _baselines()
    ours = {
        "budget": {"points": [0, 100]},
        "seeds": {
            "0": _seed(
                [
                    (0, 0.9, {"demonstration_episodes": 20}),
                    (100, 1.0, {"demonstration_episodes": 20}),
                ]
            ),
            "1": _seed(
                [
                    (0, 0.5, {"demonstration_episodes": 20}),
                    (100, 0.95, {"demonstration_episodes": 20}),
                ]
            ),
        },
    }
    raw = {
        "budget": {"steps": 1000},
        "seeds": {
            "0": _seed([(0, 0.0, {}), (500, 0.8, {}), (900, 0.9, {})]),
            "1": _seed([(0, 0.0, {}), (400, 0.7, {}), (800, 0.9, {})]),
        },
    }
    rows = b.summarise({"methods": {"ours": ours, "ppo_raw": raw}})
    by = {r["method"]: r for r in rows}
    to_raw = {m: by[m]["to"]["ppo_raw"] for m in by}
    assert to_raw["ppo_raw"]["level"] == pytest.approx(0.9)  # the baseline's final mean
    assert to_raw["ppo_raw"]["mean"] == pytest.approx(850) and to_raw["ppo_raw"]["worst"] == 900
    # ours counts its expert episodes: seed 0 at 20, seed 1 only after 100 RL episodes (120).
    assert to_raw["ours"]["mean"] == pytest.approx(70) and to_raw["ours"]["worst"] == 120
    assert by["ours"]["final_worst"] == pytest.approx(0.95)
    assert np.isclose(by["ours"]["final_mean"], 0.975)
    assert by["ours"]["ratio"]["ppo_raw"] == pytest.approx(850 / 70)
    # The baseline never reached ours' worst final (95%) in its 850 episodes (mean of the
    # last points), which every seed of ours reached after 120: at least 850 / 120.
    assert by["ours"]["ratio_at_least"]["ppo_raw"] == pytest.approx(850 / 120)
