// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target for the Modbus RTU server (core/daq/modbus_rtu.hpp): every
// input is one request frame for unit 1 against a bank of 32 input and 32
// holding registers. An answer must carry a valid CRC and unit 1; an
// exception answer a function code with bit 7 set and codes 1..4; a normal
// answer to FC 03/04 the bytes of the registers asked for, to FC 06 the echo
// of the request, to FC 16 address and count; a write must change exactly
// the registers it names. An input starting with '#' gets its CRC set right
// first, so that the fuzzer reaches the PDU parsing behind the checksum.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "daq/modbus_rtu.hpp"

namespace {

using namespace hydrocast::daq::modbus;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_modbus_rtu: %s\n", what);
  std::abort();
}

struct Bank : RegisterBank {
  uint16_t in[32], hold[32];
  Bank() {
    for (int i = 0; i < 32; ++i) {
      in[i] = static_cast<uint16_t>(0x1000 + i);
      hold[i] = static_cast<uint16_t>(0x2000 + i);
    }
  }
  std::optional<Exception> read_input(uint16_t a, uint16_t n, uint16_t* o) override {
    if (a + n > 32) return Exception::illegal_data_address;
    for (uint16_t i = 0; i < n; ++i) o[i] = in[a + i];
    return std::nullopt;
  }
  std::optional<Exception> read_holding(uint16_t a, uint16_t n, uint16_t* o) override {
    if (a + n > 32) return Exception::illegal_data_address;
    for (uint16_t i = 0; i < n; ++i) o[i] = hold[a + i];
    return std::nullopt;
  }
  std::optional<Exception> write_holding(uint16_t a, const uint16_t* v, uint16_t n) override {
    if (a + n > 32) return Exception::illegal_data_address;
    for (uint16_t i = 0; i < n; ++i) hold[a + i] = v[i];
    return std::nullopt;
  }
};

uint16_t be16(const std::string& s, std::size_t i) {
  return static_cast<uint16_t>((static_cast<uint8_t>(s[i]) << 8) | static_cast<uint8_t>(s[i + 1]));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 2 * kMaxAdu) return 0;
  std::string f(reinterpret_cast<const char*>(data), size);
  if (!f.empty() && f[0] == '#') {
    f.erase(0, 1);
    if (f.size() >= 2) {
      f.resize(f.size() - 2);
      append_crc(f);
    }
  }
  Bank bank;
  const Bank before = bank;
  Served w;
  const std::string r = serve(1, f, bank, &w);
  bool wrote = false;
  for (int i = 0; i < 32; ++i) wrote = wrote || bank.hold[i] != before.hold[i];
  if (r.empty()) {
    if (w.kind == Served::Kind::answered || w.kind == Served::Kind::exception)
      fail("no answer for a request served");
    if (wrote && w.kind != Served::Kind::broadcast) fail("a write without an answer");
    return 0;
  }
  if (r.size() < 5) fail("answer too short");
  const uint16_t crc = static_cast<uint16_t>(static_cast<uint8_t>(r[r.size() - 2]) |
                                             (static_cast<uint8_t>(r[r.size() - 1]) << 8));
  if (crc16(r.data(), r.size() - 2) != crc) fail("answer CRC");
  if (static_cast<uint8_t>(r[0]) != 1) fail("answer unit");
  const auto fc = static_cast<uint8_t>(r[1]);
  if (w.kind == Served::Kind::exception) {
    if (fc != (w.function | 0x80) || r.size() != 5) fail("exception frame");
    const auto code = static_cast<uint8_t>(r[2]);
    if (code < 1 || code > 4) fail("exception code");
    if (wrote) fail("an exception after a write");
    return 0;
  }
  if (w.kind != Served::Kind::answered || fc != w.function) fail("answer function");
  if (fc == 0x03 || fc == 0x04) {
    if (static_cast<uint8_t>(r[2]) != 2 * w.count || r.size() != 5u + 2 * w.count) fail("read answer length");
    const uint16_t* regs = fc == 0x03 ? bank.hold : bank.in;
    for (uint16_t i = 0; i < w.count; ++i)
      if (be16(r, 3 + 2u * i) != regs[w.address + i]) fail("read answer value");
    if (wrote) fail("a read wrote");
  } else if (fc == 0x06) {
    if (r != f) fail("FC 06 answer is not the echo");
    if (bank.hold[w.address] != be16(f, 4)) fail("FC 06 value");
  } else if (fc == 0x10) {
    if (r.size() != 8 || be16(r, 2) != w.address || be16(r, 4) != w.count) fail("FC 16 answer");
    for (uint16_t i = 0; i < 32; ++i) {
      const bool named = i >= w.address && i < w.address + w.count;
      if (!named && bank.hold[i] != before.hold[i]) fail("FC 16 wrote a register it did not name");
      if (named && bank.hold[i] != be16(f, 7 + 2u * (i - w.address))) fail("FC 16 value");
    }
  } else {
    fail("answered an unknown function");
  }
  return 0;
}
