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
_COS_SIN = np.stack([np.cos(_RAD), np.sin(_RAD)])  # r * _COS_SIN: the scan's x and y rows
_ANGLES: list[float] = LASER_ANGLES_DEG.tolist()
_PYTHON_SPLIT_MAX = 40  # split-and-merge chords over this few rays are checked in Python
_SONAR_ANGLES: list[float] = SONAR_ANGLES_DEG.tolist()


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


def discontinuities(
    r: np.ndarray, rl: list[float], xl: list[float], yl: list[float]
) -> list[tuple[int, str]]:
    """(near index, side) of each discontinuity, in scan order (right to left); ``rl``,
    ``xl``, ``yl``: the ranges and points as Python floats (numpy scalar indexing per ray
    cost more than the test itself)."""
    out = []
    # r[1:] - r[:-1] is np.diff, .nonzero() np.flatnonzero, without their Python wrappers
    for i in (np.abs(r[1:] - r[:-1]) > JUMP_M).nonzero()[0].tolist():
        if rl[i + 1] > rl[i]:  # near at i, far at i+1; near side continues to the right (i-1)
            near, far, prev = i, i + 1, i - 1
            side = "right"
        else:
            near, far, prev = i + 1, i, i + 2
            side = "left"
        if 0 <= prev < len(rl) and rl[far] < LASER_RANGE - 0.05:
            # A wall seen almost edge-on spreads its points far apart without a real gap: the
            # far point then lies on the line through the near point and its neighbour.
            d = _point_line_dist(xl[far], yl[far], xl[prev], yl[prev], xl[near], yl[near])
            if d < GRAZING_M + 0.02 * rl[far]:
                continue
        out.append((near, side))
    return out


def _fit_line(px: np.ndarray, py: np.ndarray) -> Landmark | None:
    """Total-least-squares line through points, clipped to their extent.

    ``np.add.reduce`` and ``argmin``/``argmax`` give bit for bit what ``mean``, ``sum``,
    ``min`` and ``max`` give, without those methods' Python wrappers, which cost more than
    the arithmetic on a few dozen points.
    """
    n = len(px)
    mx, my = float(np.add.reduce(px)) / n, float(np.add.reduce(py)) / n
    dx, dy = px - mx, py - my
    sxx, syy = float(np.add.reduce(dx * dx)), float(np.add.reduce(dy * dy))
    sxy = float(np.add.reduce(dx * dy))
    phi = 0.5 * math.atan2(2 * sxy, sxx - syy)  # direction of largest spread
    ux, uy = math.cos(phi), math.sin(phi)
    t = dx * ux + dy * uy
    t0, t1 = float(t[t.argmin()]), float(t[t.argmax()])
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


def _split(
    px: np.ndarray, py: np.ndarray, xl: list[float], yl: list[float], lo: int, hi: int
) -> list[tuple[int, int]]:
    """Split-and-merge pieces (first, last index) of the run lo..hi, in scan order."""
    stack = [(lo, hi)]
    pieces = []
    while stack:
        a, b = stack.pop()
        if b - a < 2:
            pieces.append((a, b))
            continue
        ax, ay, bx, by = xl[a], yl[a], xl[b], yl[b]
        dx, dy = bx - ax, by - ay
        n = math.hypot(dx, dy)
        if b - a <= _PYTHON_SPLIT_MAX and n >= 1e-9:
            # few points: plain Python, the same operations in the same order, is cheaper
            k, dk = 0, -1.0
            for i in range(a + 1, b):
                di = abs((xl[i] - ax) * dy - (yl[i] - ay) * dx) / n
                if di > dk:  # strictly: argmax keeps the first maximum
                    k, dk = i - a - 1, di
            if dk > SPLIT_TOL_M:
                m = a + 1 + k
                stack.append((m, b))
                stack.append((a, m))
            else:
                pieces.append((a, b))
            continue
        sx, sy = px[a + 1 : b] - ax, py[a + 1 : b] - ay
        if n < 1e-9:
            d = np.hypot(sx, sy)
        else:
            # |sx * dy - sy * dx| / n, in place: the same operations without temporaries
            d = np.multiply(sx, dy, out=sx)
            d -= np.multiply(sy, dx, out=sy)
            np.abs(d, out=d)
            d /= n
        k = int(d.argmax())
        if d[k] > SPLIT_TOL_M:
            m = a + 1 + k
            stack.append((m, b))
            stack.append((a, m))
        else:
            pieces.append((a, b))
    pieces.sort()
    return pieces


