// Axis maths of the plot widget, free of ImGui so it can be unit tested: data ranges that
// ignore NaN, "nice" tick steps (1, 2, 5 x 10^k) and tick labels with just enough digits.
#pragma once
#include <span>
#include <string>
#include <vector>

namespace triax::plots {

struct AxisRange {
  double lo = 0, hi = 1;
  bool valid() const { return hi > lo; }
};

struct AxisTicks {
  double lo = 0, hi = 1;  // the range widened to whole steps
  double step = 0.2;
  std::vector<double> values;
  int decimals = 1;  // digits after the point that tell neighbouring ticks apart
};

// Heckbert's nice number: a 1, 2, 5 (or 10) times a power of ten near x > 0. With
// `round` the nearest one, else the smallest one >= x.
double nice_number(double x, bool round);

// The finite values' [min, max]. An empty or all-NaN input gives {0, 1}; a single value
// v gives a small interval around v. `include_zero` stretches the range to 0.
AxisRange data_range(std::span<const double> values, bool include_zero = false);
AxisRange merge_ranges(const AxisRange& a, const AxisRange& b);
// Adds a fraction of the span on both ends (so curves do not touch the frame).
AxisRange padded(const AxisRange& r, double fraction);

// Ticks covering [r.lo, r.hi] with about `target` intervals; the returned range is
// widened to whole multiples of the step (auto-range).
AxisTicks nice_ticks(const AxisRange& r, int target = 5);
// Ticks strictly inside [r.lo, r.hi] (fixed range: the axis keeps the given range).
AxisTicks ticks_within(const AxisRange& r, int target = 5);

// "0.05", "150", "1e+06": fixed notation with `decimals` digits unless very large/small.
std::string format_tick(double v, int decimals);

// Linear map of v from [lo, hi] to [p0, p1] (pixels; p1 < p0 for a y axis).
inline double map_linear(double v, double lo, double hi, double p0, double p1) {
  return p0 + (v - lo) / (hi - lo) * (p1 - p0);
}

}  // namespace triax::plots
