// SPDX-License-Identifier: GPL-3.0-or-later
#include "data/csv.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <random>
#include <sstream>
#include <string>

#include "data/campaign_store.hpp"
#include "temp_path.hpp"

namespace hydrocast {
namespace {

using test::TempPath;

/// Bit-for-bit equality, with every NaN equal to every NaN.
bool bits_equal(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

::testing::AssertionResult same_stroke(const Stroke& a, const Stroke& b) {
  if (!(a.condition.index == b.condition.index && bits_equal(a.condition.load_pa, b.condition.load_pa) &&
        bits_equal(a.condition.flow_m3s, b.condition.flow_m3s) &&
        bits_equal(a.condition.temp_c, b.condition.temp_c) &&
        a.condition.valve8_only == b.condition.valve8_only)) {
    return ::testing::AssertionFailure() << "conditions differ";
  }
  if (a.status != b.status) return ::testing::AssertionFailure() << "status differs";
  if (a.samples.size() != b.samples.size()) return ::testing::AssertionFailure() << "sample counts differ";
  for (size_t i = 0; i < a.samples.size(); ++i) {
    const Sample& x = a.samples[i];
    const Sample& y = b.samples[i];
    if (!bits_equal(x.t, y.t) || x.epoch != y.epoch || x.seq != y.seq) {
      return ::testing::AssertionFailure() << "sample " << i << ": t/epoch/seq";
    }
    for (int c = 0; c < kChannelCount; ++c) {
      const auto ch = static_cast<Channel>(c);
      if (!bits_equal(x.measured[ch], y.measured[ch]) || !bits_equal(x.truth[ch], y.truth[ch])) {
        return ::testing::AssertionFailure()
               << "sample " << i << " channel " << c << ": " << x.measured[ch] << " vs " << y.measured[ch];
      }
    }
  }
  return ::testing::AssertionSuccess();
}

CsvError csv_error_of(const std::string& text, const ImportOptions& opt = {}) {
  try {
    (void)parse_campaign_csv(text, opt);
  } catch (const CsvError& e) {
    return e;
  }
  ADD_FAILURE() << "no CsvError for:\n" << text;
  return CsvError(0, "", "none");
}

const std::string kMinimalHeader = "t_s,pn_MPa,pr_MPa,qs_Lmin,T_C,x_mm\n";

TEST(CsvUnits, ConvertToSiAgainstHandValues) {
  EXPECT_EQ(parse_csv_value("1", "bar"), 1e5);  // 1 bar = 0.1 MPa = 1e5 Pa
  EXPECT_EQ(parse_csv_value("0.1", "MPa"), 1e5);
  EXPECT_EQ(parse_csv_value("100", "kPa"), 1e5);
  EXPECT_EQ(parse_csv_value("100000", "Pa"), 1e5);
  EXPECT_EQ(parse_csv_value("60", "Lmin"), 1e-3);  // 60 L/min = 1 L/s = 1e-3 m^3/s
  EXPECT_EQ(parse_csv_value("6", "Lmin"), 1e-4);
  EXPECT_EQ(parse_csv_value("1", "Lmin"), 1.0 / 60000.0);  // not a finite decimal: correctly rounded
  EXPECT_EQ(parse_csv_value("1e-3", "m3s"), 1e-3);
  EXPECT_EQ(parse_csv_value("239.746", "mm"), 0.239746);
  EXPECT_EQ(parse_csv_value("0.25", "m"), 0.25);
  EXPECT_EQ(parse_csv_value("53", "C"), 53.0);
  EXPECT_EQ(parse_csv_value("6", "ms"), 0.006);
  EXPECT_EQ(parse_csv_value(" 1.5E+1 ", "s"), 15.0);
  EXPECT_TRUE(std::isnan(parse_csv_value("", "s")));
  EXPECT_THROW(parse_csv_value("1,5", "s"), std::invalid_argument);
  EXPECT_THROW(parse_csv_value("1", "psi"), std::invalid_argument);
}

TEST(CsvUnits, ConversionInsideTheParser) {
  const auto p =
      parse_campaign_csv("t_ms,pn_bar,pr_kPa,qs_Lmin,T_C,x_m,x_true_mm\n6,1,150,60,40.5,0.1,100\n");
  ASSERT_EQ(p.strokes.size(), 1u);
  const Sample& s = p.strokes[0].samples.at(0);
  EXPECT_EQ(s.t, 0.006);
  EXPECT_EQ(s.measured.pn, 1e5);
  EXPECT_EQ(s.measured.pr, 1.5e5);
  EXPECT_EQ(s.measured.qs, 1e-3);
  EXPECT_EQ(s.measured.temp, 40.5);
  EXPECT_EQ(s.measured.x, 0.1);
  EXPECT_EQ(s.truth.x, 0.1);
  EXPECT_TRUE(std::isnan(s.truth.pn));  // true channels are optional
}

TEST(CsvUnits, FormatsExactDecimals) {
  EXPECT_EQ(format_csv_value(2600000.5, "MPa"), "2.6000005");
  EXPECT_EQ(format_csv_value(1e5, "MPa"), "0.1");
  EXPECT_EQ(format_csv_value(1e-3, "Lmin"), "60");
  EXPECT_EQ(format_csv_value(1e-4, "Lmin"), "6");
  EXPECT_EQ(format_csv_value(0.239746, "mm"), "239.746");
  EXPECT_EQ(format_csv_value(0.006, "s"), "0.006");
  EXPECT_EQ(format_csv_value(1e5, "bar"), "1");
  EXPECT_EQ(format_csv_value(-0.0, "MPa"), "-0");
  EXPECT_EQ(format_csv_value(kNaN, "mm"), "");
  // A flow read from L/min is written back as the same short decimal.
  EXPECT_EQ(format_csv_value(parse_csv_value("5.98", "Lmin"), "Lmin"), "5.98");
  EXPECT_EQ(format_csv_value(parse_csv_value("2.3", "Lmin"), "Lmin"), "2.3");
}

// Every finite double survives format -> parse in every unit bit for bit.
TEST(CsvUnits, FormatParseRoundTripIsBitExact) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> pressure(-1e5, 2.5e7), flow(0.0, 2e-4), x(0.0, 0.3);
  const char* units[] = {"MPa", "bar", "kPa", "Pa", "Lmin", "m3s", "mm", "m", "C", "s", "ms"};
  size_t checked = 0;
  for (int i = 0; i < 20000; ++i) {
    double vals[5] = {pressure(rng), flow(rng), x(rng), 0.0, 0.0};
    uint64_t bits = rng();
    std::memcpy(&vals[3], &bits, sizeof bits);  // any bit pattern
    vals[4] = std::ldexp(static_cast<double>(rng() >> 11), -static_cast<int>(rng() % 1100));  // tiny to huge
    for (double v : vals) {
      if (!std::isfinite(v)) continue;
      for (const char* u : units) {
        const std::string text = format_csv_value(v, u);
        double back = 0.0;
        try {
          back = parse_csv_value(text, u);
        } catch (const std::invalid_argument&) {
          // Only magnitudes beyond the double range in the unit may fail.
          EXPECT_TRUE(std::fabs(v) > 1e300 || std::fabs(v) < 1e-300) << v << " " << u << " '" << text << "'";
          continue;
        }
        ASSERT_TRUE(bits_equal(back, v)) << v << " in " << u << " written '" << text << "' read " << back;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 800000u);
}

Sample make_sample(double t, uint32_t seq, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Sample s;
  s.t = t;
  s.epoch = 2;
  s.seq = seq;
  s.measured = {2e6 + 6e6 * u(rng), 1.5e5 + 1e5 * u(rng), 1e-4 * u(rng), 24.0 + 29.0 * u(rng), 0.25 * u(rng)};
  s.truth = {2e6 + 6e6 * u(rng), 1.5e5 + 1e5 * u(rng), 1e-4 * u(rng), 24.0 + 29.0 * u(rng), 0.25 * u(rng)};
  return s;
}

TEST(Csv, RoundTripThroughStoresIsExact) {
  std::mt19937_64 rng(7);
  TempPath pa, pb;
  auto a = CampaignStore::create(pa);
  std::vector<Stroke> want;
  const Condition conds[] = {
      {0, 1.5e6, 1e-4, 24.0, false}, {17, 1e7, 2.0 / 60000.0, 53.0, true}, {-1, kNaN, kNaN, kNaN, false}};
  const StrokeStatus statuses[] = {StrokeStatus::complete, StrokeStatus::rejected, StrokeStatus::aborted};
  for (int k = 0; k < 3; ++k) {
    Stroke s;
    s.condition = conds[k];
    s.status = statuses[k];
    for (int i = 0; i < 50; ++i)
      s.samples.push_back(make_sample(k * 5.0 + 0.006 * i, static_cast<uint32_t>(i), rng));
    s.samples[3].truth = Reading{};   // truth unknown
    s.samples[4].measured.qs = kNaN;  // a missing value
    s.samples[5].seq = 0xFFFFFFFFu;
    const int64_t id = a.begin_stroke(s.condition, s.samples[0].t);
    a.append_samples(id, s.samples);
    a.finish_stroke(id, s.status, "not exported");
    want.push_back(s);
  }
  const std::vector<Sample> loose = {make_sample(100.0, 1, rng), make_sample(0.5, 2, rng)};
  a.append_samples(std::nullopt, loose);

  std::ostringstream first;
  EXPECT_EQ(export_csv(a, first), 152u);
  const std::string text = first.str();
  EXPECT_EQ(text.substr(0, text.find('\n')), campaign_csv_header());

  auto b = CampaignStore::create(pb);
  ImportOptions opt;
  opt.allow_missing = true;  // sample 4 has a missing qs
  std::istringstream in(text);
  const ImportReport rep = import_csv(in, b, opt);
  EXPECT_EQ(rep.rows, 152u);
  EXPECT_EQ(rep.strokes, 3u);
  EXPECT_EQ(rep.unassigned_samples, 2u);
  EXPECT_TRUE(rep.ignored_columns.empty());

  const auto got = b.strokes(true);
  ASSERT_EQ(got.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_TRUE(same_stroke(got[k], want[k])) << "stroke " << k;
    EXPECT_EQ(got[k].t_start, want[k].samples[0].t);
  }
  const auto got_loose = b.unassigned_samples();
  ASSERT_EQ(got_loose.size(), 2u);
  Stroke la, lb;
  la.samples = loose;
  lb.samples = got_loose;
  EXPECT_TRUE(same_stroke(la, lb));

  std::ostringstream second;
  export_csv(b, second);
  EXPECT_EQ(second.str(), text);  // the text itself is reproduced

  // Without allow_missing, the missing qs of stroke 1 sample 4 (file row 6) is an error.
  const CsvError e = csv_error_of(text);
  EXPECT_EQ(e.row(), 6u);
  EXPECT_EQ(e.column(), "qs_Lmin");
}

TEST(Csv, StrokesSplitOnStrokeIdOrOnePerFile) {
  auto one = parse_campaign_csv(kMinimalHeader + "0,1,0.1,6,40,10\n0.1,1,0.1,6,40,11\n");
  ASSERT_EQ(one.strokes.size(), 1u);
  EXPECT_EQ(one.strokes[0].samples.size(), 2u);
  EXPECT_EQ(one.strokes[0].status, StrokeStatus::complete);
  EXPECT_EQ(one.strokes[0].condition.index, -1);
  EXPECT_EQ(one.rows, 2u);

  auto split = parse_campaign_csv(
      "stroke_id,t_s,pn_MPa,pr_MPa,qs_Lmin,T_C,x_mm\n"
      "7,0,1,0.1,6,40,10\n"
      "3,0,1,0.1,6,40,10\n"
      "7,0.1,1,0.1,6,40,11\n"
      ",0.05,1,0.1,6,40,11\n");
  ASSERT_EQ(split.strokes.size(), 2u);
  EXPECT_EQ(split.strokes[0].id, 7);
  EXPECT_EQ(split.strokes[0].samples.size(), 2u);
  EXPECT_EQ(split.strokes[1].id, 3);
  EXPECT_EQ(split.unassigned.size(), 1u);
}

TEST(Csv, ColumnMapForRealRigLogs) {
  ImportOptions opt;
  opt.column_map = {{"Zeit [ms]", "t_ms"},    {"P_A [bar]", "pn_bar"}, {"P_B [bar]", "pr_bar"},
                    {"Q [l/min]", "qs_Lmin"}, {"Temp", "T_C"},         {"Weg [mm]", "x_mm"}};
  const auto p = parse_campaign_csv(
      "\xEF\xBB\xBF\"Zeit [ms]\",\"P_A [bar]\",\"P_B [bar]\",\"Q [l/min]\",Temp,\"Weg [mm]\",Kommentar\r\n"
      "0,26,1.5,6,40,6.1,\"start, slow\"\r\n"
      "6,26.5,1.5,6,40,6.4,\r\n",
      opt);
  ASSERT_EQ(p.strokes.size(), 1u);
  ASSERT_EQ(p.strokes[0].samples.size(), 2u);
  const Sample& s = p.strokes[0].samples[1];
  EXPECT_EQ(s.t, 0.006);
  EXPECT_EQ(s.measured.pn, 2.65e6);
  EXPECT_EQ(s.measured.pr, 1.5e5);
  EXPECT_EQ(s.measured.qs, 1e-4);
  EXPECT_EQ(s.measured.x, 0.0064);
  ASSERT_EQ(p.ignored_columns.size(), 1u);
  EXPECT_EQ(p.ignored_columns[0], "Kommentar");

  opt.column_map["Druck"] = "pn_bar";  // not in the header
  CsvError e = csv_error_of("Druck2,t_s,pr_MPa,qs_Lmin,T_C,x_mm\n", opt);
  EXPECT_EQ(e.row(), 1u);
  EXPECT_EQ(e.column(), "Druck");

  ImportOptions bad;
  bad.column_map = {{"P", "pressure_MPa"}};
  e = csv_error_of("P,t_s,pn_MPa,pr_MPa,qs_Lmin,T_C,x_mm\n", bad);
  EXPECT_EQ(e.column(), "P");
  EXPECT_NE(std::string(e.what()).find("not a HydroCast column"), std::string::npos) << e.what();
}

struct ErrorCase {
  const char* name;
  std::string text;
  size_t row;
  const char* column;
  const char* words;  // part of the message
};

TEST(Csv, EveryImportErrorNamesRowAndColumnAndLeavesTheStoreUnchanged) {
  const std::string h = kMinimalHeader;
  const ErrorCase cases[] = {
      {"missing column", "t_s,pn_MPa,pr_MPa,qs_Lmin,T_C\n0,1,0.1,6,40\n", 1, "x", "missing required column"},
      {"missing time", "pn_MPa,pr_MPa,qs_Lmin,T_C,x_mm\n1,0.1,6,40,1\n", 1, "t", "missing required column"},
      {"non-numeric", h + "0,1,0.1,6,40,10\n0.1,1,0.1,six,40,10\n", 3, "qs_Lmin", "not a number: 'six'"},
      {"decimal comma", h + "0,1,0.1,6,40,\"10,5\"\n", 2, "x_mm", "not a number"},
      {"nan measured", h + "0,nan,0.1,6,40,10\n", 2, "pn_MPa", "NaN in a measured channel"},
      {"inf measured", h + "0,1,0.1,6,-inf,10\n", 2, "T_C", "infinite"},
      {"empty measured", h + "0,1,,6,40,10\n", 2, "pr_MPa", "empty cell in a measured channel"},
      {"empty time", h + ",1,0.1,6,40,10\n", 2, "t_s", "required"},
      {"time backwards",
       "stroke_id,t_s,pn_MPa,pr_MPa,qs_Lmin,T_C,x_mm\n1,0.2,1,0.1,6,40,10\n2,0.1,1,0.1,6,40,10\n"
       "1,0.2,1,0.1,6,40,10\n1,0.1,1,0.1,6,40,10\n",
       5, "t_s", "time goes backwards within stroke 1"},
      {"unknown unit", "t_s,pn_psi,pr_MPa,qs_Lmin,T_C,x_mm\n", 1, "pn_psi", "unknown unit suffix '_psi'"},
      {"unit of another quantity", "t_s,pn_MPa,pr_MPa,qs_Lmin,T_C,x_bar\n", 1, "x_bar", "does not fit"},
      {"no unit", "t,pn_MPa,pr_MPa,qs_Lmin,T_C,x_mm\n", 1, "t", "needs a unit suffix"},
      {"too few cells", h + "0,1,0.1,6,40,10\n\n0.1,1,0.1,6\n", 4, "T_C", "4 cells where the header has 6"},
      {"too many cells", h + "0,1,0.1,6,40,10,3\n", 2, "x_mm", "7 cells where the header has 6"},
      {"bad status", "status,t_s,pn_MPa,pr_MPa,qs_Lmin,T_C,x_mm\ndone,0,1,0.1,6,40,10\n", 2, "status",
       "unknown stroke status 'done'"},
      {"condition changes",
       "stroke_id,load_MPa,t_s,pn_MPa,pr_MPa,qs_Lmin,T_C,x_mm\n1,1.5,0,1,0.1,6,40,10\n"
       "1,2,0.1,1,0.1,6,40,10\n",
       3, "load_MPa", "changes within stroke 1"},
      {"bad integer", "seq,t_s,pn_MPa,pr_MPa,qs_Lmin,T_C,x_mm\n4294967296,0,1,0.1,6,40,10\n", 2, "seq",
       "not an integer"},
      {"duplicate column", "t_s,pn_MPa,pr_MPa,qs_Lmin,T_C,x_mm,x_m\n", 1, "x_m", "second column"},
      {"out of range", h + "0,1e400,0.1,6,40,10\n", 2, "pn_MPa", "out of range"},
      {"header after blank lines", "\n\n" + h + "0,1,0.1,6,40,x\n", 4, "x_mm", "not a number"},
  };
  TempPath p;
  auto st = CampaignStore::create(p);
  const int64_t id = st.begin_stroke(Condition{}, 0.0);
  Sample s;
  s.measured = {1, 2, 3, 4, 5};
  st.append_samples(id, std::vector<Sample>{s, s});
  std::ostringstream before;
  export_csv(st, before);
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    try {
      std::istringstream in(c.text);
      (void)import_csv(in, st);
      ADD_FAILURE() << "no error";
    } catch (const CsvError& e) {
      EXPECT_EQ(e.row(), c.row);
      EXPECT_EQ(e.column(), c.column);
      const std::string msg = e.what();
      EXPECT_NE(msg.find("row " + std::to_string(c.row)), std::string::npos) << msg;
      EXPECT_NE(msg.find(std::string("column '") + c.column + "'"), std::string::npos) << msg;
      EXPECT_NE(msg.find(c.words), std::string::npos) << msg;
    }
  }
  // A file whose error comes after many good strokes writes nothing either.
  std::string late = "stroke_id,t_s,pn_MPa,pr_MPa,qs_Lmin,T_C,x_mm\n";
  for (int k = 1; k <= 20; ++k) {
    for (int i = 0; i < 10; ++i) late += std::to_string(k) + "," + std::to_string(i) + ",1,0.1,6,40,10\n";
  }
  late += "21,0,1,0.1,6,40,oops\n";
  std::istringstream in(late);
  EXPECT_THROW((void)import_csv(in, st), CsvError);
  EXPECT_EQ(st.stroke_count(), 1);
  EXPECT_EQ(st.sample_count(), 2);
  std::ostringstream after;
  export_csv(st, after);
  EXPECT_EQ(after.str(), before.str());
}

TEST(Csv, EmptyFileAndHeaderOnly) {
  CsvError e = csv_error_of("");
  EXPECT_EQ(e.row(), 1u);
  EXPECT_NE(std::string(e.what()).find("header"), std::string::npos);
  e = csv_error_of("\n \n");
  EXPECT_EQ(e.row(), 1u);
  const auto p = parse_campaign_csv(kMinimalHeader);
  EXPECT_EQ(p.rows, 0u);
  EXPECT_TRUE(p.strokes.empty());
  e = csv_error_of(kMinimalHeader + "\"0,1,0.1,6,40,10\n");
  EXPECT_EQ(e.row(), 2u);
  EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos);
}

TEST(Csv, SemicolonDelimiterAndMissingValuesWhenAllowed) {
  ImportOptions opt;
  opt.delimiter = ';';
  opt.allow_missing = true;
  const auto p = parse_campaign_csv("t_s;pn_MPa;pr_MPa;qs_Lmin;T_C;x_mm\n0;;0.1;NaN;40;10\n", opt);
  ASSERT_EQ(p.strokes.size(), 1u);
  const Sample& s = p.strokes[0].samples[0];
  EXPECT_TRUE(std::isnan(s.measured.pn));
  EXPECT_TRUE(std::isnan(s.measured.qs));
  EXPECT_EQ(s.measured.pr, 1e5);
  const CsvError e = csv_error_of("t_s;pn_MPa;pr_MPa;qs_Lmin;T_C;x_mm\n0;1;0.1;inf;40;10\n", opt);
  EXPECT_EQ(e.column(), "qs_Lmin");  // infinity stays an error
}

// --- logs as other programs write them ------------------------------------------------------------

TEST(CsvImportOptions, GermanSpreadsheetWithDecimalCommaAndSemicolons) {
  // a German Excel export: ';' between cells, ',' as the decimal separator, bar and L/min
  const std::string text =
      "Zeit [s];P_A [bar];P_B [bar];Q [l/min];Temp;Weg [mm]\n"
      "0,00;26,5;1,8;4,10;40,2;6,104\n"
      "0,01;26,7;1,8;4,12;40,2;6,520\n";
  ImportOptions o;
  o.delimiter = ';';
  o.decimal_comma = true;
  o.column_map = {{"Zeit [s]", "t_s"},      {"P_A [bar]", "pn_bar"}, {"P_B [bar]", "pr_bar"},
                  {"Q [l/min]", "qs_Lmin"}, {"Temp", "T_C"},         {"Weg [mm]", "x_mm"}};
  const ParsedCsv p = parse_campaign_csv(text, o);
  ASSERT_EQ(p.strokes.size(), 1u);
  const auto& s = p.strokes[0].samples;
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s[1].t, 0.01);
  EXPECT_DOUBLE_EQ(s[0].measured.pn, 26.5e5);
  EXPECT_DOUBLE_EQ(s[1].measured.qs, 4.12e-3 / 60.0);
  EXPECT_DOUBLE_EQ(s[1].measured.x, 6.52e-3);
  // the same file read with a decimal point fails on its first number, naming row and column
  ImportOptions dot = o;
  dot.decimal_comma = false;
  try {
    parse_campaign_csv(text, dot);
    ADD_FAILURE();
  } catch (const CsvError& e) {
    EXPECT_EQ(e.row(), 2u);
    EXPECT_EQ(e.column(), "Zeit [s]");
  }
  // a thousands separator is not guessed at
  ImportOptions bad = o;
  try {
    parse_campaign_csv("Zeit [s];P_A [bar];P_B [bar];Q [l/min];Temp;Weg [mm]\n0,0;1.026,5;1,8;4,1;40;6\n",
                       bad);
    ADD_FAILURE();
  } catch (const CsvError& e) {
    EXPECT_EQ(e.column(), "P_A [bar]");
  }
  // a decimal comma with ',' between cells cannot work
  ImportOptions clash;
  clash.decimal_comma = true;
  EXPECT_THROW(parse_campaign_csv(kMinimalHeader + "0,1,0.1,6,40,1\n", clash), CsvError);
}

TEST(CsvImportOptions, RawCountsWithASampleIndexAndNoFlowMeter) {
  // a condition-monitoring node's log: tab-separated, a sample index, pressures in ADC counts, no flow meter
  const std::string text =
      "idx\tPS1\tPS2\tTS1\tposition\n"
      "0\t1000\t200\t40.0\t6.0\n"
      "1\t1100\t210\t40.0\t6.5\n"
      "2\t1200\t220\t40.1\t7.0\n";
  ImportOptions o;
  o.delimiter = '\t';
  o.rate = 100.0;
  o.column_map = {{"PS1", "pn_MPa"}, {"PS2", "pr_MPa"}, {"TS1", "T_C"}, {"position", "x_mm"}};
  o.scale = {{"PS1", {0.01, -0.5}}, {"PS2", {0.002, 0.0}}};  // 25 MPa over 2500 counts, offset 0.5 MPa
  const ParsedCsv p = parse_campaign_csv(text, o);
  ASSERT_EQ(p.strokes.at(0).samples.size(), 3u);
  const auto& s = p.strokes[0].samples;
  EXPECT_DOUBLE_EQ(s[2].t, 0.02);                                  // 2 / 100 Hz
  EXPECT_NEAR(s[1].measured.pn, (1100 * 0.01 - 0.5) * 1e6, 1e-6);  // 10.5 MPa
  EXPECT_NEAR(s[0].measured.pr, 0.4e6, 1e-6);
  EXPECT_TRUE(std::isnan(s[0].measured.qs));
  ASSERT_EQ(p.missing_channels, std::vector<std::string>{"qs"});
  EXPECT_EQ(p.ignored_columns, std::vector<std::string>{"idx"});
  // a time column beside a rate, and a scale of a column the file does not have, are refused by name
  ImportOptions both = o;
  both.column_map["idx"] = "t_s";
  try {
    parse_campaign_csv(text, both);
    ADD_FAILURE();
  } catch (const CsvError& e) {
    EXPECT_EQ(e.column(), "idx");
  }
  ImportOptions absent = o;
  absent.scale["PS9"] = {1.0, 0.0};
  try {
    parse_campaign_csv(text, absent);
    ADD_FAILURE();
  } catch (const CsvError& e) {
    EXPECT_EQ(e.column(), "PS9");
  }
}

TEST(CsvImportOptions, ProfileRoundTripAndErrors) {
  ImportOptions o;
  o.delimiter = ';';
  o.decimal_comma = true;
  o.rate = 200.0;
  o.column_map = {{"P_A [bar]", "pn_bar"}};
  o.scale = {{"P_A [bar]", {0.5, 1.0}}};
  const ImportOptions back = parse_import_profile(import_profile_to_json(o));
  EXPECT_EQ(back.delimiter, ';');
  EXPECT_TRUE(back.decimal_comma);
  EXPECT_DOUBLE_EQ(back.rate, 200.0);
  EXPECT_EQ(back.column_map, o.column_map);
  EXPECT_EQ(back.scale, o.scale);
  EXPECT_EQ(import_profile_to_json(back), import_profile_to_json(o));
  try {
    parse_import_profile(R"({"format": "hydrocast-import-profile", "rate_Hz": -5})");
    ADD_FAILURE();
  } catch (const CsvError& e) {
    EXPECT_EQ(e.column(), "rate_Hz");
  }
  try {
    parse_import_profile(R"({"format": "hydrocast-import-profile", "decimals": true})");
    ADD_FAILURE();
  } catch (const CsvError& e) {
    EXPECT_EQ(e.column(), "decimals");
  }
  EXPECT_THROW(parse_import_profile(R"({"delimiter": ";"})"), CsvError);
}

}  // namespace
}  // namespace hydrocast
