// SPDX-License-Identifier: GPL-3.0-or-later
// hydrocast-cli export-csv / import-csv: a campaign's samples to and from
// the campaign CSV format (docs/file-formats.md, "Campaign CSV").
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "cli.hpp"
#include "data/campaign_store.hpp"
#include "data/csv.hpp"

namespace hydrocast::cli {
namespace {

/// "A=B,C=D" -> {A: B, C: D}.
std::map<std::string, std::string> parse_map(const std::string& text) {
  std::map<std::string, std::string> out;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty()) {
      const size_t eq = item.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
        throw UsageError("--map needs FROM=TO pairs separated by commas, got '" + item + "'");
      }
      out[item.substr(0, eq)] = item.substr(eq + 1);
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

int export_csv_cmd(const std::vector<std::string>& args) {
  Options o(
      "export-csv",
      "Writes every sample of a campaign, with its stroke and condition, as CSV (units in the header).");
  o.value("campaign", "FILE", "campaign file to read", std::nullopt, true)
      .value("out", "FILE.csv", "CSV file to write (replaced if it exists)", std::nullopt, true);
  if (!o.parse(args)) return 0;
  const std::filesystem::path out_path = o.str("out");
  const auto store = CampaignStore::open(o.str("campaign"));
  // Written beside the target and renamed at the end: no partial CSV is left.
  const std::filesystem::path tmp = out_path.string() + ".part";
  size_t rows = 0;
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write '" + tmp.string() + "'");
    rows = export_csv(store, out);
    out.close();
    if (!out) throw std::runtime_error("cannot write '" + tmp.string() + "'");
    std::filesystem::rename(tmp, out_path);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  std::cout << "exported " << rows << " rows (" << store.stroke_count() << " strokes) to "
            << out_path.string() << '\n';
  return 0;
}

int import_csv_cmd(const std::vector<std::string>& args) {
  Options o("import-csv",
            "Imports a campaign CSV (a HydroCast export or a rig log) as new strokes of a campaign, all or "
            "nothing.");
  o.value("campaign", "FILE", "campaign file to append to (or to create with --create)", std::nullopt, true)
      .value("csv", "FILE.csv", "CSV file to read", std::nullopt, true)
      .value("map", "FROM=TO,...", "rename file columns to HydroCast columns, e.g. 'P1 [bar]=pn_bar'")
      .value("delimiter", "CHAR", "cell delimiter (default ',', or the profile's)")
      .value("profile", "FILE",
             "import profile (JSON: delimiter, decimal comma, rate, columns, scales); the "
             "options given here override it")
      .value("rate", "HZ", "no time column: time from the sample index at this rate")
      .value("scale", "COL=GAIN,OFFSET;...",
             "value = raw * GAIN + OFFSET for a file column, in its unit (raw counts)")
      .value("header-line", "N", "the header is on line N (the lines before it are skipped)")
      .value("set-load", "MPA", "load set point of strokes when the file has no load column")
      .value("set-flow", "LMIN", "flow set point of strokes when the file has no flow column")
      .value("set-temp", "C", "temperature set point of strokes when the file has no temp_set column")
      .flag("decimal-comma", "numbers with a decimal comma (1,5), e.g. with --delimiter ';'")
      .flag("iso-time", "the time column holds ISO 8601 date-times (t: seconds since the first row)")
      .flag("detect-strokes", "no stroke_id column: cut the log into strokes with the stroke detector")
      .flag("allow-missing", "accept empty or NaN cells in measured channels as missing values")
      .flag("create", "create the campaign file (it must not exist)");
  if (!o.parse(args)) return 0;
  ImportOptions opt;
  if (o.has("profile")) {
    std::ifstream pf(o.str("profile"), std::ios::binary);
    if (!pf) throw UsageError("cannot read the profile '" + o.str("profile") + "'");
    try {
      opt = parse_import_profile(
          std::string(std::istreambuf_iterator<char>(pf), std::istreambuf_iterator<char>()));
    } catch (const CsvError& e) {
      throw UsageError(o.str("profile") + ": " + e.what());
    }
  }
  if (o.has("map"))
    for (const auto& [from, to] : parse_map(o.str("map"))) opt.column_map[from] = to;
  if (o.has("delimiter")) {
    const std::string delim = o.str("delimiter") == "\\t" ? std::string("\t") : o.str("delimiter");
    if (delim.size() != 1) throw UsageError("--delimiter needs one character (or \\t), got '" + delim + "'");
    opt.delimiter = delim[0];
  }
  if (o.on("decimal-comma")) opt.decimal_comma = true;
  if (o.on("iso-time")) opt.iso_time = true;
  if (o.on("detect-strokes")) opt.detect_strokes = true;
  if (o.has("header-line")) {
    const double n = o.num("header-line");
    if (!(n >= 1) || n != std::floor(n)) throw UsageError("--header-line must be a line number from 1");
    opt.header_line = static_cast<size_t>(n);
  }
  if (o.has("set-load")) opt.set_load_pa = o.num("set-load") * 1e6;
  if (o.has("set-flow")) opt.set_flow_m3s = o.num("set-flow") / 6e4;
  if (o.has("set-temp")) opt.set_temp_c = o.num("set-temp");
  if (o.on("allow-missing")) opt.allow_missing = true;
  if (o.has("rate")) {
    opt.rate = o.num("rate");
    if (!(opt.rate > 0.0)) throw UsageError("--rate must be positive");
  }
  if (o.has("scale")) {
    std::stringstream ss(o.str("scale"));
    std::string item;
    while (std::getline(ss, item, ';')) {
      const auto eq = item.rfind('='), comma = item.rfind(',');
      if (eq == std::string::npos || comma == std::string::npos || comma < eq)
        throw UsageError("--scale expects COL=GAIN,OFFSET (';' between columns), got '" + item + "'");
      try {
        opt.scale[item.substr(0, eq)] = {std::stod(item.substr(eq + 1, comma - eq - 1)),
                                         std::stod(item.substr(comma + 1))};
      } catch (const std::exception&) {
        throw UsageError("--scale: GAIN and OFFSET must be numbers in '" + item + "'");
      }
    }
  }

  const std::filesystem::path csv_path = o.str("csv");
  std::ifstream in(csv_path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + csv_path.string() + "'");
  ParsedCsv parsed;
  try {
    parsed = parse_campaign_csv(
        std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()), opt);
  } catch (const CsvError& e) {
    throw std::runtime_error(csv_path.string() + ": " + e.what());
  }

