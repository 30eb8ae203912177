// The reference data reader moved to the shared plot library
// (app/plots/reference_data.hpp, triax_plots); the studio keeps its names.
#pragma once
#include "app/plots/reference_data.hpp"

namespace triax::studio {
using plots::dilatant_slope_from_psi;
using plots::load_reference_csv;
using plots::parse_reference_csv;
using plots::peak_deviator_from_phi;
using plots::ReferenceRow;
using plots::ReferenceSet;
}  // namespace triax::studio
