"""A pygame-ce session for recording by hand: window, optional joystick, Escape, real-time pace.

Shared by the flight recorder (:mod:`pyrelrl.flight.recorder`) and the robot's hand driver
(:mod:`pyrelrl.robot.teleop`). pygame is imported only when a session starts; install it with
``pip install pyrelrl[teleop]``.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

from pyrelrl.errors import ConfigError


class HandInput:
    """Keyboard (and optionally the first joystick) of one recording, paced at ``control_hz``."""

    def __init__(
        self,
        *,
        size: tuple[int, int],
        caption: str,
        font_px: int,
        joystick: bool = False,
        realtime: bool = True,
        control_hz: int = 10,
        show: bool = True,
    ) -> None:
        try:
            import pygame
        except ImportError as exc:
            raise ConfigError("recording by hand needs pygame-ce: pip install pygame-ce") from exc
        self.pg = pygame
        pygame.init()
        self.joystick: Any = None
        if joystick:
            pygame.joystick.init()
            if pygame.joystick.get_count() == 0:
                raise ConfigError("no joystick found")
            self.joystick = pygame.joystick.Joystick(0)
        self.name = "human-joystick" if joystick else "human-keyboard"
        self.screen = pygame.display.set_mode(size) if show else None
        if self.screen is not None:
            pygame.display.set_caption(caption)
        self.font = pygame.font.Font(None, font_px) if show else None
        self.realtime = realtime
        self.period = 1.0 / control_hz
        self.restart()

    def restart(self) -> None:
        """Forget an earlier Escape and start the real-time clock again."""
        self.quit = False
        self._next = time.monotonic()

    def poll(self, on_key: Callable[[Any], None] | None = None) -> None:
        """Handle the pending events: closing the window or Escape sets ``quit``; every other
        key press goes to ``on_key``."""
        pg = self.pg
        for ev in pg.event.get():
            if ev.type == pg.QUIT or (ev.type == pg.KEYDOWN and ev.key == pg.K_ESCAPE):
                self.quit = True
            elif ev.type == pg.KEYDOWN and on_key is not None:
                on_key(ev)

    def text(
        self,
        lines: list[str],
        origin: tuple[int, int],
        step: int = 30,
        colour: tuple[int, int, int] = (230, 230, 230),
    ) -> None:
        """Draw ``lines`` one below the other (no-op without a window)."""
        if self.screen is None or self.font is None:
            return
        x, y = origin
        for i, line in enumerate(lines):
            self.screen.blit(self.font.render(line, True, colour), (x, y + step * i))

    def pace(self) -> None:
        """In real time, wait for the end of the current control period."""
        if not self.realtime:
            return
        self._next += self.period
        delay = self._next - time.monotonic()
        if delay > 0:
            time.sleep(delay)

    def close(self) -> None:
        """Close the window."""
        self.pg.quit()
