// SPDX-License-Identifier: GPL-3.0-or-later
// Acceptance tests end to end through hydrocast-cli: the default plan run on
// the twin (`simulate --protocol acceptance.json`), judged (`acceptance
// --json`), its certificate written as HTML and PDF in en, de and zh_CN (the
// HTML parsed as XML: every keyed number equals the verdict JSON at its
// pointer, the text is in the language asked for; the PDF read back with
// pdftotext and pdffonts, its first page rendered into screenshots/), a worn
// seal failing, and the seal-wear trend of campaigns whose leakage grows.
#include <gtest/gtest.h>

#include "cli_support.hpp"

#include <QString>
#include <QXmlStreamReader>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using hctest::e2e::CmdResult;
using hctest::e2e::env;
using hctest::e2e::run;
using hctest::e2e::slurp;

struct Env {
  fs::path dir, src;
  std::string cli;
};

const Env& environment() {
  static const Env e = [] {
    Env x;
    x.dir = fs::path(env("HC_E2E_DIR", "e2e")) / "acceptance";
    fs::remove_all(x.dir);
    fs::create_directories(x.dir);
    x.src = env("HC_SOURCE_DIR", ".");
    x.cli = (fs::path(env("HC_BIN_DIR", ".")) / "hydrocast-cli").string();
    return x;
  }();
  return e;
}

/// A campaign with the default plan run on a rig file; made once per name.
fs::path campaign(const std::string& name, const std::string& rig_file, const std::string& serial,
                  const std::string& date) {
  const Env& e = environment();
  const fs::path c = e.dir / (name + ".hcdb");
  if (fs::exists(c)) return c;
  const auto r =
      run(e.cli + " simulate --protocol " + (e.src / "resources/protocols/acceptance.json").string() +
              " --rig " + rig_file + " --campaign " + c.string() + " --serial " + serial + " --date " + date +
              " --operator 'A. Tester' --json",
          e.dir);
  EXPECT_EQ(r.code, 0) << r.err;
  return c;
}

fs::path paper() {
  return campaign("paper", (environment().src / "resources/rigs/paper.json").string(), "HC-50-0001",
                  "2026-12-20");
}

json verdict(const fs::path& c, const std::string& extra = "") {
  const auto r =
      run(environment().cli + " acceptance --campaign " + c.string() + " --json " + extra, environment().dir);
  EXPECT_TRUE(r.code == 0 || r.code == 3) << r.err;
  return json::parse(r.out);
}

/// (key, data-value) of every keyed cell of an HTML certificate, and its lang attribute and text.
struct Html {
  std::vector<std::pair<std::string, double>> cells;
  std::string lang, text;
};

Html read_html(const fs::path& p) {
  Html h;
  QXmlStreamReader x(QString::fromStdString(slurp(p)));
  while (!x.atEnd()) {
    x.readNext();
    if (x.isStartElement()) {
      const auto a = x.attributes();
      if (x.name() == QLatin1String("html")) h.lang = a.value("lang").toString().toStdString();
      if (a.hasAttribute("data-key") && a.hasAttribute("data-value"))
        h.cells.emplace_back(a.value("data-key").toString().toStdString(),
                             a.value("data-value").toString().toDouble());
    }
    if (x.isCharacters()) h.text += x.text().toString().toStdString();
  }
  EXPECT_FALSE(x.hasError()) << x.errorString().toStdString();
  return h;
}

}  // namespace

TEST(Acceptance, DefaultPlanOnThePaperRigPassesEveryStep) {
  const json v = verdict(paper());
  EXPECT_TRUE(v.at("pass").get<bool>());
  EXPECT_EQ(v.at("serial"), "HC-50-0001");
  for (const char* id :
       {"trial_run", "starting_pressure_extend", "starting_pressure_retract", "proof_pressure",
        "internal_leakage", "low_pressure_run", "load_efficiency", "stroke"}) {
    ASSERT_TRUE(v.at("steps").contains(id)) << id;
    const json& s = v["steps"][id];
    EXPECT_TRUE(s.at("value").is_number()) << id;
    EXPECT_TRUE(s.at("limit").is_number()) << id;
    EXPECT_FALSE(s.at("unit").get<std::string>().empty()) << id;
    EXPECT_TRUE(s.at("pass").get<bool>()) << id << ": " << s.at("reason");
  }
  EXPECT_EQ(v["steps"]["internal_leakage"]["unit"], "mL/min");
  // --serial must match the campaign's cylinder
  const auto r = run(environment().cli + " acceptance --campaign " + paper().string() + " --serial OTHER",
                     environment().dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("HC-50-0001"), std::string::npos);
}

