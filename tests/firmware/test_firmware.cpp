// SPDX-License-Identifier: GPL-3.0-or-later
// The reference firmware's core (firmware/, C99) on a fake board, checked
// against HydroCast's own protocol code: every line the firmware writes must
// decode with daq::decode_line, the commands it gets come from daq::encode or
// from the examples of docs/daq-protocol.md, the replies to bad lines follow
// daq::decode_line's verdict on them, and sequence numbers go through
// daq::SequenceTracker.
#include <gtest/gtest.h>

#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "../support/source_dir.hpp"
#include "daq/crc16.hpp"
#include "daq/frame.hpp"
#include "daq/framer.hpp"
#include "daq/sequence.hpp"
#include "hcfw.h"

namespace hydrocast::daq {
namespace {

static_assert(HCFW_MAX_LINE == kMaxLineBytes);
static_assert(HCFW_MAX_FRAME == kMaxFrameBytes);
static_assert(HCFW_WATCHDOG_MS == kWatchdogTimeoutMs);
static_assert(HCFW_CHANNELS == kChannelCount);
static_assert(HCFW_MISSING == kMissing);

// ---- the fake board ----------------------------------------------------------

/// The firmware on a board whose clock the test moves by hand. Everything the
/// firmware writes goes through HydroCast's LineFramer and decoder.
class Bench {
 public:
  explicit Bench(bool with_micros = true, uint64_t clock_us = 0) : clock_us_(clock_us) {
    hcfw_config_defaults(&cfg);
    cfg.rig_id = "HC-SIM-01";
    cfg.firmware = "0.1.0";
    hal_.ctx = this;
    hal_.millis = [](void* c) { return static_cast<uint32_t>(of(c).clock_us_ / 1000u); };
    hal_.micros = with_micros ? +[](void* c) { return static_cast<uint32_t>(of(c).clock_us_); } : nullptr;
    hal_.read_inputs = [](void* c, int32_t counts[HCFW_CHANNELS]) {
      for (int i = 0; i < HCFW_CHANNELS; ++i) counts[i] = of(c).inputs[static_cast<std::size_t>(i)];
    };
    hal_.write = [](void* c, const char* data, std::size_t size) { of(c).written_.append(data, size); };
    hal_.tx_free = [](void* c) { return of(c).tx_room; };
    hal_.set_outputs = [](void* c, const hcfw_outputs* o) {
      of(c).outputs = *o;
      ++of(c).output_calls;
    };
  }

  void start(uint32_t epoch = 4, const char* cause = "power on") {
    hcfw_init(&dev_, &hal_, &cfg, epoch, cause);
  }
  void send(std::string_view bytes) { hcfw_receive(&dev_, bytes.data(), bytes.size()); }
  void send(const Frame& command) { send(encode(command)); }

  /// Moves the clock on by `us`, polling after every `step_us`.
  void run_us(uint64_t us, uint32_t step_us = 100) {
    for (uint64_t t = 0; t < us; t += step_us) {
      clock_us_ += step_us;
      hcfw_poll(&dev_);
    }
  }
  void run_ms(uint32_t ms) { run_us(ms * 1000ull, 1000); }
  /// Moves the clock without polling (a busy main loop).
  void stall_us(uint64_t us) { clock_us_ += us; }
  uint64_t clock_us() const { return clock_us_; }

  /// The lines written since the last call, line ends removed.
  std::vector<std::string> take_lines() {
    framer_.feed(written_);
    written_.clear();
    std::vector<std::string> out;
    while (auto l = framer_.next_line()) out.emplace_back(*l);
    const FramerStats& s = framer_.stats();
    EXPECT_EQ(s.bytes_discarded, 0u) << "the firmware wrote bytes outside its frames";
    EXPECT_EQ(s.overlong, 0u);
    EXPECT_EQ(s.malformed, 0u);
    EXPECT_EQ(framer_.pending(), 0u) << "a frame without its line end";
    return out;
  }

  /// The frames written since the last call; each must decode.
  std::vector<Frame> take() {
    std::vector<Frame> out;
    for (const std::string& l : take_lines()) {
      DecodeResult r = decode_line(l);
      if (!r) {
        ADD_FAILURE() << "HydroCast rejects the firmware's line " << l << ": " << describe(r.error());
        continue;
      }
      EXPECT_FALSE(is_command(r.value())) << l;
      out.push_back(std::move(r).value());
    }
    return out;
  }

  const hcfw& dev() const { return dev_; }
  hcfw& dev() { return dev_; }

  hcfw_config cfg{};
  std::array<int32_t, HCFW_CHANNELS> inputs{};
  std::size_t tx_room = std::numeric_limits<std::size_t>::max();
  hcfw_outputs outputs{};
  int output_calls = 0;

 private:
  static Bench& of(void* ctx) { return *static_cast<Bench*>(ctx); }

