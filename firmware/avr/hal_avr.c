// SPDX-License-Identifier: GPL-3.0-or-later
// The ATmega328P board (hal_avr.h). USART0 at 1 Mbaud (U2X, exact at 16 MHz)
// with interrupt-driven ring buffers; Timer0 in CTC mode ticks every 4 us and
// interrupts every millisecond; Timer1 and Timer2 give 8-bit PWM at about
// 1 kHz for the proportional valves.
#include "hal_avr.h"

#include <avr/eeprom.h>
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/wdt.h>
#include <util/atomic.h>

#ifndef F_CPU
#error "F_CPU must be defined (16000000UL)"
#endif

// ---- clock: Timer0, 250 ticks of 4 us per millisecond ---------------------

static volatile uint32_t g_ms;

ISR(TIMER0_COMPA_vect) { ++g_ms; }

uint32_t board_millis(void) {
  uint32_t ms;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { ms = g_ms; }
  return ms;
}

uint32_t board_micros(void) {
  uint32_t ms;
  uint8_t ticks;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    ms = g_ms;
    ticks = TCNT0;
    if ((TIFR0 & _BV(OCF0A)) && ticks < OCR0A) ++ms;  // the millisecond passed, its interrupt waits
  }
  return ms * 1000u + (uint32_t)ticks * 4u;
}

// ---- UART ------------------------------------------------------------------

// ring buffers of a power of two; one slot stays free
#define TX_MASK 127u
#define RX_MASK 63u
static char g_tx[TX_MASK + 1u];
static volatile uint8_t g_tx_head, g_tx_tail;
static char g_rx[RX_MASK + 1u];
static volatile uint8_t g_rx_head, g_rx_tail;

ISR(USART_UDRE_vect) {
  if (g_tx_head == g_tx_tail) {
    UCSR0B &= (uint8_t)~_BV(UDRIE0);
    return;
  }
  UDR0 = (uint8_t)g_tx[g_tx_tail];
  g_tx_tail = (uint8_t)((g_tx_tail + 1u) & TX_MASK);
}

ISR(USART_RX_vect) {
  const uint8_t c = UDR0;
  const uint8_t next = (uint8_t)((g_rx_head + 1u) & RX_MASK);
  if (next != g_rx_tail) {  // else the byte is lost; the line it belonged to fails its checksum
    g_rx[g_rx_head] = (char)c;
    g_rx_head = next;
  }
}

uint8_t board_read(char* buf, uint8_t max) {
  uint8_t n = 0;
  while (n < max && g_rx_tail != g_rx_head) {
    buf[n++] = g_rx[g_rx_tail];
    g_rx_tail = (uint8_t)((g_rx_tail + 1u) & RX_MASK);
  }
  return n;
}

size_t board_tx_free(void) { return (uint8_t)((g_tx_tail - g_tx_head - 1u) & TX_MASK); }

void board_write(const char* data, size_t size) {
  size_t i;
  for (i = 0; i < size; ++i) {
    const uint8_t next = (uint8_t)((g_tx_head + 1u) & TX_MASK);
    while (next == g_tx_tail) {
    }
    g_tx[g_tx_head] = data[i];
    g_tx_head = next;
    UCSR0B |= _BV(UDRIE0);
  }
}

// ---- ADC: ADC0..ADC4 converted in turn in the background -------------------

#define ADC_CHANNELS 5u
static volatile uint16_t g_adc[ADC_CHANNELS];
static uint8_t g_adc_channel;

ISR(ADC_vect) {
  g_adc[g_adc_channel] = ADC;
  g_adc_channel = (uint8_t)(g_adc_channel + 1u == ADC_CHANNELS ? 0u : g_adc_channel + 1u);
  ADMUX = (uint8_t)(_BV(REFS0) | g_adc_channel);
  ADCSRA |= _BV(ADSC);
}

uint16_t board_adc(uint8_t channel) {
  uint16_t v;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { v = g_adc[channel % ADC_CHANNELS]; }
  return v;
}

// ---- outputs ---------------------------------------------------------------
// D2/D4 valve 7 extend/retract, D7/D8 valve 17 extend/retract, D5 shut-off
// valve 26, D12 heater, D13 safe-state LED; PWM D9 RV25, D10 RV23, D11 TH9, D3 SC8.

static uint8_t duty(int32_t v, int32_t max) {
  if (v <= 0 || max <= 0) return 0;
  if (v >= max) return 255;
  return (uint8_t)(((uint32_t)v * 255u) / (uint32_t)max);
}

