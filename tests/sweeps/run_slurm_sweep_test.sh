#!/usr/bin/env bash
# The sweep's Slurm array on a one-node cluster started here (Debian's slurm-wlm and munge, as
# root): plan 4 tasks of the shipped example, `sbatch --array=0-3 --wait deploy/slurm/sweep.sbatch`,
# merge, and compare with the in-process sweep byte for byte. Skipped when slurmctld is absent.
# Not part of tools/test.sh (it needs root and the daemons); run it by hand.
set -euo pipefail
cd "$(dirname "$0")/../.."
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  echo "slurm sweep test: skipped (apt-get install slurm-wlm munge)"
  exit 0
fi
indicial="$(realpath "${INDICIAL:-build/service/indicial}")"
example=clients/examples/sweeps/mistuning_sweep.json
work="$(mktemp -d)"
mkdir -p "$work/spool" "$work/state" "$work/log" /run/munge
host="$(hostname)"
cat >"$work/slurm.conf" <<CONF
ClusterName=sweeptest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmdSpoolDir=$work/spool
StateSaveLocation=$work/state
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
NodeName=$host CPUs=$(nproc) RealMemory=1024 State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
pgrep -x munged >/dev/null || munged --force
slurmctld -D -i &
controller=$!
slurmd -D &
node=$!
trap 'kill "$node" "$controller" 2>/dev/null || true; wait 2>/dev/null || true; rm -rf "$work"' EXIT
for _ in $(seq 50); do sinfo -h -o %T 2>/dev/null | grep -q idle && break; sleep 0.2; done

"$indicial" sweep --input "$example" --out "$work/in_process.json"
"$indicial" sweep plan --input "$example" --tasks 4 --out "$work/plan"
sbatch --wait --mem=64 --array=0-3 --chdir="$work/log" \
  --export=ALL,PLAN="$work/plan",INDICIAL="$indicial" deploy/slurm/sweep.sbatch
"$indicial" sweep merge --plan "$work/plan" --out "$work/merged.json"
cmp "$work/in_process.json" "$work/merged.json"
echo "slurm sweep test: a 4-task array on a one-node cluster; merge identical to the in-process sweep"
