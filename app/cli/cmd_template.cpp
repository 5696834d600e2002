// SPDX-License-Identifier: GPL-3.0-or-later
// hydrocast-cli template: writes the built-in rig or protocol as a file to edit.
#include <fstream>
#include <iostream>

#include "accept/plan.hpp"
#include "cli.hpp"
#include "rig/protocol.hpp"
#include "rig/rig_config.hpp"

namespace hydrocast::cli {
namespace {

int cmd_template(const std::vector<std::string>& args) {
  Options o("template",
            "Writes the built-in paper rig (or its worn-seal variant), the paper's protocol or the default "
            "acceptance plan as JSON.");
  o.value("kind", "rig|worn-seal|protocol|acceptance", "what to write", "rig")
      .value("out", "FILE", "file to write", std::nullopt, true);
  if (!o.parse(args)) return 0;
  const std::string kind = o.str("kind");
  std::string text;
  if (kind == "rig") {
    text = rig::rig_to_json(rig::default_rig());
  } else if (kind == "worn-seal") {
    rig::RigConfig r = rig::default_rig();
    r.id = "paper-rig-worn-seal";
    r.name = "The paper's rig with a worn piston seal (10x internal leakage)";
    r.cylinder.k1_ref *= 10.0;
    text = rig::rig_to_json(r);
  } else if (kind == "protocol") {
    text = rig::protocol_to_json(rig::paper_protocol());
  } else if (kind == "acceptance") {
    text = accept::plan_to_json(accept::default_plan());
  } else {
    throw UsageError("--kind must be rig, worn-seal, protocol or acceptance, got '" + kind + "'");
  }
  std::ofstream out(o.str("out"), std::ios::binary);
  if (!out) throw std::runtime_error("cannot write '" + o.str("out") + "'");
  out << text;
  return 0;
}

const Register register_template(
    "template", "write the built-in rig, protocol or acceptance plan as an editable JSON file", cmd_template);

}  // namespace
}  // namespace hydrocast::cli
