"""The ceiling search: table policies over the chapter's r-states, flown through Prolog."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from pyrelrl import registry
from pyrelrl.errors import ConfigError
from pyrelrl.flight import cli
from pyrelrl.flight.ceiling import (
    RESULT_FILE,
    CeilingSettings,
    _initial,
    _sample,
    _update,
    flight_score,
    search,
)
from pyrelrl.flight.evaluation import fly_policy, open_policy
from pyrelrl.flight.mission import load_mission
from pyrelrl.flight.tablepolicy import (
    KEEP,
    RStateSpace,
    TableFlyer,
    labels_of,
    policy_tables,
    rstate_ids,
)

SHORT = Path(__file__).with_name("short_leg.toml")


@pytest.fixture()
def domain():
    d = registry.get("flight").make_domain()
    for kind in ("al", "el"):
        d.all_r_actions(kind)
    yield d
    d.close()


def test_rstate_space_numbers_what_prolog_computes(domain) -> None:
    spaces = {k: RStateSpace.read(domain, k) for k in ("al", "el")}
    assert (len(spaces["al"]), len(spaces["el"])) == (225, 15)
    for kind, space in spaces.items():
        rstates = space.rstates()
        assert [space.index(r) for r in rstates] == list(range(len(space)))
        # every r-state of the product is one that all_r_actions wrote, five labels each
        ids = rstate_ids(domain, kind)
        assert set(ids) == set(rstates)
        assert all(len(by_label) == 5 for by_label in ids.values())
    for state in registry.get("flight").sample_states("al", 20, seed=1):
        r = domain.rstate("al", state)
        assert spaces["al"].rstates()[spaces["al"].index(r)] == r


def test_table_flight_is_deterministic_and_counts_visits(domain) -> None:
    flyer = TableFlyer(domain, load_mission(SHORT), ("al", "el"), turbulence=10)
    rng = np.random.default_rng(0)
    tables = {k: rng.integers(0, 5, len(s)) for k, s in flyer.spaces.items()}
    a, va = flyer.fly(tables, seed=4)
    b, vb = flyer.fly(tables, seed=4)
    assert a == b
    assert int(va["el"].sum()) == a["steps"] == int(vb["al"].sum())
    assert 0.0 <= flight_score(a, 1) <= 1.0


def test_update_moves_only_visited_rstates() -> None:
    probs = {"el": np.full((3, 5), 0.2)}
    elite = [{"el": np.array([1, 4, 0])}, {"el": np.array([1, 2, 0])}]
    visits = [{"el": [5, 1, 0]}, {"el": [2, 0, 0]}]
    _update(probs, elite, visits, step=0.5, floor=0.0)
    p = probs["el"]
    assert p[0].argmax() == 1 and p[0, 1] == pytest.approx(0.6)
    assert p[1, 4] == pytest.approx(0.6)
    assert np.allclose(p[2], 0.2)  # never visited: unchanged


def test_search_writes_a_policy_folder_that_flies_its_table(tmp_path) -> None:
    settings = CeilingSettings(
        mission=str(SHORT), population=4, elite=2, generations=2, flights=1, seed=3
    )
    out = tmp_path / "ceiling"
    result = search(settings, out, progress=False)
    assert result["flights"] == 8 and len(result["history"]) == 2
    saved = json.loads((out / RESULT_FILE).read_text())
    assert saved["settings"]["population"] == 4
    table = {
        k: [labels_of(k).index(row["label"]) for row in saved["table"][k]] for k in ("al", "el")
    }
    # The exported folder, flown by the evaluation's greedy pilot, is the table flown directly.
    policy, config = open_policy(out)
    with policy:
        res, no_action = fly_policy(policy, config, load_mission(out / "mission.toml"), 10, 9)
    assert no_action == 0
    d = registry.get("flight").make_domain()
    try:
        for kind in ("al", "el"):
            d.all_r_actions(kind)
        flyer = TableFlyer(d, load_mission(SHORT), ("al", "el"), turbulence=10)
        info, _ = flyer.fly(table, seed=9)
    finally:
        d.close()
    assert info["steps"] == res.steps
    assert [m for m in info["miss_ft"]] == [
        [abs(g.lateral_ft), abs(g.vertical_ft)] for g in res.goals
    ]


def test_ceiling_command(tmp_path, capsys) -> None:
    out = tmp_path / "c"
    small = "--generations 1 --population 2 --elite 1 --flights 1 --final-flights 1 --quiet"
    assert cli.main(["ceiling", "--mission", str(SHORT), "--out", str(out), *small.split()]) == 0
    assert "2 flights" in capsys.readouterr().out
    assert (out / "policy.json").is_file() and (out / RESULT_FILE).is_file()
    # within a learned policy's r-actions: only its labels, no policy folder
    exp1 = registry.get("flight").folder() / "policies" / "exp1"
    inside = tmp_path / "w"
    argv = ["ceiling", "--mission", str(SHORT), "--out", str(inside), "--within", str(exp1)]
    assert cli.main([*argv, *small.split()]) == 0
    assert not (inside / "policy.json").exists()
    result = json.loads((inside / RESULT_FILE).read_text())
    allowed = policy_tables(exp1, ("al", "el"))[1]
    for kind in ("al", "el"):
        for row, ok in zip(result["table"][kind], allowed[kind], strict=True):
            if ok.any():
                assert ok[labels_of(kind).index(row["label"])]
            else:
                assert row["label"] == "keep"


def test_policy_tables_give_a_learned_policy_s_greedy_choice() -> None:
    folder = registry.get("flight").folder() / "policies" / "exp1"
    tables, masks = policy_tables(folder, ("al", "el"))
    assert (len(tables["al"]), len(tables["el"])) == (225, 15)
    policy, _ = open_policy(folder)
    with policy:
        space = RStateSpace.read(policy.domain, "el")
        for state in registry.get("flight").sample_states("el", 30, seed=2):
            decision = policy.act("el", state, np.random.default_rng(0))
            label = labels_of("el")[tables["el"][space.index(decision.rstate)]]
            assert label == str(decision.action.args[0])
    for kind in ("al", "el"):
        for choice, offered in zip(tables[kind], masks[kind], strict=True):
            assert offered[choice] if choice != KEEP else not offered.any()
    assert KEEP in tables["al"]  # exp1 has no r-action in some aileron r-states


def test_a_start_table_gets_half_the_initial_mass() -> None:
    assert np.allclose(_initial({"el": 1}, {"el": [KEEP]})["el"], 0.2)
    p = _initial({"el": 3}, {"el": [4, 0, 2]})["el"]
    assert np.allclose(p.sum(axis=1), 1.0)
    assert p[0, 4] == pytest.approx(0.6) and p[1, 0] == pytest.approx(0.6)
    assert p[0, 0] == pytest.approx(0.1)
    allowed = {"el": np.array([[1, 1, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 1, 0, 0]], bool)}
    q = _initial({"el": 3}, None, allowed)["el"]
    assert q[0].tolist() == [0.5, 0.5, 0, 0, 0] and q[1].sum() == 0 and q[2, 2] == 1.0
    assert _sample(np.random.default_rng(0), q).tolist()[1:] == [KEEP, 2]


def test_a_helper_pilot_flies_one_axis(domain) -> None:
    mission = load_mission(SHORT)
    tables = {"al": [2] * 225, "el": [0] * 15}  # ailerons nil, elevator fardown everywhere
    alone = TableFlyer(domain, mission, ("al", "el"), turbulence=0)
    dive, _ = alone.fly(tables, seed=1)
    helped = TableFlyer(domain, mission, ("al", "el"), turbulence=0, helper="pid", helped="el")
    held, visits = helped.fly(tables, seed=1)
    # the PID's elevator holds the path that the table's fardown leaves
    assert dive["miss_ft"][0][1] > 200 > 100 > held["miss_ft"][0][1]
    assert visits["el"].sum() == held["steps"]
    with pytest.raises(ConfigError, match="helper pilot"):
        TableFlyer(domain, mission, ("al", "el"), turbulence=0, helper="pid", helped="x")


def test_the_shipped_ceiling_flies_its_training_mission_by_default(tmp_path) -> None:
    """``eval`` (and ``tables``, ``plot``) default to the policy's own training mission."""
    folder = registry.get("flight").folder() / "policies" / "ceiling_chapter"
    out = tmp_path / "e.json"
    argv = ["eval", "--policy", str(folder), "--turbulence", "0", "--trials", "1"]
    assert cli.main([*argv, "--json", str(out), "--quiet"]) == 0
    result = json.loads(out.read_text())
    assert result["mission"] == "eight-goals-left"
    assert result["pct_within_100ft"] == 100.0  # its Table 1 at turbulence 0


def test_the_command_s_defaults_are_the_settings_defaults() -> None:
    """Every ceiling option is named after a CeilingSettings field (cmd_ceiling relies on it)."""
    import argparse
    import dataclasses

    parser = argparse.ArgumentParser()
    cli.register(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["flight", "ceiling", "--out", "x"])
    names = {f.name for f in dataclasses.fields(CeilingSettings)}
    given = {k: v for k, v in vars(args).items() if k in names}
    assert names - set(given) == {"step_size", "floor"}
    assert CeilingSettings(**given) == CeilingSettings()
