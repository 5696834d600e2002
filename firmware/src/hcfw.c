// SPDX-License-Identifier: GPL-3.0-or-later
// The hardware-independent core of the reference firmware (hcfw.h): frame
// encoder, receiver with resynchronisation, command parser and executor,
// watchdog, sample scheduling. Numbers travel as integer counts of their last
// decimal, so the core needs neither floating point nor 64-bit arithmetic.
#include "hcfw.h"

#include <string.h>

// Constant text and tables stay in program memory on an AVR (its .data is RAM);
// ROM_BYTE, ROM_CHAR and ROM_U32 read them, TXT places a literal there.
// Elsewhere they are plain C.
#if defined(__AVR__)
#include <avr/pgmspace.h>
#define ROM PROGMEM
#define ROM_BYTE(p) ((uint8_t)pgm_read_byte(p))
#define ROM_U32(p) ((uint32_t)pgm_read_dword(p))
#define TXT(s) PSTR(s)
#else
#define ROM
#define ROM_BYTE(p) (*(const uint8_t*)(p))
#define ROM_U32(p) (*(p))
#define TXT(s) (s)
#endif
#define ROM_CHAR(p) ((char)ROM_BYTE(p))

enum { RX_HUNT = 0, RX_LINE = 1 };

// ---- text ------------------------------------------------------------------
// Lists of words separated by NUL, indexed by the enums of hcfw.h.

static const char kValveText[] ROM = "E\0C\0R";
static const char kWatchdogText[] ROM = "OFF\0OK\0TRIP";
static const char kAckText[] ROM = "OK\0BAD_FRAME\0UNKNOWN\0RANGE\0REFUSED";
static const char kEventText[] ROM = "RESET\0SAFE\0CLEARED\0OVERRUN\0LIMIT\0INFO";
/// Name and unit of each channel as the hello names them.
static const char kChannelHead[] ROM = "pn:MPa:\0pr:MPa:\0Qs:L/min:\0T:degC:\0x:mm:";
static const char kHex[] ROM = "0123456789ABCDEF";

/// The i-th word of a list.
static const char* word(const char* list, uint8_t i) {
  while (i > 0) {
    if (ROM_CHAR(list++) == '\0') --i;
  }
  return list;
}

/// Wire decimals of channel i (pn pr: 4, Qs: 3, T: 2, x: 3).
static uint8_t channel_decimals(uint8_t i) { return i < 2 ? 4 : i == HCFW_T ? 2 : 3; }

enum { KPA_DEC = 3, FLOW_DEC = 3, CDEG_DEC = 2 };

// ---- numbers -------------------------------------------------------------

static const uint32_t kPow10[10] ROM = {1000000000u, 100000000u, 10000000u, 1000000u, 100000u,
                                        10000u,      1000u,      100u,      10u,      1u};

/// Parses a canonical unsigned integer: "0" or [1-9][0-9]*, at most 4294967295.
static int parse_u32(const char* s, uint8_t n, uint32_t* out) {
  uint32_t v = 0;
  uint8_t i;
  if (n == 0 || (n > 1 && s[0] == '0')) return 0;
  for (i = 0; i < n; ++i) {
    const uint8_t d = (uint8_t)(s[i] - '0');
    if (d > 9) return 0;
    if (v > 429496729u || (v == 429496729u && d > 5)) return 0;
    v = v * 10u + d;
  }
  *out = v;
  return 1;
}

/// Parses a canonical fixed-point value with `dec` decimals into counts:
/// -?(0|[1-9][0-9]*)\.[0-9]{dec}, within +-2147483647, no "-0.00".
static int parse_fixed(const char* s, uint8_t n, uint8_t dec, int32_t* out) {
  uint32_t v = 0;
  uint8_t i, dot;
  const int neg = n > 0 && s[0] == '-';
  if (neg) {
    ++s;
    --n;
  }
  if (n < dec + 2u) return 0;
  dot = (uint8_t)(n - dec - 1u);
  if (s[dot] != '.' || (dot > 1 && s[0] == '0')) return 0;
  for (i = 0; i < n; ++i) {
    uint8_t d;
    if (i == dot) continue;
    d = (uint8_t)(s[i] - '0');
    if (d > 9) return 0;
    if (v > 214748364u || (v == 214748364u && d > 7)) return 0;
    v = v * 10u + d;
  }
  if (neg && v == 0) return 0;
  *out = neg ? -(int32_t)v : (int32_t)v;
  return 1;
}

