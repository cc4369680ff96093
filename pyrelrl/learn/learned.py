"""The ``.pl`` file of a domain's induced r-actions: one comment + clause entry per
r-action, rewritten atomically on every change, consultable and diffable."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

from pyrelrl.fileio import atomic_write_text


@dataclass
class LearnedFile:
    """The ``.pl`` file that collects induced r-actions, rewritten atomically on every change."""

    path: Path
    module: str
    entries: list[str] = field(default_factory=list)
    _deferred: int = 0
    _dirty: bool = False

    def header(self) -> str:
        m = self.module
        return (
            f"%  r-actions induced by pyrelrl for domain module {m}.\n"
            f"%  Consult after the domain's rules.pl; each clause is an ordinary r-action.\n"
            f":- multifile {m}:r_action/4, {m}:r_action/5.\n"
            f":- dynamic {m}:r_action/4, {m}:r_action/5.\n\n"
        )

    def add(self, comment: str, clause_text: str) -> None:
        self.entries.append(f"% {comment}\n{clause_text}")
        self.save()

    def text(self) -> str:
        """The whole file as it is written."""
        return self.header() + "\n".join(self.entries)

    def save(self) -> None:
        if self._deferred:
            self._dirty = True
            return
        atomic_write_text(self.path, self.text())
        self._dirty = False

    @contextmanager
    def batch(self) -> Iterator[None]:
        """Write once at the end (also on error or Ctrl-C) instead of after every clause:
        cloning thousands of frames would otherwise rewrite the file thousands of times."""
        self._deferred += 1
        try:
            yield
        finally:
            self._deferred -= 1
            if not self._deferred and self._dirty:
                self.save()


def entries_of(path: Path) -> list[str]:
    """Split an existing learned file back into its comment + clause entries, each ending in
    a newline as :meth:`LearnedFile.add` made it (so that saving again changes nothing)."""
    text = path.read_text(encoding="utf-8")
    body = text.split("\n\n", 1)[1] if "\n\n" in text else ""
    entries: list[str] = []
    for chunk in body.split("\n% "):
        chunk = chunk.strip("\n")
        if chunk:
            entries.append((chunk if chunk.startswith("% ") else "% " + chunk) + "\n")
    return entries
