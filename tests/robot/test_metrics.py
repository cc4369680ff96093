"""Proximity penalty bands and the normalised path error."""

from __future__ import annotations

import numpy as np
import pytest

from pyrelrl.robot.metrics import path_error, proximity_penalty, resample


@pytest.mark.parametrize(
    "d,p", [(0.0, -100), (0.29, -100), (0.3, -3), (0.99, -3), (1.0, -1), (1.99, -1), (2.0, 0)]
)
def test_penalty_bands(d: float, p: float) -> None:
    assert proximity_penalty(d) == p


def test_resample_by_arc_length() -> None:
    pts = resample([(0, 0), (1, 0), (1, 1)], 5)
    assert np.allclose(pts, [(0, 0), (0.5, 0), (1, 0), (1, 0.5), (1, 1)])


def test_path_error() -> None:
    ref = [(0.0, 0.0), (10.0, 0.0)]
    assert path_error(ref, ref) == 0.0
    # a parallel path 1 m off: squared distance 1 everywhere, over L^2 = 100
    assert path_error([(0.0, 1.0), (10.0, 1.0)], ref) == pytest.approx(0.01)
    # vertex density does not matter, only the shape
    assert path_error([(0, 0), (3, 0), (7, 0), (10, 0)], ref) == pytest.approx(0.0)
