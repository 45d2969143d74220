# The two set-up commands are `make run` and `make test` (README). Each creates .venv when
# it is missing and installs what it needs; a stamp file re-installs only when
# pyproject.toml changes.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
RUN_ARGS ?=

.PHONY: run test lint bench generate golden clean

# The replay page's tests drive Debian's Chromium headless (Playwright, pointed at this
# binary; no browser is downloaded). Installed with apt where it is missing (as root, or
# through sudo); a machine without apt has to provide /usr/bin/chromium itself.
CHROMIUM := /usr/bin/chromium
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

# After installing, compile and cache the numba kernels once (python -m gutree.warmup),
# so that the first run does not pay the compilation in every worker at once.
$(VENV)/.installed-run: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e .
	$(BIN)/python -m gutree.warmup
	touch $@

$(VENV)/.installed-test: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e ".[test,ray,dev]"
	$(BIN)/python -m gutree.warmup
	touch $@ $(VENV)/.installed-run

run: $(VENV)/.installed-run
	$(BIN)/gutree reproduce $(RUN_ARGS)

$(CHROMIUM):
	@command -v apt-get >/dev/null || { echo "make: $(CHROMIUM) is missing and apt-get is not here: install Chromium for the browser tests" >&2; exit 1; }
	$(SUDO) apt-get update -qq
	$(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium

test: $(VENV)/.installed-test $(CHROMIUM)
	$(BIN)/python -m pytest -n 2 --durations=15

lint: $(VENV)/.installed-test
	$(BIN)/ruff check .
	$(BIN)/ruff format --check src tests benchmarks examples
	$(BIN)/mypy

# Rewrite what is made from the parameter registry as text: the type stub of its fields and
# the parameter tables of docs/ (a test fails while they are stale; docs/extending.md).
generate: $(VENV)/.installed-test
	$(BIN)/python -m gutree.domain.explore.registry.generate

# Rewrite the golden records (only in a commit that changes a rule or a value on purpose;
# `golden ARGS=--add` writes only the cases missing from them).
golden: $(VENV)/.installed-test
	PYTHONPATH=tests $(BIN)/python -m helpers.golden $(ARGS)

bench: $(VENV)/.installed-test $(CHROMIUM)
	for b in benchmarks/bench_*.py; do $(BIN)/python $$b || exit 1; done

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache
