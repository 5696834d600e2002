# SPDX-License-Identifier: GPL-3.0-or-later
# firmware/: the reference firmware of the DAQ line protocol (docs/daq-protocol.md,
# "Reference firmware"). Here the portable core as a host C99 library (tests/firmware
# checks it against core/daq) and the ATmega328P cross-build as the target
# firmware_avr (not part of all; skipped with a message where avr-gcc is missing).
add_library(hcfw STATIC src/hcfw.c)
target_include_directories(hcfw PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
set_target_properties(hcfw PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
  POSITION_INDEPENDENT_CODE ON)
hc_target_defaults(hcfw)

add_custom_target(firmware_avr
  COMMAND ${CMAKE_COMMAND} -E env HCFW_SKIP_STATUS=0
          bash ${CMAKE_CURRENT_SOURCE_DIR}/avr/build.sh ${CMAKE_BINARY_DIR}/firmware-avr
  COMMENT "Reference firmware for the ATmega328P (avr-gcc -Os)"
  VERBATIM USES_TERMINAL)
