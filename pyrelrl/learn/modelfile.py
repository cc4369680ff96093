"""``model.pl``: the estimated r-MDP of a policy or run folder, as facts of the domain module.

::

    r_transition(Kind, RState, Id, NextRState, Count)
    r_reward(Kind, RState, Id, Sum, Count)
    r_offered(Kind, RState, Ids)

Counts only, no state terms: the file stays small and says nothing a policy folder does not
already imply. ``load.pl`` consults it when present, after which
``relrl:r_transition_probability/6`` and ``relrl:explain/4`` answer from it; Python reads it
back with :func:`read_model` without consulting it (so that models of several folders never
mix in one engine).
"""

from __future__ import annotations

from pathlib import Path

from pyrelrl.engine import Prolog, Var, qualified, t, to_key
from pyrelrl.errors import ConfigError
from pyrelrl.fileio import atomic_write_text
from pyrelrl.learn.model import KindModel, RModel, iter_facts

MODEL_FILE = "model.pl"


def model_text(prolog: Prolog, module: str, model: RModel) -> str:
    """The consultable text of ``model`` for domain ``module``."""
    res = prolog.query_once(
        qualified("relrl", t("model_facts_text", module, list(iter_facts(model)), Var("T")))
    )
    assert res is not None
    sizes = ", ".join(
        f"{k}: {len(m.decision_states())} r-states, {len(m.counts)} pairs, {m.transitions()} steps"
        for k, m in sorted(model.kinds.items())
    )
    sources = "".join(f"%    {s}\n" for s in model.sources) or "%    (none recorded)\n"
    header = (
        f"%  The estimated r-MDP of domain module {module} ({sizes}), counted by pyrelrl from:\n"
        f"{sources}"
        "%  r_transition(Kind, RState, Id, NextRState, Count), r_reward(Kind, RState, Id, Sum,\n"
        "%  Count), r_offered(Kind, RState, Ids); [terminal(Outcome)] is how an episode ended.\n"
        "%  After load.pl: relrl:r_transition_probability(Module, Kind, RState, Id, Next, P),\n"
        "%  relrl:explain(Module, Kind, State, Why).\n"
    )
    return header + str(res["T"])


def write_model(prolog: Prolog, module: str, model: RModel, folder: str | Path) -> Path:
    """Write ``folder/model.pl`` atomically; returns its path."""
    path = Path(folder) / MODEL_FILE
    atomic_write_text(path, model_text(prolog, module, model))
    return path


def read_model(prolog: Prolog, path: str | Path) -> RModel:
    """The model of a ``model.pl`` file (a :class:`ConfigError` naming it when unreadable)."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError("no model file", path)
    res = prolog.query_once(qualified("relrl", t("model_file_facts", str(path), Var("F"))))
    if res is None:
        raise ConfigError("unreadable model file", path)
    model = RModel(sources=_sources(path))
    for fact in res["F"]:
        args = [to_key(a) for a in fact.args]
        m: KindModel = model.kind(str(args[0]))
        if fact.name == "r_offered":
            m.offer(args[1], [int(i) for i in args[2]])
        elif fact.name == "r_reward":
            i = m.intern(args[1])
            m.rewards[i, int(args[2])] = [float(args[3]), int(args[4])]
            m.offered.setdefault(i, set()).add(int(args[2]))
        else:
            i, j = m.intern(args[1]), m.intern(args[3])
            m.counts.setdefault((i, int(args[2])), {})[j] = int(args[4])
    return model


def _sources(path: Path) -> list[str]:
    # The header's indented comment lines (model_text writes them) name the sources.
    out = []
    with path.open(encoding="utf-8") as f:
        next(f, None)
        for line in f:
            if not line.startswith("%    "):
                break
            out.append(line[5:].strip())
    return out
