#include "app/formats/hdf5/integrity.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "app/formats/dataset_location.hpp"
#include "app/formats/hdf5/c_api.hpp"

namespace triax::h5::detail {

Handle file_access(Format f, bool strong_close) {
  Handle fapl = check(H5Pcreate(H5P_FILE_ACCESS), Handle::Kind::Plist, "/", "file access");
  if (f == Format::V110)
    check(H5Pset_libver_bounds(fapl.id(), H5F_LIBVER_V110, H5F_LIBVER_LATEST), "/", "format");
  else if (f == Format::V18)
    check(H5Pset_libver_bounds(fapl.id(), H5F_LIBVER_V18, H5F_LIBVER_V18), "/", "format");
  if (strong_close) check(H5Pset_fclose_degree(fapl.id(), H5F_CLOSE_STRONG), "/", "close degree");
  return fapl;
}

Handle dataset_creation(const Storage& s, int rank, const hsize_t* dims, size_t row_bytes) {
  Handle dcpl = check(H5Pcreate(H5P_DATASET_CREATE), Handle::Kind::Plist, "/", "dataset layout");
  if (!s.checksummed && !s.extendible && s.deflate == 0) return dcpl;  // contiguous
  hsize_t chunk[8];
  constexpr size_t kChunkBytes = 256 * 1024;
  const size_t rows = s.chunk_rows > 0
                          ? s.chunk_rows
                          : std::max<size_t>(1, kChunkBytes / std::max<size_t>(row_bytes, 1));
  chunk[0] =
      s.chunk_rows > 0 ? s.chunk_rows : std::max<hsize_t>(1, std::min<hsize_t>(dims[0], rows));
  for (int d = 1; d < rank; ++d) chunk[d] = std::max<hsize_t>(1, dims[d]);
  check(H5Pset_chunk(dcpl.id(), rank, chunk), "/", "chunks");
  if (s.deflate > 0) {
    check(H5Pset_shuffle(dcpl.id()), "/", "shuffle");
    check(H5Pset_deflate(dcpl.id(), static_cast<unsigned>(s.deflate)), "/", "deflate");
  }
  if (s.checksummed) check(H5Pset_fletcher32(dcpl.id()), "/", "Fletcher-32");
  return dcpl;
}

std::string implausible_storage(hid_t d, double data_bytes) {
  double chunk_bytes = 0;
  const hid_t dcpl = H5Dget_create_plist(d);
  if (dcpl >= 0) {
    if (H5Pget_layout(dcpl) == H5D_CHUNKED) {
      const int rank = H5Pget_chunk(dcpl, 0, nullptr);
      std::vector<hsize_t> dims(rank > 0 ? static_cast<size_t>(rank) : 0);
      const hid_t type = H5Dget_type(d);
      if (rank > 0 && type >= 0 && H5Pget_chunk(dcpl, rank, dims.data()) >= 0) {
        chunk_bytes = static_cast<double>(H5Tget_size(type));
        for (hsize_t x : dims) chunk_bytes *= static_cast<double>(x);
      }
      if (type >= 0) H5Tclose(type);
    }
    H5Pclose(dcpl);
  }
  const double chunks = chunk_bytes > 0 ? std::ceil(data_bytes / chunk_bytes) + 1 : 1;
  const double stored = static_cast<double>(H5Dget_storage_size(d));
  if (stored <= data_bytes + chunk_bytes + 16 * chunks + 65536) return "";
  return "the file claims " + std::to_string(static_cast<long long>(stored)) +
         " bytes of storage for " + std::to_string(static_cast<long long>(data_bytes)) +
         " bytes of data";
}

}  // namespace triax::h5::detail

namespace triax {

ByteRange first_chunk(const std::string& file, const std::string& dataset) {
  h5::detail::quiet();
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error(file + ": cannot open");
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  ByteRange r;
  haddr_t addr = HADDR_UNDEF;
  hsize_t size = 0, offset[8] = {};
  unsigned mask = 0;
  const hid_t space = d >= 0 ? H5Dget_space(d) : -1;
  const bool ok = space >= 0 && H5Dget_chunk_info(d, space, 0, offset, &mask, &addr, &size) >= 0 &&
                  addr != HADDR_UNDEF;
  if (space >= 0) H5Sclose(space);
  if (d >= 0) H5Dclose(d);
  H5Fclose(f);
  if (!ok) throw std::runtime_error(file + ": " + dataset + ": no chunk found");
  r.offset = addr;
  r.size = size;
  return r;
}

}  // namespace triax
