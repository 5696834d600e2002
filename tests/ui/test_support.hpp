// Shared set-up of the ui test programs: isolated settings, quiet offscreen warnings.
#pragma once

#include <QCoreApplication>
#include <QDir>
#include <QtGlobal>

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

}  // namespace hydrocast::ui::test
