// SPDX-License-Identifier: GPL-3.0-or-later
// Modbus RTU against independent peers: mbpoll (a Modbus master from
// Debian) reads and writes hydrocast-rig's registers and gets the values of
// docs/modbus.md; HydroCast's Qt SerialBus client reads a libmodbus slave
// that is not HydroCast's own; hydrocast-cli acquire --wire modbus stores
// every sample the rig's log shows as served. Counts of record: the rig's
// --log. Encodings are checked against libmodbus' own helpers.
#include <arpa/inet.h>
#include <modbus/modbus.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QProcess>
#include <QThread>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include "../support/core_app.hpp"
#include "../support/source_dir.hpp"
#include "daq/modbus_rtu.hpp"
#include "io/link.hpp"
#include "io/modbus_map.hpp"
#include "io/modbus_rtu_source.hpp"
#include "io/serial_line_source.hpp"
#include "io/text_stream_source.hpp"
#include "link_harness.hpp"
#include "modbus_peers.hpp"

using namespace hctest;
using namespace hydrocast;

namespace {

io::RegisterField field(io::RegisterType type, io::WordOrder order = io::WordOrder::big) {
  io::RegisterField f;
  f.type = type;
  f.order = order;
  return f;
}

QCoreApplication& app() { return hydrocast::test::core_app(); }

using hctest::source_dir;

int32_t s32(uint32_t hi, uint32_t lo) { return static_cast<int32_t>((hi << 16) | lo); }

double num(const std::string& s) { return std::stod(s); }

/// The channels of tests/io/data/mixed-types.json as modbus_test_slave serves them, in SI.
void expect_mixed_type_values(const Sample& s) {
  EXPECT_NEAR(s.measured.pn, 123456 * 0.001 * 1e5, 1e-6);         // int32 high word first, bar
  EXPECT_NEAR(s.measured.pr, -98765 * 0.1 * 1e3, 1e-6);           // int32 low word first, kPa
  EXPECT_NEAR(s.measured.qs, 54321 * 0.0002 / 60000.0, 1e-15);    // uint16, L/min
  EXPECT_NEAR(s.measured.temp, -1234 * 0.01 + 50, 1e-12);         // int16 with offset, degC
  EXPECT_EQ(s.measured.x, static_cast<double>(123.456f) * 1e-3);  // float32, mm
}

/// Collects what a source delivers.
struct Collector {
  std::vector<Sample> samples;
  std::vector<QString> errors;
  std::vector<io::LinkState> states;
  io::LinkStats stats;
  explicit Collector(io::Source& s) {
    QObject::connect(&s, &io::Source::samplesReady, [this](const io::SampleBatch& b) {
      samples.insert(samples.end(), b.samples.begin(), b.samples.end());
    });
    QObject::connect(&s, &io::Source::errorOccurred, [this](const QString& m) { errors.push_back(m); });
    QObject::connect(&s, &io::Source::stateChanged,
                     [this](io::LinkState st, const QString&) { states.push_back(st); });
    QObject::connect(&s, &io::Source::statsUpdated, [this](const io::LinkStats& x) { stats = x; });
  }
  bool failed() const { return !states.empty() && states.back() == io::LinkState::failed; }
};

/// Runs `src` until 50 samples (or failure) and checks them against the mixed-types slave: epoch 3,
/// one request per poll (the counter steps by 1), every value as served. The samples stay in `c`.
template <class S>
void read_mixed_types_exactly(S& src, Collector& c) {
  src.start();
  wait_for([&] { return c.samples.size() >= 50 || c.failed(); }, 10000);
  src.stop();
  QCoreApplication::processEvents();
  ASSERT_GE(c.samples.size(), 50u) << (c.errors.empty() ? "" : c.errors[0].toStdString());
  for (std::size_t i = 0; i < c.samples.size(); ++i) {
    const Sample& s = c.samples[i];
    EXPECT_EQ(s.epoch, 3u);
    if (i > 0) {
      EXPECT_EQ(s.seq, c.samples[i - 1].seq + 1) << "one request per poll: the counter steps by 1";
    }
    expect_mixed_type_values(s);
  }
  EXPECT_TRUE(c.errors.empty());
}

}  // namespace

// ---- the codec and the map against published values and libmodbus ----------

TEST(ModbusCodec, CrcMatchesThePublishedCheckValueAndAKnownFrame) {
  EXPECT_EQ(daq::modbus::crc16("123456789", 9), daq::modbus::kCrcCheck);
  // read holding registers 0..1 of slave 1: 01 03 00 00 00 02, CRC C4 0B on the wire
  const char req[] = {0x01, 0x03, 0x00, 0x00, 0x00, 0x02};
  const uint16_t c = daq::modbus::crc16(req, sizeof req);
  EXPECT_EQ(c & 0xFF, 0xC4);
  EXPECT_EQ(c >> 8, 0x0B);
  EXPECT_NEAR(daq::modbus::t35_s(9600, 11), 3.5 * 11 / 9600.0, 1e-12);
  EXPECT_DOUBLE_EQ(daq::modbus::t35_s(115200), 1.75e-3);
}