// ---- writing frames --------------------------------------------------------

typedef struct {
  char* b;
  uint16_t n;
} writer;

static void put(writer* w, char c) {
  if (w->n < HCFW_MAX_LINE) w->b[w->n] = c;
  ++w->n;
}

/// A string in RAM (the board's identity and reset cause).
static void put_str(writer* w, const char* s) {
  while (*s) put(w, *s++);
}

/// A string of constant text.
static void put_rom(writer* w, const char* s) {
  char c;
  while ((c = ROM_CHAR(s++)) != '\0') put(w, c);
}

static void put_sep_word(writer* w, const char* list, uint8_t i) {
  put(w, ',');
  put_rom(w, word(list, i));
}

/// v in decimal with at least `min_digits` digits, a '.' before the last
/// `dec`. Digits by subtracting powers of ten: no division, which small MCUs
/// do slowly, in the encoder's inner loop.
static void put_digits(writer* w, uint32_t v, uint8_t min_digits, uint8_t dec) {
  uint8_t k, started = 0;
  for (k = 10; k-- > 0;) {  // k: the digit's power of ten
    const uint32_t p = ROM_U32(kPow10 + (9 - k));
    char d = '0';
    while (v >= p) {
      v -= p;
      ++d;
    }
    if (d == '0' && !started && k >= min_digits) continue;
    started = 1;
    if (dec != 0 && k + 1u == dec) put(w, '.');
    put(w, d);
  }
}

static void put_u32(writer* w, uint32_t v) { put_digits(w, v, 1, 0); }

static void put_sep_u32(writer* w, uint32_t v) {
  put(w, ',');
  put_u32(w, v);
}

/// counts / 10^dec; HCFW_MISSING writes nothing (an empty field).
static void put_fixed(writer* w, int32_t counts, uint8_t dec) {
  uint32_t mag = (uint32_t)counts;
  if (counts == HCFW_MISSING) return;
  if (counts < 0) {
    put(w, '-');
    mag = 0u - mag;
  }
  put_digits(w, mag, (uint8_t)(dec + 1), dec);
}

static void put_sep_fixed(writer* w, int32_t counts, uint8_t dec) {
  put(w, ',');
  put_fixed(w, counts, dec);
}

static void put_time(writer* w, hcfw_time t) {
  put(w, ',');
  if (t.s == 0) {
    put_u32(w, t.us);
  } else {
    put_u32(w, t.s);
    put_digits(w, t.us, 6, 0);
  }
}

static writer frame_start(hcfw* dev, char type) {
  writer w;
  w.b = dev->tx;
  w.n = 0;
  put(&w, '$');
  put(&w, type);
  return w;
}

/// Appends '*', the CRC of the body and LF; 0 when the frame would be longer than allowed.
static size_t frame_finish(writer* w) {
  uint16_t crc;
  int8_t shift;
  if (w->n + 5u > HCFW_MAX_FRAME) return 0;
  crc = hcfw_crc16(0xFFFFu, w->b + 1, (size_t)(w->n - 1u));
  put(w, '*');
  for (shift = 12; shift >= 0; shift -= 4) put(w, ROM_CHAR(kHex + ((crc >> shift) & 0xFu)));
  put(w, '\n');
  return w->n;
}

static void frame_send(hcfw* dev, writer* w) {
  const size_t n = frame_finish(w);
  if (n != 0) dev->hal->write(dev->hal->ctx, w->b, n);
}

// ---- the device's frames ---------------------------------------------------

size_t hcfw_format_data(char buf[HCFW_MAX_LINE], uint32_t epoch, uint32_t seq, hcfw_time t,
                        const int32_t counts[HCFW_CHANNELS]) {
  writer w;
  uint8_t i;
  w.b = buf;
  w.n = 0;
  put(&w, '$');
  put(&w, 'D');
  put_sep_u32(&w, epoch);
  put_sep_u32(&w, seq);
  put_time(&w, t);
  for (i = 0; i < HCFW_CHANNELS; ++i) put_sep_fixed(&w, counts[i], channel_decimals(i));
  return frame_finish(&w);
}

