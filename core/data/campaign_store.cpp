// SPDX-License-Identifier: GPL-3.0-or-later
#include "data/campaign_store.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <ctime>
#include <nlohmann/json.hpp>
#include <system_error>
#include <unordered_map>
#include <utility>

namespace hydrocast {

namespace {

/// PRAGMA application_id of a HydroCast campaign: "HYDC".
constexpr int32_t kApplicationId = 0x48594443;

constexpr const char* kSchema = R"sql(
CREATE TABLE meta(
  key   TEXT PRIMARY KEY,
  value TEXT NOT NULL);
CREATE TABLE documents(
  name TEXT PRIMARY KEY,
  text TEXT NOT NULL);
CREATE TABLE sensors(
  channel          TEXT PRIMARY KEY,
  unit             TEXT NOT NULL,
  range_lo         REAL,
  range_hi         REAL,
  serial           TEXT NOT NULL,
  calibration_date TEXT NOT NULL,
  zero             REAL,
  span             REAL);
CREATE TABLE strokes(
  id          INTEGER PRIMARY KEY,
  cond_index  INTEGER NOT NULL,
  load_pa     REAL,
  flow_m3s    REAL,
  temp_c      REAL,
  valve8_only INTEGER NOT NULL,
  status      TEXT NOT NULL,
  reason      TEXT NOT NULL,
  t_start     REAL,
  scenario    TEXT NOT NULL DEFAULT '');
CREATE TABLE samples(
  stroke_id INTEGER REFERENCES strokes(id),
  t         REAL NOT NULL,
  epoch     INTEGER NOT NULL,
  seq       INTEGER NOT NULL,
  pn REAL, pr REAL, qs REAL, temp REAL, x REAL,
  pn_true REAL, pr_true REAL, qs_true REAL, temp_true REAL, x_true REAL,
  phase INTEGER);
CREATE INDEX samples_stroke_t ON samples(stroke_id, t);
CREATE TABLE events(
  id          INTEGER PRIMARY KEY,
  device_time REAL,
  wall_time   TEXT NOT NULL,
  kind        TEXT NOT NULL,
  message     TEXT NOT NULL,
  ambient_c   REAL);
)sql";

// Schema version 1 had no phase and no scenario column; open() adds them.
constexpr const char* kMigrateV1 = R"sql(
ALTER TABLE strokes ADD COLUMN scenario TEXT NOT NULL DEFAULT '';
ALTER TABLE samples ADD COLUMN phase INTEGER;
UPDATE meta SET value = '2' WHERE key = 'schema_version';
)sql";

// The 14 sample columns, in the order bind_sample and read_sample use.
#define HC_SAMPLE_COLUMNS \
  "t, epoch, seq, pn, pr, qs, temp, x, pn_true, pr_true, qs_true, temp_true, x_true, phase"

constexpr std::array<const char*, kChannelCount> kChannelNames = {"pn", "pr", "qs", "temp", "x"};

struct DbCloser {
  void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
};
using DbPtr = std::unique_ptr<sqlite3, DbCloser>;

/// A prepared statement, finalized on destruction.
class Stmt {
 public:
  Stmt() = default;
  explicit Stmt(sqlite3_stmt* s) : s_(s) {}
  Stmt(Stmt&& o) noexcept : s_(std::exchange(o.s_, nullptr)) {}
  Stmt& operator=(Stmt&& o) noexcept {
    std::swap(s_, o.s_);
    return *this;
  }
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;
  ~Stmt() {
    if (s_) sqlite3_finalize(s_);
  }
  sqlite3_stmt* get() const { return s_; }

 private:
  sqlite3_stmt* s_ = nullptr;
};

/// Resets a cached statement when a use of it ends, however it ends.
class Use {
 public:
  explicit Use(sqlite3_stmt* s) : s_(s) {}
  ~Use() { sqlite3_reset(s_); }
  Use(const Use&) = delete;
  Use& operator=(const Use&) = delete;
  sqlite3_stmt* operator*() const { return s_; }

