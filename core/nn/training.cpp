// SPDX-License-Identifier: GPL-3.0-or-later
#include "nn/training.hpp"

#include "common/enum_names.hpp"

namespace hydrocast::nn {

namespace {
constexpr EnumNames<StopReason, 7> kStopReasonNames{{{{StopReason::Goal, "goal"},
                                                      {StopReason::MaxIterations, "max_iterations"},
                                                      {StopReason::ValidationStop, "validation_stop"},
                                                      {StopReason::MinGradient, "min_gradient"},
                                                      {StopReason::MuMax, "mu_max"},
                                                      {StopReason::NonFinite, "non_finite"},
                                                      {StopReason::Cancelled, "cancelled"}}}};
}  // namespace

std::string_view to_string(StopReason r) { return kStopReasonNames.name(r); }

}  // namespace hydrocast::nn
