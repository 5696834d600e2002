// SPDX-License-Identifier: GPL-3.0-or-later
// Mlp JSON: bit-exact round trip, errors that name the field.
#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>

#include "nn/errors.hpp"
#include "nn/model_json.hpp"

namespace hydrocast::nn {
namespace {

Mlp sample_net() {
  Mlp net(6, {9, 10}, 5, OutputActivation::Sigmoid);
  net.initialise(InitScheme::Xavier, 2025);
  net.parameters()[0] = 0.1 + 0.2;
  net.parameters()[1] = -1e-300;
  net.parameters()[2] = 5e-324;  // smallest subnormal
  net.set_dropout(0, 0.2);
  net.set_dropout(1, 0.1);
  return net;
}

std::string error_of(const nlohmann::json& j) {
  try {
    mlp_from_json(j);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ModelJson, RoundTripIsBitExact) {
  const Mlp net = sample_net();
  const std::string text = to_json(net).dump();
  const Mlp back = mlp_from_json(nlohmann::json::parse(text));
  ASSERT_EQ(back.parameter_count(), net.parameter_count());
  EXPECT_EQ(std::memcmp(back.parameters().data(), net.parameters().data(),
                        sizeof(double) * static_cast<std::size_t>(net.parameter_count())),
            0);
  EXPECT_TRUE(back == net);
  EXPECT_EQ(back.hidden(), net.hidden());
  EXPECT_EQ(back.output_activation(), OutputActivation::Sigmoid);
  EXPECT_EQ(back.dropout(0), 0.2);
  // A second round trip gives the same text.
  EXPECT_EQ(to_json(back).dump(), text);
}

TEST(ModelJson, WeightsAreRowsPerUnit) {
  Mlp net(2, {3}, 1);
  net.parameters().setLinSpaced(net.parameter_count(), 1.0, double(net.parameter_count()));
  const nlohmann::json j = to_json(net);
  ASSERT_EQ(j["layers"][0]["weights"].size(), 3u);
  ASSERT_EQ(j["layers"][0]["weights"][0].size(), 2u);
  EXPECT_EQ(j["layers"][0]["weights"][1][1].get<double>(), net.weights(0)(1, 1));
  EXPECT_EQ(j["layers"][1]["bias"][0].get<double>(), net.bias(1)(0));
}

TEST(ModelJson, ErrorsNameTheField) {
  const nlohmann::json good = to_json(sample_net());

  nlohmann::json j = good;
  j.erase("inputs");
  EXPECT_EQ(error_of(j).rfind("inputs: missing key", 0), 0u) << error_of(j);

  j = good;
  j["layers"][1]["weights"][3].erase(0);
  EXPECT_EQ(error_of(j).rfind("layers[1].weights[3]: expected 9", 0), 0u) << error_of(j);

  j = good;
  j["layers"][0]["weights"].erase(0);
  EXPECT_EQ(error_of(j).rfind("layers[0].weights: expected 9 rows", 0), 0u) << error_of(j);

  j = good;
  j["layers"][2]["bias"][4] = nullptr;  // how a NaN comes out of a JSON writer
  EXPECT_EQ(error_of(j).rfind("layers[2].bias[4]: not a finite number", 0), 0u) << error_of(j);

  j = good;
  j["layers"][0]["weights"][2][5] = "0.5";
  EXPECT_EQ(error_of(j).rfind("layers[0].weights[2][5]: not a finite number", 0), 0u) << error_of(j);

  j = good;
  j["layers"][2].erase("bias");
  EXPECT_EQ(error_of(j).rfind("layers[2].bias: missing key", 0), 0u) << error_of(j);

  j = good;
  j["hidden"][1] = 11;  // shape no longer matches the stored weights
  EXPECT_EQ(error_of(j).rfind("layers[1].weights: expected 11 rows", 0), 0u) << error_of(j);

  j = good;
  j["layers"].erase(2);
  EXPECT_EQ(error_of(j).rfind("layers: expected 3 layers", 0), 0u) << error_of(j);

  j = good;
  j["output_activation"] = "tanh";
  EXPECT_EQ(error_of(j).rfind("output_activation:", 0), 0u) << error_of(j);

  j = good;
  j["dropout"][0] = 1.5;
  EXPECT_EQ(error_of(j).rfind("dropout[0]:", 0), 0u) << error_of(j);

  j = good;
  j["outputs"] = -1;
  EXPECT_EQ(error_of(j).rfind("outputs:", 0), 0u) << error_of(j);

  EXPECT_EQ(error_of(nlohmann::json::array()).rfind("document: not an object", 0), 0u);
  EXPECT_EQ(error_of(good), "no error");
}

}  // namespace
}  // namespace hydrocast::nn
