#!/usr/bin/env bash
# GET /v1/sweeps/{id}: status, samples_done of samples, and the statistics of the samples so far.
# Usage: sweep_status.sh SWEEP_ID
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
. "$(dirname "$0")/token_args.sh"
: "${1:?sweep id required}"
curl -sS --fail-with-body "${TOKEN_ARGS[@]}" "$URL/v1/sweeps/$1"
echo
