# make run       : set up .venv with the runtime only on first use, then size the embedded reference vehicle
# make test      : set up .venv with the test extras on first use, then run the default test tier (fast)
# make test-slow : the slow tier alone (pre-commit try-repo, Dask cluster, headless Chromium, long fuzz, git CI scenarios)
# make test-all  : both tiers in one run
# make mutate    : mutation testing of the physics and statistics (mutmut; minutes to hours, not part of CI)
# make mutate-sample : a seeded sample of it, stratified per file, with the estimated kill rate (about an hour)
# make bench     : the benchmarks and accuracy studies (minutes; not part of the tests)
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
RUNTIME_STAMP := $(VENV)/.runtime

# The tests write bytecode even where the environment asks Python not to (PYTHONDONTWRITEBYTECODE):
# otherwise pytest rewrites every test module and each Python process of the suite compiles the
# package again, seconds of CPU per run.
PYTEST := PYTHONDONTWRITEBYTECODE= $(BIN)/python -m pytest

.PHONY: run test test-slow test-all mutate mutate-sample mutate-results lint bench clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(RUNTIME_STAMP): pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e .
	touch $(RUNTIME_STAMP)

$(STAMP): pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $(STAMP)

run: $(RUNTIME_STAMP)
	$(BIN)/asc size

test: $(STAMP)
	$(PYTEST)

test-slow: $(STAMP)
	$(PYTEST) -m slow

test-all: $(STAMP)
	$(PYTEST) -m "slow or not slow"

# What `make mutate` mutates: the files (globs) of [tool.mutmut] only_mutate in pyproject.toml.
# MUTANTS narrows one run to mutant names (module globs), e.g.
#   make mutate MUTANTS='asc_sizing.engine.holding.* asc_sizing.gear.*'
# Results stay in mutants/ between runs (a second run resumes); `make mutate-results` lists them.
MUTANTS ?=
mutate: $(STAMP)
	PYTHONDONTWRITEBYTECODE= $(BIN)/mutmut run $(MUTANTS)
	$(BIN)/mutmut results

# A seeded sample of the scope, stratified per file (benchmarks/mutation_sample.py; docs/mutation.md):
# one worker under nice, then the per-file table and the estimated kill rate of the whole scope.
mutate-sample: $(STAMP)
	$(BIN)/python benchmarks/mutation_sample.py run
	$(BIN)/python benchmarks/mutation_sample.py report

mutate-results: $(STAMP)
	$(BIN)/mutmut results

lint: $(STAMP)
	$(BIN)/ruff check . && $(BIN)/ruff format --check .

bench: $(STAMP)
	$(BIN)/python benchmarks/model_bench.py
	$(BIN)/python benchmarks/bench_identification.py
	$(BIN)/python benchmarks/motor_study.py
	$(BIN)/python benchmarks/design_bench.py
	$(BIN)/python benchmarks/drive_bench.py
	$(BIN)/python benchmarks/drive_study.py
	$(BIN)/python benchmarks/report_bench.py
	$(BIN)/python benchmarks/bench_data.py
	$(BIN)/python benchmarks/speed_rows.py
	$(BIN)/python benchmarks/refusal_bench.py

clean:
	rm -rf $(VENV) build *.egg-info mutants
