#include "app/studio/asset_paths.hpp"

#include <filesystem>
#include <system_error>
#include <vector>

namespace triax::studio {

std::string find_assets_dir() {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path bin = exe.parent_path();
    candidates.push_back(bin / "assets");
    candidates.push_back(bin.parent_path() / "assets");
    candidates.push_back(bin.parent_path().parent_path() / "assets");
    candidates.push_back(bin.parent_path() / "share" / "triax-studio" / "assets");
  }
#ifdef TRIAX_STUDIO_SOURCE_ASSETS
  candidates.push_back(TRIAX_STUDIO_SOURCE_ASSETS);
#endif
  for (const auto& c : candidates)
    if (fs::is_directory(c / "reference", ec) || fs::is_directory(c / "configs", ec))
      return c.lexically_normal().string();
  return {};
}

}  // namespace triax::studio
