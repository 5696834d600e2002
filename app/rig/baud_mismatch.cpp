// SPDX-License-Identifier: GPL-3.0-or-later
#include "baud_mismatch.hpp"

#include <cmath>

namespace hydrocast::rigdev {

void BaudMismatch::transform(const char* data, std::size_t size, std::string& out) {
  for (std::size_t i = 0; i < size; ++i) {
    const auto b = static_cast<unsigned char>(data[i]);
    bits_.push_back(0);  // start bit
    for (int k = 0; k < 8; ++k) bits_.push_back((b >> k) & 1U);
    bits_.push_back(1);  // stop bit
  }
  const auto bit_at = [&](double t) { return bits_[static_cast<std::size_t>(t)]; };
  for (;;) {
    // hunt for a falling edge (a 0 bit) as the receiver's idle line detector does
    while (static_cast<std::size_t>(pos_) < bits_.size() && bit_at(pos_) != 0) pos_ += r_ * 0.0625 + 1e-9;
    const double start = pos_;
    const double end = start + 10.0 * r_;
    if (static_cast<std::size_t>(std::ceil(end)) >= bits_.size()) break;
    unsigned v = 0;
    for (int k = 0; k < 8; ++k) v |= static_cast<unsigned>(bit_at(start + (1.5 + k) * r_)) << k;
    out.push_back(static_cast<char>(v));
    pos_ = start + 9.5 * r_;
    // after the stop bit sample, continue hunting
    if (static_cast<std::size_t>(pos_) >= bits_.size()) break;
  }
  const auto drop = static_cast<std::size_t>(pos_);
  if (drop > 4096 && drop <= bits_.size()) {
    bits_.erase(bits_.begin(), bits_.begin() + static_cast<std::ptrdiff_t>(drop));
    pos_ -= static_cast<double>(drop);
  }
}

}  // namespace hydrocast::rigdev
