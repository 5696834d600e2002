// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/link_lifecycle.hpp"

#include <QPointer>
#include <QTimer>
#include <functional>

#include "common/enum_names.hpp"

namespace hydrocast::io {

namespace {

constexpr EnumNames<LinkPhase, 7> kPhaseNames{{{{LinkPhase::closed, "closed"},
                                                {LinkPhase::opening, "opening"},
                                                {LinkPhase::identifying, "identifying"},
                                                {LinkPhase::up, "up"},
                                                {LinkPhase::waiting, "waiting"},
                                                {LinkPhase::failed, "failed"},
                                                {LinkPhase::stopped, "stopped"}}}};

/// Two single-shot QTimers on the thread of their parent.
class QtLinkClock : public LinkClock {
 public:
  QtLinkClock(QObject* parent, std::function<void(LinkTimer)> fired) {
    for (LinkTimer t : {LinkTimer::reopen, LinkTimer::identify}) {
      auto* q = new QTimer(parent);
      q->setSingleShot(true);
      QObject::connect(q, &QTimer::timeout, q, [fired, t] { fired(t); });
      timer(t) = q;
    }
  }
  ~QtLinkClock() override {
    delete reopen_.data();
    delete identify_.data();
  }
  void start(LinkTimer t, int ms) override {
    if (timer(t)) timer(t)->start(ms);
  }
  void stop(LinkTimer t) override {
    if (timer(t)) timer(t)->stop();
  }

 private:
  QPointer<QTimer>& timer(LinkTimer t) { return t == LinkTimer::reopen ? reopen_ : identify_; }
  QPointer<QTimer> reopen_, identify_;
};

}  // namespace

const char* to_string(LinkPhase p) { return kPhaseNames.name(p).data(); }

LinkLifecycle::LinkLifecycle(LinkActions& owner, LinkLifecycleOptions o, std::unique_ptr<LinkClock> clock)
    : owner_(owner), o_(std::move(o)), clock_(std::move(clock)) {
  if (o_.device.isEmpty()) o_.device = o_.name;
}

LinkLifecycle::LinkLifecycle(LinkActions& owner, LinkLifecycleOptions o, QObject* timer_parent)
    : LinkLifecycle(owner, std::move(o), std::unique_ptr<LinkClock>()) {
  clock_ = std::make_unique<QtLinkClock>(timer_parent, [this](LinkTimer t) { timeout(t); });
}

LinkLifecycle::~LinkLifecycle() = default;

void LinkLifecycle::start() {
  if (phase_ == LinkPhase::closed) open();
}

void LinkLifecycle::open() {
  phase_ = LinkPhase::opening;
  owner_.open_link();
}

void LinkLifecycle::opened() {
  if (phase_ != LinkPhase::opening) return;
  ever_opened_ = true;
  phase_ = LinkPhase::identifying;
  owner_.report_state(LinkState::identifying, o_.name);
  clock_->start(LinkTimer::identify, o_.identify_ms);
  owner_.identify_link();
}

void LinkLifecycle::open_failed(const QString& why) {
  if (phase_ != LinkPhase::opening) return;
  if (!ever_opened_) {  // the first opening: no such port, no permission, refused
    phase_ = LinkPhase::failed;
    owner_.report_state(LinkState::failed, why);
    owner_.report_error(QString("cannot open %1: %2").arg(o_.device, why));
    return;
  }
  phase_ = LinkPhase::waiting;  // not back yet
  owner_.report_state(LinkState::lost, why);
  clock_->start(LinkTimer::reopen, o_.reopen_ms);
}

void LinkLifecycle::identified() {
  if (phase_ != LinkPhase::identifying) return;
  clock_->stop(LinkTimer::identify);
  phase_ = LinkPhase::up;
  ever_up_ = true;
  if (disconnected_) {
    disconnected_ = false;
    ++reconnects_;
    owner_.report_event(QString("link to %1 restored").arg(o_.name));
  }
  owner_.report_state(LinkState::streaming, o_.name);
}

void LinkLifecycle::lost(const QString& why) {
  if (phase_ == LinkPhase::identifying || phase_ == LinkPhase::up) lose(why);
}

void LinkLifecycle::lose(const QString& why) {
  clock_->stop(LinkTimer::identify);
  phase_ = LinkPhase::waiting;
  owner_.close_link();
  if (!disconnected_) {  // one error per disconnect
    disconnected_ = true;
    const QString msg = QString("link to %1 lost: %2").arg(o_.name, why);
    owner_.report_error(msg);
    owner_.report_event(msg);
  }
  owner_.report_state(LinkState::lost, why);
  clock_->start(LinkTimer::reopen, o_.reopen_ms);
}

void LinkLifecycle::device_reset(const QString& message) {
  ++resets_;
  owner_.report_event(message);
}

void LinkLifecycle::give_up(const QString& message) {
  if (phase_ == LinkPhase::failed || phase_ == LinkPhase::stopped) return;
  const bool was_open = open_now();
  clock_->stop(LinkTimer::identify);
  clock_->stop(LinkTimer::reopen);
  phase_ = LinkPhase::failed;
  if (was_open) owner_.close_link();
  owner_.report_state(LinkState::failed, message);
  owner_.report_error(message);
}

void LinkLifecycle::timeout(LinkTimer t) {
  if (t == LinkTimer::reopen) {
    if (phase_ == LinkPhase::waiting) open();
    return;
  }
  if (phase_ != LinkPhase::identifying) return;
  if (ever_up_) {  // the device was there before: it may come back
    lose(QString("no answer in %1 ms after reconnecting").arg(o_.identify_ms));
    return;
  }
  give_up(owner_.no_answer_text());
}

void LinkLifecycle::stop() {
  if (phase_ == LinkPhase::stopped) return;
  const bool was_open = open_now();
  clock_->stop(LinkTimer::identify);
  clock_->stop(LinkTimer::reopen);
  phase_ = LinkPhase::stopped;
  if (was_open) owner_.close_link();
  owner_.report_state(LinkState::closed, {});
}

}  // namespace hydrocast::io
