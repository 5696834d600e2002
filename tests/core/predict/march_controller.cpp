// SPDX-License-Identifier: GPL-3.0-or-later
// Compiled with other -march flags than the library (CMakeLists.txt): every
// Eigen object made here (the copies of the networks' parameters) is freed by
// the library and the other way round, so the two builds must agree on
// Eigen's alignment.
#include "march_controller.hpp"

#include <utility>

#include "predict/model_file.hpp"

namespace hydrocast::predict::march {

const char* controller_flags() { return HC_MARCH_FLAGS; }

namespace {

void append(const RealtimePredictor& rt, const std::vector<Features>& readings, std::vector<double>& out) {
  for (const Features& f : readings) {
    const Prediction p = rt.predict(f);
    out.push_back(p.x1);
    out.push_back(p.qs);
    for (double s : p.state) out.push_back(s);
  }
}

}  // namespace

std::vector<double> controller_outputs(const Model& m, const std::vector<Features>& readings,
                                       const std::string& path) {
  const Model copy = m;  // copy construction here, of objects the library allocated
  Model assigned;
  assigned = copy;
  Model moved = std::move(assigned);
  std::vector<Model> fleet(3, moved);
  fleet.push_back(m);
  fleet.erase(fleet.begin());  // the vector moves and destroys its models here
  save_model(fleet.back(), path);
  const Model loaded = load_model(path);  // allocated by the library, freed here
  std::vector<double> out;
  for (ExpMode mode : {ExpMode::Exact, ExpMode::Fast}) {
    append(RealtimePredictor(loaded, mode), readings, out);
    append(RealtimePredictor(fleet.front(), mode), readings, out);
  }
  return out;
}

}  // namespace hydrocast::predict::march
