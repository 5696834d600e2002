// SPDX-License-Identifier: GPL-3.0-or-later
// Model file: bit-exact round trip, every corruption an error naming the field.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>

#include "predict/model_file.hpp"
#include "test_models.hpp"

namespace hydrocast::predict {
namespace {

using nlohmann::json;
using testing::random_model;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same_net(const ScaledNet& a, const ScaledNet& b) {
  EXPECT_TRUE(a.net == b.net);
  EXPECT_TRUE(a.in == b.in);
  EXPECT_TRUE(a.out == b.out);
  EXPECT_EQ(a.residual_input, b.residual_input);
  EXPECT_EQ(a.residual_all, b.residual_all);
  ASSERT_EQ(a.net.parameter_count(), b.net.parameter_count());
  EXPECT_EQ(std::memcmp(a.net.parameters().data(), b.net.parameters().data(),
                        sizeof(double) * static_cast<std::size_t>(a.net.parameter_count())),
            0);
  for (Eigen::Index c = 0; c < a.in.columns(); ++c) {
    EXPECT_TRUE(same_bits(a.in.min(c), b.in.min(c)));
    EXPECT_TRUE(same_bits(a.in.max(c), b.in.max(c)));
  }
}

void expect_same_cascade(const Cascade& a, const Cascade& b) {
  expect_same_net(a.stage1, b.stage1);
  expect_same_net(a.stage2, b.stage2);
  expect_same_net(a.stage3, b.stage3);
  EXPECT_TRUE(same_bits(a.stage3_dx_gain, b.stage3_dx_gain));
}

void expect_same_model(const Model& a, const Model& b) {
  EXPECT_TRUE(same_bits(a.horizon, b.horizon));
  EXPECT_TRUE(same_bits(a.window, b.window));
  EXPECT_TRUE(same_bits(a.stride, b.stride));
  EXPECT_TRUE(same_bits(a.sample_period, b.sample_period));
  EXPECT_TRUE(same_bits(a.slope_span, b.slope_span));
  EXPECT_EQ(a.rig.id, b.rig.id);
  EXPECT_TRUE(same_bits(a.rig.bore, b.rig.bore));
  EXPECT_TRUE(same_bits(a.rig.rod, b.rig.rod));
  EXPECT_TRUE(same_bits(a.rig.stroke, b.rig.stroke));
  expect_same_cascade(a.cascade, b.cascade);
  ASSERT_EQ(a.has_ensemble, b.has_ensemble);
  if (a.has_ensemble) {
    EXPECT_EQ(a.ensemble.rule.variable, b.ensemble.rule.variable);
    EXPECT_TRUE(same_bits(a.ensemble.rule.thresholds[0], b.ensemble.rule.thresholds[0]));
    EXPECT_TRUE(same_bits(a.ensemble.rule.thresholds[1], b.ensemble.rule.thresholds[1]));
    for (std::size_t r = 0; r < 3; ++r) expect_same_cascade(a.ensemble.members[r], b.ensemble.members[r]);
  }
  ASSERT_EQ(a.has_single_bp, b.has_single_bp);
  if (a.has_single_bp) expect_same_net(a.single_bp, b.single_bp);
  EXPECT_EQ(a.baselines.kinematic_n, b.baselines.kinematic_n);
  EXPECT_TRUE(same_bits(a.baselines.eq17_k1, b.baselines.eq17_k1));
  EXPECT_TRUE(same_bits(a.baselines.eq17_k2, b.baselines.eq17_k2));
  EXPECT_TRUE(same_bits(a.baselines.eq17_eb, b.baselines.eq17_eb));
  EXPECT_EQ(a.envelope.names, b.envelope.names);
  ASSERT_EQ(a.envelope.lo.size(), b.envelope.lo.size());
  for (std::size_t i = 0; i < a.envelope.lo.size(); ++i) {
    EXPECT_TRUE(same_bits(a.envelope.lo[i], b.envelope.lo[i]));
    EXPECT_TRUE(same_bits(a.envelope.hi[i], b.envelope.hi[i]));
  }
  EXPECT_EQ(a.trainer, b.trainer);
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(json::parse(a.summary_json), json::parse(b.summary_json));
}

std::string error_of(const std::string& text, const LoadExpectations& e = {}) {
  try {
    model_from_json_text(text, e);
  } catch (const ModelFileError& err) {
    return err.what();
  }
  return "no error";
}

TEST(ModelFile, RoundTripIsBitExact) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Model m = random_model(seed, seed != 2, seed != 3);
    // Awkward doubles: not representable in decimal, subnormal, huge.
    m.baselines.eq17_k1 = 0.1 + 0.2;
    m.baselines.eq17_k2 = 5e-324;
    m.baselines.eq17_eb = 1.7976931348623157e308;
    m.cascade.stage1.net.parameters()[0] = -1e-300;
    m.cascade.stage1.net.parameters()[1] = std::nextafter(1.0, 2.0);
    m.cascade.stage1.net.parameters()[2] = -0.0;
    m.slope_span = seed == 1 ? 0.0 : 0.19;  // written only when set (older files have none)
    const std::string text = model_to_json_text(m);
    EXPECT_EQ(text.find("slope_span") != std::string::npos, seed != 1);
    // stage 3's kinematic base: written only when set (seed 2, random_model)
    EXPECT_EQ(text.find("stage3_residual_dx_gain") != std::string::npos, seed == 2);
    const Model back = model_from_json_text(text, {});
    expect_same_model(m, back);
    EXPECT_TRUE(std::signbit(back.cascade.stage1.net.parameters()[2]));
    EXPECT_EQ(model_to_json_text(back), text);
  }
}

