// SPDX-License-Identifier: GPL-3.0-or-later
// Min-max normalisation of the paper's eq. 21, x' = (x - min) / (max - min),
// with min and max fitted on the training data only.
//
// Data layout as in mlp.hpp: features x samples, so table column c is matrix
// row c. A column that is constant by design (the prediction horizon t1, the
// window dt) is declared fixed: its value is recorded, it is transformed to
// the constant 0 (never divided by its zero range), and transforming or
// fitting a different value in it is a ScalingError, so a model trained for
// one horizon rejects another. A column that is not declared fixed and is
// constant over the fit data is a ScalingError naming the column.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

namespace hydrocast::nn {

class MinMaxScaler {
 public:
  MinMaxScaler() = default;
  /// `names` is empty or has one name per column (used in error messages
  /// and stored in the JSON).
  explicit MinMaxScaler(Eigen::Index columns, std::vector<std::string> names = {});

  /// Declares column `c` fixed. Without a value, fit() records the column's
  /// (necessarily constant) value from the data.
  void set_fixed(Eigen::Index c, std::optional<double> value = std::nullopt);

  /// Fits min and max of every column that is not fixed. Throws ScalingError
  /// on a non-finite value, an empty data set, a constant column not
  /// declared fixed, or a fixed column whose data differs from its value.
  void fit(const Eigen::Ref<const Eigen::MatrixXd>& data);

  bool fitted() const { return fitted_; }
  Eigen::Index columns() const { return static_cast<Eigen::Index>(cols_.size()); }
  double min(Eigen::Index c) const { return col(c).min; }
  double max(Eigen::Index c) const { return col(c).max; }
  bool fixed(Eigen::Index c) const { return col(c).fixed; }
  /// The recorded value of a fixed column.
  double fixed_value(Eigen::Index c) const { return col(c).min; }
  const std::string& name(Eigen::Index c) const { return col(c).name; }

  /// (x - min) / (max - min) per column; fixed columns become 0 after
  /// checking the value (relative tolerance 1e-9). Non-finite values are
  /// passed through in scaled columns.
  Eigen::MatrixXd transform(const Eigen::Ref<const Eigen::MatrixXd>& data) const;
  void transform_in_place(Eigen::MatrixXd& data) const;
  /// min + x' (max - min); fixed columns get their recorded value.
  Eigen::MatrixXd inverse_transform(const Eigen::Ref<const Eigen::MatrixXd>& scaled) const;
  double transform_value(Eigen::Index c, double x) const;
  double inverse_value(Eigen::Index c, double x) const;

  nlohmann::json to_json() const;
  /// Throws ScalingError naming the field on a malformed document.
  static MinMaxScaler from_json(const nlohmann::json& j);

  friend bool operator==(const MinMaxScaler& a, const MinMaxScaler& b);

 private:
  struct Column {
    std::string name;
    bool fixed = false;
    bool fixed_from_data = false;  // value taken by fit()
    double min = 0.0;              // the value, for a fixed column
    double max = 1.0;
    bool operator==(const Column& o) const {
      return name == o.name && fixed == o.fixed && min == o.min && max == o.max;
    }
  };
  const Column& col(Eigen::Index c) const;
  std::string label(Eigen::Index c) const;
  void check_rows(Eigen::Index rows) const;

  std::vector<Column> cols_;
  bool fitted_ = false;
};

}  // namespace hydrocast::nn
