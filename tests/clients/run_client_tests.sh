#!/usr/bin/env bash
# Starts the built service on a free loopback port with a scratch database, runs the Python
# client's tests against it (INDICIAL_URL), and stops the service. Exits non-zero on failure.
set -euo pipefail
cd "$(dirname "$0")/../.."
binary=build/service/indicial
workdir=$(mktemp -d)
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
"$binary" serve --host 127.0.0.1 --port "$port" --db "$workdir/indicial.db" 2>"$workdir/service.log" &
service=$!
cleanup() {
  kill -TERM "$service" 2>/dev/null || true
  wait "$service" 2>/dev/null || true
  rm -rf "$workdir"
}
trap cleanup EXIT
for _ in $(seq 1 100); do
  "$binary" healthcheck --url "http://127.0.0.1:$port" >/dev/null 2>&1 && break
  sleep 0.1
done
status=0
INDICIAL_URL="http://127.0.0.1:$port" python3 -m unittest discover -s clients/python -v \
  >"$workdir/tests.log" 2>&1 || status=$?
tail -n 30 "$workdir/tests.log"
if [ "$status" -ne 0 ]; then
  echo "client tests FAILED; service log:"
  tail -n 20 "$workdir/service.log"
fi
exit "$status"
