#!/usr/bin/env bash
# A throwaway PostgreSQL cluster for the tests (docs/scale.md).
#
#   .ci/postgres.sh start   install Debian's postgresql if missing, initdb into
#                           a temp dir, start it on a loopback port; prints
#                           `export EDLOPT_TEST_POSTGRES_URL=…` (eval it)
#   .ci/postgres.sh stop    stop the cluster and delete its directory
#
# initdb refuses to run as root: as root the cluster belongs to `postgres`.
set -euo pipefail

STATE=${EDLOPT_PG_STATE:-/tmp/edlopt-ci-postgres}
PORT=${EDLOPT_PG_PORT:-55432}

pg_bin() {
  ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -n 1
}

as_owner() {
  if [ "$(id -u)" -eq 0 ]; then
    runuser -u postgres -- "$@"
  else
    "$@"
  fi
}

start() {
  if [ -z "$(pg_bin)" ]; then
    echo "postgres.sh: installing Debian's postgresql" >&2
    apt-get update -qq >&2
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq postgresql >&2
  fi
  local bin
  bin=$(pg_bin)
  if [ -f "$STATE/data/postmaster.pid" ]; then
    stop
  fi
  rm -rf "$STATE"
  mkdir -p "$STATE"
  if [ "$(id -u)" -eq 0 ]; then
    chown postgres: "$STATE"
  fi
  as_owner "$bin/initdb" -D "$STATE/data" -U edlopt -A trust -E UTF8 --no-sync >"$STATE/initdb.log" 2>&1 ||
    { cat "$STATE/initdb.log" >&2; exit 1; }
  # fsync off: a throwaway cluster; the tests kill nodes, not the database.
  as_owner "$bin/pg_ctl" -D "$STATE/data" -l "$STATE/server.log" -w -t 60 \
    -o "-p $PORT -k $STATE -c listen_addresses=127.0.0.1 -c fsync=off -c synchronous_commit=off -c max_connections=300 -c idle_in_transaction_session_timeout=60s" \
    start >&2 || { cat "$STATE/server.log" >&2; exit 1; }
  echo "export EDLOPT_TEST_POSTGRES_URL=postgres://edlopt@127.0.0.1:$PORT/postgres"
}

stop() {
  local bin
  bin=$(pg_bin)
  if [ -n "$bin" ] && [ -f "$STATE/data/postmaster.pid" ]; then
    as_owner "$bin/pg_ctl" -D "$STATE/data" -m fast -w stop >&2 || true
  fi
  rm -rf "$STATE"
}

case "${1:-}" in
  start) start ;;
  stop) stop ;;
  *) echo "usage: $0 start|stop" >&2; exit 2 ;;
esac
