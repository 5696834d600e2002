// SPDX-License-Identifier: GPL-3.0-or-later
// hydrocast-rig on a pseudo-terminal for the ui tests that use a real serial link.
#pragma once

#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QStringList>
#include <QtTest>

namespace hydrocast::ui::test {

inline QString rig_binary() { return qEnvironmentVariable("HC_BIN_DIR") + QStringLiteral("/hydrocast-rig"); }

/// hydrocast-rig on a pty at `link`, logging to `log`; stopped (SIGTERM) when it goes.
struct RigProcess {
  QProcess p;
  RigProcess(const QString& link, const QString& log, const QStringList& extra = {}) {
    p.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    p.start(rig_binary(), QStringList{"--link", link, "--log", log} + extra);
  }
  ~RigProcess() {
    p.terminate();
    if (!p.waitForFinished(5000)) p.kill();
    p.waitForFinished(2000);
  }
};

/// True once `path` exists (the rig made its link), false after `ms`.
inline bool wait_for_file(const QString& path, int ms) {
  QElapsedTimer t;
  t.start();
  while (!QFile::exists(path) && t.elapsed() < ms) QTest::qWait(20);
  return QFile::exists(path);
}

}  // namespace hydrocast::ui::test
