// The results.h5 reader as a replay uses it: open, verify, then every accessor. HDF5
// 1.10.8 itself is not instrumented and has known crashes on crafted files: a finding
// inside libhdf5 is reported as such (the studio opens replays in a child process).
// (The HDF5 layer keeps libhdf5 from printing its error stack.)
#include "app/formats/results_file.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

TRIAX_FUZZ_FILE(path) {
  triax::ResultsReader r(path);
  r.verify();
  (void)r.config_toml();
  (void)r.curve();
  (void)r.summary();
  const size_t n = r.snapshot_count();
  for (size_t k = 0; k < n && k < 4; ++k) (void)r.snapshot(k);
  (void)r.fabric("final");
  (void)r.config();
}
