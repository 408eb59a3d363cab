#!/usr/bin/env bash
# GET /v1/openapi.json: the OpenAPI 3.1 document of the service.
# Usage: openapi.sh
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
. "$(dirname "$0")/token_args.sh"
curl -sS --fail-with-body "${TOKEN_ARGS[@]}" "$URL/v1/openapi.json"
echo
