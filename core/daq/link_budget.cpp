// SPDX-License-Identifier: GPL-3.0-or-later
#include "daq/link_budget.hpp"

#include <limits>

#include "daq/frame.hpp"

namespace hydrocast::daq {

std::size_t max_data_frame_bytes() {
  DataFrame f;
  f.epoch = std::numeric_limits<uint32_t>::max();
  f.seq = std::numeric_limits<uint32_t>::max();
  f.t_us = std::numeric_limits<uint64_t>::max();
  f.value.fill(std::numeric_limits<int32_t>::min() + 1);  // widest: "-214748.3647"
  return encode(f).size() + 1;                            // + CR of a CR LF line end
}

std::size_t typical_data_frame_bytes() {
  DataFrame f;
  f.epoch = 3;
  f.seq = 1234567;
  f.t_us = 1234567000;
  f.value = {66000, 1800, 4100, 4000, 123456};
  return encode(f).size();
}

uint32_t lowest_standard_baud(double rate_hz, std::size_t bytes_per_frame) noexcept {
  const double need = kBaudMargin * rate_hz * static_cast<double>(bytes_per_frame) * kBitsPerByte8N1;
  for (uint32_t b : kStandardBauds) {
    if (static_cast<double>(b) >= need) return b;
  }
  return 0;
}

}  // namespace hydrocast::daq
