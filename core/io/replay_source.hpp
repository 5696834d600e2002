// SPDX-License-Identifier: GPL-3.0-or-later
// A campaign file played back as a Source: its samples (strokes and
// continuous acquisition, in device-time order within each epoch) in
// batches, in real time (scaled by `speed`) or as fast as possible (speed 0).
#pragma once

#include <QTimer>
#include <filesystem>
#include <vector>

#include "io/source.hpp"

namespace hydrocast::io {

class ReplaySource : public Source {
  Q_OBJECT
 public:
  /// Reads the campaign now; throws StoreError.
  explicit ReplaySource(const std::filesystem::path& campaign, double speed = 1.0, QObject* parent = nullptr);
  void start() override;
  void stop() override;
  void send(const daq::Frame&) override {}
  LinkState state() const override { return state_; }
  std::size_t size() const { return samples_.size(); }

 private:
  void tick();
  std::vector<Sample> samples_;
  double speed_;
  std::size_t next_ = 0;
  double t0_ = 0.0;
  qint64 started_ms_ = 0;
  QTimer timer_;
  LinkState state_ = LinkState::closed;
};

}  // namespace hydrocast::io
