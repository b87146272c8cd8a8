#!/usr/bin/env bash
# Every dependency at the lowest version pyproject.toml allows, in a venv of its own, with wmrlab installed from
# this checkout as a wheel would be (not editable), then a smoke subset of the tests against it: simulate,
# reproduce, tune, db upgrade, serve with one job and its Server-Sent
# Events, the Python API. A lower bound that does not hold fails here. Usage: scripts/test-lowest-versions.sh [PYTHON] (default python3).
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON="${1:-python3}"
VENV="${WMRLAB_LOWEST_VENV:-.venv-lowest}"

"$PYTHON" -m venv --clear "$VENV"
"$VENV/bin/pip" install --quiet --upgrade pip
"$VENV/bin/python" scripts/lowest_constraints.py notebook > "$VENV/lowest-constraints.txt"
echo "lowest versions:" $(cat "$VENV/lowest-constraints.txt")
# The constraints pin wmrlab's own dependencies; their dependencies and the test runner resolve as pip likes.
"$VENV/bin/pip" install --quiet -c "$VENV/lowest-constraints.txt" '.[notebook]' 'pytest>=8.0'
"$VENV/bin/pip" check
"$VENV/bin/pip" freeze --quiet > "$VENV/installed.txt"

# From a directory without the checkout on sys.path the package is the installed one (no marker file there).
"$VENV/bin/python" -c 'import wmrlab.paths as p, sys; sys.exit(p.checkout_root() is not None)'
exec "$VENV/bin/python" -m pytest -x -q -p no:cacheprovider \
    tests/cli/test_simulate.py tests/cli/test_reproduce.py tests/cli/test_tune.py tests/cli/test_conventions.py \
    tests/cli/test_presets.py tests/db/test_migrate.py tests/api/test_jobs_routes.py tests/api/test_docs_routes.py \
    tests/lab tests/tuning/test_tpe_batch.py -k 'not postgresql'
