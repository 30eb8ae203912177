// Where a dataset's first chunk lies in an HDF5 file (byte offset and stored size), for
// tests and tools that damage files on purpose to see the damage refused.
#pragma once
#include <cstdint>
#include <string>

namespace triax {

struct ByteRange {
  uint64_t offset = 0, size = 0;
};
// Throws std::runtime_error if the file or dataset cannot be opened or is not chunked.
ByteRange first_chunk(const std::string& file, const std::string& dataset);

}  // namespace triax
