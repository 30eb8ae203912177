// The axis maths moved to the shared plot library (app/plots/plot_axis.hpp, triax_plots), so
// that `triax plot` draws with the studio's code; the studio keeps its names.
#pragma once
#include "app/plots/plot_axis.hpp"

namespace triax::studio {
using plots::AxisRange;
using plots::AxisTicks;
using plots::data_range;
using plots::format_tick;
using plots::map_linear;
using plots::merge_ranges;
using plots::nice_number;
using plots::nice_ticks;
using plots::padded;
using plots::ticks_within;
}  // namespace triax::studio
