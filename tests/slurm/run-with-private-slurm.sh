#!/usr/bin/env bash
# Runs a command against a private single-node Slurm cluster (private-slurm.sh) started in DIR, which is emptied
# first, and stops the cluster when it ends. On the command's failure, prints the tail of the daemons' logs.
# Usage: run-with-private-slurm.sh DIR CMD [ARGS...]
# Exit: CMD's exit code, or 77 after a "SKIP: ..." line when this host cannot run the cluster.
set -euo pipefail

if [ "$#" -lt 2 ]; then
    echo "usage: $0 DIR CMD [ARGS...]" >&2
    exit 2
fi
dir=$1
shift
case $dir in
    "" | / | "$HOME") echo "run-with-private-slurm.sh: refusing to empty '$dir'" >&2; exit 2 ;;
esac

# shellcheck source=tests/slurm/private-slurm.sh
. "$(dirname "${BASH_SOURCE[0]}")/private-slurm.sh"
trap private_slurm_stop EXIT
trap 'exit 129' HUP
trap 'exit 130' INT
trap 'exit 143' TERM

rm -rf "$dir"
rc=0
private_slurm_start "$dir" || rc=$?
[ "$rc" -eq 0 ] || exit "$rc"

"$@" || rc=$?
if [ "$rc" -ne 0 ]; then
    echo "run-with-private-slurm.sh: '$*' exited with $rc" >&2
    private_slurm_logs 30 >&2
fi
exit "$rc"
