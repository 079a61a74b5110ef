#!/usr/bin/env bash
# Every planar case's answer, to compare two builds of the engine: the 13
# IPOPT compare cases, the shipped planar examples and the planar studies.
# One line per solve: file (and study point), status, iterations, mass (kg,
# 1e-6). Usage: tools/regression/planar.sh BIN OUT.tsv; then `diff A.tsv B.tsv`.
set -euo pipefail
bin="$1"; out="$2"
here="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
: >"$out"
planar() { ! grep -q '"entry_3dof"' "$1"; }
for f in "$here"/tools/ipopt/cases/*.json "$here"/examples/*.json; do
    case "$(basename "$f")" in study_*) continue ;; esac
    planar "$f" || continue
    "$bin" solve "$f" --output "$tmp/r.json" 2>/dev/null || { echo "$(basename "$f")	error" >>"$out"; continue; }
    jq -r --arg f "$(basename "$f")" '[$f, .status, .iterations, .presolve_iterations, (.mass_kg.total*1e6|round/1e6)] | @tsv' "$tmp/r.json" >>"$out"
done
for f in "$here"/examples/study_*.json; do
    planar "$f" || continue
    (cd "$here/examples" && "$bin" study "$f" --format json --threads 2 2>/dev/null) >"$tmp/s.json" \
        || { echo "$(basename "$f")	error" >>"$out"; continue; }
    jq -r --arg f "$(basename "$f")" '(.points // .rows)[] | [$f, (.values|tostring), .status, (.iterations // 0), ((.mass_kg // 0)*1e6|round/1e6)] | @tsv' "$tmp/s.json" >>"$out"
done
