"""Who answers where no r-action applies: a scripted expert pilot, or a person at a terminal.

Both follow the :class:`pyrelrl.learn.loop.Teacher` protocol: asked by exploration and, with
``[training] teacher = true``, during RL; their answer (a ``move_stick`` label) is induced
into a new r-action.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Mapping
from typing import Any, TextIO

from pyrelrl.engine import Term
from pyrelrl.flight.env import FlightEnv
from pyrelrl.flight.fly import Controller
from pyrelrl.flight.pilots import make_pilot
from pyrelrl.flight.terms import AXIS, X_LABELS, Y_LABELS, action_label, stick_action


class ScriptedTeacher:
    """An expert pilot that answers when no r-action applies (exploration mode).

    The pilot is run on every step (so its integrator stays current); its stick is only
    returned as advice where the learned r-actions leave a controller without choice, or,
    with ``intervenes``, also where none of the applicable r-actions moves the stick as the
    pilot would: the chapter's user "was able to perform a different action in any state if
    he/she wished, even if there were some applicable r-actions".
    """

    def __init__(
        self, env: FlightEnv, pilot: str | Controller = "pid", *, intervenes: bool = False
    ) -> None:
        self.env = env
        self.intervenes = intervenes
        self.pilot = make_pilot(pilot) if isinstance(pilot, str) else pilot
        self._key: tuple[int, int] | None = None
        self._stick = (0.0, 0.25)
        self.asked = 0

    def _current(self) -> tuple[float, float]:
        key = (self.env.episode, self.env.steps)
        if key != self._key:
            if self.env.steps == 0:
                reset = getattr(self.pilot, "reset", None)
                if callable(reset):
                    reset()
            self._stick = self.pilot(self.env.features)
            self._key = key
        return self._stick

    def advise(
        self, kind: str, state: Any, rstate: Any, applicable: Mapping[int, list[Any]]
    ) -> Any | None:
        stick = self._current()
        action = stick_action(kind, stick)
        if applicable and not (
            self.intervenes and all(action not in inst for inst in applicable.values())
        ):
            return None
        self.asked += 1
        return action


class InteractiveTeacher:
    """A person at a terminal: shown the situation and the five stick choices, asked for one.

    The answer is validated against the fixed labels (a number 1-5 or a label name); it is
    data, never Prolog text. An empty answer or ``q`` gives no advice (the flight then ends
    for lack of an r-action, as without a teacher). ``always`` asks on every step, not only
    where no r-action applies.
    """

    def __init__(
        self,
        env: FlightEnv | None = None,
        *,
        input_fn: Callable[[str], str] = input,
        out: TextIO | None = None,
        always: bool = False,
        max_tries: int = 5,
    ) -> None:
        self.env = env
        self.input_fn = input_fn
        self.out = out or sys.stdout
        self.always = always
        self.max_tries = max_tries
        self.asked = 0

    def describe(self, kind: str, rstate: Any, applicable: Mapping[int, list[Any]]) -> str:
        """The prompt text: numbers, r-state, applicable r-actions and the choices."""
        lines = [f"--- {kind} controller ({'stick X' if AXIS[kind] == 'x' else 'stick Y'})"]
        if self.env is not None and self.env.features:
            f = self.env.features
            lines.append(
                f"goal {int(f['goal_index']) + 1}: distance {f['distance_ft']:.0f} ft, "
                f"elevation {f['elevation_deg']:+.1f} deg, orientation "
                f"{f['orientation_deg']:+.1f} deg, roll {f['roll_deg']:+.1f} deg "
                f"(trend {f['roll_trend_deg']:+.1f}), airspeed {f['airspeed_kt']:.0f} kt"
            )
        lines.append("r-state: " + ", ".join(str(a) for a in rstate))
        if applicable:
            acts = ", ".join(f"{i}: {action_label(a[0])}" for i, a in sorted(applicable.items()))
            lines.append(f"applicable r-actions: {acts}")
        else:
            lines.append("no r-action applies here: choose the stick")
        labels = X_LABELS if AXIS[kind] == "x" else Y_LABELS
        lines.append(
            "choices: "
            + "  ".join(f"{i}={lab}" for i, lab in enumerate(labels, 1))
            + "  (empty or q = no advice)"
        )
        return "\n".join(lines)

    def parse(self, kind: str, answer: str) -> str | None:
        """Validated label for ``answer``; ``None`` for no advice; ValueError when invalid."""
        labels = X_LABELS if AXIS[kind] == "x" else Y_LABELS
        a = answer.strip().lower()
        if a in ("", "q"):
            return None
        if a.isdigit() and 1 <= int(a) <= len(labels):
            return labels[int(a) - 1]
        if a in labels:
            return a
        raise ValueError(f"'{answer.strip()}' is not one of 1-{len(labels)} or {', '.join(labels)}")

    def advise(
        self, kind: str, state: Any, rstate: Any, applicable: Mapping[int, list[Any]]
    ) -> Any | None:
        if applicable and not self.always:
            return None
        self.asked += 1
        print(self.describe(kind, rstate, applicable), file=self.out)
        for _ in range(self.max_tries):
            try:
                answer = self.input_fn(f"{kind}> ")
            except EOFError:
                return None
            try:
                label = self.parse(kind, answer)
            except ValueError as exc:
                print(f"invalid choice: {exc}", file=self.out)
                continue
            return None if label is None else Term("move_stick", label)
        print("too many invalid answers: no advice", file=self.out)
        return None
