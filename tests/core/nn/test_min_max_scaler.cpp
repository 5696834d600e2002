// SPDX-License-Identifier: GPL-3.0-or-later
// MinMaxScaler: eq. 21 against hand values, constant-column error, fixed
// columns, inverse transform, JSON round trip.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "nn/errors.hpp"
#include "nn/min_max_scaler.hpp"

namespace hydrocast::nn {
namespace {

// Three columns (rows of the matrix) over four samples: pn in MPa, T in degC,
// t1 in s (the horizon, constant by design).
Eigen::MatrixXd table() {
  Eigen::MatrixXd d(3, 4);
  d << 2.0, 4.0, 10.0, 6.0,    //
      30.0, 40.0, 35.0, 50.0,  //
      0.1, 0.1, 0.1, 0.1;
  return d;
}

TEST(MinMaxScaler, HandValues) {
  MinMaxScaler s(3, {"pn", "T", "t1"});
  s.set_fixed(2, 0.1);
  s.fit(table());
  EXPECT_EQ(s.min(0), 2.0);
  EXPECT_EQ(s.max(0), 10.0);
  EXPECT_EQ(s.min(1), 30.0);
  EXPECT_EQ(s.max(1), 50.0);
  const Eigen::MatrixXd y = s.transform(table());
  // pn: (x - 2) / 8;  T: (x - 30) / 20;  t1: fixed, becomes 0.
  const double expected[3][4] = {{0.0, 0.25, 1.0, 0.5}, {0.0, 0.5, 0.25, 1.0}, {0.0, 0.0, 0.0, 0.0}};
  for (int c = 0; c < 3; ++c) {
    for (int n = 0; n < 4; ++n) EXPECT_DOUBLE_EQ(y(c, n), expected[c][n]) << c << "," << n;
  }
  EXPECT_DOUBLE_EQ(s.transform_value(0, 12.0), 1.25);  // outside the fit range: extrapolates
  const Eigen::MatrixXd back = s.inverse_transform(y);
  EXPECT_TRUE(back.isApprox(table(), 1e-15));
  EXPECT_EQ(s.inverse_value(2, 0.7), 0.1);  // fixed column: its value whatever the input
}

TEST(MinMaxScaler, ConstantColumnNotFixedIsAnErrorNamingIt) {
  MinMaxScaler s(3, {"pn", "T", "t1"});
  try {
    s.fit(table());
    FAIL() << "expected ScalingError";
  } catch (const ScalingError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("column 2"), std::string::npos) << msg;
    EXPECT_NE(msg.find("t1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("constant"), std::string::npos) << msg;
  }
  EXPECT_FALSE(s.fitted());
  MinMaxScaler unnamed(3);
  EXPECT_THROW(unnamed.fit(table()), ScalingError);
}

TEST(MinMaxScaler, FixedColumnTakesValueFromDataOrChecksIt) {
  MinMaxScaler s(3, {"pn", "T", "t1"});
  s.set_fixed(2);
  s.fit(table());
  EXPECT_TRUE(s.fixed(2));
  EXPECT_EQ(s.fixed_value(2), 0.1);
  // A different horizon is rejected on transform.
  Eigen::MatrixXd other = table();
  other(2, 1) = 0.2;
  try {
    s.transform(other);
    FAIL() << "expected ScalingError";
  } catch (const ScalingError& e) {
    EXPECT_NE(std::string(e.what()).find("column 2 ('t1')"), std::string::npos) << e.what();
  }
  // Declared value that the fit data contradict.
  MinMaxScaler wrong(3, {"pn", "T", "t1"});
  wrong.set_fixed(2, 0.05);
  EXPECT_THROW(wrong.fit(table()), ScalingError);
  // Declared fixed without value, but the data vary.
  MinMaxScaler varying(3);
  varying.set_fixed(0);
  varying.set_fixed(2);
  EXPECT_THROW(varying.fit(table()), ScalingError);
}

TEST(MinMaxScaler, RejectsNonFiniteAndBadShapes) {
  MinMaxScaler s(3);
  s.set_fixed(2);
  Eigen::MatrixXd d = table();
  d(1, 2) = std::numeric_limits<double>::quiet_NaN();
  try {
    s.fit(d);
    FAIL();
  } catch (const ScalingError& e) {
    EXPECT_NE(std::string(e.what()).find("column 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(s.transform(table()), ScalingError);  // not fitted
  s.fit(table());
  EXPECT_THROW(s.transform(Eigen::MatrixXd::Zero(2, 4)), ScalingError);
  EXPECT_THROW(MinMaxScaler(3, {"a"}), ScalingError);
}

TEST(MinMaxScaler, JsonRoundTripIsExact) {
  MinMaxScaler s(3, {"pn", "T", "t1"});
  s.set_fixed(2);
  Eigen::MatrixXd d = table();
  d(0, 0) = 0.1 + 0.2;  // not exactly representable in short decimal
  d(1, 3) = 1.0 / 3.0 * 150.0;
  s.fit(d);
  const std::string text = s.to_json().dump();
  const MinMaxScaler r = MinMaxScaler::from_json(nlohmann::json::parse(text));
  EXPECT_TRUE(r == s);
  EXPECT_EQ(r.min(0), 0.1 + 0.2);
  EXPECT_EQ(r.name(1), "T");
  EXPECT_TRUE(r.fixed(2));
  const Eigen::MatrixXd a = s.transform(d), b = r.transform(d);
  EXPECT_TRUE((a.array() == b.array()).all());

  nlohmann::json bad = s.to_json();
  bad["columns"][1].erase("max");
  try {
    MinMaxScaler::from_json(bad);
    FAIL();
  } catch (const ScalingError& e) {
    EXPECT_NE(std::string(e.what()).find("columns[1].max"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hydrocast::nn
