// SPDX-License-Identifier: GPL-3.0-or-later
// HydroCast reference firmware: the device side of the DAQ line protocol,
// version 1 (docs/daq-protocol.md), as portable C99 without heap, floating
// point or 64-bit arithmetic. The core knows no hardware: a board supplies an
// hcfw_hal (clock, analogue inputs, serial output, actuator outputs) and calls
// hcfw_receive() with the bytes from the host and hcfw_poll() from its main
// loop. All state lives in one caller-owned struct hcfw.
#ifndef HCFW_H
#define HCFW_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define HCFW_PROTOCOL_VERSION 1u
#define HCFW_CHANNELS 5
/// Counts value for "no value" (an empty channel field: sensor fault, over range).
#define HCFW_MISSING INT32_MIN
/// Longest line, '$' through the line end.
#define HCFW_MAX_LINE 256
/// Longest frame, '$' through the last checksum digit.
#define HCFW_MAX_FRAME (HCFW_MAX_LINE - 2)
/// Longest identifier (rig id, firmware) and free text (ack message, event detail).
#define HCFW_MAX_ID 32
#define HCFW_MAX_TEXT 64
/// The heartbeat timeout announced in the hello.
#define HCFW_WATCHDOG_MS 1000u
/// Period of the unsolicited status frame.
#define HCFW_STATUS_MS 1000u
/// A command has at most four fields (C, id, verb, argument); none valid is
/// longer than 12 characters ("-2147483.647"), so the receiver keeps no more.
#define HCFW_KEPT_FIELDS 4
#define HCFW_FIELD_CAP 12
#define HCFW_FIELD_TOO_LONG 0xFFu

/// Channel order of a data frame: cap pressure, rod pressure, inlet flow,
/// oil temperature, piston displacement.
enum { HCFW_PN = 0, HCFW_PR = 1, HCFW_QS = 2, HCFW_T = 3, HCFW_X = 4 };

/// Directional valve position; wire E C R.
typedef enum { HCFW_EXTEND = 0, HCFW_CENTRE = 1, HCFW_RETRACT = 2 } hcfw_valve;
/// Watchdog state; wire OFF OK TRIP.
typedef enum { HCFW_WD_OFF = 0, HCFW_WD_OK = 1, HCFW_WD_TRIP = 2 } hcfw_watchdog;
/// Ack codes; wire OK BAD_FRAME UNKNOWN RANGE REFUSED.
typedef enum { HCFW_OK = 0, HCFW_BAD_FRAME, HCFW_UNKNOWN, HCFW_RANGE, HCFW_REFUSED } hcfw_ack;
/// Event kinds; wire RESET SAFE CLEARED OVERRUN LIMIT INFO.
typedef enum {
  HCFW_EV_RESET = 0,
  HCFW_EV_SAFE,
  HCFW_EV_CLEARED,
  HCFW_EV_OVERRUN,
  HCFW_EV_LIMIT,
  HCFW_EV_INFO
} hcfw_event;

/// Device time since the epoch began: s seconds plus us microseconds (us < 1000000).
/// On the wire it is the single number s * 1000000 + us.
typedef struct {
  uint32_t s;
  uint32_t us;
} hcfw_time;

/// What the actuators are told to do, in the wire units of the commands.
typedef struct {
  hcfw_valve v7;           ///< directional valve 7 (test cylinder 12)
  hcfw_valve v17;          ///< directional valve 17 (load cylinder 16)
  int32_t rv25_kpa;        ///< relief valve 25 set point, MPa with 3 decimals (0: released)
  int32_t rv23_kpa;        ///< relief valve 23 set point, 0: the rig's own setting
  int32_t th9_ml_min;      ///< throttle valve 9 flow, L/min with 3 decimals
  int32_t sc8_ml_min;      ///< speed-control valve 8 flow, L/min with 3 decimals
  int32_t heater_sp_cdeg;  ///< heater set point, degC with 2 decimals
  uint8_t heater_on;       ///< tank heater 2
  uint8_t sv26_closed;     ///< shut-off valve 26 in line A closed
  uint8_t safe;            ///< the device is in its safe state
} hcfw_outputs;

/// A sensor's range in counts of its channel's last decimal (the hello's lo:hi).
typedef struct {
  int32_t lo;
  int32_t hi;
} hcfw_range;

/// The device's identity and what its actuators allow. The hello built from
/// it must fit a line (254 bytes to the checksum); it is not sent otherwise.
typedef struct {
  const char* rig_id;    ///< 1..32 of A-Z a-z 0-9 . _ -
  const char* firmware;  ///< 1..32 of A-Z a-z 0-9 . _ -
  hcfw_range range[HCFW_CHANNELS];
  uint32_t rate_hz;            ///< sample rate after a start
  uint32_t max_rate_hz;        ///< RATE above this answers RANGE
  int32_t rv25_max_kpa;        ///< relief valve 25 highest setting (RV25 above: clipped, event LIMIT)
  int32_t rv23_max_kpa;        ///< relief valve 23 highest setting (RV23 above: clipped, event LIMIT)
  int32_t th9_max_ml_min;      ///< throttle 9 capacity (TH9 above: fully open)
  int32_t sc8_max_ml_min;      ///< valve 8 highest flow (SC8 above: clipped, event LIMIT)
  int32_t heater_sp_min_cdeg;  ///< HEATSP outside min..max answers RANGE
  int32_t heater_sp_max_cdeg;
  int32_t heater_sp_cdeg;  ///< heater set point after a start
} hcfw_config;

