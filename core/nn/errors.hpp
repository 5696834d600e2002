// SPDX-License-Identifier: GPL-3.0-or-later
// Exceptions of core/nn. Each message names what is wrong and where (the JSON
// field, the column), so that a user who loads a bad model file or fits a
// scaler on unsuitable data can act on it.
#pragma once

#include <stdexcept>
#include <string>

namespace hydrocast::nn {

/// A network cannot be built or loaded: bad shape, missing key, non-finite
/// number. The message starts with the path of the offending field, for
/// example "layers[1].weights[3][0]: not a finite number".
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Min-max scaling cannot be fitted or applied: a constant column that is not
/// declared fixed, a non-finite value, a fixed column fed a different value.
/// The message names the column by index and, when known, by name.
class ScalingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A trainer was given inconsistent data or settings (sizes, rates).
class TrainingError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace hydrocast::nn
