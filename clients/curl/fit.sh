#!/usr/bin/env bash
# POST /v1/fits: fitted indicial functions; prints the X-Cache header (miss|hit) on stderr.
# Usage: fit.sh [REQUEST.json]
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
. "$(dirname "$0")/token_args.sh"
EXAMPLES="$(cd "$(dirname "$0")/../examples" && pwd)"
curl -sS --fail-with-body "${TOKEN_ARGS[@]}" -X POST -H "Content-Type: application/json" \
  --data-binary "@${1:-$EXAMPLES/fit_reference.json}" \
  -w '%{stderr}\nX-Cache: %header{x-cache}\n' "$URL/v1/fits"
echo
