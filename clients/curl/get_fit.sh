#!/usr/bin/env bash
# GET /v1/fits/{id}: a stored fit.
# Usage: get_fit.sh FIT_ID
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
. "$(dirname "$0")/token_args.sh"
: "${1:?fit id required}"
curl -sS --fail-with-body "${TOKEN_ARGS[@]}" "$URL/v1/fits/$1"
echo
