// Test tool: prints an int64 of a checkpoint's header (/physics_version, /state_layout,
// /layout_fingerprint) and, with a value, overwrites it in place (HDF5 recomputes the
// dataset's checksum), or with --delete removes it (a file from before that field). The
// CLI tests make "another engine's" checkpoints with it.
#include <hdf5.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: %s FILE /NAME [VALUE|--delete]\n", argv[0]);
    return 2;
  }
  const std::string name = argv[2];
  const hid_t file = H5Fopen(argv[1], argc == 4 ? H5F_ACC_RDWR : H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return 1;
  int rc = 1;
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) > 0) {
    const hid_t d = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
    int64_t v = 0;
    if (d >= 0 && H5Dread(d, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, &v) >= 0) {
      std::printf("%lld\n", static_cast<long long>(v));
      rc = 0;
      if (argc == 4 && std::string(argv[3]) != "--delete") {
        v = std::strtoll(argv[3], nullptr, 10);
        rc = H5Dwrite(d, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, &v) < 0 ? 1 : 0;
      }
    }
    if (d >= 0) H5Dclose(d);
    if (rc == 0 && argc == 4 && std::string(argv[3]) == "--delete")
      rc = H5Ldelete(file, name.c_str(), H5P_DEFAULT) < 0 ? 1 : 0;
  }
  return H5Fclose(file) < 0 ? 1 : rc;
}
