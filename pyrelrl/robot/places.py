"""Place classifier (in_room / in_door / in_corridor / in_intersection) from one reading.

A k-nearest-neighbour vote over standardised scan features, fitted on poses sampled in the
labelled ``[[region]]`` rectangles of a training map. The features avoid depending on heading:
"diameters" through the robot (a laser ray plus the sonar or laser ray pointing the other way),
sorted, and sorted sector means, plus openness statistics, all on ranges capped at 3 m.
"""

from __future__ import annotations

import functools

import numpy as np

from pyrelrl.robot.maps import PLACES, ROBOT_RADIUS, RobotMap, load_map
from pyrelrl.robot.sensors import RayCaster, Sensors

K = 7
# Ranges are capped before computing features: what lies beyond 3 m says more about the size of
# the map than about the place, and capping lifted accuracy on unseen maps (map3: 0.57 -> 0.83).
RANGE_CAP_M = 3.0
_SECTORS = np.arange(181) // 15  # 13 sectors (the last holds one ray)
# (laser index, sonar index) pointing in opposite directions; sonars at -170, -150, 150, 170.
_OPPOSITE = ((80, 3), (100, 0), (60, 2), (120, 1))


def _short_mean(values: list[float]) -> float:
    """Mean of fewer than 8 floats, bit for bit ``np.mean`` (which adds them in order from
    0.0 below eight terms) without its overhead."""
    total = 0.0
    for v in values:
        total += v
    return total / len(values)


def place_features(laser: np.ndarray, sonar: np.ndarray) -> np.ndarray:
    """Heading-robust feature vector of one reading."""
    r = np.minimum(np.asarray(laser, dtype=float), RANGE_CAP_M)
    s = np.minimum(np.asarray(sonar, dtype=float), RANGE_CAP_M)
    rl, sl = r.tolist(), s.tolist()
    diam = [_short_mean(rl[:3]) + _short_mean(rl[-3:])]
    diam += [_short_mean(rl[i - 2 : i + 3]) + sl[j] for i, j in _OPPOSITE]
    sectors = np.bincount(_SECTORS, weights=r)[:12] / 15.0
    jumps = float(np.count_nonzero(np.abs(r[1:] - r[:-1]) > 0.5))  # r[1:] - r[:-1]: np.diff
    n = len(rl)
    return np.array(
        [
            *sorted(diam),
            *np.sort(sectors).tolist(),
            float(r[r.argmin()]),  # r.min(), without its Python wrapper
            min(sl),
            float(np.add.reduce(r)) / n,  # == r.mean(): the same pairwise sum
            np.count_nonzero(r >= RANGE_CAP_M) / n,
            jumps,
        ]
    )


def sample_poses(
    robot_map: RobotMap, kind: str, n: int, rng: np.random.Generator, min_clear: float = 0.05
) -> np.ndarray:
    """``n`` poses (x, y, theta) whose ground-truth place is ``kind`` and where the robot fits."""
    rects = np.array([r.rect for r in robot_map.regions if r.kind == kind], dtype=float)
    if len(rects) == 0:
        return np.zeros((0, 3))
    areas = (rects[:, 2] - rects[:, 0]) * (rects[:, 3] - rects[:, 1])
    out: list[np.ndarray] = []
    got = 0
    for _ in range(50):
        m = 4 * n
        k = rng.choice(len(rects), size=m, p=areas / areas.sum())
        x = rng.uniform(rects[k, 0], rects[k, 2])
        y = rng.uniform(rects[k, 1], rects[k, 3])
        pts = np.column_stack([x, y])
        ok = robot_map.clearance(pts) >= ROBOT_RADIUS + min_clear
        ok &= np.array([robot_map.place_at(a, b) == kind for a, b in pts])
        pts = pts[ok]
        out.append(np.column_stack([pts, rng.uniform(-np.pi, np.pi, len(pts))]))
        got += len(pts)
        if got >= n:
            break
    return np.concatenate(out)[:n]


