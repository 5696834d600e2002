// SPDX-License-Identifier: GPL-3.0-or-later
// Campaign CSV: export of a campaign's samples with their stroke and
// condition, and import of logs (from HydroCast or from a real rig with other
// column names and units). The columns and units are documented in
// docs/file-formats.md, section "Campaign CSV".
//
// Numbers are written and read as exact decimals: a value is written as the
// shortest decimal that reads back to the same double, shifted to the
// engineering unit by decimal arithmetic (MPa, mm: a power of ten; L/min: a
// factor 6 and a power of ten), and the importer undoes the shift in
// decimal before rounding once to double. For L/min the value rounded to 15
// digits is written instead when it reads back to the same bits (5.98, not
// 5.98000000000000002). Export followed by import gives back every value
// bit for bit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "data/sample.hpp"

namespace hydrocast {

class CampaignStore;

/// An import stopped by its progress callback; nothing was stored.
struct CsvCancelled : std::runtime_error {
  CsvCancelled() : std::runtime_error("import cancelled") {}
};

/// An invalid CSV file. row() is the 1-based line number in the file (the
/// header is the line it is on, normally 1); column() the column's name as
/// written in the file (empty when no single column is at fault).
class CsvError : public std::runtime_error {
 public:
  CsvError(size_t row, std::string column, const std::string& message);
  size_t row() const { return row_; }
  const std::string& column() const { return column_; }