static void send_hello(hcfw* dev) {
  const hcfw_config* c = dev->cfg;
  writer w = frame_start(dev, 'H');
  uint8_t i;
  put_sep_u32(&w, HCFW_PROTOCOL_VERSION);
  put(&w, ',');
  put_str(&w, c->rig_id);
  put(&w, ',');
  put_str(&w, c->firmware);
  put_sep_u32(&w, dev->rate_hz);
  put_sep_u32(&w, HCFW_WATCHDOG_MS);
  put_sep_u32(&w, dev->epoch);
  for (i = 0; i < HCFW_CHANNELS; ++i) {
    put_sep_word(&w, kChannelHead, i);
    put_fixed(&w, c->range[i].lo, channel_decimals(i));
    put(&w, ':');
    put_fixed(&w, c->range[i].hi, channel_decimals(i));
  }
  frame_send(dev, &w);
}

/// `$A,<id>,<code>`; the caller may append ",<message>" before frame_send().
static writer ack_start(hcfw* dev, uint32_t id, hcfw_ack code) {
  writer w = frame_start(dev, 'A');
  put_sep_u32(&w, id);
  put_sep_word(&w, kAckText, (uint8_t)code);
  return w;
}

/// An ack with an optional message of constant text.
static void ack(hcfw* dev, uint32_t id, hcfw_ack code, const char* message) {
  writer w = ack_start(dev, id, code);
  if (message != NULL) {
    put(&w, ',');
    put_rom(&w, message);
  }
  frame_send(dev, &w);
}

/// `$E,<epoch>,<t_us>,<kind>`; the caller may append ",<detail>" before frame_send().
static writer event_start(hcfw* dev, hcfw_event kind) {
  writer w = frame_start(dev, 'E');
  put_sep_u32(&w, dev->epoch);
  put_time(&w, dev->now);
  put_sep_word(&w, kEventText, (uint8_t)kind);
  return w;
}

static void send_status(hcfw* dev) {
  const hcfw_outputs* o = &dev->out;
  writer w = frame_start(dev, 'S');
  put_sep_u32(&w, dev->epoch);
  put_time(&w, dev->now);
  put_sep_word(&w, kValveText, (uint8_t)o->v7);
  put_sep_word(&w, kValveText, (uint8_t)o->v17);
  put_sep_fixed(&w, o->rv25_kpa, KPA_DEC);
  put_sep_fixed(&w, o->th9_ml_min, FLOW_DEC);
  put_sep_fixed(&w, o->sc8_ml_min, FLOW_DEC);
  put_sep_u32(&w, o->heater_on);
  put_sep_fixed(&w, o->heater_sp_cdeg, CDEG_DEC);
  put_sep_word(&w, kWatchdogText, (uint8_t)dev->watchdog);
  put_sep_u32(&w, o->safe);
  put_sep_u32(&w, dev->streaming);
  put_sep_u32(&w, dev->rate_hz);
  put_sep_u32(&w, dev->rx_dropped);
  frame_send(dev, &w);
  dev->reported_out = dev->out;
  dev->reported_watchdog = dev->watchdog;
  dev->reported_streaming = dev->streaming;
  dev->reported_rate_hz = dev->rate_hz;
}

/// A field of the status frame differs from the last one sent.
static int status_changed(const hcfw* dev) {
  const hcfw_outputs* a = &dev->out;
  const hcfw_outputs* b = &dev->reported_out;
  return a->v7 != b->v7 || a->v17 != b->v17 || a->rv25_kpa != b->rv25_kpa || a->th9_ml_min != b->th9_ml_min ||
         a->sc8_ml_min != b->sc8_ml_min || a->heater_on != b->heater_on ||
         a->heater_sp_cdeg != b->heater_sp_cdeg || a->safe != b->safe ||
         dev->watchdog != dev->reported_watchdog || dev->streaming != dev->reported_streaming ||
         dev->rate_hz != dev->reported_rate_hz;
}

// ---- actuators and the safe state -------------------------------------------

static void apply_outputs(hcfw* dev) { dev->hal->set_outputs(dev->hal->ctx, &dev->out); }

static void enter_safe(hcfw* dev, const char* cause) {
  hcfw_outputs* o = &dev->out;
  writer w;
  o->v7 = HCFW_CENTRE;
  o->v17 = HCFW_CENTRE;
  o->heater_on = 0;
  o->rv25_kpa = 0;
  o->rv23_kpa = 0;
  o->sv26_closed = 0;
  o->safe = 1;
  apply_outputs(dev);
  w = event_start(dev, HCFW_EV_SAFE);
  put(&w, ',');
  put_rom(&w, cause);
  frame_send(dev, &w);
  send_status(dev);
}

