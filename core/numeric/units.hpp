// SPDX-License-Identifier: GPL-3.0-or-later
// SI factors of the engineering units HydroCast reads and writes: a value in
// the unit times its factor is the value in SI (1.5 * kMPa is 1.5 MPa in Pa).
#pragma once

namespace hydrocast {

inline constexpr double kMPa = 1e6;            ///< Pa per MPa
inline constexpr double kLmin = 1e-3 / 60.0;   ///< m^3/s per L/min
inline constexpr double kMlMin = 1e-6 / 60.0;  ///< m^3/s per mL/min
inline constexpr double kMm = 1e-3;            ///< m per mm
inline constexpr double kPct = 0.01;           ///< fraction per percent

}  // namespace hydrocast
