// SPDX-License-Identifier: GPL-3.0-or-later
// The text-stream profile and line parser (core/io/text_profile.hpp) against
// values written by hand: a microcontroller's CSV in ms, MPa, L/min, degC and
// mm; a German logger (';' and decimal comma, bar); raw ADC counts with a
// scale and an offset; a prefix filter; junk lines refused with their reason;
// profiles refused with the field named; the profile's JSON round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "io/text_profile.hpp"

using namespace hydrocast;
using namespace hydrocast::io;

namespace {

const char* kArduino = R"({
  "format": "hydrocast-text-profile", "name": "Arduino CSV",
  "columns": [{"channel": "t", "unit": "ms"}, {"channel": "pn", "unit": "MPa"}, {"channel": "pr", "unit": "MPa"},
              {"channel": "qs", "unit": "L/min"}, {"channel": "temp", "unit": "degC"}, {"channel": "x", "unit": "mm"}]
})";

std::string refusal(const std::string& json) {
  try {
    parse_text_profile(json);
  } catch (const TextProfileError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST(TextProfile, MicrocontrollerCsvInEngineeringUnits) {
  const TextProfile p = parse_text_profile(kArduino);
  ASSERT_EQ(p.columns.size(), 6u);
  EXPECT_TRUE(p.has_time());
  EXPECT_FALSE(p.has_seq());
  const TextLine l = parse_text_line(p, "12345,2.351,0.502,5.01,40.0,123.4\r\n");
  ASSERT_EQ(l.kind, TextLine::Kind::sample) << l.reason;
  EXPECT_DOUBLE_EQ(l.sample.t, 12.345);
  EXPECT_DOUBLE_EQ(l.sample.measured.pn, 2.351e6);
  EXPECT_DOUBLE_EQ(l.sample.measured.pr, 0.502e6);
  EXPECT_DOUBLE_EQ(l.sample.measured.qs, 5.01 / 60000.0);
  EXPECT_DOUBLE_EQ(l.sample.measured.temp, 40.0);
  EXPECT_DOUBLE_EQ(l.sample.measured.x, 0.1234);
  EXPECT_FALSE(l.has_seq);
}

TEST(TextProfile, GermanLoggerWithDecimalCommaInBar) {
  const TextProfile p = parse_text_profile(R"({"format": "hydrocast-text-profile", "delimiter": ";",
    "decimal": ",", "columns": ["seq", {"channel": "pn", "unit": "bar"}, {"channel": "x", "unit": "mm"}, "skip"]})");
  const TextLine l = parse_text_line(p, "17; 23,5 ;101,25;Status OK");
  ASSERT_EQ(l.kind, TextLine::Kind::sample) << l.reason;
  EXPECT_TRUE(l.has_seq);
  EXPECT_EQ(l.sample.seq, 17u);
  EXPECT_DOUBLE_EQ(l.sample.measured.pn, 23.5e5);
  EXPECT_DOUBLE_EQ(l.sample.measured.x, 0.10125);
  EXPECT_TRUE(std::isnan(l.sample.measured.qs));  // no flow meter: missing, not zero
  EXPECT_TRUE(std::isnan(l.sample.t));            // no time column: the host stamps it
}

TEST(TextProfile, RawCountsWithScaleAndOffset) {
  // a 12-bit ADC on a 4..20 mA transmitter: 819 counts = 0 MPa, 4095 counts = 25 MPa
  const double scale = 25.0 / (4095 - 819), offset = -819 * scale;
  std::ostringstream json;
  json.precision(17);
  json
      << R"({"format": "hydrocast-text-profile", "delimiter": "\t", "columns": [{"channel": "pn", "unit": "MPa",
      "scale": )"
      << scale << R"(, "offset": )" << offset << R"(}, {"channel": "x", "unit": "um"}]})";
  const TextProfile p = parse_text_profile(json.str());
  const TextLine a = parse_text_line(p, "819\t5000"), b = parse_text_line(p, "4095\t5000");
  ASSERT_EQ(a.kind, TextLine::Kind::sample) << a.reason;
  EXPECT_NEAR(a.sample.measured.pn, 0.0, 1.0);
  EXPECT_NEAR(b.sample.measured.pn, 25e6, 10.0);
  EXPECT_DOUBLE_EQ(a.sample.measured.x, 5e-3);
}

