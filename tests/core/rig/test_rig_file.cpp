// SPDX-License-Identifier: GPL-3.0-or-later
// The rig file: shipped defaults, round trip, and errors that name the field.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "rig/rig_config.hpp"
#include "rig_test_util.hpp"

using namespace hydrocast::rig;
using nlohmann::json;

namespace {
std::string paper_file() { return hctest::source_dir() + "/resources/rigs/paper.json"; }

std::string error_of(const json& j) {
  try {
    parse_rig_json(j.dump());
  } catch (const RigFileError& e) {
    return e.what();
  }
  return "";
}
std::string error_of_text(const std::string& t) {
  try {
    parse_rig_json(t);
  } catch (const RigFileError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(RigFile, ShippedPaperRigHoldsTheDefaults) {
  const RigConfig r = load_rig_file(paper_file());
  EXPECT_EQ(rig_to_json(r), rig_to_json(default_rig()));
  EXPECT_DOUBLE_EQ(r.cylinder.bore, 0.050);
  EXPECT_DOUBLE_EQ(r.cylinder.rod, 0.028);
  EXPECT_DOUBLE_EQ(r.cylinder.stroke, 0.250);
  EXPECT_DOUBLE_EQ(r.cylinder.k1_ref, 2e-13);
  EXPECT_DOUBLE_EQ(r.oil.bulk_modulus, 1.5e9);
  EXPECT_DOUBLE_EQ(r.oil.air_fraction, 0.005);
  EXPECT_DOUBLE_EQ(r.valve7.natural_frequency, 100.0);
  EXPECT_NEAR(r.relief23.set_pressure, 12e6, 1e-6);
}

TEST(RigFile, WornSealVariantHasTenfoldInternalLeakage) {
  const RigConfig p = load_rig_file(paper_file());
  const RigConfig w = load_rig_file(hctest::source_dir() + "/resources/rigs/worn-seal.json");
  EXPECT_NEAR(w.cylinder.k1_ref, 10.0 * p.cylinder.k1_ref, 1e-25);
  EXPECT_NE(w.id, p.id);
}

TEST(RigFile, RoundTrip) {
  const std::string a = rig_to_json(default_rig());
  EXPECT_EQ(rig_to_json(parse_rig_json(a)), a);
}

TEST(RigFile, ErrorsNameTheField) {
  const json base = json::parse(rig_to_json(default_rig()));
  json j = base;
  j["cylinder"].erase("bore_mm");
  EXPECT_NE(error_of(j).find("cylinder.bore_mm: missing"), std::string::npos) << error_of(j);
  j = base;
  j["oil"]["bulk_modulus_MPa"] = "hard";
  EXPECT_NE(error_of(j).find("oil.bulk_modulus_MPa: expected a number"), std::string::npos);
  j = base;
  j["valve_7"]["damping"] = -1.0;
  EXPECT_NE(error_of(j).find("valve_7.damping: value -1 outside"), std::string::npos) << error_of(j);
  j = base;
  j["cylinder"]["rod_mm"] = 60.0;
  EXPECT_NE(error_of(j).find("cylinder.rod_mm"), std::string::npos);
  j = base;
  j.erase("sensors");
  EXPECT_NE(error_of(j).find("sensors: missing section"), std::string::npos) << error_of(j);
  j = base;
  j["version"] = 7;
  EXPECT_NE(error_of(j).find("version: unsupported version 7"), std::string::npos);
  j = base;
  j["sensors"]["x"]["bits"] = 2.5;
  EXPECT_NE(error_of(j).find("sensors.x.bits: expected an integer"), std::string::npos);
  EXPECT_NE(error_of(json::array()).find("must be a JSON object"), std::string::npos);
  try {
    parse_rig_json("{\"format\": ");
    FAIL();
  } catch (const RigFileError& e) {
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos);
  }
  EXPECT_THROW(load_rig_file("/nonexistent/rig.json"), RigFileError);
  // a number beyond double's range is refused as bad JSON (found by fuzzing)
  EXPECT_NE(error_of_text("{\"format\": \"hydrocast-rig\", \"version\": 1e400}").find("not valid JSON"),
            std::string::npos);
}