  hcfw dev_{};
  hcfw_hal hal_{};
  uint64_t clock_us_ = 0;
  std::string written_;
  LineFramer framer_;
};

// ---- helpers -----------------------------------------------------------------

/// `$<body>*<CRC>` with HydroCast's CRC, LF-terminated.
std::string line(std::string_view body) {
  char crc[8];
  std::snprintf(crc, sizeof crc, "%04X", static_cast<unsigned>(crc16(body)));
  return "$" + std::string(body) + "*" + crc + "\n";
}

/// The lines of the code block after `<!-- examples: NAME -->` in docs/daq-protocol.md.
std::vector<std::string> doc_examples(const std::string& name) {
  std::ifstream in(hctest::source_dir() + "/docs/daq-protocol.md");
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> out;
  const std::size_t marker = doc.find("<!-- examples: " + name + " -->");
  if (marker == std::string::npos) {
    ADD_FAILURE() << "docs/daq-protocol.md has no example block " << name;
    return out;
  }
  std::size_t pos = doc.find('\n', doc.find("```", marker)) + 1;
  const std::size_t end = doc.find("\n```", pos);
  while (pos < end) {
    const std::size_t nl = doc.find('\n', pos);
    out.push_back(doc.substr(pos, nl - pos));
    pos = nl + 1;
  }
  return out;
}

template <class T>
std::vector<T> all_of_type(const std::vector<Frame>& frames) {
  std::vector<T> out;
  for (const Frame& f : frames)
    if (const T* t = std::get_if<T>(&f)) out.push_back(*t);
  return out;
}

/// The one ack among the frames.
AckFrame the_ack(const std::vector<Frame>& frames) {
  const auto acks = all_of_type<AckFrame>(frames);
  EXPECT_EQ(acks.size(), 1u) << "exactly one ack per command";
  return acks.empty() ? AckFrame{0xFFFFFFFFu, AckCode::ok, "none"} : acks.front();
}

ValvePosition position(hcfw_valve v) {
  switch (v) {
    case HCFW_EXTEND:
      return ValvePosition::extend;
    case HCFW_RETRACT:
      return ValvePosition::retract;
    default:
      return ValvePosition::centre;
  }
}

WatchdogState watchdog_state(hcfw_watchdog w) {
  return w == HCFW_WD_OFF ? WatchdogState::off : w == HCFW_WD_OK ? WatchdogState::ok : WatchdogState::tripped;
}

/// The status frame the device's state calls for (t_us left at 0).
StatusFrame status_of(const hcfw& d) {
  StatusFrame s;
  s.epoch = d.epoch;
  s.valve7 = position(d.out.v7);
  s.valve17 = position(d.out.v17);
  s.relief25_kpa = d.out.rv25_kpa;
  s.throttle9_ml_min = d.out.th9_ml_min;
  s.valve8_ml_min = d.out.sc8_ml_min;
  s.heater_on = d.out.heater_on != 0;
  s.heater_setpoint_cdeg = d.out.heater_sp_cdeg;
  s.watchdog = watchdog_state(d.watchdog);
  s.safe = d.out.safe != 0;
  s.streaming = d.streaming != 0;
  s.rate_hz = d.rate_hz;
  s.rx_dropped = d.rx_dropped;
  return s;
}

StatusFrame without_time(StatusFrame s) {
  s.t_us = 0;
  return s;
}

/// The doc's list of commands answered REFUSED in the safe state.
bool is_actuator(const Frame& f) {
  return std::holds_alternative<SetDirectionalValve>(f) || std::holds_alternative<SetRelief25>(f) ||
         std::holds_alternative<SetRelief23>(f) || std::holds_alternative<SetShutoff26>(f) ||
         std::holds_alternative<SetThrottle9>(f) || std::holds_alternative<SetValve8>(f) ||
         std::holds_alternative<SetHeater>(f) || std::holds_alternative<SetHeaterSetpoint>(f);
}

uint32_t id_of(const Frame& command) {
  return std::visit(
      [](const auto& c) -> uint32_t {
        if constexpr (requires { c.id; }) {
          return c.id;
        } else {
          return 0;
        }
      },
      command);
}

/// The firmware's state shows the effect of an accepted command (values within the limits).
struct Effect {
  const hcfw& d;
  void operator()(const StartStreaming&) const { EXPECT_TRUE(d.streaming); }
  void operator()(const StopStreaming&) const { EXPECT_FALSE(d.streaming); }
  void operator()(const SetRate& c) const { EXPECT_EQ(d.rate_hz, c.rate_hz); }
  void operator()(const SetDirectionalValve& c) const {
    EXPECT_EQ(position(c.valve == 7 ? d.out.v7 : d.out.v17), c.position);
  }
  void operator()(const SetRelief25& c) const { EXPECT_EQ(d.out.rv25_kpa, c.kpa); }
  void operator()(const SetRelief23& c) const { EXPECT_EQ(d.out.rv23_kpa, c.kpa); }
  void operator()(const SetShutoff26& c) const { EXPECT_EQ(d.out.sv26_closed != 0, c.shut); }
  void operator()(const SetThrottle9& c) const { EXPECT_EQ(d.out.th9_ml_min, c.ml_min); }
  void operator()(const SetValve8& c) const { EXPECT_EQ(d.out.sc8_ml_min, c.ml_min); }
  void operator()(const SetHeater& c) const { EXPECT_EQ(d.out.heater_on != 0, c.on); }
  void operator()(const SetHeaterSetpoint& c) const { EXPECT_EQ(d.out.heater_sp_cdeg, c.cdeg); }
  void operator()(const EmergencyStop&) const { EXPECT_TRUE(d.out.safe); }
  void operator()(const ClearSafeState&) const { EXPECT_FALSE(d.out.safe); }
  template <class Other>  // IDENT, HB: nothing to see; device frames: not commands
  void operator()(const Other&) const {}
};

void expect_effect(const Frame& command, const hcfw& d) { std::visit(Effect{d}, command); }

/// The outputs the safe state of the doc calls for.
void expect_safe_outputs(const hcfw_outputs& o) {
  EXPECT_TRUE(o.safe);
  EXPECT_EQ(position(o.v7), ValvePosition::centre);
  EXPECT_EQ(position(o.v17), ValvePosition::centre);
  EXPECT_FALSE(o.heater_on);
  EXPECT_EQ(o.rv25_kpa, 0);
  EXPECT_EQ(o.rv23_kpa, 0);
  EXPECT_FALSE(o.sv26_closed);
}

Frame random_command(std::mt19937& rng, uint32_t id, const hcfw_config& cfg) {
  static constexpr uint32_t kRates[] = {100, 500, 1000, 2000, 5000, 10000};
  const auto in = [&rng](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  switch (in(0, 15)) {
    case 0:
      return StartStreaming{id};
    case 1:
      return StopStreaming{id};
    case 2:
      return SetRate{id, kRates[in(0, 5)]};
    case 3:
      return Identify{id};
    case 4:
      return SetDirectionalValve{id, static_cast<uint8_t>(in(0, 1) ? 7 : 17),
                                 static_cast<ValvePosition>(in(0, 2))};
    case 5:
      return SetRelief25{id, in(0, cfg.rv25_max_kpa)};
    case 6:
      return SetRelief23{id, in(0, cfg.rv23_max_kpa)};
    case 7:
      return SetShutoff26{id, in(0, 1) == 1};
    case 8:
      return SetThrottle9{id, in(0, cfg.th9_max_ml_min)};
    case 9:
      return SetValve8{id, in(0, cfg.sc8_max_ml_min)};
    case 10:
      return SetHeater{id, in(0, 1) == 1};
    case 11:
      return SetHeaterSetpoint{id, in(cfg.heater_sp_min_cdeg, cfg.heater_sp_max_cdeg)};
    case 12:
      return EmergencyStop{id};
    case 13:
      return ClearSafeState{id};
    default:
      return Heartbeat{id};
  }
}

// ---- checksum and encoding -------------------------------------------------------

TEST(Firmware, CrcIsTheDocumentsCrc16) {
  EXPECT_EQ(hcfw_crc16(0xFFFF, "123456789", 9), 0x29B1);  // the doc's check value
  EXPECT_EQ(hcfw_crc16(0xFFFF, "C,1,IDENT", 9), 0x00A1);  // the doc's example
  std::mt19937 rng(7);
  for (int n = 0; n < 300; ++n) {
    std::string s(static_cast<std::size_t>(n), '\0');
    for (char& c : s) c = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
    const std::size_t cut = s.size() / 3;
    const uint16_t part = hcfw_crc16(0xFFFF, s.data(), cut);
    EXPECT_EQ(hcfw_crc16(part, s.data() + cut, s.size() - cut), crc16(s)) << n;
  }
}

TEST(Firmware, DataFramesAreTheDocumentsExamples) {
  int checked = 0;
  for (const std::string& l : doc_examples("valid")) {
    if (l.rfind("$D,", 0) != 0) continue;
    const auto d = std::get<DataFrame>(decode_line(l).value());
    const hcfw_time t{static_cast<uint32_t>(d.t_us / 1000000u), static_cast<uint32_t>(d.t_us % 1000000u)};
    char buf[HCFW_MAX_LINE];
    const std::size_t n = hcfw_format_data(buf, d.epoch, d.seq, t, d.value.data());
    EXPECT_EQ(std::string(buf, n), l + "\n");
    ++checked;
  }
  EXPECT_EQ(checked, 5);
}

TEST(Firmware, ExtremeDataFramesDecode) {
  const int32_t widest[HCFW_CHANNELS] = {-2147483647, 2147483647, -1, 0, HCFW_MISSING};
  char buf[HCFW_MAX_LINE];
  const std::size_t n = hcfw_format_data(buf, 4294967295u, 4294967295u, {4294967295u, 999999u}, widest);
  const DecodeResult r = decode_line(std::string_view(buf, n));
  ASSERT_TRUE(r) << std::string(buf, n);
  const auto& d = std::get<DataFrame>(r.value());
  EXPECT_EQ(d.epoch, 4294967295u);
  EXPECT_EQ(d.seq, 4294967295u);
  EXPECT_EQ(d.t_us, 4294967295ull * 1000000u + 999999u);
  EXPECT_EQ(d.value, (ChannelCounts{-2147483647, 2147483647, -1, 0, kMissing}));
}

// ---- start, hello, status ------------------------------------------------------------

TEST(Firmware, StartSendsTheResetEventThenTheHello) {
  Bench b;
  b.start(4);
  const std::vector<std::string> lines = b.take_lines();
  ASSERT_EQ(lines.size(), 2u);
  // the first two lines of the doc's session, to the byte
  const std::vector<std::string> session = doc_examples("session");
  EXPECT_EQ("< " + lines[0], session.at(0));
  EXPECT_EQ(
      lines[1],
      "$H,1,HC-SIM-01,0.1.0,1000,1000,4,pn:MPa:0.0000:25.0000,pr:MPa:0.0000:25.0000,Qs:L/min:0.000:10.000,"
      "T:degC:0.00:100.00,x:mm:0.000:300.000*C1B3");
  const auto hello = std::get<HelloFrame>(decode_line(lines[1]).value());
  EXPECT_EQ(hello.watchdog_ms, kWatchdogTimeoutMs);
  for (std::size_t i = 0; i < kChannels.size(); ++i)
    EXPECT_EQ(hello.range[i], (ChannelRange{kChannels[i].default_lo, kChannels[i].default_hi}));
  // at rest and not armed
  EXPECT_EQ(b.output_calls, 1);
  EXPECT_FALSE(b.outputs.safe);
  EXPECT_EQ(position(b.outputs.v7), ValvePosition::centre);
  EXPECT_EQ(b.dev().watchdog, HCFW_WD_OFF);
}

TEST(Firmware, HelloCarriesTheConfiguredRanges) {
  Bench b;
  b.cfg.range[HCFW_PR] = {0, 25000};  // the doc's 2.5 MPa rod-side transmitter
  b.cfg.range[HCFW_T] = {-2000, 15000};
  b.cfg.rig_id = "Rig_7.b-2";
  b.start(9);
  const auto hello = all_of_type<HelloFrame>(b.take()).at(0);
  EXPECT_EQ(hello.rig_id, "Rig_7.b-2");
  EXPECT_EQ(hello.epoch, 9u);
  EXPECT_EQ(hello.range[1], (ChannelRange{0, 25000}));
  EXPECT_EQ(hello.range[3], (ChannelRange{-2000, 15000}));
  EXPECT_NE(encode(hello).find(",pr:MPa:0.0000:2.5000,"), std::string::npos);
}

TEST(Firmware, StatusOnceASecond) {
  Bench b;
  b.start();
  b.take();
  b.run_ms(3500);
  const auto status = all_of_type<StatusFrame>(b.take());
  ASSERT_EQ(status.size(), 3u);
  for (std::size_t i = 0; i < status.size(); ++i) {
    EXPECT_EQ(status[i].t_us, (i + 1) * 1000000u);
    EXPECT_EQ(without_time(status[i]), status_of(b.dev()));
  }
  EXPECT_EQ(status[0].watchdog, WatchdogState::off);
  EXPECT_EQ(status[0].heater_setpoint_cdeg, b.cfg.heater_sp_cdeg);
}

// ---- commands ------------------------------------------------------------------

TEST(Firmware, EveryCommandOfTheDocumentIsAckedAndApplied) {
  Bench b;
  b.start();
  b.take();
  int commands = 0;
  for (const std::string& l : doc_examples("valid")) {
    if (l.rfind("$C,", 0) != 0) continue;
    const Frame command = decode_line(l).value();
    b.send(l + "\n");
    const std::vector<Frame> out = b.take();
    ASSERT_FALSE(out.empty()) << l;
    ASSERT_TRUE(std::holds_alternative<AckFrame>(out[0])) << "the ack comes first: " << l;
    EXPECT_EQ(the_ack(out), (AckFrame{id_of(command), AckCode::ok, ""})) << l;
    expect_effect(command, b.dev());
    EXPECT_EQ(b.outputs.safe, b.dev().out.safe) << "the board has the outputs";
    EXPECT_EQ(all_of_type<HelloFrame>(out).size(), std::holds_alternative<Identify>(command) ? 1u : 0u);
    ++commands;
  }
  EXPECT_EQ(commands, 17);
  EXPECT_EQ(b.dev().rx_dropped, 0u);
}

TEST(Firmware, TheDocumentsSessionGetsItsReplies) {
  Bench b;
  b.start(4);
  std::vector<std::string> expected;  // the device's lines of the session but data frames
  std::vector<DataFrame> expected_data;
  int commands = 0;
  for (const std::string& l : doc_examples("session")) {
    if (l.rfind("> ", 0) == 0) {
      b.run_ms(1);
      b.send(l.substr(2) + "\n");
      ++commands;
    } else if (l.rfind("< $D", 0) == 0) {
      expected_data.push_back(std::get<DataFrame>(decode_line(l.substr(2)).value()));
    } else {
      expected.push_back(l.substr(2));
    }
  }
  b.run_ms(1);
  const std::vector<std::string> out = b.take_lines();
  std::size_t next = 0, acks = 0;
  std::vector<DataFrame> data;
  for (const std::string& l : out) {
    if (next < expected.size() && l == expected[next]) ++next;
    if (l.rfind("$A,", 0) == 0) ++acks;
    if (l.rfind("$D,", 0) == 0) data.push_back(std::get<DataFrame>(decode_line(l).value()));
  }
  EXPECT_EQ(next, expected.size()) << "missing, in order: " << (next < expected.size() ? expected[next] : "");
  EXPECT_EQ(acks, static_cast<std::size_t>(commands));
  ASSERT_GE(data.size(), expected_data.size());
  for (std::size_t i = 0; i < expected_data.size(); ++i) {
    EXPECT_EQ(data[i].epoch, expected_data[i].epoch);
    EXPECT_EQ(data[i].seq, expected_data[i].seq);
  }
}

TEST(Firmware, CommandsFromHydroCastsEncoderAreAckedAndApplied) {
  Bench b;
  b.start();
  b.take();
  std::mt19937 rng(2024);
  int refused = 0, status_frames = 0;
  for (uint32_t i = 0; i < 600; ++i) {
    const uint32_t id = 4294967000u + i;  // the host's id wraps at 2^32
    const Frame command = random_command(rng, id, b.cfg);
    const hcfw before = b.dev();
    b.send(command);
    const std::vector<Frame> out = b.take();
    const bool refuse = before.out.safe && is_actuator(command);
    ASSERT_FALSE(out.empty());
    ASSERT_TRUE(std::holds_alternative<AckFrame>(out[0]));
    EXPECT_EQ(std::get<AckFrame>(out[0]).id, id);
    EXPECT_EQ(the_ack(out).code, refuse ? AckCode::refused : AckCode::ok) << encode(command);
    if (refuse) {
      ++refused;
      EXPECT_EQ(the_ack(out).message, "safe state");
      EXPECT_EQ(status_of(before), status_of(b.dev())) << "a refused command has no effect";
      EXPECT_EQ(before.out.rv23_kpa, b.dev().out.rv23_kpa);
      EXPECT_EQ(before.out.sv26_closed, b.dev().out.sv26_closed);
    } else {
      expect_effect(command, b.dev());
    }
    // a status frame exactly when a field of it changed, with the new state
    const auto status = all_of_type<StatusFrame>(out);
    const bool changed = status_of(before) != status_of(b.dev());
    EXPECT_EQ(status.size(), changed ? 1u : 0u) << encode(command);
    if (!status.empty()) {
      EXPECT_EQ(without_time(status.back()), status_of(b.dev()));
      ++status_frames;
    }
    b.run_us(300);  // data frames between the commands when streaming
    b.take();
  }
  EXPECT_GT(refused, 10);
  EXPECT_GT(status_frames, 100);
  EXPECT_EQ(b.dev().rx_dropped, 0u);
}

TEST(Firmware, ValuesBeyondTheRigAnswerRangeOrAreClipped) {
  Bench b;
  b.start();
  b.send(Heartbeat{1});  // armed: the status of the arming is not in the way
  b.take();
  const hcfw_outputs rest = b.dev().out;

  // the doc's RANGE example, to the byte
  b.send(SetRate{42, 20000});
  EXPECT_EQ(b.take_lines(), std::vector<std::string>{"$A,42,RANGE,rate 20000 Hz not supported*1163"});
  for (const Frame& f :
       {Frame{SetRate{43, 750}}, Frame{SetRate{44, 0}}, Frame{SetRelief25{45, -1}},
        Frame{SetRelief23{46, -15000}}, Frame{SetThrottle9{47, -6000}}, Frame{SetValve8{48, -1}},
        Frame{SetHeaterSetpoint{49, 15000}}, Frame{SetHeaterSetpoint{50, 500}}}) {
    b.send(f);
    const std::vector<Frame> out = b.take();
    EXPECT_EQ(the_ack(out).code, AckCode::range) << encode(f);
    EXPECT_EQ(the_ack(out).id, id_of(f));
    EXPECT_EQ(all_of_type<EventFrame>(out).size(), 0u);
  }
  EXPECT_EQ(b.dev().rate_hz, 1000u);
  EXPECT_EQ(status_of(b.dev()).relief25_kpa, rest.rv25_kpa);
  EXPECT_EQ(b.dev().out.heater_sp_cdeg, rest.heater_sp_cdeg);

  // above the highest setting: clipped, with a LIMIT event
  b.send(SetRelief23{51, 99000});
  std::vector<Frame> out = b.take();
  EXPECT_EQ(the_ack(out).code, AckCode::ok);
  EXPECT_EQ(b.dev().out.rv23_kpa, b.cfg.rv23_max_kpa);
  ASSERT_EQ(all_of_type<EventFrame>(out).size(), 1u);
  EXPECT_EQ(all_of_type<EventFrame>(out)[0].kind, EventKind::limit);
  EXPECT_EQ(all_of_type<EventFrame>(out)[0].detail, "RV23 clipped to 16.000");
  EXPECT_EQ(all_of_type<StatusFrame>(out).size(), 0u) << "RV23 is no field of the status frame";

  b.send(SetRelief25{52, 20000});
  out = b.take();
  EXPECT_EQ(the_ack(out).code, AckCode::ok);
  EXPECT_EQ(all_of_type<EventFrame>(out).at(0).detail, "RV25 clipped to 14.000");
  EXPECT_EQ(all_of_type<StatusFrame>(out).at(0).relief25_kpa, b.cfg.rv25_max_kpa);

  // TH9 above the capacity (HydroCast sends 60.000) opens the throttle fully
  b.send(SetThrottle9{53, 60000});
  out = b.take();
  EXPECT_EQ(the_ack(out).code, AckCode::ok);
  EXPECT_EQ(b.dev().out.th9_ml_min, b.cfg.th9_max_ml_min);
  EXPECT_EQ(all_of_type<EventFrame>(out).size(), 0u);
  EXPECT_EQ(all_of_type<StatusFrame>(out).at(0).throttle9_ml_min, b.cfg.th9_max_ml_min);

  b.cfg.max_rate_hz = 500;  // a device that cannot sample faster
  b.send(SetRate{54, 1000});
  EXPECT_EQ(the_ack(b.take()).code, AckCode::range);
  b.send(SetRate{55, 500});
  EXPECT_EQ(the_ack(b.take()).code, AckCode::ok);
  EXPECT_EQ(b.dev().rx_dropped, 0u) << "RANGE answers valid lines";
}

// ---- bad lines -------------------------------------------------------------------

/// What the device must answer to a line, by HydroCast's decoder: nothing for
/// a line whose checksum fails or that is no command; UNKNOWN or BAD_FRAME
/// with the id the decoder found for a command line that does not parse.
std::vector<AckFrame> replies_by_hydrocast(const std::string& l) {
  const DecodeResult r = decode_line(l);
  if (r)
    return is_command(r.value()) ? std::vector<AckFrame>{{id_of(r.value()), AckCode::ok, ""}}
                                 : std::vector<AckFrame>{};
  const DecodeFailure& e = r.error();
  const bool command_line = l.size() > 2 && l.compare(0, 2, "$C") == 0 && (l[2] == ',' || l[2] == '*');
  if (!command_line || e.code == DecodeError::bad_checksum || e.code == DecodeError::no_checksum ||
      e.code == DecodeError::bad_character)
    return {};
  return {{e.command_id, e.code == DecodeError::unknown_type ? AckCode::unknown : AckCode::bad_frame, ""}};
}

TEST(Firmware, BadLinesGetTheDocumentsRepliesAndHaveNoEffect) {
  std::vector<std::string> lines;
  for (const std::string& l : doc_examples("invalid")) lines.push_back(l.substr(l.find('$')));
  for (const char* body : {"C,x,HB",
                           "C",
                           "C,5",
                           "C,6,HB,1",
                           "C,7,RATE,01000",
                           "C,8,RV25,1.5",
                           "C,9,RV25,-0.000",
                           "C,10,V7,X",
                           "C,11,HEAT,2",
                           "C,12,SV26,",
                           "C,13,TH9,6.0000",
                           "C,14,rate,100",
                           "C,4294967296,HB",
                           "C,,HB",
                           "C,15,",
                           "C,16,HEATSP,41.000",
                           "C,17,V17,EE",
                           "C,18,RATE,4294967296",
                           "C,19,RV23,2147483.648",
                           "C,20,START,",
                           "CC,21,HB",
                           "c,22,HB",
                           "D,3,0,0,2.6012,0.1503,2.301,24.00,6.104",
                           "A,41,OK",
                           "C,23,ESTOPX"})
    lines.push_back(line(body).substr(0, line(body).size() - 1));
  std::string lower = line("C,24,ESTOP");
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  ASSERT_NE(lower, line("C,24,ESTOP")) << "a checksum with letters";
  lines.push_back("$C,24,ESTOP*" + lower.substr(lower.size() - 5, 4));  // lower-case checksum
  lines.push_back("$C,25,ES*OP*" + line("C,25,ES*OP").substr(12, 4));   // '*' inside the body

  Bench b;
  b.start();
  b.take();
  const hcfw_outputs rest = b.dev().out;
  uint32_t dropped = 0;
  for (const std::string& l : lines) {
    const std::vector<AckFrame> want = replies_by_hydrocast(l);
    ASSERT_TRUE(want.empty() || want[0].code != AckCode::ok) << "not a bad line: " << l;
    b.send(l + "\n");
    std::vector<AckFrame> got = all_of_type<AckFrame>(b.take());
    for (AckFrame& a : got) a.message.clear();
    EXPECT_EQ(got, want) << l;
    EXPECT_EQ(b.dev().rx_dropped, ++dropped) << l;
  }
  // none of them was used: nothing moved, the watchdog is not armed
  EXPECT_EQ(b.output_calls, 1);
  EXPECT_EQ(status_of(b.dev()).relief25_kpa, rest.rv25_kpa);
  EXPECT_FALSE(b.dev().streaming);
  b.run_ms(2500);
  const auto status = all_of_type<StatusFrame>(b.take());
  ASSERT_EQ(status.size(), 2u);
  EXPECT_EQ(status[1].watchdog, WatchdogState::off);
  EXPECT_FALSE(status[1].safe);
  EXPECT_EQ(status[1].rx_dropped, dropped);
}

TEST(Firmware, AnIdThatParsesIsAckedEvenWithTooManyFields) {
  Bench b;
  b.start();
  b.take();
  std::string body = "C,77,HB";
  for (int i = 0; i < 20; ++i) body += ",1";
  b.send(line(body));
  EXPECT_EQ(the_ack(b.take()), (AckFrame{77, AckCode::bad_frame, "wrong number of fields"}));
}

TEST(Firmware, ReceiverDropsAndResynchronisesAsHydroCastsFramer) {
  std::string stream;
  const auto add = [&stream](const std::string& s) { stream += s; };
  add(line("C,1,HB"));
  add("$C,2,HB," + std::string(300, 'A') + "\n");  // over-long
  add(line("C,3,HB"));
  std::string full = "C,4,";
  full += std::string(kMaxFrameBytes - 6 - full.size(), 'X');  // exactly 254 bytes from '$': kept, UNKNOWN
  add(line(full));
  full += "X";  // 255: over-long
  add(line(full));
  add("$C,5,H\x01"
      "B*0000\n");                  // a control byte inside
  add("$C,6,HB" + line("C,7,HB"));  // cut short by the next '$'
  add(std::string("garbage\xff\x80 bytes") + line("C,8,HB"));
  add("\r\n\r\n");  // empty lines
  std::string cr = line("C,9,HB");
  cr.back() = '\r';
  add(cr);
  std::string crlf = line("C,10,HB");
  crlf.insert(crlf.size() - 1, "\r");
  add(crlf);
  add(line("C,11,HB").insert(3, "9"));  // bad checksum
  add(line("C,12,FOO"));                // unknown: dropped, answered

  for (const std::size_t chunk : {stream.size(), std::size_t{1}, std::size_t{7}}) {
    Bench b;
    b.start();
    b.take();
    for (std::size_t i = 0; i < stream.size(); i += chunk) b.send(std::string_view(stream).substr(i, chunk));
    std::vector<uint32_t> ok, other;
    for (const AckFrame& a : all_of_type<AckFrame>(b.take()))
      (a.code == AckCode::ok ? ok : other).push_back(a.id);
    EXPECT_EQ(ok, (std::vector<uint32_t>{1, 3, 7, 8, 9, 10})) << "chunk " << chunk;
    EXPECT_EQ(other, (std::vector<uint32_t>{4, 12}));

    // the same bytes through HydroCast's framer: the lines it cannot use are the device's dropped ones
    LineFramer host;
    host.feed(stream);
    while (host.next()) {
    }
    const FramerStats& s = host.stats();
    EXPECT_EQ(b.dev().rx_dropped, s.bad_checksum + s.malformed + s.overlong);
    EXPECT_EQ(b.dev().rx_dropped, 7u);
  }
}

TEST(Firmware, ArgumentsParseAsHydroCastParsesThem) {
  Bench b;
  b.cfg.heater_sp_min_cdeg = -2147483647;  // every parsed value in range: only the grammar decides
  b.cfg.heater_sp_max_cdeg = 2147483647;
  b.start();
  b.take();
  std::mt19937 rng(99);
  const std::string alphabet = "0123456789.-";
  const auto random_text = [&] {
    std::string s(static_cast<std::size_t>(std::uniform_int_distribution<int>(0, 13)(rng)), '0');
    for (char& c : s) c = alphabet[std::uniform_int_distribution<std::size_t>(0, alphabet.size() - 1)(rng)];
    return s;
  };
  int accepted = 0;
  for (int i = 0; i < 6000; ++i) {
    const std::string text = random_text();
    const std::string verbs[] = {"HEATSP", "RV25", "RATE"};
    const std::string& verb = verbs[i % 3];
    const std::string l = i % 4 == 3 ? line("C," + text + ",HB") : line("C,1," + verb + "," + text);
    const DecodeResult r = decode_line(l);
    b.send(l);
    const AckFrame a = the_ack(b.take());
    if (r) {
      EXPECT_TRUE(a.code == AckCode::ok || a.code == AckCode::range) << l;
      EXPECT_EQ(a.id, id_of(r.value()));
      if (const auto* sp = std::get_if<SetHeaterSetpoint>(&r.value())) {
        EXPECT_EQ(b.dev().out.heater_sp_cdeg, sp->cdeg);
      }
      accepted += a.code == AckCode::ok;
    } else {
      EXPECT_EQ(a.code, AckCode::bad_frame) << l;
      EXPECT_EQ(a.id, r.error().command_id) << l;
    }
  }
  EXPECT_GT(accepted, 100);
}

// ---- data frames and sequence numbers ------------------------------------------

TEST(Firmware, StreamsDataFramesHydroCastDecodes) {
  Bench b;
  b.inputs = {66004, -25, 4102, 4000, kMissing};  // a negative offset and a missing value
  b.start();
  b.send(StartStreaming{1});
  b.take();
  const uint64_t t0 = b.clock_us();
  b.run_ms(50);
  const auto data = all_of_type<DataFrame>(b.take());
  ASSERT_EQ(data.size(), 50u);
  SequenceTracker seq;
  for (std::size_t i = 0; i < data.size(); ++i) {
    EXPECT_EQ(data[i].epoch, 4u);
    EXPECT_EQ(data[i].seq, i);
    EXPECT_EQ(data[i].t_us, t0 + (i + 1) * 1000u) << "sampled at the poll";
    EXPECT_EQ(data[i].value, (ChannelCounts{66004, -25, 4102, 4000, kMissing}));
    EXPECT_EQ(seq.observe(data[i].epoch, data[i].seq).missing, 0u);
  }
  const Sample s = to_sample(data[0]);
  EXPECT_NEAR(s.measured.pn, 6.6004e6, 1e-3);
  EXPECT_NEAR(s.measured.pr, -2500.0, 1e-6);
  EXPECT_TRUE(std::isnan(s.measured.x));
  EXPECT_EQ(seq.stats().gaps, 0u);
}

TEST(Firmware, EveryRateGivesItsFrames) {
  for (const uint32_t rate : {100u, 500u, 1000u, 2000u, 5000u, 10000u}) {
    Bench b;
    b.start();
    b.send(SetRate{1, rate});
    b.send(StartStreaming{2});
    b.take();
    b.run_us(1000000, 50);
    const auto data = all_of_type<DataFrame>(b.take());
    ASSERT_EQ(data.size(), rate) << rate << " Hz";
    for (std::size_t i = 1; i < data.size(); ++i) ASSERT_EQ(data[i].t_us - data[i - 1].t_us, 1000000u / rate);
    EXPECT_EQ(data.back().seq, rate - 1);
  }
}

TEST(Firmware, SequenceWrapsAndHydroCastCountsNoGap) {
  Bench b;
  b.start();
  b.dev().seq = 4294967293u;  // three frames before the wrap
  b.send(StartStreaming{1});
  b.take();
  b.run_ms(6);
  const auto data = all_of_type<DataFrame>(b.take());
  std::vector<uint32_t> seqs;
  SequenceTracker tracker;
  for (const DataFrame& d : data) {
    seqs.push_back(d.seq);
    tracker.observe(d.epoch, d.seq);
  }
  EXPECT_EQ(seqs, (std::vector<uint32_t>{4294967293u, 4294967294u, 4294967295u, 0u, 1u, 2u}));
  EXPECT_EQ(tracker.stats().gaps, 0u);
  EXPECT_EQ(tracker.stats().missing, 0u);
  EXPECT_EQ(tracker.stats().wraps, 1u);
  EXPECT_EQ(tracker.stats().epoch_changes, 0u);
}

TEST(Firmware, DeviceTimeRunsPastTwoToThe32Microseconds) {
  Bench b(true, 4294966000ull);  // the board's microsecond counter wraps after 1.296 ms
  b.start();
  b.dev().now = {4294, 966000};  // the device time too, 1.296 ms before 2^32 us
  b.send(StartStreaming{1});
  b.take();
  b.run_ms(4);
  const auto data = all_of_type<DataFrame>(b.take());
  ASSERT_EQ(data.size(), 4u);
  for (std::size_t i = 0; i < data.size(); ++i) EXPECT_EQ(data[i].t_us, 4294966000ull + (i + 1) * 1000u);
  EXPECT_GT(data.back().t_us, 4294967296ull);
}

TEST(Firmware, SamplesNotSentAreReportedAsOverrunAndTheirSeqSkipped) {
  Bench b;
  b.start();
  b.send(StartStreaming{1});
  b.run_ms(100);
  b.tx_room = 40;  // the transmit buffer is full: no room for a frame
  b.run_ms(12);
  b.tx_room = std::numeric_limits<std::size_t>::max();
  b.run_ms(100);
  b.run_us(50000, 5000);  // a slow main loop: four of five samples are never taken
  b.run_ms(1000);
  SequenceTracker tracker;
  uint64_t reported = 0;
  for (const Frame& f : b.take()) {
    if (const auto* d = std::get_if<DataFrame>(&f)) tracker.observe(d->epoch, d->seq);
    if (const auto* e = std::get_if<EventFrame>(&f); e && e->kind == EventKind::overrun) {
      unsigned n = 0;
      ASSERT_EQ(std::sscanf(e->detail.c_str(), "%u samples dropped", &n), 1) << e->detail;
      reported += n;
    }
  }
  EXPECT_EQ(reported, 12u + 10u * 4u);
  EXPECT_EQ(tracker.stats().missing, reported) << "HydroCast finds as many lost as the device reports";
}

TEST(Firmware, ANewEpochRestartsSeqAndTime) {
  Bench b;
  b.start(7);
  b.send(StartStreaming{1});
  b.run_ms(20);
  b.start(8, "watchdog reboot");
  b.run_ms(5);
  b.send(StartStreaming{2});
  b.run_ms(3);
  SequenceTracker tracker;
  std::vector<SeqObservation> seen;
  std::vector<EventFrame> events;
  for (const Frame& f : b.take()) {
    if (const auto* d = std::get_if<DataFrame>(&f)) seen.push_back(tracker.observe(d->epoch, d->seq));
    if (const auto* e = std::get_if<EventFrame>(&f)) events.push_back(*e);
  }
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1], (EventFrame{8, 0, EventKind::reset, "watchdog reboot"}));
  ASSERT_EQ(seen.size(), 23u);
  EXPECT_EQ(seen[20].status, SeqStatus::new_epoch);
  EXPECT_EQ(seen[20].missing, 0u);
  EXPECT_EQ(tracker.stats().missing, 0u);
}

// ---- watchdog and safe state -----------------------------------------------------

/// Sets every actuator away from its safe position, streaming on.
void drive_everything(Bench& b) {
  uint32_t id = 100;
  for (const Frame& f :
       {Frame{SetDirectionalValve{id++, 7, ValvePosition::extend}},
        Frame{SetDirectionalValve{id++, 17, ValvePosition::retract}}, Frame{SetRelief25{id++, 1500}},
        Frame{SetRelief23{id++, 15000}}, Frame{SetShutoff26{id++, true}}, Frame{SetHeater{id++, true}},
        Frame{SetThrottle9{id++, 6000}}, Frame{SetValve8{id++, 2000}}, Frame{SetHeaterSetpoint{id++, 4100}},
        Frame{StartStreaming{id++}}})
    b.send(f);
}

TEST(Firmware, WatchdogDrivesTheSafeStateAfterOneSecondOfSilence) {
  Bench b;
  b.start();
  b.run_ms(300);  // away from the status once a second
  drive_everything(b);
  b.take();
  b.run_ms(999);
  EXPECT_EQ(all_of_type<EventFrame>(b.take()).size(), 0u);
  EXPECT_FALSE(b.outputs.safe);
  b.run_ms(1);  // 1000 ms after the last command
  const std::vector<Frame> out = b.take();
  const auto events = all_of_type<EventFrame>(out);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, EventKind::safe);
  EXPECT_EQ(events[0].detail, "watchdog");
  const auto status = all_of_type<StatusFrame>(out);
  ASSERT_EQ(status.size(), 1u);
  EXPECT_TRUE(status[0].safe);
  EXPECT_EQ(status[0].watchdog, WatchdogState::tripped);
  EXPECT_EQ(status[0].valve7, ValvePosition::centre);
  EXPECT_EQ(status[0].relief25_kpa, 0);
  EXPECT_TRUE(status[0].streaming) << "keeps streaming";
  expect_safe_outputs(b.outputs);
  // what the safe state does not name stays
  EXPECT_EQ(b.outputs.th9_ml_min, 6000);
  EXPECT_EQ(b.outputs.sc8_ml_min, 2000);
  EXPECT_EQ(b.outputs.heater_sp_cdeg, 4100);
  b.run_ms(10);
  EXPECT_EQ(all_of_type<DataFrame>(b.take()).size(), 10u);

