#!/usr/bin/env bash
# GET /v1/fits: stored fits, newest first, one page (pass next_cursor to get the next).
# Usage: list_fits.sh [LIMIT] [CURSOR]
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
. "$(dirname "$0")/token_args.sh"
args=(--data-urlencode "limit=${1:-20}")
[[ -n "${2:-}" ]] && args+=(--data-urlencode "cursor=$2")
curl -sS --fail-with-body "${TOKEN_ARGS[@]}" -G "${args[@]}" "$URL/v1/fits"
echo
