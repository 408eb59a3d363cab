#!/usr/bin/env bash
# POST /v1/sweeps: submit a mistuning statistics sweep; prints its Location (/v1/sweeps/ID).
# Usage: submit_sweep.sh [SWEEP.json]
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
. "$(dirname "$0")/token_args.sh"
EXAMPLES="$(cd "$(dirname "$0")/../examples" && pwd)"
body="$(mktemp)"
trap 'rm -f "$body"' EXIT
if location="$(curl -sS --fail-with-body "${TOKEN_ARGS[@]}" -X POST -H "Content-Type: application/json" \
    --data-binary "@${1:-$EXAMPLES/sweeps/mistuning_sweep.json}" -o "$body" \
    -w '%header{location}' "$URL/v1/sweeps")"; then
  echo "$location"
else
  cat "$body" >&2
  echo >&2
  exit 1
fi
