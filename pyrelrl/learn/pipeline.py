"""The one learning pipeline: demonstrations -> cloning -> exploration -> seeding -> RL ->
evaluation -> export, for every domain, from one validated configuration.

The domain contributes only what is its own (see :class:`pyrelrl.registry.DomainSpec`):
its environment, experts, teacher, extra seeding strategies, evaluation and artefacts.
Everything else (the episode loop, schedules, checkpoints, exact resume, the run folder,
the policy export) is here and in the modules it calls.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pyrelrl.engine import Prolog
from pyrelrl.errors import ConfigError
from pyrelrl.learn.agents import Agent, HeldDecisions, make_agent
from pyrelrl.learn.cloning import clone
from pyrelrl.learn.config import MODEL_BASED, RunConfig
from pyrelrl.learn.domain import Domain
from pyrelrl.learn.estimate import add_demonstrations
from pyrelrl.learn.exploration import explore
from pyrelrl.learn.export import export_policy
from pyrelrl.learn.loop import RelationalEnv
from pyrelrl.learn.modelbased import Planner, PlanningAgent
from pyrelrl.learn.modelfile import write_model
from pyrelrl.learn.policy import Policy
from pyrelrl.learn.qtable import QTable
from pyrelrl.learn.runs import RowListener, RunFolder
from pyrelrl.learn.seeding import BUILTIN, Demonstrations, SeedingStrategy, add_post_bonus
from pyrelrl.learn.train import Schedule, TrainResult, decay, train
from pyrelrl.registry import DomainSpec


@dataclass
class RunContext:
    """What a domain's :meth:`~pyrelrl.registry.DomainSpec.finish` gets to see."""

    spec: DomainSpec
    config: RunConfig
    domain: Domain
    policy: Policy
    out: Path
    result: TrainResult
    demonstrations: Demonstrations | None = None
    progress: bool = False


@dataclass
class RunSummary:
    """What a pipeline run did (also in the exported ``policy.json``)."""

    out: Path
    prepare: dict[str, Any]
    training: dict[str, Any]
    evaluations: list[dict[str, Any]] = field(default_factory=list)
    domain_report: dict[str, Any] = field(default_factory=dict)
    policy: Policy | None = None


def make_strategy(spec: DomainSpec, config: RunConfig) -> SeedingStrategy | None:
    """The configured seeding strategy (None for ``none``)."""
    name = config.seeding.strategy
    if name == "none":
        return None
    if name in BUILTIN and name not in spec.strategies:
        strategy: SeedingStrategy = BUILTIN[name](config.seeding.params)
        return strategy
    return spec.seeding_strategy(name, config.seeding.params, config)


def needs_demonstrations(spec: DomainSpec, config: RunConfig) -> bool:
    """Cloning, a seeding strategy or the model of a planning learner reads the experts'
    traces."""
    return (
        config.r_actions.source == "bc"
        or config.seeding.strategy != "none"
        or (config.plans() and config.planning.demonstrations)
    )


def prepare(
    spec: DomainSpec,
    config: RunConfig,
    domain: Domain,
    kinds: tuple[str, ...],
    out: Path,
    *,
    progress: bool,
) -> tuple[dict[str, QTable], dict[str, Any], Demonstrations | None]:
    """Everything before RL: r-actions (cloned, explored, all, or the rules' own), the extra
    rules, and the seeded Q-tables. Returns (tables, report, demonstrations)."""
    t0 = time.monotonic()
    ra = config.r_actions
    report: dict[str, Any] = {}
    demos = None
    if needs_demonstrations(spec, config):
        demos = spec.demonstrations(config, out, progress=progress)
        report["demonstrations"] = demos.summary()
    if ra.source == "bc":
        assert demos is not None
        rep = clone(domain, demos.frames, kinds=kinds, progress=progress, total=len(demos.frames))
        report["cloning"] = {"frames": rep.frames, "induced": rep.induced, "covered": rep.covered}
    elif ra.source == "all":
        report["all_r_actions"] = {k: domain.all_r_actions(k) for k in kinds}
    if ra.exploration:
        env = spec.exploration_env(config)
        teacher = spec.teacher(env, config)
        if teacher is None:
            raise ConfigError(f"r_actions.exploration needs a teacher; {spec.name} has none")
        ex = explore(
            env,
            domain,
            teacher,
            seed=config.seed,
            patience=ra.patience,
            max_episodes=ra.max_exploration_episodes,
            max_steps=config.training.max_steps,
            progress=progress,
            held=kinds if ra.exploration_decisions == "rstate" else (),
        )
        report["exploration"] = {
            "episodes": ex.episodes,
            "converged": ex.converged,
            "induced": ex.induced,
            "per_episode": ex.per_episode,
        }
    for extra in ra.extra:
        domain.consult_extra(spec.folder() / extra)
    report["r_actions"] = {k: len(domain.r_action_ids(k)) for k in kinds}
    tables = {k: QTable(config.learning_for(k).q_init) for k in kinds}
    strategy = make_strategy(spec, config)
    if strategy is not None:
        report["seeding"] = {
            "strategy": config.seeding.strategy,
            "oracle": bool(strategy.oracle),
            **strategy(domain, tables, demos or Demonstrations()),
        }
    if config.seeding.post_bonus:
        report["post_bonus"] = add_post_bonus(domain, tables, config.seeding.post_bonus)
    report["seconds"] = round(time.monotonic() - t0, 2)
    return tables, report, demos


