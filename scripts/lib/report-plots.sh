# The report's plots for the scripts that run ompl_dirt_report: scripts/benchmark_frame.py DB --plots DIR --markdown
# OUT.md draws them with matplotlib and links them at the end of the report. Sourced, not run:
# `source scripts/lib/report-plots.sh`. The interpreter is $PYTHON if set, else Debian's /usr/bin/python3 (where
# python3-matplotlib is; the build chooses it too), else python3.

ompl_dirt_python="${PYTHON:-$(command -v /usr/bin/python3 || command -v python3 || echo python3)}"
ompl_dirt_report_plots="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/benchmark_frame.py"
