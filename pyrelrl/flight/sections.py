"""Flight's own sections of the training configuration (the core's are in
:mod:`pyrelrl.learn.config`), and the checks that span keys.

::

    [environment]      rules = "chapter" | "extended" | "compact", mission (a shipped stem or
                       a .toml path relative to the config file), turbulence 0..10, aircraft,
                       exploration_mission (the exploratory flights' own; "" = mission)
    [rewards]          goal, step, crash, tolerance_ft, per_axis, shaping (see env.Rewards)
    [demonstrations]   pilots, turbulence, seed, files (recorded traces), teacher (the
                       scripted pilot of exploration and of [training] teacher = true),
                       teacher_intervenes
    [curves]           block: flights per learning-curve block (curves.json / curves.png)

``[rewards] crash`` is the reward of a crash; ``[training] no_action_reward`` that of a
controller left without an r-action (the chapter uses -10 for both; the shipped configs
keep them equal).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from pyrelrl.errors import ConfigError
from pyrelrl.flight.env import Rewards
from pyrelrl.flight.mission import Mission, builtin_mission, load_mission
from pyrelrl.flight.pilots import PILOT_NAMES
from pyrelrl.flight.sim import AILERON_GAIN, AIRCRAFT, ELEVATOR_GAIN, MAX_TURBULENCE, FlightSim
from pyrelrl.flight.terms import RULE_SETS, rule_set
from pyrelrl.learn.config import RunConfig
from pyrelrl.learn.schema import Locator, Source

CONTROL_RATES = (1, 2, 3, 4, 5, 6, 8, 10, 12, 15, 20, 24, 30, 40, 60, 120)
"""Decision rates a section may name: the divisors of JSBSim's 120 Hz."""

MISSION_COPY = "mission.toml"
"""A run's mission file, copied into its folder so that the policy can be evaluated there."""


@dataclass(frozen=True)
class Environment:
    """``[environment]``: what is flown and by which rule set's controllers."""

    rules: str = field(default="chapter", metadata={"choices": tuple(RULE_SETS)})
    mission: str = "eight_goals"
    turbulence: int = field(default=10, metadata={"min": 0, "max": MAX_TURBULENCE})
    aircraft: str = field(default="t6texan2", metadata={"choices": tuple(AIRCRAFT)})
    control_hz: int = field(default=10, metadata={"choices": CONTROL_RATES, "omit_default": True})
    """Decisions per second (a divisor of JSBSim's 120 Hz)."""
    aileron_gain: float = field(
        default=AILERON_GAIN, metadata={"min": 0.1, "max": 6.0, "omit_default": True}
    )
    """Aileron command per unit of stick X (pyrelrl/flight/sim.py)."""
    elevator_gain: float = field(
        default=ELEVATOR_GAIN, metadata={"min": 0.05, "max": 2.0, "omit_default": True}
    )
    """Elevator command per unit of stick Y away from trim (pyrelrl/flight/sim.py)."""
    exploration_mission: str = field(default="", metadata={"omit_default": True})
    """The mission of the exploratory flights ("" = ``mission``), named as ``mission`` is:
    the chapter explores to meet the r-states of other manoeuvres than its traces'."""

    def sim(self) -> FlightSim:
        """A simulator with this section's aircraft, control rate and stick scaling."""
        return FlightSim(
            self.aircraft,
            self.control_hz,
            aileron_gain=self.aileron_gain,
            elevator_gain=self.elevator_gain,
        )


