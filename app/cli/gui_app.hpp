// SPDX-License-Identifier: GPL-3.0-or-later
// The Qt application the drawing commands (report, acceptance --out) need (their
// charts are drawn on Qt Charts, which is built on Qt Widgets):
// offscreen when there is no display, without Qt's note that XDG_RUNTIME_DIR is
// unset (usual on a headless machine and not the user's concern).
#pragma once
#ifdef HC_HAVE_REPORT
#include <QApplication>
#include <cstdlib>
#include <memory>

namespace hydrocast::cli {

inline void quiet_gui_messages(QtMsgType type, const QMessageLogContext& ctx, const QString& msg) {
  if (msg.contains(QLatin1String("XDG_RUNTIME_DIR"))) return;
  qt_message_output(type, ctx, msg);
}

/// One QApplication for the command (it lives until the command returns).
inline std::unique_ptr<QApplication> make_gui_app() {
  if (!std::getenv("QT_QPA_PLATFORM") && !std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY"))
    setenv("QT_QPA_PLATFORM", "offscreen", 1);
  qInstallMessageHandler(quiet_gui_messages);
  static int argc = 1;
  static char name[] = "hydrocast-cli";
  static char* argv[] = {name, nullptr};
  return std::make_unique<QApplication>(argc, argv);
}

}  // namespace hydrocast::cli
#endif
