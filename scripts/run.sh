#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# HydroCast main job: installs what is missing, builds into build/ and opens
# the desktop app on the built-in simulated rig. Where there is no display it
# says so and runs the headless demo instead: simulate a campaign on the
# digital twin, train the cascade with the quick search, evaluate it, and
# write the report as build/demo/report.html and build/demo/report.pdf.
#   scripts/run.sh              app, or the demo without a display
#   scripts/run.sh --demo       the headless demo in any case
#   scripts/run.sh --strokes N  demo campaign size (default 540; 2700 = the paper's full matrix)
set -euo pipefail
cd "$(dirname "$0")/.."
DEMO=0
STROKES=540
while [ $# -gt 0 ]; do
  case "$1" in
    --demo) DEMO=1 ;;
    --strokes) STROKES="$2"; shift ;;
    -h|--help) sed -n '3,11p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

scripts/install-deps.sh
LAUNCHER=()
if command -v ccache >/dev/null 2>&1; then
  # relative paths and no working directory in the hash: a fresh clone elsewhere hits the cache
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1 CCACHE_MAXSIZE="${CCACHE_MAXSIZE:-5G}"
  LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "${LAUNCHER[@]}" >/dev/null
# only what the app and the demo run (no tests, no benchmarks): the app, the CLI, the rig device
TARGETS=()
for t in hydrocast hydrocast-cli hydrocast-rig; do
  if ninja -C build -t query "$t" >/dev/null 2>&1; then TARGETS+=("$t"); fi
done
cmake --build build -j "$(nproc)" --target "${TARGETS[@]}"
BIN=build/bin

if [ "$DEMO" -eq 0 ] && [ -x "$BIN/hydrocast" ]; then
  if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
    exec "$BIN/hydrocast"
  fi
  echo "run.sh: no display (DISPLAY and WAYLAND_DISPLAY are unset): running the headless demo instead."
elif [ "$DEMO" -eq 0 ]; then
  echo "run.sh: the desktop app is not part of this build: running the headless demo."
fi

OUT=build/demo
mkdir -p "$OUT"
has() { "$BIN/hydrocast-cli" --help | grep -q "^  $1 "; }
CAMPAIGN="$OUT/demo.hcdb"
rm -f "$CAMPAIGN"
echo "== simulate: $STROKES strokes of the paper's protocol on the rig twin"
"$BIN/hydrocast-cli" simulate --strokes "$STROKES" --campaign "$CAMPAIGN"
"$BIN/hydrocast-cli" export-csv --campaign "$CAMPAIGN" --out "$OUT/demo.csv"
echo "   samples as CSV: $OUT/demo.csv"
if has train; then
  echo "== train: the three-stage cascade and its baselines, quick search, Levenberg-Marquardt"
  "$BIN/hydrocast-cli" train --campaign "$CAMPAIGN" --search quick --preset lm --out "$OUT/model.json"
  if has evaluate; then
    echo "== evaluate on the test strokes"
    "$BIN/hydrocast-cli" evaluate --campaign "$CAMPAIGN" --model "$OUT/model.json"
  fi
  if has report; then
    echo "== report"
    "$BIN/hydrocast-cli" report --campaign "$CAMPAIGN" --model "$OUT/model.json" --out "$OUT/report.html"
    "$BIN/hydrocast-cli" report --campaign "$CAMPAIGN" --model "$OUT/model.json" --out "$OUT/report.pdf"
  fi
fi
echo "== demo done; files in $OUT"
