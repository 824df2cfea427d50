#!/usr/bin/env bash
# A single-node Slurm cluster on localhost in a folder of its own, for tests and by hand:
#   tests/scaleout/slurm_cluster.sh start DIR   writes DIR/slurm.conf and a munge key, starts
#                                               munged, slurmctld and slurmd (loopback ports
#                                               chosen free), waits until the node is idle
#   . DIR/env.sh                                points sbatch, squeue, ... at it (SLURM_CONF)
#   tests/scaleout/slurm_cluster.sh logs DIR    prints the daemons' logs
#   tests/scaleout/slurm_cluster.sh stop DIR    cancels its jobs, stops the daemons it started
# Runs as root (as the tests do here and in CI): ProctrackType=proctrack/linuxproc,
# TaskPlugin=task/none, SelectType=select/cons_tres, no cgroups, no accounting. Every wait
# has a timeout; a daemon that does not come up fails `start` with its log.
set -euo pipefail

usage() { echo "usage: $0 start|stop|logs DIR" >&2; exit 2; }
[[ $# -eq 2 ]] || usage
action=$1
dir=$(mkdir -p "$2" && cd "$2" && pwd)
conf=$dir/slurm.conf

logs() {
    local f
    for f in "$dir"/munge/munged.log "$dir"/slurmctld.log "$dir"/slurmd.log "$dir"/*.out; do
        [[ -s $f ]] || continue
        echo "----- $f (last 40 lines)" >&2
        tail -n 40 "$f" >&2
    done
}

die() { echo "slurm_cluster: $*" >&2; logs; exit 1; }

# wait_for SECONDS WHAT COMMAND...: polls COMMAND every 0.5 s.
wait_for() {
    local seconds=$1 what=$2
    shift 2
    local deadline=$((SECONDS + seconds))
    until "$@" >/dev/null 2>&1; do
        ((SECONDS < deadline)) || return 1
        sleep 0.5
    done
}

free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }

# start_daemon NAME COMMAND...: runs it in the background, its pid in DIR/NAME.pid.
start_daemon() {
    local name=$1
    shift
    "$@" >"$dir/$name.out" 2>&1 &
    echo $! >"$dir/$name.pid"
}

alive() { [[ -f $dir/$1.pid ]] && kill -0 "$(cat "$dir/$1.pid")" 2>/dev/null; }

stop_daemon() {
    local name=$1 pid
    [[ -f $dir/$name.pid ]] || return 0
    pid=$(cat "$dir/$name.pid")
    if kill -0 "$pid" 2>/dev/null; then
        kill -TERM "$pid" 2>/dev/null || true
        local deadline=$((SECONDS + 15))
        while kill -0 "$pid" 2>/dev/null && ((SECONDS < deadline)); do sleep 0.2; done
        kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null || true
    fi
    rm -f "$dir/$name.pid"
}

start() {
    for tool in munged mungekey munge slurmctld slurmd sbatch squeue sinfo python3; do
        command -v "$tool" >/dev/null || { echo "slurm_cluster: $tool is missing (tools/setup installs slurm-wlm and munge)" >&2; exit 3; }
    done
    [[ $(id -u) -eq 0 ]] || { echo "slurm_cluster: needs root (slurmd runs jobs as their users)" >&2; exit 3; }
    mkdir -p "$dir/munge" "$dir/state" "$dir/spool"
    chmod 0700 "$dir/munge"
    rm -f "$dir/munge/munge.key"
    mungekey --create --keyfile="$dir/munge/munge.key" 2>"$dir/munge/mungekey.out" || die "mungekey failed"
    chmod 0600 "$dir/munge/munge.key"
    local socket=$dir/munge/munge.socket
    start_daemon munged munged --foreground --force --socket="$socket" --key-file="$dir/munge/munge.key" \
        --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed"
    wait_for 20 munge bash -c "munge --socket='$socket' -n | unmunge --socket='$socket'" ||
        die "munged did not answer on $socket within 20 s"

    local host ctldPort slurmdPort cpus
    host=$(hostname -s)
    ctldPort=$(free_port)
    slurmdPort=$(free_port)
    while [[ $slurmdPort == "$ctldPort" ]]; do slurmdPort=$(free_port); done
    cpus=$(nproc)
    cat >"$conf" <<CONF
# A single-node test cluster (tests/scaleout/slurm_cluster.sh)
ClusterName=weave-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctldPort
SlurmdPort=$slurmdPort
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SwitchType=switch/none
ReturnToService=2
SlurmdParameters=config_overrides
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.daemon.pid
SlurmdPidFile=$dir/slurmd.daemon.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
MinJobAge=300
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=1000 State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
    echo "export SLURM_CONF='$conf'" >"$dir/env.sh"
    export SLURM_CONF=$conf
    start_daemon slurmctld slurmctld -D -c -f "$conf"
    wait_for 30 slurmctld scontrol ping || die "slurmctld did not answer within 30 s"
    start_daemon slurmd slurmd -D -f "$conf" -N "$host"
    wait_for 60 "node idle" bash -c '[[ $(sinfo -h -N -o %T) == idle* ]]' ||
        die "the node is not idle within 60 s: $(sinfo -N 2>&1 | tr '\n' ' ')"
    alive slurmctld && alive slurmd || die "a daemon exited"
    echo "slurm_cluster: up in $dir (node $host, $cpus CPUs, slurmctld port $ctldPort, slurmd $slurmdPort); . $dir/env.sh" >&2
}

stop() {
    export SLURM_CONF=$conf
    if alive slurmctld; then
        scancel --quiet --user="$(id -un)" 2>/dev/null || true
        wait_for 20 "queue empty" bash -c '[[ -z $(squeue -h 2>/dev/null) ]]' || echo "slurm_cluster: jobs still queued at stop" >&2
    fi
    stop_daemon slurmd
    stop_daemon slurmctld
    stop_daemon munged
    echo "slurm_cluster: stopped ($dir)" >&2
}

case $action in
start) start ;;
stop) stop ;;
logs) logs ;;
*) usage ;;
esac
