// SPDX-License-Identifier: GPL-3.0-or-later
#include "nn/model_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "nn/errors.hpp"

namespace hydrocast::nn {
namespace {

using nlohmann::json;

const json& need(const json& obj, const std::string& key, const std::string& path) {
  if (!obj.is_object()) throw ModelError((path.empty() ? std::string("document") : path) + ": not an object");
  if (!obj.contains(key)) throw ModelError(path + (path.empty() ? "" : ".") + key + ": missing key");
  return obj.at(key);
}

int positive_int(const json& v, const std::string& path) {
  if (!v.is_number_integer() || v.get<long long>() <= 0 || v.get<long long>() > 1'000'000) {
    throw ModelError(path + ": expected a positive integer");
  }
  return static_cast<int>(v.get<long long>());
}

double finite(const json& v, const std::string& path) {
  if (!v.is_number()) throw ModelError(path + ": not a finite number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw ModelError(path + ": not a finite number");
  return d;
}

const json& array_of(const json& v, std::size_t n, const std::string& path, const char* what) {
  if (!v.is_array()) throw ModelError(path + ": not an array");
  if (v.size() != n) {
    throw ModelError(path + ": expected " + std::to_string(n) + " " + what + ", got " +
                     std::to_string(v.size()));
  }
  return v;
}

}  // namespace

json to_json(const Mlp& net) {
  json layers = json::array();
  for (int l = 0; l < net.layer_count(); ++l) {
    const auto w = net.weights(l);
    const auto b = net.bias(l);
    json rows = json::array();
    for (Eigen::Index i = 0; i < w.rows(); ++i) {
      json row = json::array();
      for (Eigen::Index j = 0; j < w.cols(); ++j) row.push_back(w(i, j));
      rows.push_back(std::move(row));
    }
    json bias = json::array();
    for (Eigen::Index i = 0; i < b.size(); ++i) bias.push_back(b[i]);
    layers.push_back({{"weights", std::move(rows)}, {"bias", std::move(bias)}});
  }
  return {{"format", "hydrocast.mlp"},
          {"version", 1},
          {"inputs", net.inputs()},
          {"hidden", net.hidden()},
          {"outputs", net.outputs()},
          {"hidden_activation", "sigmoid"},
          {"output_activation", std::string(to_string(net.output_activation()))},
          {"dropout", net.dropout_rates()},
          {"layers", std::move(layers)}};
}

Mlp mlp_from_json(const json& j) {
  const json& format = need(j, "format", "");
  if (!format.is_string() || format.get<std::string>() != "hydrocast.mlp") {
    throw ModelError("format: expected \"hydrocast.mlp\"");
  }
  const json& version = need(j, "version", "");
  if (!version.is_number_integer() || version.get<long long>() != 1) {
    throw ModelError("version: unsupported (this build reads version 1)");
  }
  const int inputs = positive_int(need(j, "inputs", ""), "inputs");
  const int outputs = positive_int(need(j, "outputs", ""), "outputs");
  const json& hidden_j = need(j, "hidden", "");
  if (!hidden_j.is_array()) throw ModelError("hidden: not an array");
  std::vector<int> hidden;
  for (std::size_t h = 0; h < hidden_j.size(); ++h) {
    hidden.push_back(positive_int(hidden_j[h], "hidden[" + std::to_string(h) + "]"));
  }
  const json& ha = need(j, "hidden_activation", "");
  if (!ha.is_string() || ha.get<std::string>() != "sigmoid") {
    throw ModelError("hidden_activation: expected \"sigmoid\"");
  }
  const json& oa = need(j, "output_activation", "");
  OutputActivation out;
  if (oa.is_string() && oa.get<std::string>() == "linear") {
    out = OutputActivation::Linear;
  } else if (oa.is_string() && oa.get<std::string>() == "sigmoid") {
    out = OutputActivation::Sigmoid;
  } else {
    throw ModelError("output_activation: expected \"linear\" or \"sigmoid\"");
  }
  Mlp net(inputs, hidden, outputs, out);

  const json& dropout =
      array_of(need(j, "dropout", ""), hidden.size(), "dropout", "rates (one per hidden layer)");
  for (std::size_t h = 0; h < hidden.size(); ++h) {
    const std::string path = "dropout[" + std::to_string(h) + "]";
    const double p = finite(dropout[h], path);
    if (!(p >= 0.0 && p < 1.0)) throw ModelError(path + ": rate must be in [0, 1)");
    net.set_dropout(static_cast<int>(h), p);
  }

  const json& layers =
      array_of(need(j, "layers", ""), static_cast<std::size_t>(net.layer_count()), "layers", "layers");
  for (int l = 0; l < net.layer_count(); ++l) {
    const std::string lp = "layers[" + std::to_string(l) + "]";
    const json& layer = layers[static_cast<std::size_t>(l)];
    auto w = net.weights(l);
    auto b = net.bias(l);
    const json& rows = array_of(need(layer, "weights", lp), static_cast<std::size_t>(w.rows()),
                                lp + ".weights", "rows (one per unit)");
    for (Eigen::Index i = 0; i < w.rows(); ++i) {
      const std::string rp = lp + ".weights[" + std::to_string(i) + "]";
      const json& row = array_of(rows[static_cast<std::size_t>(i)], static_cast<std::size_t>(w.cols()), rp,
                                 "numbers (one per input)");
      for (Eigen::Index c = 0; c < w.cols(); ++c) {
        w(i, c) = finite(row[static_cast<std::size_t>(c)], rp + "[" + std::to_string(c) + "]");
      }
    }
    const json& bias = array_of(need(layer, "bias", lp), static_cast<std::size_t>(b.size()), lp + ".bias",
                                "numbers (one per unit)");
    for (Eigen::Index i = 0; i < b.size(); ++i) {
      b[i] = finite(bias[static_cast<std::size_t>(i)], lp + ".bias[" + std::to_string(i) + "]");
    }
  }
  return net;
}

}  // namespace hydrocast::nn
