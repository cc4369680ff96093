"""Parallel trials, crash-proof: every trial's result is its own atomically written file.

A sweep is a list of trials (JSON-able dicts with a unique ``"id"``) and a trial function
given as ``"package.module:function"``; the function takes the trial dict and returns a
JSON-able result. Workers are separate processes started with ``spawn``, so each owns its
own SWI-Prolog engine and no Prolog call ever runs on a thread. A trial counts once it has a
result file that stores exactly its trial dict; a worker that dies (killed, out of memory)
only loses its unfinished trials, which are run again; a trial whose settings changed since
its result was stored is run again and its file overwritten; a result is never counted twice
because each trial id has its own file.

With ``backend="ray"`` the trials run as Ray tasks, in Ray's worker processes (each imports
the trial function and makes its own engine on its main thread), locally or on a cluster
given by ``address``; a task returns its result and the driver writes the result file, so
the nodes need no shared disk. See docs/cluster.md.
"""

from __future__ import annotations

import hashlib
import importlib
import json
import multiprocessing as mp
import tempfile
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path
from typing import Any

from pyrelrl.errors import ConfigError
from pyrelrl.fileio import atomic_write_text
from pyrelrl.progress import Progress

BACKENDS = ("processes", "ray")
TEXT_FILES = (".json", ".jsonl", ".pl", ".toml", ".md", ".csv", ".txt")


def _resolve(target: str) -> Callable[[dict[str, Any]], Any]:
    module, _, name = target.partition(":")
    fn: Callable[[dict[str, Any]], Any] = getattr(importlib.import_module(module), name)
    return fn


def _result_path(folder: Path, trial_id: str) -> Path:
    """The result file of one trial id: a readable prefix plus a hash of the exact id."""
    exact = str(trial_id)
    # The sanitized prefix alone maps "a/b" and "a_b" to one name; the hash keeps them apart.
    safe = "".join(c if c.isalnum() or c in "-_." else "_" for c in exact)[:80]
    digest = hashlib.sha256(exact.encode("utf-8")).hexdigest()[:16]
    return folder / f"trial-{safe}-{digest}.json"


def _canonical(trial: Any) -> str:
    # Compared as JSON text, so tuples vs lists or int vs str keys (lost in the file) agree.
    return json.dumps(trial, sort_keys=True)


def _stored_result(folder: Path, trial: dict[str, Any]) -> tuple[bool, Any]:
    """(True, result) if ``folder`` holds a result of exactly this trial, else (False, None)."""
    try:
        record = json.loads(_result_path(folder, trial["id"]).read_text())
    except (OSError, ValueError):
        return False, None  # missing or unreadable: run the trial (again)
    if not isinstance(record, dict) or "result" not in record:
        return False, None
    if _canonical(record.get("trial")) != _canonical(trial):
        return False, None  # stored under other settings: stale
    return True, record["result"]


def _is_done(folder: Path, trial: dict[str, Any]) -> bool:
    return _stored_result(folder, trial)[0]


def _compute(target: str, trial: dict[str, Any]) -> Any:
    """A trial's result, computed in the worker process."""
    return _resolve(target)(trial)


def _store(folder: Path, trial: dict[str, Any], result: Any) -> None:
    """Write one trial's result file (atomically: a crash leaves the old file or none)."""
    atomic_write_text(
        _result_path(folder, trial["id"]),
        json.dumps({"trial": trial, "result": result}, sort_keys=True),
    )


def _run_one(target: str, trial: dict[str, Any], folder: str) -> str:
    # The processes backend's workers share the driver's disk, so they write the file.
    _store(Path(folder), trial, _compute(target, trial))
    return str(trial["id"])


class _WorkerLost(Exception):
    """A Ray worker died for good on some trials; they are run again."""


def check_backend(backend: str, address: str | None) -> None:
    """Refuse an unknown backend, and a cluster address for anything but Ray."""
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {BACKENDS}, not {backend!r}")
    if address is not None and backend != "ray":
        raise ConfigError("--address (a Ray cluster) needs --backend ray")


