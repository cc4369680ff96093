"""The flight rules in Prolog: relations, band edges, stick bands, BC and all r-actions."""

from __future__ import annotations

import re

import pytest

from pyrelrl.engine import Term, Var, t
from pyrelrl.flight import terms
from pyrelrl.flight.demonstrations import trace_frames
from pyrelrl.flight.navigation import FEATURE_NAMES
from pyrelrl.flight.traces import Frame, Trace, TraceHeader
from pyrelrl.learn import Domain, clone


@pytest.fixture
def domain(prolog) -> Domain:
    return Domain(terms.rules_path(), prolog=prolog)


def state(dist=5000.0, elev=0.0, orient=0.0, roll=0.0, trend=0.0, bank_err=0.0, etrend=0.0):
    return Term("flight", dist, elev, orient, roll, trend, bank_err, etrend)


def feature(domain: Domain, kind: str, name: str, s: Term):
    for atom in domain.rstate(kind, s):
        if atom.name == name:
            return atom.args[0]
    raise AssertionError(f"{name} not in the r-state of {kind}")


def test_chapter_rstates_on_hand_made_values(domain: Domain) -> None:
    s = state(dist=500, elev=10, orient=-40, roll=3, trend=1.5, bank_err=-7)
    assert domain.rstate("el", s) == (t("distance_goal", "near"), t("elevation_goal", "up"))
    assert domain.rstate("al", s) == (
        t("distance_goal", "near"),
        t("orientation_goal", "far_left"),
        t("plane_rol", "horizontal"),
        t("plane_rol_trend", "inc"),
    )
    assert domain.rstate("al_x", s) == (
        t("bank_error", "left"),
        t("distance_goal", "near"),
        t("orientation_goal", "far_left"),
        t("plane_rol_trend", "inc"),
    )
    assert domain.rstate("el_x", state(dist=50, elev=-3, roll=-25, etrend=-0.5)) == (
        t("distance_goal", "close"),
        t("elevation_error", "down"),
        t("elevation_trend", "dec"),
        t("plane_bank", "banked"),
    )
    assert domain.features("al") == [
        "distance_goal",
        "orientation_goal",
        "plane_rol",
        "plane_rol_trend",
    ]
    assert domain.features("el") == ["distance_goal", "elevation_goal"]


@pytest.mark.parametrize(
    ("value", "expected"),
    [(99.9, "close"), (100.0, "near"), (1000.0, "near"), (1000.5, "far"), (0.0, "close")],
)
def test_distance_band_edges(domain: Domain, value: float, expected: str) -> None:
    assert feature(domain, "el", "distance_goal", state(dist=value)) == expected


FIVE = [
    (35.0, 4),
    (30.0, 3),
    (5.5, 3),
    (5.0, 2),
    (0.0, 2),
    (-5.0, 2),
    (-5.5, 1),
    (-30.0, 1),
    (-30.5, 0),
]


@pytest.mark.parametrize(("value", "index"), FIVE)
def test_five_band_edges(domain: Domain, value: float, index: int) -> None:
    elev = ["far_down", "down", "in_front", "up", "far_up"][index]
    orient = ["far_left", "left", "in_front", "right", "far_right"][index]
    roll = ["far_left", "left", "horizontal", "right", "far_right"][index]
    assert feature(domain, "el", "elevation_goal", state(elev=value)) == elev
    assert feature(domain, "al", "orientation_goal", state(orient=value)) == orient
    assert feature(domain, "al", "plane_rol", state(roll=value)) == roll


@pytest.mark.parametrize(
    ("value", "expected"),
    [
        (16.0, "far_right"),
        (15.0, "right"),
        (3.5, "right"),
        (3.0, "level"),
        (-3.0, "level"),
        (-3.5, "left"),
        (-15.0, "left"),
        (-15.5, "far_left"),
    ],
)
def test_bank_error_band_edges(domain: Domain, value: float, expected: str) -> None:
    assert feature(domain, "al_x", "bank_error", state(bank_err=value)) == expected


@pytest.mark.parametrize(
    ("value", "expected"),
    [
        (5.5, "far_up"),
        (5.0, "up"),
        (1.5, "up"),
        (1.0, "in_front"),
        (-1.0, "in_front"),
        (-1.5, "down"),
        (-5.0, "down"),
        (-5.5, "far_down"),
    ],
)
def test_elevation_error_band_edges(domain: Domain, value: float, expected: str) -> None:
    assert feature(domain, "el_x", "elevation_error", state(elev=value)) == expected
    bank = "banked" if abs(value) > 5 else "level"
    assert feature(domain, "el_x", "plane_bank", state(roll=value * 4.0)) == (
        "banked" if abs(value * 4.0) > 20 else "level"
    ) and bank in ("banked", "level")


