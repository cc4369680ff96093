"""``pyrelrl flight compare``: Figures 4 and 5 from finished runs."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from pyrelrl.errors import ConfigError
from pyrelrl.flight.compare import compare, load_run
from pyrelrl.flight.curves import learning_curves


def _run(folder: Path, name: str, passed: list[bool], seed: int = 0) -> Path:
    history = [
        {"w100": 1.0 if p else 0.5, "w200": 1.0, "all_lat100": p, "all_vert100": False, "steps": 10}
        for p in passed
    ]
    folder.mkdir()
    (folder / "curves.json").write_text(json.dumps(learning_curves(history, 2)))
    meta = {"name": name, "seed": seed, "r_actions": {"al_c": 3, "el_c": 4}, "training": {}}
    (folder / "policy.json").write_text(json.dumps(meta))
    return folder


def test_compare_writes_shares_per_block(tmp_path: Path) -> None:
    a = _run(tmp_path / "a", "exp1", [True, False, True, True])
    b = _run(tmp_path / "b", "exp4", [False, False, False])
    result = compare([a, b], tmp_path / "out" / "fig")
    first, second = result["runs"]
    assert [x["aileron"] for x in first["blocks"]] == [50.0, 100.0]
    assert [x["within_100ft"] for x in first["blocks"]] == [75.0, 100.0]
    # The last block of b holds one flight: shares stay comparable across block sizes.
    assert [x["last"] for x in second["blocks"]] == [2, 3]
    assert [x["elevation"] for x in second["blocks"]] == [0.0, 0.0]
    md = (tmp_path / "out" / "fig.md").read_text()
    assert "| exp1 | 0 | 4 | 3 al_c + 4 el_c |" in md
    assert (
        json.loads((tmp_path / "out" / "fig.json").read_text())["runs"][1]["experiment"] == "exp4"
    )
    if result["png"]:
        assert (tmp_path / "out" / "fig.png").stat().st_size > 0


def test_seeds_of_one_experiment_are_one_curve_with_a_band(tmp_path: Path) -> None:
    a = _run(tmp_path / "a", "exp1", [True, False, True, True], seed=0)
    b = _run(tmp_path / "b", "exp1", [False, False, True, False, True, True], seed=1)
    c = _run(tmp_path / "c", "exp4", [False, False], seed=0)
    result = compare([a, b, c], tmp_path / "fig")
    one, four = result["groups"]
    assert one["experiment"] == "exp1" and one["seeds"] == [0, 1] and four["seeds"] == [0]
    # Blocks end at flights 2 and 4 in both seeds (b's third block is b's alone).
    assert [x["last"] for x in one["blocks"]] == [2, 4]
    assert one["blocks"][0]["aileron"] == {"mean": 25.0, "min": 0.0, "max": 50.0}
    assert one["blocks"][1]["aileron"] == {"mean": 75.0, "min": 50.0, "max": 100.0}


def test_unfinished_or_corrupt_run_is_named(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="curves.json: missing"):
        load_run(tmp_path)
    run = _run(tmp_path / "r", "x", [True])
    (run / "policy.json").write_text('{"name":\n  oops}')
    with pytest.raises(ConfigError, match=r"policy\.json:2: not valid JSON"):
        load_run(run)


def test_results_folder_with_config_instead_of_policy(tmp_path: Path) -> None:
    run = _run(tmp_path / "r", "ignored", [True, True], seed=0)
    (run / "policy.json").unlink()
    (run / "config.toml").write_text('domain = "flight"\nname = "exp1_x"\nseed = 3\n')
    row = load_run(run)
    assert (row["experiment"], row["seed"], row["r_actions"]) == ("exp1_x", 3, {})
    assert [b["aileron"] for b in row["blocks"]] == [100.0]


def test_figure_panels_keep_their_titles(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    pytest.importorskip("matplotlib")
    import pyrelrl.flight.compare as cmp

    seen: dict[str, object] = {}

    def keep(fig, path, **kw):  # type: ignore[no-untyped-def]
        seen["titles"] = [ax.get_title() for ax in fig.axes]
        seen["suptitle"] = fig._suptitle.get_text() if fig._suptitle else ""

    monkeypatch.setattr(cmp, "atomic_savefig", keep)
    runs = [
        load_run(_run(tmp_path / "a", "exp1", [True, False])),
        load_run(_run(tmp_path / "b", "exp4", [False])),
    ]
    assert cmp.plot_comparison(runs, tmp_path / "f.png", title="study")
    assert [t.split(":")[0] for t in seen["titles"]] == ["Figure 4", "Figure 5"]  # type: ignore[union-attr]
    assert seen["suptitle"] == "study"
