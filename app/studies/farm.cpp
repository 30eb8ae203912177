// Back-end selection: MPI when launched by an MPI launcher, the local farm otherwise.
#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include "app/studies/farm.hpp"

namespace triax::studies {

#ifdef TRIAX_HAVE_MPI
std::unique_ptr<Farm> make_mpi_farm(const FarmOptions& opts);  // mpi_farm.cpp
bool mpi_built() {
  return true;
}
#else
bool mpi_built() {
  return false;
}
#endif

int core_share(int jobs_here) {
  const int hw = static_cast<int>(std::thread::hardware_concurrency());
  return std::max(1, (hw > 0 ? hw : 1) / std::max(1, jobs_here));
}

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

#ifndef TRIAX_HAVE_MPI
namespace {
// The launcher's rank count when it says (OpenMPI, PMI), else -1.
int launch_size() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* s = std::getenv(v)) return std::atoi(s);
  return -1;
}
}  // namespace
#endif

std::unique_ptr<Farm> make_farm(const FarmOptions& opts) {
  if (!launched_by_mpi()) return make_local_farm(opts);
#ifndef TRIAX_HAVE_MPI
  // A single task (e.g. `srun -n 1`) is no MPI job: run locally.
  if (launch_size() == 1) return make_local_farm(opts);
#endif
#ifdef TRIAX_HAVE_MPI
  return make_mpi_farm(opts);
#else
  throw std::runtime_error(
      "started by an MPI launcher, but this build has no MPI back end (MPI was not found at "
      "build time); install libopenmpi-dev and rebuild, or run without mpirun and use --jobs");
#endif
}

}  // namespace triax::studies