  // expired it stays until CLEAR, whatever comes
  b.send(Heartbeat{70});
  b.send(SetDirectionalValve{71, 7, ValvePosition::extend});
  b.run_ms(1000);
  const std::vector<Frame> later = b.take();
  EXPECT_EQ(all_of_type<AckFrame>(later).at(1).code, AckCode::refused);
  EXPECT_EQ(all_of_type<StatusFrame>(later).at(0).watchdog, WatchdogState::tripped);
  EXPECT_EQ(all_of_type<EventFrame>(later).size(), 0u) << "one SAFE event per entry";
  b.send(ClearSafeState{72});
  const StatusFrame cleared = all_of_type<StatusFrame>(b.take()).at(0);
  EXPECT_EQ(cleared.watchdog, WatchdogState::ok);
  EXPECT_FALSE(cleared.safe);
}

TEST(Firmware, HeartbeatsKeepTheWatchdogFedAndStopDoesNotDisarmIt) {
  Bench b;
  b.start();
  b.take();
  drive_everything(b);
  for (uint32_t i = 0; i < 40; ++i) {
    b.run_ms(250);
    b.send(Heartbeat{i});
  }
  const std::vector<Frame> fed = b.take();
  EXPECT_EQ(all_of_type<EventFrame>(fed).size(), 0u);
  EXPECT_EQ(all_of_type<StatusFrame>(fed).back().watchdog, WatchdogState::ok);
  b.send(StopStreaming{50});
  b.run_ms(1000);
  const auto events = all_of_type<EventFrame>(b.take());
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, EventKind::safe);
  expect_safe_outputs(b.outputs);
}