 private:
  sqlite3_stmt* s_;
};

void bind_real(sqlite3_stmt* s, int i, double v) {
  if (std::isnan(v)) {
    sqlite3_bind_null(s, i);
  } else {
    sqlite3_bind_double(s, i, v);
  }
}
void bind_text(sqlite3_stmt* s, int i, const std::string& v) {
  sqlite3_bind_text(s, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
}
double col_real(sqlite3_stmt* s, int i) {
  return sqlite3_column_type(s, i) == SQLITE_NULL ? kNaN : sqlite3_column_double(s, i);
}
std::string col_text(sqlite3_stmt* s, int i) {
  const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(s, i));
  return p ? std::string(p, static_cast<size_t>(sqlite3_column_bytes(s, i))) : std::string();
}

/// Binds the 14 sample columns starting at parameter `first`.
void bind_sample(sqlite3_stmt* s, int first, const Sample& x) {
  bind_real(s, first, x.t);
  sqlite3_bind_int64(s, first + 1, x.epoch);
  sqlite3_bind_int64(s, first + 2, x.seq);
  for (int c = 0; c < kChannelCount; ++c) {
    bind_real(s, first + 3 + c, x.measured[static_cast<Channel>(c)]);
    bind_real(s, first + 8 + c, x.truth[static_cast<Channel>(c)]);
  }
  if (x.phase == Phase::unknown) {
    sqlite3_bind_null(s, first + 13);
  } else {
    sqlite3_bind_int(s, first + 13, static_cast<int>(x.phase));
  }
}

/// Reads the 14 sample columns (in HC_SAMPLE_COLUMNS order) starting at column `first`.
Sample read_sample(sqlite3_stmt* s, int first) {
  Sample x;
  x.t = col_real(s, first);
  x.epoch = static_cast<uint32_t>(sqlite3_column_int64(s, first + 1));
  x.seq = static_cast<uint32_t>(sqlite3_column_int64(s, first + 2));
  for (int c = 0; c < kChannelCount; ++c) {
    x.measured[static_cast<Channel>(c)] = col_real(s, first + 3 + c);
    x.truth[static_cast<Channel>(c)] = col_real(s, first + 8 + c);
  }
  const int ph = sqlite3_column_type(s, first + 13) == SQLITE_NULL ? 0 : sqlite3_column_int(s, first + 13);
  x.phase = ph > 0 && ph < kPhaseCount ? static_cast<Phase>(ph) : Phase::unknown;
  return x;
}

std::string utc_now_iso() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

struct CampaignStore::Impl {
  std::filesystem::path path;
  DbPtr db;  // declared before the cache: statements are finalized first
  std::unordered_map<std::string, Stmt> cache;
  int schema_version = 0;
  uint64_t savepoint_counter = 0;

  std::string where() const { return "campaign '" + path.string() + "'"; }

  [[noreturn]] void fail(const std::string& what) const {
    std::string msg = where() + ": " + what;
    if (db) {
      msg += " (sqlite: ";
      msg += sqlite3_errmsg(db.get());
      msg += ")";
    }
    throw StoreError(msg);
  }

  void exec(const char* sql, const char* what) {
    char* err = nullptr;
    if (sqlite3_exec(db.get(), sql, nullptr, nullptr, &err) != SQLITE_OK) {
      std::string m = err ? err : "unknown error";
      sqlite3_free(err);
      throw StoreError(where() + ": " + what + " (sqlite: " + m + ")");
    }
  }