/// The board. Every function gets `ctx` back.
typedef struct {
  void* ctx;
  /// Milliseconds since any fixed point, wrapping at 2^32 (watchdog, status period; required).
  uint32_t (*millis)(void* ctx);
  /// Microseconds, wrapping at 2^32: sample timing and time stamps. NULL: taken from millis.
  uint32_t (*micros)(void* ctx);
  /// The five channels in counts of their wire decimals (HCFW_MISSING for no value).
  void (*read_inputs)(void* ctx, int32_t counts[HCFW_CHANNELS]);
  /// Queues bytes for the host; may wait for room.
  void (*write)(void* ctx, const char* data, size_t size);
  /// Bytes write() takes without waiting. NULL: unlimited. A data frame that
  /// does not fit is not sent (its seq is skipped, reported as OVERRUN).
  size_t (*tx_free)(void* ctx);
  /// Drives the actuators (called at start and after every change).
  void (*set_outputs)(void* ctx, const hcfw_outputs* out);
} hcfw_hal;

/// The device. Owned by the caller; the members are the core's (tests look at them and set seq and now).
typedef struct {
  const hcfw_hal* hal;
  const hcfw_config* cfg;
  uint32_t epoch;
  uint32_t seq;  ///< seq of the next data frame
  uint32_t rate_hz;
  uint32_t period_us;
  hcfw_time now;         ///< device time at the last clock update
  uint32_t last_raw;     ///< the HAL clock reading behind `now`
  uint32_t due_us;       ///< time accumulated towards the next sample
  uint32_t now_ms;       ///< millis() at the last clock update
  uint32_t last_cmd_ms;  ///< millis() of the last valid command
  uint32_t next_status_ms;
  uint32_t rx_dropped;  ///< host lines dropped this epoch
  uint32_t overrun;     ///< samples not sent, not reported yet
  hcfw_watchdog watchdog;
  uint8_t streaming;
  uint8_t sampled;  ///< a sample was taken since START (the first one is due at once)
  hcfw_outputs out;
  hcfw_outputs reported_out;  ///< the actuator fields of the last status frame (or of the start)
  hcfw_watchdog reported_watchdog;
  uint8_t reported_streaming;
  uint32_t reported_rate_hz;
  // receiver: a line is checked as it arrives; only the first fields are kept
  uint8_t rx_state;                        ///< hunting for '$' or in a line
  uint8_t rx_star;                         ///< a '*' inside the body
  uint8_t rx_commas;                       ///< commas in the body so far
  uint8_t rx_win_len;                      ///< bytes in rx_win
  uint8_t rx_win_pos;                      ///< the oldest byte of rx_win
  uint16_t rx_len;                         ///< bytes of the line from '$'
  uint16_t rx_crc;                         ///< CRC of the body so far (the bytes that left rx_win)
  char rx_win[5];                          ///< the last five bytes: '*' and the checksum at the line end
  uint8_t rx_field_len[HCFW_KEPT_FIELDS];  ///< HCFW_FIELD_TOO_LONG: longer than HCFW_FIELD_CAP
  char rx_field[HCFW_KEPT_FIELDS][HCFW_FIELD_CAP];
  char tx[HCFW_MAX_LINE];
} hcfw;

/// Identity placeholders, the sensor ranges of the protocol document's
/// example hello, and the actuator limits of the reference rig.
void hcfw_config_defaults(hcfw_config* cfg);

/// Starts an epoch: outputs at rest, watchdog off, seq and device time 0;
/// sends the RESET event (detail `reset_cause`, e.g. "power on") and the hello.
/// `epoch` comes from the board's non-volatile memory, incremented at every start.
/// `hal` and `cfg` are kept by pointer: they must outlive `dev`.
void hcfw_init(hcfw* dev, const hcfw_hal* hal, const hcfw_config* cfg, uint32_t epoch,
               const char* reset_cause);

/// Bytes from the host, any chunking; executes each complete command line.
void hcfw_receive(hcfw* dev, const char* data, size_t size);

/// Call often: watchdog, due samples, the status once a second.
void hcfw_poll(hcfw* dev);

// ---- building blocks (used by the core, exposed for boards and tests) -------

/// CRC-16/CCITT-FALSE continued over `size` bytes; start with 0xFFFF.
uint16_t hcfw_crc16(uint16_t crc, const char* data, size_t size);

/// Writes a complete data frame line (LF-terminated, no NUL) into buf; returns its length.
size_t hcfw_format_data(char buf[HCFW_MAX_LINE], uint32_t epoch, uint32_t seq, hcfw_time t,
                        const int32_t counts[HCFW_CHANNELS]);

/// A linear analogue input: raw readings raw_lo..raw_hi map to counts lo..hi
/// (readings outside map beyond them, as measured); a reading below
/// fault_below or above fault_above is a sensor fault (HCFW_MISSING).
typedef struct {
  uint16_t raw_lo;
  uint16_t raw_hi;
  int32_t lo;
  int32_t hi;
  uint16_t fault_below;
  uint16_t fault_above;
} hcfw_scaling;

/// Counts for one raw reading, rounded to the nearest count.
int32_t hcfw_scale(const hcfw_scaling* s, uint16_t raw);

#ifdef __cplusplus
}
#endif

#endif
