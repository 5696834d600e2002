// SPDX-License-Identifier: GPL-3.0-or-later
#include "predict/fann_cascade.hpp"

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef HC_HAVE_FANN
#include <doublefann.h>
#endif

namespace hydrocast::predict {

#ifndef HC_HAVE_FANN

bool fann_available() { return false; }
struct FannCascade::Impl {};
FannCascade::FannCascade(const Model&) { throw std::runtime_error("this build has no libfann"); }
FannCascade::~FannCascade() = default;
double FannCascade::predict(const Features&) { return 0.0; }

#else

bool fann_available() { return true; }

namespace {

struct FannNet {
  fann* ann = nullptr;
  std::vector<double> in_min, in_range, out_min, out_range;
  int residual = -1;
  bool residual_all = false;
  FannNet() = default;
  FannNet(const FannNet&) = delete;
  FannNet& operator=(const FannNet&) = delete;
  ~FannNet() {
    if (ann) fann_destroy(ann);
  }

  void build(const ScaledNet& s) {
    const nn::Mlp& m = s.net;
    std::vector<unsigned> layers{static_cast<unsigned>(m.inputs())};
    for (int h : m.hidden()) layers.push_back(static_cast<unsigned>(h));
    layers.push_back(static_cast<unsigned>(m.outputs()));
    ann = fann_create_standard_array(static_cast<unsigned>(layers.size()), layers.data());
    if (!ann) throw std::runtime_error("fann_create_standard_array failed");
    fann_set_activation_function_hidden(ann, FANN_SIGMOID);
    fann_set_activation_steepness_hidden(ann, 0.5);
    const bool sig = m.output_activation() == nn::OutputActivation::Sigmoid;
    fann_set_activation_function_output(ann, sig ? FANN_SIGMOID : FANN_LINEAR);
    fann_set_activation_steepness_output(ann, sig ? 0.5 : 1.0);
    // FANN numbers neurons layer after layer, each layer ending with its bias
    // neuron; a connection from neuron j of layer l (or its bias) to neuron i
    // of layer l + 1 is W_l(i, j) (or b_l(i)).
    std::vector<unsigned> start;
    unsigned pos = 0;
    for (unsigned n : layers) {
      start.push_back(pos);
      pos += n + 1;
    }
    std::vector<fann_connection> conns(fann_get_total_connections(ann));
    fann_get_connection_array(ann, conns.data());
    for (fann_connection& c : conns) {
      std::size_t l = 0;
      while (l + 1 < start.size() && c.from_neuron >= start[l + 1]) ++l;
      const unsigned j = c.from_neuron - start[l];
      const unsigned i = c.to_neuron - start[l + 1];
      const int li = static_cast<int>(l);
      c.weight = j == layers[l] ? m.bias(li)(i) : m.weights(li)(i, j);
    }
    fann_set_weight_array(ann, conns.data(), static_cast<unsigned>(conns.size()));
    for (Eigen::Index c = 0; c < s.in.columns(); ++c) {
      in_min.push_back(s.in.fixed(c) ? s.in.fixed_value(c) : s.in.min(c));
      in_range.push_back(s.in.fixed(c) ? std::numeric_limits<double>::infinity() : s.in.max(c) - s.in.min(c));
    }
    for (Eigen::Index c = 0; c < s.out.columns(); ++c) {
      out_min.push_back(s.out.min(c));
      out_range.push_back(s.out.max(c) - s.out.min(c));
    }
    residual = s.residual_input;
    residual_all = s.residual_all;
  }

  void run(const double* x, double* y) const {
    double a[64];
    const std::size_t n = in_min.size();
    for (std::size_t i = 0; i < n; ++i) a[i] = (x[i] - in_min[i]) / in_range[i];
    const fann_type* out = fann_run(ann, a);
    for (std::size_t i = 0; i < out_min.size(); ++i) y[i] = out_min[i] + out[i] * out_range[i];
    if (residual >= 0) y[0] += x[residual];
    if (residual_all)
      for (std::size_t i = 0; i < out_min.size(); ++i) y[i] += x[i];
  }
};

struct FannCascadeNets {
  FannNet s1, s2, s3;
  double dx_gain = 0.0;  ///< Cascade::stage3_dx_gain
};

}  // namespace

struct FannCascade::Impl {
  double horizon = 0, window = 0;
  bool ensemble = false;
  int field = 0;
  double th0 = 0, th1 = 0;
  FannCascadeNets nets[4];
};

FannCascade::FannCascade(const Model& m) : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.horizon = m.horizon;
  d.window = m.window;
  d.ensemble = m.has_ensemble;
  auto build = [](FannCascadeNets& n, const Cascade& c) {
    n.s1.build(c.stage1);
    n.s2.build(c.stage2);
    n.s3.build(c.stage3);
    n.dx_gain = c.stage3_dx_gain;
  };
  build(d.nets[0], m.cascade);
  if (d.ensemble) {
    for (int r = 0; r < 3; ++r) build(d.nets[r + 1], m.ensemble.members[static_cast<std::size_t>(r)]);
    const std::string& v = m.ensemble.rule.variable;
    d.field = v == "T" ? 3 : (v == "qs" ? 2 : 0);
    d.th0 = m.ensemble.rule.thresholds[0];
    d.th1 = m.ensemble.rule.thresholds[1];
  }
}

FannCascade::~FannCascade() = default;

double FannCascade::predict(const Features& f) {
  Impl& d = *impl_;
  std::size_t idx = 0;
  if (d.ensemble) {
    const double v[6] = {f.pn, f.pr, f.qs, f.temp, f.x, f.dx};
    const double g = v[d.field];
    idx = 1 + static_cast<std::size_t>(g < d.th0 ? 0 : (g < d.th1 ? 1 : 2));
  }
  const FannCascadeNets& n = d.nets[idx];
  const double dp = f.pn - f.pr;
  const double in1[5] = {f.pn, f.temp, dp, f.dx, d.window};
  double qs = 0;
  n.s1.run(in1, &qs);
  const double in2[6] = {f.pn, f.pr, dp, f.temp, qs, d.horizon};
  double s[5];
  n.s2.run(in2, s);
  const double in3[8] = {s[0], s[1], s[2], s[3], s[4], s[0] - f.pn, f.x, d.horizon};
  double x1 = 0;
  n.s3.run(in3, &x1);
  if (n.dx_gain != 0.0) x1 += n.dx_gain * f.dx;
  return x1;
}

#endif

}  // namespace hydrocast::predict
