#!/usr/bin/env bash
# A throwaway PostgreSQL server on 127.0.0.1 for the multi-machine sweep test (tests/test_tune.py).
# Source it, call start_postgres; it exports TEST_POSTGRES_URL and stops the server on exit.
# Where the server cannot be installed or started it says so, and that test skips.

start_postgres() {
    local bin
    bin=$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -n 1 || true)
    if [ -z "$bin" ] && command -v apt-get >/dev/null 2>&1; then
        echo "installing PostgreSQL from the distribution's packages"
        (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq postgresql) >/dev/null 2>&1 || true
        bin=$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -n 1 || true)
    fi
    if [ -z "$bin" ] || ! id postgres >/dev/null 2>&1; then
        echo "PostgreSQL is not available: the PostgreSQL sweep test will be skipped"
        return 0
    fi
    PG_DATA=$(mktemp -d /tmp/ci-postgres.XXXXXX)
    chown postgres "$PG_DATA"
    local port=55432
    if ! runuser -u postgres -- "$bin/initdb" -D "$PG_DATA" --auth=trust -U postgres >/dev/null 2>&1 \
        || ! runuser -u postgres -- "$bin/pg_ctl" -D "$PG_DATA" -o "-p $port -k /tmp -c listen_addresses=127.0.0.1" \
               -l "$PG_DATA/server.log" -w start >/dev/null 2>&1 \
        || ! runuser -u postgres -- "$bin/createdb" -h 127.0.0.1 -p "$port" -U postgres optuna_ci >/dev/null 2>&1; then
        echo "PostgreSQL could not be started (see $PG_DATA/server.log): the PostgreSQL sweep test will be skipped"
        return 0
    fi
    PG_BIN=$bin
    export TEST_POSTGRES_URL="postgresql+psycopg://postgres@127.0.0.1:$port/optuna_ci"
    trap stop_postgres EXIT
    echo "PostgreSQL $("$bin/postgres" --version | awk '{print $3}') running for the tests at $TEST_POSTGRES_URL"
}

stop_postgres() {
    if [ -n "${PG_DATA:-}" ] && [ -n "${PG_BIN:-}" ]; then
        runuser -u postgres -- "$PG_BIN/pg_ctl" -D "$PG_DATA" -m fast stop >/dev/null 2>&1 || true
        rm -rf "$PG_DATA"
    fi
}