def run_sweep(
    target: str,
    trials: Sequence[dict[str, Any]],
    folder: str | Path,
    *,
    workers: int = 2,
    max_restarts: int = 5,
    progress: bool = True,
    backend: str = "processes",
    address: str | None = None,
) -> dict[str, Any]:
    """Run every trial without a result of its current settings in ``folder``; return
    {id: result} for all.

    ``backend="ray"`` sends the trials to Ray (``pip install pyrelrl[sweep]``) instead of
    local processes: the cluster at ``address`` (``ray.init(address=...)``, e.g.
    ``"auto"`` or ``"HEAD:6379"``), or without one a local Ray of ``workers`` CPUs (an
    already initialised Ray is used as it is). Results land in the same files either way.
    """
    check_backend(backend, address)
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    ids = [str(t["id"]) for t in trials]
    if len(set(ids)) != len(ids):
        raise ValueError("trial ids must be unique")
    bar = Progress(len(trials), "trials", enabled=progress)
    bar.update(sum(_is_done(folder, t) for t in trials))
    for _attempt in range(max_restarts + 1):
        pending = [t for t in trials if not _is_done(folder, t)]
        if not pending:
            break
        try:
            if backend == "ray":
                _run_ray(target, pending, folder, workers, address, bar)
            else:
                _run_processes(target, pending, folder, workers, bar)
        except (BrokenProcessPool, _WorkerLost):
            continue  # a worker died: the trials without a result file run again
    bar.close()
    results: dict[str, Any] = {}
    missing: list[str] = []
    for t in trials:
        done, result = _stored_result(folder, t)
        if done:
            results[str(t["id"])] = result
        else:
            missing.append(str(t["id"]))
    if missing:
        raise RuntimeError(
            f"{len(missing)} trials did not finish after {max_restarts} restarts: {missing[:5]}"
        )
    return results


def _run_processes(
    target: str, pending: list[dict[str, Any]], folder: Path, workers: int, bar: Progress
) -> None:
    with ProcessPoolExecutor(max_workers=workers, mp_context=mp.get_context("spawn")) as pool:
        futures = [pool.submit(_run_one, target, t, str(folder)) for t in pending]
        for fut in as_completed(futures):
            fut.result()
            bar.update(1)


def _run_ray(
    target: str,
    pending: list[dict[str, Any]],
    folder: Path,
    workers: int,
    address: str | None,
    bar: Progress,
) -> None:
    try:
        import ray
        from ray.exceptions import NodeDiedError, OutOfMemoryError, WorkerCrashedError
    except ModuleNotFoundError:
        raise RuntimeError(
            "the ray backend needs Ray: pip install 'pyrelrl[sweep]' (or pip install ray)"
        ) from None
    if not ray.is_initialized():
        if address is None:
            ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
        else:
            ray.init(address=address, log_to_driver=False)
    # Ray runs a task on the main thread of a worker process, so the trial's Prolog engine
    # is that process's own; max_retries reruns a task whose worker died (not a trial error).
    remote = ray.remote(max_retries=3)(_compute)
    refs = {remote.remote(target, t): t for t in pending}
    waiting = list(refs)
    lost = 0
    while waiting:
        done, waiting = ray.wait(waiting, num_returns=1)
        try:
            result = ray.get(done[0])
        except (WorkerCrashedError, NodeDiedError, OutOfMemoryError):
            lost += 1  # its worker died and the retries are used up: the next round reruns it
            continue
        # The driver writes the file: a result travels back with the task, so the nodes
        # need no shared disk.
        _store(folder, refs[done[0]], result)
        bar.update(1)
    if lost:
        raise _WorkerLost(f"{lost} trials lost their worker")


def train_trial(trial: dict[str, Any]) -> dict[str, Any]:
    """A sweep trial that is one training run (``pyrelrl train``): ``trial["config"]`` (a
    TOML path, the same on every node) with ``trial["overrides"]`` (``section.key=value``).

    The run folder is on the worker's disk (``trial["scratch"]``, default the temp folder),
    named after the exact trial, and resumed from its checkpoint when the trial runs there
    again; the result carries the summary and the run folder's text files (not its
    figures), which the driver then holds (write them out with :func:`write_run_files`).
    """
    from pyrelrl.learn.pipeline import train_from_file

    scratch = Path(trial.get("scratch") or tempfile.gettempdir()) / "pyrelrl-sweep-runs"
    digest = hashlib.sha256(_canonical(trial).encode("utf-8")).hexdigest()[:16]
    out = scratch / f"{_result_path(scratch, trial['id']).stem}-{digest}"
    summary = train_from_file(
        trial["config"], out, overrides=trial.get("overrides", ()), resume=True, progress=False
    )
    if summary.policy is not None:
        summary.policy.close()
    # Text only: the figures (PNG) a domain may draw at the end are not sent.
    files = {p.name: p.read_text() for p in sorted(out.iterdir()) if p.suffix in TEXT_FILES}
    return {
        "training": summary.training,
        "prepare": summary.prepare,
        "files": files,
        "origin": str(out.resolve()),
    }


def write_run_files(result: dict[str, Any], folder: str | Path) -> Path:
    """Write the run folder files of a :func:`train_trial` result into ``folder``, the
    policy's paths to its rules rebased from where the worker trained it."""
    from pyrelrl.learn.export import relocated

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    for name, text in relocated(result["files"], result["origin"], folder).items():
        atomic_write_text(folder / Path(name).name, text)
    return folder
