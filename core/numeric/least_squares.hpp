// SPDX-License-Identifier: GPL-3.0-or-later
// Linear least squares of HydroCast, written once: min |A w - b| by
// column-pivoting Householder QR (Eigen) on A with its columns scaled to
// unit norm (so that parameters of different units, Pa and m^3/s, are
// conditioned alike), with the NaN policy of numeric/line_fit.hpp: a row
// with a non-finite entry in A or b is left out.
#pragma once

#include <Eigen/Core>

namespace hydrocast::numeric {

struct LinearFit {
  /// The parameters: the solution, a basic one (free parameters 0) when
  /// rank < cols, so check `rank`; NaN without rows.
  Eigen::VectorXd w;
  Eigen::Index rank = 0;  ///< numerical rank of the scaled A
  Eigen::Index rows = 0;  ///< rows used
  bool ok() const { return w.size() > 0 && w.allFinite(); }
};

LinearFit least_squares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b);

}  // namespace hydrocast::numeric
