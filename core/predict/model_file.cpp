// SPDX-License-Identifier: GPL-3.0-or-later
#include "predict/model_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "nn/errors.hpp"
#include "nn/model_json.hpp"

namespace hydrocast::predict {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "hydrocast.model";

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

const json& need(const json& obj, const std::string& key, const std::string& path) {
  if (!obj.is_object()) throw ModelFileError(path.empty() ? "document" : path, "not an object");
  const auto it = obj.find(key);
  if (it == obj.end()) throw ModelFileError(join(path, key), "missing key");
  return *it;
}

double finite(const json& v, const std::string& path) {
  if (!v.is_number()) throw ModelFileError(path, "not a finite number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw ModelFileError(path, "not a finite number");
  return d;
}

double positive(const json& v, const std::string& path) {
  const double d = finite(v, path);
  if (!(d > 0)) throw ModelFileError(path, "must be greater than 0");
  return d;
}

std::string string_of(const json& v, const std::string& path) {
  if (!v.is_string()) throw ModelFileError(path, "not a string");
  return v.get<std::string>();
}

bool close(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

// Messages of core/nn start with the field path inside the network or scaler
// document ("layers[0].bias[2]: ..."); prefix them with where that document
// sits in the model file.
[[noreturn]] void rethrow_nested(const std::string& path, const std::exception& e) {
  const std::string msg = e.what();
  const auto colon = msg.find(": ");
  if (colon == std::string::npos) throw ModelFileError(path, msg);
  std::string inner = msg.substr(0, colon);
  throw ModelFileError(inner.empty() ? path : path + "." + inner, msg.substr(colon + 2));
}

// --- writing ---------------------------------------------------------------

json scaled_to_json(const ScaledNet& s, const std::string& path) {
  try {
    json j = {{"net", nn::to_json(s.net)},
              {"in", s.in.to_json()},
              {"out", s.out.to_json()},
              {"residual_input", s.residual_input}};
    // written only when set: files of networks without them stay as they were
    if (s.residual_all) j["residual_all"] = true;
    if (s.slope_input >= 0) {
      j["residual_slope_input"] = s.slope_input;
      j["residual_slope_gain"] = s.slope_gain;
    }
    return j;
  } catch (const std::exception& e) {
    throw ModelFileError(path, e.what());
  }
}

json cascade_to_json(const Cascade& c, const std::string& path) {
  json j = {{"stage1", scaled_to_json(c.stage1, path + ".stage1")},
            {"stage2", scaled_to_json(c.stage2, path + ".stage2")},
            {"stage3", scaled_to_json(c.stage3, path + ".stage3")}};
  if (c.stage3_dx_gain != 0.0) j["stage3_residual_dx_gain"] = c.stage3_dx_gain;
  return j;
}

json to_document(const Model& m) {
  json j;
  j["format"] = kFormat;
  j["version"] = kModelFormatVersion;
  j["horizon"] = m.horizon;
  j["window"] = m.window;
  j["stride"] = m.stride;
  j["sample_period"] = m.sample_period;
  if (m.slope_span > 0.0) j["slope_span"] = m.slope_span;
  j["rig"] = {{"id", m.rig.id}, {"bore", m.rig.bore}, {"rod", m.rig.rod}, {"stroke", m.rig.stroke}};
  j["trainer"] = m.trainer;
  j["best"] = m.best;
  j["cascade"] = cascade_to_json(m.cascade, "cascade");
  if (m.has_ensemble) {
    json members = json::array();
    for (std::size_t r = 0; r < m.ensemble.members.size(); ++r) {
      members.push_back(
          cascade_to_json(m.ensemble.members[r], "ensemble.members[" + std::to_string(r) + "]"));
    }
    j["ensemble"] = {{"rule",
                      {{"variable", m.ensemble.rule.variable},
                       {"thresholds", {m.ensemble.rule.thresholds[0], m.ensemble.rule.thresholds[1]}}}},
                     {"members", std::move(members)}};
  } else {
    j["ensemble"] = nullptr;
  }
  j["single_bp"] = m.has_single_bp ? scaled_to_json(m.single_bp, "single_bp") : json(nullptr);
  j["baselines"] = {{"kinematic_n", m.baselines.kinematic_n},
                    {"eq17_k1", m.baselines.eq17_k1},
                    {"eq17_k2", m.baselines.eq17_k2},
                    {"eq17_eb", m.baselines.eq17_eb}};
  j["envelope"] = {{"names", m.envelope.names}, {"lo", m.envelope.lo}, {"hi", m.envelope.hi}};
  if (m.summary_json.empty()) {
    j["summary"] = nullptr;
  } else {
    try {
      j["summary"] = json::parse(m.summary_json);
    } catch (const json::exception& e) {
      throw ModelFileError("summary", std::string("not valid JSON: ") + e.what());
    }
  }
  return j;
}

// --- reading ---------------------------------------------------------------

struct StageShape {
  int inputs, outputs;
  int alt_inputs = -1;  ///< a second accepted input count (-1: none)
};

ScaledNet scaled_from_json(const json& j, const std::string& path, StageShape shape) {
  ScaledNet s;
  const std::string pnet = path + ".net", pin = path + ".in", pout = path + ".out";
  try {
    s.net = nn::mlp_from_json(need(j, "net", path));
  } catch (const ModelFileError&) {
    throw;
  } catch (const std::exception& e) {
    rethrow_nested(pnet, e);
  }
  try {
    s.in = nn::MinMaxScaler::from_json(need(j, "in", path));
  } catch (const ModelFileError&) {
    throw;
  } catch (const std::exception& e) {
    rethrow_nested(pin, e);
  }
  try {
    s.out = nn::MinMaxScaler::from_json(need(j, "out", path));
  } catch (const ModelFileError&) {
    throw;
  } catch (const std::exception& e) {
    rethrow_nested(pout, e);
  }
  if (shape.alt_inputs >= 0 && s.net.inputs() == shape.alt_inputs) shape.inputs = shape.alt_inputs;
  if (s.net.inputs() != shape.inputs) {
    throw ModelFileError(pnet + ".inputs", "expected " + std::to_string(shape.inputs) + ", got " +
                                               std::to_string(s.net.inputs()));
  }
  if (s.net.outputs() != shape.outputs) {
    throw ModelFileError(pnet + ".outputs", "expected " + std::to_string(shape.outputs) + ", got " +
                                                std::to_string(s.net.outputs()));
  }
  if (s.in.columns() != shape.inputs) {
    throw ModelFileError(pin + ".columns", "expected " + std::to_string(shape.inputs) + " columns, got " +
                                               std::to_string(s.in.columns()));
  }
  if (s.out.columns() != shape.outputs) {
    throw ModelFileError(pout + ".columns", "expected " + std::to_string(shape.outputs) + " columns, got " +
                                                std::to_string(s.out.columns()));
  }
  if (const auto it = j.find("residual_input"); it != j.end()) {
    if (!it->is_number_integer() || it->get<long long>() < -1 || it->get<long long>() >= shape.inputs) {
      throw ModelFileError(path + ".residual_input",
                           "expected -1 (none) or an input index below " + std::to_string(shape.inputs));
    }
    s.residual_input = static_cast<int>(it->get<long long>());
  }
  if (const auto it = j.find("residual_all"); it != j.end()) {
    if (!it->is_boolean()) throw ModelFileError(path + ".residual_all", "expected true or false");
    if (it->get<bool>() && shape.outputs > shape.inputs)
      throw ModelFileError(path + ".residual_all", "more outputs than inputs");
    s.residual_all = it->get<bool>();
  }
  if (const auto it = j.find("residual_slope_input"); it != j.end()) {
    if (!it->is_number_integer() || it->get<long long>() < 0 || it->get<long long>() >= shape.inputs)
      throw ModelFileError(path + ".residual_slope_input",
                           "expected an input index below " + std::to_string(shape.inputs));
    if (s.residual_input < 0)
      throw ModelFileError(path + ".residual_slope_input", "needs a residual_input (the displacement x0)");
    const auto g = j.find("residual_slope_gain");
    if (g == j.end() || !g->is_number() || !std::isfinite(g->get<double>()))
      throw ModelFileError(path + ".residual_slope_gain",
                           "expected a finite number with residual_slope_input");
    s.slope_input = static_cast<int>(it->get<long long>());
    s.slope_gain = g->get<double>();
  }
  for (Eigen::Index c = 0; c < s.out.columns(); ++c) {
    if (s.out.fixed(c)) {
      throw ModelFileError(pout + ".columns[" + std::to_string(c) + "].fixed", "an output cannot be fixed");
    }
  }
  return s;
}

// A fixed input column must hold the value the model is defined for (the
// horizon t1, the window dt).
void check_fixed(const ScaledNet& s, Eigen::Index c, double value, const std::string& path,
                 const char* what) {
  if (s.in.fixed(c) && !close(s.in.fixed_value(c), value)) {
    throw ModelFileError(path + ".in.columns[" + std::to_string(c) + "].value",
                         std::string("fixed input differs from the model's ") + what);
  }
}

Cascade cascade_from_json(const json& j, const std::string& path, double horizon, double window) {
  Cascade c;
  c.stage1 = scaled_from_json(need(j, "stage1", path), path + ".stage1", {kStage1Inputs, kStage1Outputs});
  c.stage2 = scaled_from_json(need(j, "stage2", path), path + ".stage2", {kStage2Inputs, kStage2Outputs});
  c.stage3 = scaled_from_json(need(j, "stage3", path), path + ".stage3", {kStage3Inputs, kStage3Outputs});
  check_fixed(c.stage1, 4, window, path + ".stage1", "window");
  check_fixed(c.stage2, 5, horizon, path + ".stage2", "horizon");
  check_fixed(c.stage3, 7, horizon, path + ".stage3", "horizon");
  // only stage 2's outputs (pn1, pr1, dp1, T1, Qs1) are the next values of its first inputs
  if (c.stage1.residual_all)
    throw ModelFileError(path + ".stage1.residual_all", "only stage 2 learns the changes over its inputs");
  if (c.stage3.residual_all)
    throw ModelFileError(path + ".stage3.residual_all", "only stage 2 learns the changes over its inputs");
  for (const auto& [s, n] : {std::pair{&c.stage1, "stage1"}, {&c.stage2, "stage2"}, {&c.stage3, "stage3"}})
    if (s->slope_input >= 0)
      throw ModelFileError(
          path + "." + n + ".residual_slope_input",
          "a stage has no slope input (stage 3's kinematic base is stage3_residual_dx_gain)");
  if (const auto it = j.find("stage3_residual_dx_gain"); it != j.end()) {
    c.stage3_dx_gain = finite(*it, path + ".stage3_residual_dx_gain");
    if (!(c.stage3_dx_gain > 0.0))
      throw ModelFileError(path + ".stage3_residual_dx_gain", "expected a number > 0 (horizon / window)");
    if (c.stage3.residual_input < 0)
      throw ModelFileError(path + ".stage3_residual_dx_gain",
                           "needs stage 3's residual_input (the displacement x0)");
  }
  return c;
}

std::vector<double> number_array(const json& v, const std::string& path) {
  if (!v.is_array()) throw ModelFileError(path, "not an array");
  std::vector<double> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    out.push_back(finite(v[i], path + "[" + std::to_string(i) + "]"));
  return out;
}

Model from_document(const json& j, const LoadExpectations& expect) {
  if (!j.is_object()) throw ModelFileError("document", "not an object");
  if (string_of(need(j, "format", ""), "format") != kFormat) {
    throw ModelFileError("format", std::string("expected \"") + kFormat + "\"");
  }
  const json& version = need(j, "version", "");
  if (!version.is_number_integer()) throw ModelFileError("version", "not an integer");
  const long long v = version.get<long long>();
  if (v < kOldestModelFormatVersion || v > kModelFormatVersion) {
    throw ModelFileError("version", "unsupported version " + std::to_string(v) +
                                        " (this build reads versions " +
                                        std::to_string(kOldestModelFormatVersion) + " to " +
                                        std::to_string(kModelFormatVersion) + ")");
  }
  Model m;
  m.format_version = static_cast<int>(v);
  m.horizon = positive(need(j, "horizon", ""), "horizon");
  m.window = positive(need(j, "window", ""), "window");
  m.stride = positive(need(j, "stride", ""), "stride");
  m.sample_period = positive(need(j, "sample_period", ""), "sample_period");
  if (j.contains("slope_span")) m.slope_span = positive(j["slope_span"], "slope_span");
  if (expect.horizon && !close(*expect.horizon, m.horizon)) {
    std::ostringstream os;
    os.precision(17);
    os << "the model predicts " << m.horizon << " s ahead, " << *expect.horizon
       << " s was asked for (retrain for that horizon)";
    throw ModelFileError("horizon", os.str());
  }

  const json& rig = need(j, "rig", "");
  m.rig.id = string_of(need(rig, "id", "rig"), "rig.id");
  m.rig.bore = positive(need(rig, "bore", "rig"), "rig.bore");
  m.rig.rod = finite(need(rig, "rod", "rig"), "rig.rod");
  m.rig.stroke = positive(need(rig, "stroke", "rig"), "rig.stroke");
  if (m.rig.rod < 0 || m.rig.rod >= m.rig.bore) throw ModelFileError("rig.rod", "must be in [0, bore)");
  if (expect.rig) {
    const RigIdentity& r = *expect.rig;
    auto mismatch = [](const char* field, double model, double rigv) {
      std::ostringstream os;
      os.precision(17);
      os << "the model was trained on " << model << " m, this rig has " << rigv << " m";
      throw ModelFileError(field, os.str());
    };
    if (!r.id.empty() && r.id != m.rig.id) {
      throw ModelFileError("rig.id", "the model was trained on rig '" + m.rig.id + "', not '" + r.id + "'");
    }
    if (!close(r.bore, m.rig.bore)) mismatch("rig.bore", m.rig.bore, r.bore);
    if (!close(r.rod, m.rig.rod)) mismatch("rig.rod", m.rig.rod, r.rod);
    if (!close(r.stroke, m.rig.stroke)) mismatch("rig.stroke", m.rig.stroke, r.stroke);
  }
  m.trainer = string_of(need(j, "trainer", ""), "trainer");
  m.best = string_of(need(j, "best", ""), "best");

  m.cascade = cascade_from_json(need(j, "cascade", ""), "cascade", m.horizon, m.window);

  const json& ens = need(j, "ensemble", "");
  m.has_ensemble = !ens.is_null();
  if (m.has_ensemble) {
    const json& rule = need(ens, "rule", "ensemble");
    m.ensemble.rule.variable = string_of(need(rule, "variable", "ensemble.rule"), "ensemble.rule.variable");
    const std::string& var = m.ensemble.rule.variable;
    if (var != "pn" && var != "T" && var != "qs") {
      throw ModelFileError("ensemble.rule.variable", "expected \"pn\", \"T\" or \"qs\", got \"" + var + "\"");
    }
    const std::vector<double> th =
        number_array(need(rule, "thresholds", "ensemble.rule"), "ensemble.rule.thresholds");
    if (th.size() != 2) {
      throw ModelFileError("ensemble.rule.thresholds",
                           "expected 2 numbers, got " + std::to_string(th.size()));
    }
    if (!(th[0] <= th[1]))
      throw ModelFileError("ensemble.rule.thresholds[1]", "must not be below thresholds[0]");
    m.ensemble.rule.thresholds = {th[0], th[1]};
    const json& members = need(ens, "members", "ensemble");
    if (!members.is_array()) throw ModelFileError("ensemble.members", "not an array");
    if (members.size() != 3) {
      throw ModelFileError("ensemble.members",
                           "expected 3 cascades (low, mid, high), got " + std::to_string(members.size()));
    }
    for (std::size_t r = 0; r < 3; ++r) {
      m.ensemble.members[r] =
          cascade_from_json(members[r], "ensemble.members[" + std::to_string(r) + "]", m.horizon, m.window);
    }
  }

  const json& sbp = need(j, "single_bp", "");
  m.has_single_bp = !sbp.is_null();
  if (m.has_single_bp) {
    m.single_bp = scaled_from_json(sbp, "single_bp", {kSingleInputs, 1, kSingleInputsNoFlow});
    if (m.single_bp.residual_all)
      throw ModelFileError("single_bp.residual_all", "only stage 2 learns the changes over its inputs");
    check_fixed(m.single_bp, m.single_bp.net.inputs() - 1, m.horizon, "single_bp", "horizon");
  }

  const json& bl = need(j, "baselines", "");
  const json& kn = need(bl, "kinematic_n", "baselines");
  if (!kn.is_number_integer() || kn.get<long long>() < 2 || kn.get<long long>() > 100000) {
    throw ModelFileError("baselines.kinematic_n", "expected an integer in [2, 100000]");
  }
  m.baselines.kinematic_n = static_cast<int>(kn.get<long long>());
  m.baselines.eq17_k1 = finite(need(bl, "eq17_k1", "baselines"), "baselines.eq17_k1");
  m.baselines.eq17_k2 = finite(need(bl, "eq17_k2", "baselines"), "baselines.eq17_k2");
  m.baselines.eq17_eb = finite(need(bl, "eq17_eb", "baselines"), "baselines.eq17_eb");

  const json& env = need(j, "envelope", "");
  const json& names = need(env, "names", "envelope");
  if (!names.is_array()) throw ModelFileError("envelope.names", "not an array");
  for (std::size_t i = 0; i < names.size(); ++i) {
    m.envelope.names.push_back(string_of(names[i], "envelope.names[" + std::to_string(i) + "]"));
  }
  m.envelope.lo = number_array(need(env, "lo", "envelope"), "envelope.lo");
  m.envelope.hi = number_array(need(env, "hi", "envelope"), "envelope.hi");
  if (m.envelope.lo.size() != names.size()) {
    throw ModelFileError("envelope.lo", "expected " + std::to_string(names.size()) +
                                            " numbers (one per name), got " +
                                            std::to_string(m.envelope.lo.size()));
  }
  if (m.envelope.hi.size() != names.size()) {
    throw ModelFileError("envelope.hi", "expected " + std::to_string(names.size()) +
                                            " numbers (one per name), got " +
                                            std::to_string(m.envelope.hi.size()));
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!(m.envelope.lo[i] <= m.envelope.hi[i])) {
      throw ModelFileError("envelope.hi[" + std::to_string(i) + "]",
                           "below envelope.lo[" + std::to_string(i) + "]");
    }
  }

  const json& summary = need(j, "summary", "");
  if (!summary.is_null()) {
    if (!summary.is_object()) throw ModelFileError("summary", "not an object");
    m.summary_json = summary.dump();
  }
  return m;
}

}  // namespace

std::string model_to_json_text(const Model& m) {
  // Validate what is written by reading it back: a file that the loader would
  // reject is never produced.
  const std::string text = to_document(m).dump(1);
  (void)from_document(json::parse(text), {});
  return text;
}

Model model_from_json_text(std::string_view text, const LoadExpectations& expect) {
  json j;
  try {
    j = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    throw ModelFileError("document", "not valid JSON (truncated or corrupt), byte " + std::to_string(e.byte) +
                                         ": " + e.what());
  } catch (const json::exception& e) {
    throw ModelFileError("document", std::string("not valid JSON: ") + e.what());
  }
  try {
    return from_document(j, expect);
  } catch (const ModelFileError&) {
    throw;
  } catch (const json::exception& e) {
    throw ModelFileError("document", e.what());
  }
}

void save_model(const Model& m, const std::string& path) {
  const std::string text = model_to_json_text(m);
  const std::string tmp = path + ".part";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw ModelFileError("document", "cannot write '" + tmp + "'");
    out << text << '\n';
    out.flush();
    if (!out) throw ModelFileError("document", "write to '" + tmp + "' failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw ModelFileError("document", "cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
}

Model load_model(const std::string& path, const LoadExpectations& expect) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelFileError("document", "cannot open '" + path + "'");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw ModelFileError("document", "read of '" + path + "' failed");
  return model_from_json_text(text, expect);
}

}  // namespace hydrocast::predict
