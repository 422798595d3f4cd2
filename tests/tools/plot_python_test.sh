#!/usr/bin/env bash
# Test: the plot scripts run when started directly, whatever `python3` the PATH finds: a Python
# without matplotlib (here: Debian's with -S, no site packages) runs the script again under
# /usr/bin/python3; when no Python has matplotlib the script says which Python to use.
#   plot_python_test.sh SOURCE_DIR
set -euo pipefail
src="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
if ! /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  echo "skipped: Debian's python3-matplotlib is not installed (scripts/setup installs it)"; exit 77
fi
printf 'tick,explore,approach\n0,3,0\n10,2,1\n20,1,2\n' > "$work/states.csv"
# Directly, as a user runs it.
"$src/scripts/plot_states.py" "$work/states.csv" --states explore approach --out "$work/direct.png" > /dev/null
test -s "$work/direct.png" || { echo "FAIL: run directly, no plot"; exit 1; }
# From a Python that lacks matplotlib: run again under /usr/bin/python3.
/usr/bin/python3 -S "$src/scripts/plot_states.py" "$work/states.csv" --states explore approach --out "$work/reexec.png" > /dev/null
test -s "$work/reexec.png" || { echo "FAIL: no plot after running again under /usr/bin/python3"; exit 1; }
# No Python with matplotlib at all: the message names the Python to use, exit status 1.
set +e
message=$(SWARMANOID_PLOT_PYTHON=/nonexistent/python3 /usr/bin/python3 -S "$src/scripts/plot_box.py" x.csv --out "$work/x.png" 2>&1)
status=$?
set -e
[ "$status" -eq 1 ] || { echo "FAIL: exit status $status, expected 1: $message"; exit 1; }
case "$message" in
  *"plot_box.py: this Python ("*") has no matplotlib, nor has /nonexistent/python3; install Debian's python3-matplotlib (scripts/setup does) and run /nonexistent/python3 scripts/plot_box.py"*) ;;
  *) echo "FAIL: unexpected message: $message"; exit 1;;
esac
echo "plot scripts: ok"
