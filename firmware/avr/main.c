// SPDX-License-Identifier: GPL-3.0-or-later
// The reference firmware on an ATmega328P: five 0.5-4.5 V transmitters on
// ADC0..ADC4 (cap pressure, rod pressure, inlet flow, oil temperature,
// displacement), the host on USART0 at 1 Mbaud, up to 500 Hz. The AVR's own
// watchdog reboots a hung loop (the next RESET event says "watchdog reboot").
#include <avr/interrupt.h>
#include <avr/wdt.h>

#include "hal_avr.h"
#include "hcfw.h"

static hcfw g_dev;
static hcfw_config g_cfg;

static uint32_t hal_millis(void* ctx) {
  (void)ctx;
  return board_millis();
}

static uint32_t hal_micros(void* ctx) {
  (void)ctx;
  return board_micros();
}

static void hal_read_inputs(void* ctx, int32_t counts[HCFW_CHANNELS]) {
  uint8_t i;
  (void)ctx;
  for (i = 0; i < HCFW_CHANNELS; ++i) {
    // 10 bits of 5 V: 0.5 V = 102, 4.5 V = 921 span the sensor's range;
    // below 0.25 V or above 4.75 V the loop is broken (no value)
    const hcfw_scaling s = {102, 921, g_cfg.range[i].lo, g_cfg.range[i].hi, 51, 972};
    counts[i] = hcfw_scale(&s, board_adc(i));
  }
}

static void hal_write(void* ctx, const char* data, size_t size) {
  (void)ctx;
  board_write(data, size);
}

static size_t hal_tx_free(void* ctx) {
  (void)ctx;
  return board_tx_free();
}

static void hal_set_outputs(void* ctx, const hcfw_outputs* out) {
  (void)ctx;
  board_set_outputs(out, &g_cfg);
}

static const hcfw_hal g_hal = {NULL,      hal_millis,  hal_micros,     hal_read_inputs,
                               hal_write, hal_tx_free, hal_set_outputs};

int main(void) {
  const char* cause = board_init();
  const uint32_t epoch = board_next_epoch();

  hcfw_config_defaults(&g_cfg);
  g_cfg.rig_id = "HC-AVR-01";
  g_cfg.rate_hz = 100;
  g_cfg.max_rate_hz = 500;

  sei();
  hcfw_init(&g_dev, &g_hal, &g_cfg, epoch, cause);
  wdt_enable(WDTO_250MS);
  for (;;) {
    char buf[16];
    const uint8_t n = board_read(buf, sizeof buf);
    if (n != 0) hcfw_receive(&g_dev, buf, n);
    hcfw_poll(&g_dev);
    wdt_reset();
  }
}
