// SPDX-License-Identifier: GPL-3.0-or-later
// The report's page renderers: the report model (report.hpp) laid out as a
// self-contained HTML file (inline SVG charts) or an A4 PDF, its charts drawn
// through the one chart renderer (chart_render.hpp) on Qt Charts, so a
// QApplication must exist (the offscreen platform will do).
#pragma once

#include <QByteArray>
#include <filesystem>

#include "report/report.hpp"

namespace hydrocast::report {

enum class Format { html, pdf };
/// Format from the file's extension (.html, .htm, .pdf, any case); throws
/// ReportError naming the extension otherwise.
Format format_of(const std::filesystem::path& out);

/// Writes the report (to a temporary file next to `out`, renamed when
/// complete, so a failure leaves no partial file).
void write_html(const Report& r, const std::filesystem::path& out);
/// A4 portrait, page numbers "page N of M", charts as vectors, text as text.
/// Returns the number of pages.
int write_pdf(const Report& r, const std::filesystem::path& out);
/// By extension; returns the number of pages (1 for HTML).
int write_report(const Report& r, const std::filesystem::path& out);

/// The HTML text itself (what write_html writes).
QByteArray html_text(const Report& r);

}  // namespace hydrocast::report
