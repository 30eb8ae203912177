#include "app/studies/calibration/report/sensitivity.hpp"

#include <algorithm>

#include "app/formats/table_file.hpp"

namespace triax::studies::calibration {

SensitivityRuns write_sensitivity(Evaluation& ev, Levels& levels, const Candidate& best,
                                  const std::filesystem::path& dir) {
  const ParameterSpace& space = ev.space();
  std::vector<std::vector<double>> us{best.u};
  std::vector<int> moved{-1};
  std::vector<int> sign{0};
  for (size_t p = 0; p < space.size(); ++p)
    for (double d : {-0.1, 0.1}) {
      std::vector<double> u = best.u;
      u[p] = std::clamp(u[p] + d, 0.0, 1.0);
      if (u[p] == best.u[p]) continue;
      us.push_back(u);
      moved.push_back(int(p));
      sign.push_back(d < 0 ? -1 : 1);
    }
  // One level for every point, so that the panels compare like with like: the screen level
  // unless it cannot grow one of the points' samples.
  const Level* L = &levels.screen();
  for (const std::vector<double>& u : us)
    if (!L->full && !levels.reaches(*L, space.apply(space.from_unit(u)))) {
      ev.log()("sensitivity: the %s level cannot grow every point's sample; at the %s level",
               L->name.c_str(), levels.above(*L).name.c_str());
      L = &levels.above(*L);
      break;
    }
  ev.enter_phase("sensitivity", L->name);
  ev.log()("sensitivity: each free parameter alone around the calibrated point (%s level)",
           L->name.c_str());
  const size_t first = ev.tests().size();
  const std::vector<Candidate> cs = ev.evaluate("sensitivity", *L, us);
  Table t;
  for (const char* c : {"moved_key", "level"}) t.columns.push_back({c, "", true, {}, {}});
  for (const FreeParameter& p : space.params()) t.columns.push_back({p.key, "", false, {}, {}});
  for (const char* c : {"sigma3_kPa", "young_modulus_MPa", "poisson_ratio",
                        "peak_friction_angle_deg", "dilatancy_angle_deg", "completed"})
    t.columns.push_back({c, "", false, {}, {}});
  const std::vector<TestRecord>& tests = ev.tests();
  for (size_t k = first; k < tests.size(); ++k) {
    const TestRecord& r = tests[k];
    size_t ci = 0;
    for (size_t c = 0; c < cs.size(); ++c)
      if (cs[c].id == r.candidate) ci = c;
    const MacroParameters& m = r.result.summary.macro;
    size_t c = 0;
    t.columns[c++].texts.push_back(moved[ci] < 0 ? "" : space.params()[moved[ci]].key);
    t.columns[c++].texts.push_back(r.level);
    for (double v : r.params) t.columns[c++].numbers.push_back(v);
    for (double v : {r.sigma3 / 1e3, m.young_modulus / 1e6, m.poisson_ratio, m.peak_friction_deg,
                     m.dilatancy_deg, r.result.ok ? 1.0 : 0.0})
      t.columns[c++].numbers.push_back(v);
  }
  std::filesystem::create_directories(dir / "figures");
  write_table_csv((dir / "figures" / "sensitivity.csv").string(), t);
  SensitivityRuns runs;
  runs.level = L->name;
  runs.centre = cs.front();
  runs.minus.resize(space.size());
  runs.plus.resize(space.size());
  for (size_t c = 1; c < cs.size(); ++c)
    (sign[c] < 0 ? runs.minus : runs.plus)[size_t(moved[c])] = cs[c];
  return runs;
}

}  // namespace triax::studies::calibration
