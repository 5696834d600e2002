// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzzes the campaign CSV parser: any input must either parse or raise
// CsvError; any other exception, crash or sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "data/csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  hydrocast::ImportOptions plain;
  hydrocast::ImportOptions lenient;
  lenient.allow_missing = true;
  lenient.delimiter = ';';
  hydrocast::ImportOptions mapped;
  mapped.column_map = {{"P1_bar", "pn_bar"}, {"time_ms", "t_ms"}};
  for (const auto* opt : {&plain, &lenient, &mapped}) {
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
