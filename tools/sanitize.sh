#!/usr/bin/env bash
# Sanitizer builds: the whole project and every test under AddressSanitizer + UBSan (build-asan,
# clang, shared with tools/fuzz.sh), then the concurrent parts (store, HTTP server, job runner,
# metrics) under ThreadSanitizer (build-tsan, GCC: the service's tests alone, which carry every
# threaded tag). Any sanitizer report fails the script.
# Usage: tools/sanitize.sh [asan|tsan|all]
set -euo pipefail
cd "$(dirname "$0")/.."
phase="${1:-all}"
jobs="$(nproc)"

# Catch2 tags run under ThreadSanitizer: the code with threads. Tags that no test carries (yet)
# are skipped, so the list can name parts before they exist.
tsan_tags=(store http metrics runner jobs app contract cli auth cors tls fair)


# CPU ticks (user + system) of this shell and of every finished child, grandchildren included.
cpu_ticks() { awk '{print $14 + $15 + $16 + $17}' "/proc/$$/stat"; }
report_phase() {  # report_phase NAME START_CPU_TICKS START_WALL_SECONDS
  printf 'sanitize: %-11s cpu %7.1f s   wall %5d s\n' "$1" \
    "$(awk -v t=$(( $(cpu_ticks) - $2 )) -v hz="$(getconf CLK_TCK)" 'BEGIN {print t / hz}')" \
    $(( $(date +%s) - $3 ))
}

run_asan() {
  local cpu wall
  cpu=$(cpu_ticks) wall=$(date +%s)
  tools/configure-asan.sh
  cmake --build build-asan -j"$jobs"
  report_phase "asan build" "$cpu" "$wall"
  cpu=$(cpu_ticks) wall=$(date +%s)
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs"
  report_phase "asan tests" "$cpu" "$wall"
}

run_tsan() {
  local cpu wall tags=() tag
  cpu=$(cpu_ticks) wall=$(date +%s)
  # RelWithDebInfo at -O1 as in build-asan. GCC 12's -Wmaybe-uninitialized misfires on
  # std::regex's std::function under the sanitizers, so that warning is off here; every other
  # warning is still an error.
  cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
    -DCMAKE_CXX_FLAGS="-Wno-maybe-uninitialized" -DINDICIAL_WERROR=ON -DINDICIAL_SANITIZE=thread \
    -DINDICIAL_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-tsan -j"$jobs" --target indicial_service_tests
  report_phase "tsan build" "$cpu" "$wall"
  cpu=$(cpu_ticks) wall=$(date +%s)
  local present
  present="$(build-tsan/tests/indicial_service_tests --list-tags || true)"  # exits with the tag count
  for tag in "${tsan_tags[@]}"; do
    grep -qF "[$tag]" <<<"$present" && tags+=("[$tag]")
  done
  if [ ${#tags[@]} -eq 0 ]; then
    echo "sanitize: no test carries any of the tags ${tsan_tags[*]}" >&2
    exit 1
  fi
  local expression
  expression="$(IFS=,; echo "${tags[*]}")"
  echo "sanitize: ThreadSanitizer on $expression"
  # Catch2 v2 assertions are not thread-safe: a test that asserts from a helper thread races on
  # Catch's own counters. Those reports are about the test harness, not indicial's code.
  printf '%s\n' race:Catch::RunContext::assertionPassed race:Catch::RunContext::resetAssertionInfo \
    race:Catch::RunContext::handleExpr >build-tsan/catch2.supp
  TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions="$PWD/build-tsan/catch2.supp" \
    build-tsan/tests/indicial_service_tests "$expression"
  report_phase "tsan tests" "$cpu" "$wall"
}

case "$phase" in
  asan) run_asan ;;
  tsan) run_tsan ;;
  all) run_asan; run_tsan ;;
  *) echo "usage: tools/sanitize.sh [asan|tsan|all]" >&2; exit 2 ;;
esac