TEST(ModbusCodec, ServerAnswersReadsWritesAndExceptions) {
  struct Bank : daq::modbus::RegisterBank {
    uint16_t h[4] = {10, 20, 30, 40};
    std::optional<daq::modbus::Exception> read_input(uint16_t a, uint16_t n, uint16_t* o) override {
      if (a + n > 4) return daq::modbus::Exception::illegal_data_address;
      for (uint16_t i = 0; i < n; ++i) o[i] = static_cast<uint16_t>(0x100 + a + i);
      return std::nullopt;
    }
    std::optional<daq::modbus::Exception> read_holding(uint16_t a, uint16_t n, uint16_t* o) override {
      if (a + n > 4) return daq::modbus::Exception::illegal_data_address;
      for (uint16_t i = 0; i < n; ++i) o[i] = h[a + i];
      return std::nullopt;
    }
    std::optional<daq::modbus::Exception> write_holding(uint16_t a, const uint16_t* v, uint16_t n) override {
      if (a + n > 4) return daq::modbus::Exception::illegal_data_address;
      for (uint16_t i = 0; i < n; ++i) h[a + i] = v[i];
      return std::nullopt;
    }
  } bank;
  const auto frame = [](std::string body) {
    daq::modbus::append_crc(body);
    return body;
  };
  using std::string;
  // FC 04, 2 registers at 1
  string r = daq::modbus::serve(5, frame(string("\x05\x04\x00\x01\x00\x02", 6)), bank);
  EXPECT_EQ(r, frame(string("\x05\x04\x04\x01\x01\x01\x02", 7)));
  // FC 06 echoes; FC 16 answers address and count
  r = daq::modbus::serve(5, frame(string("\x05\x06\x00\x02\x12\x34", 6)), bank);
  EXPECT_EQ(r, frame(string("\x05\x06\x00\x02\x12\x34", 6)));
  EXPECT_EQ(bank.h[2], 0x1234);
  r = daq::modbus::serve(5, frame(string("\x05\x10\x00\x00\x00\x02\x04\x00\x07\x00\x08", 11)), bank);
  EXPECT_EQ(r, frame(string("\x05\x10\x00\x00\x00\x02", 6)));
  EXPECT_EQ(bank.h[0], 7);
  EXPECT_EQ(bank.h[1], 8);
  // exceptions: address, function, count
  r = daq::modbus::serve(5, frame(string("\x05\x03\x00\x03\x00\x02", 6)), bank);
  EXPECT_EQ(r, frame(string("\x05\x83\x02", 3)));
  r = daq::modbus::serve(5, frame(string("\x05\x01\x00\x00\x00\x01", 6)), bank);
  EXPECT_EQ(r, frame(string("\x05\x81\x01", 3)));
  r = daq::modbus::serve(5, frame(string("\x05\x04\x00\x00\x00\x00", 6)), bank);
  EXPECT_EQ(r, frame(string("\x05\x84\x03", 3)));
  // another unit, a bad CRC, a broadcast write: no answer; the broadcast acts
  daq::modbus::Served w;
  EXPECT_TRUE(daq::modbus::serve(5, frame(string("\x06\x04\x00\x00\x00\x01", 6)), bank, &w).empty());
  EXPECT_EQ(w.kind, daq::modbus::Served::Kind::other_unit);
  string bad = frame(string("\x05\x04\x00\x00\x00\x01", 6));
  bad[3] ^= 1;
  EXPECT_TRUE(daq::modbus::serve(5, bad, bank, &w).empty());
  EXPECT_EQ(w.kind, daq::modbus::Served::Kind::bad_crc);
  EXPECT_TRUE(daq::modbus::serve(5, frame(string("\x00\x06\x00\x03\x00\x09", 6)), bank, &w).empty());
  EXPECT_EQ(bank.h[3], 9);
}

TEST(ModbusMap, DecodesEveryTypeAndWordOrderLikeLibmodbus) {
  using io::RegisterField;
  using io::RegisterType;
  using io::WordOrder;
  uint16_t r[2];
  // float32: against the IEEE bits (libmodbus 3.1.6's modbus_get_float_abcd()
  // and friends swap the bytes inside each register on little-endian hosts,
  // see modbus_test_slave.c); libmodbus' modbus_get_float() reads low word first
  for (float f : {123.456f, -0.0078125f, 6.02e23f}) {
    uint32_t bits = 0;
    std::memcpy(&bits, &f, sizeof bits);
    const uint16_t hi = static_cast<uint16_t>(bits >> 16), lo = static_cast<uint16_t>(bits & 0xFFFF);
    r[0] = hi;
    r[1] = lo;
    EXPECT_EQ(io::encode_raw(RegisterType::float32, WordOrder::big, f), (std::vector<uint16_t>{hi, lo}));
    EXPECT_EQ(static_cast<float>(field(RegisterType::float32, WordOrder::big).raw(r)), f);
    r[0] = lo;
    r[1] = hi;
    EXPECT_EQ(io::encode_raw(RegisterType::float32, WordOrder::little, f), (std::vector<uint16_t>{lo, hi}));
    EXPECT_EQ(static_cast<float>(field(RegisterType::float32, WordOrder::little).raw(r)), f);
    EXPECT_EQ(modbus_get_float(r), f);
  }
  for (int32_t v : {0, 1, -1, 123456789, -123456789, INT32_MIN, INT32_MAX}) {
    uint16_t t[2];
    MODBUS_SET_INT32_TO_INT16(t, 0, v);  // libmodbus: high word first
    RegisterField f = field(RegisterType::int32);
    EXPECT_EQ(f.raw(t), static_cast<double>(v));
    EXPECT_EQ(io::encode_raw(RegisterType::int32, WordOrder::big, v), (std::vector<uint16_t>{t[0], t[1]}));
    const uint16_t sw[2] = {t[1], t[0]};
    f.order = WordOrder::little;
    EXPECT_EQ(f.raw(sw), static_cast<double>(v));
    f.type = RegisterType::uint32;
    EXPECT_EQ(f.raw(sw), static_cast<double>(static_cast<uint32_t>(v)));
  }
  RegisterField s16 = field(RegisterType::int16);
  const uint16_t m = 0xFB2E;  // -1234
  EXPECT_EQ(s16.raw(&m), -1234.0);
  s16.type = RegisterType::uint16;
  EXPECT_EQ(s16.raw(&m), 64302.0);
  s16.type = RegisterType::int16;
  s16.scale = 0.01;
  s16.offset = 50;
  EXPECT_NEAR(s16.engineering(&m), 37.66, 1e-12);
  s16.missing = -1234;
  EXPECT_TRUE(std::isnan(s16.engineering(&m)));
}

