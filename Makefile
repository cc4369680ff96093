# Two commands do everything on a fresh Debian 12/13 machine with Python 3.11:
#   make demo   set up, then a short end-to-end training and evaluation
#   make test   set up, then the fast test tier (both Prolog backends)
# and two need only SWI-Prolog:
#   make check  the plunit tests of library(relrl) (prolog/relrl.plt)
#   make pldoc  HTML of the Prolog library's %! comments, into $(PLDOC_DIR)
SHELL := /bin/bash
STAMP := .venv/.pyrelrl-setup
RUN := scripts/run
PLDOC_DIR ?= build/pldoc

.PHONY: setup demo test test-slow bench lint clean check pldoc

# pack_install (pack.pl) builds a pack by running make, make check and make install in its
# folder. relrl is plain Prolog: under the pack builder (which sets SWIPL_PACK_VERSION) the
# default goal and install do nothing, so installing the pack never sets up Python, and
# make check runs the plunit tests with the swipl that installs the pack (SWIPL).
ifdef SWIPL_PACK_VERSION
.DEFAULT_GOAL := pack-build
.PHONY: pack-build install
pack-build install:
	@true
PL := "$(SWIPL)"
else
PL := $(RUN) swipl
endif

setup: $(STAMP)

$(STAMP): pyproject.toml setup.py scripts/setup.sh scripts/setup-swipl.sh
	bash scripts/setup.sh
	touch $(STAMP)

demo: setup
	$(RUN) pyrelrl demo

test: setup
	$(RUN) python -m pytest -q

test-slow: setup
	$(RUN) python -m pytest -q -m slow

# The speed benchmarks (about 25 min on 2 cores; JSON in benchmarks/results/, each compared
# against a baseline measured in the same run). peer.py installs gymnasium-jsbsim into a
# throwaway virtualenv of its own.
bench: setup
	$(RUN) python benchmarks/bridge.py --out benchmarks/results/bridge.json
	$(RUN) python benchmarks/peer.py --out benchmarks/results/peer.json
	$(RUN) python benchmarks/robot.py --out benchmarks/results/robot.json
	$(RUN) python benchmarks/krk_speed.py --out benchmarks/results/krk_speed.json
	$(RUN) python benchmarks/sweep.py --out benchmarks/results/sweep.json

check:
	$(PL) -g run_tests -t halt prolog/relrl.plt

pldoc:
	mkdir -p $(PLDOC_DIR)
	$(RUN) swipl -g "use_module(library(pldoc)), use_module(library(doc_files)), \
	  doc_collect(true), use_module(prolog/relrl), use_module(prolog/pyrelrl_bridge), \
	  current_prolog_flag(argv, [Dir]), \
	  doc_save(prolog, [doc_root(Dir), title('relrl: the pyrelrl Prolog library')])" \
	  -t halt -- "$(PLDOC_DIR)"
	@echo "PlDoc HTML in $(PLDOC_DIR)/index.html"

# Packages that mypy checks (strictness in pyproject.toml's [tool.mypy]); add each package here
# once it passes.
MYPY_PACKAGES := pyrelrl/engine pyrelrl/learn pyrelrl/registry.py

lint: setup
	$(RUN) ruff check pyrelrl tests benchmarks examples
	$(RUN) ruff format --check pyrelrl tests benchmarks examples
	$(RUN) mypy $(MYPY_PACKAGES)

clean:
	rm -rf .venv build dist *.egg-info
