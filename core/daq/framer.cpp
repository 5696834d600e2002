// SPDX-License-Identifier: GPL-3.0-or-later
#include "daq/framer.hpp"

namespace hydrocast::daq {

void LineFramer::feed(const char* data, std::size_t size) {
  if (pos_ == in_.size()) {
    in_.clear();
    pos_ = 0;
  } else if (pos_ > 4096 && pos_ * 2 > in_.size()) {
    in_.erase(in_.begin(), in_.begin() + static_cast<std::ptrdiff_t>(pos_));
    pos_ = 0;
  }
  in_.insert(in_.end(), data, data + size);
  stats_.bytes += size;
}

void LineFramer::start_line() noexcept {
  if (lost_sync_) ++stats_.resyncs;
  lost_sync_ = false;
  in_line_ = true;
  line_[0] = kStartChar;
  len_ = 1;
}

void LineFramer::abandon_line(uint64_t extra) noexcept {
  stats_.bytes_discarded += len_ + extra;
  in_line_ = false;
  len_ = 0;
  lost_sync_ = true;
}

std::optional<std::string_view> LineFramer::next_line() {
  const char* const data = in_.data();
  const std::size_t end = in_.size();
  while (pos_ < end) {
    const char c = data[pos_++];
    if (!in_line_) {
      if (c == kStartChar) {
        start_line();
      } else if (c != '\n' && c != '\r') {
        ++stats_.bytes_discarded;
        lost_sync_ = true;
      }
      continue;
    }
    if (c == '\n' || c == '\r') {
      in_line_ = false;
      const std::size_t n = len_;
      len_ = 0;
      ++stats_.lines;
      return std::string_view(line_.data(), n);
    }
    if (c == kStartChar) {  // the frame was cut short: start over at the new '$'
      ++stats_.malformed;
      abandon_line(0);
      start_line();
      continue;
    }
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u > 0x7E) {  // NUL, control or 8-bit byte: not part of any frame
      ++stats_.malformed;
      abandon_line(1);
      continue;
    }
    if (len_ == line_.size()) {  // over-long: drop it, hunt for the next '$'
      ++stats_.overlong;
      abandon_line(1);
      continue;
    }
    line_[len_++] = c;
  }
  return std::nullopt;
}

bool LineFramer::next(Frame& out) {
  while (const auto line = next_line()) {
    DecodeResult r = decode_line(*line);
    if (r) {
      ++stats_.frames_ok;
      out = std::move(r).value();
      return true;
    }
    if (r.error().code == DecodeError::bad_checksum) {
      ++stats_.bad_checksum;
    } else {
      ++stats_.malformed;
    }
  }
  return false;
}

std::optional<Frame> LineFramer::next() {
  Frame f;
  if (next(f)) return f;
  return std::nullopt;
}

void LineFramer::clear() noexcept {
  in_.clear();
  pos_ = 0;
  in_line_ = false;
  len_ = 0;
  lost_sync_ = false;
}

}  // namespace hydrocast::daq