  const std::filesystem::path campaign = o.str("campaign");
  const bool create = o.on("create");
  ImportReport rep;
  bool created = false;
  try {
    auto store = create ? CampaignStore::create(campaign) : CampaignStore::open(campaign);
    created = create;
    rep = store_parsed_csv(parsed, store);
  } catch (...) {
    if (created) {  // only a file this command made; never an existing one
      std::error_code ec;
      for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(campaign.string() + s, ec);
    }
    throw;
  }
  std::cout << "imported " << rep.rows << " rows: " << rep.strokes << " strokes";
  if (rep.stroke_ids.size() == 1) std::cout << " (id " << rep.stroke_ids.front() << ")";
  if (rep.stroke_ids.size() > 1)
    std::cout << " (ids " << rep.stroke_ids.front() << "-" << rep.stroke_ids.back() << ")";
  std::cout << ", " << rep.unassigned_samples << " samples of no stroke, into " << campaign.string() << '\n';
  for (const auto& c : rep.missing_channels)
    if (c == "qs")
      std::cout << "no flow column: the inlet flow is stored as missing (NaN). Train with --flow-target "
                   "theoretical "
                   "--single-inputs cascade (stage 1 learns the flow from the displacement, eq. 20); the eq. "
                   "17 and "
                   "physics-oracle baselines need the measured flow and are left out\n";
  if (!rep.ignored_columns.empty()) {
    std::cout << "ignored columns:";
    for (const auto& c : rep.ignored_columns) std::cout << " '" << c << "'";
    std::cout << '\n';
  }
  return 0;
}

Register reg_export("export-csv", "write a campaign's samples as CSV", export_csv_cmd);
Register reg_import("import-csv", "import a CSV log into a campaign", import_csv_cmd);

}  // namespace
}  // namespace hydrocast::cli
