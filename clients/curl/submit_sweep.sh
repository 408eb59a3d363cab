#!/usr/bin/env bash
# POST /v1/sweeps: submit a mistuning statistics sweep; prints its Location (/v1/sweeps/ID).
# Usage: submit_sweep.sh [SWEEP.json]
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
. "$(dirname "$0")/token_args.sh"
. "$(dirname "$0")/post_for_location.sh"
EXAMPLES="$(cd "$(dirname "$0")/../examples" && pwd)"
post_for_location /v1/sweeps "${1:-$EXAMPLES/sweeps/mistuning_sweep.json}"