// Files are written at version 2, which builds that read only version 1
// refuse (they would ignore residual_all, the kinematic gain and slope_span
// and predict wrongly); a version-1 file is read as before, the keys of
// version 2 it carries included.
TEST(ModelFile, WritesVersion2AndReadsVersion1) {
  Model m = random_model(2, true, false);  // stage 2 residual_all, stage 3 kinematic gain
  m.slope_span = 0.19;
  json j = json::parse(model_to_json_text(m));
  EXPECT_EQ(j["version"], 2);
  EXPECT_EQ(kModelFormatVersion, 2);
  EXPECT_EQ(model_from_json_text(j.dump(), {}).format_version, 2);
  j["version"] = 1;
  const Model v1 = model_from_json_text(j.dump(), {});
  EXPECT_EQ(v1.format_version, 1);
  expect_same_model(m, v1);
  EXPECT_TRUE(v1.ensemble.members[2].stage2.residual_all);
  EXPECT_EQ(v1.slope_span, 0.19);
  // written again, it is a version-2 file
  EXPECT_EQ(json::parse(model_to_json_text(v1))["version"], 2);
  j["version"] = 3;
  EXPECT_EQ(error_of(j.dump(), {}), "version: unsupported version 3 (this build reads versions 1 to 2)");
}

TEST(ModelFile, RandomDoublesRoundTripBitExact) {
  std::mt19937_64 rng(7);
  Model m = random_model(4, false, false);
  auto& p = m.cascade.stage2.net.parameters();
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    double d;
    do {
      const std::uint64_t bits = rng();
      std::memcpy(&d, &bits, sizeof d);
    } while (!std::isfinite(d));
    p[i] = d;
  }
  const Model back = model_from_json_text(model_to_json_text(m), {});
  expect_same_net(m.cascade.stage2, back.cascade.stage2);
}

