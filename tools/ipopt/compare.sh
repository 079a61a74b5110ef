#!/usr/bin/env bash
# Side-by-side timing of `edlopt solve` and IPOPT on the cases in tools/ipopt/cases/ (compare.py).
# The edlopt binary: $EDLOPT, else --edlopt BIN, else ../../target/debug/edlopt.
# Extra arguments go to compare.py, e.g. `EDLOPT=/tmp/edlopt ./compare.sh --repeat 5 --json out.json`.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
cd "$here"
if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv
fi
.venv/bin/pip install --quiet --disable-pip-version-check -r requirements.txt
echo "uptime: $(uptime)"
exec .venv/bin/python compare.py "$@"
