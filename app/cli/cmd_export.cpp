// SPDX-License-Identifier: GPL-3.0-or-later
// hydrocast-cli export: writes a model's weights and biases as JSON, CSV or a
// dependency-free C99 header and source for a controller.
#include <iostream>

#include "cli.hpp"
#include "predict/export.hpp"
#include "predict/model_file.hpp"

namespace hydrocast::cli {
namespace {

int cmd_export(const std::vector<std::string>& args) {
  Options o("export",
            "Exports a model: json (the model file), csv (weights.csv, scalers.csv, model.csv) or c "
            "(C99 header and source with the scalers and the gating rule).");
  o.value("model", "FILE", "model file (JSON)", std::nullopt, true)
      .value("format", "json|csv|c", "export format", std::nullopt, true)
      .value("out-dir", "DIR", "directory to write into (created if missing)", std::nullopt, true)
      .value("name", "ID", "C export: file name and prefix of every identifier", "hydrocast_model");
  if (!o.parse(args)) return 0;
  predict::Model m;
  try {
    m = predict::load_model(o.str("model"));
  } catch (const predict::ModelFileError& e) {
    throw UsageError("model '" + o.str("model") + "': " + e.what());
  }
  const std::string fmt = o.str("format");
  std::vector<std::filesystem::path> files;
  try {
    if (fmt == "json") {
      files = predict::export_json(m, o.str("out-dir"));
    } else if (fmt == "csv") {
      files = predict::export_csv(m, o.str("out-dir"));
    } else if (fmt == "c") {
      files = predict::export_c(m, o.str("out-dir"), o.str("name"));
    } else {
      throw UsageError("--format: expected json, csv or c, got '" + fmt + "'");
    }
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  for (const auto& f : files) std::cout << f.string() << '\n';
  return 0;
}

const Register register_export("export", "export a model as JSON, CSV weights or C99 source", cmd_export);

}  // namespace
}  // namespace hydrocast::cli
