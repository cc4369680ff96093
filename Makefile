# Two commands do everything on a fresh Debian 12/13 machine with Python 3.11:
#   make demo   set up, then a short end-to-end training and evaluation
#   make test   set up, then the fast test tier (both Prolog backends)
SHELL := /bin/bash
STAMP := .venv/.pyrelrl-setup
RUN := scripts/run

.PHONY: setup demo test test-slow bench lint clean

setup: $(STAMP)

$(STAMP): pyproject.toml scripts/setup.sh scripts/setup-swipl.sh
	bash scripts/setup.sh
	touch $(STAMP)

demo: setup
	$(RUN) pyrelrl demo

test: setup
	$(RUN) python -m pytest -q

test-slow: setup
	$(RUN) python -m pytest -q -m slow

bench: setup
	$(RUN) python benchmarks/bridge.py --out benchmarks/results/bridge.json

# Packages that mypy checks (strictness in pyproject.toml's [tool.mypy]); add each package here
# once it passes.
MYPY_PACKAGES := pyrelrl/engine pyrelrl/learn pyrelrl/registry.py

lint: setup
	$(RUN) ruff check pyrelrl tests benchmarks examples
	$(RUN) ruff format --check pyrelrl tests benchmarks examples
	$(RUN) mypy $(MYPY_PACKAGES)

clean:
	rm -rf .venv build dist *.egg-info
