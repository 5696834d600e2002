// SPDX-License-Identifier: GPL-3.0-or-later
// Streaming line framer for the DAQ protocol: fed arbitrary chunks of the
// serial byte stream, it yields complete frames and keeps statistics of what
// it had to throw away (docs/daq-protocol.md, "Receiving").
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "daq/frame.hpp"

namespace hydrocast::daq {

struct FramerStats {
  uint64_t bytes = 0;            ///< bytes fed
  uint64_t lines = 0;            ///< terminated lines from '$' handed out
  uint64_t frames_ok = 0;        ///< lines that decoded (next() only)
  uint64_t bad_checksum = 0;     ///< lines with a CRC mismatch (next() only)
  uint64_t malformed = 0;        ///< lines that failed to decode otherwise (next() only), and
                                 ///< frames cut short by a new '$' or by a byte outside 0x20..0x7E
  uint64_t overlong = 0;         ///< lines with more than kMaxFrameBytes before their line end
  uint64_t resyncs = 0;          ///< times a '$' was found after bytes had been thrown away
  uint64_t bytes_discarded = 0;  ///< bytes not in any line handed out (line ends excluded)
  bool operator==(const FramerStats&) const = default;
};

class LineFramer {
 public:
  /// Queues bytes; nothing is parsed until next_line() or next().
  void feed(const char* data, std::size_t size);
  void feed(std::string_view bytes) { feed(bytes.data(), bytes.size()); }

  /// The next complete line ('$' through the checksum, line end removed),
  /// or nullopt when the queued bytes hold no more. The view stays valid
  /// until the next call of any non-const member.
  std::optional<std::string_view> next_line();

  /// The next line that decodes; lines that do not are counted and skipped.
  std::optional<Frame> next();
  /// As next(), into `out` (whose storage is reused); false when no more.
  bool next(Frame& out);

  /// Decodes everything queued, calling on_frame(const Frame&) for each frame.
  template <class F>
  std::size_t drain(F&& on_frame) {
    std::size_t n = 0;
    while (next(scratch_)) {
      on_frame(static_cast<const Frame&>(scratch_));
      ++n;
    }
    return n;
  }

  const FramerStats& stats() const noexcept { return stats_; }
  /// Bytes queued but not parsed yet, plus the partial line.
  std::size_t pending() const noexcept { return in_.size() - pos_ + len_; }
  /// Drops queued bytes and the partial line (the link was reopened); keeps the statistics.
  void clear() noexcept;

 private:
  void start_line() noexcept;
  void abandon_line(uint64_t extra) noexcept;

  std::vector<char> in_;
  std::size_t pos_ = 0;
  std::array<char, kMaxFrameBytes> line_{};
  std::size_t len_ = 0;
  bool in_line_ = false;
  bool lost_sync_ = false;  // bytes were thrown away since the last line start
  FramerStats stats_;
  Frame scratch_;
};

}  // namespace hydrocast::daq
