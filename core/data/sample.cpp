// SPDX-License-Identifier: GPL-3.0-or-later
#include "data/sample.hpp"

#include <iterator>
#include <stdexcept>

#include "common/enum_names.hpp"

namespace hydrocast {

namespace {
constexpr EnumNames<StrokeStatus, 4> kStrokeStatusNames{{{{StrokeStatus::recording, "recording"},
                                                          {StrokeStatus::complete, "complete"},
                                                          {StrokeStatus::aborted, "aborted"},
                                                          {StrokeStatus::rejected, "rejected"}}}};
constexpr EnumNames<Phase, kPhaseCount> kPhaseNames{{{{Phase::unknown, "unknown"},
                                                      {Phase::startup, "startup"},
                                                      {Phase::steady, "steady"},
                                                      {Phase::disturbed, "disturbed"},
                                                      {Phase::stopping, "stopping"}}}};
}  // namespace

std::string_view to_string(StrokeStatus s) { return kStrokeStatusNames.name(s); }

StrokeStatus stroke_status_from_string(std::string_view s) {
  return kStrokeStatusNames.parse<std::invalid_argument>(s, "stroke status");
}

std::string_view to_string(Phase p) { return kPhaseNames.name(p); }

Phase phase_from_string(std::string_view s) {
  if (s.empty()) return Phase::unknown;
  return kPhaseNames.parse<std::invalid_argument>(s, "phase");
}

}  // namespace hydrocast
