// Finding assets/ (configs, reference CSVs) at run time: beside the executable's build
// tree (build/bin/../../assets), an install share/ folder, then the source tree the
// studio was compiled from.
#pragma once
#include <string>

namespace triax::studio {

// The first candidate that holds reference/ or configs/; empty if none.
std::string find_assets_dir();

}  // namespace triax::studio
