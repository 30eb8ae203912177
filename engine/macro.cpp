// Macro parameters of a drained triaxial test (paper §5, Fig. 6), compression positive.
//
// Definitions (the curve starts at the beginning of shear, eps1 increasing from ~0):
// - the modulus window (modulus_window.hpp), the points E and nu are fitted over:
//   - rule elastic, over the small loading (the points up to the first with
//     eps1 >= reference_strain, 1 %): q_ref its largest q; the start-up transient (q
//     spikes as the platens set off and falls back) ends at the lowest q before q first
//     passes q_to q_ref; the first point from there with q >= q_from q_ref starts the
//     window, and it runs on while q <= q_to q_ref, never past the epsv turning
//     point (the first largest epsv of the small loading) nor q_ref's point. With fewer
//     than 3 points it is widened to the 3 points from its start (a note says so); a curve
//     with no positive q or fewer points gives NaN.
//   - rule small_strain: the points with eps1 <= small_strain; with fewer than 3 such
//     points, the first 3 points with eps1 > 0; NaN when even those are missing.
// - young_modulus: least-squares slope (with intercept) of q vs eps1 over the window.
// - poisson_ratio: nu = (1 - s) / 2, s the least-squares slope of epsv vs eps1 over the same
//   points (drained elasticity: d(epsv)/d(eps1) = 1 - 2 nu). A value >= 0.5 (s <= 0: the
//   window does not contract) is kept, with a note that it is not a Poisson ratio.
// - secant_modulus_1pct: q at eps1 = 1 % (linear interpolation) / 0.01; NaN if the curve
//   never reaches 1 %.
// - peak_deviator / axial_strain_at_peak: the point of largest q (first one on ties).
// - peak_friction_deg: asin((s1 - s3) / (s1 + s3)) at the point where that ratio is largest
//   (points with s1 + s3 <= 0 are skipped); with a constant sigma3 this is the q peak.
// - characteristic_strain / _epsv: the point of minimum volume, i.e. largest epsv.
// - dilatancy_deg: d = the most negative least-squares slope d(epsv)/d(eps1) over sliding
//   windows that start at or after the characteristic state; a window spans at least 1 %
//   axial strain and at least 5 points, so single noisy increments cannot dominate. If the
//   remaining curve is shorter than one window but has >= 5 points, it is fitted as one
//   window. sin(psi) = -d / (2 - d). NaN means "no dilatant regime": no window fits, or
//   the steepest slope is >= 0 (the sample contracts or stays at constant volume).
#include "engine/macro.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <numbers>
#include <string>

namespace triax {
namespace {

constexpr double kNaN = MacroParameters::nan;
constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kDilatancyWindowStrain = 0.01;
constexpr std::size_t kDilatancyWindowPoints = 5;

// Least-squares slope (with intercept) of y(point) vs eps1 over the listed indices.
// Two-pass (centred) sums: eps1 spans are small, so raw sums would cancel badly.
template <class Y>
double ls_slope(const std::vector<CurvePoint>& c, const std::vector<std::size_t>& idx, Y y) {
  if (idx.size() < 2) return kNaN;
  double mx = 0, my = 0;
  for (std::size_t i : idx) {
    mx += c[i].eps1;
    my += y(c[i]);
  }
  mx /= double(idx.size());
  my /= double(idx.size());
  double sxx = 0, sxy = 0;
  for (std::size_t i : idx) {
    const double dx = c[i].eps1 - mx;
    sxx += dx * dx;
    sxy += dx * (y(c[i]) - my);
  }
  return sxx > 0 ? sxy / sxx : kNaN;
}

// Same over the contiguous range [i0, i1] (inclusive).
template <class Y>
double ls_slope_range(const std::vector<CurvePoint>& c, std::size_t i0, std::size_t i1, Y y) {
  const double n = double(i1 - i0 + 1);
  double mx = 0, my = 0;
  for (std::size_t i = i0; i <= i1; ++i) {
    mx += c[i].eps1;
    my += y(c[i]);
  }
  mx /= n;
  my /= n;
  double sxx = 0, sxy = 0;
  for (std::size_t i = i0; i <= i1; ++i) {
    const double dx = c[i].eps1 - mx;
    sxx += dx * dx;
    sxy += dx * (y(c[i]) - my);
  }
  return sxx > 0 ? sxy / sxx : kNaN;
}

std::vector<std::size_t> small_strain_points(const std::vector<CurvePoint>& c, double small_strain,
                                             ModulusFit& fit) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c[i].eps1 <= small_strain) idx.push_back(i);
  if (idx.size() >= kModulusMinPoints) return idx;
  // Coarse recording: too few points in the small-strain range, use the first three.
  idx.clear();
  for (std::size_t i = 0; i < c.size() && idx.size() < kModulusMinPoints; ++i)
    if (c[i].eps1 > 0) idx.push_back(i);
  fit.note = ModulusNote::FirstThree;
  if (idx.size() < kModulusMinPoints) {
    idx.clear();
    fit.note = ModulusNote::TooFewPoints;
  }
  return idx;
}

