"""Laser and sonar models: vectorised ray casting against capsule walls and circles.

The laser sits at the robot's centre and covers -90..+90 degrees (0 = ahead, positive = left)
with 181 rays of 8 m; four rear sonars at -170, -150, 150, 170 degrees reach 6 m. A sonar is a
15-degree cone of 5 rays reporting its nearest echo, like a real ultrasound sensor. Readings
that hit nothing equal the maximum range and carry no noise.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pyrelrl.robot.geometry import WALL_HALF_THICKNESS, point_segment_distance

LASER_RAYS = 181
LASER_RANGE = 8.0
LASER_ANGLES_DEG = np.linspace(-90.0, 90.0, LASER_RAYS)
SONAR_ANGLES_DEG = np.array([-170.0, -150.0, 150.0, 170.0])
SONAR_RANGE = 6.0
SONAR_CONE_DEG = 15.0
SONAR_CONE_RAYS = 5
LASER_NOISE_M = 0.01
SONAR_NOISE_M = 0.03


class RayCaster:
    """Casts many rays at once against static walls (capsules), obstacles and moving circles."""

    def __init__(
        self,
        walls: np.ndarray,
        obstacles: np.ndarray,
        half_thickness: float = WALL_HALF_THICKNESS,
    ):
        w = np.asarray(walls, dtype=float).reshape(-1, 4)
        a, b = w[:, :2], w[:, 2:]
        d = b - a
        length = np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-12)
        n = np.stack([-d[:, 1], d[:, 0]], axis=1) / length[:, None] * half_thickness
        # A capsule's outline is two offset sides plus two end caps.
        self.seg_a = np.concatenate([a + n, a - n])
        self.seg_e = np.concatenate([d, d])
        self.seg_n = np.concatenate([n, -n])
        caps = np.concatenate([a, b])
        # Coinciding ends (corners) need one cap; an end inside another wall's body (a
        # T-junction) needs none: such caps can never be hit first.
        caps = np.unique(np.round(caps, 9), axis=0)
        if len(w):
            on_line = point_segment_distance(caps, w) < 1e-6
            at_end = (
                np.hypot(caps[:, None, 0] - a[None, :, 0], caps[:, None, 1] - a[None, :, 1]) < 1e-6
            ) | (
                np.hypot(caps[:, None, 0] - b[None, :, 0], caps[:, None, 1] - b[None, :, 1]) < 1e-6
            )
            caps = caps[~(on_line & ~at_end).any(axis=1)]
        self.circles = np.concatenate(
            [
                np.column_stack([caps, np.full(len(caps), half_thickness)]),
                np.asarray(obstacles, dtype=float).reshape(-1, 3),
            ]
        )
        mid = self.seg_a + 0.5 * self.seg_e
        self._seg_mid = mid
        self._seg_half = 0.5 * np.hypot(self.seg_e[:, 0], self.seg_e[:, 1])

    def cast(
        self,
        origin: tuple[float, float],
        angles: np.ndarray,
        max_range: float | np.ndarray,
        extra_circles: np.ndarray | None = None,
    ) -> np.ndarray:
        """Range along each world-frame angle (radians) from ``origin``, capped at max_range."""
        ox, oy = float(origin[0]), float(origin[1])
        dx, dy = np.cos(angles), np.sin(angles)
        best = np.broadcast_to(np.asarray(max_range, dtype=float), angles.shape).copy()
        reach = float(np.max(max_range))
        # Skip geometry that no ray can reach: cheap and keeps large maps fast.
        near = np.hypot(self._seg_mid[:, 0] - ox, self._seg_mid[:, 1] - oy) < reach + self._seg_half
        # Only the side of a capsule that faces the origin can be hit first.
        near &= (ox - self.seg_a[:, 0]) * self.seg_n[:, 0] + (oy - self.seg_a[:, 1]) * self.seg_n[
            :, 1
        ] > 0.0
        if near.any():
            ax = self.seg_a[near, 0] - ox
            ay = self.seg_a[near, 1] - oy
            ex, ey = self.seg_e[near, 0], self.seg_e[near, 1]
            denom = dx[:, None] * ey[None] - dy[:, None] * ex[None]
            with np.errstate(divide="ignore", invalid="ignore"):
                t = (ax[None] * ey[None] - ay[None] * ex[None]) / denom
                u = (ax[None] * dy[:, None] - ay[None] * dx[:, None]) / denom
            ok = (np.abs(denom) > 1e-12) & (t >= 0.0) & (u >= 0.0) & (u <= 1.0)
            t = np.where(ok, t, np.inf)
            best = np.minimum(best, t.min(axis=1))
        circles = self.circles
        if extra_circles is not None and len(extra_circles):
            circles = np.concatenate([circles, np.asarray(extra_circles, float).reshape(-1, 3)])
        if len(circles):
            cx = circles[:, 0] - ox
            cy = circles[:, 1] - oy
            r = circles[:, 2]
            keep = np.hypot(cx, cy) < reach + r
            if keep.any():
                cx, cy, r = cx[keep], cy[keep], r[keep]
                b = dx[:, None] * cx[None] + dy[:, None] * cy[None]
                c = (cx * cx + cy * cy - r * r)[None]
                disc = b * b - c
                with np.errstate(invalid="ignore"):
                    t = b - np.sqrt(disc)
                t = np.where(c < 0.0, 0.0, t)  # origin inside a circle
                t = np.where((disc >= 0.0) & (t >= 0.0), t, np.inf)
                best = np.minimum(best, t.min(axis=1))
        return best


@dataclass
class SensorReading:
    """One sensor sweep: laser (181,) and sonar (4,) ranges in metres."""

    laser: np.ndarray
    sonar: np.ndarray


class Sensors:
    """Laser plus sonars with seeded Gaussian noise; one cast per reading."""

    def __init__(
        self,
        caster: RayCaster,
        rng: np.random.Generator | None = None,
        laser_noise: float = LASER_NOISE_M,
        sonar_noise: float = SONAR_NOISE_M,
    ):
        self.caster = caster
        self.rng = rng
        self.laser_noise = laser_noise
        self.sonar_noise = sonar_noise
        cone = np.linspace(-SONAR_CONE_DEG / 2, SONAR_CONE_DEG / 2, SONAR_CONE_RAYS)
        sonar_rel = (SONAR_ANGLES_DEG[:, None] + cone[None]).ravel()
        self._rel = np.radians(np.concatenate([LASER_ANGLES_DEG, sonar_rel]))
        self._max = np.concatenate(
            [np.full(LASER_RAYS, LASER_RANGE), np.full(len(sonar_rel), SONAR_RANGE)]
        )

    def read(
        self, x: float, y: float, theta: float, extra_circles: np.ndarray | None = None
    ) -> SensorReading:
        """Readings from pose (x, y, theta radians)."""
        r = self.caster.cast((x, y), self._rel + theta, self._max, extra_circles)
        laser = r[:LASER_RAYS]
        sonar = r[LASER_RAYS:].reshape(len(SONAR_ANGLES_DEG), SONAR_CONE_RAYS).min(axis=1)
        if self.rng is not None:
            laser = _noisy(laser, LASER_RANGE, self.laser_noise, self.rng)
            sonar = _noisy(sonar, SONAR_RANGE, self.sonar_noise, self.rng)
        return SensorReading(laser.copy(), sonar.copy())


def _noisy(r: np.ndarray, max_range: float, sigma: float, rng: np.random.Generator) -> np.ndarray:
    if sigma <= 0:
        return r
    hit = r < max_range
    out = r + rng.normal(0.0, sigma, r.shape) * hit
    return np.clip(out, 0.0, max_range)
