#!/usr/bin/env bash
# The spec is the server: schemathesis (4.x, in a venv under target/) runs
# every check against a live `edlopt serve` on a temporary database.
# Usage: .ci/schemathesis.sh [--prepare | extra st args]   (EDLOPT_ST_MAX_EXAMPLES, default 25)
set -euo pipefail
cd "$(dirname "$0")/.."
VENV=target/st-venv
if [ ! -x "$VENV/bin/st" ]; then
  mkdir -p target
  python3 -m venv "$VENV"
  "$VENV/bin/pip" install -q 'schemathesis>=4,<5'
fi
# `--prepare`: only install (CI does it while it compiles).
if [ "${1:-}" = "--prepare" ]; then
  exit 0
fi
# `--tests`: the features `cargo test` resolved (dev-dependencies unify some),
# so the binary it built is reused instead of a second build of everything.
cargo build -q --bin edlopt --tests
WORK=$(mktemp -d)
cleanup() {
  if [ -n "${PID:-}" ]; then kill -TERM "$PID" 2>/dev/null || true; wait "$PID" 2>/dev/null || true; fi
  rm -rf "$WORK"
}
trap cleanup EXIT
# Short jobs: schemathesis submits many valid cases, each solved for real.
# With identity, as served by default: every request carries an admin token
# made by the real `edlopt token create` (its name is one schemathesis will
# not generate, so it is never revoked mid-run); schemathesis' own
# authentication checks send none or a bad one and expect the 401.
TOKEN=$(target/debug/edlopt token create --database "$WORK/st.db" --name schemathesis-ci-admin --role admin | tail -n 1)
target/debug/edlopt serve --bind 127.0.0.1:0 --database "$WORK/st.db" --workers 1 \
  --max-job-seconds 1 --max-queued-jobs 50 >"$WORK/out" 2>"$WORK/log" &
PID=$!
for _ in $(seq 1 300); do
  ADDR=$(sed -n 's/^edlopt listening on //p' "$WORK/out")
  [ -n "$ADDR" ] && break
  sleep 0.1
done
[ -n "$ADDR" ] || { cat "$WORK/log"; exit 1; }
set +e
"$VENV/bin/st" --config-file .ci/schemathesis.toml run openapi.yaml --url "$ADDR" \
  --checks all --workers 1 -H "Authorization: Bearer $TOKEN" \
  --max-examples "${EDLOPT_ST_MAX_EXAMPLES:-25}" --seed 12 "$@"
RC=$?
set -e
if [ $RC -ne 0 ]; then
  echo "== server log (tail)"; tail -n 40 "$WORK/log"
fi
exit $RC
