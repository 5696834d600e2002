#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# HydroCast test run. Installs what is missing, configures and builds into
# build/ (release, g++) and build/asan (ASan + UBSan, core only), then runs
# the default labels: core, io, ui, e2e, and the core tests under sanitizers.
#   scripts/test.sh          default run (CI)
#   scripts/test.sh --all    also soak, bench and fuzz (clang build in build/fuzz)
set -euo pipefail
cd "$(dirname "$0")/.."
ALL=0
for a in "$@"; do
  case "$a" in
    --all) ALL=1 ;;
    -h|--help) sed -n '3,8p' "$0"; exit 0 ;;
    *) echo "test.sh: unknown option $a" >&2; exit 2 ;;
  esac
done

scripts/install-deps.sh
JOBS=$(nproc)
LAUNCHER=()
if command -v ccache >/dev/null 2>&1; then
  # relative paths and no working directory in the hash: a fresh clone elsewhere hits the cache;
  # the sloppiness lets ccache cache the tests' precompiled headers and the sources that use them
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1 CCACHE_MAXSIZE="${CCACHE_MAXSIZE:-5G}"
  export CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
  LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
start=$(date +%s)

# benchmarks and soak tests are built only when they run (--all)
EXTRA=OFF
if [ "$ALL" -eq 1 ]; then EXTRA=ON; fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DHC_BENCH=$EXTRA -DHC_SOAK=$EXTRA "${LAUNCHER[@]}" >/dev/null
cmake --build build -j "$JOBS"
# the sanitizer tree: -O1 with line tables only (what ASan and UBSan need for their reports; about 0.4 x
# the compile time of -O2 -g), and only the executables of its tests (no CLI, no end-to-end tests)
cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHC_SANITIZE=ON -DHC_WITH_QT=OFF \
  -DHC_WITH_MPI=OFF -DHC_BENCH=OFF -DHC_SOAK=OFF -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" "${LAUNCHER[@]}" >/dev/null
ASAN_TARGETS=()
while read -r t; do
  if ninja -C build/asan -t query "$t" >/dev/null 2>&1; then ASAN_TARGETS+=("$t"); fi
done < <(ctest --test-dir build/asan -L '^core$' -LE '^(soak|bench|fuzz)$' -N | sed -n 's/^ *Test *#[0-9]*: *//p')
cmake --build build/asan -j "$JOBS" --target "${ASAN_TARGETS[@]}"
echo "test.sh: build took $(( $(date +%s) - start )) s"

export QT_QPA_PLATFORM=offscreen
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
ctest --test-dir build -L '^(core|io|ui|e2e)$' -LE '^(soak|bench|fuzz)$' --output-on-failure -j "$JOBS" || status=1
ctest --test-dir build/asan -L '^core$' -LE '^(soak|bench|fuzz)$' --output-on-failure -j "$JOBS" || status=1

if [ "$ALL" -eq 1 ]; then
  ctest --test-dir build -L '^(soak|bench)$' --output-on-failure || status=1
  cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHC_FUZZ=ON -DHC_WITH_QT=OFF \
    -DHC_WITH_MPI=OFF -DHC_BENCH=OFF -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 >/dev/null
  cmake --build build/fuzz -j "$JOBS"
  ctest --test-dir build/fuzz -L '^fuzz$' --output-on-failure || status=1
fi
echo "test.sh: total $(( $(date +%s) - start )) s"
exit $status