def make_agents(config: RunConfig, tables: dict[str, QTable]) -> dict[str, Agent]:
    """One learner per kind, from ``[learning]`` and its ``[agents.<kind>]`` overrides."""
    agents: dict[str, Agent] = {}
    for kind, q in tables.items():
        lc = config.learning_for(kind)
        hyper = {"alpha": lc.alpha, "gamma": lc.gamma, "epsilon": lc.epsilon}
        if lc.algorithm == "qlambda":
            hyper["lam"] = lc.lam
        if lc.algorithm in MODEL_BASED:
            agents[kind] = PlanningAgent(q=q, alpha=lc.alpha, gamma=lc.gamma, epsilon=lc.epsilon)
        else:
            agents[kind] = make_agent(lc.algorithm, q, **hyper)
        if lc.decisions == "rstate":
            agents[kind] = HeldDecisions(agents[kind], lc.decision_reward)
    return agents


def make_planner(spec: DomainSpec, config: RunConfig, agents: dict[str, Agent]) -> Planner | None:
    """The model and planning of the kinds whose algorithm is model-based (None if none)."""
    algorithms = {
        k: config.learning_for(k).algorithm
        for k in agents
        if config.learning_for(k).algorithm in MODEL_BASED
    }
    if not algorithms:
        return None
    # A held learner's inner agent is the one that sees (and tapes) r-transitions.
    planning = {
        k: a.inner if isinstance(a, HeldDecisions) else a
        for k, a in agents.items()
        if k in algorithms
    }
    assert all(isinstance(a, PlanningAgent) for a in planning.values())
    return Planner(
        planning,  # type: ignore[arg-type]
        algorithms,
        {k: config.learning_for(k).gamma for k in algorithms},
        config.planning,
        config.seed,
        spec.terminal_outcome,
    )


def make_schedules(config: RunConfig, kinds: tuple[str, ...]) -> dict[str, Schedule]:
    """(alpha, epsilon) per episode for the kinds whose learning rates decay."""
    n = config.training.episodes
    out: dict[str, Schedule] = {}
    for kind in kinds:
        lc = config.learning_for(kind)
        if lc.alpha_power == 0 and lc.epsilon_power == 0:
            continue
        alpha = decay(lc.alpha, lc.alpha_floor, lc.alpha_power, n)
        eps = decay(lc.epsilon, lc.epsilon_floor, lc.epsilon_power, n)
        out[kind] = lambda ep, a=alpha, e=eps: (a(ep), e(ep))  # type: ignore[misc]
    return out


def run(
    spec: DomainSpec,
    config: RunConfig,
    out: str | Path,
    *,
    resume: bool = False,
    progress: bool = True,
    prolog: Prolog | None = None,
    stop_at: int | None = None,
    cache_size: int = 0,
    on_row: RowListener | None = None,
) -> RunSummary:
    """Train ``config`` into the run folder ``out`` and export the policy there.

    With ``resume`` the newest checkpoint of the same configuration is continued (exactly:
    the result equals an uninterrupted run's); preparation is not repeated, since the first
    checkpoint is written right after it. ``stop_at`` stops after that episode, as an
    interruption would (the policy is still exported). The summary's ``policy`` is open on
    the domain module: close it (or use it in a ``with``) before another Domain is made.
    ``on_row(file, row)`` sees every row appended to the run folder's metrics files.
    """
    if config.domain != spec.name:
        raise ConfigError(f"the configuration is for domain {config.domain!r}, not {spec.name!r}")
    out = Path(out)
    env = spec.make_env(config)  # the domain's own checks come before anything is written
    folder = RunFolder(out, config, on_row=on_row)
    state = folder.begin(resume=resume)
    learned = folder.learned if state is not None else folder.fresh_learned()
    domain = spec.make_domain(prolog=prolog, learned=learned, cache_size=cache_size)
    try:
        return _run(spec, config, env, domain, folder, state, progress, stop_at)
    except BaseException:
        domain.close()
        raise
    finally:
        folder.close()


