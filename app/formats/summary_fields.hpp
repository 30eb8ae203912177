// A test's summary as JSON fields, in SI-free output units (kPa, MPa, degrees): what
// summary.json holds, and what a sweep row's row.json takes over, so that a field added to
// the summary reaches both.
#pragma once
#include <nlohmann/json.hpp>

#include "engine/triaxial_test.hpp"

namespace triax {

// Non-finite values are null. `notes` only when there are some.
nlohmann::ordered_json summary_fields(const TestSummary& s);

}  // namespace triax
