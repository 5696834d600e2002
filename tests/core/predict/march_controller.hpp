// SPDX-License-Identifier: GPL-3.0-or-later
// A controller's use of the predictor library through its public API, built
// in march_controller.cpp with other -march flags than the library (see
// CMakeLists.txt): the test test_march.cpp compares its outputs with the
// library's own.
#pragma once

#include <string>
#include <vector>

#include "predict/model.hpp"
#include "predict/realtime.hpp"

namespace hydrocast::predict::march {

/// The flags march_controller.cpp was compiled with (for the test's log).
const char* controller_flags();

/// Copies `m` (copy construction, copy and move assignment, a vector of
/// models), saves the copy to `path` and loads it back, and returns x1, qs
/// and the state of every reading predicted by the loaded model and by the
/// copy, exact mode then fast mode.
std::vector<double> controller_outputs(const Model& m, const std::vector<Features>& readings,
                                       const std::string& path);

}  // namespace hydrocast::predict::march
