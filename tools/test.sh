#!/usr/bin/env bash
# Everything on a fresh machine: install dependencies, check the code layout, build from scratch
# with warnings as errors, run every test:
# unit, integration and contract tests (ctest), the Python client against a live service, load
# and chaos tests on loopback, the container image, sanitizer builds and bounded fuzzing.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
tools/check-format.sh
rm -rf build
tools/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
tests/sweeps/run_cluster_sweep_test.sh
tests/clients/run_client_tests.sh
tests/browser/run_browser_tests.sh
LOAD_SECONDS="${LOAD_SECONDS:-20}" SLOWLORIS_SECONDS="${SLOWLORIS_SECONDS:-12}" tools/load.sh
tools/chaos.sh
bash tests/container/container_test.sh
tools/sanitize.sh all
tools/fuzz.sh "${FUZZ_SECONDS:-30}"
