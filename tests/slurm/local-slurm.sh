#!/bin/bash
# A real single-node Slurm (Debian's slurm-wlm: munged, slurmctld, slurmd) living entirely in
# one folder, for tests: no systemd, no /etc/slurm, free ports.
#   local-slurm.sh start DIR   start the daemons under DIR (made if missing); prints
#                              "SLURM_CONF=DIR/slurm.conf" once the node is idle; exit 0.
#                              Exit 77 (with a reason on stderr) when Slurm cannot run here.
#   local-slurm.sh start DIR OWNER_PID   the same, and the daemons are stopped once process
#                              OWNER_PID has gone (a test killed by its timeout leaks nothing).
#   local-slurm.sh stop DIR    stop the daemons by the pids in their pid files (always safe).
# Needs root (slurmd runs jobs as the submitting user and must be able to switch users).
set -u
cmd=${1:-} S=${2:-} owner=${3:-}
[ -n "$cmd" ] && [ -n "$S" ] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }

skip() { echo "local-slurm: $*" >&2; exit 77; }

# Gone, or a zombie (exited; its parent, init here, reaps it when it will).
gone() { [ ! -e "/proc/$1" ] || [ "$(sed 's/.*) //' "/proc/$1/stat" 2>/dev/null | cut -c1)" = Z ]; }

stop() {
    # slurmd first (it reports to slurmctld), then slurmctld, then munged.
    for name in slurmd slurmctld munged; do
        local f="$S/$name.pid"
        [ -s "$f" ] || continue
        local pid; pid=$(cat "$f")
        # Only the daemon this folder started: its command line names this folder's files.
        if [ -r "/proc/$pid/cmdline" ] && tr '\0' ' ' <"/proc/$pid/cmdline" | grep -q "$name"; then
            kill "$pid" 2>/dev/null
            for _ in $(seq 50); do gone "$pid" && break; sleep 0.1; done
            kill -9 "$pid" 2>/dev/null
        fi
        rm -f "$f"
    done
}

if [ "$cmd" = stop ]; then
    stop
    exit 0
fi
[ "$cmd" = start ] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }

for b in munged slurmctld slurmd sbatch squeue scontrol sinfo python3; do
    command -v "$b" >/dev/null 2>&1 || skip "$b not found (Debian packages slurmctld slurmd slurm-client munge)"
done
[ "$(id -u)" = 0 ] || skip "needs root to run slurmd (it switches to the submitting user)"

mkdir -p "$S" && S=$(cd "$S" && pwd) || skip "cannot make $S"
mkdir -p "$S/munge" "$S/state" "$S/spool" "$S/log"
chmod 700 "$S/munge" "$S/log"
host=$(hostname -s)
read -r p1 p2 < <(python3 -c 'import socket
s=[socket.socket() for _ in range(2)]
[x.bind(("", 0)) for x in s]
print(*[x.getsockname()[1] for x in s])')
cpus=$(nproc)
mem=$(awk '/^MemTotal:/ { print int($2 / 1024 * 0.9) }' /proc/meminfo)

# munge: a private key and socket.
head -c 1024 /dev/urandom >"$S/munge/munge.key"
chmod 400 "$S/munge/munge.key"
munged --key-file="$S/munge/munge.key" --socket="$S/munge/munge.socket" --pid-file="$S/munged.pid" \
    --log-file="$S/log/munged.log" --seed-file="$S/munge/munged.seed" --force 2>"$S/log/munged.err" ||
    { cat "$S/log/munged.err" >&2; skip "munged does not start (see $S/log)"; }

cat >"$S/slurm.conf" <<CONF
ClusterName=terraplantest
SlurmctldHost=$host
SlurmctldPort=$p1
SlurmdPort=$p2
AuthType=auth/munge
AuthInfo=socket=$S/munge/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$S/state
SlurmdSpoolDir=$S/spool
SlurmctldPidFile=$S/slurmctld.pid
SlurmdPidFile=$S/slurmd.pid
SlurmctldLogFile=$S/log/slurmctld.log
SlurmdLogFile=$S/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
MinJobAge=600
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$S/slurm.conf"
slurmctld 2>"$S/log/slurmctld.err" || { stop; skip "slurmctld does not start (see $S/log)"; }
slurmd 2>"$S/log/slurmd.err" || { stop; skip "slurmd does not start (see $S/log)"; }
for _ in $(seq 100); do
    state=$(sinfo -h -N -o '%T' 2>/dev/null | head -n1)
    if [ "$state" = idle ]; then
        if [ -n "$owner" ]; then
            # A watcher of its own session, holding none of the caller's files open.
            setsid bash -c 'while kill -0 "$1" 2>/dev/null && [ -e "$2/slurm.conf" ]; do sleep 2; done
                            "$0" stop "$2"' "$0" "$owner" "$S" </dev/null >/dev/null 2>&1 &
        fi
        echo "SLURM_CONF=$SLURM_CONF"
        exit 0
    fi
    sleep 0.2
done
stop
skip "the node did not come up idle within 20 s (state '${state:-none}'; see $S/log)"
