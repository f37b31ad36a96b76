# shellcheck shell=bash
# A private single-node Slurm cluster for tests: slurmctld and slurmd in the foreground of this shell, with a
# generated slurm.conf and all their state, spool, pid and log files under one directory, on random free ports,
# without munge (auth/none) or systemd. Facts it relies on (Debian 12, Slurm 22.05): the node is idle about 1 s
# after the start; CPUs must not exceed the real count (else the node is "inval"); with only a loopback address
# the daemons retry for about 10 s and exit ("Unable to bind listen port"); client commands can hang when a
# daemon dies, hence `timeout` around them.
#
# Sourced, not run (works under set -euo pipefail):
#     . tests/slurm/private-slurm.sh
#     trap private_slurm_stop EXIT
#     private_slurm_start "$dir" || exit $?   # 0: the node is idle, SLURM_CONF exported; 77: "SKIP: ..." printed

_private_slurm_pids=()
_private_slurm_dir=""

# Prints the path of a Slurm program; the daemons are in /usr/sbin, not on a plain user's PATH.
_private_slurm_bin() {
    PATH="$PATH:/usr/sbin:/usr/local/sbin:/sbin" command -v "$1"
}

# True when the host has an IPv4 address other than loopback: with only lo the daemons cannot bind their ports.
_private_slurm_has_address() {
    if command -v ip >/dev/null; then
        ip -o -4 addr 2>/dev/null | awk '$2 != "lo" { found = 1 } END { exit !found }'
    else
        hostname -I 2>/dev/null | tr ' ' '\n' | awk '/^[0-9.]+$/ && !/^127\./ { found = 1 } END { exit !found }'
    fi
}

# Prints two distinct free TCP ports.
_private_slurm_free_ports() {
    python3 -c 'import socket
socks = [socket.socket() for _ in range(2)]
for s in socks:
    s.bind(("", 0))
print(*(s.getsockname()[1] for s in socks))'
}

# Writes slurm.conf for the ports $1 (slurmctld) and $2 (slurmd).
_private_slurm_write_conf() {
    local dir=$_private_slurm_dir user
    user=$(id -un) || return
    cat >"$dir/slurm.conf" <<CONF
ClusterName=test
SlurmctldHost=localhost
SlurmctldPort=$1
SlurmdPort=$2
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/none
CredType=cred/none
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
SchedulerParameters=sched_interval=1
ReturnToService=2
MinJobAge=5
MailProg=/bin/true
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=1000 State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
}

# True while process $1 runs (a child that exited but was not waited for is a zombie: not running).
_private_slurm_running() {
    local stat
    stat=$(ps -o stat= -p "$1" 2>/dev/null) || return 1
    [[ $stat != Z* ]]
}

# True when every daemon started so far still runs.
_private_slurm_alive() {
    local pid
    for pid in "${_private_slurm_pids[@]}"; do
        _private_slurm_running "$pid" || return 1
    done
}

# Waits (at most 30 s) until the node is idle; false when a daemon exits or the deadline passes.
_private_slurm_wait_idle() {
    local deadline=$((SECONDS + 30))
    while [ "$SECONDS" -lt "$deadline" ] && _private_slurm_alive; do
        [ "$(timeout 5 sinfo -h -o %t 2>/dev/null)" = idle ] && return 0
        sleep 0.5
    done
    return 1
}

# Prints the last N (default 30) lines of each daemon's log (of its standard output and error if it has no log).
private_slurm_logs() {
    local daemon file
    for daemon in slurmctld slurmd; do
        file=$_private_slurm_dir/$daemon.log
        [ -s "$file" ] || file=$_private_slurm_dir/$daemon.out
        [ -s "$file" ] || continue
        echo "--- $file"
        tail -n "${1:-30}" "$file"
    done
}

# Prints the SKIP line $1 on stderr (with the daemons' logs when $2 is "logs"), stops the daemons, returns 77.
_private_slurm_skip() {
    echo "SKIP: $1" >&2
    [ "${2:-}" != logs ] || private_slurm_logs 10 >&2
    private_slurm_stop
    return 77
}

# Returns 0 when this host can run the cluster, else 77 after a "SKIP: ..." line.
_private_slurm_check_host() {
    local prog
    for prog in slurmctld slurmd sinfo sbatch; do
        if ! _private_slurm_bin "$prog" >/dev/null; then
            _private_slurm_skip "no $prog (scripts/install-deps.sh installs it)"
            return
        fi
    done
    _private_slurm_has_address && return 0
    _private_slurm_skip "no non-loopback IPv4 address: the Slurm daemons cannot bind their ports"
}

# Starts the cluster in DIR (created if missing) and waits until its node is idle. Exports SLURM_CONF and
# PARALLEL_HOME. Returns 0, or 77 with a "SKIP: ..." line on stderr when this host cannot run the cluster.
private_slurm_start() {
    local dir ports
    local -a port
    mkdir -p "$1" && dir=$(cd "$1" && pwd) || return
    _private_slurm_dir=$dir
    _private_slurm_check_host || return
    mkdir -p "$dir/state" "$dir/spool" "$dir/parallel" && ports=$(_private_slurm_free_ports) || return
    read -r -a port <<<"$ports" && _private_slurm_write_conf "${port[0]}" "${port[1]}" || return
    export SLURM_CONF=$dir/slurm.conf PARALLEL_HOME=$dir/parallel
    "$(_private_slurm_bin slurmctld)" -D -c -f "$SLURM_CONF" </dev/null >"$dir/slurmctld.out" 2>&1 &
    _private_slurm_pids+=($!)
    "$(_private_slurm_bin slurmd)" -D -N localhost -f "$SLURM_CONF" </dev/null >"$dir/slurmd.out" 2>&1 &
    _private_slurm_pids+=($!)
    _private_slurm_wait_idle || _private_slurm_skip "the private Slurm node in $dir did not become idle" logs
}

# Stops every daemon started by private_slurm_start, newest first: SIGTERM, then SIGKILL after 5 s.
# Idempotent, never fails, safe in an EXIT trap.
private_slurm_stop() {
    local i pid deadline
    for ((i = ${#_private_slurm_pids[@]} - 1; i >= 0; i--)); do
        pid=${_private_slurm_pids[i]}
        kill -TERM "$pid" 2>/dev/null || true
        deadline=$((SECONDS + 5))
        while _private_slurm_running "$pid" && [ "$SECONDS" -lt "$deadline" ]; do
            sleep 0.2
        done
        kill -KILL "$pid" 2>/dev/null || true
        wait "$pid" 2>/dev/null || true
    done
    _private_slurm_pids=()
}

