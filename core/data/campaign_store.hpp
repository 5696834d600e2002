// SPDX-License-Identifier: GPL-3.0-or-later
// The campaign store: one SQLite file (WAL mode) holding everything a test
// campaign produces: metadata, the rig and protocol files, sensor metadata,
// strokes with their condition and status, samples (in strokes or from
// continuous acquisition) and the event log. SI units in every column.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "data/sample.hpp"

namespace hydrocast {

/// A failure of the campaign store; the message names the file and, where
/// SQLite reported one, its message.
struct StoreError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// One campaign file. Not thread-safe: use one store from one thread at a
/// time (open a second store on the same file for a concurrent reader).
class CampaignStore {
  struct Impl;

 public:
  /// Schema version written by this HydroCast; open() refuses newer files.
  static constexpr int kSchemaVersion = 2;

  /// Creates a new, empty campaign file. Throws StoreError if the file exists.
  static CampaignStore create(const std::filesystem::path& path);
  /// Opens an existing campaign. Throws StoreError if the file is missing, is
  /// not a HydroCast campaign, or has a newer schema version. A version-1 file
  /// is upgraded in place (samples gain a phase, strokes a scenario).
  static CampaignStore open(const std::filesystem::path& path);

  CampaignStore(CampaignStore&&) noexcept;
  CampaignStore& operator=(CampaignStore&&) noexcept;
  CampaignStore(const CampaignStore&) = delete;
  CampaignStore& operator=(const CampaignStore&) = delete;
  ~CampaignStore();

  const std::filesystem::path& path() const;
  int schema_version() const;

  // --- key/value metadata (the key "schema_version" is reserved) ---------
  void set_meta(const std::string& key, const std::string& value);
  std::optional<std::string> meta(const std::string& key) const;
  std::map<std::string, std::string> all_meta() const;

  // --- rig file and protocol file (JSON text, checked to be valid JSON) --
  void set_rig_json(const std::string& json);
  std::string rig_json() const;  ///< empty if never set
  void set_protocol_json(const std::string& json);
  std::string protocol_json() const;  ///< empty if never set

  // --- sensors: set_sensors replaces the whole list -----------------------
  void set_sensors(const std::vector<SensorInfo>& sensors);
  std::vector<SensorInfo> sensors() const;  ///< in channel order

  // --- strokes -----------------------------------------------------------
  /// Starts a stroke (status recording) and returns its id (1, 2, ...);
  /// scenario names its disturbance scenario (empty: none).
  int64_t begin_stroke(const Condition& condition, double t_start, const std::string& scenario = {});
  /// Sets a stroke's final status and reason. Throws StoreError for an unknown id.
  void finish_stroke(int64_t id, StrokeStatus status, const std::string& reason = {});
  /// All strokes in id order; samples only when asked.
  std::vector<Stroke> strokes(bool with_samples = false) const;
  /// One stroke. Throws StoreError for an unknown id.
  Stroke stroke(int64_t id, bool with_samples = true) const;
  /// Calls fn for every stroke in id order, loading one stroke's samples at a
  /// time. fn may use the store (including writes).
  void for_each_stroke(const std::function<void(const Stroke&)>& fn, bool with_samples = true) const;
  int64_t stroke_count() const;

  // --- samples -----------------------------------------------------------
  /// Appends samples to a stroke, or with std::nullopt to the continuous
  /// acquisition (samples of no stroke). NaN channels are stored as NULL.
  /// Samples are returned in the order they were appended.
  void append_samples(std::optional<int64_t> stroke_id, std::span<const Sample> samples);
  /// Sets the phase of a stroke's stored samples to those of `samples`, each
  /// found by its device time and sequence number (the acquisition labels a
  /// stroke once it is complete, after its samples were written). Throws
  /// StoreError for a sample that is not in the stroke.
  void set_phases(int64_t stroke_id, std::span<const Sample> samples);
  /// Samples that belong to no stroke, in the order appended.
  std::vector<Sample> unassigned_samples() const;
  /// Number of samples: of one stroke, or of the whole file with std::nullopt.
  int64_t sample_count(std::optional<int64_t> stroke_id = std::nullopt) const;

  // --- event log ---------------------------------------------------------
  void log_event(const Event& event);
  std::vector<Event> events() const;  ///< in the order logged

  /// An explicit transaction: everything done on the store between
  /// construction and commit() is written at once; without commit() the
  /// destructor rolls it back. Transactions nest (as SQLite savepoints).
  class Transaction {
   public:
    explicit Transaction(CampaignStore& store);
    ~Transaction();
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    void commit();
    void rollback();

   private:
    Impl* impl_;
    std::string name_;
    bool open_ = true;
  };

 private:
  explicit CampaignStore(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace hydrocast
