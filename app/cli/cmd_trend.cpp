// SPDX-License-Identifier: GPL-3.0-or-later
// hydrocast-cli trend: seal wear of one cylinder across campaigns (internal
// leakage, starting pressures, eq. 17 leakage coefficients) with warnings
// (docs/acceptance.md, "Seal wear").
#include <cmath>
#include <cstdio>
#include <iostream>

#include "accept/trend.hpp"
#include "cli.hpp"

namespace hydrocast::cli {
namespace {

int cmd_trend(const std::vector<std::string>& args) {
  // --campaigns takes every argument up to the next option
  std::vector<std::string> rest, files;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--campaigns") {
      while (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0) files.push_back(args[++i]);
      continue;
    }
    rest.push_back(args[i]);
  }
  Options o(
      "trend",
      "Seal wear of one cylinder across campaigns, by test date: internal leakage and starting pressures of "
      "their acceptance runs, eq. 17 leakage coefficients from their ordinary strokes, with warnings. "
      "Give the campaigns as --campaigns F1 F2 ...");
  o.value("serial", "S", "the cylinder's serial number (every campaign must be of it)")
      .value("max-change", "PCT", "warn when a figure changes by more than this between campaigns", "25")
      .flag("json", "print the trend as one JSON object");
  if (!o.parse(rest)) return 0;
  if (files.empty()) throw UsageError("give the campaigns: --campaigns F1 F2 ...");
  std::vector<accept::TrendPoint> points;
  for (const auto& f : files) points.push_back(accept::trend_point(f));
  accept::TrendOptions opt;
  opt.max_change = o.num("max-change") / 100.0;
  accept::Trend t;
  try {
    t = accept::seal_trend(points, opt);
  } catch (const accept::PlanError& e) {
    throw UsageError(e.what());
  }
  if (o.has("serial") && t.serial != o.str("serial")) {
    for (const auto& p : t.points)
      if (p.serial != o.str("serial"))
        throw UsageError("campaign '" + p.campaign + "' is of cylinder '" + p.serial + "', not '" +
                         o.str("serial") + "'");
  }
  if (o.on("json")) {
    std::cout << accept::trend_to_json(t) << '\n';
    return 0;
  }
  std::printf("cylinder %s: %zu campaigns\n", t.serial.c_str(), t.points.size());
  std::printf("  %-12s %-24s %14s %12s %12s %14s\n", "date", "campaign", "leakage", "start ext", "start ret",
              "eq.17 K1");
  for (const auto& p : t.points)
    std::printf("  %-12s %-24s %9.1f mL/min %8.3f MPa %8.3f MPa %14.3e\n", p.date.c_str(), p.campaign.c_str(),
                p.leakage, p.start_extend, p.start_retract, p.eq17_k1);
  for (const auto& w : t.warnings)
    std::printf("  warning: %s, %s: %s\n", w.campaign.c_str(), w.figure.c_str(), w.message.c_str());
  return 0;
}

const Register register_trend("trend", "seal wear of one cylinder across campaigns, with warnings",
                              cmd_trend);

}  // namespace
}  // namespace hydrocast::cli
