"""Place classifier fitted on map1's labelled regions."""

from __future__ import annotations

import numpy as np

from pyrelrl.robot.maps import RobotMap
from pyrelrl.robot.places import PlaceClassifier, evaluate, place_features, sample_poses


def test_samples_lie_in_their_region(map1: RobotMap) -> None:
    poses = sample_poses(map1, "in_door", 50, np.random.default_rng(0))
    assert len(poses) == 50
    assert all(map1.place_at(x, y) == "in_door" for x, y, _ in poses)


def test_classifier_on_training_map(map1: RobotMap) -> None:
    clf = PlaceClassifier.fit_map(map1, n_per_class=200, seed=0)
    acc = evaluate(clf, map1, n_per_class=100, seed=7)  # fresh poses, same map
    assert acc["overall"] > 0.75
    assert acc["in_door"] > 0.6 and acc["in_intersection"] > 0.6


def test_features_are_finite() -> None:
    f = place_features(np.full(181, 8.0), np.full(4, 6.0))
    assert np.all(np.isfinite(f)) and f.ndim == 1
