"""The training configuration every domain shares: one strict TOML file per run.

Layout (every key optional unless marked; defaults are the chapter's where it gives one)::

    domain = "krk"            # required: a registered domain (pyrelrl domains)
    name = "default"
    description = ""
    seed = 0                  # the run's RNG seed (episodes draw theirs from it)

    [r_actions]               # where the r-actions come from, see RActionsConfig
    [seeding]                 # how Q starts: strategy = "none" | "returns" | ..., its keys
    [learning]                # algorithm and hyperparameters, see LearningConfig
    [agents.<kind>]           # per-kind overrides of [learning]
    [training]                # episodes, checkpoints, periodic evaluation, see TrainingConfig
    [<domain section>]        # e.g. [environment], [demonstrations], [rewards] of the domain

Unknown keys, wrong types and impossible values are :class:`~pyrelrl.errors.ConfigError`s
naming the file, the key and its line. ``--set section.key=value`` overrides on the command
line are applied to the TOML data before validation, so they are checked the same way.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import tomllib
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pyrelrl.config import read_toml
from pyrelrl.errors import ConfigError
from pyrelrl.learn.schema import Locator, Source, build, dotted, to_table, to_toml
from pyrelrl.learn.seeding_params import (  # noqa: F401 (re-exported)
    BUILTIN_STRATEGIES,
    PreferenceParams,
    PriorParams,
    ReturnsParams,
)

CONFIG_FILE = "config.toml"


@dataclass(frozen=True)
class RActionsConfig:
    """Where the r-actions come from."""

    source: str = field(default="bc", metadata={"choices": ("bc", "all", "rules")})
    """``bc``: cloned from the demonstrations; ``all``: every feature-value x action
    combination (the chapter's experiment 4); ``rules``: only the rules file's own."""
    extra: tuple[str, ...] = ()
    """``.pl`` files of r-actions consulted after cloning (relative to the domain folder),
    e.g. fallbacks that must not stop cloning from inducing."""
    exploration: bool = False
    """Exploration mode after cloning: act uniformly, ask the domain's teacher wherever no
    r-action applies, until ``patience`` episodes in a row add none."""
    patience: int = field(default=20, metadata={"min": 1})
    max_exploration_episodes: int = field(default=200, metadata={"min": 0})
    exploration_decisions: str = field(
        default="step", metadata={"choices": ("step", "rstate"), "omit_default": True}
    )
    """``step``: a uniform choice at every primitive step; ``rstate``: one held until the
    r-state changes (as ``[learning] decisions``), so exploratory episodes go further."""


MODEL_BASED = ("value_iteration", "dyna", "prioritized_sweeping")
"""The ``[learning] algorithm`` values that plan on the estimated r-MDP."""


@dataclass(frozen=True)
class LearningConfig:
    """The learner of every kind (``[agents.<kind>]`` overrides any of it per kind).

    alpha and epsilon follow ``max(floor, start * (1 - episode / episodes) ** power)``:
    power 0 keeps them constant (the chapter), 1 decays linearly, 2 quadratically.
    """

    algorithm: str = field(
        default="q", metadata={"choices": ("q", "sarsa", "qlambda", *MODEL_BASED)}
    )
    """``q``, ``sarsa``, ``qlambda``; or model-based (``value_iteration``, ``dyna``,
    ``prioritized_sweeping``: rQ-learning that plans on the estimated r-MDP between episodes,
    see ``[planning]`` and :mod:`pyrelrl.learn.modelbased`)."""
    alpha: float = field(default=0.1, metadata={"min": 0.0, "max": 1.0})
    alpha_floor: float = field(default=0.0, metadata={"min": 0.0, "max": 1.0})
    alpha_power: float = field(default=0.0, metadata={"min": 0.0})
    epsilon: float = field(default=0.1, metadata={"min": 0.0, "max": 1.0})
    epsilon_floor: float = field(default=0.0, metadata={"min": 0.0, "max": 1.0})
    epsilon_power: float = field(default=0.0, metadata={"min": 0.0})
    gamma: float = field(default=0.9, metadata={"min": 0.0, "max": 1.0})
    lam: float = field(default=0.9, metadata={"min": 0.0, "max": 1.0})
    """Q(lambda) only."""
    q_init: float = -1.0
    """The value of every (r-state, r-action) pair not yet learned (the chapter: -1)."""
    decisions: str = field(
        default="step", metadata={"choices": ("step", "rstate"), "omit_default": True}
    )
    """``step``: a choice and an update at every primitive step (Algorithm 1 as written);
    ``rstate``: an r-action is held until the r-state changes, one update per r-transition
    (:class:`~pyrelrl.learn.agents.HeldDecisions`). With a model-based algorithm the model
    counts r-transitions too, the traces' steps merged into decisions the same way."""
    decision_reward: float = field(default=0.0, metadata={"omit_default": True})
    """``decisions = "rstate"`` only: reward added to every decision (the r-MDP's step cost;
    e.g. -1 with the environment's own per-step reward set to 0)."""


@dataclass(frozen=True)
class TrainingConfig:
    """The RL phase."""

    episodes: int = field(default=1000, metadata={"min": 0})
    checkpoint_every: int = field(default=100, metadata={"min": 1})
    eval_every: int = field(default=0, metadata={"min": 0})
    """Greedy evaluation every N episodes (0: none), recorded in ``evaluations.jsonl``."""
    eval_episodes: int = field(default=100, metadata={"min": 1})
    avoid_revisits: bool = False
    """Never choose an instance that leads back to a state of the episode while another is on
    offer (domains whose environments can tell, e.g. KRK)."""
    teacher: bool = False
    """The domain's teacher answers during training wherever no r-action applies (a new
    r-action is induced) instead of the episode ending."""
    max_steps: int = field(default=100_000, metadata={"min": 1})
    no_action_reward: float = -10.0
    """Reward of a kind left without an applicable r-action."""
    no_action: str = field(
        default="end", metadata={"choices": ("end", "continue"), "omit_default": True}
    )
    """What follows a kind left without an applicable r-action: ``end`` the episode, or
    ``continue`` with that kind repeating its last primitive action until an r-action applies
    again (its learner's episode ends there with ``no_action_reward`` and starts afresh)."""


@dataclass(frozen=True)
class PlanningConfig:
    """The model-based algorithms' keys (``[learning] algorithm`` in MODEL_BASED). Left out
    of ``config.toml`` and of the digest while every key has its default and no kind plans,
    so that configurations written before it existed keep their digests."""

    demonstrations: bool = True
    """The model starts from the experts' traces (counted as the pipeline reads them)."""
    updates: int = field(default=100, metadata={"min": 0})
    """dyna, prioritized_sweeping: backups after every episode."""
    initial_updates: int = field(default=1000, metadata={"min": 0})
    """dyna, prioritized_sweeping: backups on the traces' model before the first episode
    (value_iteration solves it)."""
    alpha: float = field(default=1.0, metadata={"min": 0.0, "max": 1.0})
    """Step of a planning backup towards its expected target (1: the backup itself)."""
    theta: float = field(default=1e-3, metadata={"min": 0.0})
    """prioritized_sweeping: the smallest priority queued."""
    solve_every: int = field(default=1, metadata={"min": 1})
    """value_iteration: episodes between two solutions of the model."""
    tolerance: float = field(default=1e-6, metadata={"min": 0.0})
    """value_iteration: stop when no Q-value moves more than this in a sweep."""
    max_sweeps: int = field(default=1000, metadata={"min": 1})
    prior: float = field(default=0.0, metadata={"min": 0.0})
    """Pseudo-visits of every pair towards ``q_init``: a backup of a pair taken n times is
    ``(n * target + prior * q_init) / (n + prior)`` (0: the estimated model as it is)."""
    unseen: str = field(default="q_init", metadata={"choices": ("q_init", "min")})
    """Pairs on offer but never taken: keep the Q-table's value (``q_init``), or ``min``,
    the lowest modelled value (trust the model: offline, from traces alone)."""


@dataclass(frozen=True)
class SeedingConfig:
    """How Q starts: a strategy by name with its own keys, then optional bonuses."""

    strategy: str = "none"
    params: Any = None
    """The strategy's own section (its keys sit beside ``strategy`` in the TOML)."""
    post_bonus: dict[str, dict[str, float]] = field(default_factory=dict)
    """``{post feature: {value: delta}}``: added to the seeded Q of every pair whose
    r-action's postcondition requires that value (e.g. favour box-shrinking KRK moves)."""


_CORE = {
    "r_actions": RActionsConfig,
    "learning": LearningConfig,
    "training": TrainingConfig,
    "planning": PlanningConfig,
}
_TOP = {"domain": str, "name": str, "description": str, "seed": int}


@dataclass(frozen=True)
class RunConfig:
    """A whole, validated training configuration."""

    domain: str
    name: str = "run"
    description: str = ""
    seed: int = 0
    r_actions: RActionsConfig = RActionsConfig()
    seeding: SeedingConfig = SeedingConfig()
    learning: LearningConfig = LearningConfig()
    agents: dict[str, dict[str, Any]] = field(default_factory=dict)
    training: TrainingConfig = TrainingConfig()
    planning: PlanningConfig = PlanningConfig()
    sections: dict[str, Any] = field(default_factory=dict)
    """The domain's own sections (e.g. ``environment``), each a dataclass instance."""
    path: Path | None = field(default=None, compare=False)
    """The file it was read from (relative paths in it are relative to its folder)."""

    def section(self, name: str) -> Any:
        """One of the domain's sections."""
        return self.sections[name]

    def learning_for(self, kind: str) -> LearningConfig:
        """``[learning]`` with the ``[agents.<kind>]`` overrides applied."""
        return dataclasses.replace(self.learning, **self.agents.get(kind, {}))

    def plans(self) -> bool:
        """Whether some kind's algorithm plans on the estimated r-MDP (MODEL_BASED)."""
        algorithms = [self.learning.algorithm, *(a.get("algorithm") for a in self.agents.values())]
        return any(a in MODEL_BASED for a in algorithms)

    def resolve(self, ref: str) -> Path:
        """A path named in the config, relative to the config file's folder."""
        p = Path(ref)
        if not p.is_absolute() and self.path is not None:
            p = self.path.parent / p
        return p

    def to_table(self) -> dict[str, Any]:
        """The configuration as TOML data (what ``config.toml`` holds)."""
        out: dict[str, Any] = {k: getattr(self, k) for k in _TOP}
        out["r_actions"] = to_table(self.r_actions)
        seeding: dict[str, Any] = {"strategy": self.seeding.strategy}
        if self.seeding.params is not None:
            seeding.update(to_table(self.seeding.params))
        if self.seeding.post_bonus:
            seeding["post_bonus"] = to_table(self.seeding.post_bonus)
        out["seeding"] = seeding
        out["learning"] = to_table(self.learning)
        if self.agents:
            out["agents"] = to_table(self.agents)
        out["training"] = to_table(self.training)
        if self.planning != PlanningConfig() or self.plans():
            out["planning"] = to_table(self.planning)
        for name, section in self.sections.items():
            if getattr(section, "omitted_at_defaults", False) and section == type(section)():
                continue  # a later addition: older configurations keep their digests
            out[name] = to_table(section)
        return out

    def to_toml(self) -> str:
        return to_toml(self.to_table(), f"pyrelrl training configuration ({self.domain})")

    def digest(self) -> str:
        """SHA-256 of everything that changes what a run computes (checkpoint interval,
        name and description excluded): a checkpoint of another digest is not resumed."""
        return hashlib.sha256(_canonical(_hashed(self.to_table())).encode()).hexdigest()

    def differences(self, other: RunConfig) -> list[str]:
        """The dotted keys whose values differ (only those the digest covers)."""
        return sorted(_diff(_hashed(self.to_table()), _hashed(other.to_table()), ()))


def _hashed(table: dict[str, Any]) -> dict[str, Any]:
    table = {k: v for k, v in table.items() if k not in ("name", "description")}
    table["training"] = {k: v for k, v in table["training"].items() if k != "checkpoint_every"}
    return table


def _canonical(data: Any) -> str:
    return json.dumps(data, sort_keys=True, separators=(",", ":"))


def _diff(a: Any, b: Any, key: tuple[str, ...]) -> Iterable[str]:
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            yield from _diff(a.get(k), b.get(k), key + (k,))
    elif _canonical(a) != _canonical(b):
        yield dotted(key)


@dataclass(frozen=True)
class Schema:
    """What a domain adds to the configuration: its sections and its seeding strategies'
    parameter sections (``{name: dataclass}``)."""

    sections: Mapping[str, type] = field(default_factory=dict)
    strategies: Mapping[str, type | None] = field(default_factory=dict)


def parse_config(data: Mapping[str, Any], schema: Schema, src: Source | None = None) -> RunConfig:
    """Validate decoded TOML ``data`` against the core sections and ``schema``."""
    src = src or Source()
    known = set(_TOP) | set(_CORE) | {"seeding", "agents"} | set(schema.sections)
    for k in data:
        if k not in known:
            raise src.error(f"unknown key '{k}' (known: {', '.join(sorted(known))})", (k,))
    if "domain" not in data:
        raise src.error("missing key 'domain'")
    top: dict[str, Any] = {}
    for k, tp in _TOP.items():
        if k in data:
            v = data[k]
            if not isinstance(v, tp) or isinstance(v, bool):
                raise src.error(
                    f"key '{k}' must be {'a string' if tp is str else 'an integer'}", (k,)
                )
            top[k] = v
    cores: dict[str, Any] = {
        k: build(cls, _table(data, k, src), src, (k,)) for k, cls in _CORE.items()
    }
    agents = _agents(_table(data, "agents", src), src)
    seeding = _seeding(_table(data, "seeding", src), schema, src)
    sections: dict[str, Any] = {
        k: build(cls, _table(data, k, src), src, (k,)) for k, cls in schema.sections.items()
    }
    return RunConfig(
        **top, **cores, agents=agents, seeding=seeding, sections=sections, path=src.path
    )


def _table(data: Mapping[str, Any], key: str, src: Source) -> Mapping[str, Any]:
    value = data.get(key, {})
    if not isinstance(value, Mapping):
        raise src.error(f"key '{key}' must be a table", (key,))
    return value


def _agents(table: Mapping[str, Any], src: Source) -> dict[str, dict[str, Any]]:
    out = {}
    for kind, overrides in table.items():
        if not isinstance(overrides, Mapping):
            raise src.error(f"key 'agents.{kind}' must be a table", ("agents", kind))
        # Validate the overrides as a whole LearningConfig, keep only what was given.
        full = build(LearningConfig, overrides, src, ("agents", kind))
        out[kind] = {k: getattr(full, k) for k in overrides}
    return out


def _seeding(table: Mapping[str, Any], schema: Schema, src: Source) -> SeedingConfig:
    strategies = {**BUILTIN_STRATEGIES, **schema.strategies}
    name = table.get("strategy", "none")
    if name not in strategies:
        raise src.error(
            f"key 'seeding.strategy' must be one of {', '.join(sorted(strategies))}, not {name!r}",
            ("seeding", "strategy"),
        )
    bonus_table = table.get("post_bonus", {})
    bonus = _post_bonus(bonus_table, src)
    rest = {k: v for k, v in table.items() if k not in ("strategy", "post_bonus")}
    cls = strategies[name]
    if cls is None:
        if rest:
            k = next(iter(rest))
            raise src.error(
                f"unknown key 'seeding.{k}' (strategy {name!r} takes none)", ("seeding", k)
            )
        return SeedingConfig(name, None, bonus)
    return SeedingConfig(name, build(cls, rest, src, ("seeding",)), bonus)


def _post_bonus(table: Any, src: Source) -> dict[str, dict[str, float]]:
    key = ("seeding", "post_bonus")
    if not isinstance(table, Mapping):
        raise src.error("key 'seeding.post_bonus' must be a table", key)
    out: dict[str, dict[str, float]] = {}
    for feature, values in table.items():
        if not isinstance(values, Mapping):
            raise src.error(f"key 'seeding.post_bonus.{feature}' must be a table", key + (feature,))
        row = {}
        for value, delta in values.items():
            if not isinstance(delta, int | float) or isinstance(delta, bool):
                raise src.error(
                    f"key 'seeding.post_bonus.{feature}.{value}' must be a number",
                    key + (feature, value),
                )
            row[str(value)] = float(delta)
        out[str(feature)] = row
    return out


# -- reading and overriding --------------------------------------------------------------


def parse_override(text: str) -> tuple[tuple[str, ...], Any]:
    """``section.key=value`` (the value in TOML syntax; a bare word is a string)."""
    key, sep, raw = text.partition("=")
    key = key.strip()
    if not sep or not key:
        raise ConfigError(f"--set expects section.key=value, not {text!r}")
    try:
        value = tomllib.loads(f"v = {raw.strip()}")["v"]
    except tomllib.TOMLDecodeError:
        value = raw.strip()
    return tuple(p.strip() for p in key.split(".")), value


def apply_overrides(data: dict[str, Any], overrides: Iterable[tuple[tuple[str, ...], Any]]) -> None:
    """Set each dotted key of ``overrides`` in the decoded TOML ``data`` (in place)."""
    for key, value in overrides:
        table = data
        for part in key[:-1]:
            nxt = table.setdefault(part, {})
            if not isinstance(nxt, dict):
                raise ConfigError(f"--set {dotted(key)}: '{part}' is not a table")
            table = nxt
        table[key[-1]] = value


def load_config(
    path: str | Path,
    schema_for: Callable[[str], Schema],
    overrides: Iterable[tuple[tuple[str, ...], Any]] = (),
) -> RunConfig:
    """Read and validate a training TOML file; ``schema_for(domain)`` gives the domain's
    sections (from the registry), ``overrides`` are applied before validation."""
    path = Path(path)
    data = read_toml(path, "training config")
    apply_overrides(data, overrides)
    src = Source(path, Locator(path.read_text(encoding="utf-8")))
    domain = data.get("domain")
    if not isinstance(domain, str):
        raise src.error(
            "missing key 'domain' (a string: the registered domain's name)", ("domain",)
        )
    return parse_config(data, schema_for(domain), src)


def config_from_table(
    data: Mapping[str, Any], schema: Schema, path: Path | None = None
) -> RunConfig:
    """Validate TOML data that did not come from a file (defaults, tests, a checkpoint)."""
    return parse_config(data, schema, Source(path))
