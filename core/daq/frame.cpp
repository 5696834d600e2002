// SPDX-License-Identifier: GPL-3.0-or-later
#include "daq/frame.hpp"

#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "daq/crc16.hpp"

namespace hydrocast::daq {

namespace {

constexpr char kHex[] = "0123456789ABCDEF";
constexpr uint32_t kPow10u[] = {1, 10, 100, 1000, 10000};
constexpr std::size_t kMaxFields = 16;

// Decimals of the set points carried by status frames and commands.
constexpr int kKpaDecimals = 3;   // MPa with 3 decimals = kPa
constexpr int kFlowDecimals = 3;  // L/min with 3 decimals = mL/min
constexpr int kCdegDecimals = 2;  // degC with 2 decimals

// ---- text tables -------------------------------------------------------------

constexpr std::string_view kValveText[] = {"E", "C", "R"};
constexpr std::string_view kWatchdogText[] = {"OFF", "OK", "TRIP"};
constexpr std::string_view kAckText[] = {"OK", "BAD_FRAME", "UNKNOWN", "RANGE", "REFUSED"};
constexpr std::string_view kEventText[] = {"RESET", "SAFE", "CLEARED", "OVERRUN", "LIMIT", "INFO"};

template <class E, std::size_t N>
std::string_view enum_text(E e, const std::string_view (&table)[N]) {
  const auto i = static_cast<std::size_t>(e);
  if (i >= N) throw std::invalid_argument("daq encode: enum value out of range");
  return table[i];
}

template <class E, std::size_t N>
bool parse_enum(std::string_view s, const std::string_view (&table)[N], E& out) {
  for (std::size_t i = 0; i < N; ++i) {
    if (s == table[i]) {
      out = static_cast<E>(i);
      return true;
    }
  }
  return false;
}

bool is_id_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
         c == '-';
}
bool is_text_char(char c) { return c >= 0x20 && c <= 0x7E && c != '$' && c != '*' && c != ','; }

bool valid_id(std::string_view s) {
  if (s.empty() || s.size() > kMaxIdBytes) return false;
  for (char c : s)
    if (!is_id_char(c)) return false;
  return true;
}
bool valid_text(std::string_view s) {
  if (s.size() > kMaxTextBytes) return false;
  for (char c : s)
    if (!is_text_char(c)) return false;
  return true;
}

// ---- writer ------------------------------------------------------------------

/// Appends to a caller's fixed buffer; counts what would not fit.
class Writer {
 public:
  Writer(char* buf, std::size_t cap) noexcept : buf_(buf), cap_(cap) {}

  void put(char c) noexcept {
    if (n_ < cap_) buf_[n_] = c;
    ++n_;
  }
  void put(std::string_view s) noexcept {
    for (char c : s) put(c);
  }
  void sep() noexcept { put(','); }

