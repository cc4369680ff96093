"""Determinism of every domain through the generic CLI: the same seed gives the same run
folder outputs and the same ``pyrelrl eval`` JSON on janus, on pyswip, and across two janus
runs."""

from __future__ import annotations

import pytest

from tests.domain_runs import DOMAINS, evaluation, outputs, trained


@pytest.mark.parametrize("domain", DOMAINS)
def test_same_seed_same_policy_and_evaluation_on_both_backends_and_runs(domain, tmp_path_factory):
    runs = {
        "janus": trained(domain, "janus", tmp_path_factory),
        "janus again": trained(domain, "janus", tmp_path_factory, n=2),
        "pyswip": trained(domain, "pyswip", tmp_path_factory),
    }
    policies = {name: outputs(domain, folder) for name, folder in runs.items()}
    evaluations = {
        name: evaluation(domain, folder, name.split()[0]) for name, folder in runs.items()
    }
    reference = policies["janus"]
    for name in ("janus again", "pyswip"):
        for file in reference:
            assert policies[name][file] == reference[file], f"{domain}: {file} differs ({name})"
        assert evaluations[name] == evaluations["janus"], f"{domain}: evaluation differs ({name})"
    # The evaluation played the learned policy (each domain names its count of episodes).
    played = [evaluations["janus"].get(k) for k in ("episodes", "runs", "games", "trials")]
    assert any(isinstance(n, int) and n > 0 for n in played), evaluations["janus"]