TEST(ModbusMap, ShippedTemplatesParseAndMatchTheirFiles) {
  for (const char* name : {"hydrocast-rig", "generic-daq", "ethernet-io"}) {
    std::ifstream f(source_dir() + "/resources/modbus/" + name + ".json");
    ASSERT_TRUE(f) << name;
    const std::string text((std::istreambuf_iterator<char>(f)), {});
    EXPECT_EQ(io::ModbusMap::shipped(name), text) << "the embedded copy is the file";
    const io::ModbusMap m = io::ModbusMap::parse(text, name);
    for (const auto& c : m.channels) EXPECT_TRUE(c.has_value()) << name;
  }
  const io::ModbusMap rig = io::ModbusMap::load("hydrocast-rig");
  ASSERT_EQ(rig.plan().size(), 1u);  // one read per poll
  EXPECT_EQ(rig.plan()[0].address, 0);
  EXPECT_EQ(rig.plan()[0].count, 17);  // through the identity register 16
  EXPECT_EQ(rig.commands.at("heater"), 6);
  const io::ModbusMap gen = io::ModbusMap::load("generic-daq");
  ASSERT_EQ(gen.plan().size(), 1u);
  EXPECT_EQ(gen.plan()[0].table, io::RegisterTable::holding);
  EXPECT_EQ(gen.plan()[0].count, 10);
  EXPECT_DOUBLE_EQ(io::to_si(Channel::pn, "bar", 2.5), 2.5e5);
  EXPECT_DOUBLE_EQ(io::to_si(Channel::qs, "L/min", 6.0), 1e-4);
  EXPECT_DOUBLE_EQ(io::to_si(Channel::temp, "K", 300.0), 300.0 - 273.15);
}

