#!/usr/bin/env bash
# KillWhen.sh SIGNAL PATTERN REGEX -- COMMAND...
# Runs COMMAND and sends it SIGNAL (KILL, INT, TERM) as soon as a file matching the glob PATTERN exists and, unless
# REGEX is empty, holds a line matching the extended regular expression REGEX: a kill at a moment the test chooses,
# not after a delay. COMMAND's stdout and stderr go to KillWhen.out and KillWhen.err in the working directory.
# Prints "signalled: exit code N" (N is COMMAND's exit code afterwards) and exits 0. Exits 1 with a message when
# COMMAND ends before the moment comes, or when it has not come within 120 s.
set -u
if [ $# -lt 5 ] || [ "$4" != "--" ]; then
    echo "usage: KillWhen.sh SIGNAL PATTERN REGEX -- COMMAND..." >&2
    exit 2
fi
signal=$1 pattern=$2 regex=$3
shift 4

"$@" > KillWhen.out 2> KillWhen.err &
pid=$!

# The moment has come when a file matching the pattern exists and (with a regex) holds a matching line.
arrived() {
    local file
    for file in $pattern; do
        [ -e "$file" ] || continue
        if [ -z "$regex" ] || grep -Eq -- "$regex" "$file" 2> /dev/null; then
            return 0
        fi
    done
    return 1
}

for _ in $(seq 1 24000); do  # 24000 x 5 ms = 120 s
    if arrived; then
        kill -s "$signal" "$pid"
        { wait "$pid"; } 2> /dev/null  # no "Killed" line from bash
        echo "signalled: exit code $?"
        exit 0
    fi
    if ! kill -0 "$pid" 2> /dev/null; then
        wait "$pid"
        echo "KillWhen.sh: '$*' ended (exit code $?) before '$pattern' held '$regex'" >&2
        exit 1
    fi
    sleep 0.005
done
kill -s KILL "$pid"
{ wait "$pid"; } 2> /dev/null
echo "KillWhen.sh: '$pattern' did not hold '$regex' within 120 s; '$*' killed" >&2
exit 1