TEST(Firmware, ACommandAfterTheSilenceComesTooLate) {
  Bench b;
  b.start();
  drive_everything(b);
  b.take();
  b.stall_us(1200000);  // the main loop did not poll for 1.2 s
  b.send(SetDirectionalValve{60, 7, ValvePosition::extend});
  const std::vector<Frame> out = b.take();
  ASSERT_GE(out.size(), 2u);
  EXPECT_EQ(std::get<EventFrame>(out[0]).kind, EventKind::safe);
  EXPECT_EQ(the_ack(out), (AckFrame{60, AckCode::refused, "safe state"}));
  expect_safe_outputs(b.outputs);
}

TEST(Firmware, WatchdogAcrossTheMillisecondCounterWrap) {
  Bench b(false, (4294967296ull - 400u) * 1000u);  // millis() wraps 400 ms from now; no micros()
  b.start();
  b.send(Heartbeat{1});
  b.run_ms(999);
  EXPECT_FALSE(b.outputs.safe);
  b.run_ms(1);
  EXPECT_TRUE(b.outputs.safe);
  EXPECT_EQ(all_of_type<EventFrame>(b.take()).size(), 2u);  // RESET, SAFE
}

TEST(Firmware, SafeStateRefusesTheActuatorsUntilClear) {
  Bench b;
  b.start();
  b.take();
  drive_everything(b);
  b.send(EmergencyStop{14});
  std::vector<Frame> out = b.take();
  ASSERT_EQ(all_of_type<EventFrame>(out).size(), 1u);
  EXPECT_EQ(all_of_type<EventFrame>(out)[0].detail, "estop");
  EXPECT_TRUE(all_of_type<StatusFrame>(out).back().safe);
  expect_safe_outputs(b.outputs);
  const hcfw_outputs safe = b.outputs;

  // the doc's REFUSED example, to the byte
  b.send(SetDirectionalValve{43, 7, ValvePosition::extend});
  EXPECT_EQ(b.take_lines(), std::vector<std::string>{"$A,43,REFUSED,safe state*D2E6"});
  uint32_t id = 200;
  for (const Frame& f :
       {Frame{SetDirectionalValve{id++, 17, ValvePosition::extend}}, Frame{SetRelief25{id++, 100}},
        Frame{SetRelief23{id++, 100}}, Frame{SetShutoff26{id++, true}}, Frame{SetThrottle9{id++, 1}},
        Frame{SetValve8{id++, 1}}, Frame{SetHeater{id++, true}}, Frame{SetHeaterSetpoint{id++, 3000}}}) {
    b.send(f);
    EXPECT_EQ(the_ack(b.take()).code, AckCode::refused) << encode(f);
  }
  for (const Frame& f : {Frame{StopStreaming{id++}}, Frame{SetRate{id++, 500}}, Frame{Identify{id++}},
                         Frame{Heartbeat{id++}}, Frame{StartStreaming{id++}}, Frame{EmergencyStop{id++}}}) {
    b.send(f);
    out = b.take();
    EXPECT_EQ(the_ack(out).code, AckCode::ok) << encode(f);
    EXPECT_EQ(all_of_type<EventFrame>(out).size(), 0u) << "already safe";
  }
  EXPECT_EQ(b.outputs.v17, safe.v17);
  EXPECT_EQ(b.outputs.heater_sp_cdeg, safe.heater_sp_cdeg);

  b.send(ClearSafeState{15});
  out = b.take();
  EXPECT_EQ(the_ack(out).code, AckCode::ok);
  ASSERT_EQ(all_of_type<EventFrame>(out).size(), 1u);
  EXPECT_EQ(all_of_type<EventFrame>(out)[0].kind, EventKind::cleared);
  EXPECT_EQ(all_of_type<EventFrame>(out)[0].detail, "");
  const StatusFrame cleared = all_of_type<StatusFrame>(out).at(0);
  EXPECT_FALSE(cleared.safe);
  EXPECT_EQ(cleared.watchdog, WatchdogState::ok);
  // CLEAR leaves every actuator where the safe state put it
  EXPECT_FALSE(b.outputs.safe);
  EXPECT_EQ(b.outputs.v7, safe.v7);
  EXPECT_EQ(b.outputs.v17, safe.v17);
  EXPECT_EQ(b.outputs.rv25_kpa, safe.rv25_kpa);
  EXPECT_EQ(b.outputs.rv23_kpa, safe.rv23_kpa);
  EXPECT_EQ(b.outputs.th9_ml_min, safe.th9_ml_min);
  EXPECT_EQ(b.outputs.sc8_ml_min, safe.sc8_ml_min);
  EXPECT_EQ(b.outputs.heater_on, safe.heater_on);
  EXPECT_EQ(b.outputs.heater_sp_cdeg, safe.heater_sp_cdeg);
  EXPECT_EQ(b.outputs.sv26_closed, safe.sv26_closed);
  b.send(SetDirectionalValve{16, 7, ValvePosition::retract});
  EXPECT_EQ(the_ack(b.take()).code, AckCode::ok);
  EXPECT_EQ(position(b.outputs.v7), ValvePosition::retract);
}

