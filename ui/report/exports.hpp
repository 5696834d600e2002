// SPDX-License-Identifier: GPL-3.0-or-later
// Exports the desktop app offers (and hydrocast-cli through the same code):
// a model's weights as JSON, CSV or C99 source (core/predict/export.hpp,
// the code behind `hydrocast-cli export`), a campaign's samples as CSV
// (core/data/csv.hpp, as `hydrocast-cli export-csv`) and the report as HTML
// or PDF (report.hpp, as `hydrocast-cli report`). Each call is blocking and
// may run off the GUI thread; files are complete or absent.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "report/report.hpp"
#include "report/report_writer.hpp"

namespace hydrocast::predict {
struct Model;
}

namespace hydrocast::report {

enum class WeightFormat { json, csv, c };
/// "json", "csv", "c"; throws ReportError for anything else.
WeightFormat weight_format_from_string(const std::string& s);

/// Writes the model's weights into `dir` (created if missing): model.json;
/// weights.csv, scalers.csv, model.csv; or <c_name>.h and <c_name>.c.
/// Returns the files written. Throws ReportError on a bad name or I/O failure.
std::vector<std::filesystem::path> export_weights(const predict::Model& m, WeightFormat format,
                                                  const std::filesystem::path& dir,
                                                  const std::string& c_name = "hydrocast_model");
/// Same, loading the model file first.
std::vector<std::filesystem::path> export_weights(const std::filesystem::path& model_file,
                                                  WeightFormat format, const std::filesystem::path& dir,
                                                  const std::string& c_name = "hydrocast_model");

/// Writes every sample of the campaign as CSV (docs/file-formats.md,
/// "Campaign CSV"). Returns the data rows written.
std::size_t export_data_csv(const std::filesystem::path& campaign, const std::filesystem::path& csv);

struct ReportResult {
  Format format = Format::html;
  int pages = 1;
  std::uintmax_t bytes = 0;
};
/// Builds the report and writes it in the format of `out`'s extension.
ReportResult export_report(const ReportInputs& in, const std::filesystem::path& out);

}  // namespace hydrocast::report
