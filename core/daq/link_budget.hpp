// SPDX-License-Identifier: GPL-3.0-or-later
// Serial link budget of the DAQ protocol: bytes per data frame and the lowest
// standard baud rate that carries a sample rate (docs/daq-protocol.md,
// "Link budget").
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace hydrocast::daq {

/// Standard rates of Linux termios and common USB-UART bridges.
inline constexpr std::array<uint32_t, 13> kStandardBauds = {
    9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600, 1000000, 1500000, 2000000, 3000000, 4000000};
inline constexpr unsigned kBitsPerByte8N1 = 10;  ///< start + 8 data + stop
/// The link is sized to be at most 80 % busy: baud >= 1.25 x the frame bit rate.
inline constexpr double kBaudMargin = 1.25;

/// Longest data frame the grammar allows, with CR LF (all counters and
/// values at their widest).
std::size_t max_data_frame_bytes();
/// A representative data frame as HydroCast encodes it (LF line end): epoch 3,
/// seq 1234567, t = 1234.567 s, pn 6.6 MPa, pr 0.18 MPa, Qs 4.1 L/min,
/// T 40 degC, x 123.456 mm.
std::size_t typical_data_frame_bytes();

/// The lowest of kStandardBauds with baud >= kBaudMargin * rate * bytes * 10,
/// or 0 when none suffices.
uint32_t lowest_standard_baud(double rate_hz, std::size_t bytes_per_frame) noexcept;

}  // namespace hydrocast::daq
