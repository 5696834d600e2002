// SPDX-License-Identifier: GPL-3.0-or-later
// hydrocast-cli acceptance: judges a campaign that holds an acceptance run
// (docs/acceptance.md) and writes the cylinder's test certificate.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "accept/judge.hpp"
#include "cli.hpp"
#include "data/campaign_store.hpp"
#include "gui_app.hpp"

#ifdef HC_HAVE_REPORT
#include "report/certificate.hpp"
#include "report/report_writer.hpp"
#endif

namespace hydrocast::cli {
namespace {

#ifdef HC_HAVE_REPORT

/// The certificate in `lang`, HTML or PDF by the extension of `out`; returns its pages.
int write_certificate(const accept::Run& run, const accept::Verdict& v, const rig::RigConfig& rig,
                      const std::filesystem::path& out, const std::string& lang) {
  try {
    report::format_of(out);
  } catch (const report::ReportError& e) {
    throw UsageError(e.what());
  }
  const auto app = make_gui_app();
  if (!report::install_language(QString::fromStdString(lang)))
    throw UsageError("--lang: no translation '" + lang + "' (en, de, zh_CN)");
  return report::write_report(report::build_certificate(run, v, rig), out);
}
#endif

int cmd_acceptance(const std::vector<std::string>& args) {
  Options o("acceptance",
            "Judges the acceptance run a campaign holds (each step's value against its limit) and writes the "
            "test certificate.");
  o.value("campaign", "FILE", "campaign file holding an acceptance run (.hcdb)", std::nullopt, true)
      .value("serial", "S", "the cylinder's serial number; refused when the campaign's differs")
      .value("rig", "FILE", "rig file (JSON); default: the rig stored in the campaign")
      .value("out", "FILE", "certificate to write: .html or .pdf")
      .value("lang", "CODE", "language of the certificate: en, de, zh_CN", "en")
      .flag("json", "print the verdict as one JSON object");
  if (!o.parse(args)) return 0;
  const CampaignStore store = CampaignStore::open(o.str("campaign"));
  const auto run = accept::load_run(store);
  if (!run)
    throw UsageError("campaign '" + o.str("campaign") +
                     "' holds no acceptance run (simulate --protocol resources/protocols/acceptance.json)");
  if (o.has("serial") && o.str("serial") != run->info.serial)
    throw UsageError("campaign '" + o.str("campaign") + "' holds cylinder '" + run->info.serial + "', not '" +
                     o.str("serial") + "'");
  rig::RigConfig rig;
  if (o.has("rig")) {
    rig = rig::load_rig_file(o.str("rig"));
  } else {
    const std::string text = store.rig_json();
    if (text.empty()) throw UsageError("the campaign stores no rig: give --rig FILE");
    rig = rig::parse_rig_json(text);
  }
  const accept::Verdict v = accept::judge(*run, rig);
  int pages = 0;
  if (o.has("out")) {
#ifdef HC_HAVE_REPORT
    pages = write_certificate(*run, v, rig, o.str("out"), o.str("lang"));
#else
    throw UsageError("--out needs the report module (this build has no Qt Gui)");
#endif
  }
  if (o.on("json")) {
    nlohmann::json j = nlohmann::json::parse(accept::verdict_to_json(*run, v));
    if (o.has("out")) j["certificate"] = {{"file", o.str("out")}, {"pages", pages}, {"lang", o.str("lang")}};
    std::cout << j.dump() << '\n';
  } else {
    std::printf("cylinder %s, plan %s, %s, %.1f degC\n", run->info.serial.c_str(), run->plan.id.c_str(),
                run->info.rig_id.c_str(), run->plan.temperature);
    for (const auto& s : v.steps) {
      std::printf("  %-27s %12.4g %-7s limit %s %-8.4g %s%s%s\n",
                  std::string(accept::to_string(s.id)).c_str(), s.value, s.unit.c_str(),
                  s.limit_type == "max"   ? "<="
                  : s.limit_type == "min" ? ">="
                                          : "+-",
                  s.limit, s.pass ? "pass" : "FAIL", s.reason.empty() ? "" : ": ", s.reason.c_str());
    }
    std::printf("overall: %s\n", v.pass ? "pass" : "FAIL");
    if (o.has("out"))
      std::printf("certificate: %s (%d page%s)\n", o.str("out").c_str(), pages, pages == 1 ? "" : "s");
  }
  return v.pass ? 0 : 3;
}

const Register register_acceptance("acceptance",
                                   "judge an acceptance run and write the cylinder's test certificate",
                                   cmd_acceptance);

}  // namespace
}  // namespace hydrocast::cli