  void uint(uint64_t v) noexcept {
    char tmp[20];
    int k = 0;
    do {
      tmp[k++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v != 0);
    while (k > 0) put(tmp[--k]);
  }

  /// counts / 10^decimals with exactly `decimals` digits after the point;
  /// kMissing writes nothing (an empty field).
  void fixed(int32_t counts, int decimals) noexcept {
    if (counts == kMissing) return;
    int64_t v = counts;
    if (v < 0) {
      put('-');
      v = -v;
    }
    const auto scale = kPow10u[decimals];
    uint(static_cast<uint64_t>(v) / scale);
    put('.');
    auto frac = static_cast<uint32_t>(static_cast<uint64_t>(v) % scale);
    for (int d = decimals - 1; d >= 0; --d) {
      put(static_cast<char>('0' + (frac / kPow10u[d]) % 10));
    }
  }

  /// '*', CRC of everything after the leading '$', line end.
  void finish() noexcept {
    const std::size_t body_end = n_ < cap_ ? n_ : cap_;
    const uint16_t crc = crc16_update(kCrc16Init, buf_ + 1, body_end - 1);
    put(kChecksumChar);
    for (int shift = 12; shift >= 0; shift -= 4) put(kHex[(crc >> shift) & 0xF]);
    put('\n');
  }

  std::size_t size() const noexcept { return n_; }
  bool overflow() const noexcept { return n_ > cap_; }

 private:
  char* buf_;
  std::size_t cap_;
  std::size_t n_ = 0;
};

void require(bool ok, const char* what) {
  if (ok) return;
  std::string msg = "daq encode: ";
  msg.append(what);
  throw std::invalid_argument(msg);
}

void fixed_set_point(Writer& w, int32_t counts, int decimals) {
  require(counts != kMissing, "set point has no value");
  w.fixed(counts, decimals);
}

void write_data(Writer& w, const DataFrame& f) noexcept {
  w.put("$D,");
  w.uint(f.epoch);
  w.sep();
  w.uint(f.seq);
  w.sep();
  w.uint(f.t_us);
  for (const ChannelSpec& s : kChannels) {
    w.sep();
    w.fixed(f.value[static_cast<std::size_t>(s.channel)], s.decimals);
  }
}

void write_body(Writer& w, const DataFrame& f) { write_data(w, f); }

void write_body(Writer& w, const HelloFrame& f) {
  require(valid_id(f.rig_id), "rig id must be 1..32 of [A-Za-z0-9._-]");
  require(valid_id(f.firmware), "firmware must be 1..32 of [A-Za-z0-9._-]");
  w.put("$H,");
  w.uint(f.version);
  w.sep();
  w.put(f.rig_id);
  w.sep();
  w.put(f.firmware);
  w.sep();
  w.uint(f.rate_hz);
  w.sep();
  w.uint(f.watchdog_ms);
  w.sep();
  w.uint(f.epoch);
  for (const ChannelSpec& s : kChannels) {
    const ChannelRange& r = f.range[static_cast<std::size_t>(s.channel)];
    w.sep();
    w.put(s.name);
    w.put(':');
    w.put(s.unit);
    w.put(':');
    fixed_set_point(w, r.lo, s.decimals);
    w.put(':');
    fixed_set_point(w, r.hi, s.decimals);
  }
}

void write_body(Writer& w, const AckFrame& f) {
  require(valid_text(f.message), "ack message must be 0..64 printable characters except $ * ,");
  w.put("$A,");
  w.uint(f.id);
  w.sep();
  w.put(enum_text(f.code, kAckText));
  if (!f.message.empty()) {
    w.sep();
    w.put(f.message);
  }
}

void write_body(Writer& w, const StatusFrame& f) {
  w.put("$S,");
  w.uint(f.epoch);
  w.sep();
  w.uint(f.t_us);
  w.sep();
  w.put(enum_text(f.valve7, kValveText));
  w.sep();
  w.put(enum_text(f.valve17, kValveText));
  w.sep();
  fixed_set_point(w, f.relief25_kpa, kKpaDecimals);
  w.sep();
  fixed_set_point(w, f.throttle9_ml_min, kFlowDecimals);
  w.sep();
  fixed_set_point(w, f.valve8_ml_min, kFlowDecimals);
  w.sep();
  w.put(f.heater_on ? '1' : '0');
  w.sep();
  fixed_set_point(w, f.heater_setpoint_cdeg, kCdegDecimals);
  w.sep();
  w.put(enum_text(f.watchdog, kWatchdogText));
  w.sep();
  w.put(f.safe ? '1' : '0');
  w.sep();
  w.put(f.streaming ? '1' : '0');
  w.sep();
  w.uint(f.rate_hz);
  w.sep();
  w.uint(f.rx_dropped);
}

void write_body(Writer& w, const EventFrame& f) {
  require(valid_text(f.detail), "event detail must be 0..64 printable characters except $ * ,");
  w.put("$E,");
  w.uint(f.epoch);
  w.sep();
  w.uint(f.t_us);
  w.sep();
  w.put(enum_text(f.kind, kEventText));
  if (!f.detail.empty()) {
    w.sep();
    w.put(f.detail);
  }
}

void command(Writer& w, uint32_t id, std::string_view verb) {
  w.put("$C,");
  w.uint(id);
  w.sep();
  w.put(verb);
}
/// A command with one set point: "$C,<id>,<verb>,<value with its decimals>".
void set_point_command(Writer& w, uint32_t id, std::string_view verb, int32_t counts, int decimals) {
  command(w, id, verb);
  w.sep();
  fixed_set_point(w, counts, decimals);
}

void write_body(Writer& w, const StartStreaming& f) { command(w, f.id, "START"); }
void write_body(Writer& w, const StopStreaming& f) { command(w, f.id, "STOP"); }
void write_body(Writer& w, const Identify& f) { command(w, f.id, "IDENT"); }
void write_body(Writer& w, const Heartbeat& f) { command(w, f.id, "HB"); }
void write_body(Writer& w, const EmergencyStop& f) { command(w, f.id, "ESTOP"); }
void write_body(Writer& w, const ClearSafeState& f) { command(w, f.id, "CLEAR"); }
void write_body(Writer& w, const SetRate& f) {
  command(w, f.id, "RATE");
  w.sep();
  w.uint(f.rate_hz);
}
void write_body(Writer& w, const SetDirectionalValve& f) {
  require(f.valve == 7 || f.valve == 17, "directional valve must be 7 or 17");
  command(w, f.id, f.valve == 7 ? "V7" : "V17");
  w.sep();
  w.put(enum_text(f.position, kValveText));
}
void write_body(Writer& w, const SetRelief25& f) { set_point_command(w, f.id, "RV25", f.kpa, kKpaDecimals); }
void write_body(Writer& w, const SetRelief23& f) { set_point_command(w, f.id, "RV23", f.kpa, kKpaDecimals); }
void write_body(Writer& w, const SetShutoff26& f) {
  command(w, f.id, "SV26");
  w.sep();
  w.put(f.shut ? '1' : '0');
}
void write_body(Writer& w, const SetThrottle9& f) {
  set_point_command(w, f.id, "TH9", f.ml_min, kFlowDecimals);
}
void write_body(Writer& w, const SetValve8& f) { set_point_command(w, f.id, "SC8", f.ml_min, kFlowDecimals); }
void write_body(Writer& w, const SetHeater& f) {
  command(w, f.id, "HEAT");
  w.sep();
  w.put(f.on ? '1' : '0');
}
void write_body(Writer& w, const SetHeaterSetpoint& f) {
  set_point_command(w, f.id, "HEATSP", f.cdeg, kCdegDecimals);
}

// ---- field parsers -------------------------------------------------------------

template <class T>
bool parse_uint(std::string_view s, T& out) {
  static_assert(std::is_unsigned_v<T>);
  if (s.empty() || s.size() > 20 || (s.size() > 1 && s[0] == '0')) return false;
  uint64_t v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
    const auto d = static_cast<uint64_t>(c - '0');
    if (v > (UINT64_MAX - d) / 10) return false;
    v = v * 10 + d;
  }
  if (v > static_cast<uint64_t>(std::numeric_limits<T>::max())) return false;
  out = static_cast<T>(v);
  return true;
}

/// Canonical fixed-point: -?(0|[1-9][0-9]*)\.[0-9]{decimals}, no "-0.000".
bool parse_fixed(std::string_view s, int decimals, int32_t& out) {
  bool neg = false;
  if (!s.empty() && s[0] == '-') {
    neg = true;
    s.remove_prefix(1);
  }
  const auto dot = static_cast<std::size_t>(decimals) + 1;
  if (s.size() < dot + 1 || s[s.size() - dot] != '.') return false;
  const std::string_view int_part = s.substr(0, s.size() - dot);
  const std::string_view frac_part = s.substr(s.size() - dot + 1);
  if (int_part.empty() || (int_part.size() > 1 && int_part[0] == '0')) return false;
  if (int_part.size() > 10) return false;
  int64_t v = 0;
  for (char c : int_part) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + (c - '0');
  }
  for (char c : frac_part) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + (c - '0');
    if (v > std::numeric_limits<int32_t>::max()) return false;
  }
  if (v > std::numeric_limits<int32_t>::max()) return false;
  if (neg && v == 0) return false;
  out = static_cast<int32_t>(neg ? -v : v);  // never kMissing: |v| <= INT32_MAX
  return true;
}

