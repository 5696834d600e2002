// SPDX-License-Identifier: GPL-3.0-or-later
#include "predict/reference.hpp"

namespace hydrocast::predict {

Eigen::VectorXd predict_scaled(const ScaledNet& s, const Eigen::Ref<const Eigen::VectorXd>& raw_inputs) {
  Eigen::MatrixXd x = raw_inputs;
  s.in.transform_in_place(x);
  Eigen::MatrixXd y = s.net.forward_one(x.col(0));
  Eigen::VectorXd out = s.out.inverse_transform(y).col(0);
  if (s.residual_input >= 0) out(0) += raw_inputs(s.residual_input);
  if (s.slope_input >= 0) out(0) += s.slope_gain * raw_inputs(s.slope_input);
  if (s.residual_all)
    for (Eigen::Index k = 0; k < out.size(); ++k) out(k) += raw_inputs(k);
  return out;
}

Eigen::VectorXd stage1_inputs(const Features& f, double window) {
  Eigen::VectorXd v(kStage1Inputs);
  v << f.pn, f.temp, f.pn - f.pr, f.dx, window;
  return v;
}

Eigen::VectorXd stage2_inputs(const Features& f, double qs0, double horizon) {
  Eigen::VectorXd v(kStage2Inputs);
  v << f.pn, f.pr, f.pn - f.pr, f.temp, qs0, horizon;
  return v;
}

Eigen::VectorXd stage3_inputs(const Features& f, const std::array<double, 5>& s, double horizon) {
  Eigen::VectorXd v(kStage3Inputs);
  v << s[0], s[1], s[2], s[3], s[4], s[0] - f.pn, f.x, horizon;
  return v;
}

Eigen::VectorXd single_inputs(const Features& f, double horizon, bool with_flow) {
  Eigen::VectorXd v(with_flow ? kSingleInputs : kSingleInputsNoFlow);
  if (with_flow)
    v << f.pn, f.pr, f.pn - f.pr, f.temp, f.qs, f.dx, f.x, horizon;
  else
    v << f.pn, f.pr, f.pn - f.pr, f.temp, f.dx, f.x, horizon;
  return v;
}

CascadeTrace trace_cascade(const Cascade& c, const Features& f, double horizon, double window) {
  CascadeTrace t;
  t.qs0 = predict_scaled(c.stage1, stage1_inputs(f, window))(0);
  const Eigen::VectorXd s = predict_scaled(c.stage2, stage2_inputs(f, t.qs0, horizon));
  for (int k = 0; k < 5; ++k) t.state1[static_cast<std::size_t>(k)] = s(k);
  t.x1 = predict_scaled(c.stage3, stage3_inputs(f, t.state1, horizon))(0);
  if (c.stage3_dx_gain != 0.0) t.x1 += c.stage3_dx_gain * f.dx;
  return t;
}

double predict_cascade(const Cascade& c, const Features& f, double horizon, double window) {
  return trace_cascade(c, f, horizon, window).x1;
}

double predict_single(const ScaledNet& net, const Features& f, double horizon) {
  return predict_scaled(net, single_inputs(f, horizon, net.net.inputs() == kSingleInputs))(0);
}

double predict_ensemble(const Ensemble& e, const Features& f, double horizon, double window) {
  return predict_cascade(e.members[static_cast<std::size_t>(e.rule.regime(f))], f, horizon, window);
}

}  // namespace hydrocast::predict