TEST(Firmware, ABoardWithOnlyMilliseconds) {
  Bench b(false);
  b.start();
  b.send(SetRate{1, 500});
  b.send(StartStreaming{2});
  b.take();
  b.run_us(99000, 250);
  const auto data = all_of_type<DataFrame>(b.take());
  ASSERT_EQ(data.size(), 50u);
  for (std::size_t i = 1; i < data.size(); ++i) EXPECT_EQ(data[i].t_us - data[i - 1].t_us, 2000u);
}

// ---- analogue scaling ------------------------------------------------------------

TEST(Firmware, ScalingMapsTheAdcOntoTheChannel) {
  // a 0.5-4.5 V transmitter over 0..25 MPa on a 10-bit ADC of 5 V
  const hcfw_scaling pn = {102, 921, 0, 250000, 51, 972};
  for (int raw = 0; raw <= 1023; ++raw) {
    const int32_t counts = hcfw_scale(&pn, static_cast<uint16_t>(raw));
    if (raw < 51 || raw > 972) {
      EXPECT_EQ(counts, kMissing) << raw;
      continue;
    }
    const double mpa = (raw - 102) * 25.0 / 819.0;
    EXPECT_NEAR(counts_to_engineering(Channel::pn, counts), mpa, 0.5e-4 + 1e-9) << raw;
  }
  // a falling characteristic with a negative end, for temperature
  const hcfw_scaling t = {0, 1000, 15000, -2000, 0, 1023};
  EXPECT_EQ(hcfw_scale(&t, 0), 15000);
  EXPECT_EQ(hcfw_scale(&t, 1000), -2000);
  EXPECT_EQ(hcfw_scale(&t, 500), 6500);
  EXPECT_EQ(hcfw_scale(&t, 1023), -2391);
  EXPECT_NEAR(counts_to_engineering(Channel::temp, hcfw_scale(&t, 333)), 150.0 - 170.0 * 0.333, 0.005 + 1e-9);
}

}  // namespace
}  // namespace hydrocast::daq
