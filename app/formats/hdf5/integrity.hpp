// Integrity settings of results.h5 and checkpoint.h5 (the layer's sources include this).
// Every checksummed dataset is chunked with the Fletcher-32 filter (H5Dread then fails on a
// damaged chunk) and files use the 1.8 format or later, whose metadata blocks (superblock,
// object headers, group heaps and B-trees) carry checksums too; the 1.10 format adds them to
// the chunk indexes, but a 1.10 file whose writer was killed refuses to open ("already open
// for write", until h5clear): results.h5, written as the run goes, stays 1.8 (Format::V18);
// checkpoints, written whole and closed before anyone reads them, are 1.10 (Format::V110).
// Attributes are not covered by Fletcher-32: data held there also goes into a checksummed
// dataset (see the two files' layouts).
#pragma once
#include <hdf5.h>

#include <cstddef>
#include <string>

#include "app/formats/hdf5/file.hpp"

namespace triax::h5::detail {

// A file-access property list for the format (strong_close: H5F_CLOSE_STRONG).
Handle file_access(Format f, bool strong_close);
// A dataset-creation property list for `s`; chunked datasets are chunked along the first
// dimension (`s.chunk_rows` rows, or about 256 KiB of rows of `row_bytes`).
Handle dataset_creation(const Storage& s, int rank, const hsize_t* dims, size_t row_bytes);
// Empty if the storage the file claims for dataset `d` fits `data_bytes` of data (its
// chunks hold at most the data plus one chunk of padding and a few checksum bytes each);
// else why not.
std::string implausible_storage(hid_t d, double data_bytes);

}  // namespace triax::h5::detail
