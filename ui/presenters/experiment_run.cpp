// SPDX-License-Identifier: GPL-3.0-or-later
#include "presenters/experiment_run.hpp"

#include <QDateTime>
#include <algorithm>
#include <cmath>
#include <set>

#include "data/phases.hpp"
#include "io/source.hpp"
#include "numeric/units.hpp"
#include "rig/campaign_runner.hpp"

namespace hydrocast::ui {

namespace {
constexpr double kRetractedX = 0.5e-3;  // m: cylinder 12 counts as retracted below this
}  // namespace

bool Watch::in_tolerance() const {
  if (!valid || !std::isfinite(value)) return false;
  if (at_most) return value <= target + tolerance;
  return std::abs(value - target) <= tolerance;
}

QString Watch::text() const {
  if (!valid) return {};
  const QString v = std::isfinite(value) ? QString::number(value, 'f', 2) : QStringLiteral("--");
  if (at_most)
    return QObject::tr("%1: %2 %3 (target at most %4 %3)")
        .arg(label, v, unit)
        .arg(target + tolerance, 0, 'f', 2);
  return QObject::tr("%1: %2 %3 (set %4 \u00b1 %5 %3)")
      .arg(label, v, unit)
      .arg(target, 0, 'f', 2)
      .arg(tolerance, 0, 'f', 2);
}

ExperimentRun::ExperimentRun(CampaignStore& store, rig::RigConfig rig, rig::Protocol protocol,
                             IoSource& source, QObject* parent)
    : QObject(parent), store_(store), rig_(std::move(rig)), proto_(std::move(protocol)), src_(source) {
  matrix_ = proto_.matrix();
  connect(&src_, &IoSource::samplesReady, this, &ExperimentRun::onSamples);
  connect(&src_, &IoSource::linkChanged, this, &ExperimentRun::onLinkChanged);
}

ExperimentRun::~ExperimentRun() = default;

std::vector<int> ExperimentRun::remaining(const CampaignStore& store, const std::vector<Condition>& matrix) {
  std::set<int> done;
  for (const Stroke& s : store.strokes(false))
    if (s.status == StrokeStatus::complete || s.status == StrokeStatus::rejected)
      done.insert(s.condition.index);
  std::vector<int> out;
  for (const Condition& c : matrix)
    if (!done.count(c.index)) out.push_back(c.index);
  return out;
}

int ExperimentRun::resumePoint(const CampaignStore& store, const std::vector<Condition>& matrix) {
  const auto r = remaining(store, matrix);
  return r.empty() ? static_cast<int>(matrix.size()) : r.front();
}

void ExperimentRun::log(const QString& kind, const QString& message) {
  const Event e = io::make_event(t_now_, kind, message);
  store_.log_event(e);
  emit eventLogged(e);
}

void ExperimentRun::start() {
  for (const Stroke& s : store_.strokes(false))
    if (s.status == StrokeStatus::recording)
      store_.finish_stroke(s.id, StrokeStatus::aborted, "interrupted: HydroCast closed during the stroke");
  store_.set_protocol_json(rig::protocol_to_json(proto_));
  if (store_.rig_json().empty()) store_.set_rig_json(rig::rig_to_json(rig_));
  todo_ = remaining(store_, matrix_);
  pos_ = 0;
  done_ = 0;
  wall_.start();
  wall_spent_ = 0.0;
  if (todo_.empty()) {
    enter(Phase::finished);
    store_.set_meta("run_state", "finished");
    emit runFinished();
    return;
  }
  store_.set_meta("run_state", "running");
  const bool resumed = todo_.size() != matrix_.size();
  log("info", resumed ? tr("run resumed at condition %1 of %2").arg(todo_.front() + 1).arg(matrix_.size())
                      : tr("run started: %1 conditions").arg(matrix_.size()));
  beginCondition();
}

std::optional<Condition> ExperimentRun::current() const {
  if (pos_ >= todo_.size()) return std::nullopt;
  return matrix_[static_cast<size_t>(todo_[pos_])];
}

double ExperimentRun::etaSeconds() const {
  if (done_ <= 0 || !wall_.isValid()) return -1.0;
  const double per = (wall_spent_ + static_cast<double>(wall_.elapsed()) / 1000.0) / done_;
  return per * static_cast<double>(totalCount() - done_);
}

void ExperimentRun::enter(Phase p) {
  phase_ = p;
  t_phase_ = -1.0;
  still_since_ = -1.0;
  emit changed();
}

void ExperimentRun::act(const rig::Setpoints& u, const QString& what) {
  if (src_.commandable()) {
    src_.command(u);
    awaiting_ = false;
    log("command", what);
  } else {
    awaiting_ = true;
    log("setpoint", what);
  }
}

void ExperimentRun::confirm() {
  if (!awaiting_) return;
  awaiting_ = false;
  t_phase_ = -1.0;
  log("confirm", tr("operator confirmed: %1").arg(instruction()));
  emit changed();
}

QString ExperimentRun::instruction() const {
  const auto c = current();
  switch (phase_) {
    case Phase::idle:
      return tr("Ready to run the test matrix.");
    case Phase::finished:
      return tr("The test matrix is done.");
    case Phase::paused:
      return tr("Paused: %1").arg(pause_reason_);
    default:
      break;
  }
  if (!c) return {};
  switch (phase_) {
    case Phase::retract:
      return tr("Set relief valve 25 to %1 MPa, extend load cylinder 16 against rod 12 (valve 17) and "
                "retract "
                "cylinder 12 (valve 7).")
          .arg(c->load_pa / kMPa, 0, 'f', 1);
    case Phase::settle:
      return c->valve8_only
                 ? tr("Centre valves 7 and 17; close throttle valve 9 and set speed-control valve 8 to "
                      "%1 L/min.")
                       .arg(c->flow_m3s / kLmin, 0, 'f', 1)
                 : tr("Centre valves 7 and 17; set throttle valve 9 to %1 L/min (valve 8 open).")
                       .arg(c->flow_m3s / kLmin, 0, 'f', 1);
    case Phase::heat:
      return tr("Hold the oil at %1 °C (heater) and wait until the temperature is in tolerance.")
          .arg(c->temp_c, 0, 'f', 1);
    case Phase::extend:
      return tr("Extend cylinder 12 through directional valve 7; the stroke is being recorded.");
    default:
      return {};
  }
}

void ExperimentRun::beginCondition() {
  const auto c = current();
  if (!c) {
    nextCondition();
    return;
  }
  rig::Setpoints u = src_.lastCommand();
  u.relief25 = c->load_pa;
  u.valve17 = 1;
  u.valve7 = -1;
  u.heater_on = true;
  u.heater_set = c->temp_c;
  enter(Phase::retract);
  log("setpoint", tr("condition %1: relief valve 25 set to %2 MPa, heater to %3 °C")
                      .arg(c->index + 1)
                      .arg(c->load_pa / kMPa, 0, 'f', 1)
                      .arg(c->temp_c, 0, 'f', 1));
  act(u, tr("valve 17 extend load cylinder, valve 7 retract cylinder 12"));
}

void ExperimentRun::nextCondition() {
  if (pos_ >= todo_.size()) {
    enter(Phase::finished);
    store_.set_meta("run_state", "finished");
    log("info", tr("run finished: %1 strokes").arg(done_));
    emit runFinished();
    return;
  }
  beginCondition();
}

void ExperimentRun::safeState() {
  rig::Setpoints u = src_.lastCommand();
  u.valve7 = 0;
  u.valve17 = 0;
  if (src_.commandable()) src_.command(u);
}

void ExperimentRun::abortStroke(const QString& why) {
  if (!stroke_id_) return;
  store_.finish_stroke(*stroke_id_, StrokeStatus::aborted, why.toStdString());
  emit strokeStored(*stroke_id_, QStringLiteral("aborted"), why);
  stroke_id_.reset();
  rec_.clear();
}

void ExperimentRun::pause(const QString& why) {
  if (phase_ == Phase::idle || phase_ == Phase::finished) return;
  if (phase_ == Phase::paused) {
    pause_reason_ = why;
    emit changed();
    return;
  }
  abortStroke(tr("aborted: %1").arg(why));
  safeState();
  wall_spent_ += static_cast<double>(wall_.elapsed()) / 1000.0;
  wall_.invalidate();
  pause_reason_ = why;
  awaiting_ = false;
  store_.set_meta("run_state", "paused");
  log("info", tr("run paused: %1").arg(why));
  enter(Phase::paused);
}

void ExperimentRun::resume() {
  if (phase_ != Phase::paused) return;
  link_paused_ = false;
  pause_reason_.clear();
  wall_.start();
  store_.set_meta("run_state", "running");
  log("info", tr("run resumed"));
  beginCondition();
}

void ExperimentRun::redo() {
  if (phase_ == Phase::idle || phase_ == Phase::finished) return;
  if (phase_ == Phase::paused) {
    resume();
    return;
  }
  if (phase_ != Phase::extend && last_stroke_id_ && last_index_ >= 0) {
    store_.finish_stroke(*last_stroke_id_, StrokeStatus::rejected,
                         "superseded: redone at the operator's request");
    emit strokeStored(*last_stroke_id_, QStringLiteral("rejected"), tr("superseded"));
    log("info", tr("stroke %1 (condition %2) to be redone").arg(*last_stroke_id_).arg(last_index_ + 1));
    todo_.insert(todo_.begin() + static_cast<long>(pos_), last_index_);
    --done_;
    last_stroke_id_.reset();
    last_index_ = -1;
  } else {
    abortStroke(tr("aborted: redone at the operator's request"));
    log("info", tr("condition restarted at the operator's request"));
  }
  beginCondition();
}

void ExperimentRun::skip() {
  if (pos_ >= todo_.size() || phase_ == Phase::finished || phase_ == Phase::idle) return;
  const auto c = current();
  abortStroke(tr("aborted: skipped at the operator's request"));
  log("info", tr("condition %1 skipped").arg(c ? c->index + 1 : 0));
  ++pos_;
  if (phase_ == Phase::paused) {
    emit changed();
    return;
  }
  safeState();
  nextCondition();
}

void ExperimentRun::onLinkChanged(bool up, const QString& reason) {
  if (!up) {
    log("link", tr("link lost: %1").arg(reason));
    if (phase_ != Phase::idle && phase_ != Phase::finished && phase_ != Phase::paused) {
      pause(tr("the link to the DAQ was lost (%1)").arg(reason));
      link_paused_ = true;
    }
  } else {
    log("link", tr("link restored"));
    if (phase_ == Phase::paused && link_paused_) resume();
  }
}

void ExperimentRun::onEmergencyStop(const QString& why) {
  link_paused_ = false;
  if (phase_ == Phase::idle || phase_ == Phase::finished) return;
  pause(tr("emergency stop (%1)").arg(why));
}

void ExperimentRun::onSamples(const SampleBatch& batch) {
  if (batch.samples.empty()) return;
  t_now_ = batch.samples.back().t;
  const Sample& last = batch.samples.back();
  const auto c = current();
  // the live value of the phase
  switch (phase_) {
    case Phase::retract:
      watch_ = {tr("Displacement x"), tr("mm"), last.measured.x * 1e3, kRetractedX * 1e3, 0.0, true, true};
      break;
    case Phase::settle:
    case Phase::heat:
      watch_ = {tr("Oil temperature T"),
                tr("°C"),
                last.measured.temp,
                c ? c->temp_c : kNaN,
                proto_.temp_tolerance,
                false,
                true};
      break;
    case Phase::extend:
      watch_ = {tr("Inlet flow Qs"),
                tr("L/min"),
                last.measured.qs / kLmin,
                c ? c->flow_m3s / kLmin : kNaN,
                c ? proto_.validation.max_flow_error * c->flow_m3s / kLmin : 0.0,
                false,
                true};
      break;
    default:
      watch_.valid = false;
      break;
  }
  if (awaiting_ || !c || phase_ == Phase::paused || phase_ == Phase::idle || phase_ == Phase::finished) {
    emit changed();
    return;
  }
  for (const Sample& s : batch.samples) {
    if (t_phase_ < 0) t_phase_ = s.t;
    // the detector sees every sample, so that its rest position is the protocol runner's
    const StrokeDetector::Step step = detector_.feed(s);
    const double x = s.measured.x;
    if (phase_ == Phase::retract) {
      if (std::isfinite(x) && x < kRetractedX) {
        if (still_since_ < 0) still_since_ = s.t;
      } else {
        still_since_ = -1;
      }
      const bool done = still_since_ >= 0 && s.t - still_since_ > 0.3;
      if (done || s.t - t_phase_ > 20.0) {
        if (!done) log("info", tr("cylinder 12 did not reach the retracted end in 20 s"));
        rig::Setpoints u = src_.lastCommand();
        u.valve17 = 0;
        u.valve7 = 0;
        u.throttle9 = c->valve8_only ? 0.0 : c->flow_m3s;
        u.valve8 = c->valve8_only ? c->flow_m3s : 0.0;
        enter(Phase::settle);
        act(u, c->valve8_only
                   ? tr("speed-control valve 8 set to %1 L/min").arg(c->flow_m3s / kLmin, 0, 'f', 1)
                   : tr("throttle valve 9 set to %1 L/min").arg(c->flow_m3s / kLmin, 0, 'f', 1));
        break;
      }
    } else if (phase_ == Phase::settle) {
      if (s.t - t_phase_ >= proto_.rest_time) {
        enter(Phase::heat);
        break;
      }
    } else if (phase_ == Phase::heat) {
      if (std::isfinite(s.measured.temp) && std::abs(s.measured.temp - c->temp_c) <= proto_.temp_tolerance) {
        rig::Setpoints u = src_.lastCommand();
        u.valve7 = 1;
        enter(Phase::extend);
        rec_.clear();
        rec_.reserve(static_cast<size_t>(20.0 * proto_.sample_rate));
        moving_ = false;
        detector_.expect_motion();
        stroke_id_ = store_.begin_stroke(*c, s.t);
        t_command_ = s.t;
        act(u, tr("directional valve 7 to extend"));
        break;
      }
    } else if (phase_ == Phase::extend) {
      rec_.push_back(s);
      if (step == StrokeDetector::Step::started) moving_ = true;
      const bool stop = s.t - t_phase_ >= proto_.stroke_timeout || step == StrokeDetector::Step::finished;
      if (stop) {
        finishStroke();
        break;
      }
    }
  }
  emit changed();
}

void ExperimentRun::finishStroke() {
  const auto c = current();
  rig::Setpoints u = src_.lastCommand();
  u.valve7 = 0;
  act(u, tr("directional valve 7 to centre"));
  awaiting_ = false;  // centring needs no confirmation to store the stroke
  Stroke st;
  st.condition = *c;
  // phases from the command the wizard gave and the measured displacement, as the protocol runner labels them
  PhaseMarks marks;
  marks.t_command = t_command_;
  label_phases(rec_, marks);
  st.samples = rig::recording_window(rec_, proto_);
  const std::string why = !moving_ ? std::string("no motion detected") : rig::validate_stroke(st, proto_);
  const StrokeStatus status = why.empty() ? StrokeStatus::complete : StrokeStatus::rejected;
  {
    CampaignStore::Transaction tx(store_);
    store_.append_samples(*stroke_id_, st.samples);
    store_.finish_stroke(*stroke_id_, status, why);
    tx.commit();
  }
  const int64_t id = *stroke_id_;
  stroke_id_.reset();
  rec_.clear();
  last_stroke_id_ = id;
  last_index_ = c->index;
  last_result_ = why.empty() ? tr("Stroke %1 (condition %2): complete, %3 samples")
                                   .arg(id)
                                   .arg(c->index + 1)
                                   .arg(st.samples.size())
                             : tr("Stroke %1 (condition %2): rejected, %3")
                                   .arg(id)
                                   .arg(c->index + 1)
                                   .arg(QString::fromStdString(why));
  log("info", last_result_);
  emit strokeStored(id,
                    QString::fromLatin1(to_string(status).data(), static_cast<int>(to_string(status).size())),
                    QString::fromStdString(why));
  ++done_;
  ++pos_;
  nextCondition();
}

}  // namespace hydrocast::ui
