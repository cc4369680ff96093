"""Slow tier: the transfer target over several training seeds (each seed also draws other
demonstrations), with the figures printed for domains/blocks/README.md."""

from __future__ import annotations

import pytest

from pyrelrl.blocks.spec import SPEC, env_for, greedy_figures
from pyrelrl.learn import load_config
from pyrelrl.learn.config import parse_override
from pyrelrl.learn.pipeline import run

SEEDS = range(5)


@pytest.mark.slow
@pytest.mark.parametrize("noise", [0.3, 0.5])
def test_every_training_seed_transfers_from_4_to_5_and_6_blocks(prolog, tmp_path, noise):
    rows = []
    for seed in SEEDS:
        sets = [f"seed={seed}", f"demonstrations.seed={100 + seed}", "transfer.blocks=[]"]
        sets.append(f"demonstrations.noise={noise}")
        config = load_config(
            SPEC.default_config(), lambda _n: SPEC.schema(), [parse_override(s) for s in sets]
        )
        summary = run(SPEC, config, tmp_path / str(seed), prolog=prolog, progress=False)
        with summary.policy as policy:
            figures = {
                n: greedy_figures(env_for(config, n), policy, episodes=500, seed=11)
                for n in (4, 5, 6, 8)
            }
        before = summary.evaluations[0]["success"]
        rows.append((seed, before, figures))
        print(
            f"noise {noise} seed {seed}: r-actions {summary.prepare['cloning']['induced']}, "
            f"before RL {before}, "
            + ", ".join(
                f"{n}: {f['success']:.3f} in {f['steps']:.2f} (expert {f['expert_steps']:.2f})"
                for n, f in figures.items()
            )
        )
    successes = {n: [f[n]["success"] for _, _, f in rows] for n in (5, 6)}
    print(noise, {n: (sum(v) / len(v), min(v)) for n, v in successes.items()})
    if noise == 0.3:  # the default; at 0.5 the figures are reported, not promised
        assert all(s == 1.0 for v in successes.values() for s in v)
