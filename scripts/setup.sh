#!/usr/bin/env bash
# One-time (idempotent) set-up: system packages, SWI-Prolog >= 9.1.12, the .venv virtualenv
# with pyrelrl installed in editable mode with its extras. Called by `make setup`.
set -euo pipefail
cd "$(dirname "$0")/.."

log() { echo "[setup] $*" >&2; }
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"

pick_python() {
  for p in python3.11 python3; do
    if command -v "$p" >/dev/null 2>&1 &&
       "$p" -c 'import sys; sys.exit(0 if sys.version_info >= (3, 11) else 1)'; then
      echo "$p"; return 0
    fi
  done
  return 1
}

PYTHON=$(pick_python) || { log "Python >= 3.11 is required"; exit 1; }

# janus-swi compiles a C extension: it needs a compiler and the Python headers. A system
# Python needs Debian's venv and headers packages; pyenv and similar builds carry their own.
need=()
"$PYTHON" -c 'import ensurepip, venv' >/dev/null 2>&1 || need+=(python3-venv)
"$PYTHON" -c 'import os, sysconfig, sys
sys.exit(0 if os.path.exists(os.path.join(sysconfig.get_paths()["include"], "Python.h")) else 1)' \
  || need+=(python3-dev)
command -v gcc >/dev/null 2>&1 || need+=(build-essential)
if [ ${#need[@]} -gt 0 ]; then
  log "installing ${need[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${need[@]}"
fi

SWIPL_BIN=$(bash scripts/setup-swipl.sh | tail -n 1)
export PATH="$SWIPL_BIN:$PATH"
log "SWI-Prolog: $(swipl --version)"

if [ ! -x .venv/bin/python ]; then
  log "creating .venv with $PYTHON"
  "$PYTHON" -m venv .venv
fi
echo "$SWIPL_BIN" > .venv/pyrelrl-swipl-bin
log "installing pyrelrl and its extras into .venv"
.venv/bin/python -m pip install --disable-pip-version-check -q --upgrade pip >&2
# The core needs numpy, janus-swi and pyswip; make test and make demo need every domain's
# simulator (the flight and robot extras) and the tools the tests exercise.
.venv/bin/python -m pip install --disable-pip-version-check -q \
  -e ".[dev,plot,teleop,flight,robot,tensorboard,sweep]" >&2
.venv/bin/python -c 'import janus_swi, pyswip, jsbsim, pymunk, numpy, tensorboardX' \
  || { log "the installed packages do not import"; exit 1; }
log "ready"
