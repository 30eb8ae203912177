// Test tool: prints an int64 of a checkpoint's header (/physics_version, /state_layout,
// /layout_fingerprint) and, with a value, overwrites it in place (HDF5 recomputes the
// dataset's checksum), or with --delete removes it (a file from before that field). The
// CLI tests make "another engine's" checkpoints with it, through the one HDF5 layer.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "app/formats/hdf5/easy.hpp"

int main(int argc, char** argv) {
  using namespace triax;
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: %s FILE /NAME [VALUE|--delete]\n", argv[0]);
    return 2;
  }
  const std::string name = argv[2];
  const std::string change = argc == 4 ? argv[3] : "";
  try {
    h5::File file = change.empty() ? h5::File::open(argv[1]) : h5::File::open_for_update(argv[1]);
    {
      h5::Dataset d = file.dataset(name);
      int64_t v = 0;
      d.read(&v, h5::Elem::I64);
      std::printf("%lld\n", static_cast<long long>(v));
      if (!change.empty() && change != "--delete") {
        v = std::strtoll(change.c_str(), nullptr, 10);
        d.write(&v, h5::Elem::I64);
      }
    }  // the dataset closed before its link goes or the file closes
    if (change == "--delete") file.remove(name);
    file.close();
  } catch (const h5::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