/// Sets or clears one bit of an I/O register.
static void pin(volatile uint8_t* port, uint8_t bit, uint8_t on) {
  if (on) {
    *port |= _BV(bit);
  } else {
    *port &= (uint8_t)~_BV(bit);
  }
}

void board_set_outputs(const hcfw_outputs* o, const hcfw_config* cfg) {
  pin(&PORTD, PD2, o->v7 == HCFW_EXTEND);
  pin(&PORTD, PD4, o->v7 == HCFW_RETRACT);
  pin(&PORTD, PD7, o->v17 == HCFW_EXTEND);
  pin(&PORTB, PB0, o->v17 == HCFW_RETRACT);
  pin(&PORTD, PD5, o->sv26_closed);
  pin(&PORTB, PB4, o->heater_on);
  pin(&PORTB, PB5, o->safe);
  // fast PWM; at 0 the pin is disconnected (a plain low output), without the
  // narrow pulse a zero compare value leaves
  OCR1A = duty(o->rv25_kpa, cfg->rv25_max_kpa);
  pin(&TCCR1A, COM1A1, OCR1A != 0);
  OCR1B = duty(o->rv23_kpa, cfg->rv23_max_kpa);
  pin(&TCCR1A, COM1B1, OCR1B != 0);
  OCR2A = duty(o->th9_ml_min, cfg->th9_max_ml_min);
  pin(&TCCR2A, COM2A1, OCR2A != 0);
  OCR2B = duty(o->sc8_ml_min, cfg->sc8_max_ml_min);
  pin(&TCCR2A, COM2B1, OCR2B != 0);
}

// ---- start -----------------------------------------------------------------

static uint32_t EEMEM g_epoch_ee;

uint32_t board_next_epoch(void) {
  const uint32_t epoch = eeprom_read_dword(&g_epoch_ee) + 1u;  // erased (0xFFFFFFFF): the first is 0
  eeprom_update_dword(&g_epoch_ee, epoch);
  return epoch;
}

const char* board_init(void) {
  const uint8_t cause = MCUSR;
  MCUSR = 0;
  wdt_disable();

  // outputs low, then pins as outputs
  PORTD &= (uint8_t) ~(_BV(PD2) | _BV(PD3) | _BV(PD4) | _BV(PD5) | _BV(PD7));
  PORTB &= (uint8_t) ~(_BV(PB0) | _BV(PB1) | _BV(PB2) | _BV(PB3) | _BV(PB4) | _BV(PB5));
  DDRD |= _BV(PD2) | _BV(PD3) | _BV(PD4) | _BV(PD5) | _BV(PD7);
  DDRB |= _BV(PB0) | _BV(PB1) | _BV(PB2) | _BV(PB3) | _BV(PB4) | _BV(PB5);

  // Timer0: CTC, prescaler 64, 250 ticks = 1 ms
  TCCR0A = _BV(WGM01);
  OCR0A = 249;
  TCCR0B = _BV(CS01) | _BV(CS00);
  TIMSK0 = _BV(OCIE0A);
  // Timer1: 8-bit fast PWM, prescaler 64; Timer2: fast PWM, prescaler 64
  TCCR1A = _BV(WGM10);
  TCCR1B = _BV(WGM12) | _BV(CS11) | _BV(CS10);
  TCCR2A = _BV(WGM21) | _BV(WGM20);
  TCCR2B = _BV(CS22);

  // USART0: 8N1, double speed
  UCSR0A = _BV(U2X0);
  UBRR0 = (uint16_t)(F_CPU / 8UL / BOARD_BAUD - 1UL);
  UCSR0C = _BV(UCSZ01) | _BV(UCSZ00);
  UCSR0B = _BV(RXEN0) | _BV(TXEN0) | _BV(RXCIE0);

  // ADC: AVcc reference, 125 kHz (104 us a conversion, 0.52 ms a round of
  // five), interrupt-driven; digital inputs of ADC0..ADC4 off
  ADMUX = _BV(REFS0);
  DIDR0 = _BV(ADC0D) | _BV(ADC1D) | _BV(ADC2D) | _BV(ADC3D) | _BV(ADC4D);
  ADCSRA = _BV(ADEN) | _BV(ADIE) | _BV(ADSC) | _BV(ADPS2) | _BV(ADPS1) | _BV(ADPS0);

  if (cause & _BV(PORF)) return "power on";
  if (cause & _BV(WDRF)) return "watchdog reboot";
  if (cause & _BV(BORF)) return "brown-out";
  if (cause & _BV(EXTRF)) return "reset button";
  return "reset";
}
