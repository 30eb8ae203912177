// Which points of a triaxial curve E and nu are fitted over: the rule (a config choice) and
// the window it gave on one curve (written into the summary beside E and nu).
#pragma once
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

namespace triax {

enum class ModulusRule {
  // The initial, elastic part the curve itself marks (paper §5, the lab's practice), read
  // off the paper's "initial small loading" (eps1 up to reference_strain = 1 %): q_ref the
  // largest q there, from the end of the start-up transient (the lowest q after the spike
  // of the platens setting off) and q >= q_from q_ref up to q <= q_to q_ref, never past the epsv
  // turning point (the largest contraction)
  // nor the largest q. A stiff sample dilates from eps1 ~ 0.2 %: a fixed strain range takes
  // that in. Nothing past 1 % counts, so a shear stopped at 1 % (the calibration's elastic
  // levels) reads the same window as the whole test.
  Elastic,
  // eps1 <= small_strain: the default. At the default inertial number the start of shear
  // rings (q rises in steps ~0.12 % of strain apart on the 10,648-sphere sample, after a
  // spike as the platens set off), and a q window of 0.15-0.3 q_ref spans one step: E came
  // out 60-70 MPa there against 19-27 MPa over 0.5 %, and not rising with sigma3. Elastic
  // becomes the default once the start-up is quiet (docs/triaxial-protocol.md).
  SmallStrain,
};

const char* modulus_rule_name(ModulusRule r);  // "elastic", "small_strain"

struct ModulusWindow {
  ModulusRule rule = ModulusRule::SmallStrain;
  double small_strain = 0.005;  // SmallStrain: upper end of eps1
  double q_from = 0.15;         // Elastic: fractions of q_ref
  double q_to = 0.3;
  double reference_strain = 0.01;  // Elastic: the small loading (paper §5), not a config key
};

// The fewest points a fit takes: with fewer in the window it is widened (and says so).
inline constexpr std::size_t kModulusMinPoints = 3;

// Why a window is not what its rule asks.
enum class ModulusNote {
  None,
  Widened,       // elastic: fewer than 3 points in it, widened to 3 from its start
  ShortCurve,    // elastic: the curve ends before reference_strain
  FirstThree,    // small_strain: fewer than 3 points in range, the first 3 with eps1 > 0
  TooFewPoints,  // no fit: the curve has too few points
  NoPositiveQ,   // elastic, no fit: q never rises above 0
};

// The window one curve gave; NaN / 0 when no fit was possible. Plain values (it travels in
// the MPI farm's messages as bytes): the notes are words made from it on demand.
struct ModulusFit {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  ModulusWindow window;  // the rule and settings it was asked for
  double eps1_from = nan, eps1_to = nan;
  double q_ref = nan;  // Pa: the largest q of the small loading (small_strain: of the curve)
  double q_from_fraction = nan, q_to_fraction = nan;  // q / q_ref at the first and last point
  int64_t points = 0;
  ModulusNote note = ModulusNote::None;
  int64_t points_in_rule = 0;  // Widened: the points the rule's window held
  double turning_eps1 = nan;   // elastic: eps1 at the epsv turning point
};

// "" for ModulusNote::None, else a sentence.
std::string modulus_note_text(const ModulusFit& f);
// A fitted nu >= 0.5 is not a Poisson ratio: why (the window dilates or keeps its volume);
// "" for nu < 0.5 or NaN.
std::string poisson_note_text(double nu);

}  // namespace triax
