// SPDX-License-Identifier: GPL-3.0-or-later
// What a report is made from, loaded and checked in one place: the campaign,
// its strokes and sensors, the model and its summary, the test strokes, the
// evaluation (eval::evaluate_model, the function behind `hydrocast-cli
// evaluate`) and the optional positioning file. The analyses of report_analysis.hpp
// and the sections of report_builder.cpp read only this.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "data/campaign_store.hpp"
#include "eval/dataset.hpp"
#include "eval/summary.hpp"
#include "predict/model.hpp"
#include "report/report.hpp"

namespace hydrocast::report {

struct ReportData {
  std::filesystem::path campaign_path, model_path;
  eval::CampaignData data;
  std::vector<Stroke> strokes;  ///< every stroke of the campaign, complete or not
  std::vector<SensorInfo> sensors;
  std::map<std::string, std::string> meta;
  predict::Model model;
  eval::ModelSummary summary;
  std::vector<int> test;  ///< the model's test strokes, as indices into data.strokes
  eval::RowSettings rows;
  nlohmann::json evaluation;                  ///< `hydrocast-cli evaluate --json`
  std::optional<nlohmann::json> positioning;  ///< `hydrocast-cli position --json`
};

/// Loads and evaluates. Throws ReportError naming the file (unreadable,
/// model and campaign that do not belong together, a positioning file that is
/// not a JSON object). progress as ReportInputs::progress, between from and to.
ReportData load_report_data(const ReportInputs& in, double from = 0.0, double to = 0.4);

/// f(), with any error but a ReportError turned into one that starts with `what`.
template <class F>
auto guarded(const std::string& what, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const ReportError&) {
    throw;
  } catch (const std::exception& e) {
    throw ReportError(what + ": " + e.what());
  }
}

}  // namespace hydrocast::report
