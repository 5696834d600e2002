// SPDX-License-Identifier: GPL-3.0-or-later
// Tracks the (epoch, sequence) pairs of successive data frames: gaps, duplicates,
// the wrap of the 32-bit sequence number and device resets (docs/daq-protocol.md,
// "Sequence numbers and epochs").
#pragma once

#include <cstdint>

namespace hydrocast::daq {

enum class SeqStatus : uint8_t {
  first,      ///< the first frame seen
  in_order,   ///< seq = previous + 1 (mod 2^32)
  gap,        ///< frames were lost: `missing` of them
  duplicate,  ///< seq = previous
  backwards,  ///< seq behind the previous one (a stale or replayed frame): ignored
  new_epoch,  ///< the device started or reset; `missing` = frames of the new epoch before this one
};

struct SeqObservation {
  SeqStatus status = SeqStatus::first;
  uint64_t missing = 0;  ///< frames known to be lost before this one
  bool wrapped = false;  ///< the sequence number passed 2^32 - 1 -> 0
  bool operator==(const SeqObservation&) const = default;
};

struct SeqStats {
  uint64_t frames = 0;  ///< observations
  uint64_t missing = 0;
  uint64_t gaps = 0;
  uint64_t duplicates = 0;
  uint64_t backwards = 0;
  uint64_t wraps = 0;
  uint64_t epoch_changes = 0;
  bool operator==(const SeqStats&) const = default;
};

class SequenceTracker {
 public:
  SeqObservation observe(uint32_t epoch, uint32_t seq) noexcept;
  const SeqStats& stats() const noexcept { return stats_; }
  bool has_last() const noexcept { return has_last_; }
  uint32_t last_epoch() const noexcept { return epoch_; }
  uint32_t last_seq() const noexcept { return seq_; }
  /// Forgets the last frame (a new link); keeps the statistics.
  void restart() noexcept { has_last_ = false; }

 private:
  bool has_last_ = false;
  uint32_t epoch_ = 0;
  uint32_t seq_ = 0;
  SeqStats stats_;
};

}  // namespace hydrocast::daq
