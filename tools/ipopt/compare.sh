#!/usr/bin/env bash
# Side-by-side timing of `edlopt solve` and IPOPT on the cases in tools/ipopt/cases/ (compare.py).
# The edlopt binary: $EDLOPT, else --edlopt BIN, else ../../target/debug/edlopt.
# Extra arguments go to compare.py, e.g. `EDLOPT=/tmp/edlopt ./compare.sh --repeat 5`.
# Without --json or cases of its own, the run is the current results: its
# table goes to results/compare.md and every run to results/compare.json.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
# No cd: relative paths in the arguments (--json out.json, cases) stay the caller's.
if [ ! -x "$here/.venv/bin/python" ]; then
    python3 -m venv "$here/.venv"
fi
"$here/.venv/bin/pip" install --quiet --disable-pip-version-check -r "$here/requirements.txt"
current=yes
for a in "$@"; do
    case "$a" in --json|--table-from|*.json) current=no ;; esac
done
if [ "$current" = yes ]; then
    { echo "uptime: $(uptime)"
      "$here/.venv/bin/python" "$here/compare.py" --json "$here/results/compare.json" "$@"
    } | tee "$here/results/compare.md"
else
    echo "uptime: $(uptime)"
    exec "$here/.venv/bin/python" "$here/compare.py" "$@"
fi
