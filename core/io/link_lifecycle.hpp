// SPDX-License-Identifier: GPL-3.0-or-later
// The one reconnect state machine of HydroCast's device links (the serial
// line protocol, the text stream, Modbus RTU and TCP): a link is opened,
// identified (the first valid data or answer within a time), up, lost and
// reopened on a timer until the device is back, with one error per
// disconnect; a device reset while up is counted and logged, not a loss.
// The owner (a source's worker) opens, closes and asks the device; the
// lifecycle decides what happens next and says what to report. Its two
// timers come from a LinkClock: QTimers on the owner's thread, or a test's
// own clock. docs/acquisition.md, "The link's lifecycle". Qt Core only.
#pragma once

#include <QString>
#include <cstdint>
#include <memory>

#include "io/source.hpp"

class QObject;

namespace hydrocast::io {

enum class LinkPhase {
  closed,       ///< not started
  opening,      ///< the owner opens the port or connects (an answer may come later)
  identifying,  ///< open; waiting for the device's first valid data
  up,           ///< the device answers
  waiting,      ///< lost; the port is closed until the reopen timer fires
  failed,       ///< given up: the first opening failed, or the device never answered or is not the one
  stopped,      ///< stop() was called
};
const char* to_string(LinkPhase p);

enum class LinkTimer { reopen, identify };

/// What the owner of a link does when its lifecycle asks. Each call is the
/// last thing a transition does, so the owner may answer with an event at once
/// (open_link() calling opened() or open_failed()).
class LinkActions {
 public:
  /// Open the port, or start connecting; answer with opened() or open_failed().
  virtual void open_link() = 0;
  /// Take what is still in flight, deliver the pending batch, close.
  virtual void close_link() = 0;
  /// The port just opened: ask the device (IDENT and START, the first poll); answer with identified().
  virtual void identify_link() = 0;
  /// Why the device gave no valid data within the identify time at its first connection (the error
  /// when giving up).
  virtual QString no_answer_text() const = 0;
  virtual void report_state(LinkState s, const QString& detail) = 0;
  /// A user-facing error: one per disconnect, one when giving up.
  virtual void report_error(const QString& message) = 0;
  /// A "link" event for the campaign log (loss, restore, device reset).
  virtual void report_event(const QString& message) = 0;

 protected:
  ~LinkActions() = default;
};

/// The lifecycle's two single-shot timers; a fired timer calls LinkLifecycle::timeout().
class LinkClock {
 public:
  virtual ~LinkClock() = default;
  /// (Re)starts `t` to fire once after `ms`.
  virtual void start(LinkTimer t, int ms) = 0;
  virtual void stop(LinkTimer t) = 0;
};

struct LinkLifecycleOptions {
  QString name;            ///< the link in its messages: "link to NAME lost: why", "link to NAME restored"
  QString device;          ///< what is opened, in "cannot open DEVICE: why" (empty: the name)
  int reopen_ms = 200;     ///< between a loss (or a failed reopening) and the next opening
  int identify_ms = 1500;  ///< from the opening to the first valid data
};

class LinkLifecycle {
 public:
  /// Timers from `clock` (a test's).
  LinkLifecycle(LinkActions& owner, LinkLifecycleOptions o, std::unique_ptr<LinkClock> clock);
  /// QTimers parented to `timer_parent`, on its thread.
  LinkLifecycle(LinkActions& owner, LinkLifecycleOptions o, QObject* timer_parent);
  ~LinkLifecycle();
  LinkLifecycle(const LinkLifecycle&) = delete;
  LinkLifecycle& operator=(const LinkLifecycle&) = delete;

  // ---- events; one that does not fit the phase is ignored ----
  /// closed: open the link.
  void start();
  /// opening: the port is open (or the TCP connection made): identify.
  void opened();
  /// opening: the first opening gives up ("cannot open DEVICE: why"); a reopening waits and retries.
  void open_failed(const QString& why);
  /// identifying: the first valid data since the opening; the link is up (restored after a loss).
  void identified();
  /// identifying or up: the port went away (unplugged, a read or write error) or the device stopped
  /// answering: close, report the loss once per disconnect, reopen after reopen_ms.
  void lost(const QString& why);
  /// The device restarted (a new epoch, a hello, its clock went back; also seen in the bytes taken at a
  /// loss): counted and logged; the phase stays as it is (a reset is not a loss).
  void device_reset(const QString& message);
  /// The device answers but is not the one (wrong identity, a map that does not fit): close and give up.
  void give_up(const QString& message);
  /// A timer fired. identify, when the link was never up: give up with no_answer_text(); after it was up:
  /// lost, and retried.
  void timeout(LinkTimer t);
  /// Close (when open), stop the timers, report closed.
  void stop();

  LinkPhase phase() const { return phase_; }
  bool up() const { return phase_ == LinkPhase::up; }
  /// The link has been up at least once since start().
  bool ever_up() const { return ever_up_; }
  /// Times the link came back (was up again) after a loss.
  uint64_t reconnects() const { return reconnects_; }
  /// Device resets reported.
  uint64_t resets() const { return resets_; }
  const LinkLifecycleOptions& options() const { return o_; }

 private:
  void open();
  void lose(const QString& why);
  bool open_now() const {
    return phase_ == LinkPhase::opening || phase_ == LinkPhase::identifying || phase_ == LinkPhase::up;
  }

  LinkActions& owner_;
  LinkLifecycleOptions o_;
  std::unique_ptr<LinkClock> clock_;
  LinkPhase phase_ = LinkPhase::closed;
  bool ever_opened_ = false, ever_up_ = false;
  bool disconnected_ = false;  ///< lost and not up again since: the one error was given
  uint64_t reconnects_ = 0, resets_ = 0;
};

}  // namespace hydrocast::io
