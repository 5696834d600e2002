// SPDX-License-Identifier: GPL-3.0-or-later
#include "data/campaign_store.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iterator>
#include <string>

#include "temp_path.hpp"

namespace hydrocast {
namespace {

using test::TempPath;

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

::testing::AssertionResult same_reading(const Reading& a, const Reading& b) {
  for (int c = 0; c < kChannelCount; ++c) {
    const auto ch = static_cast<Channel>(c);
    if (!same(a[ch], b[ch])) {
      return ::testing::AssertionFailure() << "channel " << c << ": " << a[ch] << " vs " << b[ch];
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult same_samples(const std::vector<Sample>& a, const std::vector<Sample>& b) {
  if (a.size() != b.size())
    return ::testing::AssertionFailure() << a.size() << " vs " << b.size() << " samples";
  for (size_t i = 0; i < a.size(); ++i) {
    if (!same(a[i].t, b[i].t) || a[i].epoch != b[i].epoch || a[i].seq != b[i].seq) {
      return ::testing::AssertionFailure() << "sample " << i << ": t/epoch/seq differ";
    }
    if (auto r = same_reading(a[i].measured, b[i].measured); !r)
      return r << " (measured, sample " << i << ")";
    if (auto r = same_reading(a[i].truth, b[i].truth); !r) return r << " (truth, sample " << i << ")";
  }
  return ::testing::AssertionSuccess();
}

Sample make_sample(double t, uint32_t seq) {
  Sample s;
  s.t = t;
  s.epoch = 3;
  s.seq = seq;
  s.measured = {2.6e6 + 1.25 * seq, 1.5e5 + seq, 1e-4 / 3.0, 24.0 + 0.001 * seq, 0.006104 + 1e-4 * seq};
  s.truth = {2.6e6 + seq, 1.5e5, 1e-4, 24.0, 0.0061 + 1e-4 * seq};
  return s;
}

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Runs one SQL statement on the file through a separate connection and
/// returns the first column of the first row as text.
std::string raw_query(const std::filesystem::path& p, const std::string& sql) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(p.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  std::string out;
  EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
  const int rc = sqlite3_step(s);
  if (rc == SQLITE_ROW && sqlite3_column_text(s, 0))
    out = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
  EXPECT_TRUE(rc == SQLITE_ROW || rc == SQLITE_DONE) << sqlite3_errmsg(db);
  sqlite3_finalize(s);
  sqlite3_close(db);
  return out;
}

template <typename F>
std::string store_error_of(F&& f) {
  try {
    f();
  } catch (const StoreError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no StoreError thrown";
  return {};
}

TEST(CampaignStore, CreateRefusesAnExistingFile) {
  TempPath p;
  { auto s = CampaignStore::create(p); }
  const std::string msg = store_error_of([&] { (void)CampaignStore::create(p); });
  EXPECT_NE(msg.find(p.path().string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("exists"), std::string::npos) << msg;
}

TEST(CampaignStore, RoundTripsEveryFieldAcrossReopen) {
  TempPath p;
  const std::vector<SensorInfo> sensors = {
      {Channel::x, "mm", 0.0, 300.0, "DW-77", "2024-02-01", 0.02, 0.9995},
      {Channel::pn, "MPa", 0.0, 25.0, "PT-1", "2024-01-15", -0.01, 1.002},
  };
  Condition c1{5, 3.5e6, 1e-4, 24.0, false};
  Condition c2{-1, kNaN, 2.0 / 60000.0, 53.0, true};
  Sample with_nan = make_sample(0.5, 7);
  with_nan.measured.qs = kNaN;
  with_nan.truth = Reading{};  // all NaN, as from a real rig
  Sample extreme = make_sample(1e-300, 0xFFFFFFFFu);
  extreme.epoch = 0xFFFFFFFFu;
  extreme.measured.x = -1.5e-320;  // subnormal
  const std::vector<Sample> s1 = {make_sample(0.0, 0), make_sample(0.006, 1), with_nan};
  const std::vector<Sample> s2 = {extreme};
  const std::vector<Sample> loose = {make_sample(10.0, 100),
                                     make_sample(0.0, 101)};  // epoch reset: t restarts
  Event e1{12.5, "10:15:00.250", "setpoint", "relief valve 25 to 3.5 MPa", 21.5};
  Event e2{kNaN, "10:15:01.000", "info", "oil heater on, \"quoted\" text", kNaN};
  int64_t id1 = 0, id2 = 0;
  {
    auto st = CampaignStore::create(p);
    st.set_meta("operator", "B. Lee");
    st.set_meta("operator", "C. Lee");  // replaces
    st.set_meta("empty", "");
    st.set_rig_json(R"({"cylinder": {"bore_mm": 50}})");
    st.set_protocol_json(R"([1, 2, 3])");
    st.set_sensors(sensors);
    id1 = st.begin_stroke(c1, 0.0);
    st.append_samples(id1, s1);
    st.finish_stroke(id1, StrokeStatus::complete);
    id2 = st.begin_stroke(c2, 1e-300);
    st.append_samples(id2, s2);
    st.finish_stroke(id2, StrokeStatus::rejected, "outlier burst on pn");
    st.append_samples(std::nullopt, loose);
    st.log_event(e1);
    st.log_event(e2);
  }
  EXPECT_NE(id1, id2);
  // NaN is stored as NULL: one measured qs, and all five truth channels of one sample.
  EXPECT_EQ(raw_query(p, "SELECT count(*) FROM samples WHERE qs IS NULL"), "1");
  EXPECT_EQ(raw_query(p, "SELECT count(*) FROM samples WHERE pn_true IS NULL AND x_true IS NULL"), "1");
  EXPECT_EQ(raw_query(p, "SELECT count(*) FROM samples WHERE stroke_id IS NULL"), "2");
  EXPECT_EQ(raw_query(p, "SELECT count(*) FROM strokes WHERE load_pa IS NULL"), "1");

  auto st = CampaignStore::open(p);
  EXPECT_EQ(st.schema_version(), CampaignStore::kSchemaVersion);
  EXPECT_EQ(st.meta("operator"), "C. Lee");
  EXPECT_EQ(st.meta("empty"), "");
  EXPECT_EQ(st.meta("nothing"), std::nullopt);
  EXPECT_EQ(st.meta("schema_version"), std::to_string(CampaignStore::kSchemaVersion));
  EXPECT_EQ(st.all_meta().at("application"), "HydroCast");
  EXPECT_EQ(st.rig_json(), R"({"cylinder": {"bore_mm": 50}})");
  EXPECT_EQ(st.protocol_json(), "[1, 2, 3]");

  const auto got_sensors = st.sensors();
  ASSERT_EQ(got_sensors.size(), 2u);
  EXPECT_EQ(got_sensors[0].channel, Channel::pn);  // channel order
  EXPECT_EQ(got_sensors[0].serial, "PT-1");
  EXPECT_EQ(got_sensors[0].zero, -0.01);
  EXPECT_EQ(got_sensors[1].channel, Channel::x);
  EXPECT_EQ(got_sensors[1].unit, "mm");
  EXPECT_EQ(got_sensors[1].range_hi, 300.0);
  EXPECT_EQ(got_sensors[1].calibration_date, "2024-02-01");
  EXPECT_EQ(got_sensors[1].span, 0.9995);

  const auto all = st.strokes(true);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].id, id1);
  EXPECT_EQ(all[0].condition, c1);
  EXPECT_EQ(all[0].status, StrokeStatus::complete);
  EXPECT_EQ(all[0].reason, "");
  EXPECT_EQ(all[0].t_start, 0.0);
  EXPECT_TRUE(same_samples(all[0].samples, s1));
  EXPECT_EQ(all[1].condition.index, -1);
  EXPECT_TRUE(std::isnan(all[1].condition.load_pa));
  EXPECT_EQ(all[1].condition.flow_m3s, 2.0 / 60000.0);
  EXPECT_TRUE(all[1].condition.valve8_only);
  EXPECT_EQ(all[1].status, StrokeStatus::rejected);
  EXPECT_EQ(all[1].reason, "outlier burst on pn");
  EXPECT_EQ(all[1].t_start, 1e-300);
  EXPECT_TRUE(same_samples(all[1].samples, s2));

  const Stroke one = st.stroke(id2);
  EXPECT_TRUE(same_samples(one.samples, s2));
  EXPECT_TRUE(st.stroke(id1, false).samples.empty());
  EXPECT_TRUE(st.strokes(false)[0].samples.empty());
  EXPECT_TRUE(same_samples(st.unassigned_samples(), loose));  // order appended, not by t
  EXPECT_EQ(st.sample_count(), 6);
  EXPECT_EQ(st.sample_count(id1), 3);
  EXPECT_EQ(st.stroke_count(), 2);

  const auto ev = st.events();
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0].device_time, 12.5);
  EXPECT_EQ(ev[0].wall_time, "10:15:00.250");
  EXPECT_EQ(ev[0].kind, "setpoint");
  EXPECT_EQ(ev[0].message, "relief valve 25 to 3.5 MPa");
  EXPECT_EQ(ev[0].ambient_c, 21.5);
  EXPECT_TRUE(std::isnan(ev[1].device_time));
  EXPECT_TRUE(std::isnan(ev[1].ambient_c));
  EXPECT_EQ(ev[1].message, "oil heater on, \"quoted\" text");
}

TEST(CampaignStore, ForEachStrokeMatchesStrokesAndAllowsWrites) {
  TempPath p;
  auto st = CampaignStore::create(p);
  for (int k = 0; k < 4; ++k) {
    const int64_t id = st.begin_stroke(Condition{k, 1e6 * k, 1e-4, 30.0, false}, k);
    std::vector<Sample> s;
    for (int i = 0; i < 10 + k; ++i) s.push_back(make_sample(k + 0.01 * i, static_cast<uint32_t>(i)));
    st.append_samples(id, s);
  }
  // Samples of stroke 1 appended after others: storage order is interleaved.
  st.append_samples(1, std::vector<Sample>{make_sample(0.5, 99)});
  const auto all = st.strokes(true);
  size_t n = 0;
  st.for_each_stroke([&](const Stroke& k) {
    ASSERT_LT(n, all.size());
    EXPECT_EQ(k.id, all[n].id);
    EXPECT_TRUE(same_samples(k.samples, all[n].samples));
    st.log_event(Event{kNaN, "", "info", "visited " + std::to_string(k.id), kNaN});
    ++n;
  });
  EXPECT_EQ(n, 4u);
  EXPECT_EQ(all[0].samples.size(), 11u);
  EXPECT_EQ(all[0].samples.back().seq, 99u);
  EXPECT_EQ(st.events().size(), 4u);
}

TEST(CampaignStore, WalModeIsOn) {
  TempPath p;
  auto st = CampaignStore::create(p);
  st.begin_stroke(Condition{}, 0.0);
  EXPECT_EQ(raw_query(p, "PRAGMA journal_mode"), "wal");
  EXPECT_TRUE(std::filesystem::exists(p.path().string() + "-wal"));
  // The database header records WAL: file format bytes 18 and 19 are 2.
  const std::string head = read_file(p).substr(0, 20);
  ASSERT_EQ(head.size(), 20u);
  EXPECT_EQ(head[18], 2);
  EXPECT_EQ(head[19], 2);
}

TEST(CampaignStore, TransactionRollbackLeavesNothing) {
  TempPath p;
  {
    auto st = CampaignStore::create(p);
    {
      CampaignStore::Transaction tx(st);
      const int64_t id = st.begin_stroke(Condition{}, 0.0);
      st.append_samples(id, std::vector<Sample>{make_sample(0, 0), make_sample(1, 1)});
      st.append_samples(std::nullopt, std::vector<Sample>{make_sample(2, 2)});
      st.log_event(Event{1.0, "", "info", "x", kNaN});
      st.set_meta("k", "v");
      EXPECT_EQ(st.sample_count(), 3);  // visible inside the transaction
    }                                   // no commit
    EXPECT_EQ(st.stroke_count(), 0);
    EXPECT_EQ(st.sample_count(), 0);
    EXPECT_TRUE(st.events().empty());
    EXPECT_EQ(st.meta("k"), std::nullopt);
    {
      CampaignStore::Transaction tx(st);
      st.begin_stroke(Condition{}, 0.0);
      tx.rollback();
      EXPECT_THROW(tx.commit(), StoreError);
    }
    EXPECT_EQ(st.stroke_count(), 0);
    {  // nested: the inner commit is undone by the outer rollback
      CampaignStore::Transaction outer(st);
      {
        CampaignStore::Transaction inner(st);
        st.begin_stroke(Condition{}, 0.0);
        inner.commit();
      }
      EXPECT_EQ(st.stroke_count(), 1);
    }
    EXPECT_EQ(st.stroke_count(), 0);
    {
      CampaignStore::Transaction tx(st);
      const int64_t id = st.begin_stroke(Condition{}, 0.0);
      st.append_samples(id, std::vector<Sample>{make_sample(0, 0)});
      tx.commit();
    }
  }
  auto st = CampaignStore::open(p);
  EXPECT_EQ(st.stroke_count(), 1);
  EXPECT_EQ(st.sample_count(), 1);
}

TEST(CampaignStore, RefusesNewerSchemaAndForeignFiles) {
  TempPath p;
  { auto st = CampaignStore::create(p); }
  const std::string newer = std::to_string(CampaignStore::kSchemaVersion + 1);
  raw_query(p, "UPDATE meta SET value = '" + newer + "' WHERE key = 'schema_version'");
  std::string msg = store_error_of([&] { (void)CampaignStore::open(p); });
  EXPECT_NE(msg.find("schema version " + newer), std::string::npos) << msg;
  EXPECT_NE(msg.find(p.path().string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("newer"), std::string::npos) << msg;

  raw_query(p, "UPDATE meta SET value = 'one' WHERE key = 'schema_version'");
  msg = store_error_of([&] { (void)CampaignStore::open(p); });
  EXPECT_NE(msg.find("invalid schema version"), std::string::npos) << msg;

  TempPath text(".csv");
  {
    std::ofstream(text.path())
        << "t_s,pn_MPa\n0,1\nthis is not a database, it is long enough to look like one\n";
  }
  const std::string before = read_file(text);
  msg = store_error_of([&] { (void)CampaignStore::open(text); });
  EXPECT_NE(msg.find("not a HydroCast campaign"), std::string::npos) << msg;
  EXPECT_NE(msg.find(text.path().string()), std::string::npos) << msg;
  EXPECT_EQ(read_file(text), before);  // left untouched

  TempPath other;
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(other.path().c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE t(a); INSERT INTO t VALUES(1);", nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(db);
  }
  msg = store_error_of([&] { (void)CampaignStore::open(other); });
  EXPECT_NE(msg.find("not a HydroCast campaign"), std::string::npos) << msg;
  EXPECT_EQ(raw_query(other, "PRAGMA journal_mode"), "delete");  // not switched to WAL

  TempPath missing;
  msg = store_error_of([&] { (void)CampaignStore::open(missing); });
  EXPECT_NE(msg.find("no such file"), std::string::npos) << msg;
  EXPECT_FALSE(std::filesystem::exists(missing.path()));
}

TEST(CampaignStore, ErrorsNameTheFile) {
  TempPath p;
  auto st = CampaignStore::create(p);
  std::string msg = store_error_of([&] { st.finish_stroke(42, StrokeStatus::complete); });
  EXPECT_NE(msg.find("42"), std::string::npos) << msg;
  EXPECT_NE(msg.find(p.path().string()), std::string::npos) << msg;
  msg = store_error_of([&] { st.append_samples(7, std::vector<Sample>{make_sample(0, 0)}); });
  EXPECT_NE(msg.find("stroke 7"), std::string::npos) << msg;
  EXPECT_EQ(st.sample_count(), 0);
  EXPECT_THROW((void)st.stroke(3), StoreError);
  msg = store_error_of([&] { st.set_rig_json("{not json"); });
  EXPECT_NE(msg.find("not valid JSON"), std::string::npos) << msg;
  EXPECT_EQ(st.rig_json(), "");
  EXPECT_THROW(st.set_meta("schema_version", "9"), StoreError);
  Sample no_time = make_sample(kNaN, 0);
  const int64_t id = st.begin_stroke(Condition{}, 0);
  EXPECT_THROW(st.append_samples(id, std::vector<Sample>{make_sample(0, 0), no_time}), StoreError);
  EXPECT_EQ(st.sample_count(), 0);  // the whole batch was undone
}

TEST(CampaignStore, IsMovable) {
  TempPath p;
  auto a = CampaignStore::create(p);
  const int64_t id = a.begin_stroke(Condition{}, 0);
  CampaignStore b = std::move(a);
  CampaignStore::Transaction tx(b);
  b.append_samples(id, std::vector<Sample>{make_sample(0, 0)});
  CampaignStore c = std::move(b);  // the transaction survives the move
  tx.commit();
  EXPECT_EQ(c.sample_count(id), 1);
  EXPECT_EQ(c.path(), p.path());
}

// Insert and read rates on a campaign of campaign size: HC_DATA_BENCH_STROKES
// strokes (default 300; the default simulated campaign is 2700) of 850 samples.
TEST(CampaignStore, InsertAndReadRates) {
  const char* env = std::getenv("HC_DATA_BENCH_STROKES");
  const int strokes = env ? std::max(1, std::atoi(env)) : 300;
  constexpr int kPerStroke = 850;
  TempPath p;
  auto st = CampaignStore::create(p);
  std::vector<Sample> batch(kPerStroke);
  using clock = std::chrono::steady_clock;
  // Wall time and this process's CPU time: on a shared machine the CPU
  // figure is the one that says what the store itself costs.
  const std::clock_t c0 = std::clock();
  const auto t0 = clock::now();
  {
    CampaignStore::Transaction tx(st);
    for (int k = 0; k < strokes; ++k) {
      const int64_t id =
          st.begin_stroke(Condition{k, 1.5e6 + 5e5 * (k % 18), 1e-4, 24.0 + k / 90, false}, k * 10.0);
      for (int i = 0; i < kPerStroke; ++i)
        batch[static_cast<size_t>(i)] = make_sample(k * 10.0 + 0.006 * i, static_cast<uint32_t>(i));
      st.append_samples(id, batch);
      st.finish_stroke(id, StrokeStatus::complete);
    }
    tx.commit();
  }
  const auto t1 = clock::now();
  const std::clock_t c1 = std::clock();
  const auto all = st.strokes(true);
  const auto t2 = clock::now();
  const std::clock_t c2 = std::clock();
  size_t visited = 0;
  st.for_each_stroke([&](const Stroke& k) { visited += k.samples.size(); });
  const auto t3 = clock::now();
  const std::clock_t c3 = std::clock();
  const double n = static_cast<double>(strokes) * kPerStroke;
  auto secs = [](auto d) { return std::chrono::duration<double>(d).count(); };
  auto cpu = [](std::clock_t a, std::clock_t b) { return static_cast<double>(b - a) / CLOCKS_PER_SEC; };
  std::printf(
      "[ rates    ] %d strokes x %d = %.0f samples, file %.0f MB (samples/s by wall time | by CPU time)\n",
      strokes, kPerStroke, n, static_cast<double>(std::filesystem::file_size(p)) / 1e6);
  std::printf("[ rates    ] insert in one transaction  %9.0f | %9.0f  (%.2f s wall)\n", n / secs(t1 - t0),
              n / cpu(c0, c1), secs(t1 - t0));
  std::printf("[ rates    ] read strokes(true)         %9.0f | %9.0f  (%.2f s wall)\n", n / secs(t2 - t1),
              n / cpu(c1, c2), secs(t2 - t1));
  std::printf("[ rates    ] read for_each_stroke       %9.0f | %9.0f  (%.2f s wall)\n", n / secs(t3 - t2),
              n / cpu(c2, c3), secs(t3 - t2));
  ASSERT_EQ(all.size(), static_cast<size_t>(strokes));
  EXPECT_EQ(visited, static_cast<size_t>(n));
  const auto& last = all.back();
  ASSERT_EQ(last.samples.size(), static_cast<size_t>(kPerStroke));
  EXPECT_TRUE(same_samples({last.samples.back()},
                           {make_sample((strokes - 1) * 10.0 + 0.006 * (kPerStroke - 1), kPerStroke - 1)}));
}

}  // namespace
}  // namespace hydrocast