TEST(ModelFile, SaveAndLoadFile) {
  const Model m = random_model(5);
  const auto path =
      std::filesystem::temp_directory_path() / ("hc_model_file_" + std::to_string(::getpid()) + ".json");
  save_model(m, path.string());
  const Model back = load_model(path.string(), {});
  expect_same_model(m, back);
  std::filesystem::remove(path);
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".part"));
  try {
    load_model(path.string());
    FAIL() << "missing file loaded";
  } catch (const ModelFileError& e) {
    EXPECT_EQ(e.field(), "document");
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

TEST(ModelFile, ExpectationsOnHorizonAndRig) {
  const std::string text = model_to_json_text(random_model(6));
  LoadExpectations e;
  e.horizon = 0.1;
  e.rig = RigIdentity{"rig-A", 0.063, 0.036, 0.25};
  EXPECT_EQ(error_of(text, e), "no error");
  e.rig->id = "";  // id not compared when empty
  EXPECT_EQ(error_of(text, e), "no error");

  LoadExpectations h;
  h.horizon = 0.05;
  EXPECT_EQ(error_of(text, h).rfind("horizon: ", 0), 0u) << error_of(text, h);

  LoadExpectations bore;
  bore.rig = RigIdentity{"", 0.08, 0.036, 0.25};
  EXPECT_EQ(error_of(text, bore).rfind("rig.bore: ", 0), 0u) << error_of(text, bore);
  LoadExpectations stroke;
  stroke.rig = RigIdentity{"", 0.063, 0.036, 0.5};
  EXPECT_EQ(error_of(text, stroke).rfind("rig.stroke: ", 0), 0u);
  LoadExpectations rod;
  rod.rig = RigIdentity{"", 0.063, 0.030, 0.25};
  EXPECT_EQ(error_of(text, rod).rfind("rig.rod: ", 0), 0u);
  LoadExpectations id;
  id.rig = RigIdentity{"rig-B", 0.063, 0.036, 0.25};
  EXPECT_EQ(error_of(text, id).rfind("rig.id: ", 0), 0u);
}

struct Corruption {
  const char* name;
  std::function<void(json&)> edit;
  const char* field;  // the error message must start with "<field>: "
};

TEST(ModelFile, EveryCorruptionNamesTheField) {
  const json good = json::parse(model_to_json_text(random_model(8)));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Corruption> cases = {
      {"format", [](json& j) { j["format"] = "hydrocast.mlp"; }, "format"},
      {"no format", [](json& j) { j.erase("format"); }, "format"},
      {"version 3", [](json& j) { j["version"] = 3; }, "version"},
      {"version 0", [](json& j) { j["version"] = 0; }, "version"},
      {"version text", [](json& j) { j["version"] = "1"; }, "version"},
      {"no horizon", [](json& j) { j.erase("horizon"); }, "horizon"},
      {"horizon NaN", [&](json& j) { j["horizon"] = nan; }, "horizon"},
      {"horizon 0", [](json& j) { j["horizon"] = 0.0; }, "horizon"},
      {"stride text", [](json& j) { j["stride"] = "0.01"; }, "stride"},
      {"window negative", [](json& j) { j["window"] = -1.0; }, "window"},
      {"sample_period missing", [](json& j) { j.erase("sample_period"); }, "sample_period"},
      {"slope_span negative", [](json& j) { j["slope_span"] = -0.1; }, "slope_span"},
      {"residual_all text", [](json& j) { j["cascade"]["stage2"]["residual_all"] = "yes"; },
       "cascade.stage2.residual_all"},
      {"residual_all on stage 1", [](json& j) { j["cascade"]["stage1"]["residual_all"] = true; },
       "cascade.stage1.residual_all"},
      {"rig not object", [](json& j) { j["rig"] = 3; }, "rig"},
      {"rig bore", [](json& j) { j["rig"].erase("bore"); }, "rig.bore"},
      {"rig rod > bore", [](json& j) { j["rig"]["rod"] = 1.0; }, "rig.rod"},
      {"rig stroke NaN", [&](json& j) { j["rig"]["stroke"] = nan; }, "rig.stroke"},
      {"rig id number", [](json& j) { j["rig"]["id"] = 5; }, "rig.id"},
      {"trainer", [](json& j) { j.erase("trainer"); }, "trainer"},
      {"no cascade", [](json& j) { j.erase("cascade"); }, "cascade"},
      {"no stage2", [](json& j) { j["cascade"].erase("stage2"); }, "cascade.stage2"},
      {"stage1 weight NaN",
       [&](json& j) { j["cascade"]["stage1"]["net"]["layers"][0]["weights"][3][1] = nan; },
       "cascade.stage1.net.layers[0].weights[3][1]"},
      {"stage2 bias short", [](json& j) { j["cascade"]["stage2"]["net"]["layers"][1]["bias"].erase(2); },
       "cascade.stage2.net.layers[1].bias"},
      {"stage3 weights row short",
       [](json& j) { j["cascade"]["stage3"]["net"]["layers"][0]["weights"][0].erase(0); },
       "cascade.stage3.net.layers[0].weights[0]"},
      {"stage3 wrong inputs",
       [](json& j) {
         json& n = j["cascade"]["stage3"]["net"];
         n["inputs"] = 7;
         for (auto& row : n["layers"][0]["weights"]) row.erase(0);
         j["cascade"]["stage3"]["in"]["columns"].erase(0);
       },
       "cascade.stage3.net.inputs"},
      {"stage1 scaler column count", [](json& j) { j["cascade"]["stage1"]["in"]["columns"].erase(0); },
       "cascade.stage1.in.columns"},
      {"stage2 scaler max < min", [](json& j) { j["cascade"]["stage2"]["in"]["columns"][0]["max"] = -1e9; },
       "cascade.stage2.in.columns[0].max"},
      {"stage2 scaler min NaN", [&](json& j) { j["cascade"]["stage2"]["out"]["columns"][1]["min"] = nan; },
       "cascade.stage2.out.columns[1].min"},
      {"stage2 fixed horizon differs",
       [](json& j) { j["cascade"]["stage2"]["in"]["columns"][5]["value"] = 0.2; },
       "cascade.stage2.in.columns[5].value"},
      {"stage1 fixed window differs",
       [](json& j) { j["cascade"]["stage1"]["in"]["columns"][4]["value"] = 0.02; },
       "cascade.stage1.in.columns[4].value"},
      {"output fixed",
       [](json& j) {
         j["cascade"]["stage3"]["out"]["columns"][0] = {{"name", "x1"}, {"fixed", true}, {"value", 0.1}};
       },
       "cascade.stage3.out.columns[0].fixed"},
      {"net activation", [](json& j) { j["cascade"]["stage1"]["net"]["output_activation"] = "relu"; },
       "cascade.stage1.net.output_activation"},
      {"ensemble rule variable", [](json& j) { j["ensemble"]["rule"]["variable"] = "load"; },
       "ensemble.rule.variable"},
      {"ensemble thresholds count", [](json& j) { j["ensemble"]["rule"]["thresholds"] = {1.0}; },
       "ensemble.rule.thresholds"},
      {"ensemble thresholds order",
       [](json& j) {
         j["ensemble"]["rule"]["thresholds"] = {2.0, 1.0};
       },
       "ensemble.rule.thresholds[1]"},
      {"ensemble threshold NaN", [&](json& j) { j["ensemble"]["rule"]["thresholds"][0] = nan; },
       "ensemble.rule.thresholds[0]"},
      {"ensemble two members", [](json& j) { j["ensemble"]["members"].erase(2); }, "ensemble.members"},
      {"ensemble member weight",
       [](json& j) { j["ensemble"]["members"][1]["stage2"]["net"]["layers"][2]["bias"][0] = "x"; },
       "ensemble.members[1].stage2.net.layers[2].bias[0]"},
      {"single bp shape",
       [](json& j) {
         j["single_bp"]["out"]["columns"].push_back(
             {{"name", "y"}, {"fixed", false}, {"min", 0}, {"max", 1}});
       },
       "single_bp.out.columns"},
      {"single bp missing net", [](json& j) { j["single_bp"].erase("net"); }, "single_bp.net"},
      {"residual out of range", [](json& j) { j["cascade"]["stage3"]["residual_input"] = 8; },
       "cascade.stage3.residual_input"},
      {"residual not integer", [](json& j) { j["cascade"]["stage1"]["residual_input"] = 0.5; },
       "cascade.stage1.residual_input"},
      {"stage 3 dx gain negative", [](json& j) { j["cascade"]["stage3_residual_dx_gain"] = -2.0; },
       "cascade.stage3_residual_dx_gain"},
      {"stage 3 dx gain text", [](json& j) { j["cascade"]["stage3_residual_dx_gain"] = "2"; },
       "cascade.stage3_residual_dx_gain"},
      {"stage 3 dx gain without x0",
       [](json& j) {
         j["ensemble"]["members"][0]["stage3"]["residual_input"] = -1;
         j["ensemble"]["members"][0]["stage3_residual_dx_gain"] = 2.0;
       },
       "ensemble.members[0].stage3_residual_dx_gain"},
      {"slope input on stage 3",
       [](json& j) {
         j["cascade"]["stage3"]["residual_slope_input"] = 0;
         j["cascade"]["stage3"]["residual_slope_gain"] = 1.0;
       },
       "cascade.stage3.residual_slope_input"},
      {"baselines n", [](json& j) { j["baselines"]["kinematic_n"] = 1; }, "baselines.kinematic_n"},
      {"baselines k1", [&](json& j) { j["baselines"]["eq17_k1"] = nan; }, "baselines.eq17_k1"},
      {"envelope lo short", [](json& j) { j["envelope"]["lo"].erase(0); }, "envelope.lo"},
      {"envelope hi < lo", [](json& j) { j["envelope"]["hi"][2] = -1.0; }, "envelope.hi[2]"},
      {"envelope name number", [](json& j) { j["envelope"]["names"][1] = 1; }, "envelope.names[1]"},
      {"summary string", [](json& j) { j["summary"] = "text"; }, "summary"},
      {"document array", [](json& j) { j = json::array(); }, "document"},
  };
  for (const Corruption& c : cases) {
    json j = good;
    c.edit(j);
    const std::string msg = error_of(j.dump());
    EXPECT_EQ(msg.rfind(std::string(c.field) + ": ", 0), 0u) << c.name << ": " << msg;
  }
}

TEST(ModelFile, EveryTruncationIsAnError) {
  const std::string text = model_to_json_text(random_model(9, false, false));
  std::size_t n = 0;
  for (std::size_t len = 0; len < text.size(); len += 1 + len / 64) {
    const std::string msg = error_of(text.substr(0, len));
    EXPECT_EQ(msg.rfind("document: ", 0), 0u) << len << ": " << msg;
    ++n;
  }
  EXPECT_GT(n, 100u);
}

TEST(ModelFile, ByteFlipsNeverCrash) {
  const std::string text = model_to_json_text(random_model(10, true, true));
  std::mt19937_64 rng(11);
  int errors = 0;
  for (int i = 0; i < 300; ++i) {
    std::string t = text;
    for (int k = 0; k < 3; ++k) t[rng() % t.size()] = static_cast<char>(rng() % 128);
    const std::string msg = error_of(t);
    if (msg != "no error") {
      ++errors;
      EXPECT_NE(msg.find(": "), std::string::npos) << msg;
    }
  }
  EXPECT_GT(errors, 0);
}

TEST(ModelFile, RefusesToWriteAnInvalidModel) {
  Model m = random_model(12, false, false);
  m.horizon = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(model_to_json_text(m), ModelFileError);
  Model s = random_model(12, false, false);
  s.summary_json = "{not json";
  try {
    model_to_json_text(s);
    FAIL();
  } catch (const ModelFileError& e) {
    EXPECT_EQ(e.field(), "summary");
  }
}

}  // namespace
}  // namespace hydrocast::predict
