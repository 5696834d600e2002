// SPDX-License-Identifier: GPL-3.0-or-later
#include "predict/export.hpp"

#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "predict/model_file.hpp"

namespace hydrocast::predict {
namespace {

namespace fs = std::filesystem;

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write '" + p.string() + "'");
  out << text;
  if (!out) throw std::runtime_error("write to '" + p.string() + "' failed");
}

struct NamedNet {
  std::string name;
  const ScaledNet* net;
  const Cascade* cascade = nullptr;  ///< the cascade whose stage 3 this is (its kinematic base)
};

std::vector<NamedNet> all_nets(const Model& m) {
  std::vector<NamedNet> v;
  auto add_cascade = [&](const std::string& prefix, const Cascade& c) {
    v.push_back({prefix + "stage1", &c.stage1});
    v.push_back({prefix + "stage2", &c.stage2});
    v.push_back({prefix + "stage3", &c.stage3, &c});
  };
  add_cascade("cascade.", m.cascade);
  if (m.has_ensemble) {
    const char* names[3] = {"ensemble.low.", "ensemble.mid.", "ensemble.high."};
    for (std::size_t r = 0; r < 3; ++r) add_cascade(names[r], m.ensemble.members[r]);
  }
  if (m.has_single_bp) v.push_back({"single_bp", &m.single_bp});
  return v;
}

void prepare(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) throw std::runtime_error("cannot create directory '" + dir.string() + "'");
}

}  // namespace

std::vector<fs::path> export_json(const Model& m, const fs::path& dir) {
  prepare(dir);
  const fs::path p = dir / "model.json";
  save_model(m, p.string());
  return {p};
}

std::vector<fs::path> export_csv(const Model& m, const fs::path& dir) {
  prepare(dir);
  std::ostringstream w, s, meta;
  w << "network,layer,unit,input,kind,value\n";
  s << "network,side,column,name,fixed,min,max\n";
  for (const NamedNet& n : all_nets(m)) {
    const nn::Mlp& net = n.net->net;
    for (int l = 0; l < net.layer_count(); ++l) {
      const auto W = net.weights(l);
      const auto b = net.bias(l);
      for (Eigen::Index i = 0; i < W.rows(); ++i) {
        for (Eigen::Index j = 0; j < W.cols(); ++j) {
          w << n.name << ',' << l << ',' << i << ',' << j << ",weight," << num(W(i, j)) << '\n';
        }
        w << n.name << ',' << l << ',' << i << ",,bias," << num(b[i]) << '\n';
      }
    }
    auto scaler = [&](const char* side, const nn::MinMaxScaler& sc) {
      for (Eigen::Index c = 0; c < sc.columns(); ++c) {
        s << n.name << ',' << side << ',' << c << ',' << sc.name(c) << ',' << (sc.fixed(c) ? 1 : 0) << ','
          << num(sc.fixed(c) ? sc.fixed_value(c) : sc.min(c)) << ','
          << num(sc.fixed(c) ? sc.fixed_value(c) : sc.max(c)) << '\n';
      }
    };
    scaler("in", n.net->in);
    scaler("out", n.net->out);
  }
  meta << "key,value\n";
  meta << "format_version," << kModelFormatVersion << '\n';
  meta << "horizon_s," << num(m.horizon) << '\n' << "window_s," << num(m.window) << '\n';
  meta << "stride_s," << num(m.stride) << '\n' << "sample_period_s," << num(m.sample_period) << '\n';
  meta << "rig_id," << m.rig.id << '\n' << "rig_bore_m," << num(m.rig.bore) << '\n';
  meta << "rig_rod_m," << num(m.rig.rod) << '\n' << "rig_stroke_m," << num(m.rig.stroke) << '\n';
  for (const NamedNet& n : all_nets(m)) {
    meta << n.name << ".activation,hidden sigmoid output "
         << (n.net->net.output_activation() == nn::OutputActivation::Sigmoid ? "sigmoid" : "linear") << '\n';
    meta << n.name << ".residual_input," << n.net->residual_input << '\n';
    meta << n.name << ".residual_all," << (n.net->residual_all ? 1 : 0) << '\n';
    if (n.net->slope_input >= 0)
      meta << n.name << ".residual_slope_input," << n.net->slope_input << '\n'
           << n.name << ".residual_slope_gain," << num(n.net->slope_gain) << '\n';
    if (n.cascade && n.cascade->stage3_dx_gain != 0.0)
      meta << n.name << ".residual_dx_gain," << num(n.cascade->stage3_dx_gain) << '\n';
  }
  if (m.has_ensemble) {
    meta << "gating_variable," << m.ensemble.rule.variable << '\n';
    meta << "gating_threshold_low_mid," << num(m.ensemble.rule.thresholds[0]) << '\n';
    meta << "gating_threshold_mid_high," << num(m.ensemble.rule.thresholds[1]) << '\n';
  }
  for (std::size_t i = 0; i < m.envelope.names.size(); ++i) {
    meta << "envelope." << m.envelope.names[i] << ".lo," << num(m.envelope.lo[i]) << '\n';
    meta << "envelope." << m.envelope.names[i] << ".hi," << num(m.envelope.hi[i]) << '\n';
  }
  const fs::path pw = dir / "weights.csv", ps = dir / "scalers.csv", pm = dir / "model.csv";
  write_file(pw, w.str());
  write_file(ps, s.str());
  write_file(pm, meta.str());
  return {pw, ps, pm};
}

