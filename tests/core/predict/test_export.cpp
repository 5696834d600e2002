// SPDX-License-Identifier: GPL-3.0-or-later
// Exports: the generated C, compiled with gcc -std=c99 -Wall -Werror at run
// time, against the C++ predictor on 10,000 samples; the CSV read back gives
// the weights bit for bit.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "predict/export.hpp"
#include "predict/model_file.hpp"
#include "predict/realtime.hpp"
#include "predict/runtime_table.hpp"
#include "test_models.hpp"

namespace hydrocast::predict {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("hc_export_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

const char* kDriver = R"(#include <stdio.h>
#include "hydrocast_model.h"
int main(int argc, char** argv) {
  FILE* in = fopen(argv[1], "r");
  FILE* out = fopen(argv[2], "w");
  struct hydrocast_model_features f;
  struct hydrocast_model_prediction p;
  if (!in || !out || argc != 3) return 2;
  while (fscanf(in, "%lf %lf %lf %lf %lf %lf", &f.pn, &f.pr, &f.qs, &f.temp, &f.x, &f.dx) == 6) {
    hydrocast_model_predict(&f, &p);
    fprintf(out, "%.17g %.17g %.17g %d %u\n", p.x1, p.qs, p.state[0], p.regime, p.out_of_envelope);
  }
  fclose(out);
  return 0;
}
)";

double compare_c(const Model& m, const std::string& tag) {
  const fs::path dir = fresh_dir(tag);
  export_c(m, dir);
  std::ofstream(dir / "driver.c") << kDriver;
  const std::string cmd = "gcc -std=c99 -Wall -Wextra -Werror -pedantic -O2 -o " + (dir / "driver").string() +
                          " " + (dir / "driver.c").string() + " " + (dir / "hydrocast_model.c").string() +
                          " -lm 2>" + (dir / "gcc.log").string();
  if (std::system(cmd.c_str()) != 0) {
    std::ifstream log(dir / "gcc.log");
    ADD_FAILURE() << "gcc failed: " << std::string(std::istreambuf_iterator<char>(log), {});
    return 1e300;
  }
  std::mt19937_64 rng(99);
  std::vector<Features> samples(10000);
  {
    std::ofstream in(dir / "in.txt");
    in.precision(17);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      Features& f = samples[i];
      f = testing::random_features(rng);
      if (i % 97 == 0) f.temp = 90;  // outside the envelope
      in << f.pn << ' ' << f.pr << ' ' << f.qs << ' ' << f.temp << ' ' << f.x << ' ' << f.dx << '\n';
    }
  }
  const std::string run =
      (dir / "driver").string() + " " + (dir / "in.txt").string() + " " + (dir / "out.txt").string();
  EXPECT_EQ(std::system(run.c_str()), 0);
  const RealtimePredictor rt(m, ExpMode::Exact);
  std::ifstream out(dir / "out.txt");
  double worst = 0;
  std::size_t n = 0;
  for (const Features& f : samples) {
    double x1, qs, pn1;
    int regime;
    unsigned flags;
    if (!(out >> x1 >> qs >> pn1 >> regime >> flags)) break;
    const Prediction p = rt.predict(f);
    auto rel = [](double a, double b) { return std::abs(a - b) / std::max(std::abs(a), std::abs(b)); };
    worst = std::max({worst, rel(x1, p.x1), rel(qs, p.qs), rel(pn1, p.state[0])});
    EXPECT_EQ(regime, p.regime);
    EXPECT_EQ(flags, p.out_of_envelope);
    ++n;
  }
  EXPECT_EQ(n, samples.size());
  fs::remove_all(dir);
  return worst;
}

TEST(Export, GeneratedCMatchesThePredictor) {
  const double with_ensemble = compare_c(testing::random_model(50, true, true), "ens");
  const double single =
      compare_c(testing::random_model(51, false, false, nn::InitScheme::Uniform01), "single");
  std::printf("C export: max relative difference %.3g (ensemble), %.3g (single cascade)\n", with_ensemble,
              single);
  EXPECT_LE(with_ensemble, 1e-9);
  EXPECT_LE(single, 1e-9);
}