  /// The cached prepared statement for sql (prepared on first use).
  sqlite3_stmt* stmt(const std::string& sql) {
    auto it = cache.find(sql);
    if (it != cache.end()) return it->second.get();
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v3(db.get(), sql.c_str(), static_cast<int>(sql.size()), SQLITE_PREPARE_PERSISTENT, &s,
                           nullptr) != SQLITE_OK) {
      fail("cannot prepare '" + sql + "'");
    }
    return cache.emplace(sql, Stmt(s)).first->second.get();
  }

  /// Steps a statement that returns no row.
  void done(sqlite3_stmt* s, const char* what) {
    if (sqlite3_step(s) != SQLITE_DONE) fail(what);
  }
  /// Steps a statement; true for a row, false at the end.
  bool row(sqlite3_stmt* s, const char* what) {
    const int rc = sqlite3_step(s);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    fail(what);
  }

  void set_document(const char* name, const std::string& text) {
    Use s(
        stmt("INSERT INTO documents(name, text) VALUES(?1, ?2) "
             "ON CONFLICT(name) DO UPDATE SET text = excluded.text"));
    sqlite3_bind_text(*s, 1, name, -1, SQLITE_STATIC);
    bind_text(*s, 2, text);
    done(*s, "cannot store a document");
  }
  std::string document(const char* name) {
    Use s(stmt("SELECT text FROM documents WHERE name = ?1"));
    sqlite3_bind_text(*s, 1, name, -1, SQLITE_STATIC);
    return row(*s, "cannot read a document") ? col_text(*s, 0) : std::string();
  }

  static Stroke read_stroke_row(sqlite3_stmt* s) {
    Stroke k;
    k.id = sqlite3_column_int64(s, 0);
    k.condition.index = sqlite3_column_int(s, 1);
    k.condition.load_pa = col_real(s, 2);
    k.condition.flow_m3s = col_real(s, 3);
    k.condition.temp_c = col_real(s, 4);
    k.condition.valve8_only = sqlite3_column_int(s, 5) != 0;
    k.status = stroke_status_from_string(col_text(s, 6));
    k.reason = col_text(s, 7);
    k.t_start = col_real(s, 8);
    k.scenario = col_text(s, 9);
    return k;
  }

  /// The samples of one stroke in the order appended. The index delivers
  /// them by (t, rowid), which is the appended order whenever time never
  /// went backwards; otherwise they are sorted by rowid here (cheaper than
  /// asking SQLite to sort every stroke).
  void load_samples(Stroke& k) {
    Use s(stmt("SELECT rowid, " HC_SAMPLE_COLUMNS
               " FROM samples INDEXED BY samples_stroke_t WHERE stroke_id = ?1"));
    sqlite3_bind_int64(*s, 1, k.id);
    k.samples.clear();
    rowids.clear();
    while (row(*s, "cannot read samples")) {
      rowids.push_back(sqlite3_column_int64(*s, 0));
      k.samples.push_back(read_sample(*s, 1));
    }
    if (std::is_sorted(rowids.begin(), rowids.end())) return;
    std::vector<size_t> order(rowids.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return rowids[a] < rowids[b]; });
    std::vector<Sample> sorted;
    sorted.reserve(order.size());
    for (size_t i : order) sorted.push_back(k.samples[i]);
    k.samples = std::move(sorted);
  }
  std::vector<int64_t> rowids;  // scratch of load_samples

  bool stroke_exists(int64_t id) {
    Use s(stmt("SELECT 1 FROM strokes WHERE id = ?1"));
    sqlite3_bind_int64(*s, 1, id);
    return row(*s, "cannot look up a stroke");
  }

  void apply_connection_settings() {
    exec("PRAGMA journal_mode=WAL", "cannot switch to WAL mode");
    {
      Use s(stmt("PRAGMA journal_mode"));
      if (!row(*s, "cannot read the journal mode") || col_text(*s, 0) != "wal") {
        throw StoreError(where() + ": the file system does not support WAL mode");
      }
    }
    exec("PRAGMA synchronous=NORMAL; PRAGMA cache_size=-32768; PRAGMA temp_store=MEMORY",
         "cannot apply connection settings");
  }

  static std::unique_ptr<Impl> open_db(const std::filesystem::path& path, int flags);
};

namespace {

void remove_db_files(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::remove(path, ec);
  std::filesystem::remove(path.string() + "-wal", ec);
  std::filesystem::remove(path.string() + "-shm", ec);
  std::filesystem::remove(path.string() + "-journal", ec);
}

}  // namespace

