// What a calibration's or a reach's DEM tests are, set up once for both: the levels' settings
// from the options, and the journal identity a later run in the same folder must match to
// replay them (a `triax reach` folder is a calibration's first phase).
#pragma once
#include <string>

#include "app/studies/calibration/calibration.hpp"
#include "app/studies/calibration/levels.hpp"
#include "app/studies/calibration/parameter_space.hpp"

namespace triax::studies::calibration {

// Throws ConfigError when a sample.* key is free but the sample is read from a packing file.
LevelSettings level_settings(const TriaxConfig& base, const CalibrationOptions& opt,
                             const ParameterSpace& space, const Objective& objective,
                             bool target_curves);

// Everything that decides which tests run.
std::string journal_header(const TriaxConfig& base, const CalibrationTargets& targets,
                           const CalibrationOptions& opt, const LevelSettings& levels);

}  // namespace triax::studies::calibration
