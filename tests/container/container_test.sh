#!/usr/bin/env bash
# shellcheck disable=SC2317  # functions called through check, exits_with and the EXIT trap
# Builds the container image from the repository's Dockerfile with rootful podman (no Docker
# engine, no container registry: the debian base images come from base_image.sh), runs it, and
# checks the service inside it: health, limits, a coefficient request, a bad request, a
# non-root user, the image's HEALTHCHECK, a graceful stop on SIGTERM, and a stored fit that
# survives a restart on the same volume. Runs as root. Prints the time of each phase and a
# PASS/FAIL line; exits non-zero on any failure. Skips (exit 0) only where podman cannot start.
#
# INDICIAL_TEST_IMAGE   image name to build and test (default localhost/indicial:test)
# INDICIAL_BUILD_JOBS   parallel compile jobs inside the build (default 2)
# INDICIAL_REBUILD_BASE 1 remakes the debian base images even when they exist
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
repository=$(cd "$here/../.." && pwd)
readonly here repository
readonly image=${INDICIAL_TEST_IMAGE:-localhost/indicial:test}
readonly run_id=indicial-test-$$
readonly volume=$run_id-data
readonly examples=$repository/clients/examples

work=$(mktemp -d /tmp/indicial-container.XXXXXX)
readonly work
containers=()
passed=0
failed=0
declare -A seconds

log() { echo "container: $*"; }
now() { date +%s; }