bool parse_bool(std::string_view s, bool& out) {
  if (s == "0" || s == "1") {
    out = s[0] == '1';
    return true;
  }
  return false;
}

bool parse_id(std::string_view s, std::string& out) {
  if (!valid_id(s)) return false;
  out.assign(s);
  return true;
}

bool parse_text(std::string_view s, std::string& out) {
  // The frame's character checks already exclude $ * , and control bytes.
  if (s.empty() || s.size() > kMaxTextBytes) return false;  // empty is written by omitting the field
  out.assign(s);
  return true;
}

/// The decoder's view of one line: its fields and the first failure.
struct Fields {
  std::array<std::string_view, kMaxFields> f{};
  std::size_t n = 0;
};

DecodeFailure fail(DecodeError code, int field = -1) { return DecodeFailure{code, field}; }

#define HC_FIELD(cond, index)                                                  \
  do {                                                                         \
    if (!(cond)) return fail(DecodeError::bad_field, static_cast<int>(index)); \
  } while (0)

DecodeResult decode_data(const Fields& in) {
  if (in.n != 9) return fail(DecodeError::bad_field_count);
  DataFrame f;
  HC_FIELD(parse_uint(in.f[1], f.epoch), 1);
  HC_FIELD(parse_uint(in.f[2], f.seq), 2);
  HC_FIELD(parse_uint(in.f[3], f.t_us), 3);
  for (std::size_t i = 0; i < kChannels.size(); ++i) {
    const std::string_view s = in.f[4 + i];
    if (s.empty()) {
      f.value[i] = kMissing;
    } else {
      HC_FIELD(parse_fixed(s, kChannels[i].decimals, f.value[i]), 4 + i);
    }
  }
  return Frame{f};
}