// ---- clock -----------------------------------------------------------------

static uint32_t add_saturated(uint32_t a, uint32_t b) { return a + b < a ? 0xFFFFFFFFu : a + b; }

/// Moves the device time on by s seconds and us microseconds.
static void advance(hcfw* dev, uint32_t s, uint32_t us) {
  if (us >= 1000000u) {
    s += us / 1000000u;
    us %= 1000000u;
  }
  dev->now.s += s;
  dev->now.us += us;
  if (dev->now.us >= 1000000u) {
    dev->now.us -= 1000000u;
    ++dev->now.s;
  }
  if (dev->streaming)
    dev->due_us = add_saturated(dev->due_us, s > 4293u ? 0xFFFFFFFFu : add_saturated(s * 1000000u, us));
}

static void clock_update(hcfw* dev) {
  const hcfw_hal* h = dev->hal;
  const uint32_t ms = h->millis(h->ctx);
  const uint32_t raw = h->micros != NULL ? h->micros(h->ctx) : ms;
  const uint32_t delta = raw - dev->last_raw;
  dev->now_ms = ms;
  dev->last_raw = raw;
  if (h->micros != NULL) {
    advance(dev, 0, delta);
  } else {
    advance(dev, delta / 1000u, (delta % 1000u) * 1000u);
  }
}

/// The host has been silent for the watchdog time: the safe state.
static void watchdog_check(hcfw* dev) {
  if (dev->watchdog != HCFW_WD_OK || dev->now_ms - dev->last_cmd_ms < HCFW_WATCHDOG_MS) return;
  dev->watchdog = HCFW_WD_TRIP;
  if (dev->out.safe) {
    send_status(dev);  // already safe (ESTOP): only the watchdog field changes
  } else {
    enter_safe(dev, TXT("watchdog"));
  }
}

// ---- commands --------------------------------------------------------------

enum { ARG_NONE, ARG_U32, ARG_VALVE, ARG_KPA, ARG_FLOW, ARG_CDEG, ARG_FLAG };
enum {
  V_START,
  V_STOP,
  V_RATE,
  V_IDENT,
  V_HB,
  V_V7,
  V_V17,
  V_RV25,
  V_TH9,
  V_SC8,
  V_HEAT,
  V_HEATSP,
  V_RV23,
  V_SV26,
  V_ESTOP,
  V_CLEAR,
  V_COUNT
};

static const char kVerbText[] ROM =
    "START\0STOP\0RATE\0IDENT\0HB\0V7\0V17\0RV25\0TH9\0SC8\0HEAT\0HEATSP\0RV23\0SV26\0ESTOP\0CLEAR";
/// Per verb: its argument (low bits) and ACTUATOR when it answers REFUSED in the safe state.
#define ACTUATOR 0x80u
static const uint8_t kVerbSpec[V_COUNT] ROM = {ARG_NONE,
                                               ARG_NONE,
                                               ARG_U32,
                                               ARG_NONE,
                                               ARG_NONE,
                                               ARG_VALVE | ACTUATOR,
                                               ARG_VALVE | ACTUATOR,
                                               ARG_KPA | ACTUATOR,
                                               ARG_FLOW | ACTUATOR,
                                               ARG_FLOW | ACTUATOR,
                                               ARG_FLAG | ACTUATOR,
                                               ARG_CDEG | ACTUATOR,
                                               ARG_KPA | ACTUATOR,
                                               ARG_FLAG | ACTUATOR,
                                               ARG_NONE,
                                               ARG_NONE};

static uint8_t verb_spec(uint8_t verb) { return ROM_BYTE(kVerbSpec + verb); }

/// The field equals a word of constant text.
static int field_is(const char* s, uint8_t n, const char* w) {
  uint8_t i;
  for (i = 0; i < n; ++i) {
    if (ROM_CHAR(w + i) != s[i]) return 0;
  }
  return ROM_CHAR(w + n) == '\0';
}

static uint8_t find_verb(const char* s, uint8_t n) {
  uint8_t verb = 0;
  while (verb < V_COUNT && !field_is(s, n, word(kVerbText, verb))) ++verb;
  return verb;
}

static int rate_supported(uint32_t hz) {
  return hz == 100u || hz == 500u || hz == 1000u || hz == 2000u || hz == 5000u || hz == 10000u;
}

