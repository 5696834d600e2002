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

}  // namespace hydrocast::ui