namespace {

bool c_identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

std::string c_array(const std::string& type_name, const std::vector<double>& v) {
  std::ostringstream o;
  o << "static const double " << type_name << "[" << std::max<std::size_t>(v.size(), 1) << "] = {";
  for (std::size_t i = 0; i < v.size(); ++i) o << (i ? ", " : "") << (i % 6 == 0 ? "\n  " : "") << num(v[i]);
  if (v.empty()) o << "0";
  o << "};\n";
  return o.str();
}

// One network as C arrays plus a descriptor.
std::string c_net(const std::string& id, const ScaledNet& s, const std::string& p) {
  const nn::Mlp& m = s.net;
  std::ostringstream o;
  std::vector<double> w, b, imin, irange, ifixed, omin, orange;
  std::vector<int> sizes{m.inputs()};
  for (int h : m.hidden()) sizes.push_back(h);
  sizes.push_back(m.outputs());
  for (int l = 0; l < m.layer_count(); ++l) {
    const auto W = m.weights(l);
    const auto B = m.bias(l);
    for (Eigen::Index i = 0; i < W.rows(); ++i) {
      for (Eigen::Index j = 0; j < W.cols(); ++j) w.push_back(W(i, j));  // row-major
      b.push_back(B[i]);
    }
  }
  for (Eigen::Index c = 0; c < s.in.columns(); ++c) {
    ifixed.push_back(s.in.fixed(c) ? 1 : 0);
    imin.push_back(s.in.fixed(c) ? s.in.fixed_value(c) : s.in.min(c));
    irange.push_back(s.in.fixed(c) ? 1.0 : s.in.max(c) - s.in.min(c));
  }
  for (Eigen::Index c = 0; c < s.out.columns(); ++c) {
    omin.push_back(s.out.min(c));
    orange.push_back(s.out.max(c) - s.out.min(c));
  }
  o << "/* " << id << " */\n";
  o << c_array(id + "_w", w) << c_array(id + "_b", b) << c_array(id + "_in_min", imin)
    << c_array(id + "_in_range", irange) << c_array(id + "_in_fixed", ifixed)
    << c_array(id + "_out_min", omin) << c_array(id + "_out_range", orange);
  o << "static const int " << id << "_sizes[" << sizes.size() << "] = {";
  for (std::size_t i = 0; i < sizes.size(); ++i) o << (i ? ", " : "") << sizes[i];
  o << "};\n";
  o << "static const struct " << p << "_net " << id << " = {" << m.layer_count() << ", " << id << "_sizes, "
    << (m.output_activation() == nn::OutputActivation::Sigmoid ? 1 : 0) << ", " << s.residual_input << ", "
    << (s.residual_all ? 1 : 0) << ", " << id << "_w, " << id << "_b, " << id << "_in_min, " << id
    << "_in_range, " << id << "_in_fixed, " << id << "_out_min, " << id << "_out_range};\n\n";
  return o.str();
}

}  // namespace

