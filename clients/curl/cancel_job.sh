#!/usr/bin/env bash
# DELETE /v1/jobs/{id}: cancel a queued or running job.
# Usage: cancel_job.sh JOB_ID
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
. "$(dirname "$0")/token_args.sh"
: "${1:?job id required}"
curl -sS --fail-with-body "${TOKEN_ARGS[@]}" -X DELETE "$URL/v1/jobs/$1"
echo