std::vector<std::size_t> elastic_points(const std::vector<CurvePoint>& c, const ModulusWindow& w,
                                        ModulusFit& fit) {
  // The small loading: up to the first point at or past reference_strain (a shear stopped
  // there records that same point last).
  std::size_t n = 1;
  while (n < c.size() && c[n - 1].eps1 < w.reference_strain) ++n;
  if (c[n - 1].eps1 < w.reference_strain) fit.note = ModulusNote::ShortCurve;
  std::size_t ipk = 0, ich = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (c[i].q > c[ipk].q) ipk = i;
    if (c[i].epsv > c[ich].epsv) ich = i;
  }
  fit.turning_eps1 = c[ich].eps1;
  const double qpk = fit.q_ref = c[ipk].q;
  if (!(qpk > 0)) {
    fit.note = ModulusNote::NoPositiveQ;
    return {};
  }
  const std::size_t last = std::min(ipk, ich);  // neither past the turning point nor q_ref
  // The start-up transient: q spikes as the platens set off (inertia, the lateral servo
  // lagging) and falls back before it rises steadily; it ends at the lowest q before q
  // first passes q_to q_ref. The window starts there or later, at q >= q_from q_ref.
  std::size_t up = 1;
  while (up < n && !(c[up].q > w.q_to * qpk)) ++up;
  std::size_t i0 = std::min<std::size_t>(1, c.size() - 1);
  for (std::size_t i = i0; i < up; ++i)
    if (c[i].q < c[i0].q) i0 = i;
  while (i0 < c.size() && !(c[i0].q >= w.q_from * qpk)) ++i0;
  std::size_t i1 = i0;
  while (i1 + 1 <= last && c[i1 + 1].q <= w.q_to * qpk) ++i1;
  const std::size_t have = i0 <= last ? i1 - i0 + 1 : 0;
  if (have < kModulusMinPoints) {
    fit.note = ModulusNote::Widened;
    fit.points_in_rule = static_cast<int64_t>(have);
    i1 = i0 + kModulusMinPoints - 1;
    if (i1 >= c.size()) {
      fit.note = ModulusNote::TooFewPoints;
      return {};
    }
  }
  std::vector<std::size_t> idx;
  for (std::size_t i = i0; i <= i1; ++i) idx.push_back(i);
  return idx;
}

std::string percent(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g %%", 100 * x);
  return buf;
}

double secant_at(const std::vector<CurvePoint>& c, double strain) {
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i].eps1 < strain) continue;
    if (c[i].eps1 == strain) return c[i].q / strain;
    if (i == 0) return kNaN;  // curve starts beyond the strain: nothing to interpolate from
    const double e0 = c[i - 1].eps1, e1 = c[i].eps1;
    const double t = (strain - e0) / (e1 - e0);
    return ((1 - t) * c[i - 1].q + t * c[i].q) / strain;
  }
  return kNaN;  // never reached
}

// The steepest dilatancy window from the characteristic state ic: its slope (NaN if none)
// and its last point.
struct DilatantWindow {
  double slope = kNaN;
  std::size_t end = 0;
};

