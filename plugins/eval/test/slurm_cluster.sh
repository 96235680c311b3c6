#!/usr/bin/env bash
# A throw-away single-node Slurm cluster for tests: munged, slurmctld and slurmd
# on this machine, everything (config, munge key, state, logs, pid files) in DIR.
#   slurm_cluster.sh start DIR [CPUS]   -> prints "export SLURM_CONF=DIR/slurm.conf"
#   slurm_cluster.sh stop DIR           -> stops every daemon that start started
# Needs root (slurmd runs jobs as the submitting user) and Debian's slurm-wlm + munge.
# Nothing outside DIR is touched; the daemons listen on free ports on localhost, so
# a real Slurm installation on the same machine is not disturbed.
set -euo pipefail
cmd=${1:?usage: slurm_cluster.sh start|stop DIR [CPUS]}
dir=$(realpath -m "${2:?usage: slurm_cluster.sh start|stop DIR [CPUS]}")
cpus=${3:-2}

stop() {
  # slurmd first (it may still be running job steps), munged last (both need it).
  for d in slurmd slurmctld munged; do
    [[ -f "$dir/$d.pid" ]] || continue
    pid=$(cat "$dir/$d.pid")
    if [[ -n "$pid" ]] && kill -0 "$pid" 2>/dev/null; then
      kill "$pid" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null || true
    fi
    rm -f "$dir/$d.pid"
  done
}

free_port() {
  python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

if [[ $cmd == stop ]]; then
  stop
  exit 0
fi
[[ $cmd == start ]] || { echo "unknown command '$cmd' (start|stop)" >&2; exit 2; }
for p in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v "$p" >/dev/null || { echo "$p not found (apt-get install slurm-wlm munge)" >&2; exit 3; }
done
mkdir -p "$dir"/{munge,state,spool,log}
chmod 700 "$dir/munge"
trap 'echo "slurm_cluster: start failed; logs in $dir/log" >&2; stop' ERR

# munge: a fresh key, its own socket.
dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$dir/munge/munge.key"
munged --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
  --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" \
  --seed-file="$dir/munge/munge.seed" --force
for _ in $(seq 50); do [[ -S "$dir/munge/munge.socket" ]] && break; sleep 0.1; done

host=$(hostname -s)
cat >"$dir/slurm.conf" <<EOF
ClusterName=pelorustest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
SlurmdTimeout=60
MinJobAge=30
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$dir/slurm.conf
slurmctld -f "$SLURM_CONF" -i
slurmd -f "$SLURM_CONF"
# Ready when the node is idle (it registers with the controller within seconds).
for _ in $(seq 120); do
  state=$(sinfo -h -n "$host" -o %T 2>/dev/null || true)
  [[ $state == idle ]] && { echo "export SLURM_CONF=$SLURM_CONF"; exit 0; }
  sleep 0.5
done
echo "slurm_cluster: node $host is '${state:-unknown}', not idle; logs in $dir/log" >&2
stop
exit 4
