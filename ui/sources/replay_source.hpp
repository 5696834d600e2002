// SPDX-License-Identifier: GPL-3.0-or-later
// File replay as a sample source: the samples of a campaign file (its
// strokes, then its continuous acquisition) played back at their recorded
// pace from a worker thread. Not commandable.
#pragma once

#include <QThread>
#include <atomic>
#include <mutex>

#include "sources/sample_source.hpp"

namespace hydrocast::ui {

class ReplaySource : public SampleSource {
  Q_OBJECT
 public:
  explicit ReplaySource(QString path, double speed = 1.0, QObject* parent = nullptr);
  ~ReplaySource() override;
  QString name() const override;
  void start() override;
  void stop() override;
  bool commandable() const override { return false; }
  void command(const rig::Setpoints&) override {}
  rig::Setpoints lastCommand() const override { return {}; }
  LinkHealth health() const override;

 private:
  void run();
  QString path_;
  double speed_;
  QThread* thread_ = nullptr;
  std::atomic<bool> stop_{false};
  mutable std::mutex mu_;
  LinkHealth health_;
};

}  // namespace hydrocast::ui
