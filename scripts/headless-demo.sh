#!/usr/bin/env bash
# One complete Capture & Grade on the built-in simulated rig, without a display: a simulated
# specimen is placed, both cameras capture, the pair is graded, stored in the user's results
# database and reported. Prints where everything is.
set -euo pipefail
BUILD_DIR=${1:-BUILD}
CLI="$BUILD_DIR/bin/fabricqa-cli"
session="${XDG_DATA_HOME:-$HOME/.local/share}/fabricqa/sessions/demo_$(date -u +%Y%m%dT%H%M%SZ)"
mkdir -p "$(dirname "$session")"
echo "headless Capture & Grade on the simulated rig -> $session" >&2
"$CLI" capture-grade --out "$session" --lot DEMO --description "simulated plain-weave cotton" \
  --wrinkle-severity 0.45 --pilling-grade 3.5 --texture plain_weave > "$session.json"
echo
echo "result summary:   $session.json"
echo "result.json:      $(ls "$session"/pair_*_result/result.json)"
echo "report (PDF):     $session/report.pdf"
echo "report (CSV):     $session/report.csv"
echo "images:           $session (pair_0001_left.png, pair_0001_right.png, sidecar pair_0001.json)"
echo "results database: ${XDG_DATA_HOME:-$HOME/.local/share}/fabricqa/results.sqlite"
