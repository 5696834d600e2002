// SPDX-License-Identifier: GPL-3.0-or-later
// Light and dark theme of the desktop app: Qt's Fusion style with a palette
// per theme and a small application style sheet (group box titles, tool tips).
#pragma once

#include <QPalette>
#include <QString>
#include <optional>

namespace hydrocast::ui {

enum class Theme { light, dark };

/// Stable strings for the settings file ("light", "dark").
QString theme_key(Theme t);
std::optional<Theme> theme_from_key(const QString& s);

QPalette theme_palette(Theme t);
QString theme_style_sheet(Theme t);
/// Sets the Fusion style, the palette and the style sheet on the running QApplication.
void apply_theme(Theme t);

/// Status text colours (in tolerance, warning, error) that keep a contrast of
/// at least 4.5:1 (WCAG 2 AA) against the palette's window colour: dark
/// shades on a light window, light shades on a dark one.
enum class Tone { ok, warning, error };
QColor tone_color(Tone tone, const QPalette& palette);
/// The same for the running application's palette, as a style sheet rule
/// ("color: #rrggbb;").
QString tone_style(Tone tone);

}  // namespace hydrocast::ui
