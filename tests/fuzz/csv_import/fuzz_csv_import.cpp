// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzzes the campaign CSV parser (and through it the LabVIEW layout reader)
// and the import dialog's sniffer: any input must either parse or raise
// CsvError, and the sniffer must not throw at all; any other exception,
// crash or sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "data/csv.hpp"
#include "data/csv_sniff.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  hydrocast::ImportOptions plain;
  hydrocast::ImportOptions lenient;
  lenient.allow_missing = true;
  lenient.delimiter = ';';
  hydrocast::ImportOptions mapped;
  mapped.column_map = {{"P1_bar", "pn_bar"}, {"time_ms", "t_ms"}};
  // the dialog's options: a header after a preamble, date-times, detected strokes, typed set points
  hydrocast::ImportOptions dialog;
  dialog.header_line = 2;
  dialog.iso_time = true;
  dialog.detect_strokes = true;
  dialog.decimal_comma = true;
  dialog.delimiter = '\t';
  dialog.set_load_pa = 2e6;
  dialog.skip_columns = {"x_mm"};
  const hydrocast::CsvSniff s = hydrocast::sniff_csv(text);
  if (s.header_line < 1 || s.rows.size() != s.row_lines.size()) __builtin_trap();
  for (const auto* opt : {&plain, &lenient, &mapped, &dialog}) {
    try {
      const auto parsed = hydrocast::parse_campaign_csv(text, *opt);
      // Touch the result so that nothing is optimised away.
      size_t n = parsed.unassigned.size();
      for (const auto& k : parsed.strokes) n += k.samples.size();
      if (n != parsed.rows) __builtin_trap();
    } catch (const hydrocast::CsvError&) {
    }
  }
  return 0;
}