std::vector<fs::path> export_c(const Model& m, const fs::path& dir, const std::string& p) {
  if (!c_identifier(p)) throw std::invalid_argument("export name '" + p + "' is not a C identifier");
  prepare(dir);
  std::string P = p;
  for (char& c : P) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  int max_units = 8;
  for (const NamedNet& n : all_nets(m)) {
    for (int h : n.net->net.hidden()) max_units = std::max(max_units, h);
  }
  std::ostringstream h;
  h << "/* HydroCast model export: the three-stage cascade";
  if (m.has_ensemble) h << " with its regime ensemble";
  h << ",\n * predicting the piston displacement " << num(m.horizon) << " s ahead.\n"
    << " * Rig " << m.rig.id << ": bore " << num(m.rig.bore) << " m, rod " << num(m.rig.rod) << " m, stroke "
    << num(m.rig.stroke) << " m.\n"
    << " * C99, no dependency beyond the C standard library (<math.h>: link with -lm).\n"
    << " * Units: SI (Pa, m^3/s, degC, m). dx = x(t0) - x(t0 - " << P << "_WINDOW_S). */\n"
    << "#ifndef " << P << "_H\n#define " << P << "_H\n\n"
    << "#define " << P << "_HORIZON_S " << num(m.horizon) << "\n"
    << "#define " << P << "_WINDOW_S " << num(m.window) << "\n"
    << "#define " << P << "_ENVELOPE_INPUTS 6 /* pn, pr, qs, T, x, dx: bit i of out_of_envelope */\n\n"
    << "struct " << p << "_features {\n  double pn, pr, qs, temp, x, dx;\n};\n\n"
    << "struct " << p << "_prediction {\n"
    << "  double x1;       /* displacement one horizon ahead [m] */\n"
    << "  double qs;       /* stage 1: estimated flow at t0 [m^3/s] */\n"
    << "  double state[5]; /* stage 2: pn1, pr1, dp1, T1, Qs1 */\n"
    << "  int regime;      /* ensemble member used: 0 low, 1 mid, 2 high; -1 without ensemble */\n"
    << "  unsigned out_of_envelope; /* bit i: input i outside the training range */\n"
    << "};\n\n"
    << "void " << p << "_predict(const struct " << p << "_features* f, struct " << p
    << "_prediction* out);\n\n"
    << "#endif\n";

  std::ostringstream c;
  c << "/* HydroCast model export, see " << p << ".h. Generated; do not edit. */\n"
    << "#include \"" << p << ".h\"\n\n#include <math.h>\n\n"
    << "#define MAX_UNITS " << max_units << "\n\n"
    << "struct " << p << "_net {\n  int layers;\n  const int* sizes; /* inputs, hidden..., outputs */\n"
    << "  int sigmoid_output;\n  int residual_input; /* >= 0: raw input added to output 0 */\n"
    << "  int residual_all; /* 1: raw input i added to output i */\n"
    << "  const double* w; /* layer after layer, row-major (unit by unit) */\n  const double* b;\n"
    << "  const double* in_min;\n  const double* in_range;\n  const double* in_fixed;\n"
    << "  const double* out_min;\n  const double* out_range;\n};\n\n";
  auto cascade = [&](const std::string& id, const Cascade& k) {
    c << c_net(id + "_s1", k.stage1, p) << c_net(id + "_s2", k.stage2, p) << c_net(id + "_s3", k.stage3, p);
  };
  if (!m.has_ensemble) cascade("cascade", m.cascade);  // with an ensemble, only the members are used
  if (m.has_ensemble) {
    cascade("member0", m.ensemble.members[0]);
    cascade("member1", m.ensemble.members[1]);
    cascade("member2", m.ensemble.members[2]);
  }
  std::vector<double> lo(6, 0.0), hi(6, 0.0), present(6, 0.0);
  const char* fields[6] = {"pn", "pr", "qs", "T", "x", "dx"};
  for (std::size_t i = 0; i < m.envelope.names.size(); ++i) {
    std::string n = m.envelope.names[i];
    if (n == "Qs") n = "qs";
    if (n == "temp") n = "T";
    if (n == "x0") n = "x";
    for (std::size_t k = 0; k < 6; ++k) {
      if (n == fields[k]) {
        lo[k] = m.envelope.lo[i];
        hi[k] = m.envelope.hi[i];
        present[k] = 1;
      }
    }
  }
  c << c_array("env_lo", lo) << c_array("env_hi", hi) << c_array("env_present", present) << "\n";
  c << "static void run_net(const struct " << p << "_net* n, const double* x, double* y) {\n"
    << "  double a[MAX_UNITS], z[MAX_UNITS];\n"
    << "  const double* w = n->w;\n  const double* b = n->b;\n  int i, j, l;\n"
    << "  for (i = 0; i < n->sizes[0]; ++i) a[i] = n->in_fixed[i] != 0.0 ? 0.0 : (x[i] - n->in_min[i]) / "
       "n->in_range[i];\n"
    << "  for (l = 0; l < n->layers; ++l) {\n"
    << "    const int ni = n->sizes[l], no = n->sizes[l + 1];\n"
    << "    const int act = l < n->layers - 1 || n->sigmoid_output;\n"
    << "    for (i = 0; i < no; ++i) {\n"
    << "      double s = b[i];\n"
    << "      for (j = 0; j < ni; ++j) s += w[i * ni + j] * a[j];\n"
    << "      z[i] = act ? 1.0 / (1.0 + exp(-s)) : s;\n"
    << "    }\n"
    << "    w += ni * no;\n    b += no;\n"
    << "    for (i = 0; i < no; ++i) a[i] = z[i];\n"
    << "  }\n"
    << "  for (i = 0; i < n->sizes[n->layers]; ++i) y[i] = n->out_min[i] + a[i] * n->out_range[i];\n"
    << "  if (n->residual_input >= 0) y[0] += x[n->residual_input];\n"
    << "  if (n->residual_all)\n    for (i = 0; i < n->sizes[n->layers]; ++i) y[i] += x[i];\n"
    << "}\n\n";
  c << "static void run_cascade(const struct " << p << "_net* s1, const struct " << p
    << "_net* s2, const struct " << p << "_net* s3,\n                        double dx_gain, const struct "
    << p << "_features* f, struct " << p << "_prediction* out) {\n"
    << "  const double dp = f->pn - f->pr;\n"
    << "  double in1[5], in2[6], in3[8], s[5], qs, x1;\n  int k;\n"
    << "  in1[0] = f->pn; in1[1] = f->temp; in1[2] = dp; in1[3] = f->dx; in1[4] = " << P << "_WINDOW_S;\n"
    << "  run_net(s1, in1, &qs);\n"
    << "  in2[0] = f->pn; in2[1] = f->pr; in2[2] = dp; in2[3] = f->temp; in2[4] = qs; in2[5] = " << P
    << "_HORIZON_S;\n"
    << "  run_net(s2, in2, s);\n"
    << "  for (k = 0; k < 5; ++k) in3[k] = s[k];\n"
    << "  in3[5] = s[0] - f->pn; in3[6] = f->x; in3[7] = " << P << "_HORIZON_S;\n"
    << "  run_net(s3, in3, &x1);\n"
    << "  if (dx_gain != 0.0) x1 += dx_gain * f->dx; /* stage 3 over the kinematic extrapolation */\n"
    << "  out->qs = qs;\n  for (k = 0; k < 5; ++k) out->state[k] = s[k];\n  out->x1 = x1;\n"
    << "}\n\n";
  c << "void " << p << "_predict(const struct " << p << "_features* f, struct " << p
    << "_prediction* out) {\n"
    << "  const double v[6] = {f->pn, f->pr, f->qs, f->temp, f->x, f->dx};\n  int i;\n"
    << "  out->out_of_envelope = 0u;\n"
    << "  for (i = 0; i < 6; ++i) {\n"
    << "    if (!(v[i] == v[i]) || v[i] - v[i] != 0.0) out->out_of_envelope |= 1u << i; /* NaN or infinite "
       "*/\n"
    << "    else if (env_present[i] != 0.0 && (v[i] < env_lo[i] || v[i] > env_hi[i])) out->out_of_envelope "
       "|= 1u << i;\n"
    << "  }\n";
  if (m.has_ensemble) {
    const std::string& var = m.ensemble.rule.variable;
    const int fi = var == "T" ? 3 : (var == "qs" ? 2 : 0);
    c << "  {\n    /* gating: regime by " << var << " */\n"
      << "    const double g = v[" << fi << "];\n"
      << "    out->regime = g < " << num(m.ensemble.rule.thresholds[0]) << " ? 0 : (g < "
      << num(m.ensemble.rule.thresholds[1]) << " ? 1 : 2);\n  }\n"
      << "  if (out->regime == 0) run_cascade(&member0_s1, &member0_s2, &member0_s3, "
      << num(m.ensemble.members[0].stage3_dx_gain) << ", f, out);\n"
      << "  else if (out->regime == 1) run_cascade(&member1_s1, &member1_s2, &member1_s3, "
      << num(m.ensemble.members[1].stage3_dx_gain) << ", f, out);\n"
      << "  else run_cascade(&member2_s1, &member2_s2, &member2_s3, "
      << num(m.ensemble.members[2].stage3_dx_gain) << ", f, out);\n";
  } else {
    c << "  out->regime = -1;\n  run_cascade(&cascade_s1, &cascade_s2, &cascade_s3, "
      << num(m.cascade.stage3_dx_gain) << ", f, out);\n";
  }
  c << "}\n";
  const fs::path ph = dir / (p + ".h"), pc = dir / (p + ".c");
  write_file(ph, h.str());
  write_file(pc, c.str());
  return {ph, pc};
}

}  // namespace hydrocast::predict
