// SPDX-License-Identifier: GPL-3.0-or-later
// The test certificate of one cylinder (docs/acceptance.md): who tested which
// cylinder on which rig, with which oil at which temperature, and for every
// step of the plan its curve, value, limit and verdict, then the overall
// verdict. Laid out as a Report, so it is written as HTML or PDF by the same
// writers as the HydroCast report; its text is in the language installed
// (install_language) when it is built.
#pragma once

#include <QString>

#include "accept/judge.hpp"
#include "report/report.hpp"

namespace hydrocast::report {

/// Lays out the certificate. Every number's cell key is a JSON pointer into
/// `hydrocast-cli acceptance --json` (source "acceptance").
Report build_certificate(const accept::Run& run, const accept::Verdict& verdict, const rig::RigConfig& rig);

/// The step's title in the installed language ("Proof pressure").
QString step_title(accept::StepId id);

/// A value with its unit in the installed language's notation ("0,200 MPa"; "–" when there is none).
QString value_text(double v, const std::string& unit);
/// A step's limit as people read it: "≤ 0.300 MPa", "≥ 90.0 %", "250.00 ± 1.00 mm".
QString limit_text(const accept::StepResult& s);

/// A step's failure reason (written in English by core/accept) in the installed language where it is one
/// of the common ones, as written otherwise.
QString reason_text(const std::string& reason);

/// Installs HydroCast's translation for a language code (en, de, zh_CN) into
/// the application; false when there is none. Needs a Q(Core|Gui)Application.
bool install_language(const QString& code);

}  // namespace hydrocast::report
