"""The domain registry: every domain declares itself once, here or from its own package.

A domain is a :class:`DomainSpec`: its name, rules file, environment factory, experts
(demonstrations and teacher), state sampler, configuration sections, evaluation and default
policy. The command line, ``pyrelrl check``, the demo, the tests and the benchmarks iterate
this registry instead of naming domains. Domains come from, in order:

1. the built-in ones of :data:`BUILTIN`;
2. the entry-point group ``pyrelrl.domains`` of installed packages
   (``[project.entry-points."pyrelrl.domains"] mydomain = "mypackage.spec:SPEC"``);
3. ``PYRELRL_DOMAINS``, a comma-separated list of ``module:ATTR`` or ``path/to/file.py:ATTR``
   references (a quick way to try a domain without packaging it);
4. :func:`register` at run time.
"""

from __future__ import annotations

import importlib
import importlib.metadata
import importlib.util
import os
import re
import sys
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pyrelrl.errors import ConfigError

if TYPE_CHECKING:
    from pyrelrl.engine import Prolog
    from pyrelrl.learn.config import RunConfig, Schema
    from pyrelrl.learn.domain import Domain
    from pyrelrl.learn.loop import RelationalEnv, Teacher
    from pyrelrl.learn.pipeline import RunContext
    from pyrelrl.learn.policy import Policy
    from pyrelrl.learn.seeding import Demonstrations, SeedingStrategy

BUILTIN: dict[str, str] = {
    "krk": "pyrelrl.krk.spec:SPEC",
    "flight": "pyrelrl.flight.spec:SPEC",
    "robot": "pyrelrl.robot.spec:SPEC",
    "blocks": "pyrelrl.blocks.spec:SPEC",
}
ENTRY_POINTS = "pyrelrl.domains"
ENV_VAR = "PYRELRL_DOMAINS"


class DomainSpec:
    """What the core needs to know of a domain; subclass it and override what applies.

    Required: :attr:`name`, :meth:`folder` (or the default ``domains/<name>/``) and
    :meth:`make_env`. Everything else has a working default.
    """

    name: str = ""
    description: str = ""
    rules_file: str = "rules.pl"
    sections: Mapping[str, type] = {}
    """The domain's own configuration tables, e.g. ``{"environment": EnvConfig}``."""
    strategies: Mapping[str, type | None] = {}
    """The domain's own seeding strategies: name -> parameter section (see
    :meth:`seeding_strategy`)."""
    success_key: str | None = None
    """An episode-info field (bool or number) shown in progress bars, e.g. ``"success"``."""

    def folder(self) -> Path:
        """The domain's knowledge folder (rules, configs, shipped policies)."""
        from pyrelrl.paths import domain_dir

        return domain_dir(self.name)

    def rules(self) -> Path:
        return self.folder() / self.rules_file

    def schema(self) -> Schema:
        from pyrelrl.learn.config import Schema

        return Schema(sections=dict(self.sections), strategies=dict(self.strategies))

    def default_config(self) -> Path | None:
        """The configuration ``pyrelrl train DOMAIN`` uses without ``--config``."""
        path = self.folder() / "train.toml"
        return path if path.is_file() else None

    def default_policy(self) -> Path | None:
        """The shipped policy folder commands use without ``--policy``."""
        path = self.folder() / "policies" / "default"
        return path if (path / "policy.json").is_file() else None

    def example_queries(self) -> list[str]:
        """Three goals ``pyrelrl repl`` prints for the SWI-Prolog toplevel, where relrl, the
        rules and (with ``--policy``) a policy are loaded. The default asks about the
        declarations; a domain gives queries on a state term of its own (rstate/4,
        applicable/4, best_action/5 with its default policy's kinds)."""
        module = rules_module(self.rules()) or self.name
        return [
            f"relrl:check_domain({module}, Problems).",
            f"{module}:feature(Kind, Feature).",
            f"relrl:r_action_ids({module}, Kind, Ids).",
        ]

    def make_domain(
        self, *, prolog: Prolog | None = None, learned: Path | None = None, cache_size: int = 0
    ) -> Domain:
        """The rules loaded into Prolog (with ``learned`` as the file of induced clauses)."""
        from pyrelrl.learn.domain import Domain

        return Domain(self.rules(), prolog=prolog, learned=learned, cache_size=cache_size)

    def make_env(self, config: RunConfig) -> RelationalEnv:
        """The environment of a run (its ``kinds`` are the kinds the run learns)."""
        raise NotImplementedError(f"domain {self.name} has no environment")

    def exploration_env(self, config: RunConfig) -> RelationalEnv:
        """The environment of the exploratory episodes (``[r_actions] exploration``): by
        default the run's own; a domain may explore other tasks, since exploration is there
        to meet the r-states of situations the traces did not show."""
        return self.make_env(config)

    def demonstrations(self, config: RunConfig, out: Path, *, progress: bool) -> Demonstrations:
        """The experts' traces for cloning and seeding (recorded into ``out`` if new)."""
        raise ConfigError(
            f"domain {self.name} has no experts: use r_actions.source = 'all' or 'rules' "
            "and seeding.strategy = 'none'"
        )

    def teacher(self, env: RelationalEnv, config: RunConfig) -> Teacher | None:
        """Who answers where no r-action applies (exploration, training with a teacher)."""
        return None

    def seeding_strategy(self, name: str, params: Any, config: RunConfig) -> SeedingStrategy:
        """One of :attr:`strategies`, built from its validated parameters."""
        raise ConfigError(f"domain {self.name} has no seeding strategy {name!r}")

    def sample_states(self, kind: str, n: int, seed: int) -> list[Any] | None:
        """``n`` ground states of ``kind`` for ``pyrelrl check`` (None: no sampler)."""
        return None

    def has_sampler(self) -> bool:
        """Whether :meth:`sample_states` is overridden."""
        return type(self).sample_states is not DomainSpec.sample_states

    def evaluate(
        self, policy: Policy, config: RunConfig, *, episodes: int, seed: int, progress: bool
    ) -> dict[str, Any]:
        """Greedy figures of ``policy`` (periodic evaluation during training and
        ``pyrelrl eval``): by default the means of the episodes' info fields."""
        from pyrelrl.learn.evaluation import evaluate

        env = self.make_env(config)
        t = config.training
        ev = evaluate(
            env,
            policy,
            episodes=episodes,
            seed=seed,
            avoid_revisits=t.avoid_revisits,
            max_steps=t.max_steps,
            progress=progress,
            label=f"evaluating {self.name}",
        )
        return ev.summary()

    def terminal_outcome(self, info: Mapping[str, Any]) -> str:
        """The name of how an episode ended, from its final info: the estimated r-MDP's
        outcome r-state ``[terminal(Name)]``. By default a string ``outcome`` or ``reason``
        field, ``crash``, ``goal`` (``success``) or ``end`` (see
        :func:`pyrelrl.learn.model.outcome_name`)."""
        from pyrelrl.learn.model import outcome_name

        return outcome_name(info)

    def finish(self, ctx: RunContext) -> dict[str, Any]:
        """Domain artefacts written beside the exported policy (plots, LWR registers), or a
        last improvement of ``ctx.policy`` in place before it is exported (KRK's rollouts);
        returns what goes into ``policy.json``."""
        return {}

    def add_commands(self, subparsers: Any) -> None:
        """The domain's own ``pyrelrl <name> ...`` commands (none by default)."""

    def demo(self, out: Path, *, seed: int) -> dict[str, Any] | None:
        """This domain's part of ``make demo`` (a few minutes at most), printing a table of
        ours beside the chapter's figures; None when the domain takes no part."""
        return None


