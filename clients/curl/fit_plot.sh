#!/usr/bin/env bash
# GET /v1/fits/{id}/plot.svg: the fit drawn as SVG, written to a file.
# Usage: fit_plot.sh FIT_ID [OUT.svg]
set -euo pipefail
URL="${INDICIAL_URL:-http://127.0.0.1:8080}"
. "$(dirname "$0")/token_args.sh"
: "${1:?fit id required}"
out="${2:-fit-$1.svg}"
curl -sS --fail-with-body "${TOKEN_ARGS[@]}" -o "$out" "$URL/v1/fits/$1/plot.svg"
echo "$out"
