"""``pyrelrl repl``: a real swipl toplevel, driven through a pty; every domain's example
queries run (with its shipped policy they succeed, on the rules alone they raise nothing)."""

from __future__ import annotations

import os
import pty
import select
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

from examples.gridworld.gridworld import SPEC as GRID
from pyrelrl import registry
from pyrelrl.errors import ConfigError
from pyrelrl.repl import banner, load_files

ROOT = Path(__file__).resolve().parent.parent
BLOCKS_POLICY = ROOT / "domains" / "blocks" / "policies" / "default"

# Runs each query given after -- once and prints true, false or error: the queries travel as
# argv strings, read as terms by Prolog, never spliced into this goal.
RUNNER = (
    "current_prolog_flag(argv, Qs), "
    "forall(member(Q, Qs), "
    "( term_string(G, Q), "
    "  catch(( call(G) -> R = true ; R = false ), E, ( print_message(error, E), R = error )), "
    "  writeln(R) ))"
)


def run_queries(files: list[Path], queries: list[str]) -> list[str]:
    out = subprocess.run(
        [shutil.which("swipl") or "swipl", "-q", "-g", RUNNER, "-t", "halt"]
        + [str(f) for f in files]
        + ["--", *queries],
        capture_output=True,
        text=True,
        timeout=300,
        check=True,
    )
    return out.stdout.split()


@pytest.mark.parametrize("name", ["krk", "blocks", "flight", "robot", "gridworld"])
def test_every_domains_example_queries_run(name: str):
    spec = GRID if name == "gridworld" else registry.get(name)
    queries = spec.example_queries()
    assert len(queries) == 3
    policy = spec.default_policy()
    if policy is not None:
        assert run_queries(load_files(spec, policy), queries) == ["true"] * 3
    # On the rules alone a domain without hand-written r-actions has nothing to offer, so
    # best_action/5 may fail; nothing may raise.
    alone = run_queries(load_files(spec, None), queries)
    assert len(alone) == 3 and "error" not in alone


def test_a_policy_of_another_domain_is_refused():
    with pytest.raises(ConfigError, match="a policy of domain 'blocks', not 'krk'"):
        load_files(registry.get("krk"), BLOCKS_POLICY)


def test_the_banner_lists_the_examples():
    spec = registry.get("blocks")
    text = banner(spec, None)
    assert "no policy" in text
    for q in spec.example_queries():
        assert f"?- {q}" in text


class Toplevel:
    """``python -m pyrelrl repl ...`` on a pty: what a user at a terminal sees."""

    def __init__(self, *argv: str) -> None:
        self.master, slave = pty.openpty()
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "pyrelrl", "repl", *argv],
            stdin=slave,
            stdout=slave,
            stderr=slave,
            cwd=ROOT,
            close_fds=True,
        )
        os.close(slave)
        self.seen = ""

    def expect(self, text: str, since: int = 0, timeout: float = 120.0) -> str:
        """Read until ``text`` has appeared after position ``since``; all read so far."""
        end = time.monotonic() + timeout
        while text not in self.seen[since:]:
            left = end - time.monotonic()
            if left <= 0:
                raise AssertionError(f"no {text!r} within {timeout} s; saw:\n{self.seen}")
            ready, _, _ = select.select([self.master], [], [], left)
            if ready:
                try:
                    chunk = os.read(self.master, 4096)
                except OSError:  # the child closed the pty
                    chunk = b""
                if not chunk:
                    raise AssertionError(f"the repl ended before {text!r}; saw:\n{self.seen}")
                self.seen += chunk.decode("utf-8", "replace").replace("\r\n", "\n")
        return self.seen

    def send(self, line: str) -> None:
        os.write(self.master, (line + "\n").encode())

    def close(self) -> int:
        try:
            return self.proc.wait(timeout=60)
        finally:
            os.close(self.master)


@pytest.mark.parametrize(
    ("argv", "query", "answer"),
    [
        (
            ["blocks", "--policy", str(BLOCKS_POLICY)],
            "S = blocks([table, 1, table, 3]), relrl:best_action(blocks, stack, S, Id, Moves).",
            "Moves = [move(4, table)]",
        ),
        (
            ["blocks"],
            "relrl:rstate(blocks, stack, blocks([table, 1, table, 3]), RS).",
            "RS = [next(covered), target(clear), tower(started)]",
        ),
    ],
)
def test_repl_answers_a_query_on_a_terminal_and_halts(argv, query, answer):
    repl = Toplevel(*argv)
    try:
        shown = repl.expect("(halt. or Ctrl-D leaves)")
        assert "Try:" in shown and "relrl:best_action(blocks, stack, S, Id, Moves)." in shown
        repl.expect("?- ", since=len(shown))  # swipl's own prompt, after the examples
        repl.send(query)
        repl.expect(answer)
        repl.send("halt.")
    finally:
        code = repl.close()
    assert code == 0
