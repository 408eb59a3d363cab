#!/usr/bin/env bash
# Everything on a fresh machine: install dependencies, check the code layout, build from scratch
# with warnings as errors, run every test:
# unit, integration and contract tests (ctest), the Python client against a live service, load
# and chaos tests on loopback, the container image, sanitizer builds and bounded fuzzing.
# Each stage's wall time is printed as it ends, and all of them at the end.
set -euo pipefail
cd "$(dirname "$0")/.."

timings=()
stage() {  # stage NAME COMMAND...: runs COMMAND, records how long it took
  local name="$1" start
  shift
  start=$(date +%s)
  "$@"
  timings+=("$(printf '%-10s %5d s' "$name" $(($(date +%s) - start)))")
  echo "test.sh: ${timings[-1]}"
}
report() { printf 'test.sh: stage times\n'; printf '  %s\n' "${timings[@]}"; }
trap report EXIT

stage install tools/install-deps.sh
stage format tools/check-format.sh
rm -rf build
stage build tools/build.sh
stage ctest ctest --test-dir build --output-on-failure -j"$(nproc)"
stage sweeps tests/sweeps/run_cluster_sweep_test.sh
stage client tests/clients/run_client_tests.sh
stage browser tests/browser/run_browser_tests.sh
stage load env LOAD_SECONDS="${LOAD_SECONDS:-20}" SLOWLORIS_SECONDS="${SLOWLORIS_SECONDS:-12}" \
  tools/load.sh
stage chaos tools/chaos.sh
stage container bash tests/container/container_test.sh
stage sanitize tools/sanitize.sh all
stage fuzz tools/fuzz.sh "${FUZZ_SECONDS:-30}"
