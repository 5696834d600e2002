// SPDX-License-Identifier: GPL-3.0-or-later
#include "daq/sequence.hpp"

namespace hydrocast::daq {

SeqObservation SequenceTracker::observe(uint32_t epoch, uint32_t seq) noexcept {
  ++stats_.frames;
  SeqObservation o;
  if (!has_last_) {
    o.status = SeqStatus::first;
  } else if (epoch != epoch_) {
    // A new epoch starts at seq 0: anything above was lost in the new epoch.
    o.status = SeqStatus::new_epoch;
    o.missing = seq;
    ++stats_.epoch_changes;
  } else {
    const uint32_t step = seq - seq_;  // modulo 2^32
    if (step == 0) {
      o.status = SeqStatus::duplicate;
      ++stats_.duplicates;
      return o;
    }
    if (step >= 0x80000000u) {
      o.status = SeqStatus::backwards;
      ++stats_.backwards;
      return o;
    }
    o.status = step == 1 ? SeqStatus::in_order : SeqStatus::gap;
    o.missing = step - 1;
    o.wrapped = seq < seq_;
  }
  if (o.missing > 0) {
    ++stats_.gaps;
    stats_.missing += o.missing;
  }
  if (o.wrapped) ++stats_.wraps;
  has_last_ = true;
  epoch_ = epoch;
  seq_ = seq;
  return o;
}

}  // namespace hydrocast::daq
