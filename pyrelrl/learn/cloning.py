"""Behavioural cloning of r-actions from expert traces (chapter Algorithm 2)."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

from pyrelrl.learn.domain import Domain
from pyrelrl.progress import Progress


@dataclass(frozen=True)
class Frame:
    """One frame of a trace: the ground state term and the expert's action per kind."""

    state: Any
    actions: Mapping[str, Any]
    source: str = ""
    index: int = 0
    expert: str = ""
    label: str = ""
    """Provenance written beside induced clauses (default: "<source> frame <index>")."""

    def provenance(self) -> str:
        if self.label:
            return self.label
        return f"{self.source} frame {self.index}" if self.source else ""


@dataclass
class CloningReport:
    """How many frames were read and r-actions induced, per kind."""

    frames: int = 0
    induced: dict[str, int] = field(default_factory=dict)
    covered: dict[str, int] = field(default_factory=dict)

    def total(self) -> int:
        return sum(self.induced.values())


def clone(
    domain: Domain,
    frames: Iterable[Frame],
    *,
    kinds: Iterable[str] | None = None,
    progress: bool = False,
    total: int | None = None,
) -> CloningReport:
    """Induce an r-action for every frame whose action no existing r-action covers.

    Incremental by construction: calling it again with more traces only adds r-actions.
    """
    wanted = set(kinds) if kinds is not None else None
    report = CloningReport()
    bar = Progress(total, "cloning", enabled=progress)
    with domain.batch():
        _clone_frames(domain, frames, wanted, report, bar)
    bar.close()
    return report


def _clone_frames(
    domain: Domain,
    frames: Iterable[Frame],
    wanted: set[str] | None,
    report: CloningReport,
    bar: Progress,
) -> None:
    for frame in frames:
        report.frames += 1
        for kind, action in frame.actions.items():
            if wanted is not None and kind not in wanted:
                continue
            where = frame.provenance()
            result = domain.induce(kind, frame.state, action, where)
            counter = report.induced if result.new else report.covered
            counter[kind] = counter.get(kind, 0) + 1
            report.induced.setdefault(kind, 0)
        bar.update(1, induced=report.total())
