#include "nn/training.hpp"

namespace hydrocast::nn {

std::string_view to_string(StopReason r) {
  switch (r) {
    case StopReason::Goal:
      return "goal";
    case StopReason::MaxIterations:
      return "max_iterations";
    case StopReason::ValidationStop:
      return "validation_stop";
    case StopReason::MinGradient:
      return "min_gradient";
    case StopReason::MuMax:
      return "mu_max";
    case StopReason::NonFinite:
      return "non_finite";
    case StopReason::Cancelled:
      return "cancelled";
  }
  return "?";
}

}  // namespace hydrocast::nn
