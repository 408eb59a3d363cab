#!/usr/bin/env bash
# POST /v1/forced-response: the steady response of a (mistuned) rotor to engine-order forcing
# over a frequency sweep, its peaks and the mistuned amplitude magnification.
# Usage: forced_response.sh [REQUEST.json]
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
. "$(dirname "$0")/token_args.sh"
EXAMPLES="$(cd "$(dirname "$0")/../examples" && pwd)"
curl -sS --fail-with-body "${TOKEN_ARGS[@]}" -X POST -H "Content-Type: application/json" \
  --data-binary "@${1:-$EXAMPLES/forced_response_sweep.json}" "$URL/v1/forced-response"
echo