TEST(TextProfile, PrefixFiltersAndJunkIsRefusedWithItsReason) {
  TextProfile p = parse_text_profile(kArduino);
  p.prefix = "D,";
  EXPECT_EQ(parse_text_line(p, "# boot v1.2").kind, TextLine::Kind::ignored);
  EXPECT_EQ(parse_text_line(p, "").kind, TextLine::Kind::ignored);
  EXPECT_EQ(parse_text_line(p, "\r\n").kind, TextLine::Kind::ignored);
  EXPECT_EQ(parse_text_line(p, "D,1,2,3,4,5,6").kind, TextLine::Kind::sample);
  const TextLine cut = parse_text_line(p, "D,1,2,3");
  EXPECT_EQ(cut.kind, TextLine::Kind::malformed);
  EXPECT_EQ(cut.reason, "3 fields, the profile has 6");  // the prefix is not a field
  const TextLine bad = parse_text_line(p, "D,1,2,x3,4,5,6");
  EXPECT_EQ(bad.kind, TextLine::Kind::malformed);
  EXPECT_EQ(bad.reason, "field 3 'x3' is not a number");
  EXPECT_EQ(parse_text_line(p, "D,1,2,3,4,5,nan").kind, TextLine::Kind::malformed);
  EXPECT_EQ(parse_text_line(p, "D,1,2,3,4,5,1e999").kind, TextLine::Kind::malformed);
  p.prefix.clear();
  EXPECT_EQ(parse_text_line(p, "ERR sensor 3").kind, TextLine::Kind::malformed);  // every line is data
}

TEST(TextProfile, BadProfilesNameTheField) {
  EXPECT_EQ(refusal("[1]"), "not a JSON object");
  EXPECT_EQ(refusal(R"({"format": "x"})"), "format: must be \"hydrocast-text-profile\"");
  EXPECT_EQ(refusal(R"({"format": "hydrocast-text-profile"})"),
            "columns: missing (a list of {channel, unit, scale, offset})");
  EXPECT_EQ(refusal(R"({"format": "hydrocast-text-profile", "columns": ["pn", "x"]})"),
            "columns[0].unit: '' for pn (one of MPa, Pa, bar, kPa, psi)");
  EXPECT_EQ(refusal(R"({"format": "hydrocast-text-profile", "columns": [{"channel": "p1", "unit": "MPa"}]})"),
            "columns[0].channel: 'p1' is not one of t, seq, pn, pr, qs, temp, x, skip");
  EXPECT_EQ(refusal(R"({"format": "hydrocast-text-profile", "columns": [{"channel": "x", "unit": "in"}]})"),
            "columns[0].unit: 'in' for x (one of m, mm, um)");
  EXPECT_EQ(refusal(R"({"format": "hydrocast-text-profile", "columns": [{"channel": "x", "unit": "mm"},
            {"channel": "x", "unit": "m"}]})"),
            "columns[1].channel: x twice");
  EXPECT_EQ(refusal(R"({"format": "hydrocast-text-profile", "columns": [{"channel": "t", "unit": "s"}]})"),
            "columns: no x (the displacement is what HydroCast predicts)");
  EXPECT_EQ(refusal(R"({"format": "hydrocast-text-profile", "decimal": ";", "columns": ["x"]})"),
            "decimal: '.' or ','");
  EXPECT_EQ(
      refusal(R"({"format": "hydrocast-text-profile", "delimiter": ",", "decimal": ",", "columns": ["x"]})"),
      "decimal: the same as the delimiter");
  EXPECT_EQ(refusal(R"({"format": "hydrocast-text-profile", "delimiter": ",,", "columns": ["x"]})"),
            "delimiter: one character, not ',,'");
  EXPECT_EQ(
      refusal(
          R"({"format": "hydrocast-text-profile", "columns": [{"channel": "x", "unit": "mm", "scale": 0}]})"),
      "columns[0]: scale must be finite and not 0, offset finite");
  EXPECT_NE(
      refusal(R"({"format": "hydrocast-text-profile", "baud": "fast", "columns": ["x"]})").find("wrong type"),
      std::string::npos);
  EXPECT_NE(refusal("{").find("not JSON"), std::string::npos);
}

TEST(TextProfile, JsonRoundTrip) {
  TextProfile p = parse_text_profile(kArduino);
  p.prefix = "D,";
  p.delimiter = '\t';
  p.decimal = ',';
  p.columns[1].scale = 0.5;
  p.columns[1].offset = -1.0;
  const TextProfile q = parse_text_profile(text_profile_to_json(p));
  EXPECT_EQ(q.prefix, "D,");
  EXPECT_EQ(q.delimiter, '\t');
  EXPECT_EQ(q.decimal, ',');
  ASSERT_EQ(q.columns.size(), p.columns.size());
  for (std::size_t i = 0; i < p.columns.size(); ++i) {
    EXPECT_EQ(q.columns[i].channel, p.columns[i].channel);
    EXPECT_EQ(q.columns[i].unit, p.columns[i].unit);
    EXPECT_EQ(q.columns[i].scale, p.columns[i].scale);
    EXPECT_EQ(q.columns[i].offset, p.columns[i].offset);
  }
  EXPECT_EQ(text_profile_to_json(q), text_profile_to_json(p));
}