def _run(
    spec: DomainSpec,
    config: RunConfig,
    env: RelationalEnv,
    domain: Domain,
    folder: RunFolder,
    state: dict[str, Any] | None,
    progress: bool,
    stop_at: int | None,
) -> RunSummary:
    kinds = tuple(env.kinds)
    demos = None
    if state is None:
        tables, prep, demos = prepare(spec, config, domain, kinds, folder.folder, progress=progress)
        agents = make_agents(config, tables)
        planner = make_planner(spec, config, agents)
        if planner is not None:
            if demos is not None and config.planning.demonstrations:
                held = {
                    k: config.learning_for(k).decision_reward
                    for k in planner.algorithms
                    if config.learning_for(k).decisions == "rstate"
                }
                skipped = add_demonstrations(
                    domain, demos, list(planner.algorithms), planner.model, held=held
                )
                prep["model_skipped"] = skipped
            prep["planning"] = planner.start()
        extra = {"prepare": prep}
        folder.save(_snapshot(domain, agents, config.seed, extra, planner))
    else:
        for extra_rules in config.r_actions.extra:
            # Restored learned clauses come back with the extra rules consulted after them.
            domain.consult_extra(spec.folder() / extra_rules)
        agents = make_agents(config, {k: QTable(config.learning_for(k).q_init) for k in kinds})
        planner = make_planner(spec, config, agents)
        extra = {}
    t = config.training
    teacher = spec.teacher(env, config) if t.teacher else None
    if t.teacher and teacher is None:
        raise ConfigError(f"training.teacher needs a teacher; domain {spec.name} has none")

    def evaluate(done: int) -> dict[str, Any]:
        policy = Policy(domain, {k: a.q for k, a in agents.items()})
        return spec.evaluate(
            policy, config, episodes=t.eval_episodes, seed=config.seed + 1, progress=False
        )

    metric = None
    if spec.success_key is not None:
        key = spec.success_key
        metric = lambda row: float(row.get(key, 0.0))  # noqa: E731
    t0 = time.monotonic()
    result = train(
        env,
        domain,
        agents,
        episodes=t.episodes,
        seed=config.seed,
        run=folder,
        checkpoint_every=t.checkpoint_every,
        resume=state is not None,
        progress=progress,
        max_steps=t.max_steps,
        no_action_reward=t.no_action_reward,
        no_action=t.no_action,
        teacher=teacher,
        avoid_revisits=t.avoid_revisits,
        schedules=make_schedules(config, kinds),
        evaluate=evaluate,
        eval_every=t.eval_every,
        metric=metric,
        label=f"training {spec.name} {config.name}",
        stop_at=stop_at,
        extra=extra,
        hook=planner,
    )
    seconds = time.monotonic() - t0
    prep = result.extra.get("prepare", {})
    new_rows = result.history[result.resumed_from :]
    steps = sum(int(r["steps"]) for r in new_rows)
    training = {
        "episodes": len(result.history),
        "resumed_from": result.resumed_from,
        "seconds": round(seconds, 2),
        "steps": steps,
        "steps_per_second": round(steps / seconds, 1) if seconds > 0 else None,
        "induced_by_teacher": sum(int(r.get("induced", 0)) for r in result.history),
    }
    policy = Policy(domain, {k: a.q for k, a in agents.items()})
    ctx = RunContext(spec, config, domain, policy, folder.folder, result, demos, progress)
    domain_report = spec.finish(ctx)
    meta = {
        "name": config.name,
        "description": config.description,
        "seed": config.seed,
        "oracle_in_learner": bool(prep.get("seeding", {}).get("oracle", False)),
        "prepare": prep,
        "training": training,
        "evaluations": result.evaluations[-1:] if result.evaluations else [],
        **({"report": domain_report} if domain_report else {}),
    }
    if planner is not None:
        write_model(domain.prolog, domain.module, planner.model, folder.folder)
        meta["planning"] = planner.report()
    export_policy(domain, policy.tables, folder.folder, config=config, meta=meta)
    return RunSummary(folder.folder, prep, training, result.evaluations, domain_report, policy)


def _snapshot(
    domain: Domain,
    agents: dict[str, Agent],
    seed: int,
    extra: dict[str, Any],
    planner: Planner | None,
) -> dict[str, Any]:
    from pyrelrl.learn.train import snapshot

    return snapshot(0, seed, domain, agents, extra, planner)


def train_from_file(
    config_path: str | Path,
    out: str | Path,
    *,
    overrides: Sequence[str] = (),
    **kwargs: Any,
) -> RunSummary:
    """``pyrelrl train``: read the TOML (``overrides`` as ``section.key=value``) and run."""
    from pyrelrl import registry
    from pyrelrl.learn.config import load_config, parse_override

    config = load_config(
        config_path,
        lambda name: registry.get(name).schema(),
        [parse_override(o) for o in overrides],
    )
    return run(registry.get(config.domain), config, out, **kwargs)


def env_for(spec: DomainSpec, config: RunConfig) -> RelationalEnv:
    """The environment of ``config`` (for evaluations outside a run)."""
    return spec.make_env(config)
