// SPDX-License-Identifier: GPL-3.0-or-later
#include "sources/replay_source.hpp"

#include <QElapsedTimer>
#include <cmath>

#include "data/campaign_store.hpp"

namespace hydrocast::ui {

ReplaySource::ReplaySource(QString path, double speed, QObject* parent)
    : SampleSource(parent), path_(std::move(path)), speed_(speed) {}

ReplaySource::~ReplaySource() { stop(); }

QString ReplaySource::name() const { return tr("Replay of %1").arg(path_); }

LinkHealth ReplaySource::health() const {
  std::lock_guard lk(mu_);
  return health_;
}

void ReplaySource::start() {
  if (thread_) return;
  stop_ = false;
  thread_ = QThread::create([this] { run(); });
  thread_->start();
}

void ReplaySource::stop() {
  if (!thread_) return;
  stop_ = true;
  thread_->wait();
  delete thread_;
  thread_ = nullptr;
}

void ReplaySource::run() {
  std::vector<Sample> all;
  try {
    const CampaignStore store = CampaignStore::open(path_.toStdString());
    store.for_each_stroke(
        [&](const Stroke& s) { all.insert(all.end(), s.samples.begin(), s.samples.end()); });
    const auto rest = store.unassigned_samples();
    all.insert(all.end(), rest.begin(), rest.end());
  } catch (const std::exception& e) {
    const QString why = tr("cannot replay %1: %2").arg(path_, QString::fromUtf8(e.what()));
    QMetaObject::invokeMethod(
        this, [this, why] { emit linkChanged(false, why); }, Qt::QueuedConnection);
    return;
  }
  if (all.empty()) return;
  QMetaObject::invokeMethod(
      this, [this] { emit linkChanged(true, {}); }, Qt::QueuedConnection);
  // replayed on a continuous clock: each sample keeps its spacing, gaps between strokes are closed
  QElapsedTimer clock;
  clock.start();
  double t_out = 0.0;
  size_t i = 0;
  qint64 frames = 0;
  while (!stop_) {
    QThread::msleep(20);
    const double now = static_cast<double>(clock.elapsed()) / 1000.0 * speed_;
    SampleBatch b;
    while (t_out < now && !stop_) {
      Sample s = all[i % all.size()];
      const Sample& prev = all[(i + all.size() - 1) % all.size()];
      const double step = (i % all.size()) == 0 ? 0.01 : std::clamp(s.t - prev.t, 1e-4, 0.05);
      t_out += step;
      s.t = t_out;
      s.seq = static_cast<uint32_t>(i);
      b.push_back(s);
      ++i;
    }
    frames += b.size();
    LinkHealth h;
    h.up = true;
    h.frames = frames;
    h.frames_per_s =
        static_cast<double>(frames) / std::max(1e-3, static_cast<double>(clock.elapsed()) / 1000.0);
    {
      std::lock_guard lk(mu_);
      health_ = h;
    }
    QMetaObject::invokeMethod(
        this,
        [this, b = std::move(b), h] {
          if (!b.isEmpty()) emit samplesReady(b);
          emit healthChanged(h);
        },
        Qt::QueuedConnection);
  }
}

}  // namespace hydrocast::ui
