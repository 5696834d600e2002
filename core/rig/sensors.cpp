// SPDX-License-Identifier: GPL-3.0-or-later
#include "rig/sensors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hydrocast::rig {

double si_to_unit(Channel c, double si) {
  switch (c) {
    case Channel::pn:
    case Channel::pr:
      return si * 1e-6;  // Pa -> MPa
    case Channel::qs:
      return si * 6e4;  // m^3/s -> L/min
    case Channel::temp:
      return si;  // degC
    case Channel::x:
      return si * 1e3;  // m -> mm
  }
  return si;
}

double unit_to_si(Channel c, double v) {
  switch (c) {
    case Channel::pn:
    case Channel::pr:
      return v * 1e6;
    case Channel::qs:
      return v / 6e4;
    case Channel::temp:
      return v;
    case Channel::x:
      return v * 1e-3;
  }
  return v;
}

SensorBank::SensorBank(const RigConfig& rig, uint64_t noise_seed) : noise_(noise_seed ^ 0x5EB5ull) {
  for (int i = 0; i < kChannelCount; ++i) {
    auto& c = ch_[i];
    c.cfg = rig.sensors[i];
    const double fs = c.cfg.range_hi - c.cfg.range_lo;
    // the physical sensor's own errors: fixed for its serial number
    Random own(hash_text(rig.id) ^ hash_text(c.cfg.serial) ^ static_cast<uint64_t>(i));
    c.offset = own.uniform(-1.0, 1.0) * c.cfg.accuracy_fs * fs * 0.5;
    c.gain = 1.0 + own.uniform(-1.0, 1.0) * c.cfg.accuracy_reading * 0.5;
    const double a = own.uniform(-1.0, 1.0), b = own.uniform(-1.0, 1.0);
    const double norm = std::abs(a) + std::abs(b) > 0 ? std::abs(a) + std::abs(b) : 1.0;
    c.lin1 = c.cfg.linearity_fs * fs * a / norm;
    c.lin2 = c.cfg.linearity_fs * fs * b / norm;
    c.step = c.cfg.resolution > 0.0 ? c.cfg.resolution
             : c.cfg.bits > 0       ? fs / std::ldexp(1.0, c.cfg.bits)
                                    : 0.0;
  }
}

double SensorBank::linearity_error(double x) const {
  const auto& c = ch_[static_cast<int>(Channel::x)];
  const double fs = c.cfg.range_hi - c.cfg.range_lo;
  const double u = (si_to_unit(Channel::x, x) - c.cfg.range_lo) / fs;
  return unit_to_si(Channel::x,
                    c.lin1 * std::sin(std::numbers::pi * u) + c.lin2 * std::sin(2 * std::numbers::pi * u));
}

void SensorBank::settle(const TrueSignals& t) {
  const double v[kChannelCount] = {t.pn, t.pr, t.qa, t.temp, t.x};
  for (int i = 0; i < kChannelCount; ++i) {
    const double u = si_to_unit(static_cast<Channel>(i), v[i]);
    ch_[i].lag = u;
    ch_[i].prev_in = u;
    ch_[i].primed = true;
  }
}

double SensorBank::measure(Channel_& c, double dt, double u) {
  // first-order lag, exact for an input that is linear over the sample interval
  const double tau = c.cfg.time_constant;
  if (!c.primed) {
    c.lag = c.prev_in = u;
    c.primed = true;
  } else if (tau > 0.0 && dt > 0.0) {
    const double a = std::exp(-dt / tau);
    c.lag = a * c.lag + (1.0 - a) * c.prev_in + (u - c.prev_in) * (1.0 - tau / dt * (1.0 - a));
  } else {
    c.lag = u;
  }
  c.prev_in = u;
  const double fs = c.cfg.range_hi - c.cfg.range_lo;
  double v = c.lag * c.gain + c.offset;
  if (c.lin1 != 0.0 || c.lin2 != 0.0) {
    const double s = (c.lag - c.cfg.range_lo) / fs;
    v += c.lin1 * std::sin(std::numbers::pi * s) + c.lin2 * std::sin(2 * std::numbers::pi * s);
  }
  double sigma = c.cfg.noise_fs * fs + c.cfg.noise_reading * std::abs(c.lag);
  if (c.cfg.low_flow_limit > 0.0 && std::abs(c.lag) < c.cfg.low_flow_limit) sigma *= 2.0;
  const double n = noise_.normal();
  v += sigma * n;
  if (c.cfg.spike_prob > 0.0 && noise_.uniform() < c.cfg.spike_prob)
    v += (noise_.uniform() < 0.5 ? -1 : 1) * 0.1 * fs;
  if (c.step > 0.0) v = std::round(v / c.step) * c.step;
  v = std::clamp(v, c.cfg.range_lo, c.cfg.range_hi);
  if (c.cfg.dropout_prob > 0.0 && noise_.uniform() < c.cfg.dropout_prob) return kNaN;
  return v;
}

Reading SensorBank::sample(double dt, const TrueSignals& t) {
  Reading r;
  const double v[kChannelCount] = {t.pn, t.pr, t.qa, t.temp, t.x};
  for (int i = 0; i < kChannelCount; ++i) {
    const auto c = static_cast<Channel>(i);
    const double m = measure(ch_[i], dt, si_to_unit(c, v[i]));
    r[c] = std::isnan(m) ? kNaN : unit_to_si(c, m);
  }
  return r;
}

}  // namespace hydrocast::rig
