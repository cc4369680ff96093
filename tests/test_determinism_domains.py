"""Determinism of the flight and robot domains through their CLIs: the same seed gives the
same Q-table, learned r-actions, policy and evaluation JSON on janus, on pyswip, and across two
janus runs (KRK: tests/test_determinism.py)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.domain_runs import CLI, outputs, run, session_inputs, trained


def _evaluation(domain: str, policy: Path, backend: str, inputs) -> dict:
    out = policy / f"eval-{backend}.json"
    if domain == "flight":
        cmd = [*CLI, "flight", "eval", "--policy", str(policy)]
        cmd += ["--mission", str(inputs.flight_mission), "--turbulence", "10"]
        cmd += ["--trials", "2", "--seed", "1", "--quiet"]
    else:
        cmd = [*CLI, "robot", "eval", "--policy", str(policy), "--map", str(inputs.robot_map)]
        cmd += ["--task", "navigate", "--mode", "continuous", "--max-steps", "400"]
    run([*cmd, "--json", str(out)], backend)
    data = json.loads(out.read_text())
    for volatile in ("seconds", "policy"):  # wall time, the policy folder's path
        data.pop(volatile, None)
    return data


@pytest.mark.parametrize("domain", ["flight", "robot"])
def test_same_seed_same_policy_and_evaluation_on_both_backends_and_runs(domain, tmp_path_factory):
    inputs = session_inputs(tmp_path_factory)
    runs = {
        "janus": trained(domain, "janus", tmp_path_factory),
        "janus again": trained(domain, "janus", tmp_path_factory, n=2),
        "pyswip": trained(domain, "pyswip", tmp_path_factory),
    }
    policies = {name: outputs(domain, folder) for name, folder in runs.items()}
    evaluations = {
        name: _evaluation(domain, folder, name.split()[0], inputs) for name, folder in runs.items()
    }
    reference = policies["janus"]
    for name in ("janus again", "pyswip"):
        for file in reference:
            assert policies[name][file] == reference[file], f"{domain}: {file} differs ({name})"
        assert evaluations[name] == evaluations["janus"], f"{domain}: evaluation differs ({name})"
    # The evaluation actually flew / drove the learned policy.
    if domain == "flight":
        assert evaluations["janus"]["trials"] == 2 and evaluations["janus"]["steps"] > 0
    else:
        assert evaluations["janus"]["runs"] == 3
        assert sum(row["decisions"] for row in evaluations["janus"]["per_task"]) > 0
