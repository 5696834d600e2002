// SPDX-License-Identifier: GPL-3.0-or-later
// The built-in simulated rig as a sample source: the rig's digital twin runs
// in its own thread, sampled at the protocol's rate, paced against the wall
// clock (optionally faster than real time), and delivers batches at tick
// rate. It takes the operator's commands. A cable pull can be emulated: the
// rig keeps running, but no frames arrive until the cable is plugged back.
#pragma once

#include <QThread>
#include <memory>
#include <mutex>

#include "rig/rig_config.hpp"
#include "sources/sample_source.hpp"

namespace hydrocast::ui {

class SimRigWorker;

class SimRigSource : public SampleSource {
  Q_OBJECT
 public:
  struct Options {
    rig::RigConfig rig = rig::default_rig();
    uint64_t seed = 1;
    double temp_c = 24.0;        ///< oil temperature at start [degC]
    double load_pa = 1.5e6;      ///< relief valve 25 at start [Pa]
    double sample_rate = 100.0;  ///< Hz
    double speed = 1.0;          ///< device seconds per wall second
    int tick_ms = 20;            ///< batch period (50 Hz)
  };
  /// What the rig is doing now (read from any thread).
  struct Snapshot {
    rig::RigInputs inputs;
    rig::State state{};
    double time = 0.0;
  };

  explicit SimRigSource(Options options, QObject* parent = nullptr);
  ~SimRigSource() override;

  QString name() const override;
  void start() override;
  void stop() override;
  bool commandable() const override { return true; }
  void command(const rig::Setpoints& s) override;
  rig::Setpoints lastCommand() const override;
  LinkHealth health() const override;

  void setSpeed(double speed);
  /// Emulates pulling (false) or plugging back (true) the DAQ cable.
  void setCablePlugged(bool plugged);
  Snapshot snapshot() const;
  const Options& options() const { return opt_; }

  // called by the worker thread
  void publish(SampleBatch batch, const LinkHealth& h, const Snapshot& s);
  void publishLink(bool up, const QString& reason);

 private:
  Options opt_;
  QThread thread_;
  SimRigWorker* worker_ = nullptr;
  mutable std::mutex mu_;
  Snapshot snap_;
  LinkHealth health_;
  rig::Setpoints last_;
  bool running_ = false;
};

}  // namespace hydrocast::ui
