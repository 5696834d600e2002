// SPDX-License-Identifier: GPL-3.0-or-later
// Text form of the test matrix's axes for the matrix editor: comma-separated
// values and ranges "start:step:end" in display units ("1.5:0.5:10" MPa).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hydrocast::ui {

/// Parses "1.5:0.5:3, 5" to {1.5, 2, 2.5, 3, 5}; std::nullopt (with error set) when malformed.
std::optional<std::vector<double>> parse_axis(std::string_view text, std::string* error = nullptr);
/// Writes values back, folding evenly spaced runs of 3 or more into ranges.
std::string format_axis(const std::vector<double>& values);

}  // namespace hydrocast::ui
