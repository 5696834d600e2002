// SPDX-License-Identifier: GPL-3.0-or-later
// A first look at a delimited text file before it is imported: which
// delimiter it uses (',' ';' or a tab), whether its numbers carry a decimal
// comma, which line holds the header (an instrument may write a preamble
// before it), and its first rows split into cells, for the import dialog's
// preview. A guess from the first lines only; the import itself
// (data/csv.hpp) checks every row.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace hydrocast {

struct CsvSniff {
  char delimiter = ',';
  bool decimal_comma = false;
  size_t header_line = 1;                      ///< 1-based line of the header
  std::vector<std::string> header;             ///< its cells, trimmed, quotes removed
  std::vector<std::vector<std::string>> rows;  ///< the first data rows after it
  std::vector<size_t> row_lines;               ///< the 1-based line of each of them
  bool lvm = false;  ///< a LabVIEW measurement file: its own header gave the settings (data/lvm.hpp)
};

/// Guesses delimiter, decimal separator and header line from the first 200 lines of `text`, and
/// splits the first `max_rows` data rows with them.
CsvSniff sniff_csv(std::string_view text, size_t max_rows = 20);

/// The header and first rows of `text` split with the given settings (the user's choice); the
/// decimal comma is left as guessed from the rows.
CsvSniff split_csv(std::string_view text, char delimiter, size_t header_line, size_t max_rows = 20);

/// Whether a cell reads as a number: with a decimal point, or with a decimal comma when `comma`.
bool looks_numeric(std::string_view cell, bool comma);

}  // namespace hydrocast