/// The argument: fixed-point values in counts into *v, an unsigned one into *u.
static int parse_arg(uint8_t kind, const char* s, uint8_t n, int32_t* v, uint32_t* u) {
  switch (kind) {
    case ARG_U32:
      return parse_u32(s, n, u);
    case ARG_VALVE:
      for (*v = 0; *v < 3; ++*v) {
        if (field_is(s, n, word(kValveText, (uint8_t)*v))) return 1;
      }
      return 0;
    case ARG_FLAG:
      *v = s[0] - '0';
      return n == 1 && (*v == 0 || *v == 1);
    case ARG_CDEG:
      return parse_fixed(s, n, CDEG_DEC, v);
    default:  // ARG_KPA, ARG_FLOW
      return parse_fixed(s, n, KPA_DEC, v);
  }
}

static void ack_range(hcfw* dev, uint32_t id, uint8_t verb) {
  writer w = ack_start(dev, id, HCFW_RANGE);
  put_sep_word(&w, kVerbText, verb);
  put_rom(&w, TXT(" out of range"));
  frame_send(dev, &w);
}

/// A pressure or flow set point (3 decimals): negative answers RANGE; above
/// `max` it is clipped, with a LIMIT event when `report`.
static void set_point(hcfw* dev, uint32_t id, uint8_t verb, int32_t v, int32_t max, int report,
                      int32_t* target) {
  const int clipped = v > max;
  if (v < 0) {
    ack_range(dev, id, verb);
    return;
  }
  *target = clipped ? max : v;
  apply_outputs(dev);
  ack(dev, id, HCFW_OK, NULL);
  if (clipped && report) {
    writer w = event_start(dev, HCFW_EV_LIMIT);
    put_sep_word(&w, kVerbText, verb);
    put_rom(&w, TXT(" clipped to "));
    put_fixed(&w, max, KPA_DEC);
    frame_send(dev, &w);
  }
}

static void set_rate(hcfw* dev, uint32_t id, uint32_t hz) {
  if (!rate_supported(hz) || hz > dev->cfg->max_rate_hz) {
    writer w = ack_start(dev, id, HCFW_RANGE);
    put_rom(&w, TXT(",rate "));
    put_u32(&w, hz);
    put_rom(&w, TXT(" Hz not supported"));
    frame_send(dev, &w);
    return;
  }
  ack(dev, id, HCFW_OK, NULL);
  if (hz != dev->rate_hz) {
    dev->rate_hz = hz;
    dev->period_us = 1000000u / hz;
    dev->due_us = 0;
  }
}

static void execute(hcfw* dev, uint32_t id, uint8_t verb, int32_t v, uint32_t u) {
  const hcfw_config* c = dev->cfg;
  hcfw_outputs* o = &dev->out;
  if ((verb_spec(verb) & ACTUATOR) && o->safe) {
    ack(dev, id, HCFW_REFUSED, TXT("safe state"));
    return;
  }
  switch (verb) {
    // the plain settings: set here, applied and acked below
    case V_V7:
      o->v7 = (hcfw_valve)v;
      break;
    case V_V17:
      o->v17 = (hcfw_valve)v;
      break;
    case V_HEAT:
      o->heater_on = (uint8_t)v;
      break;
    case V_SV26:
      o->sv26_closed = (uint8_t)v;
      break;
    case V_HEATSP:
      if (v < c->heater_sp_min_cdeg || v > c->heater_sp_max_cdeg) {
        ack_range(dev, id, verb);
        return;
      }
      o->heater_sp_cdeg = v;
      break;
    // set points with a range
    case V_RV25:
      set_point(dev, id, verb, v, c->rv25_max_kpa, 1, &o->rv25_kpa);
      return;
    case V_RV23:
      set_point(dev, id, verb, v, c->rv23_max_kpa, 1, &o->rv23_kpa);
      return;
    case V_TH9:  // above the capacity: fully open, as the protocol intends
      set_point(dev, id, verb, v, c->th9_max_ml_min, 0, &o->th9_ml_min);
      return;
    case V_SC8:
      set_point(dev, id, verb, v, c->sc8_max_ml_min, 1, &o->sc8_ml_min);
      return;
    // the device itself
    case V_RATE:
      set_rate(dev, id, u);
      return;
    case V_START:
      ack(dev, id, HCFW_OK, NULL);
      if (!dev->streaming) {
        dev->streaming = 1;
        dev->sampled = 0;
        dev->due_us = 0;
      }
      return;
    case V_STOP:
      ack(dev, id, HCFW_OK, NULL);
      dev->streaming = 0;
      return;
    case V_IDENT:
      ack(dev, id, HCFW_OK, NULL);
      send_hello(dev);
      return;
    case V_ESTOP:
      ack(dev, id, HCFW_OK, NULL);
      if (!o->safe) enter_safe(dev, TXT("estop"));
      return;
    case V_CLEAR:
      ack(dev, id, HCFW_OK, NULL);
      if (o->safe) {
        writer w;
        o->safe = 0;
        dev->watchdog = HCFW_WD_OK;
        apply_outputs(dev);
        w = event_start(dev, HCFW_EV_CLEARED);
        frame_send(dev, &w);
      }
      return;
    default:  // V_HB
      ack(dev, id, HCFW_OK, NULL);
      return;
  }
  apply_outputs(dev);
  ack(dev, id, HCFW_OK, NULL);
}

