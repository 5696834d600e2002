// SPDX-License-Identifier: GPL-3.0-or-later
// A Source driven by the test: push samples, states and events by hand;
// the commands sent to it are recorded.
#pragma once

#include <vector>

#include "io/source.hpp"

namespace hydrocast::io {

class MockTransport : public Source {
  Q_OBJECT
 public:
  using Source::Source;
  void start() override { set_state(LinkState::streaming, "mock"); }
  void stop() override { set_state(LinkState::closed, {}); }
  void send(const daq::Frame& command) override { sent.push_back(command); }
  LinkState state() const override { return state_; }

  void push(std::vector<Sample> samples) { emit samplesReady(SampleBatch{std::move(samples)}); }
  void set_state(LinkState s, const QString& detail) {
    state_ = s;
    emit stateChanged(s, detail);
  }
  void push_event(const Event& e) { emit eventOccurred(e); }

  std::vector<daq::Frame> sent;

 private:
  LinkState state_ = LinkState::closed;
};

}  // namespace hydrocast::io
