#include "app/cli/calibration_farm.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <thread>

#include "app/cli/interrupt_flag.hpp"

namespace triax {

std::unique_ptr<studies::Farm> calibration_farm(studies::CalibrationOptions& co,
                                                const ConfigOptions& config) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  co.threads_per_test = config.threads >= 0 ? config.threads : std::max(1, cores / co.jobs);
  // Locally the jobs' cores wait while a sample grows; MPI ranks may be on other nodes.
  if (!studies::launched_by_mpi())
    co.growth_threads = std::min(cores, std::max(1, co.threads_per_test) * std::max(1, co.jobs));
  co.stop = &install_interrupt_flag();
  studies::FarmOptions fo;
  fo.jobs = co.jobs;
  fo.stop = co.stop;
  std::unique_ptr<studies::Farm> farm;
  try {
    farm = studies::make_farm(fo);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "triax: %s\n", e.what());
    throw CLI::RuntimeError(1);
  }
  if (!farm->is_root()) {  // MPI worker rank: run what rank 0 sends until it is done
    farm->serve();
    return nullptr;
  }
  return farm;
}

}  // namespace triax
