#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# HydroCast: the one complete list of Debian 12 packages that the build, the
# tests, the fuzzers and the benchmarks need. Idempotent: installs only what
# is missing. Run as root (or with sudo available).
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build pkg-config git ccache lld
  clang-14 libclang-rt-14-dev clang-format
  # firmware cross-build (ATmega328P)
  gcc-avr avr-libc binutils-avr
  # libraries
  libeigen3-dev libboost-dev nlohmann-json3-dev libsqlite3-dev sqlite3
  libgtest-dev libgmock-dev libbenchmark-dev
  libfann-dev libopenmpi-dev openmpi-bin libmodbus-dev
  # Qt 6
  qt6-base-dev qt6-base-dev-tools qt6-serialport-dev qt6-serialbus-dev
  qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools qt6-svg-dev qt6-charts-dev libgl-dev
  # Qt Charts' CMake package needs Qt OpenGL's, which qt6-charts-dev does not pull in
  libqt6opengl6-dev
  # test peers and viewers
  socat mbpoll xvfb xauth poppler-utils imagemagick lintian desktop-file-utils
  # qtbase's own German and Chinese strings, loaded by the desktop app when present
  qt6-translations-l10n
  fonts-dejavu-core fonts-noto-cjk
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} missing packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