std::unique_ptr<CampaignStore::Impl> CampaignStore::Impl::open_db(const std::filesystem::path& path,
                                                                  int flags) {
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &raw, flags | SQLITE_OPEN_NOMUTEX, nullptr);
  impl->db.reset(raw);
  if (rc != SQLITE_OK) impl->fail("cannot open the file");
  sqlite3_extended_result_codes(raw, 1);
  sqlite3_busy_timeout(raw, 5000);
  return impl;
}

CampaignStore CampaignStore::create(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    throw StoreError("cannot create campaign '" + path.string() + "': the file exists");
  }
  std::unique_ptr<Impl> impl;
  try {
    impl = Impl::open_db(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    // Larger pages suit the long runs of numeric rows (must precede WAL).
    impl->exec("PRAGMA page_size=16384", "cannot set the page size");
    impl->exec(("PRAGMA application_id=" + std::to_string(kApplicationId)).c_str(),
               "cannot set the application id");
    impl->apply_connection_settings();
    impl->exec("BEGIN IMMEDIATE", "cannot begin the schema transaction");
    impl->exec(kSchema, "cannot create the schema");
    const std::string meta = "INSERT INTO meta(key, value) VALUES ('schema_version', '" +
                             std::to_string(kSchemaVersion) +
                             "'), ('application', 'HydroCast'), ('created_utc', '" + utc_now_iso() + "')";
    impl->exec(meta.c_str(), "cannot write the schema version");
    impl->exec("COMMIT", "cannot commit the schema");
    impl->schema_version = kSchemaVersion;
  } catch (...) {
    impl.reset();
    remove_db_files(path);
    throw;
  }
  return CampaignStore(std::move(impl));
}

CampaignStore CampaignStore::open(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw StoreError("cannot open campaign '" + path.string() + "': no such file");
  }
  auto impl = Impl::open_db(path, SQLITE_OPEN_READWRITE);
  std::string not_ours = "campaign file '";
  not_ours += path.string();
  not_ours += "' is not a HydroCast campaign";
  int32_t app_id = 0;
  {
    sqlite3_stmt* raw = nullptr;
    if (sqlite3_prepare_v2(impl->db.get(), "PRAGMA application_id", -1, &raw, nullptr) != SQLITE_OK) {
      throw StoreError(not_ours + " (sqlite: " + sqlite3_errmsg(impl->db.get()) + ")");
    }
    Stmt s(raw);
    const int rc = sqlite3_step(raw);
    if (rc != SQLITE_ROW) throw StoreError(not_ours + " (sqlite: " + sqlite3_errmsg(impl->db.get()) + ")");
    app_id = sqlite3_column_int(raw, 0);
  }
  if (app_id != kApplicationId) {
    throw StoreError(not_ours + " (an SQLite file of another application, or an empty file)");
  }
  std::string version_text;
  {
    sqlite3_stmt* raw = nullptr;
    if (sqlite3_prepare_v2(impl->db.get(), "SELECT value FROM meta WHERE key = 'schema_version'", -1, &raw,
                           nullptr) != SQLITE_OK) {
      throw StoreError(not_ours + " (no meta table; sqlite: " + sqlite3_errmsg(impl->db.get()) + ")");
    }
    Stmt s(raw);
    if (sqlite3_step(raw) != SQLITE_ROW)
      throw StoreError(not_ours + " (no schema version in its meta table)");
    version_text = col_text(raw, 0);
  }
  int version = 0;
  try {
    size_t pos = 0;
    version = std::stoi(version_text, &pos);
    if (pos != version_text.size()) version = 0;
  } catch (const std::exception&) {
    version = 0;
  }
  if (version < 1) throw StoreError(not_ours + " (invalid schema version '" + version_text + "')");
  if (version > kSchemaVersion) {
    throw StoreError("campaign '" + path.string() + "' has schema version " + std::to_string(version) +
                     "; this HydroCast reads versions up to " + std::to_string(kSchemaVersion) +
                     ": open it with a newer HydroCast");
  }
  impl->apply_connection_settings();
  if (version == 1) {
    impl->exec("BEGIN IMMEDIATE", "cannot begin the schema upgrade");
    try {
      impl->exec(kMigrateV1, "cannot upgrade the schema from version 1");
      impl->exec("COMMIT", "cannot commit the schema upgrade");
    } catch (...) {
      sqlite3_exec(impl->db.get(), "ROLLBACK", nullptr, nullptr, nullptr);
      throw;
    }
    version = 2;
  }
  impl->schema_version = version;
  return CampaignStore(std::move(impl));
}

