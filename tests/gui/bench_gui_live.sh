#!/usr/bin/env bash
# Runs bench_gui_live (the live view's CPU cost and the window's responsiveness during a run,
# per live-view mode) under its own Xvfb and writes the section "GUI live view" of
# docs/performance.md (between its markers; appended if missing).
#   tests/gui/bench_gui_live.sh [--print] [BUILD_DIR] [CASE.json] [SPACING]
# --print: the section on standard output instead (tools/report/performance.md.in uses that);
# --table: only the measured table (for a further case or spacing under the same section).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
print=0
if [[ "${1:-}" == "--print" ]]; then
  print=1
  shift
elif [[ "${1:-}" == "--table" ]]; then
  print=2
  shift
fi
build="${1:-$root/build}"
shift || true
# Our own Xvfb (not xvfb-run), so that the benchmark can read the X server's CPU time too.
display=":$(( 90 + RANDOM % 400 ))"
Xvfb "$display" -screen 0 1600x1200x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
trap 'kill "$xvfb" 2>/dev/null || true' EXIT
for _ in $(seq 50); do xdpyinfo -display "$display" >/dev/null 2>&1 && break; sleep 0.1; done
out="$(DISPLAY="$display" SHELLSPH_XSERVER_PID="$xvfb" OMP_NUM_THREADS=1 QT_QPA_PLATFORM=xcb \
  "$build/tests/gui/bench_gui_live" "$@")"
if ((print == 2)); then
  echo "$out"
  exit 0
fi
section="$(cat <<TEXT
## GUI live view

Measured by \`tests/gui/bench_gui_live.sh\` (Xvfb + llvmpipe
software OpenGL, OMP_NUM_THREADS=1; date and machine: the document's header): the case is run through the main window's Run action once
per live-view mode (Run > Live view). Display = the GUI thread + Mesa's llvmpipe threads;
solver = the rest of the process (the solver thread); X server = the Xvfb process the window
draws into (display cost outside the GUI process). Each mode's CPU figures come from one run,
so their ratio does not depend on the machine's load; wall times do (the load average is
printed). Gaps: the longest interval between two ticks of a 10 ms timer on the GUI thread. The
goal (issue 16): in the automatic mode the display costs at most 10 % of the solver's CPU.

$out
TEXT
)"
if ((print)); then
  echo "$section"
  exit 0
fi
echo "$section"
python3 - "$root/docs/performance.md" "$section" <<'PY'
import os, re, sys
doc, section = sys.argv[1], sys.argv[2]
begin, end = "<!-- bench_gui_live begin -->", "<!-- bench_gui_live end -->"
block = f"{begin}\n{section.strip()}\n{end}"
text = open(doc).read() if os.path.exists(doc) else ""
if begin in text:
    text = re.sub(re.escape(begin) + ".*?" + re.escape(end), lambda m: block, text, flags=re.S)
else:
    text = text.rstrip() + "\n\n" + block + "\n"
open(doc, "w").write(text)
PY
