#include "app/studies/calibration/study_setup.hpp"

#include <sstream>

#include "app/formats/config_file.hpp"
#include "engine/error.hpp"

namespace triax::studies::calibration {

LevelSettings level_settings(const TriaxConfig& base, const CalibrationOptions& opt,
                             const ParameterSpace& space, const Objective& objective,
                             bool target_curves) {
  LevelSettings ls;
  ls.screen_count = opt.screen_count;
  ls.elastic_strain = opt.elastic_strain;
  ls.threads_per_test = opt.threads_per_test;
  ls.growth_threads = opt.growth_threads;
  ls.need_strength = objective.need_strength();
  ls.stop_past_peak = !target_curves;  // a curve is compared to the end of the shear
  for (const FreeParameter& p : space.params())
    if (p.key.rfind("sample.", 0) == 0) ls.sample_keys.push_back(p.key);
  if (!ls.sample_keys.empty() && !base.sample.packing_file.empty())
    throw ConfigError("--free " + ls.sample_keys[0] + ": the sample is read from " +
                      base.sample.packing_file +
                      ", so its generation keys change nothing; drop sample.packing_file");
  return ls;
}

std::string journal_header(const TriaxConfig& base, const CalibrationTargets& t,
                           const CalibrationOptions& opt, const LevelSettings& levels) {
  std::ostringstream args;
  args << to_toml(base) << "\ntarget=" << t.origin() << "\nfree=";
  for (const std::string& f : opt.free) args << f << ",";
  args << "\nbounds=";
  for (const std::string& b : opt.bounds) args << b << ",";
  args << "\nscreen_count=" << levels.screen_count << "\nelastic_strain=" << levels.elastic_strain;
  if (levels.stop_past_peak && levels.need_strength) args << "\nstop_past_peak=1";
  if (t.has_curves()) args << "\ncurves=" << t.curves_path;
  return args.str();
}

}  // namespace triax::studies::calibration
