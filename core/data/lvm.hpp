// SPDX-License-Identifier: GPL-3.0-or-later
// LabVIEW measurement files (.lvm, NI's text format, writer versions 1 and
// 2): a file header of tagged lines (Separator, Decimal_Separator, X_Columns,
// ...) ended by ***End_of_Header***, then segments, each with its own header
// (Channels, Samples, Delta_X, ...) ended the same way, a line of column
// names (X_Value, the channels, Comment) and the rows; special blocks between
// ***Start_Special*** and ***End_Special***. HydroCast reads one as a
// delimited table: the layout below says which line holds the column names,
// which lines are headers of later segments (skipped; their column names must
// be the first segment's) and how to read the numbers. See
// docs/file-formats.md, "LabVIEW measurement files".
#pragma once

#include <cstddef>
#include <string_view>
#include <utility>
#include <vector>

namespace hydrocast {

struct LvmLayout {
  char delimiter = '\t';
  bool decimal_comma = false;
  size_t header_line = 0;       ///< 1-based line of the first segment's column names
  bool x_column = true;         ///< X_Columns One: the first column is the segment's x (time) values
  double delta_x = 0;           ///< the first segment's Delta_X (s): the sample period without an x column
  bool comment_column = false;  ///< the column names end with "Comment", a cell the rows may leave out
  std::vector<std::pair<size_t, size_t>>
      skipped;  ///< later segment headers, special blocks (1-based, inclusive)
  size_t segments = 0;
};

/// Whether the text is a LabVIEW measurement file (its first line starts with "LabVIEW Measurement").
bool is_lvm(std::string_view text);

/// The layout of a LabVIEW measurement file. Throws CsvError naming the line for what HydroCast does
/// not read: no segment, X_Columns Multi (an x column per channel), a Separator other than Tab or
/// Comma, a decimal comma with the comma separator, a later segment with other column names.
LvmLayout lvm_layout(std::string_view text);

}  // namespace hydrocast
