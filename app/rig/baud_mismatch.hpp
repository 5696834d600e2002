// SPDX-License-Identifier: GPL-3.0-or-later
// What a UART receiver set to the wrong baud rate makes of a byte stream:
// the sender's 8N1 bit stream sampled at the receiver's bit period. Used by
// hydrocast-rig --wrong-baud.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace hydrocast::rigdev {

class BaudMismatch {
 public:
  /// ratio = sender baud / receiver baud (1500000 / 921600 by default).
  explicit BaudMismatch(double ratio = 1500000.0 / 921600.0) : r_(ratio) {}
  /// Feeds bytes as sent; appends the bytes the receiver decodes to `out`.
  void transform(const char* data, std::size_t size, std::string& out);

 private:
  double r_;
  std::vector<unsigned char> bits_;  // sender bit stream not consumed yet
  double pos_ = 0.0;                 // receiver position in sender bit periods
};

}  // namespace hydrocast::rigdev
