#!/usr/bin/env bash
# POST /v1/jobs: submit a time-marching job; prints its Location (/v1/jobs/ID).
# Usage: submit_job.sh [JOB.json]
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
. "$(dirname "$0")/token_args.sh"
. "$(dirname "$0")/post_for_location.sh"
EXAMPLES="$(cd "$(dirname "$0")/../examples" && pwd)"
post_for_location /v1/jobs "${1:-$EXAMPLES/blade0_stagger30.json}"
