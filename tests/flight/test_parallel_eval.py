"""``flight eval --workers N``: trials in worker processes give the serial run's numbers."""

from __future__ import annotations

import json

from pyrelrl import registry
from pyrelrl.flight import cli
from pyrelrl.flight.evaluation import evaluate, mission_data, open_policy
from pyrelrl.flight.mission import parse_mission

SHORT = {
    "name": "short",
    "window_ft": 100,
    "start": {"altitude_ft": 5000, "speed_kt": 180, "heading_deg": 0},
    "waypoint": [
        {"north_ft": 4000, "east_ft": 300, "altitude_ft": 5050},
        {"north_ft": 7000, "east_ft": -900, "altitude_ft": 4950},
    ],
}


def test_mission_data_round_trips() -> None:
    m = parse_mission(SHORT, "short.toml")
    assert parse_mission(mission_data(m), "short.toml") == m


def test_workers_give_the_serial_numbers(tmp_path) -> None:
    folder = registry.get("flight").folder() / "policies" / "exp1_compact"
    mission = parse_mission(SHORT, "short.toml")
    policy, config = open_policy(folder)
    with policy:
        serial = evaluate(policy, config, mission, turbulence=10, trials=5, seed=3)
    out = tmp_path / "par.json"
    argv = ["eval", "--policy", str(folder), "--turbulence", "10", "--trials", "5"]
    mission_file = tmp_path / "short.toml"
    mission_file.write_text(
        'name = "short"\nwindow_ft = 100\n[start]\naltitude_ft = 5000\nspeed_kt = 180\n'
        "heading_deg = 0\n[[waypoint]]\nnorth_ft = 4000\neast_ft = 300\naltitude_ft = 5050\n"
        "[[waypoint]]\nnorth_ft = 7000\neast_ft = -900\naltitude_ft = 4950\n"
    )
    argv += ["--seed", "3", "--workers", "2", "--quiet", "--mission", str(mission_file)]
    argv += ["--json", str(out)]
    assert cli.main(argv) == 0
    parallel = json.loads(out.read_text())
    for r in (serial, parallel):
        r.pop("seconds")
        r.pop("mission_file")
    assert parallel == serial
    assert serial["trials"] == 5 and serial["steps"] > 0
