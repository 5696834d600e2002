// SPDX-License-Identifier: GPL-3.0-or-later
// The ATmega328P board of the reference firmware on bare avr-libc (an Arduino
// Uno or Nano at 16 MHz): USART0, Timer0 as the clock, the ADC, the actuator
// pins and the epoch counter in EEPROM. Pin map: firmware/README.md.
#ifndef HCFW_HAL_AVR_H
#define HCFW_HAL_AVR_H

#include <stddef.h>
#include <stdint.h>

#include "hcfw.h"

#define BOARD_BAUD 1000000UL

/// Sets up the clock, the UART, the ADC and the outputs (all at rest); returns
/// the cause of this start as the RESET event names it.
const char* board_init(void);
/// The epoch of this start: the one in EEPROM plus one, written back.
uint32_t board_next_epoch(void);

uint32_t board_millis(void);
/// 4 us resolution.
uint32_t board_micros(void);

/// The latest 10-bit reading of ADC0..ADC4 (AVcc reference); the ADC
/// converts them in turn in the background, each at most 0.52 ms old.
uint16_t board_adc(uint8_t channel);

/// Bytes received from the host, at most `max`; returns how many.
uint8_t board_read(char* buf, uint8_t max);
/// Queues bytes for the host, waiting while the transmit buffer is full.
void board_write(const char* data, size_t size);
size_t board_tx_free(void);

/// Drives the valves, the proportional set points (PWM over 0..their highest
/// setting in `cfg`), the heater and the safe-state LED.
void board_set_outputs(const hcfw_outputs* out, const hcfw_config* cfg);

#endif