// Relative slack so a window of exactly 1 % on a float grid still counts as full.
constexpr double kDilatancyWidth = kDilatancyWindowStrain * (1 - 1e-9);

DilatantWindow steepest_dilatant_window(const std::vector<CurvePoint>& c, std::size_t ic) {
  const auto epsv = [](const CurvePoint& p) { return p.epsv; };
  const std::size_t n = c.size();
  DilatantWindow best;
  std::size_t j = ic;
  for (std::size_t i = ic; i < n; ++i) {
    j = std::max(j, i + kDilatancyWindowPoints - 1);
    while (j < n && c[j].eps1 - c[i].eps1 < kDilatancyWidth) ++j;
    if (j >= n) break;  // no full window from here on
    const double s = ls_slope_range(c, i, j, epsv);
    if (std::isfinite(s) && !(s >= best.slope)) best = {s, j};
  }
  if (std::isnan(best.slope) && n >= ic + kDilatancyWindowPoints)
    best = {ls_slope_range(c, ic, n - 1, epsv), n - 1};
  return best;
}

// The points of largest q, of largest stress ratio (sin phi) and of largest epsv, as
// extract_macro picks them.
struct CurveExtremes {
  std::size_t peak = 0, ratio = 0, characteristic = 0;
  double best_ratio = kNaN;
};

CurveExtremes curve_extremes(const std::vector<CurvePoint>& curve) {
  CurveExtremes x;
  for (std::size_t i = 0; i < curve.size(); ++i) {
    if (curve[i].q > curve[x.peak].q) x.peak = i;
    if (curve[i].epsv > curve[x.characteristic].epsv) x.characteristic = i;
    const double sum = curve[i].sigma1 + curve[i].sigma3;
    if (!(sum > 0)) continue;
    const double r = (curve[i].sigma1 - curve[i].sigma3) / sum;
    if (!(r <= x.best_ratio)) {
      x.best_ratio = r;
      x.ratio = i;
    }
  }
  return x;
}

}  // namespace

const char* modulus_rule_name(ModulusRule r) {
  return r == ModulusRule::SmallStrain ? "small_strain" : "elastic";
}

std::string modulus_note_text(const ModulusFit& f) {
  switch (f.note) {
    case ModulusNote::None:
      return {};
    case ModulusNote::Widened:
      return std::to_string(f.points_in_rule) +
             " point(s) between q_from and q_to of q_ref before the epsv turning point "
             "(eps1 = " +
             percent(f.turning_eps1) +
             "): widened to 3 from its start; a finer test.record_interval resolves the "
             "elastic part";
    case ModulusNote::ShortCurve:
      return "the curve ends before eps1 = 1 %: q_ref is its largest q";
    case ModulusNote::FirstThree:
      return "fewer than 3 points with eps1 <= small_strain: the first 3 with eps1 > 0";
    case ModulusNote::TooFewPoints:
      return "too few points recorded: no fit";
    case ModulusNote::NoPositiveQ:
      return "q never rises above 0: no elastic part";
  }
  return {};
}

std::string poisson_note_text(double nu) {
  if (!(nu >= 0.5)) return {};
  char buf[160];
  const double s = 1 - 2 * nu;  // d epsv / d eps1 over the window
  std::snprintf(buf, sizeof buf,
                "nu >= 0.5 is not a Poisson ratio: d epsv/d eps1 = %.3g over the window, %s", s,
                s < 0 ? "the window dilates" : "no volume change");
  return buf;
}