 private:
  size_t row_;
  std::string column_;
};

struct ImportOptions {
  /// Renames file columns to HydroCast columns before anything else, e.g.
  /// {"P_cap [bar]", "pn_bar"}. Each key must be a column of the file and
  /// each value a HydroCast column (with a unit suffix where it has a unit).
  std::map<std::string, std::string> column_map;
  /// When true, an empty or "nan" cell in a measured channel is a missing
  /// value (NaN, for cleaning to handle); when false it is an error.
  bool allow_missing = false;
  /// Status of imported strokes when the file has no status column.
  StrokeStatus default_status = StrokeStatus::complete;
  char delimiter = ',';
  /// Numbers written with a decimal comma (1,5 for 1.5), as a German or French spreadsheet exports
  /// them; needs a delimiter other than ','. A cell with both '.' and ',' is refused.
  bool decimal_comma = false;
  /// > 0: the file has no time column; sample k (0-based data row) is at t = k / rate [Hz].
  double rate = 0.0;
  /// Per file column (its name as written): value = raw * gain + offset, in the unit the column is
  /// read in (after the column map), before conversion to SI. For raw ADC counts, for example.
  std::map<std::string, std::pair<double, double>> scale;
  /// File columns not to import even where their names are HydroCast columns.
  std::vector<std::string> skip_columns;
  /// 1-based line of the header row: the lines before it (an instrument's preamble) are skipped.
  size_t header_line = 1;
  /// The time column holds ISO 8601 date-times (2026-12-20T18:43:43.125; a space for the T; a decimal
  /// comma; an optional Z or +hh:mm): t is the seconds since the first row's, the zone applied.
  bool iso_time = false;
  /// Without a stroke_id column: the record is cut into strokes by the stroke detector (the rules of
  /// data/stroke_detector.hpp); the samples between strokes are kept as continuous acquisition, and a
  /// stroke the file ends in is stored as aborted.
  bool detect_strokes = false;
  /// Set points for the strokes of a file without a column for them (NaN: not given), SI units.
  double set_load_pa = kNaN, set_flow_m3s = kNaN, set_temp_c = kNaN;
  /// Called every few thousand rows with the share of the file read; returning false cancels
  /// (CsvCancelled).
  std::function<bool(double)> progress;
};

/// An import profile (docs/file-formats.md, "Import profiles"): the options of one kind of file as JSON,
/// {"format": "hydrocast-import-profile", "name", "header": [the file's column names], "delimiter",
/// "decimal_comma", "header_line", "rate_Hz", "iso_time", "detect_strokes", "set_points": {"load_MPa",
/// "flow_Lmin", "temp_C"}, "columns": {FROM: TO}, "scale": {COL: [gain, offset]}, "allow_missing"};
/// every key but "format" optional ("name" and "header" say which files it is for and do not change
/// the import). Throws CsvError (row 0, the key as the column) on a bad profile.
ImportOptions parse_import_profile(std::string_view json_text);
std::string import_profile_to_json(const ImportOptions& o);

/// An ISO 8601 date-time (YYYY-MM-DDThh:mm:ss, a space for the T, an optional fraction after '.' or ',',
/// an optional Z or +hh:mm / -hhmm zone; none: UTC) as whole seconds since 1970-01-01T00:00:00Z and the
/// fraction of a second; nullopt when `s` is not one.
std::optional<std::pair<int64_t, double>> parse_iso_datetime(std::string_view s);

/// The result of parsing: SI units, validated, not yet stored.
struct ParsedCsv {
  /// Strokes in order of first appearance; id is the file's stroke_id (0 when
  /// the file has no stroke_id column and so holds one stroke); t_start is
  /// the time of its first sample.
  std::vector<Stroke> strokes;
  /// Rows whose stroke_id cell is empty: continuous acquisition.
  std::vector<Sample> unassigned;
  size_t rows = 0;  ///< data rows
  /// File columns that are not HydroCast columns and were skipped.
  std::vector<std::string> ignored_columns;
  /// Measured channels the file has no column for, stored as missing (NaN): "qs" for a rig without a
  /// flow meter (the only measured channel that may be absent).
  std::vector<std::string> missing_channels;
};

/// Parses and validates a whole campaign CSV; touches no store. Throws
/// CsvError on the first problem found. A LabVIEW measurement file (data/lvm.hpp) is read with the
/// delimiter, decimal separator and header line its own header gives (the options' are replaced),
/// its later segment headers skipped, and without an x column at the rate 1 / Delta_X.
ParsedCsv parse_campaign_csv(std::string_view text, const ImportOptions& options = {});

struct ImportReport {
  size_t rows = 0;
  size_t strokes = 0;
  size_t unassigned_samples = 0;
  std::vector<int64_t> stroke_ids;  ///< ids the strokes received in the store
  std::vector<std::string> ignored_columns;
  std::vector<std::string> missing_channels;  ///< as ParsedCsv::missing_channels
};

/// Writes parsed data into the store in one transaction: each stroke becomes
/// a new stroke of the campaign (new ids), unassigned rows become continuous
/// acquisition samples.
ImportReport store_parsed_csv(const ParsedCsv& parsed, CampaignStore& store);

/// Reads the whole stream, parses and validates it, then writes it into the
/// store in one transaction: on any error nothing is written.
ImportReport import_csv(std::istream& in, CampaignStore& store, const ImportOptions& options = {});

/// The export header row (without line end).
std::string campaign_csv_header();

/// Writes every sample of every stroke (id order), then the samples of no
/// stroke (empty stroke and condition cells). Returns the data rows written.
/// Strokes without samples produce no row.
size_t export_csv(const CampaignStore& store, std::ostream& out);

/// Writes the rows of one stroke (no header), as export_csv does.
void write_stroke_csv_rows(const Stroke& stroke, std::ostream& out);

/// Formats an SI value in an engineering unit of the export ("MPa", "Lmin",
/// "mm", "C", "s") as the exact decimal described above; NaN gives "".
std::string format_csv_value(double value_si, std::string_view unit);

/// Parses a cell holding a number in a CSV unit suffix ("MPa", "bar", "kPa",
/// "Pa", "Lmin", "m3s", "mm", "m", "C", "s", "ms") and converts it to SI.
/// Throws std::invalid_argument for a non-number or an unknown unit.
double parse_csv_value(std::string_view cell, std::string_view unit);

}  // namespace hydrocast
