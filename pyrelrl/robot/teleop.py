"""Driving the robot by hand with keyboard or joystick (pygame-ce), recorded as a trace.

Keyboard: hold Up to drive forward (0.4 m/s), Down to back up (0.2 m/s), Left / Right to turn
(0.8 rad/s; combined with Up they steer an arc), Escape ends the run (the trace is still
complete). Joystick: axis 1 (pushed forward = negative) is the speed, axis 0 the turn rate.
The window draws the map from above: walls, obstacles, the laser hits, the goal or the leader.
``realtime=False`` runs as fast as the simulator allows (tests, replays).

pygame is imported only when a recording starts; install it with ``pip install pyrelrl[teleop]``.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from pyrelrl.handinput import HandInput
from pyrelrl.robot.maps import ROBOT_RADIUS, RobotMap
from pyrelrl.robot.observation import Observation
from pyrelrl.robot.sensors import LASER_ANGLES_DEG
from pyrelrl.robot.world import CONTROL_HZ, OMEGA_MAX, V_MAX

FORWARD_MPS = 0.4
BACK_MPS = 0.2
TURN_RADPS = 0.8
WINDOW_PX = 720


def keys_to_command(up: bool, down: bool, left: bool, right: bool) -> tuple[float, float]:
    """(v, omega) for the arrow keys held down; opposite keys cancel."""
    v = FORWARD_MPS * up - BACK_MPS * down
    return v, TURN_RADPS * (left - right)


def axes_to_command(x_axis: float, y_axis: float, dead: float = 0.08) -> tuple[float, float]:
    """(v, omega) for joystick axes in -1..1 (y pushed forward is negative), with a dead zone."""

    def shape(a: float) -> float:
        return 0.0 if abs(a) < dead else max(-1.0, min(1.0, a))

    return -shape(y_axis) * V_MAX, -shape(x_axis) * OMEGA_MAX


class HandDriver:
    """A controller (observation -> (v, omega)) read from pygame keyboard or joystick."""

    def __init__(
        self,
        robot_map: RobotMap,
        *,
        joystick: bool = False,
        realtime: bool = True,
        show: bool = True,
        on_frame: Callable[[HandDriver], None] | None = None,
    ) -> None:
        self.map = robot_map
        w, h = robot_map.size
        self.scale = WINDOW_PX / max(w, h)
        self.io = HandInput(
            size=(round(w * self.scale), round(h * self.scale) + 24),
            caption=f"pyrelrl robot: {robot_map.name} (arrows drive, Esc ends)",
            font_px=20,
            joystick=joystick,
            realtime=realtime,
            control_hz=CONTROL_HZ,
            show=show,
        )
        self.name = self.io.name
        self.on_frame = on_frame
        self.v = self.omega = 0.0
        self.quit = False

    def close(self) -> None:
        """Close the window."""
        self.io.close()

    def _read(self) -> None:
        self.io.poll()
        self.quit = self.quit or self.io.quit
        stick = self.io.joystick
        if stick is not None:
            self.v, self.omega = axes_to_command(stick.get_axis(0), stick.get_axis(1))
            return
        pg = self.io.pg
        k = pg.key.get_pressed()
        self.v, self.omega = keys_to_command(k[pg.K_UP], k[pg.K_DOWN], k[pg.K_LEFT], k[pg.K_RIGHT])

    def _px(self, x: float, y: float) -> tuple[int, int]:
        return round(x * self.scale), round((self.map.size[1] - y) * self.scale)

    def _draw(self, obs: Observation) -> None:
        if self.io.screen is None:
            return
        pg, s = self.io.pg, self.io.screen
        s.fill((245, 245, 240))
        for x1, y1, x2, y2 in self.map.walls:
            pg.draw.line(s, (40, 40, 40), self._px(x1, y1), self._px(x2, y2), 3)
        for x, y, r in self.map.obstacles:
            pg.draw.circle(s, (120, 120, 120), self._px(x, y), max(2, round(r * self.scale)))
        x, y, th = obs.pose
        for rel, d in zip(LASER_ANGLES_DEG, obs.laser, strict=True):
            a = th + math.radians(rel)
            pg.draw.circle(s, (220, 60, 60), self._px(x + d * math.cos(a), y + d * math.sin(a)), 1)
        if obs.task.kind == "navigate" and obs.task.goal is not None:
            pg.draw.circle(s, (40, 160, 60), self._px(*obs.task.goal), round(0.5 * self.scale), 2)
        if obs.leader is not None:
            pg.draw.circle(
                s, (200, 140, 20), self._px(*obs.leader), round(ROBOT_RADIUS * self.scale)
            )
        c = self._px(x, y)
        pg.draw.circle(s, (30, 90, 200), c, round(ROBOT_RADIUS * self.scale))
        tip = self._px(x + 0.4 * math.cos(th), y + 0.4 * math.sin(th))
        pg.draw.line(s, (10, 10, 60), c, tip, 2)
        line = f"t {obs.time_s:5.1f} s   v {self.v:+.2f} m/s   omega {self.omega:+.2f} rad/s"
        self.io.text([line], (6, s.get_height() - 20), colour=(20, 20, 20))
        pg.display.flip()

    def __call__(self, obs: Observation) -> tuple[float, float]:
        self._read()
        if self.on_frame is not None:
            self.on_frame(self)
        self._draw(obs)
        self.io.pace()
        return (0.0, 0.0) if self.quit else (self.v, self.omega)
