"""A small progress bar on stderr (rate, ETA and live figures), silent when not wanted."""

from __future__ import annotations

import sys
import time
from typing import Any, TextIO


class Progress:
    """``Progress(total, "training").update(1, success=0.4)``; redraws at most 10 times/s."""

    def __init__(
        self,
        total: int | None,
        label: str,
        *,
        enabled: bool = True,
        stream: TextIO | None = None,
        start: int = 0,
    ) -> None:
        self.total = total
        self.label = label
        self.enabled = enabled
        self.stream = stream or sys.stderr
        self.count = start
        self._start_count = start
        self._t0 = time.monotonic()
        self._last = 0.0
        self._fields: dict[str, Any] = {}
        # In a log file (not a terminal) a line every 10% instead of a redrawn bar.
        self._tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self._next_log = 0.0

    def update(self, n: int = 1, **fields: Any) -> None:
        self.count += n
        self._fields.update(fields)
        now = time.monotonic()
        if not self.enabled:
            return
        if self._tty:
            if now - self._last > 0.1 or self.count == self.total:
                self._last = now
                self._draw(now)
        elif self.total and self.count / self.total >= self._next_log:
            self._next_log = self.count / self.total + 0.1
            self._draw(now, end="\n")

    def _draw(self, now: float, end: str = "") -> None:
        elapsed = now - self._t0
        done = self.count - self._start_count
        rate = done / elapsed if elapsed > 0 else 0.0
        extra = " ".join(f"{k}={_fmt(v)}" for k, v in self._fields.items())
        if self.total:
            frac = min(1.0, self.count / self.total)
            bar = "#" * int(frac * 24)
            eta = (self.total - self.count) / rate if rate > 0 else float("inf")
            line = (
                f"{self.label} [{bar:<24}] {self.count}/{self.total} "
                f"{rate:.1f}/s ETA {_duration(eta)} {extra}"
            )
        else:
            line = f"{self.label} {self.count} {rate:.1f}/s {extra}"
        self.stream.write(
            ("\r" if self._tty else "") + line[:160].ljust(80 if self._tty else 0) + end
        )
        self.stream.flush()

    def close(self) -> None:
        if self.enabled:
            self._draw(time.monotonic(), end="\n")


def _fmt(v: Any) -> str:
    return f"{v:.3g}" if isinstance(v, float) else str(v)


def _duration(seconds: float) -> str:
    if seconds == float("inf"):
        return "?"
    m, s = divmod(int(seconds), 60)
    h, m = divmod(m, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"
