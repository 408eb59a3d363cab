#!/usr/bin/env bash
# DELETE /v1/sweeps/{id}: cancel a queued or running sweep; its samples done are kept.
# Usage: cancel_sweep.sh SWEEP_ID
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
. "$(dirname "$0")/token_args.sh"
: "${1:?sweep id required}"
curl -sS --fail-with-body "${TOKEN_ARGS[@]}" -X DELETE "$URL/v1/sweeps/$1"
echo
