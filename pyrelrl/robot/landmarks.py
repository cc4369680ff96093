"""Natural landmarks from one laser scan and the rear sonars.

All landmarks carry ``angle`` (degrees, robot frame, 0 = ahead, positive = left) and
``distance`` (metres from the robot's centre, where the laser sits):

- discontinuity: an abrupt range jump between consecutive rays that is not a wall seen at a
  grazing angle. ``side`` is "right" when the range grows towards the left (an opening starts
  to the left of the near point) and "left" when it shrinks; the landmark is the near point.
- door: a right discontinuity followed by the next left one whose near points are a plausible
  door width apart (``length``); angle and distance average the two (as in the chapter).
- wall: a line fitted by split-and-merge to a run of points; ``length`` in metres,
  ``orientation`` its direction in degrees in (-90, 90]; angle/distance of its closest point.
- corner: two consecutive walls meeting (ends within 0.3 m) at 30-150 degrees; ``orientation``
  is the angle between them, the landmark is the lines' intersection.
- obstacle: a small laser cluster (extent < 0.8 m, e.g. a round obstacle or the leader robot),
  ``side`` = "laser"; or a sonar echo closer than 1.5 m, ``side`` = "sonar".
"""

from __future__ import annotations

import itertools
import math
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from pyrelrl.robot.sensors import LASER_ANGLES_DEG, LASER_RANGE, SONAR_ANGLES_DEG

JUMP_M = 0.4  # minimum range jump of a discontinuity
GRAZING_M = 0.12  # far point this close to the near side's line => same wall, no discontinuity
DOOR_WIDTH_M = (0.6, 1.6)
SPLIT_TOL_M = 0.06
MIN_WALL_POINTS = 5
MIN_WALL_M = 0.15
OBSTACLE_EXTENT_M = 0.8
CORNER_GAP_M = 0.3
SONAR_OBSTACLE_M = 1.5
KINDS = ("discontinuity", "door", "wall", "corner", "obstacle")

_RAD = np.radians(LASER_ANGLES_DEG)
_COS, _SIN = np.cos(_RAD), np.sin(_RAD)


@dataclass(frozen=True, slots=True)
class Landmark:
    """One landmark; unused attributes stay at their defaults."""

    kind: str
    angle: float
    distance: float
    side: str = ""
    length: float = 0.0
    orientation: float = 0.0

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass
class Landmarks:
    """All landmarks of one reading, grouped by kind."""

    discontinuities: list[Landmark] = field(default_factory=list)
    doors: list[Landmark] = field(default_factory=list)
    walls: list[Landmark] = field(default_factory=list)
    corners: list[Landmark] = field(default_factory=list)
    obstacles: list[Landmark] = field(default_factory=list)

    def all(self) -> list[Landmark]:
        return self.discontinuities + self.doors + self.walls + self.corners + self.obstacles

    def to_list(self) -> list[dict[str, Any]]:
        return [lm.to_dict() for lm in self.all()]

    @classmethod
    def from_list(cls, items: list[dict[str, Any]]) -> Landmarks:
        out = cls()
        groups = {
            "discontinuity": out.discontinuities,
            "door": out.doors,
            "wall": out.walls,
            "corner": out.corners,
            "obstacle": out.obstacles,
        }
        for d in items:
            groups[d["kind"]].append(Landmark(**d))
        return out


def _polar(x: float, y: float) -> tuple[float, float]:
    return math.degrees(math.atan2(y, x)), math.hypot(x, y)


def _point_line_dist(px, py, ax, ay, bx, by) -> float:
    dx, dy = bx - ax, by - ay
    n = math.hypot(dx, dy)
    if n < 1e-9:
        return math.hypot(px - ax, py - ay)
    return abs((px - ax) * dy - (py - ay) * dx) / n


def discontinuities(r: np.ndarray, x: np.ndarray, y: np.ndarray) -> list[tuple[int, str]]:
    """(near index, side) of each discontinuity, in scan order (right to left)."""
    dr = np.diff(r)
    out = []
    for i in np.flatnonzero(np.abs(dr) > JUMP_M):
        i = int(i)
        if dr[i] > 0:  # near at i, far at i+1; near side continues to the right (i-1)
            near, far, prev = i, i + 1, i - 1
            side = "right"
        else:
            near, far, prev = i + 1, i, i + 2
            side = "left"
        if 0 <= prev < len(r) and r[far] < LASER_RANGE - 0.05:
            # A wall seen almost edge-on spreads its points far apart without a real gap: the
            # far point then lies on the line through the near point and its neighbour.
            d = _point_line_dist(x[far], y[far], x[prev], y[prev], x[near], y[near])
            if d < GRAZING_M + 0.02 * r[far]:
                continue
        out.append((near, side))
    return out


def _fit_line(px: np.ndarray, py: np.ndarray) -> Landmark | None:
    """Total-least-squares line through points, clipped to their extent."""
    mx, my = px.mean(), py.mean()
    dx, dy = px - mx, py - my
    sxx, syy, sxy = (dx * dx).sum(), (dy * dy).sum(), (dx * dy).sum()
    phi = 0.5 * math.atan2(2 * sxy, sxx - syy)  # direction of largest spread
    ux, uy = math.cos(phi), math.sin(phi)
    t = dx * ux + dy * uy
    t0, t1 = float(t.min()), float(t.max())
    length = t1 - t0
    if length < MIN_WALL_M:
        return None
    # closest point of the segment to the robot (origin)
    tc = min(max(-(mx * ux + my * uy), t0), t1)
    cx, cy = mx + tc * ux, my + tc * uy
    ang, dist = _polar(cx, cy)
    ori = math.degrees(phi)
    if ori <= -90.0:
        ori += 180.0
    elif ori > 90.0:
        ori -= 180.0
    return Landmark("wall", ang, dist, length=length, orientation=ori)


