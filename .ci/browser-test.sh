#!/usr/bin/env bash
# Browser test of the dashboard (issue 6): installs Debian's chromium and
# chromedriver when missing, builds, and runs tests/integration/dashboard_browser.rs,
# which starts the real `edlopt serve` (temp database, loopback port) and
# chromedriver itself. Screenshots land in screenshots/ (gitignored).
# Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TERM_COLOR=never

if ! command -v chromium >/dev/null 2>&1 || ! command -v chromedriver >/dev/null 2>&1; then
  echo "== installing chromium and chromium-driver"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update
  apt-get install -y --no-install-recommends chromium chromium-driver
fi
chromium --version
chromedriver --version

echo "== build"
cargo build --bin edlopt --tests

echo "== browser test"
mkdir -p screenshots
cargo test --test integration dashboard_browser:: -- --ignored --nocapture --test-threads=1
ls -l screenshots/
