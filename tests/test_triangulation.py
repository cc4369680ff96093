"""The chapter's continuous actions: triangulated distances, the Gaussian kernel, corrections
added to the discrete command, and the JSON round trip."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pyrelrl.learn import TriangulatedRegisters

NAN = float("nan")
RS = ("r",)


def anchors(*rows: tuple[float, float] | None) -> np.ndarray:
    return np.array([(NAN, NAN) if r is None else r for r in rows], dtype=float)


def test_the_register_robot_is_placed_by_the_landmarks_both_saw() -> None:
    db = TriangulatedRegisters(3)
    # The register's robot saw the goal 2 m ahead and a door 1 m to its left; no corner.
    db.add(RS, anchors((2.0, 0.0), (0.0, 1.0), None), (0.1, 0.0))
    # This robot sees both 0.5 m further ahead (it stands 0.5 m behind): d = 0.5.
    assert db.distances(RS, anchors((2.5, 0.0), (0.5, 1.0), (3.0, 3.0))) == pytest.approx([0.5])
    # Inconsistent landmarks: the mean of the two offsets, (0.5, 0) and (-0.5, 1) -> (0, 0.5).
    assert db.distances(RS, anchors((2.5, 0.0), (-0.5, 2.0), None)) == pytest.approx([0.5])
    # Only the corner seen: nothing in common with the register.
    assert db.distances(RS, anchors(None, None, (1.0, 1.0))) == [math.inf]
    assert db.correction(RS, anchors(None, None, (1.0, 1.0))) is None
    assert db.correction(("other",), anchors((2.0, 0.0), None, None)) is None
    assert db.distances(("other",), anchors((2.0, 0.0), None, None)).size == 0


def test_corrections_are_a_gaussian_weighted_mean() -> None:
    db = TriangulatedRegisters(1, bandwidth=1.0)
    db.add(RS, anchors((1.0, 0.0)), (0.2, 0.0))  # at the agent's place
    db.add(RS, anchors((0.0, 0.0)), (0.0, 0.4), 2.0)  # 1 m away, prior weight 2
    w1, w2 = 1.0, 2.0 * math.exp(-1.0)
    got = db.correction(RS, anchors((1.0, 0.0)))
    assert got == pytest.approx([0.2 * w1 / (w1 + w2), 0.4 * w2 / (w1 + w2)])
    # A narrower kernel trusts the register at the agent's place more.
    db.bandwidth = 0.25
    narrow = db.correction(RS, anchors((1.0, 0.0)))
    assert narrow is not None and narrow[0] > got[0] and narrow[1] < got[1]
    # Far from every register: no weight, the discrete command stays as it is.
    assert db.correction(RS, anchors((40.0, 0.0))) is None
    assert len(db) == 2 and db.count(RS) == 2


def test_json_round_trip_keeps_absent_landmarks() -> None:
    rng = np.random.default_rng(0)
    db = TriangulatedRegisters(3, bandwidth=0.7)
    for _ in range(6):
        a = rng.uniform(-3, 3, size=(3, 2))
        a[rng.integers(3)] = NAN
        db.add(RS, a, rng.uniform(-0.2, 0.2, size=2), float(rng.uniform(0.5, 2)))
    rows = db.to_json()
    assert any(None in r for r in rows[0]["anchors"])
    back = TriangulatedRegisters.from_json(rows, 3, bandwidth=0.7)
    q = anchors((0.5, 0.5), (1.0, -1.0), (0.0, 2.0))
    assert back.correction(RS, q) == pytest.approx(db.correction(RS, q), abs=1e-5)


def test_bad_registers_are_refused() -> None:
    with pytest.raises(ValueError, match="bandwidth"):
        TriangulatedRegisters(2, bandwidth=0.0)
    db = TriangulatedRegisters(2)
    with pytest.raises(ValueError, match="shape"):
        db.add(RS, anchors((1.0, 0.0)), (0.0, 0.0))
    with pytest.raises(ValueError, match="non-finite"):
        db.add(RS, anchors((1.0, 0.0), None), (NAN, 0.0))
    with pytest.raises(ValueError, match="weight"):
        db.add(RS, anchors((1.0, 0.0), None), (0.0, 0.0), 0.0)