MacroParameters extract_macro(const std::vector<CurvePoint>& curve, const ModulusWindow& w) {
  MacroParameters m;
  m.modulus.window = w;
  if (curve.empty()) return m;

  ModulusFit& fit = m.modulus;
  const auto idx = w.rule == ModulusRule::SmallStrain
                       ? small_strain_points(curve, w.small_strain, fit)
                       : elastic_points(curve, w, fit);
  if (!idx.empty()) {
    m.young_modulus = ls_slope(curve, idx, [](const CurvePoint& p) { return p.q; });
    const double s = ls_slope(curve, idx, [](const CurvePoint& p) { return p.epsv; });
    m.poisson_ratio = (1 - s) / 2;
    // Fractions of q_ref (elastic) or of the largest q (small_strain, which has no q_ref).
    if (w.rule == ModulusRule::SmallStrain) {
      fit.q_ref = curve[0].q;
      for (const auto& p : curve) fit.q_ref = std::max(fit.q_ref, p.q);
    }
    const double qpk = fit.q_ref;
    fit.points = static_cast<int64_t>(idx.size());
    fit.eps1_from = curve[idx.front()].eps1;
    fit.eps1_to = curve[idx.back()].eps1;
    if (qpk > 0) {
      fit.q_from_fraction = curve[idx.front()].q / qpk;
      fit.q_to_fraction = curve[idx.back()].q / qpk;
    }
  }
  m.secant_modulus_1pct = secant_at(curve, 0.01);

  const CurveExtremes x = curve_extremes(curve);
  m.peak_deviator = curve[x.peak].q;
  m.axial_strain_at_peak = curve[x.peak].eps1;
  m.characteristic_strain = curve[x.characteristic].eps1;
  m.characteristic_epsv = curve[x.characteristic].epsv;
  if (std::isfinite(x.best_ratio))
    m.peak_friction_deg = std::asin(std::clamp(x.best_ratio, -1.0, 1.0)) * kDeg;

  const double d = steepest_dilatant_window(curve, x.characteristic).slope;
  if (d < 0) m.dilatancy_deg = std::asin(-d / (2 - d)) * kDeg;
  return m;
}

bool strength_window_closed(const std::vector<CurvePoint>& c, const StrengthWindowRule& rule) {
  const std::size_t n = c.size();
  if (n < 2 * kDilatancyWindowPoints) return false;
  const CurveExtremes x = curve_extremes(c);
  const CurvePoint& now = c.back();
  const double behind = now.eps1 - rule.past_strain * (1 - 1e-9);  // eps1 a point must not pass
  if (!(c[x.peak].q > 0) || c[x.peak].eps1 > behind || c[x.ratio].eps1 > behind) return false;
  if (now.q > (1 - rule.q_drop) * c[x.peak].q) return false;
  const DilatantWindow w = steepest_dilatant_window(c, x.characteristic);
  if (!(w.slope < 0) || c[w.end].eps1 > behind) return false;
  // The latest full window, ending at the last point, dilates markedly slower.
  std::size_t i = n - kDilatancyWindowPoints;
  while (i > x.characteristic && now.eps1 - c[i].eps1 < kDilatancyWidth) --i;
  if (i <= x.characteristic || now.eps1 - c[i].eps1 < kDilatancyWidth) return false;
  const double s = ls_slope_range(c, i, n - 1, [](const CurvePoint& p) { return p.epsv; });
  return std::isfinite(s) && s >= rule.slowdown * w.slope;
}

// Line through the origin tau = sigma tan(phi) is tangent to a circle (centre c, radius R)
// when R = c sin(phi); least squares of R_i - c_i sin(phi) is linear in sin(phi).
CoulombEnvelope fit_envelope(const std::vector<MohrCircle>& circles) {
  CoulombEnvelope e;
  double rc = 0, cc = 0;
  for (const auto& m : circles) {
    const double c = (m.sigma1 + m.sigma3) / 2, r = (m.sigma1 - m.sigma3) / 2;
    rc += r * c;
    cc += c * c;
  }
  if (!(cc > 0)) return e;
  // Clamp: only circles reaching into tension (sigma3 < 0) can push |sin| past 1.
  const double s = std::clamp(rc / cc, -1.0, 1.0);
  double ss = 0;
  for (const auto& m : circles) {
    const double c = (m.sigma1 + m.sigma3) / 2, r = (m.sigma1 - m.sigma3) / 2;
    ss += (r - c * s) * (r - c * s);
  }
  e.friction_angle_deg = std::asin(s) * kDeg;
  e.rms_misfit = std::sqrt(ss / double(circles.size()));
  return e;
}

}  // namespace triax