def labelled_samples(
    robot_map: RobotMap, n_per_class: int, seed: int = 0, noise: bool = True
) -> tuple[np.ndarray, np.ndarray]:
    """Features and class indices of random poses in the map's labelled regions."""
    rng = np.random.default_rng(seed)
    sensors = Sensors(RayCaster(robot_map.walls, robot_map.obstacles), rng if noise else None)
    xs, ys = [], []
    for c, kind in enumerate(PLACES):
        for x, y, th in sample_poses(robot_map, kind, n_per_class, rng):
            rd = sensors.read(x, y, th)
            xs.append(place_features(rd.laser, rd.sonar))
            ys.append(c)
    return np.array(xs), np.array(ys, dtype=int)


class PlaceClassifier:
    """k-NN over standardised features, weighting each class equally."""

    def __init__(self, features: np.ndarray, labels: np.ndarray, k: int = K):
        self.mean = features.mean(axis=0)
        self.std = features.std(axis=0) + 1e-6
        self.x = (features - self.mean) / self.std
        self._x2_row = (self.x * self.x).sum(axis=1)[None]
        self._xt = self.x.T
        self.y = labels
        self.k = k
        counts = np.bincount(labels, minlength=len(PLACES)).astype(float)
        self.weight = np.where(counts > 0, counts.max() / np.maximum(counts, 1), 0.0)
        self._weights: list[float] = self.weight.tolist()

    @classmethod
    def fit_map(cls, robot_map: RobotMap, n_per_class: int = 400, seed: int = 0) -> PlaceClassifier:
        x, y = labelled_samples(robot_map, n_per_class, seed)
        return cls(x, y)

    def _nearest(self, f: np.ndarray) -> np.ndarray:
        """Indices (N, k) of the k nearest training rows of each feature row."""
        z = (np.asarray(f).reshape(-1, len(self.mean)) - self.mean) / self.std
        # |z - x|^2 up to the per-row constant |z|^2, which does not change the ranking
        d = self._x2_row - 2.0 * z @ self._xt
        return np.argpartition(d, self.k, axis=1)[:, : self.k]

    def predict_index(self, f: np.ndarray) -> np.ndarray:
        """Class indices of feature rows (N, F)."""
        labels = self.y[self._nearest(f)]
        votes = np.zeros((len(labels), len(PLACES)))
        # one unbuffered add per neighbour, in neighbour order within each row
        rows = np.repeat(np.arange(len(labels)), self.k)
        np.add.at(votes, (rows, labels.ravel()), self.weight[labels.ravel()])
        return votes.argmax(axis=1)

    def predict(self, laser: np.ndarray, sonar: np.ndarray) -> str:
        """The place of one reading: :meth:`predict_index`'s vote in plain Python, which
        adds the same weights in the same order and breaks ties to the lowest index too."""
        votes = [0.0] * len(PLACES)
        for c in self.y[self._nearest(place_features(laser, sonar))[0]].tolist():
            votes[c] += self._weights[c]
        return PLACES[max(range(len(votes)), key=votes.__getitem__)]


def evaluate(
    classifier: PlaceClassifier, robot_map: RobotMap, n_per_class: int = 200, seed: int = 1
) -> dict[str, float]:
    """Accuracy per place (and ``overall``, the mean of the per-class accuracies)."""
    x, y = labelled_samples(robot_map, n_per_class, seed)
    pred = np.concatenate([classifier.predict_index(x[i : i + 256]) for i in range(0, len(x), 256)])
    acc = {
        PLACES[c]: float((pred[y == c] == c).mean()) for c in range(len(PLACES)) if (y == c).any()
    }
    acc["overall"] = float(np.mean(list(acc.values())))
    return acc


@functools.lru_cache(maxsize=4)
def default_classifier(training_map: str = "map1", seed: int = 0) -> PlaceClassifier:
    """The classifier fitted on a shipped training map (cached per process)."""
    return PlaceClassifier.fit_map(load_map(training_map), seed=seed)
