#!/usr/bin/env bash
# Everything on a fresh machine: install dependencies, build from scratch, run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
rm -rf build
tools/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
