# SPDX-License-Identifier: GPL-3.0-or-later
# tests/firmware: the reference firmware's core (firmware/) against HydroCast's
# own codec (core/daq), and its ATmega328P build with the flash and RAM it takes
# (skipped where avr-gcc is missing).
hc_gtest(test_firmware LABELS core
  SOURCES test_firmware.cpp
  DEPS hcfw hc_daq)

add_test(NAME firmware_avr_build
  COMMAND bash ${PROJECT_SOURCE_DIR}/firmware/avr/build.sh ${CMAKE_BINARY_DIR}/firmware-avr)
set_tests_properties(firmware_avr_build PROPERTIES LABELS core SKIP_RETURN_CODE 77 TIMEOUT 300)
