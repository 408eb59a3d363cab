#!/usr/bin/env bash
# GET /v1/jobs/{id}: status and progress of a job.
# Usage: job_status.sh JOB_ID
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
. "$(dirname "$0")/token_args.sh"
: "${1:?job id required}"
curl -sS --fail-with-body "${TOKEN_ARGS[@]}" "$URL/v1/jobs/$1"
echo
