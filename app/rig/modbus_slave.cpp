// SPDX-License-Identifier: GPL-3.0-or-later
#include "modbus_slave.hpp"

#include <algorithm>
#include <cmath>

namespace hydrocast::rigdev {
namespace {

using daq::modbus::Exception;

uint16_t valve_code(daq::ValvePosition p) {
  return p == daq::ValvePosition::extend ? 1 : p == daq::ValvePosition::retract ? 2 : 0;
}

void put32(uint16_t* r, uint32_t v) {  // high word first
  r[0] = static_cast<uint16_t>(v >> 16);
  r[1] = static_cast<uint16_t>(v & 0xFFFF);
}

uint16_t to_int16(int32_t counts) {
  if (counts == daq::kMissing || counts < -32767 || counts > 32767) return 0x8000;
  return static_cast<uint16_t>(static_cast<int16_t>(counts));
}

std::string eng(int32_t counts, int decimals) {
  if (counts == daq::kMissing) return "nan";
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", decimals, counts / std::pow(10.0, decimals));
  return b;
}

}  // namespace

ModbusSlave::ModbusSlave(RigDevice& dev, uint8_t unit, uint32_t baud, const Faults& faults, std::FILE* log,
                         uint64_t seed)
    : dev_(dev),
      unit_(unit),
      baud_(baud),
      char_s_(daq::modbus::char_time_s(baud, 10)),  // 8N1
      t35_s_(daq::modbus::t35_s(baud, 10)),
      faults_(faults),
      log_(log),
      rng_(seed ^ 0xC2B2AE3D27D4EB4FULL) {
  if (faults_.wrong_baud) {
    tx_garble_.emplace();
    rx_garble_.emplace();
  }
}

void ModbusSlave::receive(const char* data, std::size_t size, double now_s) {
  if (size == 0) return;
  // a silence of 3.5 characters ended the previous frame: serve it first
  if (!rx_.empty() && now_s - rx_last_s_ >= t35_s_) serve_frame(now_s);
  if (rx_.empty()) rx_first_s_ = now_s;
  if (rx_garble_) {
    std::string g;
    rx_garble_->transform(data, size, g);
    rx_ += g;
  } else {
    rx_.append(data, size);
  }
  rx_last_s_ = now_s;
  if (rx_.size() > 2 * daq::modbus::kMaxAdu) rx_.erase(0, rx_.size() - daq::modbus::kMaxAdu);  // noise
}

double ModbusSlave::next_deadline(double now_s) const {
  double d = -1.0;
  const auto take = [&](double t) {
    const double w = std::max(0.0, t - now_s);
    d = d < 0 ? w : std::min(d, w);
  };
  if (!rx_.empty()) take(std::max(rx_last_s_, rx_first_s_ + rx_.size() * char_s_) + t35_s_);
  if (!waiting_.empty()) take(waiting_.front().due_s);
  return d;
}

void ModbusSlave::poll(double now_s) {
  if (!rx_.empty() && now_s >= std::max(rx_last_s_, rx_first_s_ + rx_.size() * char_s_) + t35_s_)
    serve_frame(now_s);
  while (!waiting_.empty() && waiting_.front().due_s <= now_s) {
    Answer& a = waiting_.front();
    if (tx_garble_) {
      tx_garble_->transform(a.bytes.data(), a.bytes.size(), out_);
    } else {
      out_ += a.bytes;
    }
    marks_.push_back({out_.size(), std::move(a.log)});
    waiting_.pop_front();
  }
}

void ModbusSlave::serve_frame(double now_s) {
  const std::string frame = std::move(rx_);
  rx_.clear();
  // the request's last byte left the host no sooner than its wire time allows
  const double taken = std::max(rx_last_s_, rx_first_s_ + frame.size() * char_s_) + t35_s_;
  now_s_ = now_s;
  poll_log_.clear();
  daq::modbus::Served what;
  std::string answer = daq::modbus::serve(unit_, frame, *this, &what);
  char line[160];
  const double t = dev_.device_time_s();
  if (what.kind == daq::modbus::Served::Kind::exception && log_) {
    std::fprintf(log_, "exception %u %u %u %.6f\n", what.function, static_cast<unsigned>(what.exception),
                 what.address, t);
  } else if (what.kind == daq::modbus::Served::Kind::bad_crc && log_) {
    std::fprintf(log_, "badcrc %zu %.6f\n", frame.size(), t);
  }
  if (answer.empty()) return;
  std::string log = poll_log_;
  if (!poll_log_.empty()) {
    const LatestSample& s = dev_.latest();
    std::uniform_real_distribution<double> pct(0.0, 100.0);
    if (faults_.drop_pct > 0 && pct(rng_) < faults_.drop_pct) {
      if (log_) std::fprintf(log_, "drop %u %u %.6f\n", s.epoch, s.seq, s.t_us * 1e-6);
      return;
    }
    if (faults_.corrupt_pct > 0 && pct(rng_) < faults_.corrupt_pct) {
      std::uniform_int_distribution<std::size_t> pos(3, answer.size() - 3);
      answer[pos(rng_)] ^= 0x10;  // one bit of the data: the CRC no longer matches
      std::snprintf(line, sizeof line, "corrupt %u %u %.6f", s.epoch, s.seq, s.t_us * 1e-6);
      log = line;
    }
  }
  const double start = std::max(taken, line_free_s_);
  line_free_s_ = start + answer.size() * char_s_;
  waiting_.push_back({line_free_s_, std::move(answer), std::move(log)});
  ++answered_;
}

std::string ModbusSlave::serve_tcp(uint8_t unit, std::string_view pdu, double now_s) {
  // the PDU as an RTU frame of this slave, served by the one register bank, and back
  std::string frame(1, static_cast<char>(unit == 0 || unit == 0xFF ? unit_ : unit));
  frame.append(pdu);
  daq::modbus::append_crc(frame);
  now_s_ = now_s;
  poll_log_.clear();
  daq::modbus::Served what;
  const std::string answer = daq::modbus::serve(unit_, frame, *this, &what);
  if (what.kind == daq::modbus::Served::Kind::exception && log_)
    std::fprintf(log_, "exception %u %u %u %.6f\n", what.function, static_cast<unsigned>(what.exception),
                 what.address, dev_.device_time_s());
  if (answer.size() < 3) return {};
  if (log_ && !poll_log_.empty()) std::fprintf(log_, "%s\n", poll_log_.c_str());
  ++answered_;
  return answer.substr(1, answer.size() - 3);  // without the address and the CRC
}

void ModbusSlave::consumed(std::size_t n) {
  sent_ += n;
  while (!marks_.empty() && marks_.front().end <= sent_) {
    if (log_ && !marks_.front().log.empty()) std::fprintf(log_, "%s\n", marks_.front().log.c_str());
    marks_.pop_front();
  }
  if (sent_ == out_.size()) {
    out_.clear();
    sent_ = 0;
    marks_.clear();
  }
}

void ModbusSlave::discard_pending() {
  out_.clear();
  sent_ = 0;
  marks_.clear();
  waiting_.clear();
  rx_.clear();
  line_free_s_ = 0.0;
}

std::optional<Exception> ModbusSlave::read_input(uint16_t address, uint16_t count, uint16_t* out) {
  if (address + count > reg::kInputCount) return Exception::illegal_data_address;
  const LatestSample& s = dev_.latest();
  uint16_t r[reg::kInputCount] = {};
  put32(r + reg::kEpoch, s.epoch);
  put32(r + reg::kCounter, s.seq);
  put32(r + reg::kTimeMs, static_cast<uint32_t>(s.t_us / 1000));
  put32(r + reg::kPn, static_cast<uint32_t>(s.counts[0]));
  put32(r + reg::kPr, static_cast<uint32_t>(s.counts[1]));
  r[reg::kQs] = to_int16(s.counts[2]);
  r[reg::kTemp] = to_int16(s.counts[3]);
  put32(r + reg::kX, static_cast<uint32_t>(s.counts[4]));
  uint16_t st = 0;
  if (dev_.safe()) st |= reg::kSafe;
  if (dev_.watchdog() == daq::WatchdogState::ok) st |= reg::kWatchdogArmed;
  if (dev_.watchdog() == daq::WatchdogState::tripped) st |= reg::kWatchdogTripped;
  if (dev_.heater_on()) st |= reg::kHeaterOn;
  r[reg::kStatus] = st;
  r[reg::kRate] = static_cast<uint16_t>(std::min<uint32_t>(dev_.rate_hz(), 0xFFFF));
  r[reg::kIdentity] = reg::kIdentityValue;
  r[reg::kMapVersion] = reg::kMapVersionValue;
  std::copy(r + address, r + address + count, out);
  // a read that takes the whole sample counter is a poll of the sample
  if (s.valid && address <= reg::kCounter && address + count >= reg::kCounter + 2) {
    char line[200];
    std::snprintf(line, sizeof line, "poll %u %u %.6f %s %s %s %s %s", s.epoch, s.seq, s.t_us * 1e-6,
                  eng(s.counts[0], 4).c_str(), eng(s.counts[1], 4).c_str(),
                  eng(r[reg::kQs] == 0x8000 ? daq::kMissing : s.counts[2], 3).c_str(),
                  eng(r[reg::kTemp] == 0x8000 ? daq::kMissing : s.counts[3], 2).c_str(),
                  eng(s.counts[4], 3).c_str());
    poll_log_ = line;
  }
  return std::nullopt;
}

std::optional<Exception> ModbusSlave::read_holding(uint16_t address, uint16_t count, uint16_t* out) {
  if (address + count > reg::kHoldingCount) return Exception::illegal_data_address;
  uint16_t r[reg::kHoldingCount] = {};
  r[reg::kHeartbeat] = heartbeat_;
  r[reg::kValve7] = valve_code(dev_.valve7());
  r[reg::kValve17] = valve_code(dev_.valve17());
  r[reg::kRelief25] = static_cast<uint16_t>(std::clamp(dev_.relief25_kpa(), 0, 0xFFFF));
  r[reg::kThrottle9] = static_cast<uint16_t>(std::clamp(dev_.throttle9_ml_min(), 0, 0xFFFF));
  r[reg::kValve8] = static_cast<uint16_t>(std::clamp(dev_.valve8_ml_min(), 0, 0xFFFF));
  r[reg::kHeater] = dev_.heater_on() ? 1 : 0;
  r[reg::kHeaterSetpoint] = static_cast<uint16_t>(static_cast<int16_t>(dev_.heater_setpoint_cdeg()));
  r[reg::kCommand] = 0;
  r[reg::kSampleRate] = static_cast<uint16_t>(std::min<uint32_t>(dev_.rate_hz(), 0xFFFF));
  r[reg::kRelief23] = static_cast<uint16_t>(std::clamp(dev_.relief23_kpa(), 0, 0xFFFF));
  r[reg::kShutoff26] = dev_.shutoff26_closed() ? 1 : 0;
  std::copy(r + address, r + address + count, out);
  return std::nullopt;
}

std::optional<Exception> ModbusSlave::write_holding(uint16_t address, const uint16_t* v, uint16_t count) {
  if (address + count > reg::kHoldingCount) return Exception::illegal_data_address;
  static constexpr uint16_t kRates[] = {100, 500, 1000, 2000, 5000, 10000, 20000};
  // check the whole write before any of it acts
  for (uint16_t i = 0; i < count; ++i) {
    const uint16_t a = static_cast<uint16_t>(address + i);
    const uint16_t x = v[i];
    const bool actuator =
        (a >= reg::kValve7 && a <= reg::kHeaterSetpoint) || a == reg::kRelief23 || a == reg::kShutoff26;
    if (actuator && dev_.safe()) return Exception::server_device_failure;  // refused: safe state
    if ((a == reg::kValve7 || a == reg::kValve17) && x > 2) return Exception::illegal_data_value;
    if ((a == reg::kHeater || a == reg::kShutoff26) && x > 1) return Exception::illegal_data_value;
    if (a == reg::kCommand && x != 1 && x != 2) return Exception::illegal_data_value;
    if (a == reg::kSampleRate && std::find(std::begin(kRates), std::end(kRates), x) == std::end(kRates))
      return Exception::illegal_data_value;
  }
  const auto pos = [](uint16_t x) {
    return x == 1   ? daq::ValvePosition::extend
           : x == 2 ? daq::ValvePosition::retract
                    : daq::ValvePosition::centre;
  };
  for (uint16_t i = 0; i < count; ++i) {
    const uint16_t a = static_cast<uint16_t>(address + i);
    const uint16_t x = v[i];
    if (log_) std::fprintf(log_, "write %u %u %.6f\n", a, x, dev_.device_time_s());
    switch (a) {
      case reg::kHeartbeat:
        heartbeat_ = x;
        dev_.apply(daq::Heartbeat{}, now_s_);
        break;
      case reg::kValve7:
      case reg::kValve17:
        dev_.apply(daq::SetDirectionalValve{0, static_cast<uint8_t>(a == reg::kValve7 ? 7 : 17), pos(x)},
                   now_s_);
        break;
      case reg::kRelief25:
        dev_.apply(daq::SetRelief25{0, x}, now_s_);
        break;
      case reg::kThrottle9:
        dev_.apply(daq::SetThrottle9{0, x}, now_s_);
        break;
      case reg::kValve8:
        dev_.apply(daq::SetValve8{0, x}, now_s_);
        break;
      case reg::kHeater:
        dev_.apply(daq::SetHeater{0, x == 1}, now_s_);
        break;
      case reg::kHeaterSetpoint:
        dev_.apply(daq::SetHeaterSetpoint{0, static_cast<int16_t>(x)}, now_s_);
        break;
      case reg::kCommand:
        if (x == 1) {
          dev_.apply(daq::ClearSafeState{}, now_s_);
        } else {
          dev_.apply(daq::EmergencyStop{}, now_s_);
        }
        break;
      case reg::kSampleRate:
        dev_.apply(daq::SetRate{0, x}, now_s_);
        break;
      case reg::kRelief23:
        dev_.apply(daq::SetRelief23{0, x}, now_s_);
        break;
      case reg::kShutoff26:
        dev_.apply(daq::SetShutoff26{0, x == 1}, now_s_);
        break;
      default:
        break;
    }
  }
  return std::nullopt;
}

}  // namespace hydrocast::rigdev
