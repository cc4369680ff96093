"""The wheel carries prolog/ and domains/: an installed pyrelrl works from any directory.

The wheel is installed with its core dependencies only (numpy, janus-swi, pyswip): KRK and the
Blocks World work, flight and robot are listed but a one-line error names their extras.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import textwrap
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
KRK_TABLE = "pyrelrl/_data/domains/krk/policies/default/qtable.json"

SCRIPT = textwrap.dedent("""
    import importlib.util
    import sys
    import pyrelrl
    from pyrelrl.engine import Term, get_prolog
    from pyrelrl.learn import Domain
    from pyrelrl.paths import domain_dir, prolog_dir

    assert "site-packages" in pyrelrl.__file__, pyrelrl.__file__
    assert (prolog_dir() / "relrl.pl").is_file()
    assert (domain_dir("flight") / "missions").is_dir()
    for extra in ("jsbsim", "pymunk"):
        assert importlib.util.find_spec(extra) is None, extra + " is installed"
    import pyrelrl.flight.spec, pyrelrl.robot.spec  # the specs import without their extras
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


@pytest.fixture(scope="module")
def installed(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """A wheel of the checkout installed into a fresh virtualenv without any extra."""
    tmp = tmp_path_factory.mktemp("wheel")
    # Built from a copy of the files git knows (tracked or not ignored): the checkout's own
    # build/ folder is shared with other builds and keeps modules deleted from the tree.
    source = tmp / "source"
    listed = subprocess.run(
        ["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
        cwd=ROOT,
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    for name in filter(None, listed.split("\0")):
        if (ROOT / name).is_file():
            (source / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, source / name)
    wheels = tmp / "wheels"
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(wheels), str(source)],
        check=True,
        capture_output=True,
    )
    wheel = next(wheels.glob("pyrelrl-*.whl"))
    venv = tmp / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    subprocess.run(
        [str(venv / "bin" / "python"), "-m", "pip", "install", "-q", str(wheel)],
        check=True,
        capture_output=True,
    )
    elsewhere = tmp / "elsewhere"
    elsewhere.mkdir()
    (elsewhere / "rules.pl").write_text(RULES)
    return {"wheel": wheel, "bin": venv / "bin", "cwd": elsewhere}


def _run(installed: dict[str, Path], *argv: str, check: bool = True) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH",)}
    return subprocess.run(
        [str(installed["bin"] / argv[0]), *argv[1:]],
        cwd=installed["cwd"],
        env=env,
        check=check,
        capture_output=True,
        text=True,
        timeout=600,
    )


def test_wheel_installs_and_runs_from_another_directory(installed):
    out = _run(installed, "python", "-c", SCRIPT, "rules.pl")
    assert out.stdout.splitlines() == [
        "janus ((size(big),), {1: ['go']})",
        "pyswip ((size(big),), {1: ['go']})",
    ]
    cli = _run(installed, "pyrelrl", "--help")
    assert "check" in cli.stdout and "demo" in cli.stdout
    assert _run(installed, "python", "-m", "pyrelrl", "--version").stdout.strip() == (
        "pyrelrl 0.1.0"
    )


def test_wheel_carries_exactly_the_modules_of_the_tree(installed):
    names = zipfile.ZipFile(installed["wheel"]).namelist()
    modules = {n for n in names if n.endswith(".py") and not n.startswith("pyrelrl/_data/")}
    assert modules == {str(p.relative_to(ROOT)) for p in (ROOT / "pyrelrl").glob("**/*.py")}


def test_shipped_krk_policy_is_gzipped_in_the_wheel_and_plays(installed):
    names = set(zipfile.ZipFile(installed["wheel"]).namelist())
    assert KRK_TABLE + ".gz" in names and KRK_TABLE not in names
    # small tables stay plain
    assert "pyrelrl/_data/domains/blocks/policies/default/qtable.json" in names
    out = _run(installed, "pyrelrl", "eval", "krk", "--episodes", "3", "--quiet")
    figures = json.loads(out.stdout)
    assert figures["policy"].endswith("_data/domains/krk/policies/default")
    assert figures["mate_rate"] == 1.0


def test_core_only_install_lists_every_domain_and_runs_blocks(installed):
    listed = _run(installed, "pyrelrl", "domains").stdout
    for name in ("blocks", "flight", "krk", "robot"):
        assert f"{name}: " in listed
    out = _run(installed, "pyrelrl", "eval", "blocks", "--episodes", "5", "--quiet")
    assert json.loads(out.stdout)["success"] == 1.0


@pytest.mark.parametrize(
    ("argv", "extra"),
    [
        (("train", "flight", "--out", "run_flight", "--quiet"), "flight"),
        (("eval", "robot", "--episodes", "1", "--quiet"), "robot"),
    ],
)
def test_a_missing_extra_is_a_one_line_error_naming_it(installed, argv, extra):
    out = _run(installed, "pyrelrl", *argv, check=False)
    assert out.returncode == 2
    assert out.stderr.strip().splitlines() == [
        f"pyrelrl: error: the {extra} domain needs {'jsbsim' if extra == 'flight' else 'pymunk'}"
        f", which is not installed: pip install 'pyrelrl[{extra}]'"
    ]
    assert not (installed["cwd"] / "run_flight").exists()


def test_version_is_the_installed_distributions(capsys):
    import importlib.metadata

    from pyrelrl.cli import main

    with pytest.raises(SystemExit) as info:
        main(["--version"])
    assert info.value.code == 0
    assert capsys.readouterr().out.strip() == f"pyrelrl {importlib.metadata.version('pyrelrl')}"


def test_a_gzipped_q_table_reads_as_the_plain_one(tmp_path: Path):
    import gzip

    from pyrelrl.errors import ConfigError
    from pyrelrl.learn.policy import load_tables, read_meta

    shipped = ROOT / "domains" / "blocks" / "policies" / "default"
    folder = tmp_path / "policy"
    shutil.copytree(shipped, folder)
    plain = folder / "qtable.json"
    (folder / "qtable.json.gz").write_bytes(gzip.compress(plain.read_bytes()))
    plain.unlink()
    read_meta(folder)
    tables = load_tables(folder)
    assert {k: q.to_json() for k, q in tables.items()} == {
        k: q.to_json() for k, q in load_tables(shipped).items()
    }
    (folder / "qtable.json.gz").write_bytes(b"\x1f\x8b not gzip")
    with pytest.raises(ConfigError, match="qtable.json.gz: unreadable Q-table"):
        load_tables(folder)
    (folder / "qtable.json.gz").unlink()
    with pytest.raises(ConfigError, match="the policy folder lacks qtable.json"):
        read_meta(folder)
