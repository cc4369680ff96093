"""Recording a person's flight with keyboard or joystick (pygame-ce), in the trace format.

Keyboard: left/right arrows move stick X by 0.01 per step, up/down arrows move stick Y (up =
pull = smaller Y), space centres the stick, Escape ends the flight. Joystick: axis 0 is X
(scaled to +-0.2), axis 1 is Y around 0.25 (scaled +-0.25). The window shows a small
instrument panel. ``realtime=False`` runs as fast as the simulator allows (tests, replays).

pygame is imported only when a recording starts; install it with ``pip install pyrelrl[teleop]``.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

from pyrelrl.flight.fly import default_max_steps
from pyrelrl.flight.mission import Mission
from pyrelrl.flight.navigation import Navigator
from pyrelrl.flight.pilots import clip_stick
from pyrelrl.flight.sim import FlightSim
from pyrelrl.flight.traces import Frame, Trace, TraceHeader
from pyrelrl.handinput import HandInput


class PygameStick:
    """A controller (features -> stick) read from pygame keyboard or joystick events."""

    def __init__(
        self,
        *,
        joystick: bool = False,
        realtime: bool = True,
        control_hz: int = 10,
        show: bool = True,
        on_frame: Callable[[PygameStick], None] | None = None,
    ) -> None:
        self.io = HandInput(
            size=(420, 160),
            caption="pyrelrl flight: arrows move the stick, space centres it, Esc ends",
            font_px=22,
            joystick=joystick,
            realtime=realtime,
            control_hz=control_hz,
            show=show,
        )
        self.name = self.io.name
        self.on_frame = on_frame
        self.reset()

    @property
    def quit(self) -> bool:
        """The person ended the flight (Escape or the window closed)."""
        return self.io.quit

    def reset(self) -> None:
        self.x, self.y = 0.0, 0.25
        self.io.restart()

    def close(self) -> None:
        self.io.close()

    def _centre(self, ev: object) -> None:
        if getattr(ev, "key", None) == self.io.pg.K_SPACE:
            self.x, self.y = 0.0, 0.25

    def _events(self) -> None:
        pg = self.io.pg
        self.io.poll(self._centre)
        stick = self.io.joystick
        if stick is not None:
            self.x = 0.2 * stick.get_axis(0)
            self.y = 0.25 + 0.25 * stick.get_axis(1)
            return
        keys = pg.key.get_pressed()
        self.x += 0.01 * (keys[pg.K_RIGHT] - keys[pg.K_LEFT])
        self.y += 0.01 * (keys[pg.K_DOWN] - keys[pg.K_UP])

    def _draw(self, f: Mapping[str, float]) -> None:
        if self.io.screen is None:
            return
        self.io.screen.fill((20, 20, 30))
        self.io.text(
            [
                f"goal {int(f['goal_index']) + 1}  distance {f['distance_ft']:.0f} ft",
                f"elevation {f['elevation_deg']:+.1f}  orientation {f['orientation_deg']:+.1f}",
                f"roll {f['roll_deg']:+.1f}  speed {f['airspeed_kt']:.0f} kt",
                f"stick X {self.x:+.2f}  Y {self.y:.2f}   (Esc ends)",
            ],
            (10, 10),
        )
        self.io.pg.display.flip()

    def __call__(self, f: Mapping[str, float]) -> tuple[float, float]:
        self._events()
        if self.on_frame is not None:
            self.on_frame(self)
        self.x, self.y = clip_stick(self.x, self.y)
        self._draw(f)
        self.io.pace()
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
