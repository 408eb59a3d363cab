#!/usr/bin/env bash
# GET /v1/jobs/{id}/plot.svg: the time histories drawn as SVG, written to a file.
# Usage: job_plot.sh JOB_ID [OUT.svg]
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
. "$(dirname "$0")/token_args.sh"
: "${1:?job id required}"
out="${2:-job-$1.svg}"
curl -sS --fail-with-body "${TOKEN_ARGS[@]}" -o "$out" "$URL/v1/jobs/$1/plot.svg"
echo "$out"
