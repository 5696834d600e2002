// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/replay_source.hpp"

#include <QDateTime>
#include <algorithm>

#include "data/campaign_store.hpp"

namespace hydrocast::io {

ReplaySource::ReplaySource(const std::filesystem::path& campaign, double speed, QObject* parent)
    : Source(parent), speed_(speed) {
  const CampaignStore store = CampaignStore::open(campaign);
  samples_ = store.unassigned_samples();
  for (const Stroke& s : store.strokes(true))
    samples_.insert(samples_.end(), s.samples.begin(), s.samples.end());
  std::stable_sort(samples_.begin(), samples_.end(), [](const Sample& a, const Sample& b) {
    return a.epoch != b.epoch ? a.epoch < b.epoch : a.t < b.t;
  });
  connect(&timer_, &QTimer::timeout, this, &ReplaySource::tick);
}

void ReplaySource::start() {
  next_ = 0;
  t0_ = samples_.empty() ? 0.0 : samples_.front().t;
  started_ms_ = QDateTime::currentMSecsSinceEpoch();
  state_ = LinkState::streaming;
  emit stateChanged(state_, "replay");
  timer_.start(speed_ > 0 ? 20 : 0);
}

void ReplaySource::stop() {
  timer_.stop();
  state_ = LinkState::closed;
  emit stateChanged(state_, {});
}

void ReplaySource::tick() {
  SampleBatch b;
  if (speed_ > 0) {
    const double now = t0_ + (QDateTime::currentMSecsSinceEpoch() - started_ms_) * 1e-3 * speed_;
    while (next_ < samples_.size() && (samples_[next_].t <= now || samples_[next_].t < t0_))
      b.samples.push_back(samples_[next_++]);
  } else {
    const std::size_t end = std::min(samples_.size(), next_ + 10000);
    b.samples.assign(samples_.begin() + static_cast<std::ptrdiff_t>(next_),
                     samples_.begin() + static_cast<std::ptrdiff_t>(end));
    next_ = end;
  }
  if (!b.samples.empty()) emit samplesReady(b);
  if (next_ >= samples_.size()) stop();
}

}  // namespace hydrocast::io
