"""The Blocks World's part of ``make demo``: train on 4 blocks from ``train.toml``, then play
the greedy policy on 4, 5 and 6 blocks without relearning, and print a small table."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from pyrelrl.learn import load_config
from pyrelrl.learn.config import parse_override
from pyrelrl.learn.pipeline import run
from pyrelrl.registry import DomainSpec

SIZES = (4, 5, 6)
EPISODES = 200


def run_demo(spec: DomainSpec, out: Path, *, seed: int) -> dict[str, Any]:
    """Train into ``out/run`` (the default configuration, seeded with ``seed``) and evaluate
    ``EPISODES`` greedy episodes per number of blocks; returns the figures."""
    from pyrelrl.blocks.spec import env_for, greedy_figures

    config_path = spec.default_config()
    assert config_path is not None, "domains/blocks/train.toml is missing"
    overrides = [parse_override(f"seed={seed}"), parse_override("transfer.blocks=[]")]
    config = load_config(config_path, lambda _name: spec.schema(), overrides)
    summary = run(spec, config, Path(out) / "run", progress=False)
    assert summary.policy is not None
    with summary.policy as policy:
        figures = {
            n: greedy_figures(env_for(config, n), policy, episodes=EPISODES, seed=seed + 7)
            for n in SIZES
        }
    before = summary.evaluations[0]["success"] if summary.evaluations else None
    r_actions = summary.prepare.get("cloning", {}).get("induced", {})
    print(f"\nBlocks World: trained on 4 blocks ({summary.training['episodes']} rQ episodes,")
    print(f"  r-actions {r_actions}; greedy success before RL {before}), then without relearning:")
    print(f"  {'blocks':>6}  {'success':>7}  {'steps':>6}  {'expert':>6}  {'worst':>5}")
    for n, f in figures.items():
        print(
            f"  {n:>6}  {f['success']:>7.3f}  {f['steps']:>6.2f}  {f['expert_steps']:>6.2f}"
            f"  {f['worst_steps']!s:>5}"
        )
    return {
        "trained_on": 4,
        "episodes_per_size": EPISODES,
        "r_actions": r_actions,
        "success_before_rl": before,
        "figures": {f"{n} blocks": f for n, f in figures.items()},
    }
