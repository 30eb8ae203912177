// The text packing reader (shared/data format).
#include "engine/packing_io.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

TRIAX_FUZZ_FILE(path) {
  const triax::Packing p = triax::read_packing(path);
  if (p.centers.size() != p.radii.size()) std::abort();
}
