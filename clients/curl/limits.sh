#!/usr/bin/env bash
# GET /v1/limits: the configured limits.
# Usage: limits.sh
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
curl -sS --fail-with-body "$URL/v1/limits"
echo
