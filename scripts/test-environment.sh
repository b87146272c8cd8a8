#!/usr/bin/env bash
# The test environment, then the command given (the test suite): the Debian packages the tests need
# (Chromium for the browser tests, pdflatex with booktabs for the LaTeX exports, a C compiler for the C export,
# PostgreSQL for the second database) are installed when missing, and a PostgreSQL server is started with a test
# role. Installing and starting need root; without it, whatever is missing is named, and the tests that need it
# fail (browser tests) or skip (LaTeX compilation; PostgreSQL and the C compiler outside CI).
set -euo pipefail
cd "$(dirname "$0")/.."

if [ "$(id -u)" != 0 ]; then
    for need in /usr/bin/chromium pdflatex pg_lsclusters cc; do
        command -v "$need" >/dev/null 2>&1 || echo "test environment: $need is missing (install as root: chromium," \
            "texlive-latex-base texlive-latex-recommended, postgresql, gcc)" >&2
    done
    exec "$@"
fi
# Browser tests (tests/e2e) drive Debian's headless Chromium through Playwright; Playwright's own browser
# download cannot work offline, so the system package is installed when it is missing.
if [ ! -x /usr/bin/chromium ]; then
    apt-get update
    DEBIAN_FRONTEND=noninteractive apt-get install -y chromium
fi
# LaTeX export tests (tests/reports) compile tables with pdflatex; booktabs is in texlive-latex-recommended.
if ! command -v pdflatex >/dev/null 2>&1 || ! kpsewhich booktabs.sty >/dev/null 2>&1; then
    apt-get update
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
        texlive-latex-base texlive-latex-recommended
fi
# The C export's tests (tests/runtime) compile the generated C with the system compiler.
if ! command -v cc >/dev/null 2>&1; then
    apt-get update
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends gcc libc6-dev
fi
# PostgreSQL for the storage, job and API tests on the second database (tests/databases.py): Debian's server,
# its cluster started as root, a test role that may create a database per test. WMRLAB_TEST_POSTGRES_URL is
# always set here, so those tests fail rather than skip if the server does not come up.
if ! ls /usr/lib/postgresql/*/bin/postgres >/dev/null 2>&1; then
    apt-get update
    DEBIAN_FRONTEND=noninteractive apt-get install -y postgresql
fi
PG_VERSION="$(ls /usr/lib/postgresql | sort -V | tail -n 1)"
if ! pg_lsclusters -h | awk -v v="$PG_VERSION" '$1 == v && $2 == "main" {found = 1} END {exit !found}'; then
    pg_createcluster "$PG_VERSION" main
fi
PG_PORT="$(pg_lsclusters -h | awk -v v="$PG_VERSION" '$1 == v && $2 == "main" {print $3}')"
pg_ctlcluster "$PG_VERSION" main start 2>/dev/null || true  # "already running" is fine; readiness decides
for _ in $(seq 1 30); do
    pg_isready -q -h 127.0.0.1 -p "$PG_PORT" && break
    sleep 1
done
pg_isready -h 127.0.0.1 -p "$PG_PORT"
runuser -u postgres -- psql -q -v ON_ERROR_STOP=1 -p "$PG_PORT" <<'SQL'
DO $$BEGIN
    IF NOT EXISTS (SELECT FROM pg_roles WHERE rolname = 'wmrlab_test') THEN
        CREATE ROLE wmrlab_test LOGIN CREATEDB PASSWORD 'wmrlab_test';
    END IF;
END$$;
-- Dropping a test database WITH (FORCE) ends every session still connected to it.
GRANT pg_signal_backend TO wmrlab_test;
SELECT 'CREATE DATABASE wmrlab_test OWNER wmrlab_test'
    WHERE NOT EXISTS (SELECT FROM pg_database WHERE datname = 'wmrlab_test') \gexec
SQL
export WMRLAB_TEST_POSTGRES_URL="postgresql+psycopg://wmrlab_test:wmrlab_test@127.0.0.1:${PG_PORT}/wmrlab_test"
exec "$@"
