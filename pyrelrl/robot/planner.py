"""Grid planner: A* on a 0.1 m occupancy grid whose obstacles are inflated by 0.37 m.

The step cost grows near walls so that paths run down the middle of doors and corridors.
"""

from __future__ import annotations

import heapq
import math

import numpy as np

from pyrelrl.robot.maps import RobotMap

RESOLUTION = 0.1
INFLATION = 0.37  # robot radius 0.25 plus a 0.12 m margin
COMFORT = 0.8  # clearance beyond which a cell costs no extra


class GridPlanner:
    """Occupancy and clearance grids of one map, and A* over them."""

    def __init__(self, robot_map: RobotMap, inflation: float = INFLATION, res: float = RESOLUTION):
        self.map = robot_map
        self.res = res
        self.inflation = inflation
        w, h = robot_map.size
        self.nx, self.ny = int(math.ceil(w / res)), int(math.ceil(h / res))
        xs = (np.arange(self.nx) + 0.5) * res
        ys = (np.arange(self.ny) + 0.5) * res
        gx, gy = np.meshgrid(xs, ys, indexing="ij")
        pts = np.column_stack([gx.ravel(), gy.ravel()])
        clear = robot_map.clearance(pts).reshape(self.nx, self.ny)
        border = np.minimum(np.minimum(gx, w - gx), np.minimum(gy, h - gy))
        self.clear = np.minimum(clear, border)
        self.free = self.clear >= inflation
        self.extra = 4.0 * np.clip(COMFORT - self.clear, 0.0, None)

    def cell(self, x: float, y: float) -> tuple[int, int]:
        i = min(max(int(x / self.res), 0), self.nx - 1)
        j = min(max(int(y / self.res), 0), self.ny - 1)
        return i, j

    def centre(self, i: int, j: int) -> tuple[float, float]:
        return ((i + 0.5) * self.res, (j + 0.5) * self.res)

    def _nearest_free(self, c: tuple[int, int]) -> tuple[int, int] | None:
        if self.free[c]:
            return c
        idx = np.argwhere(self.free)
        if len(idx) == 0:
            return None
        d = (idx[:, 0] - c[0]) ** 2 + (idx[:, 1] - c[1]) ** 2
        k = int(np.argmin(d))
        if d[k] > (1.0 / self.res) ** 2:  # more than 1 m off: treat as unreachable
            return None
        return (int(idx[k, 0]), int(idx[k, 1]))

    def plan(
        self, start: tuple[float, float], goal: tuple[float, float]
    ) -> list[tuple[float, float]] | None:
        """World-frame path from start to goal (inclusive), or None if none exists."""
        s = self._nearest_free(self.cell(*start))
        g = self._nearest_free(self.cell(*goal))
        if s is None or g is None:
            return None
        free, extra, nx, ny = self.free, self.extra, self.nx, self.ny
        moves = [(1, 0, 1.0), (-1, 0, 1.0), (0, 1, 1.0), (0, -1, 1.0)]
        moves += [(a, b, math.sqrt(2)) for a in (1, -1) for b in (1, -1)]
        gi, gj = g
        best = {s: 0.0}
        parent: dict[tuple[int, int], tuple[int, int]] = {}
        heap = [(math.hypot(s[0] - gi, s[1] - gj), 0.0, s)]
        while heap:
            _, cost, c = heapq.heappop(heap)
            if c == g:
                break
            if cost > best.get(c, math.inf):
                continue
            ci, cj = c
            for di, dj, step in moves:
                ni, nj = ci + di, cj + dj
                if not (0 <= ni < nx and 0 <= nj < ny) or not free[ni, nj]:
                    continue
                if di and dj and not (free[ci + di, cj] and free[ci, cj + dj]):
                    continue  # no diagonal corner cutting
                nc = cost + step * (1.0 + extra[ni, nj])
                n = (ni, nj)
                if nc < best.get(n, math.inf):
                    best[n] = nc
                    parent[n] = c
                    heapq.heappush(heap, (nc + math.hypot(ni - gi, nj - gj), nc, n))
        if g not in best:
            return None
        cells = [g]
        while cells[-1] != s:
            cells.append(parent[cells[-1]])
        cells.reverse()
        path = [tuple(start)] + [self.centre(*c) for c in cells[1:-1]] + [tuple(goal)]
        return [(float(p[0]), float(p[1])) for p in path]


def path_length(path: list[tuple[float, float]] | np.ndarray) -> float:
    p = np.asarray(path, dtype=float)
    if len(p) < 2:
        return 0.0
    return float(np.hypot(*np.diff(p, axis=0).T).sum())


def simplify(path: list[tuple[float, float]], tolerance: float = 0.05) -> list[tuple[float, float]]:
    """Ramer-Douglas-Peucker polyline simplification (keeps first and last points)."""
    p = np.asarray(path, dtype=float)
    if len(p) < 3:
        return [tuple(map(float, q)) for q in p]
    keep = np.zeros(len(p), dtype=bool)
    keep[0] = keep[-1] = True
    stack = [(0, len(p) - 1)]
    while stack:
        a, b = stack.pop()
        if b <= a + 1:
            continue
        d = p[b] - p[a]
        n = math.hypot(*d)
        rel = p[a + 1 : b] - p[a]
        if n < 1e-12:
            dist = np.hypot(rel[:, 0], rel[:, 1])
        else:
            dist = np.abs(rel[:, 0] * d[1] - rel[:, 1] * d[0]) / n
        k = int(np.argmax(dist))
        if dist[k] > tolerance:
            m = a + 1 + k
            keep[m] = True
            stack += [(a, m), (m, b)]
    return [(float(q[0]), float(q[1])) for q in p[keep]]
