"""Recording a person's flight with keyboard or joystick (pygame-ce), in the trace format.

Keyboard: left/right arrows move stick X by 0.01 per step, up/down arrows move stick Y (up =
pull = smaller Y), space centres the stick, Escape ends the flight. Joystick: axis 0 is X
(scaled to +-0.2), axis 1 is Y around 0.25 (scaled +-0.25). The window shows a small
instrument panel. ``realtime=False`` runs as fast as the simulator allows (tests, replays).

pygame is imported only when a recording starts; install it with ``pip install pyrelrl[teleop]``.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping

from pyrelrl.errors import ConfigError
from pyrelrl.flight.fly import default_max_steps
from pyrelrl.flight.mission import Mission
from pyrelrl.flight.navigation import Navigator
from pyrelrl.flight.pilots import clip_stick
from pyrelrl.flight.sim import FlightSim
from pyrelrl.flight.traces import Frame, Trace, TraceHeader


class PygameStick:
    """A controller (features -> stick) read from pygame keyboard or joystick events."""

    name = "human-keyboard"

    def __init__(
        self,
        *,
        joystick: bool = False,
        realtime: bool = True,
        control_hz: int = 10,
        show: bool = True,
        on_frame: Callable[[PygameStick], None] | None = None,
    ) -> None:
        try:
            import pygame
        except ImportError as exc:
            raise ConfigError("recording by hand needs pygame-ce: pip install pygame-ce") from exc
        self.pg = pygame
        pygame.init()
        self.joystick = None
        if joystick:
            pygame.joystick.init()
            if pygame.joystick.get_count() == 0:
                raise ConfigError("no joystick found")
            self.joystick = pygame.joystick.Joystick(0)
            self.name = "human-joystick"
        self.screen = pygame.display.set_mode((420, 160)) if show else None
        self.font = pygame.font.Font(None, 22) if show else None
        self.realtime = realtime
        self.period = 1.0 / control_hz
        self.on_frame = on_frame
        self.reset()

    def reset(self) -> None:
        self.x, self.y = 0.0, 0.25
        self.quit = False
        self._next = time.monotonic()

    def close(self) -> None:
        self.pg.quit()

    def _events(self) -> None:
        pg = self.pg
        for ev in pg.event.get():
            if ev.type == pg.QUIT or (ev.type == pg.KEYDOWN and ev.key == pg.K_ESCAPE):
                self.quit = True
            elif ev.type == pg.KEYDOWN and ev.key == pg.K_SPACE:
                self.x, self.y = 0.0, 0.25
        if self.joystick is not None:
            self.x = 0.2 * self.joystick.get_axis(0)
            self.y = 0.25 + 0.25 * self.joystick.get_axis(1)
            return
        keys = pg.key.get_pressed()
        self.x += 0.01 * (keys[pg.K_RIGHT] - keys[pg.K_LEFT])
        self.y += 0.01 * (keys[pg.K_DOWN] - keys[pg.K_UP])

    def _draw(self, f: Mapping[str, float]) -> None:
        if self.screen is None or self.font is None:
            return
        self.screen.fill((20, 20, 30))
        text = [
            f"goal {int(f['goal_index']) + 1}  distance {f['distance_ft']:.0f} ft",
            f"elevation {f['elevation_deg']:+.1f}  orientation {f['orientation_deg']:+.1f}",
            f"roll {f['roll_deg']:+.1f}  speed {f['airspeed_kt']:.0f} kt",
            f"stick X {self.x:+.2f}  Y {self.y:.2f}   (Esc ends)",
        ]
        for i, line in enumerate(text):
            self.screen.blit(self.font.render(line, True, (230, 230, 230)), (10, 10 + 30 * i))
        self.pg.display.flip()

    def __call__(self, f: Mapping[str, float]) -> tuple[float, float]:
        self._events()
        if self.on_frame is not None:
            self.on_frame(self)
        self.x, self.y = clip_stick(self.x, self.y)
        self._draw(f)
        if self.realtime:
            self._next += self.period
            delay = self._next - time.monotonic()
            if delay > 0:
                time.sleep(delay)
        return self.x, self.y


def record_by_hand(
    mission: Mission,
    *,
    turbulence: int = 0,
    seed: int = 0,
    joystick: bool = False,
    realtime: bool = True,
    max_steps: int | None = None,
    show: bool = True,
    aircraft: str = "t6texan2",
    on_frame: Callable[[PygameStick], None] | None = None,
) -> Trace:
    """Fly ``mission`` by hand; Escape ends the flight early (the trace is still complete)."""
    stick = PygameStick(joystick=joystick, realtime=realtime, show=show, on_frame=on_frame)
    header = TraceHeader(
        mission.name, mission.window_ft, aircraft, turbulence, stick.name, seed, 10
    )
    trace = Trace(header)
    sim = FlightSim(aircraft, 10, seed)
    reading = sim.reset(mission.start, turbulence, seed)
    nav = Navigator(mission)
    nav.reset(reading)
    limit = max_steps if max_steps is not None else default_max_steps(mission, 10)
    try:
        features = nav.features(reading)
        while not nav.done and len(trace.frames) < limit:
            x, y = stick(features)
            if stick.quit:
                break
            trace.frames.append(Frame(len(trace.frames), reading.as_dict(), dict(features), x, y))
            out = sim.step(x, y)
            reading = out.reading
            if out.crashed:
                trace.crashed, trace.crash_reason = True, out.crash_reason
                break
            nav.update(reading)
            features = nav.features(reading)
    finally:
        stick.close()
    trace.steps = len(trace.frames)
    trace.goals = list(nav.results)
    return trace
