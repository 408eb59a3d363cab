#!/usr/bin/env bash
# GET /v1/jobs/{id}/result: time histories and damping summary (409 until it succeeded).
# Usage: job_result.sh JOB_ID [MEDIA_TYPE]   (application/json, text/csv or application/x-npz;
#        the binary .npz is best sent to a file: job_result.sh ID application/x-npz > r.npz)
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
. "$(dirname "$0")/token_args.sh"
: "${1:?job id required}"
curl -sS --fail-with-body "${TOKEN_ARGS[@]}" -H "Accept: ${2:-application/json}" "$URL/v1/jobs/$1/result"
[ "${2:-}" = application/x-npz ] || echo  # no newline after binary