@dataclass(frozen=True)
class Experts:
    """``[demonstrations]``: the expert traces (cloning, seeding) and the teacher."""

    pilots: tuple[str, ...] = ("pid", "pid-noisy", "pid-laggy", "novice", "pid")
    """One trace per entry, recorded with turbulence seeds ``seed``, ``seed + 1``, ..."""
    turbulence: int = field(default=10, metadata={"min": 0, "max": MAX_TURBULENCE})
    seed: int = 100
    files: tuple[str, ...] = ()
    """Recorded traces (``pyrelrl flight record``), relative to the config file."""
    teacher: str = field(default="pid", metadata={"choices": PILOT_NAMES})
    teacher_intervenes: bool = field(default=False, metadata={"omit_default": True})
    """The teacher also acts (and its action is induced) where none of the applicable
    r-actions moves the stick as it would, not only where none applies."""


@dataclass(frozen=True)
class Curves:
    """``[curves]``: the learning curves written at the end of a run."""

    block: int = field(default=500, metadata={"min": 1})


SECTIONS: dict[str, type] = {
    "environment": Environment,
    "rewards": Rewards,
    "demonstrations": Experts,
    "curves": Curves,
}


def environment(config: RunConfig) -> Environment:
    """``[environment]`` of a flight configuration."""
    return config.section("environment")  # type: ignore[no-any-return]


def experts(config: RunConfig) -> Experts:
    """``[demonstrations]`` of a flight configuration."""
    return config.section("demonstrations")  # type: ignore[no-any-return]


def rewards(config: RunConfig) -> Rewards:
    """``[rewards]`` of a flight configuration."""
    return config.section("rewards")  # type: ignore[no-any-return]


def kinds_of(config: RunConfig) -> tuple[str, str]:
    """(aileron kind, elevation kind) of the configured rule set."""
    return rule_set(environment(config).rules)


def check(config: RunConfig) -> None:
    """What one key's type cannot say: known pilots, traces where cloning or seeding needs
    them. A :class:`ConfigError` naming the file, the key and its line."""
    ex = experts(config)
    for i, pilot in enumerate(ex.pilots):
        if pilot not in PILOT_NAMES:
            raise _source(config).error(
                f"unknown pilot '{pilot}' in demonstrations.pilots (known: "
                f"{', '.join(PILOT_NAMES)})",
                ("demonstrations", "pilots", str(i)),
            )
    needs = config.r_actions.source == "bc" or config.seeding.strategy != "none"
    if needs and not (ex.pilots or ex.files):
        raise _source(config).error(
            "cloning (r_actions.source = 'bc') and seeding need traces: "
            "demonstrations.pilots or demonstrations.files",
            ("demonstrations",),
        )


def _source(config: RunConfig) -> Source:
    """Where the config came from, with its key lines (read only to report an error)."""
    text = ""
    if config.path is not None and config.path.is_file():
        text = config.path.read_text(encoding="utf-8")
    return Source(config.path, Locator(text))


def mission_file(
    config: RunConfig, folder: Path | None = None, key: str = "mission"
) -> Path | None:
    """The file of the mission ``[environment] key`` names when it is a path (None for a
    shipped stem): relative to the config file, else the copy in ``folder`` (a policy folder,
    see :data:`MISSION_COPY`)."""
    ref = getattr(environment(config), key)
    if not ref.endswith(".toml"):
        return None
    path = config.resolve(ref)
    if not path.is_file() and folder is not None and (folder / MISSION_COPY).is_file():
        path = folder / MISSION_COPY
    if not path.is_file():
        raise _source(config).error(f"mission file not found: {path}", ("environment", key))
    return path


def mission_of(config: RunConfig, folder: Path | None = None, key: str = "mission") -> Mission:
    """The mission ``[environment] key`` names (see :func:`mission_file`)."""
    path = mission_file(config, folder, key)
    if path is None:
        try:
            return builtin_mission(getattr(environment(config), key))
        except ConfigError as e:
            raise _source(config).error(e.message, ("environment", key)) from None
    return load_mission(path)


def exploration_mission_of(config: RunConfig) -> Mission:
    """The exploratory flights' mission: ``exploration_mission``, else the run's own."""
    if not environment(config).exploration_mission:
        return mission_of(config)
    return mission_of(config, key="exploration_mission")