def _runs(valid: np.ndarray, cuts: list[int]) -> list[tuple[int, int]]:
    """Maximal (first, last) index runs of valid rays; a run never joins rays i-1 and i for
    an i in ``cuts``."""
    changes = ((valid[1:] != valid[:-1]).nonzero()[0] + 1).tolist()
    bounds = sorted({0, len(valid), *cuts, *changes})
    return [(a, b - 1) for a, b in itertools.pairwise(bounds) if valid[a]]


def extract(laser: np.ndarray, sonar: np.ndarray | None = None) -> Landmarks:
    """Landmarks of one reading (laser: 181 ranges right to left; sonar: 4 ranges)."""
    r = np.asarray(laser, dtype=float)
    x, y = r * _COS_SIN
    rl, xl, yl = r.tolist(), x.tolist(), y.tolist()
    lm = Landmarks()
    disc = discontinuities(r, rl, xl, yl)
    for i, side in disc:
        lm.discontinuities.append(Landmark("discontinuity", _ANGLES[i], rl[i], side))
    # Doors: each right discontinuity with the next left one.
    for k, (i, side) in enumerate(disc):
        if side != "right":
            continue
        nxt = next(((j, s) for j, s in disc[k + 1 :] if s == "left"), None)
        if nxt is None:
            continue
        j = nxt[0]
        width = math.hypot(xl[j] - xl[i], yl[j] - yl[i])
        if DOOR_WIDTH_M[0] <= width <= DOOR_WIDTH_M[1] and min(rl[i + 1 : j]) > max(rl[i], rl[j]):
            lm.doors.append(
                Landmark("door", (_ANGLES[i] + _ANGLES[j]) / 2, (rl[i] + rl[j]) / 2, length=width)
            )
    # Runs of valid points between discontinuities and out-of-range rays.
    cuts = [i + 1 if side == "right" else i for i, side in disc]
    pieces: list[tuple[int, int]] = []
    for a, b in _runs(r < LASER_RANGE - 0.05, cuts):
        extent = math.hypot(xl[b] - xl[a], yl[b] - yl[a])
        if extent < OBSTACLE_EXTENT_M and b - a >= 2:
            n = b - a + 1
            mx, my = float(np.add.reduce(x[a : b + 1])) / n, float(np.add.reduce(y[a : b + 1])) / n
            ang, dist = _polar(mx, my)
            lm.obstacles.append(Landmark("obstacle", ang, dist, "laser", length=extent))
            continue
        pieces.extend(_split(x, y, xl, yl, a, b))
    walls: list[tuple[Landmark, int, int, float]] = []
    for a, b in pieces:
        if b - a + 1 < MIN_WALL_POINTS:
            continue
        w = _fit_line(x[a : b + 1], y[a : b + 1])
        if w is not None:
            walls.append((w, a, b, math.radians(w.orientation)))
            lm.walls.append(w)
    for (_, a1, b1, o1), (_, a2, b2, o2) in itertools.pairwise(walls):
        if a2 - b1 > 3 or math.hypot(xl[a2] - xl[b1], yl[a2] - yl[b1]) > CORNER_GAP_M:
            continue
        between = abs(math.degrees(o2 - o1)) % 180.0
        if not 30.0 <= between <= 150.0:
            continue
        c = _intersect(xl, yl, a1, b1, a2, b2)
        if c is None or math.hypot(c[0] - xl[b1], c[1] - yl[b1]) > CORNER_GAP_M:
            continue
        ang, dist = _polar(*c)
        lm.corners.append(Landmark("corner", ang, dist, orientation=between))
    if sonar is not None:
        for a, d in zip(_SONAR_ANGLES, np.asarray(sonar, dtype=float).tolist(), strict=True):
            if d < SONAR_OBSTACLE_M:
                lm.obstacles.append(Landmark("obstacle", a, d, "sonar"))
    return lm


def _intersect(
    x: list[float], y: list[float], a1: int, b1: int, a2: int, b2: int
) -> tuple[float, float] | None:
    """Intersection of the chord lines of two point runs."""
    px, py = x[a1], y[a1]
    d1x, d1y = x[b1] - px, y[b1] - py
    d2x, d2y = x[b2] - x[a2], y[b2] - y[a2]
    den = d1x * d2y - d1y * d2x
    if abs(den) < 1e-9:
        return None
    u = ((x[a2] - px) * d2y - (y[a2] - py) * d2x) / den
    return px + u * d1x, py + u * d1y
