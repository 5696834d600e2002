// SPDX-License-Identifier: GPL-3.0-or-later
#include "nn/min_max_scaler.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "nn/errors.hpp"

namespace hydrocast::nn {
namespace {

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

bool same_value(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

}  // namespace

MinMaxScaler::MinMaxScaler(Eigen::Index columns, std::vector<std::string> names) {
  if (columns < 0) throw ScalingError("columns: must be >= 0");
  if (!names.empty() && static_cast<Eigen::Index>(names.size()) != columns) {
    throw ScalingError("names: " + std::to_string(names.size()) + " names for " + std::to_string(columns) +
                       " columns");
  }
  cols_.resize(static_cast<std::size_t>(columns));
  for (std::size_t c = 0; c < names.size(); ++c) cols_[c].name = std::move(names[c]);
}

const MinMaxScaler::Column& MinMaxScaler::col(Eigen::Index c) const {
  if (c < 0 || c >= columns()) throw ScalingError("column " + std::to_string(c) + ": no such column");
  return cols_[static_cast<std::size_t>(c)];
}

std::string MinMaxScaler::label(Eigen::Index c) const {
  const std::string& n = col(c).name;
  return "column " + std::to_string(c) + (n.empty() ? std::string() : " ('" + n + "')");
}

void MinMaxScaler::check_rows(Eigen::Index rows) const {
  if (!fitted_) throw ScalingError("scaler: not fitted");
  if (rows != columns()) {
    throw ScalingError("data: expected " + std::to_string(columns()) + " columns (matrix rows), got " +
                       std::to_string(rows));
  }
}

void MinMaxScaler::set_fixed(Eigen::Index c, std::optional<double> value) {
  col(c);
  if (value && !std::isfinite(*value)) throw ScalingError(label(c) + ": fixed value is not finite");
  Column& k = cols_[static_cast<std::size_t>(c)];
  k.fixed = true;
  k.fixed_from_data = !value.has_value();
  k.min = value.value_or(0.0);
  k.max = k.min;
  fitted_ = false;
}

void MinMaxScaler::fit(const Eigen::Ref<const Eigen::MatrixXd>& data) {
  if (data.rows() != columns()) {
    throw ScalingError("data: expected " + std::to_string(columns()) + " columns (matrix rows), got " +
                       std::to_string(data.rows()));
  }
  if (data.cols() == 0) throw ScalingError("data: no samples to fit on");
  std::vector<Column> next = cols_;
  for (Eigen::Index c = 0; c < columns(); ++c) {
    for (Eigen::Index n = 0; n < data.cols(); ++n) {
      if (!std::isfinite(data(c, n))) {
        throw ScalingError(label(c) + ": sample " + std::to_string(n) + " is not finite");
      }
    }
    Column& k = next[static_cast<std::size_t>(c)];
    const double lo = data.row(c).minCoeff();
    const double hi = data.row(c).maxCoeff();
    if (k.fixed) {
      if (k.fixed_from_data) {
        if (lo != hi) {
          throw ScalingError(label(c) + ": declared fixed but varies over the fit data (" + fmt(lo) + " to " +
                             fmt(hi) + ")");
        }
        k.min = k.max = lo;
      } else if (!same_value(lo, k.min) || !same_value(hi, k.min)) {
        throw ScalingError(label(c) + ": fixed at " + fmt(k.min) + " but the fit data range from " + fmt(lo) +
                           " to " + fmt(hi));
      }
      continue;
    }
    if (!(hi > lo)) {
      throw ScalingError(
          label(c) + ": constant (" + fmt(lo) +
          ") over the fit data; declare it fixed or remove it, min-max scaling would divide by zero");
    }
    k.min = lo;
    k.max = hi;
  }
  cols_ = std::move(next);
  fitted_ = true;
}

double MinMaxScaler::transform_value(Eigen::Index c, double x) const {
  const Column& k = col(c);
  if (!fitted_) throw ScalingError("scaler: not fitted");
  if (k.fixed) {
    if (!same_value(x, k.min)) {
      throw ScalingError(label(c) + ": fixed at " + fmt(k.min) +
                         " (the value the model was fitted for), got " + fmt(x));
    }
    return 0.0;
  }
  return (x - k.min) / (k.max - k.min);
}

double MinMaxScaler::inverse_value(Eigen::Index c, double x) const {
  const Column& k = col(c);
  if (!fitted_) throw ScalingError("scaler: not fitted");
  if (k.fixed) return k.min;
  return k.min + x * (k.max - k.min);
}

void MinMaxScaler::transform_in_place(Eigen::MatrixXd& data) const {
  check_rows(data.rows());
  for (Eigen::Index c = 0; c < columns(); ++c) {
    const Column& k = cols_[static_cast<std::size_t>(c)];
    if (k.fixed) {
      for (Eigen::Index n = 0; n < data.cols(); ++n) data(c, n) = transform_value(c, data(c, n));
    } else {
      data.row(c).array() = (data.row(c).array() - k.min) / (k.max - k.min);
    }
  }
}

Eigen::MatrixXd MinMaxScaler::transform(const Eigen::Ref<const Eigen::MatrixXd>& data) const {
  Eigen::MatrixXd out = data;
  transform_in_place(out);
  return out;
}

Eigen::MatrixXd MinMaxScaler::inverse_transform(const Eigen::Ref<const Eigen::MatrixXd>& scaled) const {
  check_rows(scaled.rows());
  Eigen::MatrixXd out(scaled.rows(), scaled.cols());
  for (Eigen::Index c = 0; c < columns(); ++c) {
    const Column& k = cols_[static_cast<std::size_t>(c)];
    if (k.fixed) {
      out.row(c).setConstant(k.min);
    } else {
      out.row(c).array() = k.min + scaled.row(c).array() * (k.max - k.min);
    }
  }
  return out;
}

nlohmann::json MinMaxScaler::to_json() const {
  if (!fitted_) throw ScalingError("scaler: not fitted");
  nlohmann::json cols = nlohmann::json::array();
  for (const Column& k : cols_) {
    nlohmann::json c{{"name", k.name}, {"fixed", k.fixed}};
    if (k.fixed) {
      c["value"] = k.min;
    } else {
      c["min"] = k.min;
      c["max"] = k.max;
    }
    cols.push_back(std::move(c));
  }
  return {{"format", "hydrocast.minmax"}, {"version", 1}, {"columns", std::move(cols)}};
}

MinMaxScaler MinMaxScaler::from_json(const nlohmann::json& j) {
  auto need = [](const nlohmann::json& obj, const char* key,
                 const std::string& path) -> const nlohmann::json& {
    if (!obj.is_object() || !obj.contains(key)) throw ScalingError(path + key + ": missing key");
    return obj.at(key);
  };
  auto number = [&](const nlohmann::json& obj, const char* key, const std::string& path) {
    const nlohmann::json& v = need(obj, key, path);
    if (!v.is_number() || !std::isfinite(v.get<double>())) {
      throw ScalingError(path + key + ": not a finite number");
    }
    return v.get<double>();
  };
  const nlohmann::json& cols = need(j, "columns", "");
  if (!cols.is_array()) throw ScalingError("columns: not an array");
  MinMaxScaler s;
  s.cols_.resize(cols.size());
  for (std::size_t c = 0; c < cols.size(); ++c) {
    const std::string path = "columns[" + std::to_string(c) + "].";
    const nlohmann::json& e = cols[c];
    Column& k = s.cols_[c];
    const nlohmann::json& name = need(e, "name", path);
    if (!name.is_string()) throw ScalingError(path + "name: not a string");
    k.name = name.get<std::string>();
    const nlohmann::json& fixed = need(e, "fixed", path);
    if (!fixed.is_boolean()) throw ScalingError(path + "fixed: not a boolean");
    k.fixed = fixed.get<bool>();
    if (k.fixed) {
      k.min = k.max = number(e, "value", path);
    } else {
      k.min = number(e, "min", path);
      k.max = number(e, "max", path);
      if (!(k.max > k.min)) throw ScalingError(path + "max: must be greater than min");
    }
  }
  s.fitted_ = true;
  return s;
}

bool operator==(const MinMaxScaler& a, const MinMaxScaler& b) {
  return a.fitted_ == b.fitted_ && a.cols_ == b.cols_;
}

}  // namespace hydrocast::nn
