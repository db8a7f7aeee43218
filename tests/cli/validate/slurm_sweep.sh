#!/usr/bin/env bash
# Validate tier (ctest label validate): a real single-node Slurm (Debian's slurm-wlm and munge)
# runs the job array that `buoyscope sweep --slurm` writes, then its gather step; the table and
# every case's time series equal those of the local run (-j 2).
#   slurm_sweep.sh BUOYSCOPE SOURCE_DIR WORK_DIR
# munged, slurmctld and slurmd are started here on localhost with a generated configuration (own
# key, socket, ports, spool and state folders under WORK_DIR) and stopped on exit by their pids.
set -euo pipefail
exe=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"/{run,state,spool}
chmod 755 "$work/run"
cd "$work"
[ "$(id -u)" = 0 ] || { echo "slurmd needs root: run the validate tier as root"; exit 1; }
for p in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v "$p" >/dev/null || { echo "missing $p (apt-get install slurm-wlm munge)"; exit 1; }
done

stop() {
  for p in slurmd slurmctld munged; do
    [ -f "$work/run/$p.pid" ] && kill "$(cat "$work/run/$p.pid")" 2>/dev/null || true
  done
}
trap stop EXIT
fail() {
  echo "FAIL: $*"
  for log in slurmctld.log slurmd.log munged.log sw/slurm/*.log; do
    [ -f "$log" ] && { echo "== $log"; tail -n 30 "$log"; }
  done
  exit 1
}

# munge with a key of its own
dd if=/dev/urandom of=munge.key bs=1024 count=1 status=none
chmod 400 munge.key
munged --force --socket="$work/run/munge.sock" --key-file="$work/munge.key" \
  --log-file="$work/munged.log" --pid-file="$work/run/munged.pid" --seed-file="$work/munged.seed"

host=$(hostname -s)
port=$(/usr/bin/python3 -c "import socket; s=socket.socket(); s.bind(('127.0.0.1', 0)); print(s.getsockname()[1])")
cat >slurm.conf <<EOF
ClusterName=buoyscope-test
SlurmctldHost=$host(127.0.0.1)
AuthType=auth/munge
AuthInfo=socket=$work/run/munge.sock
CredType=cred/munge
SlurmUser=$(id -un)
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$work/slurm.conf
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" -N "$host" || fail "slurmd did not start"
for _ in $(seq 60); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo -h -o %T | grep -q idle || fail "the node did not come up"

# The sweep: 6 froude-krylov cases of 5 s, one of them invalid (it must fail in Slurm too).
cat >six.toml <<EOF
base = "$src/assets/scenarios/default.toml"
[set]
"solver.duration" = 5.0
[[axis]]
key = "waves.frequency_hz"
values = [0.8, 0.9, -1.0]
[[axis]]
key = "pto.torque"
values = [0.1, 0.17]
EOF
"$exe" sweep six.toml --out local -j 2 >local.log 2>&1 && fail "the local run should report the invalid case" || true
grep -q "6 cases: 4 done, 2 failed" local.log || { cat local.log; fail "local run"; }

"$exe" sweep six.toml --out sw --slurm --array-size 3 --partition debug --time 10 >slurm.out
cat slurm.out
sh sw/slurm/submit.sh
for _ in $(seq 300); do
  [ -z "$(squeue -h)" ] && break
  sleep 1
done
[ -z "$(squeue -h)" ] || fail "jobs still queued after 300 s: $(squeue)"
[ -f sw/sweep.csv ] || fail "the gather step wrote no sw/sweep.csv"
grep -q "6 cases: 4 done, 2 failed" sw/slurm/gather.log || fail "gather log"
for k in 0 1 2; do
  grep -q "\[task $k/3\] sweep six.toml: 2 cases" sw/slurm/task-$k.log || fail "task $k log"
done
cmp sw/sweep.csv local/sweep.csv || fail "sweep.csv differs from the local run"
for c in sw/cases/*/; do
  id=$(basename "$c")
  for f in timeseries.csv summary.json scenario.resolved.toml; do
    [ -f "local/cases/$id/$f" ] || continue
    cmp <(sed '/^dir = /d' "$c/$f") <(sed '/^dir = /d' "local/cases/$id/$f") || fail "$id/$f differs"
  done
done
echo "Slurm job array and gather: table equals the local run (6 cases, 4 done, 2 failed)"
