# Two entry points on a fresh clone: `make serve` and `make test`. Each creates .venv when it is missing;
# `make test` also installs the Debian packages and starts the PostgreSQL server the tests need.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet --group test --group docs -e '.[postgres,dask,notebook,mujoco,logs]'
	touch $(STAMP)

.PHONY: serve test bench reproduce
serve: $(STAMP)
	@echo "The first run on this machine compiles each controller's loop on its first job (about 5 s each, cached after)."
	$(BIN)/wmrlab db upgrade
	$(BIN)/wmrlab serve

# The whole suite on every core (pytest-xdist: each test file one unit, tests/conftest.py), then the ten slowest.
TEST_WORKERS ?= auto
test: $(STAMP)
	bash scripts/test-environment.sh $(BIN)/python -m pytest -n $(TEST_WORKERS) --dist loadgroup --durations=10

bench: $(STAMP)
	$(BIN)/wmrlab bench

reproduce: $(STAMP)
	$(BIN)/wmrlab reproduce