cleanup() {
  local name
  for name in "${containers[@]}"; do podman rm -f -t 0 "$name" >/dev/null 2>&1 || true; done
  podman volume rm -f "$volume" >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT

pass() { passed=$((passed + 1)); log "ok   $1"; }
fail() { failed=$((failed + 1)); log "FAIL $1"; }
check() {  # check DESCRIPTION COMMAND...: runs COMMAND, counts the outcome
  local description=$1
  shift
  if "$@"; then pass "$description"; else fail "$description"; fi
}

timings() {
  local phase line=""
  for phase in install base build smoke; do
    [ -n "${seconds[$phase]:-}" ] && line+=" $phase ${seconds[$phase]}s"
  done
  echo "timing:${line:- none}"
}

finish() {
  timings
  echo "$passed passed, $failed failed"
  if [ "$failed" -eq 0 ]; then
    echo "PASS: container image $image"
    exit 0
  fi
  echo "FAIL: container image $image ($failed of $((passed + failed)) checks failed)"
  exit 1
}

abort() {  # a failure after which the remaining checks cannot run
  fail "$1"
  local name
  [ -s "$work/podman.log" ] && sed 's/^/    podman: /' "$work/podman.log" | tail -n 10
  for name in "${containers[@]}"; do
    log "last log lines of $name:"
    podman logs --tail 30 "$name" 2>&1 | sed 's/^/    /' || true
  done
  finish
}

# --- install -----------------------------------------------------------------------------------

install_packages() {
  local package missing=()
  for package in podman runc debootstrap; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
      missing+=("$package")
  done
  command -v curl >/dev/null || missing+=(curl)
  command -v python3 >/dev/null || missing+=(python3)
  [ ${#missing[@]} -eq 0 ] && return 0
  log "installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
}

# runc, no systemd (cgroupfs, events in a file), and ulimits every runtime can grant.
configure_podman() {
  cat >"$work/containers.conf" <<'EOF'
[containers]
default_ulimits = ["nofile=20000:20000", "nproc=32768:32768"]

[engine]
runtime = "runc"
cgroup_manager = "cgroupfs"
events_logger = "file"
EOF
  export CONTAINERS_CONF=$work/containers.conf
}

# --- smoke -------------------------------------------------------------------------------------

free_port() {
  python3 -c 'import socket
s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

# request METHOD PATH [BODY_FILE]: the response body goes to $work/body; prints "STATUS TYPE".
request() {
  local arguments=(-sS --max-time 60 -o "$work/body" -w '%{http_code} %{content_type}' -X "$1")
  [ $# -ge 3 ] && arguments+=(-H 'Content-Type: application/json' --data-binary "@$3")
  curl "${arguments[@]}" "http://127.0.0.1:$port$2" 2>/dev/null || echo "000 none"
}

# body_check PYTHON_EXPRESSION: true when the expression holds for the JSON body `d`.
body_check() {
  python3 -c "import json, sys; d = json.load(open(sys.argv[1])); sys.exit(0 if ($1) else 1)" \
    "$work/body" 2>/dev/null
}

expect() {  # expect DESCRIPTION STATUS METHOD PATH [BODY_FILE]: the response has that status
  local description=$1 status=$2 response
  shift 2
  response=$(request "$@")
  last_type=${response#* }
  if [ "${response%% *}" = "$status" ]; then
    pass "$description"
  else
    fail "$description (HTTP ${response%% *}, expected $status)"
    return 1
  fi
}

start_container() {  # start_container NAME: runs the image on the test volume, waits until healthy
  local name=$1 deadline
  containers+=("$name")
  # podman's stderr goes to a log: without systemd it reports that it cannot add health timers.
  podman run -d --name "$name" -p "127.0.0.1:$port:8080" -v "$volume:/var/lib/indicial" \
    "$image" >/dev/null 2>>"$work/podman.log" || abort "podman run $name"
  deadline=$(($(now) + 60))
  until curl -fsS --max-time 2 -o /dev/null "http://127.0.0.1:$port/v1/health" 2>/dev/null; do
    if [ "$(podman inspect -f '{{.State.Running}}' "$name" 2>/dev/null)" != true ]; then
      abort "$name exited before answering /v1/health"
    fi
    [ "$(now)" -lt "$deadline" ] || abort "$name answered /v1/health within 60 s"
    sleep 0.5
  done
  pass "$name answers /v1/health"
}

quiet() { "$@" >/dev/null 2>&1; }
exits_with() {  # exits_with CODE COMMAND...: COMMAND ran and exited with CODE (not podman's 125+)
  local expected=$1 code=0
  shift
  "$@" >/dev/null 2>&1 || code=$?
  [ "$code" -eq "$expected" ]
}
is_non_root_uid() { [[ $1 =~ ^[0-9]+$ ]] && [ "$1" -ne 0 ]; }

stop_container() {  # stop_container NAME: SIGTERM, then the exit code must be 0
  local name=$1 code
  podman stop -t 20 "$name" >/dev/null 2>>"$work/podman.log" || true
  code=$(podman inspect -f '{{.State.ExitCode}}' "$name" 2>/dev/null || echo unknown)
  check "$name stops on SIGTERM with exit code 0 (got $code)" test "$code" = 0
}

smoke_test() {
  port=$(free_port)
  podman volume create "$volume" >/dev/null
  start_container "$run_id-1"

  expect "GET /v1/health is 200" 200 GET /v1/health &&
    check "health reports status ok" body_check 'd["status"] == "ok"'
  expect "GET /v1/limits is 200" 200 GET /v1/limits &&
    check "limits is a JSON object" body_check 'isinstance(d, dict) and len(d) > 0'
  expect "POST /v1/coefficients (reference) is 200" 200 POST /v1/coefficients \
      "$examples/coefficients_reference.json" &&
    check "4 blades x 101 frequencies give 404 rows" body_check 'len(d["rows"]) == 404'

  cat >"$work/bad_stagger.json" <<'EOF'
{"cascade": {"stagger_deg": 95.0, "pitch_chord_ratio": 1.0, "elastic_axis": 0.5}, "blades": 4}
EOF
  expect "stagger of 95 deg is 422" 422 POST /v1/coefficients "$work/bad_stagger.json" &&
    check "422 is application/problem+json ($last_type)" \
      test "${last_type%%;*}" = application/problem+json &&
    check "problem document has status 422" body_check 'd["status"] == 422'

  local uid
  uid=$(podman exec "$run_id-1" id -u 2>&1 || true)
  check "service runs as a non-root user (uid $uid)" is_non_root_uid "$uid"
  check "image HEALTHCHECK passes" quiet podman healthcheck run "$run_id-1"
  check "healthcheck fails where no service answers" \
    exits_with 1 podman exec "$run_id-1" indicial healthcheck --url http://127.0.0.1:9
  # shellcheck disable=SC2016  # $tool expands inside the container's shell
  check "runtime image has no compiler and no curl" exits_with 1 podman exec "$run_id-1" \
    sh -c 'for tool in g++ cc curl; do command -v "$tool" && exit 0; done; exit 1'

  local fit_id=""
  if expect "POST /v1/fits (reference) is 201" 201 POST /v1/fits "$examples/fit_reference.json"
  then
    fit_id=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["id"])' \
      "$work/body" 2>/dev/null || true)
    check "fit has an id" test -n "$fit_id"
  fi
  stop_container "$run_id-1"

  start_container "$run_id-2"
  if [ -n "$fit_id" ]; then
    expect "fit stored before the restart is 200 after it" 200 GET "/v1/fits/$fit_id" || true
  fi
  stop_container "$run_id-2"
}

# --- main --------------------------------------------------------------------------------------

main() {
  if [ "$(id -u)" -ne 0 ]; then
    echo "FAIL: container test must run as root (rootful podman)"
    exit 1
  fi
  local start
  start=$(now)
  install_packages
  configure_podman
  seconds[install]=$(($(now) - start))

  local info
  if ! info=$(podman info 2>&1); then
    echo "SKIP: the container runtime cannot start on this machine (podman info failed):"
    echo "$info" | tail -n 5
    exit 0
  fi

  start=$(now)
  bash "$here/base_image.sh" || abort "debian base images from debootstrap"
  seconds[base]=$(($(now) - start))

  start=$(now)
  local version
  version=$(sed -n 's/^project(indicial VERSION \([0-9.]*\).*/\1/p' "$repository/CMakeLists.txt")
  log "podman build -t $image $repository"
  # Host networking for the build: apt inside it reaches the mirror exactly as the host does.
  # Docker format keeps HEALTHCHECK (OCI has no field for it).
  if ! podman build --pull=never --format docker --network host \
      --build-arg "BUILD_JOBS=${INDICIAL_BUILD_JOBS:-2}" --build-arg "VERSION=${version:-0.0.0}" \
      --build-arg "REVISION=$(git -C "$repository" rev-parse HEAD 2>/dev/null || echo unknown)" \
      -t "$image" "$repository" >"$work/build.log" 2>&1; then
    tail -n 40 "$work/build.log"
    abort "podman build"
  fi
  pass "podman build"
  seconds[build]=$(($(now) - start))

  start=$(now)
  smoke_test
  seconds[smoke]=$(($(now) - start))
  finish
}

main "$@"
