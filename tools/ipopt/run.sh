#!/usr/bin/env bash
# Build tools/ipopt/.venv from requirements.txt and run the IPOPT benchmark on
# both glide cases (N = 150, 300, 600; three initial guesses; 3 solves each),
# cross-checking every answer with the Rust simulator and timing `edlopt solve`.
# Extra arguments go to glide_nlp.py (e.g. `./run.sh --N 300 --repeat 1`).
# The edlopt binary: $EDLOPT, else /tmp/edlopt-ref, else ../../target/release/edlopt.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
cd "$here"
if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv
fi
.venv/bin/pip install --quiet --disable-pip-version-check -r requirements.txt
if [ -z "${EDLOPT:-}" ]; then
    for b in /tmp/edlopt-ref ../../target/release/edlopt; do
        if [ -x "$b" ]; then EDLOPT="$b"; break; fi
    done
fi
echo "uptime: $(uptime)"
echo "edlopt binary: ${EDLOPT:-none (cross-check skipped)}"
exec .venv/bin/python glide_nlp.py --edlopt "${EDLOPT:-}" --rust-solve "$@"
