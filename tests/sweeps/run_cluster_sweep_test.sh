#!/usr/bin/env bash
# The plan/run/merge cycle of a mistuning sweep as a batch system runs it: a seeded sweep planned
# in 4 tasks, the tasks run as separate processes in parallel (their index from --task, from
# JOB_COMPLETION_INDEX and from SLURM_ARRAY_TASK_ID), one of them killed mid-run and re-run;
# merge refuses while a task has no output and then gives the in-process sweep's bytes exactly.
set -euo pipefail
cd "$(dirname "$0")/../.."
indicial="${INDICIAL:-build/service/indicial}"
example=clients/examples/sweeps/mistuning_sweep.json
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "cluster sweep test: FAIL: $*" >&2; exit 1; }

"$indicial" sweep --input "$example" --out "$work/in_process.json"
"$indicial" sweep plan --input "$example" --tasks 4 --out "$work/plan"

# Task 2 is killed while it computes; the others run at the same time, each in its own process.
"$indicial" sweep run --plan "$work/plan" --task 2 &
victim=$!
"$indicial" sweep run --plan "$work/plan" --task 0 &
first=$!
JOB_COMPLETION_INDEX=1 "$indicial" sweep run --plan "$work/plan" &
second=$!
SLURM_ARRAY_TASK_ID=3 "$indicial" sweep run --plan "$work/plan" &
third=$!
sleep 0.1
if kill -KILL "$victim" 2>/dev/null; then killed="killed mid-run"; else killed="finished before the kill"; fi
wait "$victim" 2>/dev/null || true
wait "$first" "$second" "$third"
# Should the victim have finished before the kill, its output is removed: it has not run.
rm -f "$work/plan/task-2.json"

set +e
"$indicial" sweep merge --plan "$work/plan" >"$work/refused.json" 2>"$work/refused.txt"
status=$?
set -e
[ "$status" -eq 3 ] || fail "merge with task 2 missing exited $status, not 3"
grep -q "task-2.json" "$work/refused.txt" || fail "merge did not name task-2.json: $(cat "$work/refused.txt")"
[ ! -s "$work/refused.json" ] || fail "a refused merge wrote statistics"

"$indicial" sweep run --plan "$work/plan" --task 2
cp "$work/plan/task-0.json" "$work/task-0.before"
"$indicial" sweep run --plan "$work/plan" --task 0
cmp -s "$work/task-0.before" "$work/plan/task-0.json" || fail "re-running task 0 changed its output"

"$indicial" sweep merge --plan "$work/plan" --out "$work/merged.json"
cmp "$work/in_process.json" "$work/merged.json" || fail "merged statistics differ from the in-process sweep"
echo "cluster sweep test: 4 tasks in parallel, task 2 $killed and re-run; merge identical to the in-process sweep"