/// BAD_FRAME with the reason: field < 0 a wrong field count, else the field that broke the grammar.
static void bad_frame(hcfw* dev, uint32_t id, int8_t field) {
  writer w = ack_start(dev, id, HCFW_BAD_FRAME);
  if (field < 0) {
    put_rom(&w, TXT(",wrong number of fields"));
  } else {
    put_rom(&w, TXT(",bad field "));
    put_u32(&w, (uint32_t)field);
  }
  frame_send(dev, &w);
}

// ---- receiving -------------------------------------------------------------

static int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

static void line_start(hcfw* dev) {
  dev->rx_state = RX_LINE;
  dev->rx_len = 1;
  dev->rx_crc = 0xFFFFu;
  dev->rx_star = 0;
  dev->rx_commas = 0;
  dev->rx_win_len = 0;
  dev->rx_win_pos = 0;
  memset(dev->rx_field_len, 0, sizeof dev->rx_field_len);
}

/// One byte of the body (it left the five-byte window): CRC, fields.
static void body_byte(hcfw* dev, char c) {
  const uint8_t f = dev->rx_commas;
  dev->rx_crc = hcfw_crc16(dev->rx_crc, &c, 1);
  if (c == '*') dev->rx_star = 1;
  if (c == ',') {
    ++dev->rx_commas;  // at most 127 in 254 bytes
  } else if (f < HCFW_KEPT_FIELDS && dev->rx_field_len[f] != HCFW_FIELD_TOO_LONG) {
    if (dev->rx_field_len[f] == HCFW_FIELD_CAP) {
      dev->rx_field_len[f] = HCFW_FIELD_TOO_LONG;
    } else {
      dev->rx_field[f][dev->rx_field_len[f]++] = c;
    }
  }
}

static void line_byte(hcfw* dev, char c) {
  ++dev->rx_len;
  if (dev->rx_win_len < sizeof dev->rx_win) {
    dev->rx_win[dev->rx_win_len++] = c;
    return;
  }
  body_byte(dev, dev->rx_win[dev->rx_win_pos]);
  dev->rx_win[dev->rx_win_pos] = c;
  dev->rx_win_pos = (uint8_t)((dev->rx_win_pos + 1u) % sizeof dev->rx_win);
}

/// Kept field i: its text and length.
#define FIELD(dev, i) (dev)->rx_field[i], (dev)->rx_field_len[i]

