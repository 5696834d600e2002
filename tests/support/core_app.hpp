// SPDX-License-Identifier: GPL-3.0-or-later
// The event loop of a GoogleTest test of Qt Core code: one QCoreApplication
// for the process, and a wait for a condition with a deadline that keeps the
// loop running (no fixed sleeps).
#pragma once

#include <QCoreApplication>
#include <QElapsedTimer>
#include <functional>

namespace hydrocast::test {

/// The process's QCoreApplication, made at the first call.
inline QCoreApplication& core_app() {
  static int argc = 1;
  static char name[] = "hydrocast-test";
  static char* argv[] = {name, nullptr};
  static QCoreApplication a(argc, argv);
  return a;
}

/// Runs the event loop until done() or deadline_ms have passed; whether done() came true.
inline bool wait_for(const std::function<bool()>& done, int deadline_ms) {
  QElapsedTimer t;
  t.start();
  while (!done()) {
    if (t.elapsed() > deadline_ms) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
  }
  return true;
}

}  // namespace hydrocast::test
