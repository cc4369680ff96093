"""The wheel carries prolog/ and domains/: an installed pyrelrl works from any directory."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

SCRIPT = textwrap.dedent("""
    import sys
    import pyrelrl
    from pyrelrl.engine import Term, get_prolog
    from pyrelrl.learn import Domain
    from pyrelrl.paths import domain_dir, prolog_dir

    assert "site-packages" in pyrelrl.__file__, pyrelrl.__file__
    assert (prolog_dir() / "relrl.pl").is_file()
    assert (domain_dir("flight") / "missions").is_dir()
    rules = sys.argv[1]
    for backend in ("janus", "pyswip"):
        d = Domain(rules, prolog=get_prolog(backend))
        d.induce("k", Term("s", 3), "go")
        print(backend, d.rstate_and_actions("k", Term("s", 5)))
        d.close()  # one open Domain per module: the backends share the engine
""")

RULES = textwrap.dedent("""
    :- module(pkgcheck, []).
    :- dynamic r_action/4.
    :- multifile r_action/4.
    feature(k, size).
    size(s(N), V) :- ( N > 2 -> V = big ; V = small ).
""")


def test_wheel_installs_and_runs_from_another_directory(tmp_path: Path):
    wheels = tmp_path / "wheels"
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(wheels), str(ROOT)],
        check=True,
        capture_output=True,
    )
    wheel = next(wheels.glob("pyrelrl-*.whl"))
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    py = venv / "bin" / "python"
    subprocess.run(
        [str(py), "-m", "pip", "install", "-q", "--disable-pip-version-check", str(wheel)],
        check=True,
        capture_output=True,
    )
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    (elsewhere / "rules.pl").write_text(RULES)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH",)}
    out = subprocess.run(
        [str(py), "-c", SCRIPT, "rules.pl"],
        cwd=elsewhere,
        env=env,
        check=True,
        capture_output=True,
        text=True,
    )
    assert out.stdout.splitlines() == [
        "janus ((size(big),), {1: ['go']})",
        "pyswip ((size(big),), {1: ['go']})",
    ]
    cli = subprocess.run(
        [str(venv / "bin" / "pyrelrl"), "--help"],
        cwd=elsewhere,
        env=env,
        capture_output=True,
        text=True,
        check=True,
    )
    assert "check" in cli.stdout and "demo" in cli.stdout
