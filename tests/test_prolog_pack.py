"""library(relrl) as a SWI-Prolog pack: its plunit tests pass, pack_install of the pack's
files gives :- use_module(library(relrl)) in a plain swipl (without setting up Python), and
make pldoc writes HTML from the %! comments."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

import pyrelrl

ROOT = Path(__file__).resolve().parent.parent
SWIPL = shutil.which("swipl") or "swipl"


def swipl(*argv: str, cwd: Path = ROOT, home: Path | None = None) -> subprocess.CompletedProcess:
    env = dict(os.environ)
    if home is not None:
        env["HOME"] = str(home)  # whatever pack_install might write goes here, not ~
    return subprocess.run(
        [SWIPL, *argv], cwd=cwd, env=env, capture_output=True, text=True, timeout=300
    )


def test_plunit_tests_of_relrl_pass():
    out = swipl("-g", "run_tests", "-t", "halt", "prolog/relrl.plt")
    assert out.returncode == 0, out.stderr
    passed = re.search(r"All (\d+) tests passed", out.stderr)
    assert passed and int(passed.group(1)) >= 30, out.stderr


def test_pack_version_is_the_packages():
    text = (ROOT / "pack.pl").read_text()
    assert re.search(r"^name\(relrl\)\.$", text, re.M)
    assert re.search(r"^version\('([^']+)'\)\.$", text, re.M).group(1) == pyrelrl.__version__


def test_pack_install_gives_library_relrl(tmp_path: Path):
    # The pack's files as a release would carry them; a link install of the checkout itself
    # would write the builder's status.db and buildenv.sh into it.
    source = tmp_path / "relrl"
    source.mkdir()
    for name in ("pack.pl", "Makefile"):
        shutil.copy(ROOT / name, source / name)
    shutil.copytree(ROOT / "prolog", source / "prolog")
    packs, home = tmp_path / "packs", tmp_path / "home"
    home.mkdir()
    install = swipl(
        "-g",
        "current_prolog_flag(argv, [Src, Dir]), uri_file_name(URL, Src), "
        "pack_install(URL, [interactive(false), register(false), pack_directory(Dir)])",
        "-t",
        "halt",
        "--",
        str(source),
        str(packs),
        cwd=tmp_path,
        home=home,
    )
    assert install.returncode == 0, install.stderr
    # the builder ran make (a no-op), make check (the plunit tests) and make install
    assert re.search(r"All \d+ tests passed", install.stderr), install.stderr
    assert not (source / ".venv").exists() and not (packs / "relrl" / ".venv").exists()
    assert list(home.iterdir()) == []
    use = swipl(
        "-q",
        "-g",
        "current_prolog_flag(argv, [Dir]), attach_packs(Dir, []), "
        "use_module(library(relrl)), module_property(relrl, file(F)), writeln(F), "
        "pack_property(relrl, version(V)), writeln(V), "
        "last_resorts(relrl, L), writeln(L)",
        "-t",
        "halt",
        "--",
        str(packs),
        cwd=tmp_path,
        home=home,
    )
    assert use.returncode == 0, use.stderr
    assert use.stdout.splitlines() == [
        str(packs / "relrl" / "prolog" / "relrl.pl"),
        pyrelrl.__version__,
        "[]",
    ]


def test_make_pldoc_writes_html_of_the_mode_comments(tmp_path: Path):
    out = tmp_path / "pldoc"
    make = subprocess.run(
        ["make", "-s", "pldoc", f"PLDOC_DIR={out}"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert make.returncode == 0, make.stderr
    html = (out / "relrl.html").read_text()
    # best_action/5's mode line and the first words of its comment
    assert "(+Domain, +Kind, +State, -Id, -Actions)" in html
    assert "The policy's choice in <var>State</var>" in html
    assert (out / "index.html").is_file() and (out / "pyrelrl_bridge.html").is_file()
