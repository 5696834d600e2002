// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "../../support/source_dir.hpp"

namespace hctest {
/// 1 L/min in m^3/s, the rig files' flow unit.
inline constexpr double kLmin = 1e-3 / 60.0;
inline std::string read_file(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
/// docs/rig.md's entrained-air law, written out here independently of core/physics.
inline double eb_by_hand(double p, double el, double eps, double kappa = 1.4) {
  const double pa = 101325.0, pabs = p + pa;
  const double air = ((1 - eps) / eps * std::pow(pabs / pa, 1.0 / kappa) + 1.0) * kappa * pabs;
  return 1.0 / (1.0 / el + 1.0 / air);
}
}  // namespace hctest
