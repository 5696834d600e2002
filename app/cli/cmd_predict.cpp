// SPDX-License-Identifier: GPL-3.0-or-later
// hydrocast-cli predict: runs a model's real-time predictor on CSV samples
// from stdin and writes the predictions and envelope flags to stdout.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "predict/model_file.hpp"
#include "predict/realtime.hpp"

namespace hydrocast::cli {
namespace {

using predict::Features;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  for (auto& s : out) {
    const auto a = s.find_first_not_of(" \t");
    const auto b = s.find_last_not_of(" \t");
    s = a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
  }
  return out;
}

int cmd_predict(const std::vector<std::string>& args) {
  Options o(
      "predict",
      "Predicts the displacement one horizon ahead for each CSV row on stdin. Input: a header naming the "
      "columns pn,pr,qs,T,x,dx (any order, other columns ignored), in SI units: pn, pr cap and rod pressure "
      "[Pa], qs flow [m^3/s], T oil temperature [degC], x displacement [m], dx = x(t0) - x(t0 - window) "
      "[m]. Output: x1_m,qs_est_m3s,regime,out_of_envelope,flags (flags: input+excess;...).");
  o.value("model", "FILE", "model file (JSON)", std::nullopt, true)
      .value("horizon", "S", "refuse a model trained for another horizon [s]")
      .value("mode", "exact|fast", "exponential of the predictor", "fast");
  if (!o.parse(args)) return 0;
  predict::LoadExpectations ex;
  if (o.has("horizon")) ex.horizon = o.num("horizon");
  predict::Model m;
  try {
    m = predict::load_model(o.str("model"), ex);
  } catch (const predict::ModelFileError& e) {
    throw UsageError("model '" + o.str("model") + "': " + e.what());
  }
  const std::string mode = o.str("mode");
  if (mode != "exact" && mode != "fast")
    throw UsageError("--mode: expected exact or fast, got '" + mode + "'");
  const predict::RealtimePredictor rt(m, mode == "exact" ? predict::ExpMode::Exact : predict::ExpMode::Fast);

  std::string line;
  long lineno = 0;
  std::vector<int> col(6, -1);
  const char* names[6] = {"pn", "pr", "qs", "T", "x", "dx"};
  std::size_t ncols = 0;
  while (std::getline(std::cin, line)) {
    ++lineno;
    if (line.empty() || line == "\r") continue;
    const auto cells = split(line);
    if (ncols == 0) {
      for (std::size_t i = 0; i < cells.size(); ++i) {
        for (int k = 0; k < 6; ++k) {
          if (cells[i] == names[k] || (k == 3 && cells[i] == "temp"))
            col[static_cast<std::size_t>(k)] = static_cast<int>(i);
        }
      }
      for (int k = 0; k < 6; ++k) {
        if (col[static_cast<std::size_t>(k)] < 0) {
          throw UsageError("line " + std::to_string(lineno) + ": header lacks column '" + names[k] +
                           "' (expected pn,pr,qs,T,x,dx)");
        }
      }
      ncols = cells.size();
      std::cout << "x1_m,qs_est_m3s,regime,out_of_envelope,flags\n";
      continue;
    }
    if (cells.size() != ncols) {
      throw UsageError("line " + std::to_string(lineno) + ": expected " + std::to_string(ncols) +
                       " columns, got " + std::to_string(cells.size()));
    }
    double v[6];
    for (int k = 0; k < 6; ++k) {
      const std::string& s = cells[static_cast<std::size_t>(col[static_cast<std::size_t>(k)])];
      double d = 0;
      const auto r = std::from_chars(s.data(), s.data() + s.size(), d);
      if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(d)) {
        throw UsageError("line " + std::to_string(lineno) + ": column '" + names[k] +
                         "': not a finite number: '" + s + "'");
      }
      v[k] = d;
    }
    const Features f{v[0], v[1], v[2], v[3], v[4], v[5]};
    const predict::Prediction p = rt.predict(f);
    std::string flags;
    char buf[64];
    for (int k = 0; k < predict::kEnvelopeInputs; ++k) {
      if (p.out_of_envelope & (1u << k)) {
        std::snprintf(buf, sizeof buf, "%s%s%+.6g", flags.empty() ? "" : ";",
                      predict::kEnvelopeNames[static_cast<std::size_t>(k)],
                      p.excess[static_cast<std::size_t>(k)]);
        flags += buf;
      }
    }
    std::snprintf(buf, sizeof buf, "%.17g,%.17g,%d,%d,", p.x1, p.qs, p.regime, p.in_envelope() ? 0 : 1);
    std::cout << buf << flags << '\n';
  }
  if (ncols == 0) throw UsageError("stdin: no header line (expected pn,pr,qs,T,x,dx)");
  return 0;
}

const Register register_predict("predict", "predict displacement from CSV samples on stdin with a model file",
                                cmd_predict);

}  // namespace
}  // namespace hydrocast::cli
