// Back-end selection: MPI when launched by an MPI launcher, the local farm otherwise.
#include <cstdlib>
#include <stdexcept>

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

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

std::unique_ptr<Farm> make_farm(const FarmOptions& opts) {
  if (!launched_by_mpi()) return make_local_farm(opts);
#ifdef TRIAX_HAVE_MPI
  return make_mpi_farm(opts);
#else
  throw std::runtime_error(
      "started by an MPI launcher, but this build has no MPI back end (MPI was not found at "
      "build time); install libopenmpi-dev and rebuild, or run without mpirun and use --jobs");
#endif
}

}  // namespace triax::studies