CampaignStore::CampaignStore(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
CampaignStore::CampaignStore(CampaignStore&&) noexcept = default;
CampaignStore& CampaignStore::operator=(CampaignStore&&) noexcept = default;
CampaignStore::~CampaignStore() = default;

const std::filesystem::path& CampaignStore::path() const { return impl_->path; }
int CampaignStore::schema_version() const { return impl_->schema_version; }

// --- metadata ---------------------------------------------------------------

void CampaignStore::set_meta(const std::string& key, const std::string& value) {
  if (key == "schema_version")
    throw StoreError(impl_->where() + ": the meta key 'schema_version' is reserved");
  Use s(impl_->stmt(
      "INSERT INTO meta(key, value) VALUES(?1, ?2) ON CONFLICT(key) DO UPDATE SET value = excluded.value"));
  bind_text(*s, 1, key);
  bind_text(*s, 2, value);
  impl_->done(*s, ("cannot set meta '" + key + "'").c_str());
}

std::optional<std::string> CampaignStore::meta(const std::string& key) const {
  Use s(impl_->stmt("SELECT value FROM meta WHERE key = ?1"));
  bind_text(*s, 1, key);
  if (!impl_->row(*s, "cannot read meta")) return std::nullopt;
  return col_text(*s, 0);
}

std::map<std::string, std::string> CampaignStore::all_meta() const {
  std::map<std::string, std::string> out;
  Use s(impl_->stmt("SELECT key, value FROM meta"));
  while (impl_->row(*s, "cannot read meta")) out[col_text(*s, 0)] = col_text(*s, 1);
  return out;
}

// --- rig and protocol files -------------------------------------------------

namespace {
void check_json(const std::string& where, const char* what, const std::string& json) {
  try {
    [[maybe_unused]] const auto doc = nlohmann::json::parse(json);
  } catch (const nlohmann::json::exception& e) {
    throw StoreError(where + ": the " + what + " is not valid JSON: " + e.what());
  }
}
}  // namespace

void CampaignStore::set_rig_json(const std::string& json) {
  check_json(impl_->where(), "rig file", json);
  impl_->set_document("rig", json);
}
std::string CampaignStore::rig_json() const { return impl_->document("rig"); }
void CampaignStore::set_protocol_json(const std::string& json) {
  check_json(impl_->where(), "protocol file", json);
  impl_->set_document("protocol", json);
}
std::string CampaignStore::protocol_json() const { return impl_->document("protocol"); }

// --- sensors ----------------------------------------------------------------

void CampaignStore::set_sensors(const std::vector<SensorInfo>& sensors) {
  Transaction tx(*this);
  impl_->exec("DELETE FROM sensors", "cannot replace the sensors");
  for (const auto& si : sensors) {
    const int c = static_cast<int>(si.channel);
    if (c < 0 || c >= kChannelCount) throw StoreError(impl_->where() + ": sensor with an invalid channel");
    Use s(impl_->stmt(
        "INSERT INTO sensors(channel, unit, range_lo, range_hi, serial, calibration_date, zero, span) "
        "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)"));
    sqlite3_bind_text(*s, 1, kChannelNames[static_cast<size_t>(c)], -1, SQLITE_STATIC);
    bind_text(*s, 2, si.unit);
    bind_real(*s, 3, si.range_lo);
    bind_real(*s, 4, si.range_hi);
    bind_text(*s, 5, si.serial);
    bind_text(*s, 6, si.calibration_date);
    bind_real(*s, 7, si.zero);
    bind_real(*s, 8, si.span);
    if (sqlite3_step(*s) != SQLITE_DONE) {
      impl_->fail(std::string("cannot store the sensor of channel ") + kChannelNames[static_cast<size_t>(c)]);
    }
  }
  tx.commit();
}

std::vector<SensorInfo> CampaignStore::sensors() const {
  std::vector<SensorInfo> out;
  Use s(impl_->stmt(
      "SELECT channel, unit, range_lo, range_hi, serial, calibration_date, zero, span FROM sensors"));
  while (impl_->row(*s, "cannot read the sensors")) {
    SensorInfo si;
    const std::string name = col_text(*s, 0);
    auto it = std::find(kChannelNames.begin(), kChannelNames.end(), name);
    if (it == kChannelNames.end()) {
      throw StoreError(impl_->where() + ": unknown sensor channel '" + name + "' in the sensors table");
    }
    si.channel = static_cast<Channel>(it - kChannelNames.begin());
    si.unit = col_text(*s, 1);
    si.range_lo = col_real(*s, 2);
    si.range_hi = col_real(*s, 3);
    si.serial = col_text(*s, 4);
    si.calibration_date = col_text(*s, 5);
    si.zero = col_real(*s, 6);
    si.span = col_real(*s, 7);
    out.push_back(std::move(si));
  }
  std::sort(out.begin(), out.end(), [](const SensorInfo& a, const SensorInfo& b) {
    return static_cast<int>(a.channel) < static_cast<int>(b.channel);
  });
  return out;
}

// --- strokes ----------------------------------------------------------------

int64_t CampaignStore::begin_stroke(const Condition& c, double t_start, const std::string& scenario) {
  Use s(impl_->stmt(
      "INSERT INTO strokes(cond_index, load_pa, flow_m3s, temp_c, valve8_only, status, reason, t_start, "
      "scenario) VALUES(?1, ?2, ?3, ?4, ?5, 'recording', '', ?6, ?7)"));
  sqlite3_bind_int(*s, 1, c.index);
  bind_real(*s, 2, c.load_pa);
  bind_real(*s, 3, c.flow_m3s);
  bind_real(*s, 4, c.temp_c);
  sqlite3_bind_int(*s, 5, c.valve8_only ? 1 : 0);
  bind_real(*s, 6, t_start);
  bind_text(*s, 7, scenario);
  impl_->done(*s, "cannot begin a stroke");
  return sqlite3_last_insert_rowid(impl_->db.get());
}

void CampaignStore::finish_stroke(int64_t id, StrokeStatus status, const std::string& reason) {
  Use s(impl_->stmt("UPDATE strokes SET status = ?2, reason = ?3 WHERE id = ?1"));
  sqlite3_bind_int64(*s, 1, id);
  const std::string_view st = to_string(status);
  sqlite3_bind_text(*s, 2, st.data(), static_cast<int>(st.size()), SQLITE_STATIC);
  bind_text(*s, 3, reason);
  impl_->done(*s, ("cannot finish stroke " + std::to_string(id)).c_str());
  if (sqlite3_changes(impl_->db.get()) == 0) {
    throw StoreError(impl_->where() + ": no stroke with id " + std::to_string(id));
  }
}

#define HC_STROKE_SELECT                                                                                   \
  "SELECT id, cond_index, load_pa, flow_m3s, temp_c, valve8_only, status, reason, t_start, scenario FROM " \
  "strokes"

void CampaignStore::for_each_stroke(const std::function<void(const Stroke&)>& fn, bool with_samples) const {
  // Strokes are listed first (small), so that no statement is active while
  // fn runs and fn may use the store freely.
  std::vector<Stroke> list;
  {
    Use s(impl_->stmt(HC_STROKE_SELECT " ORDER BY id"));
    while (impl_->row(*s, "cannot read the strokes")) list.push_back(Impl::read_stroke_row(*s));
  }
  for (auto& k : list) {
    if (with_samples) impl_->load_samples(k);
    fn(k);
    k.samples = {};
  }
}

std::vector<Stroke> CampaignStore::strokes(bool with_samples) const {
  std::vector<Stroke> out;
  {
    Use s(impl_->stmt(HC_STROKE_SELECT " ORDER BY id"));
    while (impl_->row(*s, "cannot read the strokes")) out.push_back(Impl::read_stroke_row(*s));
  }
  if (!with_samples || out.empty()) return out;
  // One pass over the samples table in storage order, distributing rows to
  // their strokes: much faster than one indexed query per stroke.
  std::unordered_map<int64_t, size_t> pos;
  pos.reserve(out.size() * 2);
  for (size_t i = 0; i < out.size(); ++i) pos.emplace(out[i].id, i);
  {
    Use s(impl_->stmt("SELECT stroke_id, " HC_SAMPLE_COLUMNS " FROM samples ORDER BY rowid"));
    int64_t last_id = INT64_MIN;
    Stroke* last = nullptr;
    while (impl_->row(*s, "cannot read samples")) {
      if (sqlite3_column_type(*s, 0) == SQLITE_NULL) continue;
      const int64_t id = sqlite3_column_int64(*s, 0);
      if (id != last_id) {
        auto it = pos.find(id);
        last = it == pos.end() ? nullptr : &out[it->second];
        last_id = id;
      }
      if (last) last->samples.push_back(read_sample(*s, 1));
    }
  }
  return out;
}

Stroke CampaignStore::stroke(int64_t id, bool with_samples) const {
  Stroke k;
  {
    Use s(impl_->stmt(HC_STROKE_SELECT " WHERE id = ?1"));
    sqlite3_bind_int64(*s, 1, id);
    if (!impl_->row(*s, "cannot read a stroke")) {
      throw StoreError(impl_->where() + ": no stroke with id " + std::to_string(id));
    }
    k = Impl::read_stroke_row(*s);
  }
  if (with_samples) impl_->load_samples(k);
  return k;
}

int64_t CampaignStore::stroke_count() const {
  Use s(impl_->stmt("SELECT count(*) FROM strokes"));
  impl_->row(*s, "cannot count strokes");
  return sqlite3_column_int64(*s, 0);
}

// --- samples ----------------------------------------------------------------

void CampaignStore::append_samples(std::optional<int64_t> stroke_id, std::span<const Sample> samples) {
  if (samples.empty()) return;
  if (stroke_id && !impl_->stroke_exists(*stroke_id)) {
    throw StoreError(impl_->where() + ": cannot append samples to stroke " + std::to_string(*stroke_id) +
                     ": no such stroke");
  }
  Transaction tx(*this);
  {
    Use s(impl_->stmt("INSERT INTO samples(stroke_id, " HC_SAMPLE_COLUMNS
                      ") VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15)"));
    if (stroke_id) {
      sqlite3_bind_int64(*s, 1, *stroke_id);
    } else {
      sqlite3_bind_null(*s, 1);
    }
    for (const Sample& x : samples) {
      if (std::isnan(x.t)) throw StoreError(impl_->where() + ": a sample without time (t is NaN)");
      bind_sample(*s, 2, x);
      if (sqlite3_step(*s) != SQLITE_DONE) impl_->fail("cannot append samples");
      sqlite3_reset(*s);
    }
  }
  tx.commit();
}

void CampaignStore::set_phases(int64_t stroke_id, std::span<const Sample> samples) {
  if (samples.empty()) return;
  Transaction tx(*this);
  {
    Use s(impl_->stmt("UPDATE samples SET phase = ?1 WHERE stroke_id = ?2 AND t = ?3 AND seq = ?4"));
    for (const Sample& x : samples) {
      if (x.phase == Phase::unknown) {
        sqlite3_bind_null(*s, 1);
      } else {
        sqlite3_bind_int(*s, 1, static_cast<int>(x.phase));
      }
      sqlite3_bind_int64(*s, 2, stroke_id);
      sqlite3_bind_double(*s, 3, x.t);
      sqlite3_bind_int64(*s, 4, static_cast<sqlite3_int64>(x.seq));
      if (sqlite3_step(*s) != SQLITE_DONE) impl_->fail("cannot set phases");
      sqlite3_reset(*s);
      if (sqlite3_changes(impl_->db.get()) != 1)
        throw StoreError(impl_->where() + ": stroke " + std::to_string(stroke_id) +
                         " has no sample at t = " + std::to_string(x.t) + " s, seq " + std::to_string(x.seq));
    }
  }
  tx.commit();
}

std::vector<Sample> CampaignStore::unassigned_samples() const {
  std::vector<Sample> out;
  Use s(impl_->stmt("SELECT " HC_SAMPLE_COLUMNS
                    " FROM samples INDEXED BY samples_stroke_t WHERE stroke_id IS NULL ORDER BY rowid"));
  while (impl_->row(*s, "cannot read samples")) out.push_back(read_sample(*s, 0));
  return out;
}

int64_t CampaignStore::sample_count(std::optional<int64_t> stroke_id) const {
  if (!stroke_id) {
    Use s(impl_->stmt("SELECT count(*) FROM samples"));
    impl_->row(*s, "cannot count samples");
    return sqlite3_column_int64(*s, 0);
  }
  Use s(impl_->stmt("SELECT count(*) FROM samples WHERE stroke_id = ?1"));
  sqlite3_bind_int64(*s, 1, *stroke_id);
  impl_->row(*s, "cannot count samples");
  return sqlite3_column_int64(*s, 0);
}

// --- events -----------------------------------------------------------------

void CampaignStore::log_event(const Event& e) {
  Use s(impl_->stmt(
      "INSERT INTO events(device_time, wall_time, kind, message, ambient_c) VALUES(?1, ?2, ?3, ?4, ?5)"));
  bind_real(*s, 1, e.device_time);
  bind_text(*s, 2, e.wall_time);
  bind_text(*s, 3, e.kind);
  bind_text(*s, 4, e.message);
  bind_real(*s, 5, e.ambient_c);
  impl_->done(*s, "cannot log an event");
}

std::vector<Event> CampaignStore::events() const {
  std::vector<Event> out;
  Use s(impl_->stmt("SELECT device_time, wall_time, kind, message, ambient_c FROM events ORDER BY id"));
  while (impl_->row(*s, "cannot read the event log")) {
    Event e;
    e.device_time = col_real(*s, 0);
    e.wall_time = col_text(*s, 1);
    e.kind = col_text(*s, 2);
    e.message = col_text(*s, 3);
    e.ambient_c = col_real(*s, 4);
    out.push_back(std::move(e));
  }
  return out;
}

// --- transactions -----------------------------------------------------------

CampaignStore::Transaction::Transaction(CampaignStore& store)
    : impl_(store.impl_.get()), name_("hc_tx_" + std::to_string(++impl_->savepoint_counter)) {
  impl_->exec(("SAVEPOINT " + name_).c_str(), "cannot begin a transaction");
}

CampaignStore::Transaction::~Transaction() {
  if (!open_) return;
  try {
    rollback();
  } catch (...) {  // NOLINT(bugprone-empty-catch): a destructor must not throw
  }
}

void CampaignStore::Transaction::commit() {
  if (!open_) throw StoreError(impl_->where() + ": transaction already ended");
  impl_->exec(("RELEASE " + name_).c_str(), "cannot commit a transaction");
  open_ = false;
}

void CampaignStore::Transaction::rollback() {
  if (!open_) throw StoreError(impl_->where() + ": transaction already ended");
  open_ = false;
  impl_->exec(("ROLLBACK TO " + name_ + "; RELEASE " + name_).c_str(), "cannot roll back a transaction");
}

}  // namespace hydrocast
