#include "app/plots/plot_axis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace triax::plots {

double nice_number(double x, bool round) {
  if (!(x > 0) || !std::isfinite(x)) return 1.0;
  const double exp10 = std::floor(std::log10(x));
  const double base = std::pow(10.0, exp10);
  const double f = x / base;  // in [1, 10)
  double nf;
  if (round) {
    nf = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
  } else {
    nf = f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10;
  }
  return nf * base;
}

AxisRange data_range(std::span<const double> values, bool include_zero) {
  double lo = INFINITY, hi = -INFINITY;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (include_zero && lo <= hi) {
    lo = std::min(lo, 0.0);
    hi = std::max(hi, 0.0);
  }
  if (!(lo <= hi)) return {0, 1};
  if (hi == lo) {
    // A flat series: open a window around it that scales with its magnitude.
    const double w = lo == 0 ? 1.0 : std::abs(lo) * 0.1;
    return {lo - w, hi + w};
  }
  return {lo, hi};
}

AxisRange merge_ranges(const AxisRange& a, const AxisRange& b) {
  return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}

AxisRange padded(const AxisRange& r, double fraction) {
  const double d = (r.hi - r.lo) * fraction;
  return {r.lo - d, r.hi + d};
}

namespace {

int decimals_for(double step) {
  // Enough digits after the point to tell ticks `step` apart (0 for steps >= 1).
  const int d = static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  return std::clamp(d, 0, 12);
}

AxisRange usable(const AxisRange& r) {
  if (std::isfinite(r.lo) && std::isfinite(r.hi) && r.hi > r.lo) return r;
  if (std::isfinite(r.lo) && r.lo == r.hi) return data_range(std::span<const double>(&r.lo, 1));
  return {0, 1};
}

}  // namespace

AxisTicks nice_ticks(const AxisRange& in, int target) {
  const AxisRange r = usable(in);
  target = std::max(target, 1);
  // The raw span (not a "nice" one as in Heckbert's paper): the niced span can double the
  // range and waste half the plot.
  AxisTicks t;
  t.step = nice_number((r.hi - r.lo) / target, true);
  t.lo = std::floor(r.lo / t.step + 1e-9) * t.step;
  t.hi = std::ceil(r.hi / t.step - 1e-9) * t.step;
  const int n = static_cast<int>(std::llround((t.hi - t.lo) / t.step));
  for (int i = 0; i <= n; ++i) {
    double v = t.lo + i * t.step;
    if (std::abs(v) < t.step * 1e-9) v = 0;  // print 0, not -1.4e-17
    t.values.push_back(v);
  }
  t.decimals = decimals_for(t.step);
  return t;
}

AxisTicks ticks_within(const AxisRange& in, int target) {
  const AxisRange r = usable(in);
  AxisTicks t = nice_ticks(r, target);
  t.values.erase(std::remove_if(t.values.begin(), t.values.end(),
                                [&](double v) {
                                  const double eps = t.step * 1e-6;
                                  return v < r.lo - eps || v > r.hi + eps;
                                }),
                 t.values.end());
  t.lo = r.lo;
  t.hi = r.hi;
  return t;
}

std::string format_tick(double v, int decimals) {
  char buf[64];
  const double a = std::abs(v);
  if (a != 0 && (a >= 1e7 || a < 1e-5)) {
    // "2.5e7", not "2.5e+07": ticks sit side by side on an axis and must stay narrow.
    std::snprintf(buf, sizeof buf, "%.3g", v);
    std::string s = buf;
    const size_t e = s.find('e');
    if (e != std::string::npos) {
      std::string exp = s.substr(e + 1);
      const bool neg = !exp.empty() && exp[0] == '-';
      if (!exp.empty() && (exp[0] == '+' || exp[0] == '-')) exp.erase(0, 1);
      exp.erase(0, std::min(exp.find_first_not_of('0'), exp.size() - 1));
      s = s.substr(0, e + 1) + (neg ? "-" : "") + exp;
    }
    return s;
  } else {
    std::snprintf(buf, sizeof buf, "%.*f", std::clamp(decimals, 0, 12), v);
  }
  return buf;
}

}  // namespace triax::plots
