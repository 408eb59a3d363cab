#!/usr/bin/env bash
# Chaos test of a live service, end to end (uses build/, builds nothing): a mixed workload of
# fits and jobs while the server is killed with SIGKILL at random moments and restarted on the
# same database, then checks that every acknowledged job finished (succeeded, or failed with a
# reason) with the result of an offline run, that every fit is still served unchanged and that
# the database passes PRAGMA integrity_check. See tests/chaos/chaos.py.
#   CHAOS_KILLS (default 5), CHAOS_SEED (default: the clock) vary the run.
set -euo pipefail
cd "$(dirname "$0")/.."
binary=build/service/indicial
[[ -x $binary ]] || { echo "chaos: $binary is missing; build first (tools/build.sh)" >&2; exit 2; }
seed=(); [[ -n ${CHAOS_SEED:-} ]] && seed=(--seed "$CHAOS_SEED")
exec python3 tests/chaos/chaos.py --binary "$binary" --kills "${CHAOS_KILLS:-5}" "${seed[@]}"
