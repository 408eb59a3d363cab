#!/usr/bin/env bash
# POST /v1/jobs: submit a time-marching job; prints its Location (/v1/jobs/ID).
# Usage: submit_job.sh [JOB.json]
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
. "$(dirname "$0")/token_args.sh"
EXAMPLES="$(cd "$(dirname "$0")/../examples" && pwd)"
body="$(mktemp)"
trap 'rm -f "$body"' EXIT
if location="$(curl -sS --fail-with-body "${TOKEN_ARGS[@]}" -X POST -H "Content-Type: application/json" \
    --data-binary "@${1:-$EXAMPLES/blade0_stagger30.json}" -o "$body" \
    -w '%header{location}' "$URL/v1/jobs")"; then
  echo "$location"
else
  cat "$body" >&2
  echo >&2
  exit 1
fi