def _split(px: np.ndarray, py: np.ndarray, lo: int, hi: int, out: list[tuple[int, int]]) -> None:
    stack = [(lo, hi)]
    pieces = []
    while stack:
        a, b = stack.pop()
        if b - a < 2:
            pieces.append((a, b))
            continue
        ax, ay, bx, by = px[a], py[a], px[b], py[b]
        dx, dy = bx - ax, by - ay
        n = math.hypot(dx, dy)
        sx, sy = px[a + 1 : b] - ax, py[a + 1 : b] - ay
        if n < 1e-9:
            d = np.hypot(sx, sy)
        else:
            d = np.abs(sx * dy - sy * dx) / n
        k = int(np.argmax(d))
        if d[k] > SPLIT_TOL_M:
            m = a + 1 + k
            stack.append((m, b))
            stack.append((a, m))
        else:
            pieces.append((a, b))
    pieces.sort()
    out.extend(pieces)


def extract(laser: np.ndarray, sonar: np.ndarray | None = None) -> Landmarks:
    """Landmarks of one reading (laser: 181 ranges right to left; sonar: 4 ranges)."""
    r = np.asarray(laser, dtype=float)
    x, y = r * _COS, r * _SIN
    lm = Landmarks()
    disc = discontinuities(r, x, y)
    for i, side in disc:
        lm.discontinuities.append(
            Landmark("discontinuity", float(LASER_ANGLES_DEG[i]), float(r[i]), side)
        )
    # Doors: each right discontinuity with the next left one.
    for k, (i, side) in enumerate(disc):
        if side != "right":
            continue
        nxt = next(((j, s) for j, s in disc[k + 1 :] if s == "left"), None)
        if nxt is None:
            continue
        j = nxt[0]
        width = math.hypot(x[j] - x[i], y[j] - y[i])
        if DOOR_WIDTH_M[0] <= width <= DOOR_WIDTH_M[1] and r[i + 1 : j].min() > max(r[i], r[j]):
            lm.doors.append(
                Landmark(
                    "door",
                    float((LASER_ANGLES_DEG[i] + LASER_ANGLES_DEG[j]) / 2),
                    float((r[i] + r[j]) / 2),
                    length=width,
                )
            )
    # Runs of valid points between discontinuities and out-of-range rays.
    valid = r < LASER_RANGE - 0.05
    edges = np.zeros(len(r) + 1, dtype=bool)  # edges[i]: a run must not join rays i-1 and i
    for i, side in disc:
        edges[i + 1 if side == "right" else i] = True
    runs = []
    start = None
    for i in range(len(r)):
        if valid[i] and start is None:
            start = i
        elif start is not None and (not valid[i] or edges[i]):
            runs.append((start, i - 1))
            start = i if valid[i] else None
    if start is not None:
        runs.append((start, len(r) - 1))
    pieces: list[tuple[int, int]] = []
    for a, b in runs:
        extent = math.hypot(x[b] - x[a], y[b] - y[a])
        if extent < OBSTACLE_EXTENT_M and b - a >= 2:
            ang, dist = _polar(float(x[a : b + 1].mean()), float(y[a : b + 1].mean()))
            lm.obstacles.append(Landmark("obstacle", ang, dist, "laser", length=extent))
            continue
        _split(x, y, a, b, pieces)
    walls: list[tuple[Landmark, int, int, float]] = []
    for a, b in pieces:
        if b - a + 1 < MIN_WALL_POINTS:
            continue
        w = _fit_line(x[a : b + 1], y[a : b + 1])
        if w is not None:
            walls.append((w, a, b, math.radians(w.orientation)))
            lm.walls.append(w)
    for (_, a1, b1, o1), (_, a2, b2, o2) in itertools.pairwise(walls):
        if a2 - b1 > 3 or math.hypot(x[a2] - x[b1], y[a2] - y[b1]) > CORNER_GAP_M:
            continue
        between = abs(math.degrees(o2 - o1)) % 180.0
        if not 30.0 <= between <= 150.0:
            continue
        c = _intersect(x, y, a1, b1, a2, b2)
        if c is None or math.hypot(c[0] - x[b1], c[1] - y[b1]) > CORNER_GAP_M:
            continue
        ang, dist = _polar(*c)
        lm.corners.append(Landmark("corner", ang, dist, orientation=between))
    if sonar is not None:
        for a, d in zip(SONAR_ANGLES_DEG, np.asarray(sonar, dtype=float), strict=True):
            if d < SONAR_OBSTACLE_M:
                lm.obstacles.append(Landmark("obstacle", float(a), float(d), "sonar"))
    return lm


def _intersect(x, y, a1, b1, a2, b2) -> tuple[float, float] | None:
    """Intersection of the chord lines of two point runs."""
    p, q = np.array([x[a1], y[a1]]), np.array([x[b1], y[b1]])
    s, t = np.array([x[a2], y[a2]]), np.array([x[b2], y[b2]])
    d1, d2 = q - p, t - s
    den = d1[0] * d2[1] - d1[1] * d2[0]
    if abs(den) < 1e-9:
        return None
    u = ((s - p)[0] * d2[1] - (s - p)[1] * d2[0]) / den
    c = p + u * d1
    return float(c[0]), float(c[1])