DecodeResult decode_hello(const Fields& in) {
  HelloFrame f;
  if (in.n < 2) return fail(DecodeError::bad_field_count);
  HC_FIELD(parse_uint(in.f[1], f.version), 1);
  if (f.version != kProtocolVersion) return fail(DecodeError::unsupported_version, 1);
  if (in.n != 7 + kChannelCount) return fail(DecodeError::bad_field_count);
  HC_FIELD(parse_id(in.f[2], f.rig_id), 2);
  HC_FIELD(parse_id(in.f[3], f.firmware), 3);
  HC_FIELD(parse_uint(in.f[4], f.rate_hz), 4);
  HC_FIELD(parse_uint(in.f[5], f.watchdog_ms), 5);
  HC_FIELD(parse_uint(in.f[6], f.epoch), 6);
  for (std::size_t i = 0; i < kChannels.size(); ++i) {
    // name:unit:lo:hi, name and unit as in kChannels
    std::string_view s = in.f[7 + i];
    const ChannelSpec& c = kChannels[i];
    const std::size_t head = c.name.size() + 1 + c.unit.size() + 1;
    HC_FIELD(s.size() > head && s.substr(0, c.name.size()) == c.name && s[c.name.size()] == ':' &&
                 s.substr(c.name.size() + 1, c.unit.size()) == c.unit && s[head - 1] == ':',
             7 + i);
    s.remove_prefix(head);
    const std::size_t colon = s.find(':');
    HC_FIELD(colon != std::string_view::npos, 7 + i);
    HC_FIELD(parse_fixed(s.substr(0, colon), c.decimals, f.range[i].lo), 7 + i);
    HC_FIELD(parse_fixed(s.substr(colon + 1), c.decimals, f.range[i].hi), 7 + i);
  }
  return Frame{std::move(f)};
}

DecodeResult decode_ack(const Fields& in) {
  if (in.n != 3 && in.n != 4) return fail(DecodeError::bad_field_count);
  AckFrame f;
  HC_FIELD(parse_uint(in.f[1], f.id), 1);
  HC_FIELD(parse_enum(in.f[2], kAckText, f.code), 2);
  if (in.n == 4) HC_FIELD(parse_text(in.f[3], f.message), 3);
  return Frame{std::move(f)};
}

DecodeResult decode_status(const Fields& in) {
  if (in.n != 15) return fail(DecodeError::bad_field_count);
  StatusFrame f;
  HC_FIELD(parse_uint(in.f[1], f.epoch), 1);
  HC_FIELD(parse_uint(in.f[2], f.t_us), 2);
  HC_FIELD(parse_enum(in.f[3], kValveText, f.valve7), 3);
  HC_FIELD(parse_enum(in.f[4], kValveText, f.valve17), 4);
  HC_FIELD(parse_fixed(in.f[5], kKpaDecimals, f.relief25_kpa), 5);
  HC_FIELD(parse_fixed(in.f[6], kFlowDecimals, f.throttle9_ml_min), 6);
  HC_FIELD(parse_fixed(in.f[7], kFlowDecimals, f.valve8_ml_min), 7);
  HC_FIELD(parse_bool(in.f[8], f.heater_on), 8);
  HC_FIELD(parse_fixed(in.f[9], kCdegDecimals, f.heater_setpoint_cdeg), 9);
  HC_FIELD(parse_enum(in.f[10], kWatchdogText, f.watchdog), 10);
  HC_FIELD(parse_bool(in.f[11], f.safe), 11);
  HC_FIELD(parse_bool(in.f[12], f.streaming), 12);
  HC_FIELD(parse_uint(in.f[13], f.rate_hz), 13);
  HC_FIELD(parse_uint(in.f[14], f.rx_dropped), 14);
  return Frame{f};
}

