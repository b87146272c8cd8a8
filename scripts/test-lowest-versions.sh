#!/usr/bin/env bash
# Every dependency at the lowest version pyproject.toml allows, in a venv of its own, with wmrlab installed from
# this checkout as a wheel would be (not editable), then a smoke subset of the tests against it: simulate,
# reproduce, tune, db upgrade, serve with one job and its Server-Sent Events, the Python API, robot logs (the
# bags rosbags reads and writes). A lower bound that does not hold fails here.
# Usage: scripts/test-lowest-versions.sh [PYTHON] (default python3).
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON="${1:-python3}"
VENV="${WMRLAB_LOWEST_VENV:-.venv-lowest}"

# The venv is made afresh when what decides its contents (the bounds, this script, the interpreter) changed since
# it was made; otherwise only wmrlab is reinstalled from this checkout.
INPUTS="$(cat pyproject.toml scripts/lowest_constraints.py scripts/test-lowest-versions.sh | sha256sum | cut -c1-16) $("$PYTHON" -V 2>&1)"
if [ "$(cat "$VENV/inputs" 2>/dev/null)" != "$INPUTS" ]; then
    "$PYTHON" -m venv --clear "$VENV"
    "$VENV/bin/pip" install --quiet --upgrade pip
    "$VENV/bin/python" scripts/lowest_constraints.py notebook logs > "$VENV/lowest-constraints.txt"
    echo "lowest versions:" $(cat "$VENV/lowest-constraints.txt")
    # The constraints pin wmrlab's own dependencies; their dependencies and the test runner resolve as pip likes.
    "$VENV/bin/pip" install --quiet -c "$VENV/lowest-constraints.txt" '.[notebook,logs]' 'pytest>=8.0' 'pytest-xdist>=3.5'
    echo "$INPUTS" > "$VENV/inputs"
else
    echo "lowest versions (venv reused, wmrlab reinstalled):" $(cat "$VENV/lowest-constraints.txt")
    "$VENV/bin/pip" install --quiet --no-deps --force-reinstall .
fi
"$VENV/bin/pip" check
"$VENV/bin/pip" freeze --quiet > "$VENV/installed.txt"

# From a directory without the checkout on sys.path the package is the installed one (no marker file there).
"$VENV/bin/python" -c 'import wmrlab.paths as p, sys; sys.exit(p.checkout_root() is not None)'
# A kernel cache of this step's own: its numba is another version, whose cache entries would replace the suite's.
# The loops are compiled once into it before the workers start (tests/conftest.py), then shared by both workers.
export NUMBA_CACHE_DIR="${WMRLAB_LOWEST_NUMBA_CACHE:-$PWD/.cache/numba-lowest}"
export WMRLAB_KERNEL_DIR="$NUMBA_CACHE_DIR/wmrlab-kernels"
# The subset simulates the thesis's three controllers: only theirs are warmed (any other compiles on first call).
export WMRLAB_TEST_CONTROLLERS="${WMRLAB_TEST_CONTROLLERS:-bsc bsc_pid bsc_npid}"
exec "$VENV/bin/python" -m pytest -x -q -p no:cacheprovider -n "${TEST_WORKERS:-auto}" --dist loadgroup --durations=10 \
    tests/cli/test_simulate.py tests/cli/test_reproduce.py tests/cli/test_tune.py tests/cli/test_conventions.py \
    tests/cli/test_presets.py tests/db/test_migrate.py tests/api/test_jobs_routes.py tests/api/test_docs_routes.py \
    tests/lab tests/logs tests/tuning/test_tpe_batch.py -k 'not postgresql'
