// SPDX-License-Identifier: GPL-3.0-or-later
// One job at a time off the GUI thread (evaluating a model for the results
// view, writing a report or an export): the work runs on a std::thread, its
// result or error comes back on the owner's thread, and the destructor
// waits for a running job (which can be told to cancel through its
// progress callback).
#pragma once

#include <QMetaObject>
#include <QObject>
#include <QPointer>
#include <QString>
#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <thread>

namespace hydrocast::ui {

class BackgroundJob : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;
  ~BackgroundJob() override {
    cancel_ = true;
    if (thread_.joinable()) thread_.join();
  }
  bool running() const { return running_; }
  void cancel() { cancel_ = true; }
  /// True once cancel() was called for the running job (poll from the work).
  bool cancelled() const { return cancel_; }

  /// Runs `work` off the GUI thread; `done(result)` or `failed(message)`
  /// runs on this object's thread afterwards. False if a job is running.
  template <class R>
  bool start(std::function<R()> work, std::function<void(std::shared_ptr<R>)> done,
             std::function<void(const QString&)> failed) {
    if (running_) return false;
    if (thread_.joinable()) thread_.join();
    cancel_ = false;
    running_ = true;
    QPointer<BackgroundJob> self(this);
    thread_ = std::thread([self, work = std::move(work), done = std::move(done), failed = std::move(failed)] {
      std::shared_ptr<R> result;
      QString error;
      try {
        result = std::make_shared<R>(work());
      } catch (const std::exception& e) {
        error = QString::fromUtf8(e.what());
      }
      QMetaObject::invokeMethod(
          self.data(),
          [self, result, error, done, failed] {
            if (!self) return;
            self->running_ = false;
            if (result)
              done(result);
            else
              failed(error);
            emit self->idle();
          },
          Qt::QueuedConnection);
    });
    return true;
  }

  /// From the work: runs fn on this object's thread later (dropped if this
  /// object is gone by then).
  void post(std::function<void()> fn) {
    QPointer<BackgroundJob> self(this);
    QMetaObject::invokeMethod(
        this,
        [self, fn = std::move(fn)] {
          if (self) fn();
        },
        Qt::QueuedConnection);
  }

 signals:
  void idle();

 private:
  std::thread thread_;
  std::atomic<bool> cancel_{false};
  bool running_ = false;
};

}  // namespace hydrocast::ui
