"""Parallel trials, crash-proof: every trial's result is its own atomically written file.

A sweep is a list of trials (JSON-able dicts with a unique ``"id"``) and a trial function
given as ``"package.module:function"``; the function takes the trial dict and returns a
JSON-able result. Workers are separate processes started with ``spawn``, so each owns its
own SWI-Prolog engine and no Prolog call ever runs on a thread. A trial counts once it has a
result file that stores exactly its trial dict; a worker that dies (killed, out of memory)
only loses its unfinished trials, which are run again; a trial whose settings changed since
its result was stored is run again and its file overwritten; a result is never counted twice
because each trial id has its own file.
"""

from __future__ import annotations

import hashlib
import importlib
import json
import multiprocessing as mp
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path
from typing import Any

from pyrelrl.fileio import atomic_write_text
from pyrelrl.progress import Progress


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


def _run_one(target: str, trial: dict[str, Any], folder: str) -> str:
    result = _resolve(target)(trial)
    atomic_write_text(
        _result_path(Path(folder), trial["id"]),
        json.dumps({"trial": trial, "result": result}, sort_keys=True),
    )
    return str(trial["id"])


def run_sweep(
    target: str,
    trials: Sequence[dict[str, Any]],
    folder: str | Path,
    *,
    workers: int = 2,
    max_restarts: int = 5,
    progress: bool = True,
    backend: str = "processes",
) -> dict[str, Any]:
    """Run every trial without a result of its current settings in ``folder``; return
    {id: result} for all.

    ``backend="ray"`` sends the trials to a Ray cluster (``pip install pyrelrl[sweep]``)
    instead of local processes; results land in the same files either way.
    """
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
                _run_ray(target, pending, folder, bar)
            else:
                _run_processes(target, pending, folder, workers, bar)
        except BrokenProcessPool:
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


def _run_ray(target: str, pending: list[dict[str, Any]], folder: Path, bar: Progress) -> None:
    try:
        import ray
    except ModuleNotFoundError:
        raise RuntimeError("the ray backend needs `pip install pyrelrl[sweep]`") from None
    if not ray.is_initialized():
        ray.init(ignore_reinit_error=True, log_to_driver=False)
    remote = ray.remote(max_retries=3)(_run_one)
    refs = [remote.remote(target, t, str(folder)) for t in pending]
    while refs:
        done, refs = ray.wait(refs, num_returns=1)
        ray.get(done)
        bar.update(1)
