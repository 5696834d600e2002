// SPDX-License-Identifier: GPL-3.0-or-later
#include "rig_device.hpp"

#include <cmath>

#include "rig/campaign_runner.hpp"
#include "rig/setpoints.hpp"

namespace hydrocast::rigdev {
namespace {

constexpr std::size_t kOutboxCap = 8u << 20;  // bytes held for a link that does not take them
constexpr double kLmin = 1.0 / 60000.0;       // m^3/s per L/min

int valve_sign(daq::ValvePosition p) {
  return p == daq::ValvePosition::extend ? 1 : p == daq::ValvePosition::retract ? -1 : 0;
}

}  // namespace

RigDevice::RigDevice(const rig::RigConfig& cfg, uint64_t seed, uint32_t epoch, uint32_t rate_hz,
                     Faults faults, std::FILE* log, Wire wire, double oil_temp_c)
    : cfg_(cfg),
      rig_(cfg, seed, oil_temp_c, 1.5e6),
      rng_(seed ^ 0x9E3779B97F4A7C15ULL),
      faults_(faults),
      log_(log),
      wire_(wire),
      epoch_(epoch),
      rate_hz_(rate_hz) {
  streaming_ = wire_ != Wire::line;  // the registers and a text device always follow the rig
  if (faults_.wrong_baud && wire_ == Wire::line) {
    tx_garble_.emplace();
    rx_garble_.emplace();
  }
  rv25_kpa_ = 1500;
  heat_sp_cdeg_ = static_cast<int32_t>(std::lround(oil_temp_c * 100.0));
  apply_inputs();
  epoch_t0_ = rig_.time();
  send_event(daq::EventKind::reset, "power on");
  send_hello();
}

uint64_t RigDevice::t_us() const {
  const double t = rig_.time() - epoch_t0_;
  return t > 0 ? static_cast<uint64_t>(std::llround(t * 1e6)) : 0;
}

double RigDevice::device_time_s() const { return static_cast<double>(t_us()) * 1e-6; }

void RigDevice::apply_inputs() {
  rig::Setpoints sp;
  sp.valve7 = valve_sign(v7_);
  sp.valve17 = valve_sign(v17_);
  sp.relief25 = rv25_kpa_ * 1000.0;
  sp.relief23 = rv23_kpa_ * 1000.0;
  sp.throttle9 = th9_ml_ * 1e-3 * kLmin;
  sp.valve8 = sc8_ml_ * 1e-3 * kLmin;
  sp.line_a_shut = sv26_;
  sp.heater_on = heater_;
  sp.heater_set = heat_sp_cdeg_ / 100.0;
  rig_.command(rig::inputs_for(cfg_, sp, rig_.inputs()));
}

void RigDevice::emit_line(const std::string& line, Mark m, uint32_t seq, uint64_t t) {
  if (wire_ == Wire::modbus) return;  // no line traffic: the registers carry the state
  if (tx_garble_) {
    tx_garble_->transform(line.data(), line.size(), out_);
    if (m == Mark::frame || m == Mark::corrupt) m = Mark::garbled;
  } else {
    out_ += line;
  }
  if (m != Mark::other) marks_.push_back({out_.size(), m, epoch_, seq, t});
}

void RigDevice::emit(const daq::Frame& f, Mark m, uint32_t seq, uint64_t t) {
  if (wire_ == Wire::text) return;  // a text device prints samples only
  scratch_.clear();
  daq::encode_to(f, scratch_);
  emit_line(scratch_, m, seq, t);
}

void RigDevice::ack(uint32_t id, daq::AckCode c, const std::string& msg) { emit(daq::AckFrame{id, c, msg}); }

void RigDevice::send_hello() {
  daq::HelloFrame h;
  h.rig_id = "HC-SIM-01";
  h.firmware = "0.1.0";
  h.rate_hz = rate_hz_;
  h.watchdog_ms = daq::kWatchdogTimeoutMs;
  h.epoch = epoch_;
  for (std::size_t i = 0; i < daq::kChannels.size(); ++i)
    h.range[i] = {daq::kChannels[i].default_lo, daq::kChannels[i].default_hi};
  emit(h);
}

void RigDevice::send_event(daq::EventKind k, const std::string& detail) {
  emit(daq::EventFrame{epoch_, t_us(), k, detail});
}

void RigDevice::send_status() {
  daq::StatusFrame s;
  s.epoch = epoch_;
  s.t_us = t_us();
  s.valve7 = v7_;
  s.valve17 = v17_;
  s.relief25_kpa = rv25_kpa_;
  s.throttle9_ml_min = th9_ml_;
  s.valve8_ml_min = sc8_ml_;
  s.heater_on = heater_;
  s.heater_setpoint_cdeg = heat_sp_cdeg_;
  s.watchdog = wd_;
  s.safe = safe_;
  s.streaming = streaming_;
  s.rate_hz = rate_hz_;
  const auto& fs = framer_.stats();
  s.rx_dropped = static_cast<uint32_t>(rx_dropped_ + fs.malformed + fs.overlong);
  emit(s);
}

void RigDevice::log_event(const char* kind) {
  if (log_) std::fprintf(log_, "event %s %.6f\n", kind, device_time_s());
}

void RigDevice::enter_safe(const std::string& cause) {
  v7_ = v17_ = daq::ValvePosition::centre;
  heater_ = false;
  rv25_kpa_ = 0;
  rv23_kpa_ = 0;  // back to the rig's system pressure (a proof pressure drops)
  sv26_ = false;
  safe_ = true;
  apply_inputs();
  send_event(daq::EventKind::safe, cause);
  send_status();
  if (log_) std::fprintf(log_, "event safe %.6f %s\n", device_time_s(), cause.c_str());
}

void RigDevice::reset(const std::string& cause) {
  log_event("reset");
  discard_pending();
  ++epoch_;
  seq_ = 0;
  samples_in_epoch_ = 0;
  epoch_t0_ = rig_.time();
  anchor_s_ = -1.0;
  streaming_ = wire_ != Wire::line;  // the registers keep the last sample until the new epoch's first
  safe_ = false;
  wd_ = daq::WatchdogState::off;
  v7_ = v17_ = daq::ValvePosition::centre;
  heater_ = false;
  apply_inputs();
  overrun_ = 0;
  rx_dropped_ = 0;
  send_event(daq::EventKind::reset, cause);
  send_hello();
}

void RigDevice::advance(double now_s, bool can_send) {
  if (anchor_s_ < 0) {
    anchor_s_ = now_s;
    anchor_k_ = samples_in_epoch_;
    next_status_s_ = now_s + 1.0;
    next_garbage_s_ = now_s + faults_.garbage_every_s;
  }
  if (wd_ == daq::WatchdogState::ok && now_s - last_cmd_s_ > daq::kWatchdogTimeoutMs * 1e-3) {
    wd_ = daq::WatchdogState::tripped;
    enter_safe("watchdog");
  }
  const double dt = 1.0 / rate_hz_;
  const auto due = anchor_k_ + static_cast<uint64_t>(std::floor((now_s - anchor_s_) * rate_hz_));
  if (due > samples_in_epoch_ + rate_hz_ / 2) {
    // more than half a second behind (the process was not scheduled): take
    // the missed interval in one step; its samples are lost
    const uint64_t behind = due - samples_in_epoch_ - 1;
    rig_.next_sample(dt * static_cast<double>(behind));
    samples_in_epoch_ += behind;
    if (streaming_) {
      if (wire_ == Wire::modbus && log_)  // never in the registers
        for (uint64_t k = 0; k < behind; ++k)
          std::fprintf(log_, "stale %u %u %.6f\n", epoch_, static_cast<uint32_t>(seq_ + k), t_us() * 1e-6);
      seq_ += static_cast<uint32_t>(behind);
      overrun_ += behind;
    }
  }
  bool replaced_here = false;  // Wire::modbus: latest_ was set in this call
  while (samples_in_epoch_ < due) {
    const Sample s = rig_.next_sample(dt);
    ++samples_in_epoch_;
    if (!streaming_) continue;
    const uint32_t seq = seq_++;
    if (wire_ == Wire::modbus) {
      // a sample replaced by the next one within this call was never in the
      // registers while a request could be answered (the rig ran late): "stale"
      if (log_ && latest_.valid && replaced_here)
        std::fprintf(log_, "stale %u %u %.6f\n", latest_.epoch, latest_.seq, latest_.t_us * 1e-6);
      latest_ = {true, epoch_, seq, t_us(), daq::from_reading(s.measured)};
      logged_seq_ = seq - 1;
      replaced_here = true;
      ++samples_taken_;
      continue;
    }
    if (!can_send || pending_size() > kOutboxCap) {
      ++overrun_;
      continue;
    }
    if (wire_ == Wire::text) {
      emit_text_sample(s, seq);
      continue;
    }
    daq::DataFrame f{epoch_, seq, t_us(), daq::from_reading(s.measured)};
    std::uniform_real_distribution<double> pct(0.0, 100.0);
    if (faults_.drop_pct > 0 && pct(rng_) < faults_.drop_pct) {
      if (log_) std::fprintf(log_, "drop %u %u %.6f\n", epoch_, seq, f.t_us * 1e-6);
      continue;
    }
    char buf[daq::kMaxLineBytes];
    const std::size_t n = daq::encode_data(f, buf);
    std::string line(buf, n);
    Mark m = Mark::frame;
    if (faults_.corrupt_pct > 0 && pct(rng_) < faults_.corrupt_pct) {
      // change one digit of the body: the checksum no longer matches
      const std::size_t star = line.find('*');
      std::uniform_int_distribution<std::size_t> pos(3, star - 1);
      std::size_t p = pos(rng_);
      while (line[p] < '0' || line[p] > '9') p = p + 1 < star ? p + 1 : 3;
      line[p] = line[p] == '9' ? '0' : static_cast<char>(line[p] + 1);
      m = Mark::corrupt;
    }
    emit_line(line, m, seq, f.t_us);
  }
  if (wire_ == Wire::modbus && log_ && latest_.valid && logged_seq_ != latest_.seq) {
    std::fprintf(log_, "sample %u %u %.6f\n", latest_.epoch, latest_.seq, latest_.t_us * 1e-6);
    logged_seq_ = latest_.seq;
  }
  if (!can_send) return;
  if (now_s >= next_status_s_) {
    next_status_s_ = now_s + 1.0;
    if (overrun_ > 0 && streaming_) {
      send_event(daq::EventKind::overrun, std::to_string(overrun_) + " samples dropped");
      overrun_ = 0;
    }
    send_status();
  }
  if (faults_.garbage_every_s > 0 && now_s >= next_garbage_s_) {
    next_garbage_s_ = now_s + faults_.garbage_every_s;
    std::uniform_int_distribution<int> len(8, 80), byte(0, 255);
    if (wire_ == Wire::text) {
      // a text device's junk is whole lines: a comment (not data: no "D," prefix) or a broken data line
      std::uniform_int_distribution<int> printable(32, 126);
      std::string g = (next_junk_comment_ ? "# " : "D,ERR ");
      next_junk_comment_ = !next_junk_comment_;
      for (int k = len(rng_); k > 0; --k) g.push_back(static_cast<char>(printable(rng_)));
      g += "\r\n";
      if (log_) std::fprintf(log_, "garbage %zu %.6f\n", g.size(), device_time_s());
      emit_line(g, Mark::other, 0, 0);
      return;
    }
    std::string g(static_cast<std::size_t>(len(rng_)), '\0');
    for (char& c : g) {
      c = static_cast<char>(byte(rng_));
      if (c == '$') c = '#';  // a '$' would start a line that swallows nothing but itself; keep bursts plain
    }
    if (log_) std::fprintf(log_, "garbage %zu %.6f\n", g.size(), device_time_s());
    emit_line(g, Mark::other, 0, 0);
  }
}

void RigDevice::emit_text_sample(const Sample& s, uint32_t seq) {
  const uint64_t t = t_us();
  std::uniform_real_distribution<double> pct(0.0, 100.0);
  if (faults_.drop_pct > 0 && pct(rng_) < faults_.drop_pct) {
    if (log_) std::fprintf(log_, "drop %u %u %.6f\n", epoch_, seq, t * 1e-6);
    return;
  }
  char buf[160];
  const int n = std::snprintf(buf, sizeof buf, "D,%u,%.3f,%.4f,%.4f,%.3f,%.2f,%.3f\r\n", seq, t * 1e-3,
                              s.measured.pn * 1e-6, s.measured.pr * 1e-6, s.measured.qs * 60000.0,
                              s.measured.temp, s.measured.x * 1e3);
  emit_line(std::string(buf, static_cast<std::size_t>(n)), Mark::frame, seq, t);
}

void RigDevice::receive(const char* data, std::size_t size, double now_s) {
  if (wire_ == Wire::text) return;  // a text device reads nothing
  if (rx_garble_) {
    std::string g;
    rx_garble_->transform(data, size, g);
    framer_.feed(g);
  } else {
    framer_.feed(data, size);
  }
  while (auto line = framer_.next_line()) {
    const std::string l(*line);
    const daq::DecodeResult r = daq::decode_line(l);
    if (r.ok() && daq::is_command(r.value())) {
      last_cmd_s_ = now_s;
      if (wd_ == daq::WatchdogState::off) wd_ = daq::WatchdogState::ok;
      handle(r.value(), now_s);
      continue;
    }
    ++rx_dropped_;
    if (!r.ok() && l.rfind("$C,", 0) == 0) {
      const auto& e = r.error();
      if (e.code == daq::DecodeError::unknown_type) {
        last_cmd_s_ = now_s;
        ack(e.command_id, daq::AckCode::unknown, "unknown command");
      } else if (e.code == daq::DecodeError::bad_field || e.code == daq::DecodeError::bad_field_count) {
        last_cmd_s_ = now_s;
        ack(e.command_id, daq::AckCode::bad_frame, daq::describe(e));
      }
    }
  }
}

void RigDevice::apply(const daq::Frame& command, double now_s) {
  if (!daq::is_command(command)) return;
  last_cmd_s_ = now_s;
  if (wd_ == daq::WatchdogState::off) wd_ = daq::WatchdogState::ok;
  handle(command, now_s);
}

void RigDevice::handle(const daq::Frame& f, double now_s) {
  using namespace daq;
  const auto refused = [&](uint32_t id) {
    if (!safe_) return false;
    ack(id, AckCode::refused, "safe state");
    return true;
  };
  std::visit(
      [&](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, StartStreaming>) {
          ack(c.id, AckCode::ok);
          send_hello();
          if (!streaming_) {
            streaming_ = true;
            send_status();
          }
        } else if constexpr (std::is_same_v<T, StopStreaming>) {
          ack(c.id, AckCode::ok);
          if (streaming_) {
            streaming_ = false;
            send_status();
          }
        } else if constexpr (std::is_same_v<T, SetRate>) {
          static constexpr uint32_t kRates[] = {100, 500, 1000, 2000, 5000, 10000, 20000};
          bool ok = false;
          for (uint32_t r : kRates) ok = ok || r == c.rate_hz;
          if (!ok) {
            ack(c.id, AckCode::range, "rate " + std::to_string(c.rate_hz) + " Hz not supported");
            return;
          }
          ack(c.id, AckCode::ok);
          if (c.rate_hz != rate_hz_) {
            rate_hz_ = c.rate_hz;
            anchor_s_ = now_s;
            anchor_k_ = samples_in_epoch_;
            send_status();
          }
        } else if constexpr (std::is_same_v<T, Identify>) {
          ack(c.id, AckCode::ok);
          send_hello();
        } else if constexpr (std::is_same_v<T, Heartbeat>) {
          ack(c.id, AckCode::ok);
        } else if constexpr (std::is_same_v<T, SetDirectionalValve>) {
          if (refused(c.id)) return;
          (c.valve == 7 ? v7_ : v17_) = c.position;
          apply_inputs();
          ack(c.id, AckCode::ok);
          send_status();
        } else if constexpr (std::is_same_v<T, SetRelief25>) {
          if (refused(c.id)) return;
          const int32_t lim = static_cast<int32_t>(std::lround(cfg_.max_pressure_alarm / 1000.0));
          rv25_kpa_ = std::clamp(c.kpa, 0, lim);
          apply_inputs();
          ack(c.id, AckCode::ok);
          if (rv25_kpa_ != c.kpa) send_event(EventKind::limit, "RV25 clipped");
          send_status();
        } else if constexpr (std::is_same_v<T, SetRelief23>) {
          if (refused(c.id)) return;
          const int32_t lim = static_cast<int32_t>(std::lround(cfg_.relief23.max_set / 1000.0));
          rv23_kpa_ = std::clamp(c.kpa, 0, lim);
          apply_inputs();
          ack(c.id, AckCode::ok);
          if (rv23_kpa_ != c.kpa) send_event(EventKind::limit, "RV23 clipped");
          send_status();
        } else if constexpr (std::is_same_v<T, SetShutoff26>) {
          if (refused(c.id)) return;
          sv26_ = c.shut;
          apply_inputs();
          ack(c.id, AckCode::ok);
          send_status();
        } else if constexpr (std::is_same_v<T, SetThrottle9>) {
          if (refused(c.id)) return;
          th9_ml_ = std::max(c.ml_min, 0);
          apply_inputs();
          ack(c.id, AckCode::ok);
          send_status();
        } else if constexpr (std::is_same_v<T, SetValve8>) {
          if (refused(c.id)) return;
          sc8_ml_ = std::max(c.ml_min, 0);
          apply_inputs();
          ack(c.id, AckCode::ok);
          send_status();
        } else if constexpr (std::is_same_v<T, SetHeater>) {
          if (refused(c.id)) return;
          heater_ = c.on;
          apply_inputs();
          ack(c.id, AckCode::ok);
          send_status();
        } else if constexpr (std::is_same_v<T, SetHeaterSetpoint>) {
          if (refused(c.id)) return;
          heat_sp_cdeg_ = c.cdeg;
          apply_inputs();
          ack(c.id, AckCode::ok);
          send_status();
        } else if constexpr (std::is_same_v<T, EmergencyStop>) {
          ack(c.id, AckCode::ok);
          if (!safe_) enter_safe("estop");
        } else if constexpr (std::is_same_v<T, ClearSafeState>) {
          ack(c.id, AckCode::ok);
          if (safe_) {
            safe_ = false;
            wd_ = WatchdogState::ok;
            send_event(EventKind::cleared, {});
            send_status();
          }
        }
      },
      f);
}

void RigDevice::consumed(std::size_t n) {
  sent_ += n;
  while (!marks_.empty() && marks_.front().end <= sent_) {
    const Pending& p = marks_.front();
    if (log_) {
      const char* kind = p.mark == Mark::frame ? "frame" : p.mark == Mark::corrupt ? "corrupt" : "garbled";
      std::fprintf(log_, "%s %u %u %.6f\n", kind, p.epoch, p.seq, p.t_us * 1e-6);
    }
    if (p.mark == Mark::frame) ++frames_logged_;
    marks_.pop_front();
  }
  if (sent_ == out_.size()) {
    out_.clear();
    sent_ = 0;
  } else if (sent_ > (1u << 20)) {
    out_.erase(0, sent_);
    for (auto& m : marks_) m.end -= sent_;
    sent_ = 0;
  }
}

void RigDevice::discard_pending() {
  out_.clear();
  sent_ = 0;
  marks_.clear();
}

}  // namespace hydrocast::rigdev