@pytest.mark.parametrize(
    ("value", "expected"), [(1.5, "inc"), (1.0, "std"), (0.0, "std"), (-1.0, "std"), (-1.5, "dec")]
)
def test_roll_trend_band_edges(domain: Domain, value: float, expected: str) -> None:
    assert feature(domain, "al", "plane_rol_trend", state(trend=value)) == expected


def test_stick_bands_agree_with_python(domain: Domain) -> None:
    xs = [round(-0.3 + 0.0125 * i, 4) for i in range(49)]
    ys = [round(-0.2 + 0.0125 * i, 4) for i in range(65)]
    res = domain.prolog.query_once(
        t(
            ",",
            t("maplist", "stick_x_band", xs, Var("LX")),
            t("maplist", "stick_y_band", ys, Var("LY")),
        ),
        module=domain.module,
    )
    assert list(res["LX"]) == [terms.stick_x_label(x) for x in xs]
    assert list(res["LY"]) == [terms.stick_y_label(y) for y in ys]
    # The chapter's examples of each band.
    assert [terms.stick_x_label(x) for x in (-0.2, -0.05, 0.0, 0.05, 0.2)] == list(terms.X_LABELS)
    assert [terms.stick_y_label(y) for y in (0.45, 0.35, 0.25, 0.15, 0.05)] == list(terms.Y_LABELS)
    rows = domain.prolog.query_all(t("stick_x_value", Var("L"), Var("V")), module=domain.module)
    assert {r["L"]: r["V"] for r in rows} == terms.X_VALUES
    rows = domain.prolog.query_all(t("stick_y_value", Var("L"), Var("V")), module=domain.module)
    assert {r["L"]: r["V"] for r in rows} == terms.Y_VALUES
    # Executing a label gives a stick inside its own band.
    assert all(terms.stick_x_label(v) == k for k, v in terms.X_VALUES.items())
    assert all(terms.stick_y_label(v) == k for k, v in terms.Y_VALUES.items())


def test_all_r_actions_count_is_1200(domain: Domain) -> None:
    assert domain.all_r_actions("al") == 1125
    assert domain.all_r_actions("el") == 75
    assert len(domain.r_action_ids("al")) + len(domain.r_action_ids("el")) == 1200
    app = domain.applicable("al", state(dist=500, orient=10, roll=-10, trend=0.0))
    assert sorted(a[0].args[0] for a in app.values()) == sorted(terms.X_LABELS)


def _frame(step: int, stick: tuple[float, float], **f: float) -> Frame:
    features = dict.fromkeys(FEATURE_NAMES, 0.0)
    features.update({"distance_ft": 5000.0, **f})
    return Frame(step, {}, features, stick[0], stick[1])


def test_bc_from_a_short_trace(domain: Domain) -> None:
    frames = [
        _frame(0, (0.12, 0.25), orientation_deg=40.0),  # farright / nil
        _frame(1, (0.12, 0.26), orientation_deg=41.0),  # same r-states: covered
        _frame(2, (-0.05, 0.15), orientation_deg=-10.0, elevation_deg=8.0),  # left / up
        _frame(3, (0.0, 0.45), distance_ft=50.0, roll_deg=-40.0, elevation_deg=-40.0),
    ]
    trace = Trace(TraceHeader("m", 100.0, "t6texan2", 0, "pid", 0, 10), frames, 4)
    report = clone(domain, trace_frames(trace, ("al", "el"), "short.jsonl"))
    assert report.induced == {"al": 3, "el": 3}
    assert report.covered == {"al": 1, "el": 1}
    app = domain.applicable("al", state(orient=40.0))
    assert [a for acts in app.values() for a in acts] == [t("move_stick", "farright")]
    app = domain.applicable("el", state(dist=50.0, elev=-40.0))
    assert [a for acts in app.values() for a in acts] == [t("move_stick", "fardown")]
    app = domain.applicable("el", state(elev=8.0))
    assert [a for acts in app.values() for a in acts] == [t("move_stick", "up")]
    assert domain.applicable("al", state(orient=10.0)) == {}


def test_all_r_actions_file_reloads_as_the_same_clauses(prolog, tmp_path) -> None:
    """The learned file of an all-r-actions run (experiments 4 and 5) is what was asserted:
    each of the 1,200 clauses names one state variable in its head and every precondition
    (a large result once came back with variables renamed by a garbage collection)."""
    learned = tmp_path / "learned.pl"
    with Domain(terms.rules_path(), prolog=prolog, learned=learned) as d:
        d.all_r_actions("al")
        d.all_r_actions("el")
    clauses = [line for line in learned.read_text().splitlines() if line.startswith("flight:(")]
    assert len(clauses) == 1200
    for text in clauses:
        head, body = text.split(":-")
        state = head.split(", ")[2]
        assert re.findall(r"\((\w+), \w+\)", body) == [state] * body.count("("), text
