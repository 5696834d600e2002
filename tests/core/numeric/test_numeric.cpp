// SPDX-License-Identifier: GPL-3.0-or-later
// The shared least-squares fits against analytic lines and planted solutions,
// with the one NaN policy (non-finite points left out) and far-from-origin
// data; the enum name tables round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "common/enum_names.hpp"
#include "numeric/least_squares.hpp"
#include "numeric/line_fit.hpp"

using namespace hydrocast::numeric;

TEST(LineFit, RecoversALineAndLeavesOutNonFinitePoints) {
  std::vector<double> x, y;
  for (int i = 0; i < 20; ++i) {
    x.push_back(0.5 * i);
    y.push_back(3.0 - 2.0 * 0.5 * i + (i % 2 ? 1e-3 : -1e-3));  // alternating residual, mean 0
  }
  x[4] = NAN;
  y[7] = INFINITY;
  const LineFit f = fit_line(x, y);
  EXPECT_EQ(f.n, 18u);
  // the remaining 18 points: the alternating residuals nearly cancel
  EXPECT_NEAR(f.slope, -2.0, 1e-3);
  EXPECT_NEAR(f.at(0.0), 3.0, 2e-3);
  // without the noise, exact to rounding
  std::vector<double> y2;
  for (int i = 0; i < 20; ++i) y2.push_back(3.0 - 2.0 * 0.5 * i);
  const LineFit g = fit_line(x, y2);
  EXPECT_NEAR(g.slope, -2.0, 1e-14);
  EXPECT_NEAR(g.intercept, 3.0, 1e-13);
}

TEST(LineFit, NoLineFromTooFewPointsOrOneAbscissa) {
  EXPECT_FALSE(fit_line(std::vector<double>{1.0}).ok());
  EXPECT_FALSE(fit_line(std::vector<double>{}).ok());
  const std::vector<double> same = {2.0, 2.0, 2.0}, y = {1.0, 2.0, 3.0};
  const LineFit f = fit_line(same, y);
  EXPECT_FALSE(f.ok());
  EXPECT_EQ(f.n, 3u);
  EXPECT_FALSE(fit_line(std::vector<double>{NAN, 1.0, NAN}).ok());
}

TEST(LineFit, AMicrometreMotionAt200MillimetresKeepsItsDigits) {
  // x = 0.2 m + 1 um/sample: uncentred sums (n sum xy - sum x sum y) cancel
  // about 10 digits here; the centred ones keep the slope to 1e-9 relative
  std::vector<double> y;
  for (int i = 0; i < 1000; ++i) y.push_back(0.2 + 1e-6 * i);
  const LineFit f = fit_line(y);
  EXPECT_NEAR(f.slope, 1e-6, 1e-15);
  EXPECT_NEAR(f.intercept, 0.2, 1e-14);
}

TEST(LeastSquares, RecoversPlantedParametersOfDisparateScale) {
  // columns in Pa-like and m^3/s-like units, 11 orders apart
  const int n = 50;
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd b(n);
  const Eigen::Vector3d w(2.5e-12, -4.0e3, 0.75);
  for (int i = 0; i < n; ++i) {
    a(i, 0) = 1e6 * (1.0 + std::sin(i * 0.7));
    a(i, 1) = 1e-5 * (1.0 + std::cos(i * 1.3));
    a(i, 2) = 1.0;
    b(i) = a.row(i).dot(w);
  }
  a(3, 1) = NAN;  // a row with a non-finite entry is left out
  b(9) = NAN;
  const LinearFit f = least_squares(a, b);
  EXPECT_EQ(f.rows, n - 2);
  EXPECT_EQ(f.rank, 3);
  ASSERT_TRUE(f.ok());
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(f.w(k), w(k), 1e-9 * std::abs(w(k))) << k;
  // two equal columns: rank 1, reported
  Eigen::MatrixXd d(n, 2);
  d.col(0) = a.col(2);
  d.col(1) = a.col(2);
  EXPECT_EQ(least_squares(d, b).rank, 1);  // one independent column
  EXPECT_FALSE(least_squares(Eigen::MatrixXd(0, 2), Eigen::VectorXd(0)).ok());
  EXPECT_THROW(least_squares(a, Eigen::VectorXd(3)), std::invalid_argument);
}

namespace {
enum class Colour { red, green, blue };
constexpr hydrocast::EnumNames<Colour, 3> kColours{
    {{{Colour::red, "red"}, {Colour::green, "green"}, {Colour::blue, "blue"}}}};
}  // namespace

TEST(EnumNames, NamesParseBackAndErrorsListTheNames) {
  for (Colour c : {Colour::red, Colour::green, Colour::blue})
    EXPECT_EQ(kColours.parse<std::invalid_argument>(kColours.name(c), "colour"), c);
  static_assert(kColours.name(Colour::blue) == "blue");
  EXPECT_FALSE(kColours.find("mauve").has_value());
  try {
    kColours.parse<std::invalid_argument>("mauve", "colour");
    FAIL() << "parsed mauve";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown colour 'mauve' (red, green, blue)");
  }
}