TEST(Export, CsvHoldsEveryWeightBitForBit) {
  const Model m = testing::random_model(52, true, true);
  const fs::path dir = fresh_dir("csv");
  const auto files = export_csv(m, dir);
  ASSERT_EQ(files.size(), 3u);
  Model back = m;
  auto net_of = [&](const std::string& name) -> nn::Mlp& {
    if (name == "cascade.stage1") return back.cascade.stage1.net;
    if (name == "cascade.stage2") return back.cascade.stage2.net;
    if (name == "cascade.stage3") return back.cascade.stage3.net;
    if (name == "single_bp") return back.single_bp.net;
    const char* rn[3] = {"ensemble.low.", "ensemble.mid.", "ensemble.high."};
    for (std::size_t r = 0; r < 3; ++r) {
      if (name.rfind(rn[r], 0) == 0) {
        const char st = name.back();
        Cascade& c = back.ensemble.members[r];
        return st == '1' ? c.stage1.net : (st == '2' ? c.stage2.net : c.stage3.net);
      }
    }
    throw std::runtime_error("unknown network " + name);
  };
  for (auto* net :
       {&back.cascade.stage1.net, &back.cascade.stage2.net, &back.cascade.stage3.net, &back.single_bp.net})
    net->parameters().setConstant(std::nan(""));
  for (auto& c : back.ensemble.members)
    for (auto* net : {&c.stage1.net, &c.stage2.net, &c.stage3.net})
      net->parameters().setConstant(std::nan(""));
  std::ifstream in(dir / "weights.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "network,layer,unit,input,kind,value");
  long rows = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string name, layer, unit, input, kind, value;
    std::getline(ss, name, ',');
    std::getline(ss, layer, ',');
    std::getline(ss, unit, ',');
    std::getline(ss, input, ',');
    std::getline(ss, kind, ',');
    std::getline(ss, value, ',');
    nn::Mlp& net = net_of(name);
    const int l = std::stoi(layer), i = std::stoi(unit);
    if (kind == "weight") {
      net.weights(l)(i, std::stoi(input)) = std::strtod(value.c_str(), nullptr);
    } else {
      net.bias(l)(i) = std::strtod(value.c_str(), nullptr);
    }
    ++rows;
  }
  EXPECT_TRUE(back.cascade.stage1.net == m.cascade.stage1.net);
  EXPECT_TRUE(back.cascade.stage2.net == m.cascade.stage2.net);
  EXPECT_TRUE(back.cascade.stage3.net == m.cascade.stage3.net);
  EXPECT_TRUE(back.single_bp.net == m.single_bp.net);
  for (std::size_t r = 0; r < 3; ++r) {
    EXPECT_TRUE(back.ensemble.members[r].stage2.net == m.ensemble.members[r].stage2.net);
    EXPECT_TRUE(back.ensemble.members[r].stage3.net == m.ensemble.members[r].stage3.net);
  }
  long expected = 0;
  for (const nn::Mlp* n :
       {&m.cascade.stage1.net, &m.cascade.stage2.net, &m.cascade.stage3.net, &m.single_bp.net})
    expected += n->parameter_count();
  for (const auto& c : m.ensemble.members)
    expected +=
        c.stage1.net.parameter_count() + c.stage2.net.parameter_count() + c.stage3.net.parameter_count();
  EXPECT_EQ(rows, expected);
  const auto json_files = export_json(m, dir);
  EXPECT_EQ(model_to_json_text(load_model(json_files.at(0).string())), model_to_json_text(m));
  fs::remove_all(dir);
}

TEST(RuntimeTable, LeadTimesFromMaximumAndFromSmallestEntry) {
  const Model m = testing::random_model(53, true, false);
  std::mt19937_64 rng(1);
  std::vector<StrokeGroup> groups(2);
  groups[0].name = "a";
  groups[1].name = "b";
  for (auto& g : groups) {
    g.strokes.resize(3);
    for (auto& s : g.strokes) {
      s.resize(40);
      for (auto& f : s) f = testing::random_features(rng);
    }
  }
  const RuntimeTable t = runtime_table(m, groups);
  ASSERT_EQ(t.rows.size(), 2u);
  for (const RuntimeRow& r : t.rows) {
    EXPECT_EQ(r.predictions, 120);
    EXPECT_LE(r.min_ns, r.median_ns);
    EXPECT_LE(r.median_ns, r.max_ns);
    EXPECT_DOUBLE_EQ(r.lead_ms, 100.0 - r.max_ns * 1e-6);
  }
  const double hi = std::max(t.rows[0].max_ns, t.rows[1].max_ns),
               lo = std::min(t.rows[0].max_ns, t.rows[1].max_ns);
  EXPECT_DOUBLE_EQ(t.lead_safe_ms, 100.0 - hi * 1e-6);
  EXPECT_DOUBLE_EQ(t.lead_paper_ms, 100.0 - lo * 1e-6);
  EXPECT_LE(t.lead_safe_ms, t.lead_paper_ms);
  EXPECT_NE(runtime_table_markdown(t).find("| a | 120 |"), std::string::npos);
  groups[1].strokes.clear();
  EXPECT_THROW(runtime_table(m, groups), std::invalid_argument);
}

}  // namespace
}  // namespace hydrocast::predict
