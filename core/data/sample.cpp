#include "data/sample.hpp"

#include <stdexcept>

namespace hydrocast {

std::string_view to_string(StrokeStatus s) {
  switch (s) {
    case StrokeStatus::recording: return "recording";
    case StrokeStatus::complete: return "complete";
    case StrokeStatus::aborted: return "aborted";
    case StrokeStatus::rejected: return "rejected";
  }
  return "recording";
}

StrokeStatus stroke_status_from_string(std::string_view s) {
  if (s == "recording") return StrokeStatus::recording;
  if (s == "complete") return StrokeStatus::complete;
  if (s == "aborted") return StrokeStatus::aborted;
  if (s == "rejected") return StrokeStatus::rejected;
  throw std::invalid_argument("unknown stroke status '" + std::string(s) + "'");
}

}  // namespace hydrocast
