// The calibration's evaluator over the sweep farm (farm.hpp): local J tests at once or MPI
// ranks under mpirun. A thin adapter: candidates are complete configs whose sample is a
// packing file (the level's common sample), so the farm runs them as it runs sweep rows.
#pragma once
#include <memory>

#include "app/studies/calibration/evaluator.hpp"
#include "app/studies/farm.hpp"

namespace triax::studies {

// `farm` must outlive the evaluator (and be the root's farm under MPI).
std::unique_ptr<Evaluator> make_farm_evaluator(Farm& farm);

}  // namespace triax::studies
