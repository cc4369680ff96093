"""What Prolog sees of a flight: the state term, the rule sets' kinds and the stick labels.

State term (read by ``domains/flight/rules.pl``)::

    flight(Dist, Elev, Orient, Roll, RollTrend, BankErr, ElevTrend)

built from :meth:`pyrelrl.flight.navigation.Navigator.features` (numbers only; Prolog does the
discretisation). ``ElevTrend`` is the change of ``Elev`` since the previous step for the same
goal (0 at the first step of each goal).

Rule sets: ``chapter`` = kinds ``al`` + ``el`` (Exhibits 5 and 4, the faithful reproduction),
``extended`` = ``al_x`` + ``el_x`` (bank error instead of plane_rol; finer elevation bands and
an elevation trend), ``compact`` = ``al_c`` + ``el_c`` (inner-loop features only: bank error
and roll trend; flight-path error, its trend and the bank level). The first kind of a set
drives stick X (ailerons), the second stick Y.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

from pyrelrl.engine import Term
from pyrelrl.errors import ConfigError
from pyrelrl.flight.pilots import discrete_bank_command, discrete_path_error
from pyrelrl.paths import domain_dir

RULE_SETS: dict[str, tuple[str, str]] = {
    "chapter": ("al", "el"),
    "extended": ("al_x", "el_x"),
    "compact": ("al_c", "el_c"),
}
AXIS: dict[str, str] = {"al": "x", "al_x": "x", "al_c": "x", "el": "y", "el_x": "y", "el_c": "y"}

# Mirrors of the Prolog stick bands (tests check they agree with rules.pl).
X_LABELS = ("farleft", "left", "nil", "right", "farright")
Y_LABELS = ("fardown", "down", "nil", "up", "farup")
X_VALUES = {"farleft": -0.15, "left": -0.05, "nil": -0.01, "right": 0.05, "farright": 0.15}
Y_VALUES = {"fardown": 0.45, "down": 0.35, "nil": 0.25, "up": 0.15, "farup": 0.05}


def uses_path_error(kinds: Iterable[str]) -> bool:
    """True for a rule set whose Elev slot is the :func:`path_error` (the compact set)."""
    return "el_c" in kinds


def rules_path() -> Path:
    """The shipped flight rules (works from a checkout and an installed wheel)."""
    return domain_dir("flight") / "rules.pl"


def rule_set(name: str) -> tuple[str, str]:
    """(aileron kind, elevation kind) of a rule set."""
    try:
        return RULE_SETS[name]
    except KeyError:
        raise ConfigError(f"unknown rule set '{name}' (known: {', '.join(RULE_SETS)})") from None


def _band5(v: float, inner: float, outer: float, labels: Sequence[str]) -> str:
    if v > outer:
        return labels[4]
    if v > inner:
        return labels[3]
    if v >= -inner:
        return labels[2]
    if v >= -outer:
        return labels[1]
    return labels[0]


def stick_x_label(x: float) -> str:
    """Chapter band of stick X: farleft < -0.1 <= left < -0.03 <= nil <= 0.03 < right ..."""
    return _band5(x, 0.03, 0.1, X_LABELS)


def stick_y_label(y: float) -> str:
    """Chapter band of stick Y: farup < 0.1 <= up < 0.2 <= nil <= 0.3 < down <= 0.4 < fardown."""
    return _band5(y - 0.25, 0.05, 0.15, ("farup", "up", "nil", "down", "fardown"))


def stick_action(kind: str, stick: tuple[float, float]) -> Term:
    """The ``move_stick(Label)`` action of ``kind`` for a continuous stick (X, Y)."""
    if AXIS[kind] == "x":
        return Term("move_stick", stick_x_label(stick[0]))
    return Term("move_stick", stick_y_label(stick[1]))


def action_label(action: Any) -> str:
    """The label of a ``move_stick(Label)`` term."""
    if not isinstance(action, Term) or action.name != "move_stick" or len(action.args) != 1:
        raise ValueError(f"not a move_stick/1 action: {action!r}")
    return str(action.args[0])


def stick_of(labels: Mapping[str, str], kinds: Sequence[str]) -> tuple[float, float]:
    """The executed stick (X, Y) of the labels of (aileron kind, elevation kind)."""
    return X_VALUES[labels[kinds[0]]], Y_VALUES[labels[kinds[1]]]


def path_error(f: Mapping[str, float]) -> float:
    """Compact rule set, Elev slot: the discrete pilot's flight-path error
    (:func:`pyrelrl.flight.pilots.discrete_path_error`)."""
    return discrete_path_error(f)


def compact_bank_error(f: Mapping[str, float]) -> float:
    """Compact rule set, BankErr slot: bank minus the discrete pilot's commanded bank
    (:func:`pyrelrl.flight.pilots.discrete_bank_command`)."""
    return f["roll_deg"] - discrete_bank_command(f)


class StateBuilder:
    """Features -> state term, remembering what the trend of the elevation needs.

    With ``path=True`` (the compact rule set) the Elev slot (and its trend) is the
    :func:`path_error` and the BankErr slot the :func:`compact_bank_error`; otherwise they
    are the chapter's unclipped ``elevation_deg`` and the plain ``bank_error_deg``.
    """

    def __init__(self, path: bool = False) -> None:
        self.path = path
        self.reset()

    def reset(self) -> None:
        self._prev_elev: float | None = None
        self._goal = -1.0

    def __call__(self, f: Mapping[str, float]) -> Term:
        elev = path_error(f) if self.path else f["elevation_deg"]
        goal = f["goal_index"]
        trend = 0.0 if self._prev_elev is None or goal != self._goal else elev - self._prev_elev
        self._prev_elev, self._goal = elev, goal
        bank_err = compact_bank_error(f) if self.path else f["bank_error_deg"]
        # Numbers only, so nothing to freeze: built at every control step.
        args = (
            f["distance_ft"],
            elev,
            f["orientation_deg"],
            f["roll_deg"],
            f["roll_trend_deg"],
            bank_err,
            trend,
        )
        return Term.from_args("flight", args)
