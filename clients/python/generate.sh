#!/usr/bin/env bash
# Regenerate edlopt_client_api/ from ../../openapi.yaml with the pinned
# openapi-python-client (a venv of its own under $VENV). With --check,
# generate into a temporary folder and fail if it differs from the
# committed code (CI).
set -euo pipefail
cd "$(dirname "$0")"
GENERATOR_VERSION=0.29.1
VENV=${VENV:-"${TMPDIR:-/tmp}/edlopt-openapi-python-client-$GENERATOR_VERSION"}
if ! "$VENV/bin/openapi-python-client" --version 2>/dev/null | grep -q "$GENERATOR_VERSION"; then
  python3 -m venv "$VENV"
  "$VENV/bin/pip" install -q "openapi-python-client==$GENERATOR_VERSION"
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$VENV/bin/openapi-python-client" generate --path ../../openapi.yaml \
  --config openapi-python-client.yaml --meta none --output-path "$out/edlopt_client_api" >"$out.log" 2>&1 \
  || { cat "$out.log"; exit 1; }
rm -f "$out.log"
if [ "${1:-}" = "--check" ]; then
  if ! diff -r -x __pycache__ "$out/edlopt_client_api" edlopt_client_api; then
    echo "clients/python/edlopt_client_api is not what openapi.yaml generates: run clients/python/generate.sh" >&2
    exit 1
  fi
  echo "clients/python: the generated client matches openapi.yaml"
else
  rm -rf edlopt_client_api
  cp -r "$out/edlopt_client_api" edlopt_client_api
  echo "regenerated clients/python/edlopt_client_api"
fi
