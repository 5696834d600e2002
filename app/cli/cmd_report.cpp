// SPDX-License-Identifier: GPL-3.0-or-later
// hydrocast-cli report: the HydroCast report of a model on a campaign as a
// self-contained HTML file or an A4 PDF (docs/report.md). Drawing needs Qt
// Gui: without a display the offscreen platform is used.
#ifdef HC_HAVE_REPORT
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "gui_app.hpp"
#include "report/exports.hpp"
#include "report/report_writer.hpp"

namespace hydrocast::cli {
namespace {

int cmd_report(const std::vector<std::string>& args) {
  Options o(
      "report",
      "Writes the report of a model on a campaign (rig, sensors, conditions, node search, metrics against "
      "every baseline, regimes, curves, error scatter, robustness, runtime, positioning): HTML or PDF by "
      "the extension of --out.");
  o.value("campaign", "FILE", "campaign file (.hcdb)", std::nullopt, true)
      .value("model", "FILE", "model file (.json) trained on the campaign", std::nullopt, true)
      .value("out", "FILE", "report to write: .html (one self-contained file) or .pdf (A4)", std::nullopt,
             true)
      .value("positioning", "JSON", "output of hydrocast-cli position --json to include")
      .value("repetitions", "N", "robustness repetitions per level (as evaluate)", "100")
      .value("strokes", "N", "test strokes drawn as displacement curves", "3")
      .flag("json", "print one JSON object with the file, format, pages, bytes and seconds");
  if (!o.parse(args)) return 0;
  report::ReportInputs in;
  in.campaign = o.str("campaign");
  in.model = o.str("model");
  if (o.has("positioning")) in.positioning = o.str("positioning");
  in.robustness_repetitions = static_cast<int>(o.integer("repetitions"));
  if (in.robustness_repetitions < 1) throw UsageError("--repetitions must be at least 1");
  in.plotted_strokes = static_cast<int>(o.integer("strokes"));
  if (in.plotted_strokes < 0) throw UsageError("--strokes must not be negative");
  const std::filesystem::path out = o.str("out");
  try {
    report::format_of(out);
  } catch (const report::ReportError& e) {
    throw UsageError(e.what());
  }
  const auto app = make_gui_app();
  Progress bar("report");
  in.progress = [&](double f, const std::string& what) {
    bar.update(f, what);
    return true;
  };
  const auto t0 = std::chrono::steady_clock::now();
  report::ReportResult res;
  try {
    res = report::export_report(in, out);
  } catch (const report::ReportError& e) {
    bar.done();
    std::cerr << "hydrocast-cli report: error: " << e.what() << '\n';
    return 1;
  }
  bar.done();
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const char* fmt = res.format == report::Format::pdf ? "pdf" : "html";
  if (o.on("json")) {
    const nlohmann::json j = {{"file", out.string()},
                              {"format", fmt},
                              {"pages", res.pages},
                              {"bytes", res.bytes},
                              {"seconds", sec}};
    std::cout << j.dump() << '\n';
  } else {
    if (res.format == report::Format::pdf)
      std::printf("report: %s (pdf, %d page%s, %.1f kB) in %.2f s\n", out.string().c_str(), res.pages,
                  res.pages == 1 ? "" : "s", static_cast<double>(res.bytes) / 1024.0, sec);
    else
      std::printf("report: %s (html, %.1f kB) in %.2f s\n", out.string().c_str(),
                  static_cast<double>(res.bytes) / 1024.0, sec);
  }
  return 0;
}

const Register register_report("report", "report of a model on a campaign as HTML or PDF", cmd_report);

}  // namespace
}  // namespace hydrocast::cli
#endif
