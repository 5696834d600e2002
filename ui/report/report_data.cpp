// SPDX-License-Identifier: GPL-3.0-or-later
#include "report/report_data.hpp"

#include <fstream>

#include "eval/pipeline.hpp"
#include "predict/model_file.hpp"

namespace hydrocast::report {

using nlohmann::json;

ReportData load_report_data(const ReportInputs& in, double from, double to) {
  auto step = [&](double f, const std::string& what) {
    if (in.progress && !in.progress(f, what)) throw ReportError("report cancelled");
  };
  step(from, "loading");
  ReportData d;
  d.campaign_path = in.campaign;
  d.model_path = in.model;
  const std::string cpath = in.campaign.string(), mpath = in.model.string();
  d.data = guarded("campaign '" + cpath + "'", [&] { return eval::load_campaign(cpath); });
  guarded("campaign '" + cpath + "'", [&] {
    const CampaignStore st = CampaignStore::open(in.campaign);
    d.strokes = st.strokes(false);
    d.sensors = st.sensors();
    d.meta = st.all_meta();
    return 0;
  });
  predict::LoadExpectations ex;
  ex.rig = predict::RigIdentity{d.data.rig.id, d.data.rig.cylinder.bore, d.data.rig.cylinder.rod,
                                d.data.rig.cylinder.stroke};
  d.model = guarded("model '" + mpath + "'", [&] {
    try {
      return predict::load_model(mpath, ex);
    } catch (const predict::ModelFileError& e) {
      if (e.field().rfind("rig", 0) == 0 && std::string(e.what()).find("trained on") != std::string::npos)
        throw ReportError("model '" + mpath + "' does not belong to campaign '" + cpath + "': " + e.what());
      throw;
    }
  });
  if (in.positioning) {
    const std::string p = in.positioning->string();
    std::ifstream f(*in.positioning);
    if (!f) throw ReportError("positioning file '" + p + "': cannot be read");
    try {
      d.positioning = json::parse(f);
    } catch (const std::exception& e) {
      throw ReportError("positioning file '" + p + "': not JSON: " + e.what());
    }
    if (!d.positioning->is_object()) throw ReportError("positioning file '" + p + "': not a JSON object");
  }
  d.summary = guarded("model '" + mpath + "'", [&] { return eval::summary_of(d.model); });
  d.test = eval::test_strokes_of(d.data, d.summary);
  if (d.test.empty())
    throw ReportError("model '" + mpath + "' does not belong to campaign '" + cpath +
                      "': none of the model's test strokes is in the campaign");
  step(from + 0.125 * (to - from), "evaluating");
  eval::RobustnessOptions ro;
  ro.repetitions = in.robustness_repetitions;
  d.evaluation = guarded("evaluation of model '" + mpath + "' on campaign '" + cpath + "'",
                         [&] { return eval::evaluate_model(d.data, d.model, ro); });
  d.rows = eval::row_settings_of(d.model);

  step(to, "evaluated");
  return d;
}

}  // namespace hydrocast::report
