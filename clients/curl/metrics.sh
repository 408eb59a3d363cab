#!/usr/bin/env bash
# GET /metrics: Prometheus metrics (text).
# Usage: metrics.sh
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
curl -sS --fail-with-body "$URL/metrics"
