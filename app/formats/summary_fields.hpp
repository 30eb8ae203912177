// A test's summary as JSON fields, in SI-free output units (kPa, MPa, degrees): what
// summary.json holds, and what a sweep row's row.json takes over, so that a field added to
// the summary reaches both.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "engine/triaxial_test.hpp"

namespace triax {

// Non-finite values are null. `notes` only when there are some.
nlohmann::ordered_json summary_fields(const TestSummary& s);

// The window E and nu were fitted over ("modulus_window": rule, its settings, eps1 from/to,
// q_ref, q / q_ref at both ends, points, and a note when the window is not what the rule asks).
nlohmann::ordered_json modulus_window_fields(const ModulusFit& f);

// The same in words, for a printed macro line: "E, nu over eps1 0.04-0.09 % (q 0.18-0.30
// q_ref, 6 points, rule elastic)", then the window's note if any.
std::string modulus_window_text(const ModulusFit& f);

}  // namespace triax
