#!/usr/bin/env bash
# GET /v1/health: liveness and database reachability.
# Usage: health.sh
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
. "$(dirname "$0")/token_args.sh"
curl -sS --fail-with-body "${TOKEN_ARGS[@]}" "$URL/v1/health"
echo
