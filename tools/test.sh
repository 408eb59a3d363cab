#!/usr/bin/env bash
# Everything on a fresh machine: install dependencies, build from scratch, run every test.
#   tools/test.sh          unit, integration, contract, client and container tests
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
rm -rf build
tools/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
tests/clients/run_client_tests.sh
bash tests/container/container_test.sh