TEST(Acceptance, CertificateInThreeLanguagesCarriesTheVerdictsNumbers) {
  const Env& e = environment();
  const json v = verdict(paper());
  // (language, the title, a phrase pdftotext gives back without ligatures)
  const std::tuple<const char*, const char*, const char*> langs[] = {
      {"en", "Test certificate", "Overall verdict"},
      {"de", "Prüfbescheinigung", "Gesamtergebnis"},
      {"zh_CN", "试验合格证", "总结论"}};
  for (const auto& [lang, title, phrase] : langs) {
    const fs::path html = e.dir / (std::string("certificate-") + lang + ".html");
    const json w = verdict(paper(), std::string("--lang ") + lang + " --out " + html.string());
    EXPECT_EQ(w.at("certificate").at("file"), html.string());
    const Html h = read_html(html);
    EXPECT_EQ(h.lang.substr(0, 2), std::string(lang).substr(0, 2));
    EXPECT_NE(h.text.find(title), std::string::npos) << lang;
    EXPECT_NE(h.text.find("HC-50-0001"), std::string::npos);
    ASSERT_GE(h.cells.size(), 8u + 30u) << lang;  // the eight step values and their figures
    for (const auto& [key, value] : h.cells) {
      const json::json_pointer ptr(key);
      ASSERT_TRUE(v.contains(ptr)) << key;
      EXPECT_NEAR(value, v.at(ptr).get<double>(), 1e-9 * std::max(1.0, std::abs(value))) << key;
    }
    const fs::path pdf = e.dir / (std::string("certificate-") + lang + ".pdf");
    const json p = verdict(paper(), std::string("--lang ") + lang + " --out " + pdf.string());
    EXPECT_GE(p["certificate"]["pages"].get<int>(), 3);
    const auto text = run("pdftotext -layout " + pdf.string() + " -", e.dir);
    EXPECT_NE(text.out.find(phrase), std::string::npos) << lang;
    const auto images = run("pdfimages -list " + pdf.string(), e.dir);
    EXPECT_EQ(std::count(images.out.begin(), images.out.end(), '\n'), 2) << "vector pages, no images:\n"
                                                                         << images.out;
    const fs::path shots = env("HC_SCREENSHOT_DIR", (e.dir / "screenshots").c_str());
    fs::create_directories(shots);
    run("pdftoppm -r 60 -png -f 1 -l 1 " + pdf.string() + " " +
            (shots / (std::string("certificate-") + lang)).string(),
        e.dir);
  }
  // German numbers carry a decimal comma
  const std::string de = slurp(e.dir / "certificate-de.html");
  EXPECT_NE(de.find("0,200"), std::string::npos);
}

TEST(Acceptance, WornSealFailsItsLeakageStepAndTheRunFails) {
  const Env& e = environment();
  const fs::path c =
      campaign("worn", (e.src / "resources/rigs/worn-seal.json").string(), "HC-50-0002", "2026-12-20");
  const auto r = run(e.cli + " acceptance --campaign " + c.string() + " --json", e.dir);
  EXPECT_EQ(r.code, 3);  // a failed cylinder: exit status 3
  const json v = json::parse(r.out);
  EXPECT_FALSE(v["pass"].get<bool>());
  EXPECT_FALSE(v["steps"]["internal_leakage"]["pass"].get<bool>());
  EXPECT_GT(v["steps"]["internal_leakage"]["value"].get<double>(),
            5.0 * v["steps"]["internal_leakage"]["limit"].get<double>());
}

TEST(Acceptance, TrendFindsTheOrderAndTheGrowthOfTheLeakage) {
  // campaigns of one cylinder whose seal wears: K1 grows by 1, 1.3, 1.7, 2.2 x the paper's
  const Env& e = environment();
  const json base = json::parse(slurp(e.src / "resources/rigs/paper.json"));
  const double k1 = base["cylinder"]["internal_leakage_m3_per_s_Pa"].get<double>();
  const double factors[] = {1.0, 1.3, 1.7, 2.2};
  const char* dates[] = {"2026-03-01", "2026-06-01", "2026-09-01", "2026-12-01"};
  std::vector<fs::path> cs;
  for (int i = 0; i < 4; ++i) {
    json rig = base;
    rig["cylinder"]["internal_leakage_m3_per_s_Pa"] = k1 * factors[i];
    const fs::path rf = e.dir / ("wear-" + std::to_string(i) + ".json");
    std::ofstream(rf) << rig.dump(2);
    cs.push_back(campaign("wear-" + std::to_string(i), rf.string(), "HC-50-0007", dates[i]));
  }
  // given out of order; the trend orders them by date
  const auto r = run(e.cli + " trend --serial HC-50-0007 --json --campaigns " + cs[2].string() + " " +
                         cs[0].string() + " " + cs[3].string() + " " + cs[1].string(),
                     e.dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const json t = json::parse(r.out);
  ASSERT_EQ(t["points"].size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(t["points"][i]["date"], dates[i]);
  for (int i = 1; i < 4; ++i) {
    const double growth = t["points"][i]["internal_leakage_mL_min"].get<double>() /
                          t["points"][i - 1]["internal_leakage_mL_min"].get<double>();
    EXPECT_NEAR(growth / (factors[i] / factors[i - 1]), 1.0, 0.10) << i;
  }
  // 1.7 -> 2.2 is +29 %: above the default 25 % change, warned; 2.2 x 108 mL/min passes the 200 mL/min limit
  bool change = false, limit = false;
  for (const auto& w : t["warnings"]) {
    if (w["figure"] == "internal_leakage" &&
        w["message"].get<std::string>().find("changed") != std::string::npos)
      change = true;
    if (w["figure"] == "internal_leakage" &&
        w["message"].get<std::string>().find("limit") != std::string::npos)
      limit = true;
  }
  EXPECT_TRUE(change) << r.out;
  EXPECT_TRUE(limit) << r.out;
  // another cylinder's campaign is refused, naming it
  const auto bad =
      run(e.cli + " trend --serial HC-50-0007 --campaigns " + cs[0].string() + " " + paper().string(), e.dir);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("paper.hcdb"), std::string::npos) << bad.err;
}