DecodeResult decode_event(const Fields& in) {
  if (in.n != 4 && in.n != 5) return fail(DecodeError::bad_field_count);
  EventFrame f;
  HC_FIELD(parse_uint(in.f[1], f.epoch), 1);
  HC_FIELD(parse_uint(in.f[2], f.t_us), 2);
  HC_FIELD(parse_enum(in.f[3], kEventText, f.kind), 3);
  if (in.n == 5) HC_FIELD(parse_text(in.f[4], f.detail), 4);
  return Frame{std::move(f)};
}

template <class C>
DecodeResult no_arg(const Fields& in, uint32_t id) {
  if (in.n != 3) return fail(DecodeError::bad_field_count);
  return Frame{C{id}};
}

template <class C, class V>
DecodeResult fixed_arg(const Fields& in, uint32_t id, int decimals, V C::*member) {
  if (in.n != 4) return fail(DecodeError::bad_field_count);
  C c{};
  c.id = id;
  HC_FIELD(parse_fixed(in.f[3], decimals, c.*member), 3);
  return Frame{c};
}

DecodeResult decode_verb(const Fields& in, uint32_t id) {
  const std::string_view verb = in.f[2];
  if (verb == "START") return no_arg<StartStreaming>(in, id);
  if (verb == "STOP") return no_arg<StopStreaming>(in, id);
  if (verb == "IDENT") return no_arg<Identify>(in, id);
  if (verb == "HB") return no_arg<Heartbeat>(in, id);
  if (verb == "ESTOP") return no_arg<EmergencyStop>(in, id);
  if (verb == "CLEAR") return no_arg<ClearSafeState>(in, id);
  if (verb == "RV25") return fixed_arg(in, id, kKpaDecimals, &SetRelief25::kpa);
  if (verb == "RV23") return fixed_arg(in, id, kKpaDecimals, &SetRelief23::kpa);
  if (verb == "TH9") return fixed_arg(in, id, kFlowDecimals, &SetThrottle9::ml_min);
  if (verb == "SC8") return fixed_arg(in, id, kFlowDecimals, &SetValve8::ml_min);
  if (verb == "HEATSP") return fixed_arg(in, id, kCdegDecimals, &SetHeaterSetpoint::cdeg);
  if (verb == "RATE") {
    if (in.n != 4) return fail(DecodeError::bad_field_count);
    SetRate c{id, 0};
    HC_FIELD(parse_uint(in.f[3], c.rate_hz), 3);
    return Frame{c};
  }
  if (verb == "HEAT") {
    if (in.n != 4) return fail(DecodeError::bad_field_count);
    SetHeater c{id, false};
    HC_FIELD(parse_bool(in.f[3], c.on), 3);
    return Frame{c};
  }
  if (verb == "SV26") {
    if (in.n != 4) return fail(DecodeError::bad_field_count);
    SetShutoff26 c{id, false};
    HC_FIELD(parse_bool(in.f[3], c.shut), 3);
    return Frame{c};
  }
  if (verb == "V7" || verb == "V17") {
    if (in.n != 4) return fail(DecodeError::bad_field_count);
    SetDirectionalValve c{id, static_cast<uint8_t>(verb == "V7" ? 7 : 17), ValvePosition::centre};
    HC_FIELD(parse_enum(in.f[3], kValveText, c.position), 3);
    return Frame{c};
  }
  return fail(DecodeError::unknown_type, 2);
}

DecodeResult decode_command(const Fields& in) {
  uint32_t id = 0;
  if (in.n < 2) return fail(DecodeError::bad_field_count);
  HC_FIELD(parse_uint(in.f[1], id), 1);
  DecodeResult r = in.n < 3 ? DecodeResult(fail(DecodeError::bad_field_count)) : decode_verb(in, id);
  if (r) return r;
  DecodeFailure e = r.error();
  e.command_id = id;
  return e;
}

#undef HC_FIELD

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

// The device-to-host alternatives come first in Frame, the commands after them.
constexpr std::size_t kFirstCommand = 5;
static_assert(std::is_same_v<std::variant_alternative_t<kFirstCommand, Frame>, StartStreaming>);

