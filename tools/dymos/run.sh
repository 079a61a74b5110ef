#!/usr/bin/env bash
# dymos's Shuttle example, both variants, IPOPT driver, 3 rounds each (compare.py).
# Sets up .venv first (setup.sh). `--edlopt BIN` (or $EDLOPT) also times
# `BIN solve examples/shuttle_max_crossrange*.json` when those cases exist.
# Extra arguments go to compare.py, e.g. `./run.sh --repeat 1 --variant heating`.
# Without --md/--json of its own, the run is the current results:
# results/shuttle.md and results/shuttle.json.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
"$here/setup.sh" >/dev/null
args=("$@")
if [ -n "${EDLOPT:-}" ]; then
    args=(--edlopt "$EDLOPT" "${args[@]}")
fi
current=yes
for a in "$@"; do
    case "$a" in --md|--json) current=no ;; esac
done
echo "uptime: $(uptime)"
if [ "$current" = yes ]; then
    mkdir -p "$here/results"
    args+=(--md "$here/results/shuttle.md" --json "$here/results/shuttle.json")
fi
exec "$here/.venv/bin/python" "$here/compare.py" "${args[@]}"
