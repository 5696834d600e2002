// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target for the DAQ line protocol: the input is fed to LineFramer in
// chunks whose sizes come from the input itself, every line is decoded, and
// every decoded frame must re-encode to the same line and decode to the same
// frame. The same bytes fed in one piece must give the same lines and
// statistics. Any mismatch aborts. An input starting with '#' has the
// checksum of each of its `$...*XXXX` segments set right first, so that the
// fuzzer reaches the field parsers behind the CRC.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "daq/crc16.hpp"
#include "daq/frame.hpp"
#include "daq/framer.hpp"

namespace {

using namespace hydrocast::daq;

[[noreturn]] void fail(const char* what, std::string_view line) {
  std::fprintf(stderr, "fuzz_daq_frame: %s: %.*s\n", what, static_cast<int>(line.size()), line.data());
  std::abort();
}

void check_line(std::string_view line) {
  const DecodeResult r = decode_line(line);
  if (!r) return;
  std::string again;
  try {
    again = encode(r.value());
  } catch (const std::exception&) {
    fail("decoded frame does not encode", line);
  }
  if (again.size() < 2 || again.back() != '\n') fail("encoding lacks its line end", again);
  std::string_view bare = line;
  while (!bare.empty() && (bare.back() == '\n' || bare.back() == '\r')) bare.remove_suffix(1);
  if (std::string_view(again).substr(0, again.size() - 1) != bare) fail("re-encoding differs", line);
  const DecodeResult back = decode_line(again);
  if (!back || !(back.value() == r.value())) fail("decode(encode(f)) != f", line);
}

/// Overwrites the four characters after each '$...*' with the body's CRC.
void repair_checksums(std::string& s) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::size_t start = s.find('$');
  while (start != std::string::npos) {
    const std::size_t star = s.find('*', start + 1);
    const std::size_t next = s.find('$', start + 1);
    if (star == std::string::npos) break;
    if (next < star) {
      start = next;
      continue;
    }
    if (star + 4 < s.size()) {
      const uint16_t crc = crc16(std::string_view(s).substr(start + 1, star - start - 1));
      for (int i = 0; i < 4; ++i)
        s[star + 1 + static_cast<std::size_t>(i)] = kHex[(crc >> (12 - 4 * i)) & 0xF];
    }
    start = s.find('$', star);
  }
}

std::vector<std::string> lines_of(LineFramer& fr) {
  std::vector<std::string> out;
  while (const auto l = fr.next_line()) out.emplace_back(*l);
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string input(reinterpret_cast<const char*>(data), size);
  if (!input.empty() && input[0] == '#') {
    input.erase(0, 1);
    repair_checksums(input);
  }
  const char* bytes = input.data();
  size = input.size();
  // The whole input as one line.
  check_line(std::string_view(bytes, size));

  // Chunked: chunk sizes 1..16 drawn from the input's own bytes.
  LineFramer chunked;
  std::vector<std::string> got;
  std::size_t pos = 0, k = 0;
  while (pos < size) {
    const std::size_t n =
        std::min<std::size_t>(1 + (static_cast<uint8_t>(bytes[k++ % size]) & 0x0F), size - pos);
    chunked.feed(bytes + pos, n);
    pos += n;
    for (auto l : lines_of(chunked)) got.push_back(std::move(l));
  }
  for (const std::string& l : got) check_line(l);

  // In one piece: same lines, same statistics.
  LineFramer whole;
  whole.feed(bytes, size);
  if (lines_of(whole) != got) fail("chunking changed the lines", "");
  if (!(whole.stats() == chunked.stats())) fail("chunking changed the statistics", "");

  // Through next(): the frames decoded are the lines that decode.
  LineFramer decoding;
  decoding.feed(bytes, size);
  std::size_t frames = 0;
  while (decoding.next()) ++frames;
  std::size_t ok = 0;
  for (const std::string& l : got) ok += decode_line(l).ok() ? 1 : 0;
  const FramerStats& s = decoding.stats();
  if (frames != ok || s.frames_ok != ok || s.lines != got.size()) fail("frame count mismatch", "");
  if (s.bytes_discarded > size || s.bytes != size) fail("byte accounting", "");
  return 0;
}
