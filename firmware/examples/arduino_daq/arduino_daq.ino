// SPDX-License-Identifier: GPL-3.0-or-later
// The reference firmware as an Arduino sketch (Uno, Nano or any board with
// five analogue inputs): A0 cap pressure, A1 rod pressure, A2 inlet flow, A3 oil
// temperature, A4 piston displacement, each a 0.5-4.5 V transmitter over the
// range the hello announces; the valves, the heater and the proportional set
// points on the pins of firmware/README.md. Build: copy firmware/include/hcfw.h
// and firmware/src/hcfw.c next to this file.
#include <EEPROM.h>

#include "hcfw.h"

namespace {

const uint8_t kAnalogue[HCFW_CHANNELS] = {A0, A1, A2, A3, A4};
const uint8_t kV7Extend = 2, kV7Retract = 4, kV17Extend = 7, kV17Retract = 8;
const uint8_t kShutoff26 = 5, kHeater = 12, kSafeLed = 13;
const uint8_t kRelief25 = 9, kRelief23 = 10, kThrottle9 = 11, kValve8 = 3;  // PWM
const int kEpochAddress = 0;                                                // EEPROM, 4 bytes

hcfw device;
hcfw_config config;

/// 0..255 over a set point's 0..highest setting.
int pwm_of(int32_t value, int32_t highest) {
  if (value <= 0 || highest <= 0) return 0;
  return value >= highest ? 255 : static_cast<int>(value * 255L / highest);
}

uint32_t board_millis(void*) { return millis(); }
uint32_t board_micros(void*) { return micros(); }

void board_read_inputs(void*, int32_t counts[HCFW_CHANNELS]) {
  for (uint8_t i = 0; i < HCFW_CHANNELS; ++i) {
    // 10 bits of 5 V: 0.5 V reads 102 and 4.5 V 921; outside 0.25..4.75 V the loop is broken
    const hcfw_scaling s = {102, 921, config.range[i].lo, config.range[i].hi, 51, 972};
    counts[i] = hcfw_scale(&s, static_cast<uint16_t>(analogRead(kAnalogue[i])));
  }
}

void board_write(void*, const char* data, size_t size) {
  Serial.write(reinterpret_cast<const uint8_t*>(data), size);
}
size_t board_tx_free(void*) { return static_cast<size_t>(Serial.availableForWrite()); }

void board_set_outputs(void*, const hcfw_outputs* o) {
  digitalWrite(kV7Extend, o->v7 == HCFW_EXTEND ? HIGH : LOW);
  digitalWrite(kV7Retract, o->v7 == HCFW_RETRACT ? HIGH : LOW);
  digitalWrite(kV17Extend, o->v17 == HCFW_EXTEND ? HIGH : LOW);
  digitalWrite(kV17Retract, o->v17 == HCFW_RETRACT ? HIGH : LOW);
  digitalWrite(kShutoff26, o->sv26_closed ? HIGH : LOW);
  digitalWrite(kHeater, o->heater_on ? HIGH : LOW);
  digitalWrite(kSafeLed, o->safe ? HIGH : LOW);
  analogWrite(kRelief25, pwm_of(o->rv25_kpa, config.rv25_max_kpa));
  analogWrite(kRelief23, pwm_of(o->rv23_kpa, config.rv23_max_kpa));
  analogWrite(kThrottle9, pwm_of(o->th9_ml_min, config.th9_max_ml_min));
  analogWrite(kValve8, pwm_of(o->sc8_ml_min, config.sc8_max_ml_min));
}

const hcfw_hal board = {nullptr,     board_millis,  board_micros,     board_read_inputs,
                        board_write, board_tx_free, board_set_outputs};

}  // namespace

void setup() {
  const uint8_t outputs[] = {kV7Extend, kV7Retract, kV17Extend, kV17Retract, kShutoff26, kHeater,
                             kSafeLed,  kRelief25,  kRelief23,  kThrottle9,  kValve8};
  for (uint8_t pin : outputs) {
    digitalWrite(pin, LOW);
    pinMode(pin, OUTPUT);
  }
  // the epoch: one more at every start, kept across power cycles (erased EEPROM: 0xFFFFFFFF, the first is 0)
  uint32_t epoch = 0;
  EEPROM.get(kEpochAddress, epoch);
  ++epoch;
  EEPROM.put(kEpochAddress, epoch);

  hcfw_config_defaults(&config);
  config.rig_id = "HC-ARDUINO-01";
  config.rate_hz = 100;
  config.max_rate_hz = 500;  // five analogRead() calls take about 0.6 ms
  Serial.begin(1000000);
  hcfw_init(&device, &board, &config, epoch, "start");
}

void loop() {
  while (Serial.available() > 0) {
    const char c = static_cast<char>(Serial.read());
    hcfw_receive(&device, &c, 1);
  }
  hcfw_poll(&device);
}
