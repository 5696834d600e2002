// SPDX-License-Identifier: GPL-3.0-or-later
// The import dialog's core: the sniffer's guesses on files in the manner of
// real exports, a header after a preamble, ISO date-times and microseconds,
// strokes cut by the stroke detector from a continuous log, set points typed
// in, progress and cancel, and the profile keys that carry them.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "data/csv.hpp"
#include "data/csv_sniff.hpp"
#include "data/lvm.hpp"
#include "data/stroke_detector.hpp"

namespace hydrocast {
namespace {

// a German spreadsheet export: a preamble, ';' between cells, a decimal comma, units in the header
const char* kGerman =
    "Messprotokoll;Prüfstand 3\n"
    "Datum;20.12.2026\n"
    "\n"
    "Zeit [s];P1 [bar];P2 [bar];Q [l/min];T [°C];Weg [mm]\n"
    "0,00;12,5;3,1;5,0;40,2;0,00\n"
    "0,01;12,6;3,1;5,0;40,2;0,25\n"
    "0,02;12,7;3,2;5,1;40,3;0,51\n";

TEST(CsvSniff, GermanSpreadsheetBehindAPreamble) {
  const CsvSniff s = sniff_csv(kGerman);
  EXPECT_EQ(s.delimiter, ';');
  EXPECT_TRUE(s.decimal_comma);
  EXPECT_EQ(s.header_line, 4u);
  ASSERT_EQ(s.header.size(), 6u);
  EXPECT_EQ(s.header[0], "Zeit [s]");
  EXPECT_EQ(s.header[5], "Weg [mm]");
  ASSERT_EQ(s.rows.size(), 3u);
  EXPECT_EQ(s.rows[1][5], "0,25");
  EXPECT_EQ(s.row_lines[0], 5u);

  // imported with what the sniffer found and a column map: the values in SI units
  ImportOptions o;
  o.delimiter = s.delimiter;
  o.decimal_comma = s.decimal_comma;
  o.header_line = s.header_line;
  o.column_map = {{"Zeit [s]", "t_s"},      {"P1 [bar]", "pn_bar"}, {"P2 [bar]", "pr_bar"},
                  {"Q [l/min]", "qs_Lmin"}, {"T [°C]", "T_C"},      {"Weg [mm]", "x_mm"}};
  o.set_load_pa = 2.5e6;
  o.set_flow_m3s = 5.0 / 6e4;
  o.set_temp_c = 40.0;
  const ParsedCsv p = parse_campaign_csv(kGerman, o);
  ASSERT_EQ(p.strokes.size(), 1u);
  ASSERT_EQ(p.strokes[0].samples.size(), 3u);
  EXPECT_DOUBLE_EQ(p.strokes[0].samples[2].measured.pn, 12.7e5);
  EXPECT_DOUBLE_EQ(p.strokes[0].samples[1].measured.x, 0.25e-3);
  EXPECT_DOUBLE_EQ(p.strokes[0].samples[2].t, 0.02);
  // the typed set points, as the file has no columns for them
  EXPECT_DOUBLE_EQ(p.strokes[0].condition.load_pa, 2.5e6);
  EXPECT_DOUBLE_EQ(p.strokes[0].condition.flow_m3s, 5.0 / 6e4);
  EXPECT_DOUBLE_EQ(p.strokes[0].condition.temp_c, 40.0);
  // an error still names the file's line and column
  std::string bad = kGerman;
  bad += "0,03;12,8;3,2;5,1;4O,3;0,77\n";  // a letter O for a zero
  try {
    parse_campaign_csv(bad, o);
    FAIL() << "no error";
  } catch (const CsvError& e) {
    EXPECT_EQ(e.row(), 8u);
    EXPECT_EQ(e.column(), "T [°C]");
  }
  // the header line past the end of the file
  o.header_line = 40;
  EXPECT_THROW(parse_campaign_csv(kGerman, o), CsvError);
}

TEST(CsvSniff, RawCountsTabSeparatedWithASampleIndex) {
  const std::string text =
      "index\tADC0\tADC1\tADC2\tADC3\n"
      "0\t512\t100\t2048\t7\n"
      "1\t513\t101\t2049\t9\n"
      "2\t515\t101\t2050\t12\n";
  const CsvSniff s = sniff_csv(text);
  EXPECT_EQ(s.delimiter, '\t');
  EXPECT_FALSE(s.decimal_comma);
  EXPECT_EQ(s.header_line, 1u);
  ASSERT_EQ(s.header.size(), 5u);
  EXPECT_EQ(s.header[4], "ADC3");
  // counts to units: 0..4095 counts for 0..25 MPa is 25/4095 MPa per count; a rate for the time
  ImportOptions o;
  o.delimiter = '\t';
  o.rate = 1000.0;
  o.column_map = {{"ADC0", "pn_MPa"}, {"ADC1", "pr_MPa"}, {"ADC2", "T_C"}, {"ADC3", "x_mm"}};
  o.scale = {{"ADC0", {25.0 / 4095, 0.0}}, {"ADC1", {25.0 / 4095, 0.0}}, {"ADC2", {0.05, -50.0}}};
  const ParsedCsv p = parse_campaign_csv(text, o);
  ASSERT_EQ(p.strokes.size(), 1u);
  const auto& k = p.strokes[0].samples;
  ASSERT_EQ(k.size(), 3u);
  EXPECT_NEAR(k[0].measured.pn, 512 * 25.0 / 4095 * 1e6, 1e-6);
  EXPECT_NEAR(k[2].measured.temp, 2050 * 0.05 - 50.0, 1e-12);
  EXPECT_DOUBLE_EQ(k[2].t, 0.002);
  EXPECT_TRUE(std::isnan(k[0].measured.qs));  // no flow meter
  ASSERT_EQ(p.missing_channels.size(), 1u);
  EXPECT_EQ(p.missing_channels[0], "qs");
  EXPECT_EQ(p.ignored_columns, std::vector<std::string>{"index"});
}

TEST(CsvSniff, MicrocontrollerLogWithJunkLines) {
  // a board that prints a banner, then a header, then samples, with a reset message among them
  const std::string text =
      "HydroDAQ v0.3 booting\n"
      "ADC ready\n"
      "t,p1,p2,q,T,x\n"
      "0.000,1.20,0.31,5.00,40.1,0.00\n"
      "0.010,1.21,0.31,5.00,40.1,0.50\n"
      "brown-out reset\n"
      "0.020,1.22,0.32,5.01,40.1,1.00\n";
  const CsvSniff s = sniff_csv(text);
  EXPECT_EQ(s.delimiter, ',');
  EXPECT_FALSE(s.decimal_comma);
  EXPECT_EQ(s.header_line, 3u);
  EXPECT_EQ(s.header[0], "t");
  ImportOptions o;
  o.header_line = s.header_line;
  o.column_map = {{"t", "t_s"},     {"p1", "pn_MPa"}, {"p2", "pr_MPa"},
                  {"q", "qs_Lmin"}, {"T", "T_C"},     {"x", "x_mm"}};
  try {
    parse_campaign_csv(text, o);
    FAIL() << "the junk line was read";
  } catch (const CsvError& e) {
    EXPECT_EQ(e.row(), 6u) << e.what();  // refused, naming the line
  }
}

TEST(CsvSniff, NumbersAndSplitting) {
  EXPECT_TRUE(looks_numeric("-1.5e-3", false));
  EXPECT_TRUE(looks_numeric("1,5", true));
  EXPECT_FALSE(looks_numeric("1,5", false));
  EXPECT_FALSE(looks_numeric("1.2.3", false));
  EXPECT_FALSE(looks_numeric("x", false));
  EXPECT_FALSE(looks_numeric("", false));
  const CsvSniff s = split_csv("\"a;b\";c\n1;2\n", ';', 1);
  ASSERT_EQ(s.header.size(), 2u);
  EXPECT_EQ(s.header[0], "a;b");
}

TEST(CsvIso, DateTimesAgainstHandValues) {
  // 2000-03-01 is day 11017 since 1970-01-01 (30 years of 365 days, 7 leap days, Jan and Feb 2000)
  auto t = parse_iso_datetime("2000-03-01T00:00:00Z");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->first, 11017LL * 86400);
  t = parse_iso_datetime("1970-01-01 01:00:00.25+01:00");  // an hour east of UTC: the epoch itself
  ASSERT_TRUE(t);
  EXPECT_EQ(t->first, 0);
  EXPECT_DOUBLE_EQ(t->second, 0.25);
  t = parse_iso_datetime("2026-12-20T18:43:43,5");
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(t->second, 0.5);
  for (const char* bad : {"2026-13-01T00:00:00", "2026-12-20", "2026-12-20T18:43", "2026-12-20T18:43:43x",
                          "20.12.2026 18:43:43"})
    EXPECT_FALSE(parse_iso_datetime(bad)) << bad;
}

TEST(CsvIso, TimeColumnOfDateTimesAndMicroseconds) {
  const std::string text =
      "when,pn_MPa,pr_MPa,T_C,x_mm\n"
      "2026-12-20T23:59:59.990Z,1,0.3,40,0\n"
      "2026-12-21T00:00:00.000Z,1,0.3,40,0.5\n"  // across midnight
      "2026-12-21T00:00:00.010Z,1,0.3,40,1.0\n";
  ImportOptions o;
  o.iso_time = true;
  o.column_map = {{"when", "t_s"}};
  const ParsedCsv p = parse_campaign_csv(text, o);
  ASSERT_EQ(p.strokes[0].samples.size(), 3u);
  EXPECT_DOUBLE_EQ(p.strokes[0].samples[0].t, 0.0);
  EXPECT_NEAR(p.strokes[0].samples[1].t, 0.010, 1e-12);
  EXPECT_NEAR(p.strokes[0].samples[2].t, 0.020, 1e-12);
  // a cell that is no date-time names its line and column
  try {
    parse_campaign_csv(text + "21.12.2026 00:00:01,1,0.3,40,1.5\n", o);
    FAIL() << "no error";
  } catch (const CsvError& e) {
    EXPECT_EQ(e.row(), 5u);
    EXPECT_EQ(e.column(), "when");
  }
  const ParsedCsv us = parse_campaign_csv("t_us,pn_MPa,pr_MPa,T_C,x_mm\n0,1,0.3,40,0\n2500,1,0.3,40,1\n");
  EXPECT_DOUBLE_EQ(us.strokes[0].samples[1].t, 2.5e-3);
}

/// A continuous log: rest, a stroke at `v` mm/s for `run` s, rest, and again; 100 Hz.
std::string two_strokes(bool end_in_stroke) {
  std::string s = "t_s,pn_MPa,pr_MPa,qs_Lmin,T_C,x_mm\n";
  double x = 0;
  int k = 0;
  auto row = [&](double t) {
    char b[128];
    std::snprintf(b, sizeof b, "%.2f,2,0.3,5,40,%.4f\n", t, x);
    s += b;
  };
  auto rest = [&](double dur) {
    for (int i = 0; i < static_cast<int>(dur * 100); ++i, ++k) row(k * 0.01);
  };
  auto move = [&](double dur, double v) {
    for (int i = 0; i < static_cast<int>(dur * 100); ++i, ++k) {
      x += v * 0.01;
      row(k * 0.01);
    }
  };
  rest(1.0);
  move(1.0, 100.0);  // 0 -> 100 mm from t = 1.0 s
  rest(1.0);
  move(0.5, -200.0);  // back (a retraction is no stroke)
  rest(1.0);
  move(1.0, 50.0);  // 0 -> 50 mm from t = 4.5 s
  if (!end_in_stroke) rest(1.0);
  return s;
}

TEST(CsvDetect, StrokesCutFromAContinuousLog) {
  ImportOptions o;
  o.detect_strokes = true;
  o.set_load_pa = 3e6;
  const std::string text = two_strokes(false);
  const ParsedCsv p = parse_campaign_csv(text, o);
  ASSERT_EQ(p.strokes.size(), 2u);
  // the detector starts a stroke at the first sample 0.2 mm above rest while moving: the first sample of
  // each extension (1 mm per sample at 100 mm/s, 0.5 mm at 50 mm/s)
  EXPECT_NEAR(p.strokes[0].t_start, 1.0, 1e-9);
  EXPECT_NEAR(p.strokes[1].t_start, 4.5, 1e-9);
  for (const Stroke& k : p.strokes) {
    EXPECT_EQ(k.status, StrokeStatus::complete);
    EXPECT_DOUBLE_EQ(k.condition.load_pa, 3e6);
  }
  // the stroke ends once the speed (the change over 50 ms) has been below 0.5 mm/s for 0.2 s: the last
  // moving sample is at 1.99 s, so at 1.99 + 0.05 + 0.2 s; every sample is in a stroke or kept unassigned
  EXPECT_NEAR(p.strokes[0].samples.back().measured.x, 100e-3, 1e-9);
  EXPECT_NEAR(p.strokes[0].samples.back().t, 1.99 + 0.05 + 0.2, 0.011);
  size_t n = p.unassigned.size();
  for (const Stroke& k : p.strokes) n += k.samples.size();
  EXPECT_EQ(n, p.rows);
  // the same samples through the detector directly cut at the same samples (one detector, one rule)
  o.detect_strokes = false;
  const ParsedCsv whole = parse_campaign_csv(text, o);
  StrokeDetector det;
  int starts = 0;
  for (const Sample& s : whole.strokes[0].samples)
    if (det.feed(s) == StrokeDetector::Step::started) {
      ASSERT_LT(starts, 2);
      EXPECT_DOUBLE_EQ(s.t, p.strokes[static_cast<size_t>(starts)].t_start);
      ++starts;
    }
  EXPECT_EQ(starts, 2);
  // a file that ends during a stroke: that stroke is stored as aborted
  o.detect_strokes = true;
  const ParsedCsv cut = parse_campaign_csv(two_strokes(true), o);
  ASSERT_EQ(cut.strokes.size(), 2u);
  EXPECT_EQ(cut.strokes[1].status, StrokeStatus::aborted);
  // no stroke at all: a clear error naming the displacement column
  try {
    parse_campaign_csv("t_s,pn_MPa,pr_MPa,T_C,x_mm\n0,1,0.3,40,0\n0.01,1,0.3,40,0\n", o);
    FAIL() << "no error";
  } catch (const CsvError& e) {
    EXPECT_EQ(e.column(), "x_mm");
  }
  // detection and a stroke_id column exclude each other
  EXPECT_THROW(parse_campaign_csv("stroke_id,t_s,pn_MPa,pr_MPa,T_C,x_mm\n1,0,1,0.3,40,0\n", o), CsvError);
}

TEST(CsvProgress, ReportsAndCancels) {
  std::string text = "t_s,pn_MPa,pr_MPa,T_C,x_mm\n";
  for (int i = 0; i < 20000; ++i) text += std::to_string(i * 0.001) + ",1,0.3,40,0\n";
  ImportOptions o;
  std::vector<double> seen;
  o.progress = [&](double f) {
    seen.push_back(f);
    return true;
  };
  const ParsedCsv p = parse_campaign_csv(text, o);
  EXPECT_EQ(p.rows, 20000u);
  ASSERT_EQ(seen.size(), 20000u / 4096);
  for (size_t k = 1; k < seen.size(); ++k) EXPECT_GT(seen[k], seen[k - 1]);
  EXPECT_GT(seen.front(), 0.0);
  EXPECT_LT(seen.back(), 1.0);
  o.progress = [](double f) { return f < 0.5; };
  EXPECT_THROW(parse_campaign_csv(text, o), CsvCancelled);
}

TEST(CsvProfile, TheDialogsKeysRoundTrip) {
  ImportOptions o;
  o.delimiter = ';';
  o.decimal_comma = true;
  o.header_line = 4;
  o.iso_time = true;
  o.detect_strokes = true;
  o.set_load_pa = 2.5e6;
  o.set_flow_m3s = 5.0 / 6e4;
  o.set_temp_c = 40.0;
  o.column_map = {{"Zeit", "t_s"}};
  o.skip_columns = {"pn_MPa"};
  o.scale = {{"P1", {0.5, 1.0}}};
  const ImportOptions b = parse_import_profile(import_profile_to_json(o));
  EXPECT_EQ(b.delimiter, ';');
  EXPECT_TRUE(b.decimal_comma && b.iso_time && b.detect_strokes);
  EXPECT_EQ(b.header_line, 4u);
  EXPECT_NEAR(b.set_load_pa, 2.5e6, 1e-6);
  EXPECT_NEAR(b.set_flow_m3s, 5.0 / 6e4, 1e-18);
  EXPECT_DOUBLE_EQ(b.set_temp_c, 40.0);
  EXPECT_EQ(b.column_map, o.column_map);
  EXPECT_EQ(b.scale, o.scale);
  EXPECT_EQ(b.skip_columns, o.skip_columns);
  // a skipped column is not read although its name is a HydroCast column
  ImportOptions skip;
  skip.skip_columns = {"qs_Lmin"};
  const ParsedCsv p = parse_campaign_csv("t_s,pn_MPa,pr_MPa,qs_Lmin,T_C,x_mm\n0,1,0.3,bad,40,0\n", skip);
  EXPECT_TRUE(std::isnan(p.strokes[0].samples[0].measured.qs));
  EXPECT_EQ(p.ignored_columns, std::vector<std::string>{"qs_Lmin"});
  // name and header are accepted and change nothing; bad values name their key
  EXPECT_NO_THROW(parse_import_profile(
      R"({"format": "hydrocast-import-profile", "name": "rig 3", "header": ["a", "b"]})"));
  for (const char* bad : {R"({"format": "hydrocast-import-profile", "header_line": 0})",
                          R"({"format": "hydrocast-import-profile", "set_points": {"load_bar": 3}})",
                          R"({"format": "hydrocast-import-profile", "header": "a,b"})"}) {
    try {
      parse_import_profile(bad);
      ADD_FAILURE() << bad;
    } catch (const CsvError& e) {
      EXPECT_FALSE(e.column().empty()) << bad;
    }
  }
}

/// A LabVIEW measurement file laid out as NI's specification of the format describes it: the file
/// header (tag, separator, value), segments each with its header, its column names (X_Value when
/// there is an x column, the channels, Comment) and rows written with six decimals; a special block
/// between the segments. `p0` is the first row's P1 in bar; P1 rises 0.01 bar and Weg 0.5 mm a row.
std::string lvm_file(char sep, bool comma, bool x_col, int segments, int rows, double dx = 0.01) {
  const std::string S(1, sep);
  auto num = [&](double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.6f", v);
    std::string t = b;
    if (comma)
      for (char& c : t)
        if (c == '.') c = ',';
    return t;
  };
  std::string f = "LabVIEW Measurement" + S + "\r\n";
  for (const auto& [t, v] :
       std::vector<std::pair<std::string, std::string>>{{"Writer_Version", "2"},
                                                        {"Reader_Version", "2"},
                                                        {"Separator", sep == '\t' ? "Tab" : "Comma"},
                                                        {"Decimal_Separator", comma ? "," : "."},
                                                        {"Multi_Headings", "No"},
                                                        {"X_Columns", x_col ? "One" : "No"},
                                                        {"Time_Pref", "Relative"},
                                                        {"Operator", "rig"},
                                                        {"Date", "2026/12/20"},
                                                        {"Time", "18:43:43.1234"}})
    f += t + S + v + "\r\n";
  f += "***End_of_Header***" + S + "\r\n" + S + "\r\n";
  int k = 0;
  for (int seg = 0; seg < segments; ++seg) {
    if (seg == 1) f += "***Start_Special***\r\nNote" + S + "pump restarted\r\n***End_Special***\r\n";
    auto row5 = [&](const std::string& tag, const std::string& v) {
      f += tag;
      for (int c = 0; c < 5; ++c) f += S + v;
      f += "\r\n";
    };
    f += "Channels" + S + "5\r\n";
    row5("Samples", std::to_string(rows));
    row5("Date", "2026/12/20");
    row5("Time", "18:43:43.1234");
    f += "Y_Unit_Label" + S + "bar" + S + "bar" + S + "L/min" + S + "C" + S + "mm\r\n";
    row5("X_Dimension", "Time");
    row5("X0", num(seg * rows * dx));
    row5("Delta_X", num(dx));
    f += "***End_of_Header***" + S + "\r\n";
    f += std::string(x_col ? "X_Value" + S : "") + "P1" + S + "P2" + S + "Q" + S + "T" + S + "Weg" + S +
         "Comment\r\n";
    for (int r = 0; r < rows; ++r, ++k) {
      if (x_col) f += num(k * dx) + S;
      f += num(12.5 + 0.01 * k) + S + num(3.1) + S + num(5.0) + S + num(40.2) + S + num(0.5 * k);
      if (r == 3) f += S + "valve closed";  // the one row with a comment
      f += "\r\n";
    }
  }
  return f;
}

ImportOptions lvm_map(bool x_col) {
  ImportOptions o;
  o.column_map = {{"P1", "pn_bar"}, {"P2", "pr_bar"}, {"Q", "qs_Lmin"}, {"T", "T_C"}, {"Weg", "x_mm"}};
  if (x_col) o.column_map["X_Value"] = "t_s";
  return o;
}

TEST(CsvLvm, TabsDecimalCommaTwoSegmentsAndASpecialBlock) {
  const std::string f = lvm_file('\t', true, true, 2, 50);
  ASSERT_TRUE(is_lvm(f));
  const LvmLayout l = lvm_layout(f);
  EXPECT_EQ(l.delimiter, '\t');
  EXPECT_TRUE(l.decimal_comma);
  EXPECT_EQ(l.header_line, 23u);  // 11 header tags, End_of_Header, a blank line, 9 segment lines, names
  EXPECT_EQ(l.segments, 2u);
  EXPECT_TRUE(l.comment_column);
  ASSERT_EQ(l.skipped.size(), 2u);  // the special block and the second segment's header
  // the sniffer takes the file's word for it
  const CsvSniff s = sniff_csv(f);
  EXPECT_TRUE(s.lvm);
  EXPECT_EQ(s.header_line, 23u);
  EXPECT_TRUE(s.decimal_comma);
  EXPECT_EQ(s.header.front(), "X_Value");
  // every row of both segments, in order, the values as written; options of another file are overridden
  ImportOptions o = lvm_map(true);
  o.delimiter = ';';
  const ParsedCsv p = parse_campaign_csv(f, o);
  ASSERT_EQ(p.strokes.size(), 1u);
  const auto& k = p.strokes[0].samples;
  ASSERT_EQ(k.size(), 100u);
  for (size_t i = 0; i < k.size(); ++i) {
    EXPECT_NEAR(k[i].t, 0.01 * static_cast<double>(i), 1e-9);
    EXPECT_NEAR(k[i].measured.pn, (12.5 + 0.01 * static_cast<double>(i)) * 1e5, 1e-6);
    EXPECT_NEAR(k[i].measured.x, 0.5e-3 * static_cast<double>(i), 1e-12);
  }
  EXPECT_EQ(p.ignored_columns, std::vector<std::string>{"Comment"});
}

TEST(CsvLvm, CommaSeparatedWithoutAnXColumn) {
  const std::string f = lvm_file(',', false, false, 1, 40, 0.001);
  const LvmLayout l = lvm_layout(f);
  EXPECT_EQ(l.delimiter, ',');
  EXPECT_FALSE(l.x_column);
  EXPECT_DOUBLE_EQ(l.delta_x, 0.001);
  const ParsedCsv p = parse_campaign_csv(f, lvm_map(false));
  const auto& k = p.strokes.at(0).samples;
  ASSERT_EQ(k.size(), 40u);
  EXPECT_NEAR(k[39].t, 0.039, 1e-12);  // k * Delta_X
}

TEST(CsvLvm, WhatIsNotReadIsRefusedNamingTheLine) {
  std::string multi = lvm_file('\t', false, true, 1, 5);
  multi.replace(multi.find("X_Columns\tOne"), 13, "X_Columns\tMulti");
  try {
    lvm_layout(multi);
    FAIL();
  } catch (const CsvError& e) {
    EXPECT_EQ(e.row(), 7u);
    EXPECT_EQ(e.column(), "X_Columns");
  }
  // a second segment of other channels
  std::string other = lvm_file('\t', false, true, 2, 5);
  const size_t second = other.rfind("X_Value\tP1");
  other.replace(second, 10, "X_Value\tP9");
  EXPECT_THROW(parse_campaign_csv(other, lvm_map(true)), CsvError);
  // a junk row inside a segment: its line named
  std::string junk = lvm_file('\t', false, true, 1, 5);
  junk.insert(junk.rfind("0.040000"), "overrange\r\n");
  try {
    parse_campaign_csv(junk, lvm_map(true));
    FAIL();
  } catch (const CsvError& e) {
    EXPECT_EQ(e.row(), 28u) << e.what();  // names on line 23, rows from 24: the fifth row's line
  }
}

}  // namespace
}  // namespace hydrocast
