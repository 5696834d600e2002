// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/source.hpp"

#include <QDateTime>

#include "common/enum_names.hpp"

namespace hydrocast::io {
namespace {
const int kRegistered = [] {
  qRegisterMetaType<SampleBatch>();
  qRegisterMetaType<LinkState>();
  qRegisterMetaType<LinkStats>();
  qRegisterMetaType<LinkHealth>();
  qRegisterMetaType<Event>();
  return 0;
}();
}  // namespace

namespace {
constexpr EnumNames<LinkState, 6> kLinkStateNames{{{{LinkState::closed, "closed"},
                                                    {LinkState::connecting, "connecting"},
                                                    {LinkState::identifying, "identifying"},
                                                    {LinkState::streaming, "streaming"},
                                                    {LinkState::lost, "lost"},
                                                    {LinkState::failed, "failed"}}}};
}  // namespace

const char* to_string(LinkState s) { return kLinkStateNames.name(s).data(); }

void SourceWorker::set_state(LinkState s, const QString& detail) {
  if (s == state_) return;
  state_ = s;
  emit stateChanged(s, detail);
}

void SourceWorker::flush_batch() {
  if (batch_.samples.empty()) return;
  emit samplesReady(batch_);
  batch_.samples.clear();
  batch_.samples.reserve(256);
}

Event make_event(double t, const std::string& kind, const std::string& message) {
  Event e;
  e.device_time = t;
  e.wall_time = QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs).toStdString();
  e.kind = kind;
  e.message = message;
  return e;
}

void SourceWorker::emit_event(double t, const QString& kind, const QString& message) {
  emit eventOccurred(make_event(t, kind, message));
}

ThreadedSource::~ThreadedSource() { ThreadedSource::stop(); }

void ThreadedSource::start_worker(SourceWorker* w, const QString& thread_name, QThread::Priority priority,
                                  LinkState initial) {
  worker_ = w;
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(worker_, &SourceWorker::samplesReady, this, &Source::samplesReady);
  connect(worker_, &SourceWorker::stateChanged, this, [this](LinkState s, const QString& d) {
    state_ = s;
    emit stateChanged(s, d);
  });
  connect(worker_, &SourceWorker::statsUpdated, this, &Source::statsUpdated);
  connect(worker_, &SourceWorker::eventOccurred, this, &Source::eventOccurred);
  connect(worker_, &SourceWorker::errorOccurred, this, &Source::errorOccurred);
  thread_.setObjectName(thread_name);
  thread_.start(priority);
  QMetaObject::invokeMethod(worker_, "begin", Qt::QueuedConnection);
  state_ = initial;
}

void ThreadedSource::stop() {
  if (!worker_) return;
  QMetaObject::invokeMethod(worker_, "end", Qt::BlockingQueuedConnection);
  thread_.quit();
  thread_.wait();
  worker_ = nullptr;
  state_ = LinkState::closed;
}

void ThreadedSource::send(const daq::Frame& command) {
  if (!worker_ || !daq::is_command(command)) return;
  QMetaObject::invokeMethod(
      worker_, [w = worker_, command] { w->send_command(command); }, Qt::QueuedConnection);
}

}  // namespace hydrocast::io