/// The line ended. 1 when it was a valid command.
static int line_end(hcfw* dev) {
  uint16_t sent = 0;
  uint8_t i, verb, nf;
  uint32_t id, u = 0;
  int32_t v = 0;
  if (dev->rx_win_len < sizeof dev->rx_win || dev->rx_len < 7u) return 0;  // no "*XXXX" after a body
  for (i = 0; i < sizeof dev->rx_win; ++i) {
    const char c = dev->rx_win[(dev->rx_win_pos + i) % sizeof dev->rx_win];
    const int h = hex_digit(c);
    if (i == 0 ? c != '*' : h < 0) return 0;
    if (i != 0) sent = (uint16_t)((sent << 4) | (uint16_t)h);
  }
  if (dev->rx_star || dev->rx_crc != sent) return 0;
  nf = (uint8_t)(dev->rx_commas + 1u);
  // A field too long to keep is invalid wherever it stands, as an empty one
  // is: not the type C, no id, no verb, no argument.
  for (i = 0; i < HCFW_KEPT_FIELDS; ++i) {
    if (dev->rx_field_len[i] == HCFW_FIELD_TOO_LONG) dev->rx_field_len[i] = 0;
  }
  if (!field_is(FIELD(dev, 0), TXT("C"))) return 0;  // not a command: dropped unanswered
  if (nf < 2 || !parse_u32(FIELD(dev, 1), &id)) {
    bad_frame(dev, 0, nf < 2 ? -1 : 1);
    return 0;
  }
  if (nf < 3) {
    bad_frame(dev, id, -1);
    return 0;
  }
  verb = find_verb(FIELD(dev, 2));
  if (verb == V_COUNT) {
    ack(dev, id, HCFW_UNKNOWN, TXT("unknown command"));
    return 0;
  }
  if (nf != ((verb_spec(verb) & ~ACTUATOR) == ARG_NONE ? 3u : 4u)) {
    bad_frame(dev, id, -1);
    return 0;
  }
  if (nf == 4u && !parse_arg((uint8_t)(verb_spec(verb) & ~ACTUATOR), FIELD(dev, 3), &v, &u)) {
    bad_frame(dev, id, 3);
    return 0;
  }
  // a valid command: it arms and feeds the watchdog
  dev->last_cmd_ms = dev->now_ms;
  if (dev->watchdog == HCFW_WD_OFF) dev->watchdog = HCFW_WD_OK;
  execute(dev, id, verb, v, u);
  if (status_changed(dev)) send_status(dev);
  return 1;
}

// ---- public ------------------------------------------------------------------

uint16_t hcfw_crc16(uint16_t crc, const char* data, size_t size) {
  size_t i;
  for (i = 0; i < size; ++i) {
    uint8_t x = (uint8_t)((crc >> 8) ^ (uint8_t)data[i]);
    x ^= (uint8_t)(x >> 4);
    crc = (uint16_t)((crc << 8) ^ ((uint16_t)x << 12) ^ ((uint16_t)x << 5) ^ x);
  }
  return crc;
}

void hcfw_config_defaults(hcfw_config* cfg) {
  memset(cfg, 0, sizeof *cfg);
  cfg->rig_id = "HC-RIG-01";
  cfg->firmware = "hcfw-1.0.0";
  cfg->range[HCFW_PN].hi = 250000;  // 25.0000 MPa
  cfg->range[HCFW_PR].hi = 250000;
  cfg->range[HCFW_QS].hi = 10000;  // 10.000 L/min
  cfg->range[HCFW_T].hi = 10000;   // 100.00 degC
  cfg->range[HCFW_X].hi = 300000;  // 300.000 mm
  cfg->rate_hz = 1000;
  cfg->max_rate_hz = 10000;
  cfg->rv25_max_kpa = 14000;
  cfg->rv23_max_kpa = 16000;
  cfg->th9_max_ml_min = 10000;
  cfg->sc8_max_ml_min = 10000;
  cfg->heater_sp_min_cdeg = 1000;
  cfg->heater_sp_max_cdeg = 8000;
  cfg->heater_sp_cdeg = 4000;
}

void hcfw_init(hcfw* dev, const hcfw_hal* hal, const hcfw_config* cfg, uint32_t epoch,
               const char* reset_cause) {
  writer w;
  memset(dev, 0, sizeof *dev);
  dev->hal = hal;
  dev->cfg = cfg;
  dev->epoch = epoch;
  dev->rate_hz = rate_supported(cfg->rate_hz) ? cfg->rate_hz : 100u;
  dev->period_us = 1000000u / dev->rate_hz;
  dev->now_ms = hal->millis(hal->ctx);
  dev->last_raw = hal->micros != NULL ? hal->micros(hal->ctx) : dev->now_ms;
  dev->next_status_ms = dev->now_ms + HCFW_STATUS_MS;
  dev->watchdog = HCFW_WD_OFF;
  dev->rx_state = RX_HUNT;
  dev->out.v7 = HCFW_CENTRE;
  dev->out.v17 = HCFW_CENTRE;
  dev->out.heater_sp_cdeg = cfg->heater_sp_cdeg;
  dev->reported_out = dev->out;
  dev->reported_watchdog = dev->watchdog;
  dev->reported_rate_hz = dev->rate_hz;
  apply_outputs(dev);
  w = event_start(dev, HCFW_EV_RESET);
  put(&w, ',');
  put_str(&w, reset_cause);
  frame_send(dev, &w);
  send_hello(dev);
}

