// SPDX-License-Identifier: GPL-3.0-or-later
#include "report/exports.hpp"

#include <fstream>
#include <system_error>

#include "common/enum_names.hpp"
#include "data/campaign_store.hpp"
#include "data/csv.hpp"
#include "predict/export.hpp"
#include "predict/model_file.hpp"
#include "report/report_writer.hpp"

namespace hydrocast::report {

namespace fs = std::filesystem;

namespace {
constexpr EnumNames<WeightFormat, 3> kWeightFormatNames{
    {{{WeightFormat::json, "json"}, {WeightFormat::csv, "csv"}, {WeightFormat::c, "c"}}}};
}  // namespace

WeightFormat weight_format_from_string(const std::string& s) {
  return kWeightFormatNames.parse<ReportError>(s, "weight export format");
}

std::vector<fs::path> export_weights(const predict::Model& m, WeightFormat format, const fs::path& dir,
                                     const std::string& c_name) {
  try {
    std::error_code ec;
    fs::create_directories(dir, ec);
    switch (format) {
      case WeightFormat::json:
        return predict::export_json(m, dir);
      case WeightFormat::csv:
        return predict::export_csv(m, dir);
      case WeightFormat::c:
        return predict::export_c(m, dir, c_name);
    }
  } catch (const ReportError&) {
    throw;
  } catch (const std::exception& e) {
    throw ReportError("export to '" + dir.string() + "': " + e.what());
  }
  return {};
}

std::vector<fs::path> export_weights(const fs::path& model_file, WeightFormat format, const fs::path& dir,
                                     const std::string& c_name) {
  predict::Model m;
  try {
    m = predict::load_model(model_file.string());
  } catch (const std::exception& e) {
    throw ReportError("model '" + model_file.string() + "': " + e.what());
  }
  return export_weights(m, format, dir, c_name);
}

std::size_t export_data_csv(const fs::path& campaign, const fs::path& csv) {
  fs::path tmp = csv;
  tmp += ".part";
  std::size_t rows = 0;
  try {
    const CampaignStore store = CampaignStore::open(campaign);
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw ReportError("cannot write '" + csv.string() + "'");
      rows = export_csv(store, out);
      out.flush();
      if (!out) throw ReportError("cannot write '" + csv.string() + "'");
    }
    fs::rename(tmp, csv);
  } catch (const ReportError&) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw ReportError("data export of '" + campaign.string() + "' to '" + csv.string() + "': " + e.what());
  }
  return rows;
}

ReportResult export_report(const ReportInputs& in, const fs::path& out) {
  ReportResult res;
  res.format = format_of(out);  // before the long work: a bad name fails at once
  const fs::path folder = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw ReportError("--out '" + out.string() + "': folder '" + folder.string() + "' does not exist");
  const Report r = build_report(in);
  if (in.progress) in.progress(0.85, "writing");
  res.pages = write_report(r, out);
  res.bytes = fs::file_size(out);
  if (in.progress) in.progress(1.0, "done");
  return res;
}

}  // namespace hydrocast::report
