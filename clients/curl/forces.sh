#!/usr/bin/env bash
# POST /v1/forces: aerodynamic forces for prescribed blade motion.
# Usage: forces.sh [REQUEST.json]
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
. "$(dirname "$0")/token_args.sh"
EXAMPLES="$(cd "$(dirname "$0")/../examples" && pwd)"
curl -sS --fail-with-body "${TOKEN_ARGS[@]}" -X POST -H "Content-Type: application/json" \
  --data-binary "@${1:-$EXAMPLES/forces_harmonic.json}" "$URL/v1/forces"
echo