bool is_command(const Frame& f) noexcept { return f.index() >= kFirstCommand; }

Sample to_sample(const DataFrame& f) noexcept {
  Sample s;
  s.t = static_cast<double>(f.t_us) * 1e-6;
  s.epoch = f.epoch;
  s.seq = f.seq;
  s.measured = to_reading(f.value);
  return s;
}

DataFrame to_data_frame(const Sample& s) noexcept {
  DataFrame f;
  f.epoch = s.epoch;
  f.seq = s.seq;
  const double us = std::nearbyint(s.t * 1e6);
  f.t_us = (us >= 0.0 && us < 1.8e19) ? static_cast<uint64_t>(us) : 0;
  f.value = from_reading(s.measured);
  return f;
}

std::size_t encode_data(const DataFrame& f, char (&buf)[kMaxLineBytes]) noexcept {
  Writer w(buf, sizeof buf);
  write_data(w, f);
  w.finish();
  return w.size();  // at most 116 bytes: fits
}

void encode_to(const Frame& f, std::string& out) {
  char buf[2 * kMaxLineBytes];
  Writer w(buf, sizeof buf);
  std::visit([&w](const auto& frame) { write_body(w, frame); }, f);
  w.finish();
  require(!w.overflow() && w.size() - 1 <= kMaxFrameBytes, "frame longer than 254 bytes");
  out.append(buf, w.size());
}

std::string encode(const Frame& f) {
  std::string out;
  encode_to(f, out);
  return out;
}

std::string_view to_string(DecodeError e) noexcept {
  switch (e) {
    case DecodeError::empty:
      return "empty line";
    case DecodeError::no_start:
      return "no start character";
    case DecodeError::too_long:
      return "line too long";
    case DecodeError::bad_character:
      return "bad character";
    case DecodeError::no_checksum:
      return "no checksum";
    case DecodeError::bad_checksum:
      return "checksum mismatch";
    case DecodeError::unknown_type:
      return "unknown frame type or command";
    case DecodeError::bad_field_count:
      return "wrong number of fields";
    case DecodeError::bad_field:
      return "bad field";
    case DecodeError::unsupported_version:
      return "unsupported protocol version";
  }
  return "unknown error";
}

std::string describe(const DecodeFailure& e) {
  std::string s(to_string(e.code));
  if (e.field >= 0) {
    s.push_back(' ');
    s.append(std::to_string(e.field));
  }
  return s;
}

DecodeResult decode_line(std::string_view line) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  if (line.empty()) return fail(DecodeError::empty);
  if (line[0] != kStartChar) return fail(DecodeError::no_start);
  if (line.size() > kMaxFrameBytes) return fail(DecodeError::too_long);
  // '$' body '*' XXXX; the body holds neither '$' nor '*'.
  if (line.size() < 7 || line[line.size() - 5] != kChecksumChar) return fail(DecodeError::no_checksum);
  unsigned sent = 0;
  for (std::size_t i = line.size() - 4; i < line.size(); ++i) {
    const int h = hex_value(line[i]);
    if (h < 0) return fail(DecodeError::no_checksum);
    sent = (sent << 4) | static_cast<unsigned>(h);
  }
  const std::string_view body = line.substr(1, line.size() - 6);
  for (char c : body) {
    if (c < 0x20 || c > 0x7E || c == kStartChar || c == kChecksumChar)
      return fail(DecodeError::bad_character);
  }
  if (crc16(body) != sent) return fail(DecodeError::bad_checksum);

  Fields in;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = body.find(',', start);
    if (in.n == kMaxFields) {
      // too many fields; a command whose id parses still gets its id, for the error reply
      DecodeFailure e = fail(DecodeError::bad_field_count);
      uint32_t id = 0;
      if (in.f[0] == "C" && parse_uint(in.f[1], id)) e.command_id = id;
      return e;
    }
    in.f[in.n++] =
        body.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  const std::string_view type = in.f[0];
  if (type == "D") return decode_data(in);
  if (type == "C") return decode_command(in);
  if (type == "S") return decode_status(in);
  if (type == "A") return decode_ack(in);
  if (type == "E") return decode_event(in);
  if (type == "H") return decode_hello(in);
  return fail(DecodeError::unknown_type, 0);
}

}  // namespace hydrocast::daq
