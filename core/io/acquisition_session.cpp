// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/acquisition_session.hpp"

#include <QDateTime>
#include <cmath>
#include <variant>

#include "data/phases.hpp"

namespace hydrocast::io {

AcquisitionSession::AcquisitionSession(CampaignStore& store, Source& source, int commit_ms, QObject* parent)
    : QObject(parent), store_(store) {
  connect(&source, &Source::samplesReady, this, &AcquisitionSession::on_samples);
  connect(&source, &Source::stateChanged, this, &AcquisitionSession::on_state);
  connect(&source, &Source::eventOccurred, this, &AcquisitionSession::on_event);
  connect(&timer_, &QTimer::timeout, this, &AcquisitionSession::commit);
  timer_.start(commit_ms);
}

AcquisitionSession::~AcquisitionSession() {
  try {
    finish();
  } catch (...) {  // a destructor must not throw; finish() reports errors to callers that call it
  }
}

void AcquisitionSession::on_samples(const SampleBatch& b) {
  if (finished_) return;
  counts_.received += b.samples.size();
  for (const Sample& s : b.samples) {
    last_t_ = s.t;
    const StrokeDetector::Step step = detector_.feed(s);
    if (step == StrokeDetector::Step::started) {
      open_ = Open{{s}, command_t_ <= s.t ? command_t_ : kNaN, kNaN};
      command_t_ = kNaN;
      // the stroke's id is known once begin_stroke ran: it is created at commit
      Run r;
      r.stroke = -static_cast<int64_t>(runs_.size()) - 1;  // placeholder, replaced in commit()
      r.samples.push_back(s);
      runs_.push_back(std::move(r));
      open_stroke_ = runs_.back().stroke;
      continue;
    }
    if (runs_.empty() || runs_.back().stroke != open_stroke_) runs_.push_back(Run{open_stroke_, {}});
    runs_.back().samples.push_back(s);
    if (open_stroke_) open_.samples.push_back(s);
    if (step == StrokeDetector::Step::finished && open_stroke_) {
      PhaseMarks m = marks_from_motion(open_.samples);
      if (std::isfinite(open_.t_command)) m.t_command = open_.t_command;
      if (std::isfinite(open_.t_close)) m.t_close = open_.t_close;
      label_phases(open_.samples, m);
      labelled_.push_back({*open_stroke_, std::move(open_.samples)});
      open_ = {};
      finishes_.push_back({*open_stroke_, StrokeStatus::complete, {}});
      open_stroke_.reset();
    }
  }
}

void AcquisitionSession::on_state(LinkState s, const QString& detail) {
  if (s != LinkState::lost && s != LinkState::failed && s != LinkState::closed) return;
  detector_.reset();
  if (open_stroke_) {
    finishes_.push_back({*open_stroke_, StrokeStatus::aborted, "link lost: " + detail.toStdString()});
    open_stroke_.reset();
    open_ = {};
  }
  commit();
}

void AcquisitionSession::on_event(const Event& e) { events_.push_back(e); }

void AcquisitionSession::note_command(const daq::Frame& command) {
  const auto* v = std::get_if<daq::SetDirectionalValve>(&command);
  if (!v || v->valve != 7) return;
  if (v->position == daq::ValvePosition::centre) {
    if (open_stroke_) open_.t_close = last_t_;
  } else {
    command_t_ = last_t_;
  }
}

void AcquisitionSession::commit() {
  if (runs_.empty() && events_.empty() && finishes_.empty() && labelled_.empty()) return;
  CampaignStore::Transaction tx(store_);
  // placeholders (negative) -> real stroke ids
  std::vector<std::pair<int64_t, int64_t>> ids;
  const auto real = [&](int64_t id) {
    if (id > 0) return id;
    for (auto& [ph, r] : ids)
      if (ph == id) return r;
    return id;
  };
  for (Run& r : runs_) {
    if (r.stroke && *r.stroke < 0 && real(*r.stroke) < 0) {
      const double t0 = r.samples.empty() ? kNaN : r.samples.front().t;
      const int64_t id = store_.begin_stroke(Condition{}, t0);
      ids.emplace_back(*r.stroke, id);
      ++counts_.strokes;
      events_.push_back(make_event(t0, "info", "stroke " + std::to_string(id) + " started"));
    }
    if (r.stroke) r.stroke = real(*r.stroke);
    store_.append_samples(r.stroke, r.samples);
  }
  for (const Labelled& l : labelled_) store_.set_phases(real(l.id), l.samples);
  for (Finish& f : finishes_) {
    f.id = real(f.id);
    store_.finish_stroke(f.id, f.status, f.reason);
    if (f.status == StrokeStatus::complete) ++counts_.complete;
    if (f.status == StrokeStatus::aborted) ++counts_.aborted;
    events_.push_back(make_event(kNaN, f.status == StrokeStatus::aborted ? "alarm" : "info",
                                 "stroke " + std::to_string(f.id) + " " + std::string(to_string(f.status)) +
                                     (f.reason.empty() ? "" : ": " + f.reason)));
  }
  for (const Event& e : events_) store_.log_event(e);
  tx.commit();
  for (const Run& r : runs_) counts_.stored += r.samples.size();
  ++counts_.commits;
  if (open_stroke_ && *open_stroke_ < 0) open_stroke_ = real(*open_stroke_);
  runs_.clear();
  if (open_stroke_) runs_.push_back(Run{open_stroke_, {}});
  finishes_.clear();
  labelled_.clear();
  events_.clear();
}

void AcquisitionSession::finish(const std::string& reason) {
  if (finished_) return;
  timer_.stop();
  if (open_stroke_) {
    finishes_.push_back({*open_stroke_, StrokeStatus::aborted, reason});
    open_stroke_.reset();
    open_ = {};
  }
  commit();
  finished_ = true;
}

}  // namespace hydrocast::io
