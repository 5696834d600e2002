// SPDX-License-Identifier: GPL-3.0-or-later
#include "numeric/least_squares.hpp"

#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace hydrocast::numeric {

LinearFit least_squares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  if (a.rows() != b.size()) throw std::invalid_argument("least_squares: A and b differ in rows");
  LinearFit f;
  f.w = Eigen::VectorXd::Constant(a.cols(), std::numeric_limits<double>::quiet_NaN());
  std::vector<Eigen::Index> keep;
  for (Eigen::Index r = 0; r < a.rows(); ++r)
    if (a.row(r).allFinite() && std::isfinite(b(r))) keep.push_back(r);
  f.rows = static_cast<Eigen::Index>(keep.size());
  if (f.rows == 0 || a.cols() == 0) return f;
  Eigen::MatrixXd m(f.rows, a.cols());
  Eigen::VectorXd y(f.rows);
  for (Eigen::Index k = 0; k < f.rows; ++k) {
    m.row(k) = a.row(keep[static_cast<std::size_t>(k)]);
    y(k) = b(keep[static_cast<std::size_t>(k)]);
  }
  Eigen::VectorXd scale(a.cols());
  for (Eigen::Index c = 0; c < a.cols(); ++c) {
    scale(c) = m.col(c).norm();
    if (!(scale(c) > 0.0)) scale(c) = 1.0;
    m.col(c) /= scale(c);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(m);
  f.rank = qr.rank();
  f.w = qr.solve(y).cwiseQuotient(scale);
  return f;
}

}  // namespace hydrocast::numeric
