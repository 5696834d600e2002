// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: the rig-file and protocol-file parsers. Any input either
// parses to a valid configuration (which must survive a round trip) or is
// refused with RigFileError / ProtocolError; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rig/protocol.hpp"
#include "rig/rig_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto rig = hydrocast::rig::parse_rig_json(text);
    const std::string again = hydrocast::rig::rig_to_json(rig);
    if (hydrocast::rig::rig_to_json(hydrocast::rig::parse_rig_json(again)) != again) std::abort();
  } catch (const hydrocast::rig::RigFileError&) {
  }
  try {
    const auto p = hydrocast::rig::parse_protocol_json(text);
    (void)p.matrix();
    (void)hydrocast::rig::protocol_to_json(p);
  } catch (const hydrocast::rig::ProtocolError&) {
  }
  return 0;
}
