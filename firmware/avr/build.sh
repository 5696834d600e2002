#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the reference firmware for the ATmega328P (the portable core, the
# avr-libc board, main.c) with avr-gcc -Os and reports its flash and static RAM
# use: flash = .text + .data, RAM = .data + .bss (+ .noinit). Fails when either
# exceeds the chip (32768 bytes of flash, 2048 of RAM).
# Usage: build.sh OUT_DIR. Without avr-gcc it says so and exits with
# $HCFW_SKIP_STATUS (default 77, the skip code of the ctest test).
set -euo pipefail
out=${1:?usage: build.sh OUT_DIR}
avr_dir=$(cd "$(dirname "$0")" && pwd)
fw_dir=$(dirname "$avr_dir")
cc=${AVR_GCC:-avr-gcc}
size=${AVR_SIZE:-avr-size}

if ! command -v "$cc" >/dev/null 2>&1 || ! command -v "$size" >/dev/null 2>&1; then
  echo "avr-gcc not found: skipping the ATmega328P build"
  exit "${HCFW_SKIP_STATUS:-77}"
fi

mkdir -p "$out"
elf="$out/hcfw-atmega328p.elf"
"$cc" -mmcu=atmega328p -Os -DF_CPU=16000000UL -std=c99 -Wall -Wextra -Wpedantic -Werror \
  -ffunction-sections -fdata-sections -Wl,--gc-sections \
  -I"$fw_dir/include" "$fw_dir/src/hcfw.c" "$avr_dir/hal_avr.c" "$avr_dir/main.c" -o "$elf"
if command -v avr-objcopy >/dev/null 2>&1; then
  avr-objcopy -O ihex -R .eeprom "$elf" "$out/hcfw-atmega328p.hex"
fi

"$size" -A "$elf" | awk -v elf="$elf" '
  $1 == ".text" { text = $2 }
  $1 == ".data" { data = $2 }
  $1 == ".bss" { bss = $2 }
  $1 == ".noinit" { noinit = $2 }
  END {
    flash = text + data
    ram = data + bss + noinit
    printf "%s\n", elf
    printf "ATmega328P flash: %d bytes (%.1f %% of 32768) = .text %d + .data %d\n", flash, 100 * flash / 32768, text, data
    printf "ATmega328P RAM:   %d bytes (%.1f %% of 2048) = .data %d + .bss %d + .noinit %d, stack not included\n", ram, 100 * ram / 2048, data, bss, noinit
    if (flash > 32768 || ram > 2048) { print "the firmware does not fit the ATmega328P"; exit 1 }
  }'