TEST(ModbusMap, BadTemplatesNameTheField) {
  const auto err = [](const std::string& text) {
    try {
      io::ModbusMap::parse(text, "t.json");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string head = R"({"format":"hydrocast-modbus-map","version":1,)";
  EXPECT_EQ(err(head + R"("channels":{"pn":{"address":1,"type":"int64","unit":"MPa"}}})"),
            "t.json: channels.pn.type: must be one of int16, uint16, int32, uint32, float32, not 'int64'");
  EXPECT_EQ(err(head + R"("channels":{"pn":{"address":1,"type":"int16","unit":"furlong"}}})"),
            "t.json: channels.pn.unit: 'furlong' is not one of Pa, kPa, MPa, bar, mbar, psi");
  EXPECT_EQ(err(head + R"("channels":{"pn":{"type":"int16","unit":"MPa"}}})"),
            "t.json: channels.pn.address: missing");
  EXPECT_EQ(err(head + R"("channels":{"q":{"address":1,"type":"int16","unit":"MPa"}}})"),
            "t.json: channels.q: unknown channel (pn, pr, qs, temp, x)");
  EXPECT_EQ(err(head + R"("word_order":"middle","channels":{}})"),
            "t.json: word_order: must be big (high word first) or little (low word first), not 'middle'");
  EXPECT_EQ(err(R"({"format":"x"})"), "t.json: format: must be \"hydrocast-modbus-map\"");
}

// ---- mbpoll, an independent master, against hydrocast-rig -----------------

TEST(ModbusRig, MbpollReadsTheDocumentedValues) {
  PtyPair pty("mbpoll");
  const std::string log = tmp_path("mbpoll-rig.log");
  // the rig stands still: no command, valves centred, oil at 24 degC
  auto rig = modbus_rig(pty.a, true, log, {"--rate", "100", "--epoch", "7"});
  QThread::msleep(300);
  const MbpollResult r = mbpoll(pty.b, {"-t", "3:hex", "-r", "0", "-c", "18"});
  ASSERT_EQ(r.exit_code, 0) << r.out;
  ASSERT_EQ(r.values.size(), 18u) << r.out;
  // mbpoll's own 32-bit decoding: -B (high word first) gives the epoch, the default (low word first) does not
  const MbpollResult be = mbpoll(pty.b, {"-t", "3:int", "-B", "-r", "0", "-c", "1"});
  const MbpollResult le = mbpoll(pty.b, {"-t", "3:int", "-r", "0", "-c", "1"});
  QThread::msleep(250);  // the log is flushed every 100 ms
  rig->stop();
  EXPECT_EQ(be.values.at(0), 7u) << be.out;
  EXPECT_EQ(le.values.at(0), 7u << 16) << le.out;

  const auto& v = r.values;
  const auto lg = read_modbus_log(log);
  std::vector<ModbusLogLine> polls;
  for (const auto& l : lg)
    if (l.kind == "poll") polls.push_back(l);
  ASSERT_EQ(polls.size(), 1u);  // one line per answered read of the sample counter (not the 1-register reads)
  const ModbusLogLine& p = polls[0];
  ASSERT_EQ(p.values.size(), 5u);
  EXPECT_EQ(s32(v.at(0), v.at(1)), 7);
  EXPECT_EQ(p.epoch, 7u);
  EXPECT_EQ(static_cast<uint32_t>(s32(v.at(2), v.at(3))), p.seq);
  EXPECT_EQ(static_cast<uint32_t>(s32(v.at(4), v.at(5))),
            static_cast<uint32_t>(std::floor(p.t * 1000 + 1e-6)));
  // the documented scaling of the raw registers gives the values the rig served
  EXPECT_NEAR(s32(v.at(6), v.at(7)) * 1e-4, num(p.values[0]), 1e-9);
  EXPECT_NEAR(s32(v.at(8), v.at(9)) * 1e-4, num(p.values[1]), 1e-9);
  EXPECT_NEAR(static_cast<int16_t>(v.at(10)) * 1e-3, num(p.values[2]), 1e-9);
  EXPECT_NEAR(static_cast<int16_t>(v.at(11)) * 1e-2, num(p.values[3]), 1e-9);
  EXPECT_NEAR(s32(v.at(12), v.at(13)) * 1e-3, num(p.values[4]), 1e-9);
  // ... and they are those of a rig at rest at 24 degC, piston retracted
  EXPECT_NEAR(static_cast<int16_t>(v.at(11)) * 1e-2, 24.0, 0.5);
  EXPECT_NEAR(s32(v.at(12), v.at(13)) * 1e-3, 0.0, 0.5);
  EXPECT_NEAR(static_cast<int16_t>(v.at(10)) * 1e-3, 0.0, 0.1);
  EXPECT_EQ(v.at(14), 0u);    // status: not safe, watchdog not armed, heater off
  EXPECT_EQ(v.at(15), 100u);  // rate
  EXPECT_EQ(v.at(16), 0x4843u);
  EXPECT_EQ(v.at(17), 1u);
  // the sample counter runs at the rate: the three polls' samples are all logged as taken
  std::set<uint32_t> taken;
  for (const auto& l : lg)
    if (l.kind == "sample") taken.insert(l.seq);
  for (const auto& q : polls) EXPECT_TRUE(taken.count(q.seq)) << q.seq;
}

TEST(ModbusRig, MbpollWritesReachTheRigAndTheWatchdogActs) {
  PtyPair pty("mbwrite");
  const std::string log = tmp_path("mbwrite-rig.log");
  auto rig = modbus_rig(pty.a, true, log, {"--rate", "100"});
  // heater on (holding register 6), read back through both tables
  MbpollResult w = mbpoll(pty.b, {"-t", "4", "-r", "6", "--", "1"});
  ASSERT_EQ(w.exit_code, 0) << w.out;
  MbpollResult h = mbpoll(pty.b, {"-t", "4", "-r", "0", "-c", "10"});
  MbpollResult st = mbpoll(pty.b, {"-t", "3", "-r", "14", "-c", "1"});
  EXPECT_EQ(h.values.at(6), 1u) << h.out;
  EXPECT_EQ(st.values.at(14) & 0x0Bu, 0x0Au) << st.out;  // heater on, watchdog armed, not safe
  // the rest of the command registers as written
  w = mbpoll(pty.b, {"-t", "4", "-r", "3", "--", "2500", "1200", "3000"});  // RV25 2.5 MPa, TH9, SC8 (FC 16)
  ASSERT_EQ(w.exit_code, 0) << w.out;
  h = mbpoll(pty.b, {"-t", "4", "-r", "0", "-c", "10"});
  EXPECT_EQ(h.values.at(3), 2500u);
  EXPECT_EQ(h.values.at(4), 1200u);
  EXPECT_EQ(h.values.at(5), 3000u);
  // bad values and addresses get exception responses
  MbpollResult x = mbpoll(pty.b, {"-t", "4", "-r", "1", "--", "5"});
  EXPECT_NE(x.out.find("Illegal data value"), std::string::npos) << x.out;
  x = mbpoll(pty.b, {"-t", "3", "-r", "100", "-c", "2"});
  EXPECT_NE(x.out.find("Illegal data address"), std::string::npos) << x.out;
  // no heartbeat for more than 1 s: the rig is safe, heater off, actuator writes refused
  QThread::msleep(1400);
  st = mbpoll(pty.b, {"-t", "3", "-r", "14", "-c", "1"});
  EXPECT_EQ(st.values.at(14) & 0x0Fu, 0x05u) << st.out;  // safe, watchdog tripped, heater off
  h = mbpoll(pty.b, {"-t", "4", "-r", "0", "-c", "10"});
  EXPECT_EQ(h.values.at(6), 0u);
  EXPECT_EQ(h.values.at(1), 0u);
  x = mbpoll(pty.b, {"-t", "4", "-r", "1", "--", "1"});
  EXPECT_NE(x.out.find("failure"), std::string::npos) << x.out;  // exception 04
  // clear (command 1), then valve 7 extends; a heartbeat every 300 ms keeps the rig out of its safe state
  ASSERT_EQ(mbpoll(pty.b, {"-t", "4", "-r", "8", "--", "1"}).exit_code, 0);
  ASSERT_EQ(mbpoll(pty.b, {"-t", "4", "-r", "1", "--", "1"}).exit_code, 0);
  for (int i = 0; i < 7; ++i) {
    QThread::msleep(300);
    mbpoll(pty.b, {"-t", "4", "-r", "0", "--", QString::number(i + 1)});
  }
  st = mbpoll(pty.b, {"-t", "3", "-r", "14", "-c", "1"});
  EXPECT_EQ(st.values.at(14) & 0x05u, 0u) << st.out;
  h = mbpoll(pty.b, {"-t", "4", "-r", "0", "-c", "2"});
  EXPECT_EQ(h.values.at(0), 7u);
  EXPECT_EQ(h.values.at(1), 1u);
  QThread::msleep(250);
  rig->stop();
  const auto lg = read_modbus_log(log);
  int writes_heater = 0, safe = 0;
  for (const auto& l : lg) {
    writes_heater += l.kind == "write" && l.epoch == 6 && l.seq == 1;
    safe += l.kind == "event" && l.what == "safe";
  }
  EXPECT_EQ(writes_heater, 1);
  EXPECT_EQ(safe, 1);
}

// ---- HydroCast's client against a libmodbus slave -------------------------

/// modbus_test_slave (libmodbus) on one end of a pty pair, and the client's
/// options for the other end with the map `map`.
struct LibmodbusSlave {
  LibmodbusSlave(const std::string& tag, const char* slave_id, const char* baud, const std::string& map)
      : pty(tag), slave(bin("modbus_test_slave"), {QString::fromStdString(pty.a), slave_id, baud}) {
    QThread::msleep(200);
    options.port = QString::fromStdString(pty.b);
    options.map = io::ModbusMap::load(map);
  }
  PtyPair pty;
  Background slave;
  io::ModbusOptions options;
};

TEST(ModbusClient, ReadsALibmodbusSlaveExactly) {
  app();
  LibmodbusSlave link("libmodbus", "17", "115200", source_dir() + "/tests/io/data/mixed-types.json");
  io::ModbusOptions& o = link.options;
  io::ModbusRtuSource src(o);
  Collector c(src);
  read_mixed_types_exactly(src, c);
  for (const Sample& s : c.samples) EXPECT_NEAR(s.t, s.seq * 0.010, 1e-9);
  EXPECT_EQ(c.stats.gaps, 0u);
}

TEST(ModbusClient, ReadsTheShippedGenericTemplate) {
  app();
  LibmodbusSlave link("generic", "1", "19200", "generic-daq");
  io::ModbusOptions& o = link.options;
  io::ModbusRtuSource src(o);
  Collector c(src);
  src.start();
  wait_for([&] { return c.samples.size() >= 10 || c.failed(); }, 10000);
  src.stop();
  QCoreApplication::processEvents();
  ASSERT_GE(c.samples.size(), 10u) << (c.errors.empty() ? "" : c.errors[0].toStdString());
  for (std::size_t i = 0; i < c.samples.size(); ++i) {
    const Sample& s = c.samples[i];
    EXPECT_EQ(s.seq, i) << "no counter: the host numbers the polls";
    EXPECT_EQ(s.measured.pn, 150.5e5);
    EXPECT_EQ(s.measured.pr, 12.25e5);
    EXPECT_DOUBLE_EQ(s.measured.qs, 6.5 / 60000.0);
    EXPECT_EQ(s.measured.temp, 40.125);
    EXPECT_DOUBLE_EQ(s.measured.x, 0.0875);
  }
}

TEST(ModbusClient, ASlaveThatDoesNotAnswerGivesAClearErrorWithin2s) {
  app();
  LibmodbusSlave link("silent", "17", "115200", source_dir() + "/tests/io/data/mixed-types.json");
  io::ModbusOptions& o = link.options;
  o.slave_id = 5;  // nobody answers to 5
  io::ModbusRtuSource src(o);
  Collector c(src);
  QElapsedTimer t;
  t.start();
  src.start();
  wait_for([&] { return c.failed(); }, 5000);
  const double took = t.nsecsElapsed() * 1e-9;
  src.stop();
  ASSERT_TRUE(c.failed());
  ASSERT_EQ(c.errors.size(), 1u);
  std::printf("silent slave: error after %.2f s: %s\n", took, c.errors[0].toUtf8().constData());
  EXPECT_LE(took, 2.0);
  EXPECT_NE(c.errors[0].indexOf("does not answer"), -1);
  EXPECT_NE(c.errors[0].indexOf("slave 5"), -1);
  EXPECT_TRUE(c.samples.empty());
}

TEST(ModbusClient, ADeviceThatIsNotTheRigIsToldApart) {
  app();
  LibmodbusSlave link("notrig", "1", "115200", "hydrocast-rig");  // identity register 16 must read 0x4843
  io::ModbusOptions& o = link.options;
  io::ModbusRtuSource src(o);
  Collector c(src);
  src.start();
  wait_for([&] { return c.failed(); }, 5000);
  src.stop();
  ASSERT_TRUE(c.failed());
  ASSERT_EQ(c.errors.size(), 1u);
  EXPECT_NE(c.errors[0].indexOf("is not a HydroCast simulated rig"), -1) << c.errors[0].toStdString();
  EXPECT_TRUE(c.samples.empty());
}

TEST(ModbusClient, AMapThatDoesNotFitTheDeviceGetsItsException) {
  app();
  const std::string link = tmp_path("misfit"), log = tmp_path("misfit.log");
  auto rig = modbus_rig(link, false, log, {"--rate", "100"});
  io::ModbusOptions o;
  o.port = QString::fromStdString(link);
  o.map = io::ModbusMap::load(source_dir() + "/tests/io/data/mixed-types.json");  // input registers 100..
  o.slave_id = 1;
  io::ModbusRtuSource src(o);
  Collector c(src);
  src.start();
  wait_for([&] { return c.failed(); }, 5000);
  src.stop();
  ASSERT_TRUE(c.failed());
  ASSERT_EQ(c.errors.size(), 1u);
  EXPECT_NE(c.errors[0].indexOf("exception 2 (illegal data address)"), -1) << c.errors[0].toStdString();
}

// ---- hydrocast-cli acquire --wire modbus against hydrocast-rig -------------

namespace {
struct Served {
  std::set<Key> polled;   // samples the log shows as served
  std::set<Key> sampled;  // samples the rig took and held in its registers
  std::set<Key> stale;    // samples the rig took and replaced before it could answer for them
  std::vector<double> disconnects, reconnects;
  std::map<Key, double> t;
};
Served served(const std::string& log) {
  Served s;
  for (const auto& l : read_modbus_log(log)) {
    if (l.kind == "poll") {
      s.polled.insert({l.epoch, l.seq});
      s.t[{l.epoch, l.seq}] = l.t;
    }
    if (l.kind == "sample") s.sampled.insert({l.epoch, l.seq});
    if (l.kind == "stale") s.stale.insert({l.epoch, l.seq});
    if (l.kind == "event" && l.what == "disconnect") s.disconnects.push_back(l.t);
    if (l.kind == "event" && l.what == "reconnect") s.reconnects.push_back(l.t);
  }
  return s;
}
}  // namespace

TEST(ModbusAcquire, EveryServedSampleIsStored) {
  const std::string link = tmp_path("mb-acq"), log = tmp_path("mb-acq.log"), db = tmp_path("mb-acq.hcdb");
  auto rig = modbus_rig(link, false, log, {"--rate", "20"});
  const Acquired a = acquire(link, db, 4.0, {"--wire", "modbus", "--stroke-flow", "2"});
  QThread::msleep(250);
  rig->stop();
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const Served s = served(log);
  const auto keys = stored_keys(db);
  uint64_t missing = 0, foreign = 0, dup = 0;
  for (const auto& k : s.polled) missing += keys.count(k) == 0;
  for (auto it = keys.begin(); it != keys.end(); it = keys.upper_bound(*it)) {
    foreign += s.polled.count(*it) == 0;
    dup += keys.count(*it) > 1;
  }
  // the samples the rig took between the first and the last one served but did not serve (or
  // replaced before it could answer: stale) are the ones the host counts as missing
  uint64_t unserved = 0, stale = 0;
  if (!s.polled.empty()) {
    for (const auto& k : s.sampled)
      if (k >= *s.polled.begin() && k <= *s.polled.rbegin()) unserved += s.polled.count(k) == 0;
    for (const auto& k : s.stale) stale += k >= *s.polled.begin() && k <= *s.polled.rbegin();
  }
  std::printf("served %zu, stored %zu, missing %llu, unserved %llu, stale %llu, polls/s %.1f, cpu %.1f %%\n",
              s.polled.size(), keys.size(), (unsigned long long)missing, (unsigned long long)unserved,
              (unsigned long long)stale, a.figures.value("polls_per_s", -1.0),
              a.figures.value("cpu_pct", -1.0));
  EXPECT_GT(s.polled.size(), 60u);
  EXPECT_EQ(missing, 0u);
  EXPECT_EQ(foreign, 0u);
  EXPECT_EQ(dup, 0u);
  EXPECT_EQ(a.figures.value("missing", 0ULL), unserved + stale);
  EXPECT_LE(20 * (unserved + stale), s.polled.size())
      << "20 Hz, polled about 5 times per sample: under 5 % lost";
  EXPECT_EQ(a.figures.value("received", 0ULL), s.polled.size());
  EXPECT_EQ(a.figures.value("lost", -1), 0);
  // the commands of --stroke-flow reached the rig as register writes: valve 8 to 2 L/min, valve 7 extends
  bool v8 = false, v7 = false;
  for (const auto& l : read_modbus_log(log)) {
    v8 = v8 || (l.kind == "write" && l.epoch == 5 && l.seq == 2000);
    v7 = v7 || (l.kind == "write" && l.epoch == 1 && l.seq == 1);
  }
  EXPECT_TRUE(v8);
  EXPECT_TRUE(v7);
}

TEST(ModbusAcquire, CablePullReconnectsWithOneError) {
  const std::string link = tmp_path("mb-pull"), log = tmp_path("mb-pull.log"), db = tmp_path("mb-pull.hcdb");
  auto rig =
      modbus_rig(link, false, log, {"--rate", "20", "--disconnect-after", "2", "--reconnect-after", "1.5"});
  const Acquired a = acquire(link, db, 6.0, {"--wire", "modbus"});
  QThread::msleep(250);
  rig->stop();
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const Served s = served(log);
  ASSERT_EQ(s.disconnects.size(), 1u);
  ASSERT_EQ(s.reconnects.size(), 1u);
  const auto keys = stored_keys(db);
  uint64_t missing = 0, excused = 0;
  double first_after = -1;
  for (const auto& k : s.polled) {
    const double t = s.t.at(k);
    if (t > s.reconnects[0] && (first_after < 0 || t < first_after)) first_after = t;
    if (keys.count(k)) continue;
    (t <= s.disconnects[0] && t > s.disconnects[0] - 0.1 ? excused : missing)++;
  }
  std::size_t lost_msgs = 0;
  for (std::size_t p = a.err.find("lost"); p != std::string::npos; p = a.err.find("lost", p + 1)) ++lost_msgs;
  std::printf("served %zu, missing %llu, lost in the last 100 ms before the pull %llu, reconnect %.3f s\n",
              s.polled.size(), (unsigned long long)missing, (unsigned long long)excused,
              first_after - s.reconnects[0]);
  ASSERT_GE(first_after, 0) << "no sample served after the device came back";
  EXPECT_LE(first_after - s.reconnects[0], 2.0);
  EXPECT_EQ(missing, 0u);
  EXPECT_EQ(a.figures.value("reconnects", 0), 1);
  EXPECT_EQ(lost_msgs, 1u) << a.err;
}

TEST(ModbusAcquire, ADeviceResetIsDetectedFromTheEpoch) {
  const std::string link = tmp_path("mb-reset"), log = tmp_path("mb-reset.log"),
                    db = tmp_path("mb-reset.hcdb");
  auto rig = modbus_rig(link, false, log, {"--rate", "20", "--reset-after", "1.5"});
  const Acquired a = acquire(link, db, 3.5, {"--wire", "modbus"});
  QThread::msleep(250);
  rig->stop();
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const Served s = served(log);
  const auto keys = stored_keys(db);
  std::set<uint32_t> epochs;
  uint64_t missing = 0;
  for (const auto& k : s.polled) missing += keys.count(k) == 0;
  for (const auto& k : keys) epochs.insert(k.first);
  EXPECT_EQ(epochs, (std::set<uint32_t>{1, 2}));
  EXPECT_EQ(missing, 0u);
  EXPECT_EQ(a.figures.value("resets", 0), 1);
  EXPECT_TRUE(keys.count({2, 0}) || keys.count({2, 1})) << "the new epoch's counter starts again from 0";
}

// ---- Modbus TCP: the rig's server and HydroCast's client against independent peers ----------

namespace {

/// A TCP port nobody listens on now (the kernel's choice of a free one).
quint16 free_tcp_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(fd);
  return ntohs(a.sin_port);
}

/// The local addresses (hex, as /proc/net/tcp writes them) that listen on `port`.
std::set<std::string> listening_addresses(quint16 port) {
  std::set<std::string> out;
  std::ifstream f("/proc/net/tcp");
  std::string line;
  std::getline(f, line);
  while (std::getline(f, line)) {
    char local[64] = {0}, remote[64] = {0}, state[8] = {0};
    if (std::sscanf(line.c_str(), "%*d: %63s %63s %7s", local, remote, state) != 3) continue;
    const std::string l = local;
    const auto colon = l.find(':');
    if (std::string(state) == "0A" && colon != std::string::npos &&
        std::stoul(l.substr(colon + 1), nullptr, 16) == port)
      out.insert(l.substr(0, colon));
  }
  return out;
}

std::unique_ptr<Background> tcp_rig(quint16 port, const QStringList& extra = {}) {
  auto rig = std::make_unique<Background>(
      bin("hydrocast-rig"),
      QStringList{"--wire", "modbus-tcp", "--port", QString::number(port), "--rate", "100"} + extra);
  wait_for([&] { return !listening_addresses(port).empty(); }, 5000);
  return rig;
}

io::ModbusOptions tcp_options(quint16 port, const std::string& map) {
  io::ModbusOptions o;
  o.host = QStringLiteral("127.0.0.1");
  o.tcp_port = port;
  o.map = io::ModbusMap::load(map);
  return o;
}

}  // namespace

TEST(ModbusTcp, MbpollReadsTheRigOnTheLoopbackAddressOnly) {
  app();
  const quint16 port = free_tcp_port();
  const auto rig = tcp_rig(port);
  // listening on 127.0.0.1 alone (0100007F in /proc/net/tcp), not on 0.0.0.0 or another interface
  EXPECT_EQ(listening_addresses(port), std::set<std::string>{"0100007F"});
  QProcess p;
  p.start("mbpoll", {"-m", "tcp", "-p", QString::number(port), "-a", "1", "-t", "3", "-0", "-r", "16", "-c",
                     "2", "-1", "127.0.0.1"});
  ASSERT_TRUE(p.waitForFinished(10000));
  const std::string out = p.readAllStandardOutput().toStdString();
  ASSERT_EQ(p.exitCode(), 0) << out;
  // the identity and map version registers of docs/modbus.md: 0x4843 ("HC") and 1
  EXPECT_NE(out.find("[16]: \t18499"), std::string::npos) << out;
  EXPECT_NE(out.find("[17]: \t1"), std::string::npos) << out;
}

TEST(ModbusTcp, TheClientReadsEverySampleOfTheRig) {
  app();
  const quint16 port = free_tcp_port();
  const auto rig = tcp_rig(port);
  io::ModbusRtuSource src(tcp_options(port, "hydrocast-rig"));
  Collector c(src);
  src.start();
  wait_for([&] { return c.samples.size() >= 200 || c.failed(); }, 15000);
  src.stop();
  QCoreApplication::processEvents();
  ASSERT_GE(c.samples.size(), 200u) << (c.errors.empty() ? "" : c.errors[0].toStdString());
  // the rig's sample counter: every sample at most once, in order, each on the rig's 100 Hz clock (a poll
  // before the rig's first sample reads its registers' zeros: epoch 0). The registers hold the latest
  // sample only, so a host that stalls longer than a sample period misses one; the client counts each
  // miss from the counter, and at 1600 polls/s they are rare even on a loaded machine.
  std::size_t first = 0;
  while (first < c.samples.size() && c.samples[first].epoch == 0) ++first;
  EXPECT_LE(first, 1u);
  c.samples.erase(c.samples.begin(), c.samples.begin() + static_cast<std::ptrdiff_t>(first));
  uint64_t missed = 0;
  for (std::size_t i = 1; i < c.samples.size(); ++i) {
    EXPECT_EQ(c.samples[i].epoch, c.samples[0].epoch);
    ASSERT_GT(c.samples[i].seq, c.samples[i - 1].seq) << i;
    const uint32_t step = c.samples[i].seq - c.samples[i - 1].seq;
    EXPECT_NEAR(c.samples[i].t - c.samples[i - 1].t, 0.010 * step, 1e-6) << i;
    missed += step - 1;
  }
  std::printf("Modbus TCP at 100 Hz: %zu samples read, %llu missed\n", c.samples.size(),
              static_cast<unsigned long long>(missed));
  EXPECT_LE(missed, c.samples.size() / 50) << "more than 2 % of the samples missed";
  EXPECT_EQ(c.stats.missing, missed) << "the client counts every sample it missed";
  EXPECT_TRUE(c.errors.empty());
}

TEST(ModbusTcp, TheClientReadsALibmodbusTcpServerExactly) {
  app();
  const quint16 port = free_tcp_port();
  Background slave(bin("modbus_test_slave"), {"tcp", QString::number(port), "17"});
  wait_for([&] { return !listening_addresses(port).empty(); }, 5000);
  io::ModbusRtuSource src(tcp_options(port, source_dir() + "/tests/io/data/mixed-types.json"));
  Collector c(src);
  read_mixed_types_exactly(src, c);
}

TEST(ModbusTcp, TheClientReconnectsWhenTheServerComesBack) {
  app();
  const quint16 port = free_tcp_port();
  auto rig = tcp_rig(port);
  io::ModbusOptions o = tcp_options(port, "hydrocast-rig");
  io::ModbusRtuSource src(o);
  Collector c(src);
  src.start();
  ASSERT_TRUE(wait_for([&] { return c.samples.size() >= 50; }, 10000));
  rig->stop();  // the server goes away
  rig.reset();
  ASSERT_TRUE(wait_for([&] { return !c.states.empty() && c.states.back() == io::LinkState::lost; }, 5000));
  const std::size_t before = c.samples.size();
  rig = tcp_rig(port);  // and comes back at the same address
  EXPECT_TRUE(wait_for([&] { return c.samples.size() >= before + 50; }, 15000));
  src.stop();
  QCoreApplication::processEvents();
  EXPECT_EQ(c.errors.size(), 1u) << "one error per disconnect";
  EXPECT_FALSE(c.failed());
  EXPECT_GE(c.stats.reconnects, 1u);
}

// ---- one settings record, one builder (io::open_link) ------------------------------------------

TEST(Link, OneRecordBuildsEveryWire) {
  app();
  for (const char* n : {"line", "modbus", "modbus-tcp", "text"})
    EXPECT_EQ(io::to_string(io::wire_from_string(n)), std::string_view(n));
  EXPECT_THROW(io::wire_from_string("usb"), std::invalid_argument);
  io::LinkSettings s;
  try {  // no port: refused, saying so
    io::open_link(s);
    FAIL();
  } catch (const io::LinkError& e) {
    EXPECT_NE(std::string(e.what()).find("port"), std::string::npos) << e.what();
  }
  s.port = QStringLiteral("/dev/null");
  EXPECT_NE(dynamic_cast<io::SerialLineSource*>(io::open_link(s).get()), nullptr);
  EXPECT_TRUE(io::takes_commands(s));
  s.wire = io::Wire::modbus_rtu;
  EXPECT_NE(dynamic_cast<io::ModbusRtuSource*>(io::open_link(s).get()), nullptr);
  EXPECT_TRUE(io::takes_commands(s));     // the simulated rig's map: its holding registers are commands
  s.map = QStringLiteral("generic-daq");  // any map: a third-party module reads but takes no set points
  EXPECT_NE(io::open_link(s), nullptr);
  EXPECT_FALSE(io::takes_commands(s));
  s.map = QStringLiteral("no-such-map");
  try {
    io::open_link(s);
    FAIL();
  } catch (const io::LinkError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-map"), std::string::npos) << e.what();
  }
  s.wire = io::Wire::modbus_tcp;
  s.map = QStringLiteral("ethernet-io");
  EXPECT_THROW(io::open_link(s), io::LinkError);  // no address
  s.host = QStringLiteral("127.0.0.1");
  s.tcp_port = 502;
  EXPECT_NE(io::open_link(s), nullptr);
  s.wire = io::Wire::text;
  s.profile = QString::fromStdString(source_dir() + "/resources/text-profiles/arduino-csv.json");
  EXPECT_NE(dynamic_cast<io::TextStreamSource*>(io::open_link(s).get()), nullptr);
  EXPECT_FALSE(io::takes_commands(s));
  s.profile = QStringLiteral("/no/such/profile.json");
  EXPECT_THROW(io::open_link(s), io::LinkError);
}
