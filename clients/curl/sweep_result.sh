#!/usr/bin/env bash
# GET /v1/sweeps/{id}/result: the statistics of every sample (409 until it succeeded), the same
# JSON as `indicial sweep` writes for the request.
# Usage: sweep_result.sh SWEEP_ID
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
. "$(dirname "$0")/token_args.sh"
: "${1:?sweep id required}"
curl -sS --fail-with-body "${TOKEN_ARGS[@]}" "$URL/v1/sweeps/$1/result"
echo
