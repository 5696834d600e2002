// SPDX-License-Identifier: GPL-3.0-or-later
// Shared set-up of the ui test programs: isolated settings, quiet offscreen warnings.
#pragma once

#include <QColor>
#include <QCoreApplication>
#include <QDir>
#include <QImage>
#include <QTemporaryDir>
#include <QtGlobal>
#include <cstdlib>

namespace hydrocast::ui::test {

inline QtMessageHandler& previous_handler() {
  static QtMessageHandler h = nullptr;
  return h;
}

inline void quiet_handler(QtMsgType type, const QMessageLogContext& ctx, const QString& msg) {
  if (msg.contains(QLatin1String("propagateSizeHints")) || msg.contains(QLatin1String("XDG_RUNTIME_DIR")))
    return;
  if (previous_handler()) previous_handler()(type, ctx, msg);
}

inline void init_test_app() {
  // settings of this test program alone: the ui tests run in parallel, and
  // one that sets (say) a serial source must not change what another sees
  static QTemporaryDir config, data;
  qputenv("XDG_CONFIG_HOME", config.path().toLocal8Bit());
  qputenv("XDG_DATA_HOME", data.path().toLocal8Bit());  // import profiles and the like
  QCoreApplication::setOrganizationName(QStringLiteral("HydroCastTest"));
  QCoreApplication::setApplicationName(QStringLiteral("hydrocast-test"));
  previous_handler() = qInstallMessageHandler(quiet_handler);
}

inline QString screenshot_dir() {
  QString d = qEnvironmentVariable("HC_SCREENSHOT_DIR");
  if (d.isEmpty()) d = QDir::tempPath() + QStringLiteral("/hc-screenshots");
  QDir().mkpath(d);
  return d;
}

/// Pixels of an image within `tol` of a colour in each channel (a drawn series).
inline int colour_pixels(const QImage& img, const QColor& c, int tol = 30) {
  int n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QColor p = img.pixelColor(x, y);
      if (std::abs(p.red() - c.red()) < tol && std::abs(p.green() - c.green()) < tol &&
          std::abs(p.blue() - c.blue()) < tol)
        ++n;
    }
  return n;
}

}  // namespace hydrocast::ui::test
