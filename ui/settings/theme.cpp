// SPDX-License-Identifier: GPL-3.0-or-later
#include "settings/theme.hpp"

#include <QApplication>
#include <QStyle>
#include <QStyleFactory>

namespace hydrocast::ui {

QString theme_key(Theme t) { return t == Theme::dark ? QStringLiteral("dark") : QStringLiteral("light"); }

std::optional<Theme> theme_from_key(const QString& s) {
  if (s == QLatin1String("light")) return Theme::light;
  if (s == QLatin1String("dark")) return Theme::dark;
  return std::nullopt;
}

QPalette theme_palette(Theme t) {
  if (t == Theme::light) {
    QStyle* fusion = QStyleFactory::create(QStringLiteral("Fusion"));
    QPalette p = fusion ? fusion->standardPalette() : QPalette(QColor(0xef, 0xef, 0xef));
    delete fusion;
    p.setColor(QPalette::Highlight, QColor(0x1f, 0x4e, 0x79));
    p.setColor(QPalette::Link, QColor(0x1f, 0x4e, 0x79));
    return p;
  }
  const QColor window(0x2b, 0x2d, 0x30), base(0x1e, 0x1f, 0x22), text(0xdf, 0xe1, 0xe5);
  const QColor disabled(0x7f, 0x83, 0x8a), button(0x35, 0x37, 0x3b), highlight(0x3d, 0x7e, 0xc4);
  QPalette p;
  p.setColor(QPalette::Window, window);
  p.setColor(QPalette::WindowText, text);
  p.setColor(QPalette::Base, base);
  p.setColor(QPalette::AlternateBase, window);
  p.setColor(QPalette::ToolTipBase, base);
  p.setColor(QPalette::ToolTipText, text);
  p.setColor(QPalette::PlaceholderText, disabled);
  p.setColor(QPalette::Text, text);
  p.setColor(QPalette::Button, button);
  p.setColor(QPalette::ButtonText, text);
  p.setColor(QPalette::BrightText, QColor(0xff, 0x6b, 0x6b));
  p.setColor(QPalette::Light, QColor(0x45, 0x48, 0x4d));
  p.setColor(QPalette::Midlight, QColor(0x3a, 0x3c, 0x40));
  p.setColor(QPalette::Mid, QColor(0x24, 0x25, 0x28));
  p.setColor(QPalette::Dark, QColor(0x18, 0x19, 0x1b));
  p.setColor(QPalette::Shadow, QColor(0x0c, 0x0c, 0x0d));
  p.setColor(QPalette::Highlight, highlight);
  p.setColor(QPalette::HighlightedText, Qt::white);
  p.setColor(QPalette::Link, QColor(0x6c, 0xb4, 0xff));
  p.setColor(QPalette::LinkVisited, QColor(0xb4, 0x8c, 0xff));
  for (auto role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText, QPalette::HighlightedText})
    p.setColor(QPalette::Disabled, role, disabled);
  p.setColor(QPalette::Disabled, QPalette::Base, window);
  p.setColor(QPalette::Disabled, QPalette::Button, window);
  p.setColor(QPalette::Disabled, QPalette::Highlight, QColor(0x50, 0x53, 0x58));
  return p;
}

QString theme_style_sheet(Theme t) {
  const QString border = t == Theme::dark ? QStringLiteral("#4a4d52") : QStringLiteral("#b8bcc2");
  return QStringLiteral(
             "QGroupBox { font-weight: bold; border: 1px solid %1; border-radius: 4px; margin-top: 1.2em; }"
             " QGroupBox::title { subcontrol-origin: margin; left: 8px; padding: 0 4px; }"
             " QToolTip { border: 1px solid %1; padding: 3px; }")
      .arg(border);
}

void apply_theme(Theme t) {
  QApplication::setStyle(QStyleFactory::create(QStringLiteral("Fusion")));
  QApplication::setPalette(theme_palette(t));
  if (auto* app = qobject_cast<QApplication*>(QCoreApplication::instance()))
    app->setStyleSheet(theme_style_sheet(t));
}

QColor tone_color(Tone tone, const QPalette& palette) {
  const bool dark = palette.color(QPalette::Window).lightnessF() < 0.5;
  switch (tone) {
    case Tone::ok:
      return dark ? QColor(0x5f, 0xd3, 0x6f) : QColor(0x17, 0x70, 0x2a);
    case Tone::warning:
      return dark ? QColor(0xff, 0xb0, 0x40) : QColor(0x90, 0x50, 0x00);
    case Tone::error:
      return dark ? QColor(0xff, 0x6b, 0x6b) : QColor(0xb0, 0x10, 0x10);
  }
  return palette.color(QPalette::WindowText);
}

QString tone_style(Tone tone) {
  return QStringLiteral("color: %1;").arg(tone_color(tone, QApplication::palette()).name());
}

}  // namespace hydrocast::ui
