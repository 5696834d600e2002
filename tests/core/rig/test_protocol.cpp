// SPDX-License-Identifier: GPL-3.0-or-later
// The protocol file and the test matrix arithmetic of docs/rig.md.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "rig/campaign_runner.hpp"
#include "rig/protocol.hpp"
#include "rig_test_util.hpp"

using namespace hydrocast;
using namespace hydrocast::rig;

TEST(Protocol, ShippedFileIsThePaperProtocol) {
  const Protocol p = load_protocol_file(hctest::source_dir() + "/resources/protocols/paper.json");
  EXPECT_EQ(protocol_to_json(p), protocol_to_json(paper_protocol()));
  EXPECT_EQ(p.steps.size(), 10u);
}

TEST(Protocol, MatrixIs18Loads30Temperatures5Flows) {
  const Protocol p = paper_protocol();
  const auto m = p.matrix();
  ASSERT_EQ(m.size(), 18u * 30u * 5u);
  EXPECT_NEAR(m.front().load_pa, 1.5e6, 1e-6);
  EXPECT_NEAR(m[17].load_pa, 10e6, 1e-6);  // loads inner, 0.5 MPa steps
  EXPECT_NEAR(m[18].flow_m3s, 5e-3 / 60, 1e-12);
  EXPECT_NEAR(m.front().temp_c, 24.0, 0);
  EXPECT_NEAR(m.back().temp_c, 53.0, 0);
  EXPECT_TRUE(m[4 * 18].valve8_only);  // 2 L/min on valve 8 alone
  EXPECT_NEAR(m[4 * 18].flow_m3s, 2e-3 / 60, 1e-12);
  EXPECT_FALSE(m[3 * 18].valve8_only);
  for (size_t i = 0; i < m.size(); ++i) EXPECT_EQ(m[i].index, static_cast<int>(i));
}

TEST(Protocol, ErrorsNameTheField) {
  auto j = nlohmann::json::parse(protocol_to_json(paper_protocol()));
  j["matrix"]["load_MPa"][3] = "x";
  try {
    parse_protocol_json(j.dump());
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.field, "matrix.load_MPa[3]");
  }
  j = nlohmann::json::parse(protocol_to_json(paper_protocol()));
  j["recording"]["record_to_mm"] = 1.0;
  EXPECT_THROW(parse_protocol_json(j.dump()), ProtocolError);
  j = nlohmann::json::parse(protocol_to_json(paper_protocol()));
  j["validation"].erase("max_flow_cv");
  try {
    parse_protocol_json(j.dump());
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.field, "validation.max_flow_cv");
  }
}

TEST(Validation, RejectsUnstableFlowAndIncompleteStrokes) {
  const Protocol p = paper_protocol();
  Stroke s;
  s.condition.flow_m3s = 1e-4;
  for (int i = 0; i < 200; ++i) {
    Sample m;
    m.t = i * 0.01;
    m.measured = {5e6, 0.2e6, 1e-4, 40.0, 0.006 + i * 0.234 / 199};
    s.samples.push_back(m);
  }
  EXPECT_EQ(validate_stroke(s, p), "");
  Stroke wobbly = s;
  for (size_t i = 0; i < wobbly.samples.size(); ++i) wobbly.samples[i].measured.qs *= (i % 2 ? 1.2 : 0.8);
  EXPECT_NE(validate_stroke(wobbly, p).find("flow not stable"), std::string::npos);
  Stroke short_ = s;
  short_.samples.resize(100);
  EXPECT_NE(validate_stroke(short_, p).find("incomplete"), std::string::npos);
  Stroke hot = s;
  for (size_t i = 0; i < hot.samples.size(); ++i) hot.samples[i].measured.temp += i * 0.01;
  EXPECT_NE(validate_stroke(hot, p).find("temperature not stable"), std::string::npos);
  Stroke holes = s;
  for (size_t i = 0; i < 10; ++i) holes.samples[i * 7].measured.pn = kNaN;
  EXPECT_NE(validate_stroke(holes, p).find("missing values"), std::string::npos);
}