void hcfw_receive(hcfw* dev, const char* data, size_t size) {
  size_t i;
  clock_update(dev);
  watchdog_check(dev);  // a command after a silence comes too late
  for (i = 0; i < size; ++i) {
    const uint8_t c = (uint8_t)data[i];
    if (dev->rx_state == RX_HUNT) {
      if (c == '$') line_start(dev);
    } else if (c == '\n' || c == '\r') {
      dev->rx_state = RX_HUNT;
      if (!line_end(dev)) ++dev->rx_dropped;
    } else if (c == '$') {  // the line was cut short; a new one starts here
      ++dev->rx_dropped;
      line_start(dev);
    } else if (c < 0x20 || c > 0x7E || dev->rx_len == HCFW_MAX_FRAME) {  // control byte, or over-long
      ++dev->rx_dropped;
      dev->rx_state = RX_HUNT;
    } else {
      line_byte(dev, (char)c);
    }
  }
}

static void take_sample(hcfw* dev) {
  int32_t counts[HCFW_CHANNELS];
  const hcfw_hal* h = dev->hal;
  size_t n;
  uint8_t i;
  for (i = 0; i < HCFW_CHANNELS; ++i) counts[i] = HCFW_MISSING;
  h->read_inputs(h->ctx, counts);
  n = hcfw_format_data(dev->tx, dev->epoch, dev->seq, dev->now, counts);
  ++dev->seq;  // wraps from 4294967295 to 0
  if (h->tx_free != NULL && h->tx_free(h->ctx) < n) {
    ++dev->overrun;
    return;
  }
  h->write(h->ctx, dev->tx, n);
}

void hcfw_poll(hcfw* dev) {
  clock_update(dev);
  watchdog_check(dev);
  if (dev->streaming && !dev->sampled) {  // the first sample at once, the next one period later
    dev->sampled = 1;
    dev->due_us = 0;
    take_sample(dev);
  } else if (dev->streaming && dev->due_us >= dev->period_us) {
    // samples whose time passed while the loop was busy are lost: their seq is skipped
    uint32_t missed;
    if (dev->due_us < 2u * dev->period_us) {
      missed = 0;
      dev->due_us -= dev->period_us;
    } else {
      missed = dev->due_us / dev->period_us - 1u;
      dev->due_us %= dev->period_us;
    }
    dev->seq += missed;
    dev->overrun += missed;
    take_sample(dev);
  }
  if (dev->now_ms - dev->next_status_ms < 0x80000000u) {
    dev->next_status_ms += HCFW_STATUS_MS;
    if (dev->now_ms - dev->next_status_ms < 0x80000000u) dev->next_status_ms = dev->now_ms + HCFW_STATUS_MS;
    if (dev->overrun != 0) {
      writer w = event_start(dev, HCFW_EV_OVERRUN);
      put_sep_u32(&w, dev->overrun);
      put_rom(&w, TXT(" samples dropped"));
      frame_send(dev, &w);
      dev->overrun = 0;
    }
    send_status(dev);
  }
}

int32_t hcfw_scale(const hcfw_scaling* s, uint16_t raw) {
  const uint32_t raw_span = (uint32_t)s->raw_hi - s->raw_lo;
  const int below = raw < s->raw_lo;
  const int falling = s->hi < s->lo;
  const uint32_t d = below ? (uint32_t)s->raw_lo - raw : (uint32_t)raw - s->raw_lo;
  const uint32_t span = falling ? (uint32_t)s->lo - (uint32_t)s->hi : (uint32_t)s->hi - (uint32_t)s->lo;
  uint32_t q, r, mag;
  if (raw < s->fault_below || raw > s->fault_above || s->raw_hi <= s->raw_lo) return HCFW_MISSING;
  if (d < 4096u && span < 1048576u) {  // the product fits 32 bits: one division
    mag = (span * d + raw_span / 2u) / raw_span;
  } else {
    q = span / raw_span;
    r = span % raw_span;
    if (q != 0 && d > 0xFFFFFFFFu / q) return HCFW_MISSING;
    mag = q * d + (r * d + raw_span / 2u) / raw_span;
  }
  if (mag > (uint32_t)INT32_MAX) return HCFW_MISSING;
  if (below != falling) {  // downwards from lo
    if (s->lo < -INT32_MAX + (int32_t)mag) return HCFW_MISSING;
    return s->lo - (int32_t)mag;
  }
  if (s->lo > INT32_MAX - (int32_t)mag) return HCFW_MISSING;
  return s->lo + (int32_t)mag;
}