_MODULE_DECLARATION = re.compile(r"^:-\s*module\(\s*([a-z][A-Za-z0-9_]*)\s*,", re.MULTILINE)


def rules_module(rules: Path) -> str | None:
    """The module a rules file declares (a plain atom), read without loading it."""
    try:
        found = _MODULE_DECLARATION.search(rules.read_text(encoding="utf-8"))
    except OSError:
        return None
    return found.group(1) if found else None


_specs: dict[str, DomainSpec] = {}
_lazy: dict[str, str | Callable[[], DomainSpec]] = {}
_loaded = False


def _load_ref(ref: str) -> DomainSpec:
    target, _, attr = ref.rpartition(":")
    if not target or not attr:
        raise ConfigError(f"a domain reference is module:ATTR or file.py:ATTR, not {ref!r}")
    if target.endswith(".py"):
        path = Path(target).resolve()
        if not path.is_file():
            raise ConfigError("domain module file not found", path)
        name = f"pyrelrl_domain_{path.stem}"
        spec = importlib.util.spec_from_file_location(name, path)
        assert spec is not None and spec.loader is not None
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
    else:
        module = importlib.import_module(target)
    value = getattr(module, attr)
    if not isinstance(value, DomainSpec):
        raise ConfigError(f"{ref} is a {type(value).__name__}, not a DomainSpec")
    return value


def _discover() -> None:
    global _loaded
    if _loaded:
        return
    _loaded = True
    for name, target in BUILTIN.items():
        _lazy.setdefault(name, target)
    for ep in importlib.metadata.entry_points(group=ENTRY_POINTS):
        _lazy.setdefault(ep.name, ep.load)
    for ref in filter(None, (r.strip() for r in os.environ.get(ENV_VAR, "").split(","))):
        _lazy.setdefault(ref, ref)


def _materialise(key: str) -> DomainSpec:
    ref = _lazy.pop(key)
    spec = ref() if callable(ref) else _load_ref(ref)
    if not isinstance(spec, DomainSpec):
        raise ConfigError(f"the {ENTRY_POINTS} entry {key} is not a DomainSpec")
    _specs.setdefault(spec.name, spec)
    return spec


def register(spec: DomainSpec) -> DomainSpec:
    """Add (or replace) a domain at run time; returns it."""
    if not spec.name:
        raise ValueError("a DomainSpec needs a name")
    _specs[spec.name] = spec
    return spec


def unregister(name: str) -> None:
    """Remove a domain added by :func:`register` (tests that add one take it out again)."""
    _specs.pop(name, None)


def names() -> list[str]:
    """Every registered domain's name (importing each one's package)."""
    _discover()
    for key in list(_lazy):
        try:
            _materialise(key)
        except ModuleNotFoundError as e:
            # A built-in domain whose package is absent (not written yet) is left out; a
            # module missing inside a present package is an error.
            target = BUILTIN.get(key, "").partition(":")[0]
            if not e.name or not (target == e.name or target.startswith(e.name + ".")):
                raise
    return sorted(_specs)


def known(name: str) -> bool:
    """Whether ``name`` is a registered domain."""
    _discover()
    if name in _specs:
        return True
    if name in _lazy:
        try:
            _materialise(name)
        except ModuleNotFoundError:
            return False
        return name in _specs
    names()
    return name in _specs


def get(name: str) -> DomainSpec:
    """The registered domain ``name``; a :class:`ConfigError` listing the known ones."""
    if not known(name):
        raise ConfigError(f"unknown domain {name!r} (known: {', '.join(names())})")
    return _specs[name]


def for_rules(path: str | Path) -> DomainSpec | None:
    """The registered domain whose rules file is ``path``, if any."""
    target = Path(path).resolve()
    for name in names():
        if _specs[name].rules().resolve() == target:
            return _specs[name]
    return None
