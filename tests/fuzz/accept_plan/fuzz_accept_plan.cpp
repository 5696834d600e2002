// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: the acceptance-plan parser with its check against the paper rig,
// and the import-profile parser. Any input either parses (and survives a round
// trip) or is refused with PlanError / CsvError; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "accept/plan.hpp"
#include "data/csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  using namespace hydrocast;
  try {
    const accept::Plan p = accept::parse_plan_json(text);
    const std::string again = accept::plan_to_json(p);
    if (accept::plan_to_json(accept::parse_plan_json(again)) != again) std::abort();
    static const rig::RigConfig rig = rig::default_rig();
    try {
      accept::validate_plan(p, rig);
    } catch (const accept::PlanError&) {
    }
  } catch (const accept::PlanError&) {
  }
  try {
    const ImportOptions o = parse_import_profile(text);
    const std::string again = import_profile_to_json(o);
    if (import_profile_to_json(parse_import_profile(again)) != again) std::abort();
  } catch (const CsvError&) {
  }
  return 0;
}
