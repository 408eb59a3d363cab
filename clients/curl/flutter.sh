#!/usr/bin/env bash
# POST /v1/flutter: flutter and divergence velocities of the tuned rotor over a velocity sweep.
# Usage: [ACCEPT=image/svg+xml] flutter.sh [REQUEST.json]   (ACCEPT: the answer's media type)
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
. "$(dirname "$0")/token_args.sh"
EXAMPLES="$(cd "$(dirname "$0")/../examples" && pwd)"
curl -sS --fail-with-body "${TOKEN_ARGS[@]}" -X POST -H "Content-Type: application/json" \
  -H "Accept: ${ACCEPT:-application/json}" \
  --data-binary "@${1:-$EXAMPLES/flutter_reference.json}" "$URL/v1/flutter"
echo
