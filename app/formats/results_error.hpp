// How results.h5's writer and reader report HDF5 failures: as ResultsError naming the file,
// then what was being done, then the object and HDF5's reason ("F: reading /curve: /curve:
// cannot be read (...)"); damage names the object alone ("F: /curve: damaged (...)").
#pragma once
#include <string>

#include "app/formats/hdf5/error.hpp"
#include "app/formats/results_file.hpp"

namespace triax::results {

template <class F>
auto guard(const std::string& path, const std::string& what, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const h5::Damaged& e) {
    throw ResultsError(path + ": " + e.what());
  } catch (const h5::Error& e) {
    if (e.object() == path) throw ResultsError(e.what());  // the file itself
    throw ResultsError(path + ": " + what + ": " + e.what());
  }
}

}  // namespace triax::results
